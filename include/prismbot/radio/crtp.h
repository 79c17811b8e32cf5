// CRTP, the Crazyflie's packet protocol, and the packets the Prism bot needs
// (docs/protocols.md sections 1 and 2). Pure functions on bytes, no I/O.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace prismbot {
namespace radio {

using Bytes = std::vector<std::uint8_t>;

namespace crtp {

constexpr int kMaxPayload = 30;  // bytes after the header
constexpr int kPortParam = 2;
constexpr int kPortCommander = 3;
constexpr int kPortLink = 15;
constexpr int kParamChannelMisc = 3;  // set-by-name lives here

// port << 4 | link bits 11 | channel, as the reference client sends it.
std::uint8_t header(int port, int channel);
// A null packet: any header with (h & 0xF3) == 0xF3.
bool isNull(std::uint8_t header);

// The one-byte ping (0xFF) that polls an idle link.
Bytes ping();

// The NUL-terminated text at packet[i] (a TOC item's or a parameter's
// names): moves i past its NUL; false, i unchanged, when it has none.
bool readText(const Bytes& packet, std::size_t& i, std::string& out);

}  // namespace crtp

// The Prism bot firmware's motor packet: the legacy commander setpoint
// (float roll, pitch, yaw; uint16 thrust, little-endian) with M4's PWM in
// thrust and M1's in yaw as a float holding the integer (the thesis robot's
// left and right motors).
Bytes motorPacket(std::uint16_t m4, std::uint16_t m1);

// Stock Crazyflie firmware: one parameter set by name (port 2, channel 3):
// 0x00, "group\0name\0", type, value (little-endian). Throws
// std::invalid_argument when it would not fit in one packet.
enum class ParamType : std::uint8_t { UInt8 = 0x08, UInt16 = 0x09 };
Bytes paramSetByName(const std::string& group, const std::string& name, ParamType type,
                     std::uint32_t value);

// The firmware's answer to a set by name, in an ack payload (a CRTP packet:
// header of port 2, channel 3, then 0x00, "group\0name\0", result): result 0
// on success, else an error number (2: no such parameter, a firmware built
// without motorPowerSet). nullopt for any other packet.
struct ParamSetAnswer {
  std::string group, name;
  int result = 0;
};
std::optional<ParamSetAnswer> parseParamSetAnswer(const Bytes& packet);
// "no such parameter" and the like, for an error number of the answer.
std::string paramErrorName(int result);

// motorPowerSet packets for stock firmware; motor 1..4 is output M1..M4.
Bytes stockMotorsEnable(bool enable);
Bytes stockMotorPower(int motor, std::uint16_t pwm);

// Hex for logs and error messages: "3c 00 ...".
std::string toHex(const Bytes& bytes);

}  // namespace radio
}  // namespace prismbot
