// NatNet, OptiTrack Motive's own stream (docs/protocols.md 4): the packets
// as plain structs, a parser for every version from 2.5 to 4.1+, and an
// encoder that writes the same packets (for the test server and round trips).
// No sockets, no ROS.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "prismbot/mocap/byte_reader.h"

namespace prismbot {
namespace mocap {
namespace natnet {

using Bytes = std::vector<std::uint8_t>;

enum MessageId : std::uint16_t {
  kConnect = 0,
  kServerInfo = 1,
  kRequest = 2,
  kResponse = 3,
  kRequestModelDef = 4,
  kModelDef = 5,
  kRequestFrameOfData = 6,
  kFrameOfData = 7,
  kMessageString = 8,
  kDisconnect = 9,
  kKeepAlive = 10,
  kEchoRequest = 12,
  kEchoResponse = 13,
  kDiscovery = 14,
  kUnrecognized = 100,
};

constexpr std::size_t kMaxPacket = 65507;  // the largest UDP payload over IPv4

struct Version {
  int major = 0, minor = 0, build = 0, revision = 0;
  bool atLeast(int maj, int min) const { return major > maj || (major == maj && minor >= min); }
  bool known() const { return major > 0; }
  std::string str() const;
};
// "3.1" or "4.1.0.0"; throws std::invalid_argument.
Version parseVersion(const std::string& text);
// The versions the parser is written for (and the encoder can write).
bool supported(const Version& v);

struct ServerInfo {
  std::string app_name;
  Version app_version;
  Version natnet_version;
  // 3.0 and later:
  std::uint64_t clock_frequency = 0;  // ticks per second of the frame timestamps
  std::uint16_t data_port = 0;
  bool multicast = false;
  std::array<std::uint8_t, 4> multicast_group{{0, 0, 0, 0}};
};

struct RigidBody {
  std::int32_t id = 0;
  std::array<float, 3> position{{0, 0, 0}};        // m, in Motive's axes
  std::array<float, 4> orientation{{0, 0, 0, 1}};  // qx, qy, qz, qw
  float mean_error = 0;                            // m (2.0+)
  bool tracking_valid = true;                      // params bit 0 (2.6+; always true before)
};

struct LabeledMarker {
  std::int32_t id = 0;  // model id << 16 | marker id
  std::array<float, 3> position{{0, 0, 0}};
  float size = 0;
  std::int16_t params = 0;
  float residual = 0;
  int modelId() const { return id >> 16; }
  int markerId() const { return id & 0xFFFF; }
};

struct FrameOfData {
  std::int32_t frame = 0;
  int marker_sets = 0;
  int unlabeled_markers = 0;
  std::vector<RigidBody> rigid_bodies;
  int skeletons = 0;
  int assets = 0;
  std::vector<LabeledMarker> labeled_markers;
  int force_plates = 0;
  int devices = 0;
  float software_latency = 0;  // before 3.0
  std::uint32_t timecode = 0, timecode_sub = 0;
  double timestamp = 0;  // s since Motive started
  // 3.0 and later, in ServerInfo::clock_frequency ticks:
  std::uint64_t mid_exposure = 0, data_received = 0, transmit = 0;
  // 4.1 and later:
  std::uint32_t precision_seconds = 0, precision_fraction = 0;
  std::int16_t params = 0;
  bool recording() const { return params & 0x01; }
  bool modelsChanged() const { return params & 0x02; }
};

struct RigidBodyDescription {
  std::string name;
  std::int32_t id = 0;
  std::int32_t parent_id = -1;
  std::array<float, 3> offset{{0, 0, 0}};
  std::vector<std::array<float, 3>> markers;  // 3.0+
  std::vector<std::int32_t> marker_labels;    // 3.0+
  std::vector<std::string> marker_names;      // 4.0+
};

struct MarkerSetDescription {
  std::string name;
  std::vector<std::string> markers;
};

struct ModelDefinitions {
  std::vector<RigidBodyDescription> rigid_bodies;
  std::vector<MarkerSetDescription> marker_sets;
  int skipped = 0;  // descriptions of other kinds (skeletons, cameras, ...)
};

struct Header {
  std::uint16_t id = 0;
  std::uint16_t payload_bytes = 0;
};

// The 4-byte header, checked against the datagram's length.
Header parseHeader(const std::uint8_t* data, std::size_t size);
ServerInfo parseServerInfo(const std::uint8_t* payload, std::size_t size);
FrameOfData parseFrame(const std::uint8_t* payload, std::size_t size, const Version& v);
ModelDefinitions parseModelDefinitions(const std::uint8_t* payload, std::size_t size,
                                       const Version& v);

// Whole packets, header included.
Bytes encodePacket(std::uint16_t id, const Bytes& payload);
Bytes encodeServerInfo(const ServerInfo& info);
Bytes encodeFrame(const FrameOfData& frame, const Version& v);
Bytes encodeModelDefinitions(const ModelDefinitions& defs, const Version& v);

}  // namespace natnet
}  // namespace mocap
}  // namespace prismbot
