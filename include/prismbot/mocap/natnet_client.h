// A NatNet client: the session logic (what each datagram means, what to ask
// the server for) apart from the sockets, so tests can drive it with bytes.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "prismbot/common/logging.h"
#include "prismbot/mocap/body_pose.h"
#include "prismbot/mocap/natnet.h"
#include "prismbot/mocap/net.h"

namespace prismbot {
namespace mocap {

class NatNetSession {
 public:
  // configured_version: "" to learn it from the server's NAT_SERVERINFO.
  NatNetSession(const std::string& configured_version, Logger log);

  // One datagram from the server; poses of tracked rigid bodies go to sink.
  void handle(const std::uint8_t* data, std::size_t size, double arrival_s, const PoseSink& sink);

  bool haveServerInfo() const { return have_info_; }
  bool haveModels() const { return have_models_; }
  // Models unknown, or the last frame said they changed.
  bool wantModels() const { return !have_models_ || models_changed_; }
  void modelsRequested() { models_changed_ = false; }
  natnet::Version version() const { return version_; }
  const natnet::ServerInfo& serverInfo() const { return info_; }
  std::string nameOf(int id) const;
  StreamCounters& counters() { return counters_; }
  std::string lastError() const;

  static natnet::Bytes connectPacket();
  static natnet::Bytes discoveryPacket();
  static natnet::Bytes requestModelsPacket();
  static natnet::Bytes keepAlivePacket();

 private:
  void frame(const std::uint8_t* p, std::size_t n, double arrival_s, const PoseSink& sink);

  Logger log_;
  natnet::Version version_;
  bool version_fixed_ = false;
  bool have_info_ = false, have_models_ = false, models_changed_ = false;
  natnet::ServerInfo info_;
  std::map<int, std::string> names_;
  ClockMapper clock_;
  StreamCounters counters_;
  mutable std::mutex error_mutex_;
  std::string last_error_;
};

struct NatNetClientConfig {
  std::string server = "127.0.0.1";  // Motive; "" = discover by broadcast
  std::string local_address = "";    // the interface's IPv4 address; "" = any
  std::uint16_t command_port = 1510;
  std::uint16_t data_port = 1511;
  std::string multicast_group = "239.255.42.99";
  bool multicast = true;  // false: unicast (frames to our command socket, keep-alives)
  std::string version;    // "" = from the server
  double keepalive_s = 1.0;
  double retry_s = 1.0;  // CONNECT / model requests until answered
};

class NatNetClient {
 public:
  NatNetClient(NatNetClientConfig config, PoseSink sink, Logger log);
  ~NatNetClient();
  void start();
  void stop();
  NatNetSession& session() { return session_; }
  std::string serverAddress() const;
  // Hosts whose datagrams were dropped because they are not the server this
  // client talks to (another Motive rig on the group, any host on the
  // network), with how many each sent: "10.0.0.7 (12)".
  std::string foreignSenders() const;

 private:
  void run();
  void send(const natnet::Bytes& packet);
  bool fromServer(const net::Datagram& d);  // false: counted as foreign, dropped

  const NatNetClientConfig config_;
  const PoseSink sink_;
  const Logger log_;
  NatNetSession session_;
  net::Socket command_, data_;
  sockaddr_in server_{};
  bool server_known_ = false;
  std::map<std::string, unsigned long> foreign_;  // sender IP -> datagrams dropped
  mutable std::mutex server_mutex_;
  std::thread thread_;
  std::atomic<bool> running_{false};
};

}  // namespace mocap
}  // namespace prismbot
