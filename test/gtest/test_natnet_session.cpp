// The NatNet session fed datagrams by hand: version from the server, names
// from the model definitions (again when a frame says they changed),
// occluded and malformed packets counted, stamps at mid-exposure.
#include <gtest/gtest.h>

#include <limits>

#include "prismbot/mocap/natnet_client.h"

namespace prismbot {
namespace mocap {
namespace {

using namespace natnet;

struct Fed {
  NatNetSession session{"", {}};
  std::vector<BodyPose> poses;
  void feed(const Bytes& packet, double arrival) {
    session.handle(packet.data(), packet.size(), arrival,
                   [this](const BodyPose& p) { poses.push_back(p); });
  }
};

ServerInfo info41() {
  ServerInfo s;
  s.app_name = "Motive";
  s.natnet_version = parseVersion("4.1");
  s.clock_frequency = 1000000;  // 1 MHz ticks
  return s;
}

ModelDefinitions models(const std::string& name) {
  ModelDefinitions d;
  RigidBodyDescription b;
  b.name = name;
  b.id = 3;
  d.rigid_bodies.push_back(b);
  return d;
}

FrameOfData frame(std::uint64_t mid, std::uint64_t transmit, bool tracked, short params = 0) {
  FrameOfData f;
  RigidBody b;
  b.id = 3;
  b.tracking_valid = tracked;
  f.rigid_bodies = {b};
  f.mid_exposure = mid;
  f.transmit = transmit;
  f.params = params;
  return f;
}

TEST(NatNetSession, NeedsTheVersionFirstThenNamesBodiesFromTheModels) {
  Fed f;
  const Version v = parseVersion("4.1");
  f.feed(encodeFrame(frame(0, 10, true), v), 1.0);
  EXPECT_EQ(f.session.counters().not_ready.load(), 1u);  // no version yet: dropped, counted
  EXPECT_TRUE(f.poses.empty());
  f.feed(encodeServerInfo(info41()), 1.0);
  EXPECT_EQ(f.session.version().str(), "4.1.0.0");
  EXPECT_TRUE(f.session.wantModels());
  f.feed(encodeModelDefinitions(models("prismbot"), v), 1.0);
  EXPECT_FALSE(f.session.wantModels());
  f.feed(encodeFrame(frame(1000000, 1004000, true), v), 10.0);
  ASSERT_EQ(f.poses.size(), 1u);
  EXPECT_EQ(f.poses[0].name, "prismbot");
  // Stamped at mid-exposure: 4 ms of ticks before the frame left the server.
  EXPECT_NEAR(f.poses[0].stamp_s, 10.0 - 0.004, 1e-9);
  EXPECT_NEAR(f.poses[0].latency_s, 0.004, 1e-9);
}

TEST(NatNetSession, ModelsChangedAsksAgainAndRenames) {
  Fed f;
  const Version v = parseVersion("4.1");
  f.feed(encodeServerInfo(info41()), 0.0);
  f.feed(encodeModelDefinitions(models("old_name"), v), 0.0);
  f.feed(encodeFrame(frame(0, 100, true, 0x02), v), 1.0);  // "models changed"
  EXPECT_TRUE(f.session.wantModels());
  f.session.modelsRequested();
  f.feed(encodeModelDefinitions(models("new_name"), v), 1.0);
  f.feed(encodeFrame(frame(10000, 10100, true), v), 1.01);
  EXPECT_EQ(f.poses.back().name, "new_name");
}

TEST(NatNetSession, OccludedAndMalformedAreCountedNotPublished) {
  Fed f;
  const Version v = parseVersion("4.1");
  f.feed(encodeServerInfo(info41()), 0.0);
  f.feed(encodeFrame(frame(0, 100, false), v), 1.0);
  EXPECT_TRUE(f.poses.empty());
  EXPECT_EQ(f.session.counters().untracked.load(), 1u);
  Bytes cut = encodeFrame(frame(0, 100, true), v);
  cut.resize(cut.size() - 5);
  cut[2] = static_cast<std::uint8_t>(cut.size() - 4);  // a consistent header, a short body
  cut[3] = 0;
  f.feed(cut, 1.0);
  f.feed(Bytes{7, 0, 50, 0}, 1.0);  // a header longer than the datagram
  f.feed(Bytes(70000, 0xAB), 1.0);  // over the UDP limit
  EXPECT_EQ(f.session.counters().malformed.load(), 3u);
  EXPECT_FALSE(f.session.lastError().empty());
  EXPECT_TRUE(f.poses.empty());
}

TEST(NatNetSession, ANanPositionOrAZeroQuaternionIsCountedNeverPublished) {
  Fed f;
  const Version v = parseVersion("4.1");
  f.feed(encodeServerInfo(info41()), 0.0);
  f.feed(encodeModelDefinitions(models("prismbot"), v), 0.0);
  FrameOfData nan_position = frame(1000, 1100, true);
  nan_position.rigid_bodies[0].position[1] = std::numeric_limits<float>::quiet_NaN();
  FrameOfData zero_quaternion = frame(2000, 2100, true);
  zero_quaternion.rigid_bodies[0].orientation = {{0, 0, 0, 0}};
  FrameOfData half_quaternion = frame(3000, 3100, true);  // norm 0.5: no rotation
  half_quaternion.rigid_bodies[0].orientation = {{0, 0, 0, 0.5f}};
  for (const FrameOfData& bad : {nan_position, zero_quaternion, half_quaternion}) {
    f.feed(encodeFrame(bad, v), 1.0);
  }
  EXPECT_TRUE(f.poses.empty());
  EXPECT_EQ(f.session.counters().degenerate.load(), 3u);
  EXPECT_EQ(f.session.counters().malformed.load(), 0u);  // the frames themselves are well formed
  f.feed(encodeFrame(frame(4000, 4100, true), v), 1.1);  // a good one still goes out
  EXPECT_EQ(f.poses.size(), 1u);
}

TEST(NatNetSession, A25FrameIsStampedOnArrival) {
  Fed f;
  ServerInfo s;
  s.app_name = "Motive";
  s.natnet_version = parseVersion("2.5");
  f.feed(encodeServerInfo(s), 0.0);
  f.feed(encodeModelDefinitions(models("prismbot"), parseVersion("2.5")), 0.0);
  f.feed(encodeFrame(frame(0, 0, true), parseVersion("2.5")), 42.0);
  ASSERT_EQ(f.poses.size(), 1u);
  EXPECT_EQ(f.poses[0].stamp_s, 42.0);  // no timestamp in the frame: nothing to map
  EXPECT_EQ(f.poses[0].latency_s, 0.0);
}

TEST(NatNetSession, AConfiguredVersionNeedsNoServerInfo) {
  NatNetSession s("3.0", {});
  std::vector<BodyPose> poses;
  const Bytes p = encodeFrame(frame(0, 100, true), parseVersion("3.0"));
  s.handle(p.data(), p.size(), 1.0, [&](const BodyPose& b) { poses.push_back(b); });
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_EQ(poses[0].id, 3);
  EXPECT_EQ(poses[0].name, "");  // no models yet: the id still identifies it
}

}  // namespace
}  // namespace mocap
}  // namespace prismbot
