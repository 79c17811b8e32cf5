// vrpn_test_server: a stand-in for Motive's VRPN server. Accepts TCP clients
// on the port (and UDP "lob" call-back requests there), sends the cookie and
// the sender and type descriptions, then vrpn_Tracker Pos_Quat messages for
// each tracker (rigid bodies driving in circles, Y-up), stamped with this
// server's clock plus --clock-offset. With --poses-port the trackers are the
// simulated rig's bodies (prismbot.rig): each frame prismbot_rig_plant sends
// there ("frame AGE K X Y YAW ...", Z-up world, AGE s since its exposure)
// goes out as one Pos_Quat message per body it holds, Y-up as Motive
// streams, stamped at its exposure. See --help.
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "prismbot/common/command_line.h"
#include "prismbot/mocap/net.h"
#include "prismbot/mocap/rig_frames.h"
#include "prismbot/mocap/vrpn.h"

using namespace prismbot::mocap;

namespace {

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

vrpn::Message at(double t) {
  vrpn::Message m;
  m.sec = static_cast<std::uint32_t>(t);
  m.usec = static_cast<std::uint32_t>((t - m.sec) * 1e6);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  std::string bind = "127.0.0.1";
  int port = 3883;
  std::vector<std::string> trackers{"prismbot"};
  double rate = 120, offset = 0, duration = 0;
  int poses_port = 0;
  const char* const usage =
      "usage: vrpn_test_server [--bind IP] [--port 3883] [--trackers a,b] [--rate 120]\n"
      "                        [--clock-offset S] [--duration S] [--poses-port N]\n"
      "  --clock-offset S   stamps are this server's wall clock plus S seconds\n"
      "  --duration S       exit after S seconds (0: run until SIGINT)\n"
      "  --poses-port N     the trackers' poses, one message each a frame, from the rig's\n"
      "                     datagrams on 127.0.0.1:N (\"frame AGE K X Y YAW ...\": tracker K\n"
      "                     at X, Y, YAW, m, m, rad, Z-up, exposed AGE s before);\n"
      "                     \"occlude K 1\" (0): nothing of tracker K sent (sent again)\n";
  prismbot::CommandLine cl(usage);
  cl.option("--bind", bind)
      .option("--port",
              [&](const std::string& v) {
                port = static_cast<int>(prismbot::wholeNumber("--port", v, 0, 65535));
              })
      .option("--trackers",
              [&](const std::string& v) {
                trackers.clear();
                std::string part;
                for (char c : v + ",") {
                  if (c == ',') {
                    if (!part.empty()) trackers.push_back(part);
                    part.clear();
                  } else {
                    part += c;
                  }
                }
              })
      .option("--rate",
              [&](const std::string& v) { rate = prismbot::realNumber("--rate", v, 1e-3, 1e5); })
      .option("--clock-offset",
              [&](const std::string& v) {
                offset = prismbot::realNumber("--clock-offset", v, -1e9, 1e9);
              })
      .option(
          "--duration",
          [&](const std::string& v) { duration = prismbot::realNumber("--duration", v, 0, 1e9); })
      .option("--poses-port", [&](const std::string& v) {
        poses_port = static_cast<int>(prismbot::wholeNumber("--poses-port", v, 1, 65535));
      });
  try {
    if (!cl.parse(argc, argv)) return 0;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "vrpn_test_server: %s\n", e.what());
    return 2;
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::signal(SIGPIPE, SIG_IGN);
  net::Socket listener, lobs, poses;
  try {
    listener = net::tcpListen(bind, static_cast<std::uint16_t>(port));
    lobs = net::udpSocket(bind, static_cast<std::uint16_t>(port), true);
    if (poses_port > 0)
      poses = net::udpSocket("127.0.0.1", static_cast<std::uint16_t>(poses_port), false);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vrpn_test_server: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "vrpn_test_server: %zu tracker(s) on %s:%d, clock offset %.3f s\n",
               trackers.size(), bind.c_str(), port, offset);
  const double start = net::wallNow();
  std::vector<bool> occluded(trackers.size(), false);  // the rig's bodies Motive cannot see
  while (!g_stop && (duration <= 0 || net::wallNow() - start < duration)) {
    net::Socket client = net::tcpAccept(listener, 50);
    net::Datagram lob, frame;
    while (poses.valid() && net::receive({&poses}, 0, frame) == 0) {
    }  // no client yet: the rig's frames go nowhere
    if (!client.valid() && net::receive({&lobs}, 0, lob) == 0) {
      // "<ip> <port>\0": connect back to the client.
      const std::string text(lob.data.begin(), lob.data.end());
      char ip[64] = {0};
      int back = 0;
      if (std::sscanf(text.c_str(), "%63s %d", ip, &back) == 2) {
        try {
          client = net::tcpConnect(ip, static_cast<std::uint16_t>(back), 1000);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "vrpn_test_server: call-back: %s\n", e.what());
        }
      }
    }
    if (!client.valid()) continue;
    std::fprintf(stderr, "vrpn_test_server: client connected\n");
    try {
      vrpn::Bytes hello = vrpn::cookie();
      const double now = net::wallNow() + offset;
      for (std::size_t k = 0; k < trackers.size(); ++k) {
        const vrpn::Bytes d = vrpn::encodeDescription(
            vrpn::kSenderDescription, static_cast<std::int32_t>(k), trackers[k], now);
        hello.insert(hello.end(), d.begin(), d.end());
      }
      // Type ids are this server's own: 3 for Pos_Quat, after a type the client ignores.
      for (const auto& [id, name] : std::vector<std::pair<int, std::string>>{
               {2, "vrpn_Tracker Velocity"}, {3, vrpn::kPosQuatType}}) {
        const vrpn::Bytes d = vrpn::encodeDescription(vrpn::kTypeDescription, id, name, now);
        hello.insert(hello.end(), d.begin(), d.end());
      }
      net::sendAll(client, hello);
      std::uint32_t sequence = 0;
      // Tracker k at x, y, heading (m, m, rad; Z-up world) as Motive sends
      // it, Y-up, stamped `stamp` (s on this server's clock).
      auto sendPose = [&](std::size_t k, double x, double y, double heading, double stamp) {
        vrpn::TrackerPose p;
        p.position = {{x, 0.02, -y}};
        p.orientation = {{0, std::sin(heading / 2), 0, std::cos(heading / 2)}};
        vrpn::Message m = at(stamp);
        m.sender = static_cast<std::int32_t>(k);
        m.type = 3;
        m.sequence = sequence++;
        m.payload = vrpn::encodePosQuat(p);
        net::sendAll(client, vrpn::encodeMessage(m));
      };
      auto next = std::chrono::steady_clock::now();
      std::vector<std::uint8_t> incoming;
      while (!g_stop && (duration <= 0 || net::wallNow() - start < duration)) {
        if (!net::receiveSome(client, incoming, 0)) break;  // the client left
        incoming.clear();
        if (poses.valid()) {
          // The rig's next frame, as it comes: a message for each body in it.
          if (net::receive({&poses}, 1, frame) != 0) continue;
          const RigMessage m = parseRigMessage(std::string(frame.data.begin(), frame.data.end()));
          if (m.kind == RigMessage::Kind::Occlude && m.body < occluded.size()) {
            occluded[m.body] = m.occluded;  // Motive sends nothing of that body
          } else if (m.kind == RigMessage::Kind::Frame) {
            const double exposed = net::wallNow() - m.age + offset;
            for (const RigBodyPose& b : m.poses) {
              if (b.body < trackers.size() && !occluded[b.body])
                sendPose(b.body, b.x, b.y, b.yaw, exposed);
            }
          }
          continue;
        }
        const double t = net::wallNow() + offset;
        for (std::size_t k = 0; k < trackers.size(); ++k) {
          const double a = 0.5 * (t - offset - start) + 2.0 * M_PI * k / trackers.size();
          sendPose(k, 0.5 * std::cos(a), 0.5 * std::sin(a), a + M_PI / 2, t);
        }
        next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(1.0 / rate));
        std::this_thread::sleep_until(next);
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "vrpn_test_server: %s\n", e.what());
    }
    std::fprintf(stderr, "vrpn_test_server: client gone\n");
  }
  return 0;
}
