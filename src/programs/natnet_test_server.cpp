// natnet_test_server: a stand-in for Motive on loopback (or any interface).
// Answers CONNECT/DISCOVERY with SERVERINFO and REQUEST_MODELDEF with MODELDEF,
// and streams frames, either replayed from a pcapng capture (with its timing)
// or synthesised for any NatNet version: rigid bodies driving in circles,
// Y-up like Motive's default. See --help.
#include <arpa/inet.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "prismbot/common/command_line.h"
#include "prismbot/mocap/natnet.h"
#include "prismbot/mocap/net.h"
#include "prismbot/mocap/pcapng.h"
#include "prismbot/mocap/rig_frames.h"

using namespace prismbot::mocap;
using namespace prismbot::mocap::natnet;

namespace {

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

struct Options {
  std::string bind = "127.0.0.1";
  int command_port = 1510;
  int data_port = 1511;
  std::string multicast = "239.255.42.99";
  bool unicast = false;
  std::string replay;
  std::string version = "3.0";
  std::vector<std::string> bodies{"prismbot"};
  double rate = 120;
  double speed = 1;
  bool loop = false;
  long frames = 0;
  bool wait_for_models = false;
  bool garbage = false;
  double exposure_to_transmit_ms = 4.0;
  bool occlude_last = false;
  double radius = 0.5;
  int poses_port = 0;    // the rig's frames of every body (mocap/rig_frames.h)
  std::string up = "y";  // Motive's streaming up axis: y (its default) or z
};

const char* const kUsage =
    "usage: natnet_test_server [options]\n"
    "  --bind IP              command socket address (127.0.0.1)\n"
    "  --command-port N       (1510)\n"
    "  --data-port N          multicast destination port (1511)\n"
    "  --multicast GROUP      (239.255.42.99)\n"
    "  --unicast              frames go to each client that connected, not multicast\n"
    "  --replay FILE.pcapng   replay a capture's frames, server info and models\n"
    "  --version X.Y          NatNet version of synthesised packets (3.0)\n"
    "  --bodies a,b,c         synthesised rigid bodies (ids 1, 2, ...)\n"
    "  --rate HZ              synthesised frame rate (120)\n"
    "  --speed X              replay speed factor (1)\n"
    "  --loop                 replay forever\n"
    "  --frames N             stop after N frames (0: no limit)\n"
    "  --wait-for-models      send frames only after a client asked for the models\n"
    "  --garbage              first send a truncated, an oversized-count and a random datagram\n"
    "  --latency-ms X         synthesised mid-exposure to transmit time (4)\n"
    "  --occlude-last         the last synthesised body is never tracked\n"
    "  --radius M             radius of the synthesised bodies' circles (0.5)\n"
    "  --poses-port N         the bodies' poses, one frame each, from UDP datagrams on\n"
    "                         127.0.0.1:N (the rig, prismbot_rig_plant): \"frame AGE K X Y\n"
    "                         YAW [K X Y YAW ...]\": AGE s since its exposure, which the\n"
    "                         frame's stamps say; body K of --bodies at X, Y, YAW (m, m,\n"
    "                         rad, Z-up world); a body not listed is untracked in it.\n"
    "                         \"occlude K 1\" (0): body K untracked from then on (tracked\n"
    "                         again)\n"
    "  --up y|z               the streaming up axis of synthesised frames (y)\n";

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t end = s.find(',', start);
    out.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const auto on = [](bool& field) { return [&field] { field = true; }; };
  const auto number = [](double& field, const char* name, double min, double max) {
    return [&field, name, min, max](const std::string& v) {
      field = prismbot::realNumber(name, v, min, max);
    };
  };
  const auto port = [](int& field, const char* name) {
    return [&field, name](const std::string& v) {
      field = static_cast<int>(prismbot::wholeNumber(name, v, 0, 65535));
    };
  };
  prismbot::CommandLine cl(kUsage);
  cl.option("--bind", o.bind)
      .option("--command-port", port(o.command_port, "--command-port"))
      .option("--data-port", port(o.data_port, "--data-port"))
      .option("--multicast", o.multicast)
      .flag("--unicast", on(o.unicast))
      .option("--replay", o.replay)
      .option("--version", o.version)
      .option("--bodies", [&](const std::string& v) { o.bodies = split(v); })
      .option("--rate", number(o.rate, "--rate", 1e-3, 1e5))
      .option("--speed", number(o.speed, "--speed", 1e-3, 1e3))
      .flag("--loop", on(o.loop))
      .option("--frames",
              [&](const std::string& v) {
                o.frames = static_cast<long>(prismbot::wholeNumber("--frames", v, 0, 1LL << 53));
              })
      .flag("--wait-for-models", on(o.wait_for_models))
      .flag("--garbage", on(o.garbage))
      .option("--latency-ms", number(o.exposure_to_transmit_ms, "--latency-ms", 0, 1e4))
      .flag("--occlude-last", on(o.occlude_last))
      .option("--radius", number(o.radius, "--radius", 0, 1e3))
      .option("--poses-port", port(o.poses_port, "--poses-port"))
      .option("--up", o.up);
  try {
    if (!cl.parse(argc, argv)) return 0;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "natnet_test_server: %s\n", e.what());
    return 2;
  }
  if (o.up != "y" && o.up != "z") {
    std::fprintf(stderr, "natnet_test_server: --up: 'y' or 'z', not '%s'\n", o.up.c_str());
    return 2;
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  Version v;
  try {
    v = parseVersion(o.version);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "natnet_test_server: %s\n", e.what());
    return 2;
  }
  const std::uint64_t clock_hz = 10000000;  // synthesised tick rate
  Bytes server_info, models;
  std::vector<std::pair<double, Bytes>> replay;  // (capture time, frame packet)
  if (!o.replay.empty()) {
    try {
      for (UdpDatagram& d : readPcapngUdp(o.replay)) {
        if (d.payload.size() < 4) continue;
        const std::uint16_t id = d.payload[0] | (d.payload[1] << 8);
        if (id == kServerInfo && server_info.empty()) server_info = d.payload;
        if (id == kModelDef && models.empty()) models = d.payload;
        if (id == kFrameOfData) replay.emplace_back(d.time, std::move(d.payload));
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "natnet_test_server: %s\n", e.what());
      return 1;
    }
    if (replay.empty()) {
      std::fprintf(stderr, "natnet_test_server: no NatNet frames in %s\n", o.replay.c_str());
      return 1;
    }
  }
  if (server_info.empty()) {
    ServerInfo info;
    info.app_name = "natnet_test_server";
    info.app_version = parseVersion("3.0");
    info.natnet_version = v;
    info.clock_frequency = clock_hz;
    info.data_port = static_cast<std::uint16_t>(o.data_port);
    info.multicast = !o.unicast;
    unsigned g[4] = {0, 0, 0, 0};
    std::sscanf(o.multicast.c_str(), "%u.%u.%u.%u", &g[0], &g[1], &g[2], &g[3]);
    for (int k = 0; k < 4; ++k) info.multicast_group[k] = static_cast<std::uint8_t>(g[k]);
    server_info = encodeServerInfo(info);
  }
  if (models.empty()) {
    ModelDefinitions d;
    for (std::size_t k = 0; k < o.bodies.size(); ++k) {
      RigidBodyDescription b;
      b.name = o.bodies[k];
      b.id = static_cast<int>(k + 1);
      d.rigid_bodies.push_back(b);
    }
    models = encodeModelDefinitions(d, v);
  }

  net::Socket command, data, poses;
  try {
    if (o.poses_port > 0)
      poses = net::udpSocket("127.0.0.1", static_cast<std::uint16_t>(o.poses_port), false);
    command = net::udpSocket(o.bind, static_cast<std::uint16_t>(o.command_port), true);
    data = net::udpSocket(o.bind, 0, false);
    if (!o.unicast) net::setMulticastInterface(data, o.bind);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "natnet_test_server: %s\n", e.what());
    return 1;
  }
  const sockaddr_in group = net::address(o.multicast, static_cast<std::uint16_t>(o.data_port));
  std::vector<sockaddr_in> clients;
  bool models_asked = false;
  std::fprintf(
      stderr, "natnet_test_server: %s on %s:%d, %s\n",
      o.replay.empty()
          ? ("synthesising NatNet " + v.str()).c_str()
          : ("replaying " + std::to_string(replay.size()) + " frames of " + o.replay).c_str(),
      o.bind.c_str(), o.command_port,
      o.unicast ? "unicast"
                : ("multicast " + o.multicast + ":" + std::to_string(o.data_port)).c_str());

  auto sendFrame = [&](const Bytes& packet) {
    try {
      if (o.unicast) {
        for (const sockaddr_in& c : clients) net::sendTo(command, packet, c);
      } else {
        net::sendTo(data, packet, group);
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "natnet_test_server: %s\n", e.what());
    }
  };

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto next_frame = t0;
  std::size_t replay_index = 0;
  long sent = 0;
  bool garbage_sent = !o.garbage;
  double replay_origin = replay.empty() ? 0 : replay.front().first;
  auto replay_start = t0;
  // The rig's bodies (--poses-port), in --bodies' order: world Z-up.
  struct RigBody {
    double x = 0, y = 0, yaw = 0;
    bool in_frame = false;  // in the last frame the rig sent
    bool occluded = false;  // Motive sees none of its markers
  };
  std::vector<RigBody> rig_bodies(o.bodies.size());
  auto rig_exposed = Clock::now();  // when the rig's last frame was exposed
  bool rig_fresh = false;           // a frame came that none sent has carried
  while (!g_stop) {
    if (o.poses_port > 0) {
      net::Datagram p;
      while (net::receive({&poses}, 0, p) == 0) {
        const RigMessage m = parseRigMessage(std::string(p.data.begin(), p.data.end()));
        if (m.kind == RigMessage::Kind::Occlude) {
          if (m.body < rig_bodies.size()) rig_bodies[m.body].occluded = m.occluded;
        } else if (m.kind == RigMessage::Kind::Frame) {
          for (RigBody& r : rig_bodies) r.in_frame = false;
          for (const RigBodyPose& b : m.poses) {
            if (b.body < rig_bodies.size())
              rig_bodies[b.body] = {b.x, b.y, b.yaw, true, rig_bodies[b.body].occluded};
          }
          rig_exposed = Clock::now() - std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(m.age));
          rig_fresh = true;
        }
      }
    }
    const bool streaming = (!o.wait_for_models || models_asked) && (!o.unicast || !clients.empty());
    // The rig's poses are polled every millisecond (each is sent as it comes).
    const int wait_ms = o.poses_port > 0 ? 1
                        : streaming      ? static_cast<int>(std::max<long>(
                                          0, std::chrono::duration_cast<std::chrono::milliseconds>(
                                                 next_frame - Clock::now())
                                                 .count()))
                                         : 20;
    net::Datagram d;
    if (net::receive({&command}, wait_ms, d) == 0 && d.data.size() >= 4) {
      const std::uint16_t id = d.data[0] | (d.data[1] << 8);
      if (id == kConnect || id == kDiscovery) {
        net::sendTo(command, server_info, d.from);
        bool known = false;
        for (const sockaddr_in& c : clients) {
          known |= c.sin_addr.s_addr == d.from.sin_addr.s_addr && c.sin_port == d.from.sin_port;
        }
        if (!known) clients.push_back(d.from);
      } else if (id == kRequestModelDef) {
        net::sendTo(command, models, d.from);
        if (!models_asked) {
          models_asked = true;
          next_frame = Clock::now();
          replay_start = next_frame;
          replay_origin = replay.empty() ? 0 : replay.front().first;
        }
      } else if (id == kEchoRequest) {
        Bytes echo = encodePacket(kEchoResponse, Bytes(d.data.begin() + 4, d.data.end()));
        net::sendTo(command, echo, d.from);
      }
      continue;
    }
    // The rig's frames are its motion capture's: one per pose it delivers,
    // sent as it comes (Motive sends a frame once).
    if (o.poses_port > 0 && replay.empty()) {
      if (!rig_fresh) continue;
      next_frame = Clock::now();
      rig_fresh = false;
    }
    if (!streaming || Clock::now() < next_frame) continue;
    if (!garbage_sent) {
      sendFrame(Bytes{7, 0, 200, 0, 1, 2, 3});  // header longer than the datagram
      sendFrame(
          encodePacket(kFrameOfData, Bytes{1, 0, 0, 0, 0xff, 0xff, 0xff, 0x7f}));  // huge count
      Bytes noise(300);
      for (std::size_t k = 0; k < noise.size(); ++k)
        noise[k] = static_cast<std::uint8_t>(k * 37 + 11);
      noise[0] = 7;
      noise[1] = 0;
      noise[2] = static_cast<std::uint8_t>((noise.size() - 4) & 0xFF);
      noise[3] = static_cast<std::uint8_t>((noise.size() - 4) >> 8);
      sendFrame(noise);  // a frame header over random bytes
      garbage_sent = true;
    }
    if (!replay.empty()) {
      if (replay_index >= replay.size()) {
        if (!o.loop) break;
        replay_index = 0;
        replay_start = Clock::now();
        replay_origin = replay.front().first;
      }
      sendFrame(replay[replay_index].second);
      ++replay_index;
      if (replay_index < replay.size()) {
        const double dt = (replay[replay_index].first - replay_origin) / o.speed;
        next_frame = replay_start +
                     std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
      }
    } else {
      const double t = std::chrono::duration<double>(Clock::now() - t0).count();
      FrameOfData f;
      f.frame = static_cast<std::int32_t>(sent);
      for (std::size_t k = 0; k < o.bodies.size(); ++k) {
        RigidBody b;
        b.id = static_cast<int>(k + 1);
        const double a = 0.5 * t + 2.0 * M_PI * k / o.bodies.size();
        // World (Z-up) x, y and heading: the rig's body, or a circle.
        const bool rig = o.poses_port > 0;
        const double x = rig ? rig_bodies[k].x : o.radius * std::cos(a);
        const double y = rig ? rig_bodies[k].y : o.radius * std::sin(a);
        const double heading = rig ? rig_bodies[k].yaw : a + M_PI / 2;
        if (o.up == "y") {
          // Motive's Y-up: the floor is x-z with z = -y, a heading about +y.
          b.position = {{static_cast<float>(x), 0.02f, static_cast<float>(-y)}};
          b.orientation = {{0.f, static_cast<float>(std::sin(heading / 2)), 0.f,
                            static_cast<float>(std::cos(heading / 2))}};
        } else {
          b.position = {{static_cast<float>(x), static_cast<float>(y), 0.02f}};
          b.orientation = {{0.f, 0.f, static_cast<float>(std::sin(heading / 2)),
                            static_cast<float>(std::cos(heading / 2))}};
        }
        b.mean_error = 0.0003f;
        b.tracking_valid = !(o.occlude_last && k + 1 == o.bodies.size()) &&
                           !(rig && (rig_bodies[k].occluded || !rig_bodies[k].in_frame));
        f.rigid_bodies.push_back(b);
      }
      f.timestamp = t;
      f.transmit = static_cast<std::uint64_t>(t * clock_hz);
      // The rig's pose was exposed when its motion capture says; a
      // synthesised one, --latency-ms before it is sent.
      // Never before the stream began (a pose not yet come is as old as it).
      const double exposed_ago = std::min(
          t, o.poses_port > 0 ? std::chrono::duration<double>(Clock::now() - rig_exposed).count()
                              : o.exposure_to_transmit_ms * 1e-3);
      f.mid_exposure = f.transmit - static_cast<std::uint64_t>(exposed_ago * clock_hz);
      f.data_received = f.transmit - static_cast<std::uint64_t>(0.001 * clock_hz);
      sendFrame(encodeFrame(f, v));
      next_frame +=
          std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.rate));
    }
    ++sent;
    if (o.frames > 0 && sent >= o.frames) break;
  }
  std::fprintf(stderr, "natnet_test_server: sent %ld frames\n", sent);
  return 0;
}
