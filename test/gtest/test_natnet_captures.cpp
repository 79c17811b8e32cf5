// The real Motive 2.1 (NatNet 3.0) captures of test/data decode to the
// values in its README, which come from the capturing project's own tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "prismbot/mocap/natnet.h"
#include "prismbot/mocap/pcapng.h"

namespace prismbot {
namespace mocap {
namespace natnet {
namespace {

const std::string kCaptures = std::string(PRISMBOT_TESTDATA_DIR) + "/natnet-3.0-motive-2.1/";

Bytes readFile(const std::string& name) {
  std::ifstream in(kCaptures + name, std::ios::binary);
  EXPECT_TRUE(in.good()) << kCaptures + name;
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

const Version kV3 = parseVersion("3.0");

TEST(NatNetCapture, ServerInfo) {
  const Bytes p = readFile("serverinfo_packet_v3.bin");
  const Header h = parseHeader(p.data(), p.size());
  EXPECT_EQ(h.id, kServerInfo);
  const ServerInfo s = parseServerInfo(p.data() + 4, h.payload_bytes);
  EXPECT_EQ(s.app_name, "Motive");
  EXPECT_EQ(s.app_version.str(), "2.1.0.0");
  EXPECT_EQ(s.natnet_version.str(), "3.0.0.0");
  EXPECT_EQ(s.clock_frequency, 3312787u);
  EXPECT_EQ(s.data_port, 1511);
  EXPECT_TRUE(s.multicast);
  EXPECT_EQ(s.multicast_group, (std::array<std::uint8_t, 4>{{239, 255, 42, 99}}));
  // Motive leaves stale bytes after the name's NUL; the encoder writes zeros
  // there, and everything else byte for byte.
  Bytes again = encodeServerInfo(s);
  ASSERT_EQ(again.size(), p.size());
  EXPECT_TRUE(std::equal(p.begin() + 4 + 256, p.end(), again.begin() + 4 + 256));
}

TEST(NatNetCapture, FrameOfData) {
  const Bytes p = readFile("mocapframe_packet_v3.bin");
  ASSERT_EQ(p.size(), 336u);
  const Header h = parseHeader(p.data(), p.size());
  EXPECT_EQ(h.id, kFrameOfData);
  const FrameOfData f = parseFrame(p.data() + 4, h.payload_bytes, kV3);
  EXPECT_EQ(f.frame, 162734);
  EXPECT_EQ(f.marker_sets, 0);
  ASSERT_EQ(f.rigid_bodies.size(), 1u);
  const RigidBody& b = f.rigid_bodies[0];
  EXPECT_EQ(b.id, 2);
  EXPECT_FLOAT_EQ(b.position[0], 0.1744466f);
  EXPECT_FLOAT_EQ(b.position[1], 1.4471314f);
  EXPECT_FLOAT_EQ(b.position[2], -0.7343040f);
  EXPECT_FLOAT_EQ(b.orientation[0], -0.05459423f);
  EXPECT_FLOAT_EQ(b.orientation[1], 0.5099482f);
  EXPECT_FLOAT_EQ(b.orientation[2], 0.04370357f);
  EXPECT_FLOAT_EQ(b.orientation[3], -0.8573577f);
  EXPECT_FLOAT_EQ(b.mean_error, 0.0005152203f);
  EXPECT_TRUE(b.tracking_valid);
  EXPECT_EQ(f.skeletons, 0);
  ASSERT_EQ(f.labeled_markers.size(), 6u);
  const LabeledMarker& m = f.labeled_markers.front();
  EXPECT_EQ(m.modelId(), 2);
  EXPECT_EQ(m.markerId(), 1);
  EXPECT_FLOAT_EQ(m.position[0], 0.1272162f);
  EXPECT_FLOAT_EQ(m.position[1], 1.5050275f);
  EXPECT_FLOAT_EQ(m.position[2], -0.8858284f);
  EXPECT_FLOAT_EQ(m.size, 0.02143982f);
  EXPECT_EQ(m.params, 10);
  EXPECT_FLOAT_EQ(m.residual, 0.0002074828f);
  EXPECT_EQ(f.labeled_markers.back().modelId(), 0);
  EXPECT_EQ(f.labeled_markers.back().markerId(), 50007);
  EXPECT_EQ(f.force_plates, 0);
  EXPECT_EQ(f.devices, 0);
  EXPECT_EQ(f.timecode, 0u);
  EXPECT_EQ(f.timecode_sub, 0u);
  EXPECT_NEAR(f.timestamp, 1356.1167, 1e-4);
  EXPECT_EQ(f.mid_exposure, 1416497730518u);
  EXPECT_EQ(f.data_received, 1416497745808u);
  EXPECT_EQ(f.transmit, 1416497748722u);
  EXPECT_EQ(f.params, 0);
}

TEST(NatNetCapture, OccludedFrameParses) {
  const Bytes p = readFile("mocapframe_packet_occluded_v3.bin");
  const Header h = parseHeader(p.data(), p.size());
  const FrameOfData f = parseFrame(p.data() + 4, h.payload_bytes, kV3);
  ASSERT_FALSE(f.rigid_bodies.empty());
}

TEST(NatNetCapture, ModelDefinitions) {
  const Bytes p = readFile("modeldef_packet_v3.bin");
  const Header h = parseHeader(p.data(), p.size());
  EXPECT_EQ(h.id, kModelDef);
  const ModelDefinitions d = parseModelDefinitions(p.data() + 4, h.payload_bytes, kV3);
  ASSERT_EQ(d.rigid_bodies.size(), 1u);
  const RigidBodyDescription& b = d.rigid_bodies[0];
  EXPECT_EQ(b.name, "RaceQuad");
  EXPECT_EQ(b.id, 2);
  EXPECT_EQ(b.parent_id, -1);
  EXPECT_EQ(b.offset, (std::array<float, 3>{{0, 0, 0}}));
  ASSERT_EQ(b.markers.size(), 5u);
  EXPECT_FLOAT_EQ(b.markers[0][0], 0.16115899f);
  EXPECT_FLOAT_EQ(b.markers[0][1], 0.0350516f);
  EXPECT_FLOAT_EQ(b.markers[0][2], -0.0321813f);
  ASSERT_EQ(d.marker_sets.size(), 2u);
  EXPECT_EQ(d.marker_sets[0].name, "RaceQuad");
  EXPECT_EQ(d.marker_sets[0].markers,
            (std::vector<std::string>{"Marker1", "Marker2", "Marker3", "Marker4", "Marker5"}));
  EXPECT_EQ(d.marker_sets[1].name, "all");
  EXPECT_EQ(d.marker_sets[1].markers.front(), "RaceQuad_1");
  EXPECT_EQ(d.marker_sets[1].markers.back(), "RaceQuad_5");
}

TEST(NatNetCapture, ClientRequests) {
  for (const auto& [file, id] :
       std::vector<std::pair<std::string, int>>{{"connect_packet_v3.bin", kConnect},
                                                {"discovery_packet_v3.bin", kDiscovery},
                                                {"requestmodeldef_packet_v3.bin", kRequestModelDef},
                                                {"echorequest_packet_v3.bin", kEchoRequest},
                                                {"echoresponse_packet_v3.bin", kEchoResponse}}) {
    const Bytes p = readFile(file);
    EXPECT_EQ(parseHeader(p.data(), p.size()).id, id) << file;
  }
  EXPECT_EQ(parseHeader(readFile("requestmodeldef_packet_v3.bin").data(), 4).payload_bytes, 0);
}

TEST(NatNetCapture, TrafficHas518FramesOfRaceQuad) {
  const std::vector<UdpDatagram> all = readPcapngUdp(kCaptures + "traffic.pcapng");
  int frames = 0, tracked = 0;
  for (const UdpDatagram& d : all) {
    if (d.payload.size() < 4) continue;
    const Header h = parseHeader(d.payload.data(), d.payload.size());
    if (h.id != kFrameOfData) continue;
    EXPECT_EQ(ipString(d.src_ip), "192.168.0.106");
    EXPECT_EQ(d.src_port, 1511);
    const FrameOfData f = parseFrame(d.payload.data() + 4, h.payload_bytes, kV3);
    ++frames;
    for (const RigidBody& b : f.rigid_bodies) tracked += b.id == 2 && b.tracking_valid;
  }
  EXPECT_EQ(frames, 518);
  EXPECT_EQ(tracked, 518);
}

}  // namespace
}  // namespace natnet
}  // namespace mocap
}  // namespace prismbot
