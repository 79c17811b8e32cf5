#include "prismbot/radio/crtp_log.h"

#include <cmath>
#include <cstring>

namespace prismbot {
namespace radio {
namespace crtp_log {
namespace {

// The TOC commands of version 2 (16-bit ids), log.c's CMD_GET_ITEM_V2 and
// CMD_GET_INFO_V2.
constexpr std::uint8_t kTocItemV2 = 2;
constexpr std::uint8_t kTocInfoV2 = 3;

std::uint8_t fetchByte(VarType t) {
  // The fetch type in the low nibble, the stored type in the high one: the
  // driver fetches every variable as it is stored.
  const auto v = static_cast<std::uint8_t>(t);
  return static_cast<std::uint8_t>(v | (v << 4));
}

Bytes control(ControlCommand c, std::uint8_t block) {
  return Bytes{crtp::header(kPort, kChannelControl), static_cast<std::uint8_t>(c), block};
}

bool isChannel(const Bytes& p, int channel) {
  return !p.empty() && (p[0] >> 4) == kPort && (p[0] & 0x03) == channel;
}

std::uint32_t le(const Bytes& p, std::size_t at, int size) {
  std::uint32_t v = 0;
  for (int i = 0; i < size; ++i) v |= static_cast<std::uint32_t>(p[at + i]) << (8 * i);
  return v;
}

bool knownType(std::uint8_t low) { return low >= 1 && low <= 8; }

// IEEE-754 half precision (the firmware's FP16) to double.
double half(std::uint16_t h) {
  const int sign = (h >> 15) ? -1 : 1;
  const int exponent = (h >> 10) & 0x1F;
  const int mantissa = h & 0x3FF;
  if (exponent == 0) return sign * std::ldexp(mantissa, -24);
  if (exponent == 31) return mantissa ? std::nan("") : sign * HUGE_VAL;
  return sign * std::ldexp(mantissa + 1024, exponent - 25);
}

}  // namespace

int sizeOf(VarType t) {
  switch (t) {
    case VarType::UInt8:
    case VarType::Int8:
      return 1;
    case VarType::UInt16:
    case VarType::Int16:
    case VarType::FP16:
      return 2;
    case VarType::UInt32:
    case VarType::Int32:
    case VarType::Float:
      return 4;
  }
  return 0;
}

const char* typeName(VarType t) {
  switch (t) {
    case VarType::UInt8:
      return "uint8_t";
    case VarType::UInt16:
      return "uint16_t";
    case VarType::UInt32:
      return "uint32_t";
    case VarType::Int8:
      return "int8_t";
    case VarType::Int16:
      return "int16_t";
    case VarType::Int32:
      return "int32_t";
    case VarType::Float:
      return "float";
    case VarType::FP16:
      return "FP16";
  }
  return "?";
}

Bytes resetRequest() {
  // The command alone (the firmware's answer repeats whatever byte its packet
  // buffer held after it: only the command is read back).
  return Bytes{crtp::header(kPort, kChannelControl),
               static_cast<std::uint8_t>(ControlCommand::Reset)};
}

Bytes tocInfoRequest() { return Bytes{crtp::header(kPort, kChannelToc), kTocInfoV2}; }

Bytes tocItemRequest(std::uint16_t index) {
  return Bytes{crtp::header(kPort, kChannelToc), kTocItemV2,
               static_cast<std::uint8_t>(index & 0xFF), static_cast<std::uint8_t>(index >> 8)};
}

std::vector<Bytes> createBlockRequests(std::uint8_t block, const std::vector<BlockVariable>& vars) {
  if (vars.empty()) throw std::invalid_argument("a log block needs at least one variable");
  int bytes = 0;
  for (const auto& v : vars) bytes += sizeOf(v.type);
  if (bytes > kMaxBlockBytes) {
    throw std::invalid_argument("a log block holds at most " + std::to_string(kMaxBlockBytes) +
                                " bytes of variables, these need " + std::to_string(bytes));
  }
  // cflib's LogConfig.create: [command, block], then per variable its type
  // byte and, while two more bytes fit in the packet, its id (LE). A variable
  // whose id does not fit leaves its type byte at the packet's end (the
  // firmware reads whole 3-byte settings only) and starts the append packet.
  std::vector<Bytes> out;
  auto command = ControlCommand::CreateBlockV2;
  std::size_t next = 0;
  while (next < vars.size()) {
    Bytes p = control(command, block);
    for (; next < vars.size(); ++next) {
      p.push_back(fetchByte(vars[next].type));
      if (static_cast<int>(p.size()) - 1 + 2 > crtp::kMaxPayload) break;
      p.push_back(static_cast<std::uint8_t>(vars[next].toc_id & 0xFF));
      p.push_back(static_cast<std::uint8_t>(vars[next].toc_id >> 8));
    }
    out.push_back(p);
    command = ControlCommand::AppendBlockV2;
  }
  return out;
}

Bytes startBlockRequest(std::uint8_t block, int period_ms) {
  const int units = period_ms / kPeriodUnitMs;  // cflib: int(period_in_ms / 10)
  if (units < 1 || units > 254) {
    throw std::invalid_argument("a log block's period must be 10..2540 ms, not " +
                                std::to_string(period_ms));
  }
  Bytes p = control(ControlCommand::StartBlock, block);
  p.push_back(static_cast<std::uint8_t>(units));
  return p;
}

Bytes stopBlockRequest(std::uint8_t block) { return control(ControlCommand::StopBlock, block); }

Bytes deleteBlockRequest(std::uint8_t block) { return control(ControlCommand::DeleteBlock, block); }

bool isLogPort(const Bytes& packet) { return !packet.empty() && (packet[0] >> 4) == kPort; }

std::optional<TocInfo> parseTocInfo(const Bytes& p) {
  if (!isChannel(p, kChannelToc) || p.size() < 2 || p[1] != kTocInfoV2) return std::nullopt;
  if (p.size() < 8) throw MalformedPacket("log TOC info of " + std::to_string(p.size()) + " bytes");
  TocInfo info;
  info.count = static_cast<std::uint16_t>(le(p, 2, 2));
  info.crc = le(p, 4, 4);
  info.max_blocks = p.size() > 8 ? p[8] : 0;
  info.max_ops = p.size() > 9 ? p[9] : 0;
  return info;
}

std::optional<TocItem> parseTocItem(const Bytes& p) {
  if (!isChannel(p, kChannelToc) || p.size() < 2 || p[1] != kTocItemV2) return std::nullopt;
  if (p.size() == 2) return std::nullopt;  // the firmware's "index out of range"
  if (p.size() < 7) throw MalformedPacket("log TOC item of " + std::to_string(p.size()) + " bytes");
  TocItem item;
  item.id = static_cast<std::uint16_t>(le(p, 2, 2));
  const std::uint8_t type = p[4] & 0x0F;
  if (!knownType(type)) {
    throw MalformedPacket("log TOC item " + std::to_string(item.id) + " has type " +
                          std::to_string(type));
  }
  item.type = static_cast<VarType>(type);
  std::size_t i = 5;
  if (!crtp::readText(p, i, item.group) || !crtp::readText(p, i, item.name)) {
    throw MalformedPacket("log TOC item " + std::to_string(item.id) + ": names not terminated");
  }
  return item;
}

std::optional<ControlAnswer> parseControlAnswer(const Bytes& p) {
  if (!isChannel(p, kChannelControl)) return std::nullopt;
  if (p.size() < 4)
    throw MalformedPacket("log control answer of " + std::to_string(p.size()) + " bytes");
  if (p[1] > static_cast<std::uint8_t>(ControlCommand::AppendBlockV2)) {
    throw MalformedPacket("log control answer to command " + std::to_string(p[1]));
  }
  ControlAnswer a;
  a.command = static_cast<ControlCommand>(p[1]);
  a.block = p[2];
  a.result = p[3];
  return a;
}

std::string resultName(int result) {
  // The firmware's errno values (newlib), named as cflib's Log._err_codes.
  switch (result) {
    case 0:
      return "ok";
    case 12:
      return "no more memory available";
    case 8:
      return "command not found";
    case 2:
      return "no such block id";
    case 7:
      return "block too large";
    case 17:
      return "block already exists";
    default:
      return "error " + std::to_string(result);
  }
}

std::optional<LogData> parseLogData(const Bytes& p) {
  if (!isChannel(p, kChannelData)) return std::nullopt;
  if (p.size() < 5) throw MalformedPacket("log data of " + std::to_string(p.size()) + " bytes");
  LogData d;
  d.block = p[1];
  d.timestamp_ms = le(p, 2, 3);
  d.values.assign(p.begin() + 5, p.end());
  return d;
}

std::vector<double> decodeValues(const Bytes& values, const std::vector<VarType>& types) {
  std::vector<double> out;
  out.reserve(types.size());
  std::size_t at = 0;
  for (VarType t : types) {
    const int n = sizeOf(t);
    if (at + n > values.size()) {
      throw MalformedPacket("log data of " + std::to_string(values.size()) +
                            " value bytes for a block of " + std::to_string(types.size()) +
                            " variables");
    }
    const std::uint32_t raw = le(values, at, n);
    switch (t) {
      case VarType::UInt8:
      case VarType::UInt16:
      case VarType::UInt32:
        out.push_back(static_cast<double>(raw));
        break;
      case VarType::Int8:
        out.push_back(static_cast<std::int8_t>(raw));
        break;
      case VarType::Int16:
        out.push_back(static_cast<std::int16_t>(raw));
        break;
      case VarType::Int32:
        out.push_back(static_cast<std::int32_t>(raw));
        break;
      case VarType::Float: {
        float f;
        std::memcpy(&f, &raw, sizeof f);
        out.push_back(f);
        break;
      }
      case VarType::FP16:
        out.push_back(half(static_cast<std::uint16_t>(raw)));
        break;
    }
    at += n;
  }
  return out;
}

}  // namespace crtp_log
}  // namespace radio
}  // namespace prismbot
