// CRTP logging against cflib's own bytes (test/data/crtp_log_vectors.json,
// written by tools/crtp_log_vectors.py from cflib's Log, LogConfig and
// TocFetcher; answers built as the firmware's log.c builds them and decoded
// by cflib), and the logging client against a fake firmware written here
// from log.c's rules.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "prismbot/radio/crtp_log.h"
#include "prismbot/radio/log_client.h"
#include "prismbot/radio/robot_link.h"
#include "prismbot/radio/shared_dongle.h"

namespace prismbot {
namespace radio {
namespace {

namespace cl = crtp_log;
using nlohmann::json;

Bytes hex(const std::string& h) {
  Bytes b;
  for (std::size_t i = 0; i + 1 < h.size(); i += 2) {
    b.push_back(static_cast<std::uint8_t>(std::stoul(h.substr(i, 2), nullptr, 16)));
  }
  return b;
}

const json& vectors() {
  static const json v = [] {
    std::ifstream in(std::string(PRISMBOT_TESTDATA_DIR) + "/crtp_log_vectors.json");
    return json::parse(in);
  }();
  return v;
}

cl::VarType typeNamed(const std::string& name) {
  for (int t = 1; t <= 8; ++t) {
    if (name == cl::typeName(static_cast<cl::VarType>(t))) return static_cast<cl::VarType>(t);
  }
  ADD_FAILURE() << "no type " << name;
  return cl::VarType::UInt8;
}

std::map<std::string, cl::TocItem> vectorToc() {
  std::map<std::string, cl::TocItem> toc;
  for (const auto& it : vectors()["toc_items"]) {
    cl::TocItem item;
    item.id = it["id"];
    item.type = typeNamed(it["type"]);
    item.group = it["group"];
    item.name = it["name"];
    toc[item.fullName()] = item;
  }
  return toc;
}

TEST(CrtpLog, RequestsAreCflibsBytes) {
  const auto& r = vectors()["requests"];
  EXPECT_EQ(cl::resetRequest(), hex(r["reset"]));
  EXPECT_EQ(cl::tocInfoRequest(), hex(r["toc_info"]));
  EXPECT_EQ(cl::tocItemRequest(0), hex(r["toc_item_0"]));
  EXPECT_EQ(cl::tocItemRequest(5), hex(r["toc_item_5"]));
  EXPECT_EQ(cl::tocItemRequest(300), hex(r["toc_item_300"]));
}

TEST(CrtpLog, BlockRequestsAreCflibsBytesAppendIncluded) {
  const auto toc = vectorToc();
  ASSERT_EQ(vectors()["blocks"].size(), 3u);
  for (const auto& b : vectors()["blocks"]) {
    SCOPED_TRACE(b["name"].get<std::string>());
    std::vector<cl::BlockVariable> vars;
    for (const auto& name : b["variables"]) {
      const auto& item = toc.at(name.get<std::string>());
      vars.push_back({item.id, item.type});
    }
    const std::uint8_t id = b["id"];
    std::vector<Bytes> expected;
    for (const auto& p : b["create"]) expected.push_back(hex(p));
    EXPECT_EQ(cl::createBlockRequests(id, vars), expected);
    EXPECT_EQ(cl::startBlockRequest(id, b["period_ms"]), hex(b["start"]));
    EXPECT_EQ(cl::stopBlockRequest(id), hex(b["stop"]));
    EXPECT_EQ(cl::deleteBlockRequest(id), hex(b["delete"]));
  }
  // The ten-variable block takes a create and an append packet.
  EXPECT_EQ(vectors()["blocks"][2]["create"].size(), 2u);
}

TEST(CrtpLog, TocAnswersParseAsCflibReadsThem) {
  const auto& info = vectors()["toc_info"];
  const auto got = cl::parseTocInfo(hex(info["packet"]));
  ASSERT_TRUE(got);
  EXPECT_EQ(got->count, info["count"].get<int>());
  EXPECT_EQ(got->crc, info["crc"].get<std::uint32_t>());
  for (const auto& it : vectors()["toc_items"]) {
    const auto item = cl::parseTocItem(hex(it["packet"]));
    ASSERT_TRUE(item);
    EXPECT_EQ(item->id, it["id"].get<int>());
    EXPECT_EQ(item->group, it["group"].get<std::string>());
    EXPECT_EQ(item->name, it["name"].get<std::string>());
    EXPECT_EQ(cl::typeName(item->type), it["type"].get<std::string>());
  }
}

TEST(CrtpLog, DataPacketsDecodeToCflibsValues) {
  std::map<int, std::vector<cl::VarType>> types;
  const auto toc = vectorToc();
  for (const auto& b : vectors()["blocks"]) {
    for (const auto& name : b["variables"]) {
      types[b["id"].get<int>()].push_back(toc.at(name.get<std::string>()).type);
    }
  }
  for (const auto& d : vectors()["data"]) {
    const auto data = cl::parseLogData(hex(d["packet"]));
    ASSERT_TRUE(data);
    EXPECT_EQ(data->block, d["block"].get<int>());
    EXPECT_EQ(data->timestamp_ms, d["timestamp"].get<std::uint32_t>());
    const auto values = cl::decodeValues(data->values, types[data->block]);
    ASSERT_EQ(values.size(), d["values"].size());
    for (std::size_t i = 0; i < values.size(); ++i) {
      EXPECT_DOUBLE_EQ(values[i], d["values"][i].get<double>()) << i;
    }
  }
}

TEST(CrtpLog, BadRequestsAndMalformedAnswersAreNamed) {
  EXPECT_THROW(cl::startBlockRequest(1, 5), std::invalid_argument);
  EXPECT_THROW(cl::startBlockRequest(1, 2550), std::invalid_argument);
  EXPECT_THROW(cl::createBlockRequests(1, {}), std::invalid_argument);
  std::vector<cl::BlockVariable> big(7, {0, cl::VarType::Float});  // 28 bytes
  EXPECT_THROW(cl::createBlockRequests(1, big), std::invalid_argument);
  // Right port and channel, too short: malformed, not another packet.
  EXPECT_THROW(cl::parseLogData(hex("5201")), cl::MalformedPacket);
  EXPECT_THROW(cl::parseTocInfo(hex("500301")), cl::MalformedPacket);
  EXPECT_THROW(cl::parseTocItem(hex("50020000076163")), cl::MalformedPacket);
  EXPECT_THROW(cl::parseControlAnswer(hex("5106")), cl::MalformedPacket);
  EXPECT_THROW(cl::decodeValues(hex("0000"), {cl::VarType::Float}), cl::MalformedPacket);
  // Another port: not ours.
  EXPECT_FALSE(cl::parseLogData(hex("3c000000")));
  EXPECT_FALSE(cl::parseTocItem(hex("5002")));  // the firmware's "index out of range"
}

// A Crazyflie's logging port as log.c runs it: TOC info and items, blocks
// created, appended and started, data of started blocks on demand.
class FakeFirmware {
 public:
  struct Var {
    std::string group, name;
    cl::VarType type;
    double value;
  };
  explicit FakeFirmware(std::vector<Var> vars, std::uint32_t crc = 0x1234ABCD)
      : vars_(std::move(vars)), crc_(crc) {}

  // The answer the firmware queues for a request (nullopt: none).
  std::optional<Bytes> answer(const Bytes& req) {
    ++requests;
    const int port = req[0] >> 4, channel = req[0] & 3;
    if (port != 5) return std::nullopt;
    if (channel == 0 && req[1] == 3) {
      ++info_requests;
      Bytes a{0x50, 3, static_cast<std::uint8_t>(vars_.size()), 0};
      for (int i = 0; i < 4; ++i) a.push_back(static_cast<std::uint8_t>(crc_ >> (8 * i)));
      a.push_back(16);
      a.push_back(128);
      return a;
    }
    if (channel == 0 && req[1] == 2) {
      ++item_requests;
      const int id = req[2] | (req[3] << 8);
      if (id >= static_cast<int>(vars_.size())) return Bytes{0x50, 2};
      const auto& v = vars_[id];
      Bytes a{0x50, 2, req[2], req[3], static_cast<std::uint8_t>(v.type)};
      a.insert(a.end(), v.group.begin(), v.group.end());
      a.push_back(0);
      a.insert(a.end(), v.name.begin(), v.name.end());
      a.push_back(0);
      return a;
    }
    if (channel != 1) return std::nullopt;
    const int cmd = req[1], block = req.size() > 2 ? req[2] : 0;
    int result = 0;
    if (cmd == 5) {
      blocks_.clear();
    } else if (cmd == 6 || cmd == 7) {
      if (refuse_create) {
        result = 12;
      } else {
        if (cmd == 6 && blocks_.count(block)) result = 17;
        auto& ids = blocks_[block].vars;
        for (std::size_t i = 3; i + 3 <= req.size(); i += 3)
          ids.push_back(req[i + 1] | (req[i + 2] << 8));
      }
    } else if (cmd == 3) {
      if (!blocks_.count(block))
        result = 2;
      else
        blocks_[block].period_ms = req[3] * 10;
    }
    return Bytes{0x51, static_cast<std::uint8_t>(cmd), static_cast<std::uint8_t>(block),
                 static_cast<std::uint8_t>(result)};
  }

  // A data packet of every started block, at tick `ms`.
  std::vector<Bytes> data(std::uint32_t ms) const {
    std::vector<Bytes> out;
    for (const auto& [id, b] : blocks_) {
      if (!b.period_ms) continue;
      Bytes p{0x52, static_cast<std::uint8_t>(id), static_cast<std::uint8_t>(ms),
              static_cast<std::uint8_t>(ms >> 8), static_cast<std::uint8_t>(ms >> 16)};
      for (int v : b.vars) {
        const auto& var = vars_[v];
        std::uint32_t raw = 0;
        if (var.type == cl::VarType::Float) {
          const float f = static_cast<float>(var.value);
          std::memcpy(&raw, &f, 4);
        } else {
          raw = static_cast<std::uint32_t>(static_cast<std::int32_t>(var.value));
        }
        for (int i = 0; i < cl::sizeOf(var.type); ++i)
          p.push_back(static_cast<std::uint8_t>(raw >> (8 * i)));
      }
      out.push_back(p);
    }
    return out;
  }

  bool refuse_create = false;
  int requests = 0, info_requests = 0, item_requests = 0;

 private:
  struct Block {
    std::vector<int> vars;
    int period_ms = 0;
  };
  std::vector<Var> vars_;
  std::uint32_t crc_;
  std::map<int, Block> blocks_;
};

std::vector<FakeFirmware::Var> crazyflieVars() {
  return {{"acc", "x", cl::VarType::Float, 0.02},   {"acc", "y", cl::VarType::Float, -0.01},
          {"acc", "z", cl::VarType::Float, 0.98},   {"gyro", "z", cl::VarType::Float, 12.5},
          {"pm", "vbat", cl::VarType::Float, 3.95}, {"pm", "state", cl::VarType::Int8, 0}};
}

LogClientConfig imuAndBattery(const std::string& cache = "") {
  LogClientConfig c;
  c.blocks = {{"imu", 10, {"gyro.z", "acc.x", "acc.y", "acc.z"}}, {"battery", 100, {"pm.vbat"}}};
  c.toc_cache_dir = cache;
  return c;
}

// Runs the client against the firmware until it streams (or `steps` run out),
// each answer arriving on the next exchange as an ack payload would.
void converse(LogClient& client, FakeFirmware& fw, int steps = 200) {
  double t = 0;
  for (int i = 0; i < steps && client.state() != LogClient::State::Streaming &&
                  client.state() != LogClient::State::Failed;
       ++i, t += 0.01) {
    if (auto req = client.nextRequest(t)) {
      if (auto a = fw.answer(*req)) client.handle(*a, t);
    }
  }
}

TEST(LogClient, ReadsTheTocCreatesStartsAndDecodes) {
  FakeFirmware fw(crazyflieVars());
  LogClient client(imuAndBattery(), nullptr);
  converse(client, fw);
  ASSERT_EQ(client.state(), LogClient::State::Streaming) << client.error();
  EXPECT_EQ(fw.item_requests, 6);
  EXPECT_FALSE(client.tocFromCache());
  const auto packets = fw.data(5000);
  ASSERT_EQ(packets.size(), 2u);
  std::map<std::string, LogSample> got;
  for (const auto& p : packets) {
    for (auto& s : client.handle(p, 5.2)) got[s.block] = s;
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_FLOAT_EQ(got["imu"].values["gyro.z"], 12.5f);
  EXPECT_FLOAT_EQ(got["imu"].values["acc.z"], 0.98f);
  EXPECT_FLOAT_EQ(got["battery"].values["pm.vbat"], 3.95f);
  EXPECT_EQ(got["imu"].tick_ms, 5000u);
  EXPECT_NEAR(got["imu"].stamp_s, 5.2, 1e-9);  // the first packet sets the offset
}

TEST(LogClient, AKnownTocComesFromTheCacheByItsCrc) {
  // A folder of this run's own (the cache's folders are made as needed).
  std::string base = ::testing::TempDir() + "log_toc_XXXXXX";
  ASSERT_NE(::mkdtemp(&base[0]), nullptr);
  const std::string dir = base + "/cache/robots";
  {
    FakeFirmware fw(crazyflieVars());
    LogClient first(imuAndBattery(dir), nullptr);
    converse(first, fw);
    ASSERT_EQ(first.state(), LogClient::State::Streaming) << first.error();
  }
  FakeFirmware fw(crazyflieVars());
  LogClient second(imuAndBattery(dir), nullptr);
  converse(second, fw);
  ASSERT_EQ(second.state(), LogClient::State::Streaming) << second.error();
  EXPECT_TRUE(second.tocFromCache());
  EXPECT_EQ(fw.item_requests, 0);
  // Another firmware (another CRC): read again.
  FakeFirmware other(crazyflieVars(), 0x0BADF00D);
  LogClient third(imuAndBattery(dir), nullptr);
  converse(third, other);
  EXPECT_FALSE(third.tocFromCache());
  EXPECT_EQ(other.item_requests, 6);
}

TEST(LogClient, AVariableTheRobotHasNotIsNamedWithTheNearest) {
  FakeFirmware fw(crazyflieVars());
  auto c = imuAndBattery();
  c.blocks[0].variables[0] = "gyro.zz";
  LogClient client(c, nullptr);
  converse(client, fw);
  ASSERT_EQ(client.state(), LogClient::State::Failed);
  EXPECT_NE(client.error().find("'gyro.zz'"), std::string::npos) << client.error();
  EXPECT_NE(client.error().find("nearest: gyro.z"), std::string::npos) << client.error();
}

TEST(LogClient, ARefusalAndASilentRobotAreNamed) {
  FakeFirmware fw(crazyflieVars());
  fw.refuse_create = true;
  LogClient refused(imuAndBattery(), nullptr);
  converse(refused, fw);
  ASSERT_EQ(refused.state(), LogClient::State::Failed);
  EXPECT_NE(refused.error().find("no more memory"), std::string::npos) << refused.error();

  auto c = imuAndBattery();
  c.tries = 3;
  LogClient silent(c, nullptr);
  int sent = 0;
  for (double t = 0; t < 5.0; t += 0.01) sent += silent.nextRequest(t).has_value();
  EXPECT_EQ(sent, 3);  // resent after each answer_timeout_s, then given up
  ASSERT_EQ(silent.state(), LogClient::State::Failed);
  EXPECT_NE(silent.error().find("the logging reset"), std::string::npos) << silent.error();
}

TEST(LogClient, BadConfigurationsAreNamed) {
  auto c = imuAndBattery();
  c.blocks[1].period_ms = 15;
  EXPECT_THROW(LogClient(c, nullptr), std::invalid_argument);
  c = imuAndBattery();
  c.blocks[0].variables.push_back("vbat");
  try {
    LogClient client(c, nullptr);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'vbat' is not group.name"), std::string::npos);
  }
  c = imuAndBattery();
  c.blocks[1].name = "imu";
  EXPECT_THROW(LogClient(c, nullptr), std::invalid_argument);
}

TEST(LogClient, MalformedAndForeignPacketsAreCountedAndDropped) {
  FakeFirmware fw(crazyflieVars());
  LogClient client(imuAndBattery(), nullptr);
  converse(client, fw);
  ASSERT_EQ(client.state(), LogClient::State::Streaming);
  std::mt19937 rng(7);
  for (int i = 0; i < 20000; ++i) {
    Bytes p(1 + rng() % 32);
    for (auto& b : p) b = static_cast<std::uint8_t>(rng());
    if (i % 2) p[0] = static_cast<std::uint8_t>(0x50 | (p[0] & 0x0F));  // the log port
    EXPECT_NO_THROW(client.handle(p, 1.0));
  }
  EXPECT_GT(client.malformed(), 0u);
  // A short packet of a known block: malformed, not a sample.
  const auto before = client.malformed();
  EXPECT_TRUE(client.handle(hex("5201000000000080"), 1.0).empty());
  EXPECT_EQ(client.malformed(), before + 1);
  EXPECT_EQ(client.state(), LogClient::State::Streaming);
}

// A Crazyradio whose robot runs the fake firmware as the real one talks: each
// answer and each due data packet waits in the robot's queue, and one rides
// on each ack (so an answer comes on a later exchange than its request).
class RobotOnAir : public UsbTransport {
 public:
  RobotOnAir(FakeFirmware& fw, std::vector<Bytes>& sent, const double& now_s)
      : fw_(fw), sent_(sent), now_s_(now_s), info_{1, 2, 0x9955, ""} {}
  const DongleInfo& info() const override { return info_; }
  void controlOut(std::uint8_t, std::uint16_t, const Bytes&, int) override {}
  void bulkOut(const Bytes& data, int) override {
    sent_.push_back(data);
    if (auto a = fw_.answer(data)) queue_.push_back(*a);
    // The firmware's log task: a block's packet every period (its clock: ms
    // since the robot started, 3 s before the host's clock starts here).
    const auto tick = static_cast<std::uint32_t>(std::llround(1e3 * (now_s_ + 3.0)));
    if (tick / 10 != last_ / 10) {
      for (const auto& p : fw_.data(tick)) {
        if (p[1] == 1 || tick / 100 != last_ / 100) queue_.push_back(p);  // imu 10 ms, battery 100
      }
    }
    last_ = tick;
  }
  Bytes bulkIn(int, int) override {
    // Acked at once (status 0x01), then the robot's next queued packet.
    if (queue_.empty()) return Bytes(1, 0x01);
    Bytes in = queue_.front();
    queue_.erase(queue_.begin());
    in.insert(in.begin(), 0x01);
    return in;
  }

 private:
  FakeFirmware& fw_;
  std::vector<Bytes>& sent_;
  const double& now_s_;
  DongleInfo info_;
  std::vector<Bytes> queue_;
  std::uint32_t last_ = 0;
};

TEST(LogClient, LoggingRidesOnTheMotorTicksWithoutDelayingThem) {
  FakeFirmware fw(crazyflieVars());
  std::vector<Bytes> sent;
  double now_s = 0;
  auto dongle = std::make_shared<SharedDongle>(
      DongleSelector{},
      [&](const DongleSelector&) { return std::make_unique<RobotOnAir>(fw, sent, now_s); },
      Logger{});
  const auto t0 = SteadyClock::now();
  dongle->openNow(t0);
  RobotLinkConfig config;
  config.logging = imuAndBattery();
  RobotLink link(config, dongle, Logger{});
  std::map<std::string, int> late_samples;
  double first_stream_s = -1;
  for (int i = 0; i < 300; ++i) {  // 3 s at 100 Hz
    now_s = 0.01 * i;
    const auto now = t0 + std::chrono::microseconds(10000 * i);
    link.setCommand(MotorPwm{20000, 30000}, now);
    const std::size_t before = sent.size();
    const LinkTick t = link.tick(now);
    // Every tick's first packet is its motor packet; logging adds at most a
    // request and log_polls pings after it.
    ASSERT_GT(sent.size(), before);
    EXPECT_EQ(sent[before], motorPacket(20000, 30000)) << i;
    EXPECT_EQ(t.packets, 1);
    EXPECT_LE(t.log_packets, 1 + config.log_polls);
    if (first_stream_s < 0 && link.summary(now).logging == "streaming") first_stream_s = now_s;
    if (now_s >= 2.0) {
      for (const auto& s : t.samples) ++late_samples[s.block];
    }
  }
  ASSERT_GE(first_stream_s, 0) << link.summary(t0).logging_error;
  EXPECT_LT(first_stream_s, 1.0);
  // The last second: every IMU packet (100) and battery packet (10) read.
  EXPECT_GE(late_samples["imu"], 98);
  EXPECT_GE(late_samples["battery"], 9);
  EXPECT_EQ(link.summary(t0 + std::chrono::seconds(3)).level, LinkLevel::Ok);
}

TEST(DeviceClock, UnwrapsTheTwentyFourBitTickAndTakesTheLeastDelay) {
  DeviceClock clock(50);
  // The robot's tick runs 1000 s ahead of the host's clock; packets arrive
  // 2 ms late, one in five 9 ms late.
  const double ahead = 1000.0;
  double worst = 0;
  for (int i = 0; i < 400; ++i) {
    const std::uint32_t tick = (16777000u + 10u * i) & 0xFFFFFF;
    const double robot_s = (16777000.0 + 10.0 * i) / 1000.0;
    const double host = robot_s - ahead;
    const double stamp = clock.toHost(tick, host + (i % 5 == 0 ? 0.009 : 0.002));
    if (i >= 5) worst = std::max(worst, std::abs(stamp - (host + 0.002)));
  }
  EXPECT_LT(worst, 1e-6);  // through the wrap at tick 16777216
}

}  // namespace
}  // namespace radio
}  // namespace prismbot
