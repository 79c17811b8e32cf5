// What a Crazyradio link is set to: parsed from the ecosystem's URIs
// radio://<dongle index>/<channel>/<250K|1M|2M>[/<hex address>], and the
// status byte the dongle puts in front of every reply (docs/protocols.md 3).
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace prismbot {
namespace radio {

enum class DataRate : std::uint8_t { k250K = 0, k1M = 1, k2M = 2 };
using RadioAddress = std::array<std::uint8_t, 5>;

// The nRF24 settings one robot needs; the dongle switches between them when
// robots share it.
struct RadioSettings {
  int channel = 80;  // 0..125 (2400 + channel MHz)
  DataRate rate = DataRate::k2M;
  RadioAddress address{{0xE7, 0xE7, 0xE7, 0xE7, 0xE7}};
  int power = 3;               // 0..3 = -18, -12, -6, 0 dBm
  int retries = 3;             // auto-retransmit count (ARC) 0..15
  int ack_payload_bytes = 32;  // ARD = 0x80 + n: wait for an ack payload of n bytes
  bool operator==(const RadioSettings& o) const;
  bool operator!=(const RadioSettings& o) const { return !(*this == o); }
};

struct RadioUri {
  int dongle_index = 0;
  RadioSettings settings;
};

// Throws std::invalid_argument naming the part of the URI that is wrong.
RadioUri parseRadioUri(const std::string& uri);
std::string toString(const RadioUri& uri);
std::string addressHex(const RadioAddress& address);
const char* toString(DataRate rate);

// Reply byte 0: bit 0 ack received, bit 1 power detector, bits 4-7 retransmits.
struct AckStatus {
  bool acked = false;
  bool power_detector = false;
  int retransmits = 0;
};
AckStatus decodeStatus(std::uint8_t status);

// Firmware version from bcdDevice the way the reference client reads it
// (0x9955 -> 99.55); the driver needs at least 0.3.
double firmwareVersion(std::uint16_t bcd_device);
constexpr double kMinFirmwareVersion = 0.3;

}  // namespace radio
}  // namespace prismbot
