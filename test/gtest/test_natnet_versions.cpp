// Synthesised frames of every supported NatNet version round-trip through the
// parser; cut, oversized and garbage packets are rejected with ParseError.
#include <gtest/gtest.h>

#include <random>

#include "prismbot/mocap/natnet.h"

namespace prismbot {
namespace mocap {
namespace natnet {
namespace {

const char* kVersions[] = {"2.5", "2.6", "2.7", "2.9", "2.11", "3.0", "3.1", "4.0", "4.1", "4.2"};

FrameOfData sample() {
  FrameOfData f;
  f.frame = 4242;
  RigidBody a;
  a.id = 7;
  a.position = {{0.5f, 1.25f, -2.0f}};
  a.orientation = {{0.1f, 0.2f, 0.3f, 0.927362f}};
  a.mean_error = 0.0004f;
  RigidBody b = a;
  b.id = 9;
  b.tracking_valid = false;
  f.rigid_bodies = {a, b};
  LabeledMarker m;
  m.id = (7 << 16) | 3;
  m.position = {{1, 2, 3}};
  m.size = 0.014f;
  m.params = 4;
  m.residual = 0.0002f;
  f.labeled_markers = {m, m};
  f.software_latency = 3.5f;
  f.timecode = 12;
  f.timecode_sub = 3;
  f.timestamp = 1234.5;
  f.mid_exposure = 1000000;
  f.data_received = 1004000;
  f.transmit = 1005000;
  f.precision_seconds = 1700000000;
  f.precision_fraction = 123456;
  f.params = 0x02;
  return f;
}

class Versions : public ::testing::TestWithParam<const char*> {};

TEST_P(Versions, FrameRoundTrips) {
  const Version v = parseVersion(GetParam());
  const FrameOfData in = sample();
  const Bytes packet = encodeFrame(in, v);
  const Header h = parseHeader(packet.data(), packet.size());
  ASSERT_EQ(h.id, kFrameOfData);
  ASSERT_EQ(h.payload_bytes + 4u, packet.size());
  const FrameOfData out = parseFrame(packet.data() + 4, h.payload_bytes, v);
  EXPECT_EQ(out.frame, in.frame);
  ASSERT_EQ(out.rigid_bodies.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(out.rigid_bodies[i].id, in.rigid_bodies[i].id);
    EXPECT_EQ(out.rigid_bodies[i].position, in.rigid_bodies[i].position);
    EXPECT_EQ(out.rigid_bodies[i].orientation, in.rigid_bodies[i].orientation);
    EXPECT_FLOAT_EQ(out.rigid_bodies[i].mean_error, in.rigid_bodies[i].mean_error);
  }
  // The tracking flag exists from 2.6; before, every body counts as tracked.
  EXPECT_EQ(out.rigid_bodies[1].tracking_valid, !v.atLeast(2, 6));
  EXPECT_EQ(out.labeled_markers.size(), 2u);
  EXPECT_EQ(out.labeled_markers[0].markerId(), 3);
  EXPECT_EQ(out.labeled_markers[0].params, v.atLeast(2, 6) ? 4 : 0);
  EXPECT_FLOAT_EQ(out.labeled_markers[0].residual, v.atLeast(3, 0) ? 0.0002f : 0.0f);
  EXPECT_EQ(out.timecode, 12u);
  EXPECT_EQ(out.timestamp, v.atLeast(2, 6) ? 1234.5 : 0.0);  // exact in f32 and f64; none in 2.5
  EXPECT_FLOAT_EQ(out.software_latency, v.atLeast(3, 0) ? 0.0f : 3.5f);
  EXPECT_EQ(out.mid_exposure, v.atLeast(3, 0) ? 1000000u : 0u);
  EXPECT_EQ(out.transmit, v.atLeast(3, 0) ? 1005000u : 0u);
  EXPECT_EQ(out.precision_seconds, v.atLeast(4, 1) ? 1700000000u : 0u);
  EXPECT_EQ(out.modelsChanged(), v.atLeast(2, 6));
}

TEST_P(Versions, ModelDefinitionsRoundTrip) {
  const Version v = parseVersion(GetParam());
  ModelDefinitions in;
  in.marker_sets.push_back({"robot1", {"m1", "m2"}});
  RigidBodyDescription b;
  b.name = "robot1";
  b.id = 7;
  b.markers = {{{0.01f, 0.02f, 0.03f}}, {{-0.01f, 0, 0}}};
  b.marker_labels = {1, 2};
  b.marker_names = {"m1", "m2"};
  in.rigid_bodies.push_back(b);
  b.name = "robot 2 (spare)";
  b.id = 9;
  in.rigid_bodies.push_back(b);
  const Bytes packet = encodeModelDefinitions(in, v);
  const Header h = parseHeader(packet.data(), packet.size());
  ASSERT_EQ(h.id, kModelDef);
  const ModelDefinitions out = parseModelDefinitions(packet.data() + 4, h.payload_bytes, v);
  ASSERT_EQ(out.rigid_bodies.size(), 2u);
  EXPECT_EQ(out.rigid_bodies[1].name, "robot 2 (spare)");
  EXPECT_EQ(out.rigid_bodies[1].id, 9);
  EXPECT_EQ(out.rigid_bodies[0].markers.size(), v.atLeast(3, 0) ? 2u : 0u);
  EXPECT_EQ(out.rigid_bodies[0].marker_names.size(), v.atLeast(4, 0) ? 2u : 0u);
  ASSERT_EQ(out.marker_sets.size(), 1u);
  EXPECT_EQ(out.marker_sets[0].markers, in.marker_sets[0].markers);
}

TEST_P(Versions, EveryCutOfAFrameIsRejected) {
  const Version v = parseVersion(GetParam());
  const Bytes packet = encodeFrame(sample(), v);
  for (std::size_t n = 0; n + 4 < packet.size(); ++n) {
    EXPECT_THROW(parseFrame(packet.data() + 4, n, v), ParseError) << n;
  }
}

TEST_P(Versions, GarbageNeverCrashes) {
  const Version v = parseVersion(GetParam());
  std::mt19937 rng(7);
  const Bytes good = encodeFrame(sample(), v);
  for (int trial = 0; trial < 3000; ++trial) {
    Bytes b = good;
    for (int k = 0; k < 1 + trial % 8; ++k) b[4 + rng() % (b.size() - 4)] = rng() & 0xFF;
    try {
      parseFrame(b.data() + 4, b.size() - 4, v);
    } catch (const ParseError&) {
    }
  }
}

INSTANTIATE_TEST_SUITE_P(NatNet, Versions, ::testing::ValuesIn(kVersions));

// A NatNet 4.1 frame written by hand from the layout (not by the encoder):
// every section count followed by its byte count.
TEST(NatNet41, HandWrittenFrameWithAnAsset) {
  ByteWriter w;
  w.put<std::int32_t>(99);  // frame
  w.put<std::int32_t>(0);   // marker sets
  w.put<std::int32_t>(0);   //   bytes
  w.put<std::int32_t>(0);   // unlabeled markers
  w.put<std::int32_t>(0);   //   bytes
  w.put<std::int32_t>(1);   // rigid bodies
  w.put<std::int32_t>(38);  //   bytes
  w.put<std::int32_t>(5);   //   id
  for (float x : {1.f, 2.f, 3.f}) w.put<float>(x);
  for (float x : {0.f, 0.f, 0.f, 1.f}) w.put<float>(x);
  w.put<float>(0.001f);    //   mean error
  w.put<std::int16_t>(1);  //   tracked
  w.put<std::int32_t>(0);  // skeletons
  w.put<std::int32_t>(0);
  w.put<std::int32_t>(1);  // assets: one, 10 bytes we need not read
  w.put<std::int32_t>(10);
  for (int i = 0; i < 10; ++i) w.put<std::uint8_t>(0xAB);
  w.put<std::int32_t>(0);  // labeled markers
  w.put<std::int32_t>(0);
  w.put<std::int32_t>(0);  // force plates
  w.put<std::int32_t>(0);
  w.put<std::int32_t>(0);  // devices
  w.put<std::int32_t>(0);
  w.put<std::uint32_t>(0);  // timecode
  w.put<std::uint32_t>(0);
  w.put<double>(7.25);        // timestamp
  w.put<std::uint64_t>(100);  // mid-exposure
  w.put<std::uint64_t>(200);
  w.put<std::uint64_t>(300);  // transmit
  w.put<std::uint32_t>(1);    // precision seconds
  w.put<std::uint32_t>(2);
  w.put<std::int16_t>(0);  // params
  w.put<std::int32_t>(0);  // end of data
  const FrameOfData f = parseFrame(w.data().data(), w.size(), parseVersion("4.1"));
  EXPECT_EQ(f.frame, 99);
  ASSERT_EQ(f.rigid_bodies.size(), 1u);
  EXPECT_EQ(f.rigid_bodies[0].id, 5);
  EXPECT_EQ(f.rigid_bodies[0].position[2], 3.f);
  EXPECT_EQ(f.assets, 1);
  EXPECT_EQ(f.timestamp, 7.25);
  EXPECT_EQ(f.transmit, 300u);
  EXPECT_EQ(f.precision_fraction, 2u);
}

// A NatNet 2.5 frame (Motive 1.5) written by hand from docs/protocols.md 4,
// not by the encoder: no rigid-body or marker params, no timestamp, no frame
// params; the software latency, the timecode and its sub, the end-of-data tag.
ByteWriter frame25(bool with_old_timestamp) {
  ByteWriter w;
  w.put<std::int32_t>(31);  // frame
  w.put<std::int32_t>(2);   // marker sets
  for (const char* name : {"prismbot", "all"}) {
    for (const char* c = name; *c; ++c) w.put<std::uint8_t>(static_cast<std::uint8_t>(*c));
    w.put<std::uint8_t>(0);
    w.put<std::int32_t>(3);  // markers
    for (int k = 0; k < 9; ++k) w.put<float>(0.01f * static_cast<float>(k));
  }
  w.put<std::int32_t>(0);  // unlabeled markers
  w.put<std::int32_t>(1);  // rigid bodies
  w.put<std::int32_t>(1);  //   id
  for (float x : {0.25f, 0.05f, -0.5f}) w.put<float>(x);
  for (float x : {0.f, 0.70710677f, 0.f, 0.70710677f}) w.put<float>(x);
  w.put<std::int32_t>(3);  //   markers: positions, ids, sizes
  for (int k = 0; k < 9; ++k) w.put<float>(0.02f);
  for (int k = 0; k < 3; ++k) w.put<std::int32_t>(k + 1);
  for (int k = 0; k < 3; ++k) w.put<float>(0.012f);
  w.put<float>(0.0003f);   //   mean error (no params before 2.6)
  w.put<std::int32_t>(0);  // skeletons (2.1+)
  w.put<std::int32_t>(3);  // labeled markers (2.3+): id, position, size; no params before 2.6
  for (int k = 0; k < 3; ++k) {
    w.put<std::int32_t>((1 << 16) | (k + 1));
    for (float x : {0.1f, 0.2f, 0.3f}) w.put<float>(x);
    w.put<float>(0.012f);
  }
  w.put<float>(4.5f);                             // software latency (before 3.0)
  w.put<std::uint32_t>(77);                       // timecode
  w.put<std::uint32_t>(5);                        // timecode sub
  if (with_old_timestamp) w.put<float>(812.25f);  // what the old parser wanted
  w.put<std::int32_t>(0);                         // end of data
  return w;
}

TEST(NatNet25, HandWrittenFrameOfARealMotiveLayoutDecodes) {
  ByteWriter w = frame25(false);
  const FrameOfData f = parseFrame(w.data().data(), w.size(), parseVersion("2.5"));
  EXPECT_EQ(f.frame, 31);
  EXPECT_EQ(f.marker_sets, 2);
  ASSERT_EQ(f.rigid_bodies.size(), 1u);
  EXPECT_EQ(f.rigid_bodies[0].id, 1);
  EXPECT_EQ(f.rigid_bodies[0].position[0], 0.25f);
  EXPECT_EQ(f.rigid_bodies[0].orientation[3], 0.70710677f);
  EXPECT_FLOAT_EQ(f.rigid_bodies[0].mean_error, 0.0003f);
  EXPECT_TRUE(f.rigid_bodies[0].tracking_valid);  // no flag before 2.6
  ASSERT_EQ(f.labeled_markers.size(), 3u);
  EXPECT_EQ(f.labeled_markers[2].markerId(), 3);
  EXPECT_FLOAT_EQ(f.software_latency, 4.5f);
  EXPECT_EQ(f.timecode, 77u);
  EXPECT_EQ(f.timecode_sub, 5u);
  EXPECT_EQ(f.timestamp, 0.0);
}

TEST(NatNet25, TheOldLayoutWithATimestampIsRejected) {
  ByteWriter w = frame25(true);
  try {
    parseFrame(w.data().data(), w.size(), parseVersion("2.5"));
    FAIL() << "a 2.5 frame with a timestamp decoded";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("end-of-data"), std::string::npos) << e.what();
  }
}

TEST(NatNetFrame, ANonZeroEndOfDataTagIsMalformed) {
  for (const char* version : {"2.7", "3.0", "4.1"}) {
    const Version v = parseVersion(version);
    Bytes packet = encodeFrame(sample(), v);
    packet[packet.size() - 4] = 1;  // the i32 end-of-data tag, little-endian
    EXPECT_THROW(parseFrame(packet.data() + 4, packet.size() - 4, v), ParseError) << version;
  }
}

// 2.11 has the devices section (OptiTrack's client and python_natnet read it from 2.11).
TEST(NatNet211, DevicesSectionIsRead) {
  const Version v = parseVersion("2.11");
  ByteWriter w;
  w.put<std::int32_t>(5);                              // frame
  for (int k = 0; k < 4; ++k) w.put<std::int32_t>(0);  // marker sets .. skeletons
  w.put<std::int32_t>(0);                              // labeled markers
  w.put<std::int32_t>(0);                              // force plates
  w.put<std::int32_t>(1);  // devices: one, id 8, one channel of two frames
  w.put<std::int32_t>(8);
  w.put<std::int32_t>(1);
  w.put<std::int32_t>(2);
  w.put<float>(1.f);
  w.put<float>(2.f);
  w.put<float>(0.f);        // software latency
  w.put<std::uint32_t>(0);  // timecode
  w.put<std::uint32_t>(0);  // timecode sub
  w.put<double>(3.5);       // timestamp
  w.put<std::int16_t>(0);   // params
  w.put<std::int32_t>(0);   // end of data
  const FrameOfData f = parseFrame(w.data().data(), w.size(), v);
  EXPECT_EQ(f.devices, 1);
  EXPECT_EQ(f.timestamp, 3.5);
}

TEST(NatNetHeader, LengthBeyondTheDatagramIsRejected) {
  const Bytes p = {7, 0, 100, 0, 1, 2, 3};
  EXPECT_THROW(parseHeader(p.data(), p.size()), ParseError);
  EXPECT_THROW(parseHeader(p.data(), 3), ParseError);
}

TEST(NatNetHeader, HugeCountsAreRejectedBeforeAllocating) {
  ByteWriter w;
  w.put<std::int32_t>(1);
  w.put<std::int32_t>(0);
  w.put<std::int32_t>(0);
  w.put<std::int32_t>(0x7FFFFFFF);  // rigid bodies
  try {
    parseFrame(w.data().data(), w.size(), parseVersion("3.0"));
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("rigid body count"), std::string::npos) << e.what();
  }
}

TEST(NatNetVersion, ParsesAndRejects) {
  EXPECT_EQ(parseVersion("4.1.0.0").str(), "4.1.0.0");
  EXPECT_THROW(parseVersion("2.4"), std::invalid_argument);
  EXPECT_THROW(parseVersion("5.0"), std::invalid_argument);
  EXPECT_THROW(parseVersion("three"), std::invalid_argument);
}

}  // namespace
}  // namespace natnet
}  // namespace mocap
}  // namespace prismbot
