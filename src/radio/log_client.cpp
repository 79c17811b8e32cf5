#include "prismbot/radio/log_client.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <stdexcept>

#include "prismbot/common/home_dir.h"
#include "prismbot/common/param_table.h"

namespace prismbot {
namespace radio {
namespace {

constexpr int kMaxBlocks = 16;  // the firmware's LOG_MAX_BLOCKS
// "block already exists": as good as created (cflib takes it so too).
constexpr int kExists = 17;

std::string cachePath(const std::string& dir, std::uint32_t crc) {
  char name[16];
  std::snprintf(name, sizeof name, "%08X.toc", crc);
  return dir + "/" + name;
}

}  // namespace

const crtp_log::TocItem* LogToc::find(const std::string& full_name) const {
  for (const auto& item : items) {
    if (item.fullName() == full_name) return &item;
  }
  return nullptr;
}

std::optional<LogToc> loadToc(const std::string& dir, std::uint32_t crc, int count) {
  if (dir.empty()) return std::nullopt;
  std::ifstream in(cachePath(dir, crc));
  if (!in) return std::nullopt;
  LogToc toc;
  toc.crc = crc;
  int id, type;
  std::string full;
  while (in >> id >> type >> full) {
    const auto dot = full.find('.');
    if (dot == std::string::npos || type < 1 || type > 8 || id < 0 || id > 0xFFFF) {
      return std::nullopt;
    }
    crtp_log::TocItem item;
    item.id = static_cast<std::uint16_t>(id);
    item.type = static_cast<crtp_log::VarType>(type);
    item.group = full.substr(0, dot);
    item.name = full.substr(dot + 1);
    toc.items.push_back(item);
  }
  if (static_cast<int>(toc.items.size()) != count) return std::nullopt;
  return toc;
}

bool saveToc(const std::string& dir, const LogToc& toc) {
  if (dir.empty() || !makeDirs(dir)) return false;
  const std::string path = cachePath(dir, toc.crc);
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp);
    for (const auto& item : toc.items) {
      out << item.id << ' ' << static_cast<int>(item.type) << ' ' << item.fullName() << '\n';
    }
    if (!out) {
      std::remove(tmp.c_str());
      return false;
    }
  }
  return std::rename(tmp.c_str(), path.c_str()) == 0;
}

double DeviceClock::toHost(std::uint32_t tick_ms, double received_s) {
  constexpr std::uint32_t kWrap = 1u << 24;
  tick_ms &= kWrap - 1;
  if (started_ && tick_ms < last_tick_ && last_tick_ - tick_ms > kWrap / 2) ++wraps_;
  // A packet a little older than the last (reordered) does not unwrap back.
  if (!started_ || tick_ms > last_tick_ || last_tick_ - tick_ms > kWrap / 2) last_tick_ = tick_ms;
  started_ = true;
  const double device_s = (static_cast<double>(wraps_) * kWrap + tick_ms) / 1000.0;
  const double offset = received_s - device_s;
  if (static_cast<int>(offsets_.size()) < window_) {
    offsets_.push_back(offset);
  } else {
    offsets_[next_] = offset;
    next_ = (next_ + 1) % offsets_.size();
  }
  return device_s + *std::min_element(offsets_.begin(), offsets_.end());
}

void validate(const LogClientConfig& c) {
  if (static_cast<int>(c.blocks.size()) > kMaxBlocks) {
    throw std::invalid_argument("log blocks: at most " + std::to_string(kMaxBlocks) +
                                " (the firmware's), not " + std::to_string(c.blocks.size()));
  }
  std::set<std::string> names;
  for (const auto& b : c.blocks) {
    if (b.name.empty()) throw std::invalid_argument("log blocks: a block without a name");
    if (!names.insert(b.name).second) {
      throw std::invalid_argument("log blocks: two blocks named " + b.name);
    }
    if (b.variables.empty()) throw std::invalid_argument("log block " + b.name + ": no variables");
    for (const auto& v : b.variables) {
      const auto dot = v.find('.');
      if (dot == std::string::npos || dot == 0 || dot + 1 == v.size()) {
        throw std::invalid_argument("log block " + b.name + ": variable '" + v +
                                    "' is not group.name");
      }
    }
    if (b.period_ms < crtp_log::kPeriodUnitMs || b.period_ms > 254 * crtp_log::kPeriodUnitMs ||
        b.period_ms % crtp_log::kPeriodUnitMs != 0) {
      throw std::invalid_argument("log block " + b.name + ": period_ms must be a multiple of 10 " +
                                  "from 10 to 2540, not " + std::to_string(b.period_ms));
    }
  }
  if (c.answer_timeout_s <= 0 || c.tries < 1) {
    throw std::invalid_argument("log client: answer_timeout_s > 0 and tries >= 1");
  }
}

LogClient::LogClient(LogClientConfig config, Logger log)
    : config_(std::move(config)), log_(std::move(log)) {
  validate(config_);
  for (std::size_t i = 0; i < config_.blocks.size(); ++i) {
    Block b;
    b.spec = config_.blocks[i];
    b.id = static_cast<std::uint8_t>(i + 1);
    blocks_.push_back(b);
  }
  pending_.push_back({crtp_log::resetRequest(), Awaits::Reset, 0, "the logging reset"});
}

const char* LogClient::toString(State s) {
  switch (s) {
    case State::Resetting:
      return "resetting";
    case State::TocInfo:
      return "reading the TOC's size";
    case State::TocItems:
      return "reading the TOC";
    case State::Creating:
      return "creating blocks";
    case State::Starting:
      return "starting blocks";
    case State::Streaming:
      return "streaming";
    case State::Failed:
      return "failed";
  }
  return "?";
}

void LogClient::fail(const std::string& why) {
  state_ = State::Failed;
  error_ = why;
  pending_.clear();
  logTo(log_, LogLevel::Error, "logging: " + why);
}

std::optional<Bytes> LogClient::nextRequest(double now_s) {
  if (state_ == State::Failed || pending_.empty()) return std::nullopt;
  if (sent_at_ >= 0 && now_s - sent_at_ < config_.answer_timeout_s) return std::nullopt;
  if (tries_ >= config_.tries) {
    fail("no answer to " + pending_.front().what + " after " + std::to_string(tries_) +
         " tries: is the robot running a firmware with logging?");
    return std::nullopt;
  }
  ++tries_;
  sent_at_ = now_s;
  return pending_.front().bytes;
}

bool LogClient::awaiting(Awaits a, int key) const {
  return !pending_.empty() && pending_.front().awaits == a && pending_.front().key == key;
}

void LogClient::answered() {
  pending_.erase(pending_.begin());
  sent_at_ = -1;
  tries_ = 0;
}

std::vector<LogSample> LogClient::handle(const Bytes& packet, double now_s) {
  if (!crtp_log::isLogPort(packet)) return {};
  try {
    if (auto d = crtp_log::parseLogData(packet)) return onData(*d, now_s);
    if (auto info = crtp_log::parseTocInfo(packet)) {
      onTocInfo(*info);
    } else if (auto item = crtp_log::parseTocItem(packet)) {
      onTocItem(*item);
    } else if (auto a = crtp_log::parseControlAnswer(packet)) {
      onControl(*a);
    }
  } catch (const crtp_log::MalformedPacket& e) {
    ++malformed_;
    logTo(log_, LogLevel::Debug, std::string("logging: dropped ") + e.what());
  }
  return {};
}

void LogClient::onTocInfo(const crtp_log::TocInfo& info) {
  if (!awaiting(Awaits::TocInfo, 0)) return;
  answered();
  toc_.crc = info.crc;
  toc_count_ = info.count;
  if (auto cached = loadToc(config_.toc_cache_dir, info.crc, info.count)) {
    toc_ = *cached;
    toc_from_cache_ = true;
    tocComplete();
    return;
  }
  state_ = State::TocItems;
  for (int i = 0; i < toc_count_; ++i) {
    pending_.push_back({crtp_log::tocItemRequest(static_cast<std::uint16_t>(i)), Awaits::TocItem, i,
                        "TOC item " + std::to_string(i)});
  }
  if (toc_count_ == 0) tocComplete();
}

void LogClient::onTocItem(const crtp_log::TocItem& item) {
  if (!awaiting(Awaits::TocItem, item.id)) return;
  answered();
  toc_.items.push_back(item);
  if (static_cast<int>(toc_.items.size()) < toc_count_) return;
  if (!config_.toc_cache_dir.empty() && !saveToc(config_.toc_cache_dir, toc_)) {
    logTo(log_, LogLevel::Warn,
          "logging: cannot write the TOC cache in " + config_.toc_cache_dir +
              " (the next start reads it again)");
  }
  tocComplete();
}

void LogClient::tocComplete() {
  logTo(log_, LogLevel::Info,
        "logging: TOC of " + std::to_string(toc_.items.size()) + " variables" +
            (toc_from_cache_ ? " (cached)" : ""));
  std::vector<Request> creates, starts;
  for (auto& b : blocks_) {
    std::vector<crtp_log::BlockVariable> vars;
    for (const auto& name : b.spec.variables) {
      const auto* item = toc_.find(name);
      if (!item) {
        std::vector<std::string> names;
        for (const auto& it : toc_.items) names.push_back(it.fullName());
        const std::string near = nearestName(name, names);
        fail("log block " + b.spec.name + ": the robot has no variable '" + name +
             "' (its TOC has " + std::to_string(toc_.items.size()) +
             (near.empty() ? "" : "; nearest: " + near) + ")");
        return;
      }
      vars.push_back({item->id, item->type});
      b.types.push_back(item->type);
    }
    try {
      for (auto& bytes : crtp_log::createBlockRequests(b.id, vars)) {
        creates.push_back(
            {bytes, Awaits::Create, b.id, "log block " + b.spec.name + "'s creation"});
      }
      starts.push_back({crtp_log::startBlockRequest(b.id, b.spec.period_ms), Awaits::Start, b.id,
                        "log block " + b.spec.name + "'s start"});
    } catch (const std::invalid_argument& e) {
      fail("log block " + b.spec.name + ": " + e.what());
      return;
    }
  }
  pending_.insert(pending_.end(), creates.begin(), creates.end());
  pending_.insert(pending_.end(), starts.begin(), starts.end());
  state_ = blocks_.empty() ? State::Streaming : State::Creating;
}

void LogClient::onControl(const crtp_log::ControlAnswer& a) {
  using C = crtp_log::ControlCommand;
  if (a.command == C::Reset) {
    if (!awaiting(Awaits::Reset, 0)) return;
    answered();
    state_ = State::TocInfo;
    pending_.push_back({crtp_log::tocInfoRequest(), Awaits::TocInfo, 0, "the TOC info request"});
    return;
  }
  const bool create = a.command == C::CreateBlockV2 || a.command == C::AppendBlockV2;
  const Awaits kind = create ? Awaits::Create : Awaits::Start;
  if ((!create && a.command != C::StartBlock) || !awaiting(kind, a.block)) return;
  Block* block = nullptr;
  for (auto& b : blocks_) {
    if (b.id == a.block) block = &b;
  }
  if (a.result != 0 && !(create && a.result == kExists)) {
    fail("log block " + (block ? block->spec.name : std::to_string(a.block)) +
         ": the robot refused its " + (create ? "creation" : "start") + ": " +
         crtp_log::resultName(a.result));
    return;
  }
  answered();
  if (!block) return;
  if (create) {
    block->created = true;
    if (!pending_.empty() && pending_.front().awaits == Awaits::Start) state_ = State::Starting;
  } else {
    block->started = true;
    logTo(log_, LogLevel::Info,
          "logging: block " + block->spec.name + " started, every " +
              std::to_string(block->spec.period_ms) + " ms");
    if (pending_.empty()) state_ = State::Streaming;
  }
}

std::vector<LogSample> LogClient::onData(const crtp_log::LogData& d, double now_s) {
  for (const auto& b : blocks_) {
    if (b.id != d.block || !b.created) continue;
    const auto values = crtp_log::decodeValues(d.values, b.types);
    LogSample s;
    s.block = b.spec.name;
    s.tick_ms = d.timestamp_ms;
    s.stamp_s = clock_.toHost(d.timestamp_ms, now_s);
    for (std::size_t i = 0; i < values.size(); ++i) s.values[b.spec.variables[i]] = values[i];
    ++samples_;
    return {s};
  }
  ++unknown_block_;
  return {};
}

}  // namespace radio
}  // namespace prismbot
