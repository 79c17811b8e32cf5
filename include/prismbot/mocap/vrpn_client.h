// A VRPN tracker client for Motive: the session (cookie, the server's sender
// and type names, Pos_Quat messages) apart from the TCP socket, and a client
// thread that connects directly or by UDP call-back and reconnects when the
// server goes away.
#pragma once

#include <map>
#include <mutex>
#include <thread>

#include "prismbot/common/logging.h"
#include "prismbot/mocap/body_pose.h"
#include "prismbot/mocap/net.h"
#include "prismbot/mocap/vrpn.h"

namespace prismbot {
namespace mocap {

class VrpnSession {
 public:
  // use_server_clock: stamp poses with the server's message time as it is
  // (the Motive PC's clock, kept in sync by NTP/chrony); false: map it onto
  // the local clock by the least-delay offset.
  explicit VrpnSession(bool use_server_clock = true) : server_clock_(use_server_clock) {}
  void reset();
  // Bytes from the stream; poses go to sink. Throws ParseError on a broken stream.
  void feed(const std::uint8_t* data, std::size_t size, double arrival_s, const PoseSink& sink);
  StreamCounters& counters() { return counters_; }

 private:
  bool server_clock_;
  bool cookie_seen_ = false;
  vrpn::Bytes buffer_;
  std::map<std::int32_t, std::string> senders_, types_;
  ClockMapper clock_;
  StreamCounters counters_;
};

struct VrpnClientConfig {
  std::string server = "127.0.0.1";
  std::uint16_t port = 3883;
  bool udp_callback = false;  // true: ask the server to connect back (the default VRPN client)
  std::string
      local_address;  // where the server connects back to ("": the interface routing to the server)
  std::vector<std::string> trackers;  // described to the server (Motive's rigid-body names)
  bool use_server_clock = true;
  double retry_s = 1.0;
};

class VrpnClient {
 public:
  VrpnClient(VrpnClientConfig config, PoseSink sink, Logger log);
  ~VrpnClient();
  void start();
  void stop();
  VrpnSession& session() { return session_; }
  bool connected() const { return connected_; }
  std::string lastError() const;

 private:
  void run();
  net::Socket connect();

  const VrpnClientConfig config_;
  const PoseSink sink_;
  const Logger log_;
  VrpnSession session_;
  std::thread thread_;
  std::atomic<bool> running_{false}, connected_{false};
  mutable std::mutex error_mutex_;
  std::string last_error_;
};

}  // namespace mocap
}  // namespace prismbot
