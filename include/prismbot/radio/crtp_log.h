// CRTP's logging port (port 5) as the Crazyflie firmware (src/modules/src/
// log.c) and cflib (cflib/crazyflie/log.py, toc.py) define it, version 2
// (16-bit TOC ids): the requests a client sends, the firmware's answers, and
// the data packets of a started block. Pure functions on bytes, no I/O; the
// bytes are tested against cflib's own (test/data/crtp_log_vectors.json).
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "prismbot/radio/crtp.h"

namespace prismbot {
namespace radio {
namespace crtp_log {

constexpr int kPort = 5;
constexpr int kChannelToc = 0;
constexpr int kChannelControl = 1;
constexpr int kChannelData = 2;
// A block's data after its id and 3-byte timestamp (cflib's LogConfig.MAX_LEN).
constexpr int kMaxBlockBytes = 26;
// cflib sends the period in tens of ms, one byte, 1..254.
constexpr int kPeriodUnitMs = 10;

// The firmware's variable types (the low nibble of a TOC item's type byte).
enum class VarType : std::uint8_t {
  UInt8 = 1,
  UInt16 = 2,
  UInt32 = 3,
  Int8 = 4,
  Int16 = 5,
  Int32 = 6,
  Float = 7,
  FP16 = 8
};
int sizeOf(VarType t);
// "float", "uint16_t", ...: cflib's names.
const char* typeName(VarType t);

// A malformed answer of the logging port (its header says it is one, its
// bytes do not fit): the caller counts it and drops it.
struct MalformedPacket : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// --- requests (each a whole CRTP packet: header byte, then data) ---
Bytes resetRequest();
Bytes tocInfoRequest();
Bytes tocItemRequest(std::uint16_t index);
struct BlockVariable {
  std::uint16_t toc_id;
  VarType type;  // fetched and stored as this
};
// A block's create packet, then append packets while the variables do not
// fit, split exactly as cflib splits them. Throws std::invalid_argument when
// the block's data would exceed kMaxBlockBytes or it has no variables.
std::vector<Bytes> createBlockRequests(std::uint8_t block, const std::vector<BlockVariable>& vars);
// Throws std::invalid_argument for a period outside 10..2540 ms.
Bytes startBlockRequest(std::uint8_t block, int period_ms);
Bytes stopBlockRequest(std::uint8_t block);
Bytes deleteBlockRequest(std::uint8_t block);

// --- answers (nullopt: a packet of another port or channel) ---
bool isLogPort(const Bytes& packet);
struct TocInfo {
  std::uint16_t count = 0;
  std::uint32_t crc = 0;  // the firmware's CRC32 of its TOC: the cache's key
  int max_blocks = 0, max_ops = 0;
};
std::optional<TocInfo> parseTocInfo(const Bytes& packet);
struct TocItem {
  std::uint16_t id = 0;
  VarType type = VarType::UInt8;
  std::string group, name;
  std::string fullName() const { return group + "." + name; }
};
// nullopt also for the firmware's "index out of range" answer (the command alone).
std::optional<TocItem> parseTocItem(const Bytes& packet);
enum class ControlCommand : std::uint8_t {
  CreateBlock = 0,
  AppendBlock = 1,
  DeleteBlock = 2,
  StartBlock = 3,
  StopBlock = 4,
  Reset = 5,
  CreateBlockV2 = 6,
  AppendBlockV2 = 7
};
struct ControlAnswer {
  ControlCommand command = ControlCommand::Reset;
  std::uint8_t block = 0;
  int result = 0;  // 0, or the firmware's errno
};
std::optional<ControlAnswer> parseControlAnswer(const Bytes& packet);
// "no more memory", "no such block", ...: the firmware's errno, as cflib names them.
std::string resultName(int result);
struct LogData {
  std::uint8_t block = 0;
  std::uint32_t timestamp_ms = 0;  // the firmware's tick count, 24 bits
  Bytes values;                    // the variables, packed in the block's order
};
std::optional<LogData> parseLogData(const Bytes& packet);
// The values of a block's data, in its variables' order. Throws
// MalformedPacket when the bytes are fewer than the types need.
std::vector<double> decodeValues(const Bytes& values, const std::vector<VarType>& types);

}  // namespace crtp_log
}  // namespace radio
}  // namespace prismbot
