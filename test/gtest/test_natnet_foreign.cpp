// Two NatNet servers on loopback, ours (127.0.0.1) and another rig
// (127.0.0.2) streaming a rigid body of the same id to the same client: only
// our server's frames become poses; the other's are counted and named.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>

#include "prismbot/mocap/natnet_client.h"

namespace prismbot {
namespace mocap {
namespace {

using namespace natnet;

TEST(NatNetClient, FramesFromAnotherHostAreCountedAndNeverPublished) {
  net::Socket ours = net::udpSocket("127.0.0.1", 0, false);
  net::Socket other = net::udpSocket("127.0.0.2", 0, false);
  NatNetClientConfig c;
  c.server = "127.0.0.1";
  c.command_port = net::localPort(ours);
  c.multicast = false;
  c.version = "3.0";
  std::mutex m;
  std::condition_variable cv;
  std::vector<BodyPose> poses;
  NatNetClient client(c,
                      [&](const BodyPose& p) {
                        std::lock_guard<std::mutex> lock(m);
                        poses.push_back(p);
                        cv.notify_all();
                      },
                      {});
  client.start();
  net::Datagram hello;  // the client's CONNECT tells us where it listens
  ASSERT_EQ(net::receive({&ours}, 10000, hello), 0);
  const Version v = parseVersion("3.0");
  const int n = 20;
  for (int k = 0; k < n; ++k) {
    FrameOfData f;
    RigidBody b;
    b.id = 1;
    b.position = {{9.9f, 0, 0}};  // the other rig's body 1, elsewhere
    f.rigid_bodies = {b};
    f.frame = k;
    net::sendTo(other, encodeFrame(f, v), hello.from);
    // Ours last: one socket keeps the order, so our last pose comes after every foreign frame.
    f.rigid_bodies[0].position = {{0.1f, 0, 0}};
    net::sendTo(ours, encodeFrame(f, v), hello.from);
  }
  {
    std::unique_lock<std::mutex> lock(m);
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(20),
                            [&] {
                              return poses.size() >= static_cast<std::size_t>(n) &&
                                     client.session().counters().foreign.load() >=
                                         static_cast<unsigned long>(n);
                            }))
        << poses.size() << " poses, " << client.session().counters().foreign.load() << " foreign";
    for (const BodyPose& p : poses) EXPECT_FLOAT_EQ(p.position[0], 0.1f);
  }
  EXPECT_EQ(client.foreignSenders(), "127.0.0.2 (" + std::to_string(n) + ")");
  client.stop();
}

// What iproute2 says the source address towards a host is; "" without a route.
std::string ipRouteSource(const std::string& ip) {
  FILE* p = popen(("ip -4 route get " + ip + " 2>/dev/null").c_str(), "r");
  if (!p) return "";
  char line[512] = {0};
  std::string out;
  while (fgets(line, sizeof line, p)) out += line;
  pclose(p);
  const std::size_t src = out.find(" src ");
  if (src == std::string::npos) return "";
  const std::size_t from = src + 5;
  return out.substr(from, out.find_first_of(" \n", from) - from);
}

// VRPN's call-back tells the server where to connect: the address of the
// interface that routes to it, as the kernel's routing table (ip route) has it.
TEST(Net, TheLocalAddressTowardsAHostIsTheRoutesSource) {
  EXPECT_EQ(net::localAddressTowards("127.0.0.1", 3883), "127.0.0.1");
  for (const char* far : {"192.0.2.1", "10.1.2.3"}) {  // documentation and private ranges
    const std::string expected = ipRouteSource(far);
    if (expected.empty()) {
      EXPECT_THROW(net::localAddressTowards(far, 3883), std::runtime_error) << far;
    } else {
      EXPECT_EQ(net::localAddressTowards(far, 3883), expected) << far;
      EXPECT_NE(expected, "127.0.0.1");
    }
  }
}

}  // namespace
}  // namespace mocap
}  // namespace prismbot
