// Two NatNet servers on loopback, ours (127.0.0.1) and another rig
// (127.0.0.2) streaming a rigid body of the same id to the same client: only
// our server's frames become poses; the other's are counted and named.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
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
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(20), [&] {
      return poses.size() >= static_cast<std::size_t>(n) &&
             client.session().counters().foreign.load() >= static_cast<unsigned long>(n);
    })) << poses.size() << " poses, " << client.session().counters().foreign.load()
        << " foreign";
    for (const BodyPose& p : poses) EXPECT_FLOAT_EQ(p.position[0], 0.1f);
  }
  EXPECT_EQ(client.foreignSenders(), "127.0.0.2 (" + std::to_string(n) + ")");
  client.stop();
}

}  // namespace
}  // namespace mocap
}  // namespace prismbot
