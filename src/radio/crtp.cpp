#include "prismbot/radio/crtp.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace prismbot {
namespace radio {
namespace {

void appendLe(Bytes& out, std::uint32_t value, int size) {
  for (int i = 0; i < size; ++i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

void appendFloat(Bytes& out, float value) {
  static_assert(sizeof(float) == 4, "CRTP floats are IEEE-754 single precision");
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  appendLe(out, bits, 4);
}

}  // namespace

namespace crtp {

std::uint8_t header(int port, int channel) {
  if (port < 0 || port > 15) throw std::invalid_argument("CRTP port must be 0..15");
  if (channel < 0 || channel > 3) throw std::invalid_argument("CRTP channel must be 0..3");
  return static_cast<std::uint8_t>((port << 4) | 0x0C | channel);
}

bool isNull(std::uint8_t h) { return (h & 0xF3) == 0xF3; }

Bytes ping() { return Bytes{0xFF}; }

bool readText(const Bytes& packet, std::size_t& i, std::string& out) {
  std::size_t end = i;
  while (end < packet.size() && packet[end] != 0) ++end;
  if (end >= packet.size()) return false;
  out.assign(packet.begin() + static_cast<long>(i), packet.begin() + static_cast<long>(end));
  i = end + 1;
  return true;
}

}  // namespace crtp

Bytes motorPacket(std::uint16_t left, std::uint16_t right) {
  Bytes p{crtp::header(crtp::kPortCommander, 0)};
  appendFloat(p, 0.0f);                       // roll: ignored by the Prism firmware
  appendFloat(p, 0.0f);                       // pitch: ignored
  appendFloat(p, static_cast<float>(right));  // yaw carries the right PWM
  appendLe(p, left, 2);                       // thrust carries the left PWM
  return p;
}

Bytes paramSetByName(const std::string& group, const std::string& name, ParamType type,
                     std::uint32_t value) {
  Bytes p{crtp::header(crtp::kPortParam, crtp::kParamChannelMisc), 0x00};
  p.insert(p.end(), group.begin(), group.end());
  p.push_back(0);
  p.insert(p.end(), name.begin(), name.end());
  p.push_back(0);
  p.push_back(static_cast<std::uint8_t>(type));
  appendLe(p, value, type == ParamType::UInt8 ? 1 : 2);
  if (static_cast<int>(p.size()) - 1 > crtp::kMaxPayload) {
    throw std::invalid_argument("parameter " + group + "." + name + " does not fit in one packet");
  }
  return p;
}

std::optional<ParamSetAnswer> parseParamSetAnswer(const Bytes& packet) {
  // Header: port in the high nibble, channel in the low two bits (the link
  // bits between may be anything on the downlink).
  if (packet.size() < 2 || (packet[0] >> 4) != crtp::kPortParam ||
      (packet[0] & 0x03) != crtp::kParamChannelMisc || packet[1] != 0x00) {
    return std::nullopt;
  }
  ParamSetAnswer a;
  std::size_t i = 2;
  if (!crtp::readText(packet, i, a.group) || !crtp::readText(packet, i, a.name) ||
      i >= packet.size()) {
    return std::nullopt;
  }
  a.result = packet[i];
  return a;
}

std::string paramErrorName(int result) {
  switch (result) {
    case 0:
      return "ok";
    case 2:
      return "no such parameter";
    case 1:
      return "not permitted";
    case 22:
      return "invalid argument (a wrong type)";
    case 30:
      return "read-only";
    default:
      return "error " + std::to_string(result);
  }
}

Bytes stockMotorsEnable(bool enable) {
  return paramSetByName("motorPowerSet", "enable", ParamType::UInt8, enable ? 1 : 0);
}

Bytes stockMotorPower(int motor, std::uint16_t pwm) {
  if (motor < 1 || motor > 4) throw std::invalid_argument("Crazyflie motors are m1..m4");
  return paramSetByName("motorPowerSet", "m" + std::to_string(motor), ParamType::UInt16, pwm);
}

std::string toHex(const Bytes& bytes) {
  std::string s;
  char b[4];
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::snprintf(b, sizeof b, "%02x", bytes[i]);
    if (i) s += ' ';
    s += b;
  }
  return s;
}

}  // namespace radio
}  // namespace prismbot
