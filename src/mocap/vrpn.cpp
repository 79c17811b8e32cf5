#include "prismbot/mocap/vrpn.h"

#include <cmath>
#include <cstring>

namespace prismbot {
namespace mocap {
namespace vrpn {

Bytes cookie() {
  const std::string text = "vrpn: ver. 07.35  0";
  Bytes b(kCookieSize, 0);
  std::memcpy(b.data(), text.data(), text.size());
  return b;
}

void checkCookie(const std::uint8_t* data, std::size_t size) {
  const std::string magic = "vrpn: ver. ";
  if (size < kCookieSize || std::memcmp(data, magic.data(), magic.size()) != 0) {
    throw ParseError("not a VRPN server (no 'vrpn: ver.' cookie)");
  }
  if (std::memcmp(data + magic.size(), "07", 2) != 0) {
    throw ParseError("VRPN major version " +
                     std::string(reinterpret_cast<const char*>(data) + magic.size(), 2) +
                     ", this client speaks 07");
  }
}

std::vector<Message> takeMessages(Bytes& buffer) {
  std::vector<Message> out;
  std::size_t pos = 0;
  while (buffer.size() - pos >= kHeaderSize) {
    ByteReader r(buffer.data() + pos, buffer.size() - pos, true);
    const std::uint32_t length = r.get<std::uint32_t>("message length");
    if (length < kHeaderSize || length > kMaxMessage) {
      throw ParseError("VRPN message length " + std::to_string(length));
    }
    const std::size_t payload = length - kHeaderSize;
    const std::size_t padded = (payload + 7) & ~std::size_t(7);
    if (buffer.size() - pos < kHeaderSize + padded) break;  // not all here yet
    Message m;
    m.sec = r.get<std::uint32_t>("tv_sec");
    m.usec = r.get<std::uint32_t>("tv_usec");
    m.sender = r.get<std::int32_t>("sender");
    m.type = r.get<std::int32_t>("type");
    m.sequence = r.get<std::uint32_t>("sequence");
    m.payload.assign(buffer.begin() + pos + kHeaderSize,
                     buffer.begin() + pos + kHeaderSize + payload);
    out.push_back(std::move(m));
    pos += kHeaderSize + padded;
  }
  buffer.erase(buffer.begin(), buffer.begin() + pos);
  return out;
}

Bytes encodeMessage(const Message& m) {
  ByteWriter w(true);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(kHeaderSize + m.payload.size()));
  w.put<std::uint32_t>(m.sec);
  w.put<std::uint32_t>(m.usec);
  w.put<std::int32_t>(m.sender);
  w.put<std::int32_t>(m.type);
  w.put<std::uint32_t>(m.sequence);
  w.bytes(m.payload);
  while (w.size() % 8 != 0) w.put<std::uint8_t>(0);
  return w.data();
}

Bytes encodeDescription(std::int32_t kind, std::int32_t id, const std::string& name, double time) {
  ByteWriter w(true);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(name.size() + 1));
  w.cstring(name);
  Message m;
  m.sec = static_cast<std::uint32_t>(time);
  m.usec = static_cast<std::uint32_t>(std::lround((time - m.sec) * 1e6)) % 1000000;
  m.sender = id;
  m.type = kind;
  m.payload = w.data();
  return encodeMessage(m);
}

std::string parseDescription(const Bytes& payload) {
  ByteReader r(payload.data(), payload.size(), true);
  const std::uint32_t n = r.get<std::uint32_t>("description name length");
  if (n == 0 || n > r.remaining()) throw ParseError("bad VRPN description name length");
  return r.fixedString(n, "description name");
}

TrackerPose parsePosQuat(const Bytes& payload) {
  ByteReader r(payload.data(), payload.size(), true);
  TrackerPose p;
  p.sensor = r.get<std::int32_t>("sensor");
  r.skip(4, "padding");
  for (double& x : p.position) x = r.get<double>("position");
  for (double& q : p.orientation) q = r.get<double>("quaternion");
  return p;
}

Bytes encodePosQuat(const TrackerPose& p) {
  ByteWriter w(true);
  w.put<std::int32_t>(p.sensor);
  w.put<std::int32_t>(0);
  for (double x : p.position) w.put<double>(x);
  for (double q : p.orientation) w.put<double>(q);
  return w.data();
}

}  // namespace vrpn
}  // namespace mocap
}  // namespace prismbot
