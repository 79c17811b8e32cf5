// The robot's side of the radio, read: a logging client for one robot (no
// ROS, no I/O). It resets the robot's logging, reads the TOC (or takes it from
// the cache, keyed by the firmware's TOC CRC), creates and starts the blocks
// the robot file names, and decodes their data packets to host time. The
// caller owns the link: it sends nextRequest() when there is one (the link
// shares its ticks with the motor packets) and hands every packet that came
// back in an ack payload to handle().
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "prismbot/common/log_sample.h"
#include "prismbot/common/logging.h"
#include "prismbot/radio/crtp_log.h"

namespace prismbot {
namespace radio {

// A table of contents: every variable the firmware can log.
struct LogToc {
  std::uint32_t crc = 0;
  std::vector<crtp_log::TocItem> items;
  const crtp_log::TocItem* find(const std::string& full_name) const;
};
// The cache: `dir`/<CRC as 8 hex digits>.toc, one "id type group.name" per
// line. load() returns nullopt when there is none (or it does not hold
// `count` items); save() creates `dir` and returns false, leaving nothing
// half-written, when it cannot write.
std::optional<LogToc> loadToc(const std::string& dir, std::uint32_t crc, int count);
bool saveToc(const std::string& dir, const LogToc& toc);

// The firmware's millisecond tick (24 bits, wrapping every 4.66 h) on the
// host's clock: the tick unwrapped, plus the offset that the least-delayed
// packet of the last `window` shows (a packet is never early; its delay on
// the air and in the queue varies).
class DeviceClock {
 public:
  explicit DeviceClock(int window = 200) : window_(window) {}
  // The host time (s) the robot stamped `tick_ms`, given when it was received.
  double toHost(std::uint32_t tick_ms, double received_s);

 private:
  int window_;
  bool started_ = false;
  std::uint32_t last_tick_ = 0;
  std::int64_t wraps_ = 0;
  std::vector<double> offsets_;  // received - device time, a ring
  std::size_t next_ = 0;
};

struct LogBlockSpec {
  std::string name;  // e.g. "imu"
  int period_ms = 10;
  std::vector<std::string> variables;  // "gyro.z", ...
};

using prismbot::LogSample;  // common/log_sample.h

struct LogClientConfig {
  std::vector<LogBlockSpec> blocks;
  std::string toc_cache_dir;  // "" for no cache
  double answer_timeout_s = 0.3;
  int tries = 10;  // requests sent before the client gives up
};
// Throws std::invalid_argument naming the block or variable at fault (an
// empty block, a period the firmware cannot take, more blocks than it has).
void validate(const LogClientConfig& c);

class LogClient {
 public:
  enum class State { Resetting, TocInfo, TocItems, Creating, Starting, Streaming, Failed };

  LogClient(LogClientConfig config, Logger log);
  // The request to send now: a new one, or the last again after
  // answer_timeout_s without its answer. nullopt: none due.
  std::optional<Bytes> nextRequest(double now_s);
  // A packet from the robot; the samples it held (none for any other packet).
  std::vector<LogSample> handle(const Bytes& packet, double now_s);

  State state() const { return state_; }
  static const char* toString(State s);
  const std::string& error() const { return error_; }  // why Failed
  bool tocFromCache() const { return toc_from_cache_; }
  const LogToc& toc() const { return toc_; }
  unsigned long malformed() const { return malformed_; }
  unsigned long unknownBlock() const { return unknown_block_; }
  unsigned long samples() const { return samples_; }

 private:
  struct Block {
    LogBlockSpec spec;
    std::uint8_t id = 0;
    std::vector<crtp_log::VarType> types;
    bool created = false, started = false;
  };
  // A request and the answer that settles it.
  enum class Awaits { Reset, TocInfo, TocItem, Create, Start };
  struct Request {
    Bytes bytes;
    Awaits awaits;
    int key;           // the TOC index or the block id
    std::string what;  // for the error when it is never answered
  };
  void fail(const std::string& why);
  bool awaiting(Awaits a, int key) const;
  void answered();
  void onTocInfo(const crtp_log::TocInfo& info);
  void onTocItem(const crtp_log::TocItem& item);
  void tocComplete();
  void onControl(const crtp_log::ControlAnswer& a);
  std::vector<LogSample> onData(const crtp_log::LogData& d, double now_s);

  const LogClientConfig config_;
  const Logger log_;
  State state_ = State::Resetting;
  std::string error_;
  LogToc toc_;
  int toc_count_ = 0;
  bool toc_from_cache_ = false;
  std::vector<Block> blocks_;
  std::vector<Request> pending_;  // not yet answered, in order; the first is in flight
  double sent_at_ = -1;
  int tries_ = 0;
  DeviceClock clock_;
  unsigned long malformed_ = 0, unknown_block_ = 0, samples_ = 0;
};

}  // namespace radio
}  // namespace prismbot
