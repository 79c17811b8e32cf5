// VRPN, the stream the thesis used (Motive's VRPN server, port 3883;
// docs/protocols.md 5): the cookie, message framing, descriptions and the
// tracker's Pos_Quat message, big-endian. No sockets, no ROS.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "prismbot/mocap/byte_reader.h"

namespace prismbot {
namespace mocap {
namespace vrpn {

using Bytes = std::vector<std::uint8_t>;

constexpr std::int32_t kSenderDescription = -1;
constexpr std::int32_t kTypeDescription = -2;
constexpr std::int32_t kUdpDescription = -3;
constexpr std::int32_t kLogDescription = -4;
constexpr std::int32_t kDisconnect = -5;
constexpr const char* kPosQuatType = "vrpn_Tracker Pos_Quat";
constexpr std::size_t kCookieSize = 24;
constexpr std::size_t kHeaderSize = 24;
constexpr std::uint32_t kMaxMessage = 1 << 20;  // far above any tracker message

// "vrpn: ver. 07.35  0" (log mode 0), NUL-padded to 24 bytes.
Bytes cookie();
// Throws ParseError unless it is a VRPN cookie of major version 07.
void checkCookie(const std::uint8_t* data, std::size_t size);

struct Message {
  std::uint32_t sec = 0, usec = 0;
  std::int32_t sender = 0, type = 0;
  std::uint32_t sequence = 0;
  Bytes payload;
  double time() const { return sec + 1e-6 * usec; }
};

// Removes every complete message from the front of a TCP stream buffer.
// Throws ParseError on a length that cannot be a message.
std::vector<Message> takeMessages(Bytes& buffer);
Bytes encodeMessage(const Message& m);
// A sender (kSenderDescription) or type (kTypeDescription) naming `id`.
Bytes encodeDescription(std::int32_t kind, std::int32_t id, const std::string& name, double time);
std::string parseDescription(const Bytes& payload);

struct TrackerPose {
  std::int32_t sensor = 0;
  std::array<double, 3> position{{0, 0, 0}};
  std::array<double, 4> orientation{{0, 0, 0, 1}};  // x, y, z, w
};
TrackerPose parsePosQuat(const Bytes& payload);
Bytes encodePosQuat(const TrackerPose& p);

}  // namespace vrpn
}  // namespace mocap
}  // namespace prismbot
