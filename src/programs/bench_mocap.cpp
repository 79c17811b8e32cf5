// bench_mocap: how fast the NatNet parser is, and how long a datagram takes
// from its arrival (the kernel's receive timestamp) to a pose handed on,
// through the real client over loopback.
//   bench_mocap [--seconds 2]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "prismbot/common/command_line.h"
#include "prismbot/mocap/natnet.h"
#include "prismbot/mocap/natnet_client.h"

using namespace prismbot::mocap;
using namespace prismbot::mocap::natnet;

namespace {

Bytes oneBodyFrame(const Version& v) {
  FrameOfData f;
  RigidBody b;
  b.id = 1;
  b.position = {{0.1f, 0.02f, -0.3f}};
  f.rigid_bodies = {b};
  f.transmit = 1000;
  return encodeFrame(f, v);
}

// A whole NAT_FRAMEOFDATA datagram, as a real Motive sent it.
Bytes readPacket(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + file);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

double parseRate(const Bytes& packet, const Version& v, double seconds) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  long n = 0;
  std::int64_t sink = 0;
  while (std::chrono::duration<double>(Clock::now() - t0).count() < seconds) {
    for (int k = 0; k < 1000; ++k) {
      const Header h = parseHeader(packet.data(), packet.size());
      sink += parseFrame(packet.data() + 4, h.payload_bytes, v).frame;
    }
    n += 1000;
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  if (sink == 42) std::printf(" ");
  return n / elapsed;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 2;
  // The shared capture of a real Motive 2.1 (NatNet 3.0) frame.
  std::string capture =
      std::string(PRISMBOT_TESTDATA_DIR) + "/natnet-3.0-motive-2.1/mocapframe_packet_v3.bin";
  prismbot::CommandLine cl(
      "usage: bench_mocap [--seconds S] [--capture FRAME.bin (a NatNet 3.0 frame)]\n");
  cl.option("--seconds", [&](const std::string& v) {
      seconds = prismbot::realNumber("--seconds", v, 0.01, 1e4);
    }).option("--capture", capture);
  try {
    if (!cl.parse(argc, argv)) return 0;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "bench_mocap: %s\n", e.what());
    return 2;
  }
  std::printf("NatNet parser, one core:\n");
  for (const char* ver : {"2.5", "3.0", "4.1"}) {
    const Bytes packet = oneBodyFrame(parseVersion(ver));
    const double rate = parseRate(packet, parseVersion(ver), seconds);
    std::printf(
        "  NatNet %s, one rigid body (%zu-byte frame): %.2f million frames/s, %.0f x a 360 Hz "
        "camera rate\n",
        ver, packet.size(), rate / 1e6, rate / 360);
  }
  try {
    const Bytes real = readPacket(capture);
    const double rate = parseRate(real, parseVersion("3.0"), seconds);
    std::printf(
        "  NatNet 3.0, a real Motive 2.1 frame (%zu bytes, %s): %.2f million frames/s, %.0f x a "
        "360 Hz camera rate\n",
        real.size(), capture.c_str(), rate / 1e6, rate / 360);
  } catch (const std::exception& e) {
    std::printf("  the real capture: %s\n", e.what());
    return 1;
  }

  // Arrival to pose: frames to the client's command socket (unicast) on loopback.
  std::vector<double> delays;
  std::mutex m;
  NatNetClientConfig c;
  c.server = "127.0.0.1";
  c.multicast = false;
  c.command_port = 0;  // set below
  net::Socket server = net::udpSocket("127.0.0.1", 0, false);
  c.command_port = net::localPort(server);
  c.version = "3.0";
  NatNetClient client(c,
                      [&](const BodyPose& p) {
                        const double now = net::wallNow();
                        std::lock_guard<std::mutex> lock(m);
                        delays.push_back(now - p.arrival_s);
                      },
                      {});
  client.start();
  net::Datagram hello;
  while (net::receive({&server}, 1000, hello) != 0) {
  }
  FrameOfData f;
  RigidBody b;
  b.id = 1;
  f.rigid_bodies = {b};
  const int frames = 2000;
  for (int k = 0; k < frames; ++k) {
    f.frame = k;
    net::sendTo(server, encodeFrame(f, parseVersion("3.0")), hello.from);
    std::this_thread::sleep_for(std::chrono::microseconds(2778));  // 360 Hz
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  client.stop();
  std::lock_guard<std::mutex> lock(m);
  std::sort(delays.begin(), delays.end());
  if (delays.empty()) {
    std::printf("no poses arrived\n");
    return 1;
  }
  auto pct = [&](double q) {
    return 1e6 * delays[static_cast<std::size_t>(q * (delays.size() - 1))];
  };
  std::printf(
      "datagram arrival (kernel timestamp) to pose handed on, %zu of %d frames at 360 Hz:\n"
      "  median %.1f us, 95th percentile %.1f us, max %.1f us\n",
      delays.size(), frames, pct(0.5), pct(0.95), 1e6 * delays.back());
  return 0;
}
