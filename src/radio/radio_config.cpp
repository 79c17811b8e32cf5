#include "prismbot/radio/radio_config.h"

#include <cctype>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace prismbot {
namespace radio {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!s.empty() && s.back() == sep) parts.emplace_back();
  return parts;
}

int parseInt(const std::string& text, const std::string& what, const std::string& uri) {
  std::size_t used = 0;
  int value = -1;
  try {
    value = std::stoi(text, &used, 10);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size()) {
    throw std::invalid_argument("radio URI '" + uri + "': " + what + " '" + text +
                                "' is not a number");
  }
  return value;
}

[[noreturn]] void bad(const std::string& uri, const std::string& why) {
  throw std::invalid_argument("radio URI '" + uri + "': " + why +
                              " (expected radio://<dongle index>/<channel 0-125>/"
                              "<250K|1M|2M>[/<address, 10 hex digits>])");
}

}  // namespace

bool RadioSettings::operator==(const RadioSettings& o) const {
  return channel == o.channel && rate == o.rate && address == o.address && power == o.power &&
         retries == o.retries && ack_payload_bytes == o.ack_payload_bytes;
}

RadioUri parseRadioUri(const std::string& uri) {
  const std::string scheme = "radio://";
  if (uri.compare(0, scheme.size(), scheme) != 0) bad(uri, "must start with radio://");
  const std::vector<std::string> parts = split(uri.substr(scheme.size()), '/');
  if (parts.size() < 3 || parts.size() > 4) bad(uri, "needs 3 or 4 parts after radio://");
  RadioUri out;
  out.dongle_index = parseInt(parts[0], "dongle index", uri);
  if (out.dongle_index < 0 || out.dongle_index > 63) bad(uri, "dongle index must be 0..63");
  out.settings.channel = parseInt(parts[1], "channel", uri);
  if (out.settings.channel < 0 || out.settings.channel > 125) bad(uri, "channel must be 0..125");
  const std::string& rate = parts[2];
  if (rate == "250K") {
    out.settings.rate = DataRate::k250K;
  } else if (rate == "1M") {
    out.settings.rate = DataRate::k1M;
  } else if (rate == "2M") {
    out.settings.rate = DataRate::k2M;
  } else {
    bad(uri, "data rate '" + rate + "' is not 250K, 1M or 2M");
  }
  if (parts.size() == 4) {
    const std::string& hex = parts[3];
    if (hex.size() != 10) bad(uri, "address '" + hex + "' must be 10 hex digits (5 bytes)");
    for (int i = 0; i < 5; ++i) {
      unsigned value = 0;
      char trailing = 0;
      if (std::sscanf(hex.substr(2 * i, 2).c_str(), "%2x%c", &value, &trailing) != 1 ||
          !std::isxdigit(static_cast<unsigned char>(hex[2 * i])) ||
          !std::isxdigit(static_cast<unsigned char>(hex[2 * i + 1]))) {
        bad(uri, "address '" + hex + "' is not hexadecimal");
      }
      out.settings.address[i] = static_cast<std::uint8_t>(value);
    }
  }
  return out;
}

const char* toString(DataRate rate) {
  switch (rate) {
    case DataRate::k250K:
      return "250K";
    case DataRate::k1M:
      return "1M";
    case DataRate::k2M:
      return "2M";
  }
  return "?";
}

std::string addressHex(const RadioAddress& address) {
  char b[16];
  std::snprintf(b, sizeof b, "%02X%02X%02X%02X%02X", address[0], address[1], address[2], address[3],
                address[4]);
  return b;
}

std::string toString(const RadioUri& uri) {
  return "radio://" + std::to_string(uri.dongle_index) + "/" +
         std::to_string(uri.settings.channel) + "/" + toString(uri.settings.rate) + "/" +
         addressHex(uri.settings.address);
}

AckStatus decodeStatus(std::uint8_t status) {
  AckStatus s;
  s.acked = (status & 0x01) != 0;
  s.power_detector = (status & 0x02) != 0;
  s.retransmits = status >> 4;
  return s;
}

double firmwareVersion(std::uint16_t bcd_device) {
  char b[16];
  std::snprintf(b, sizeof b, "%x.%x", bcd_device >> 8, bcd_device & 0xFF);
  return std::stod(b);
}

}  // namespace radio
}  // namespace prismbot
