// The radio core against the reference vectors of docs/protocols.md and a
// scripted fake dongle (the emulated USB path is tested by the rostests).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "prismbot/radio/crazyradio.h"
#include "prismbot/radio/crtp.h"
#include "prismbot/radio/robot_link.h"
#include "prismbot/radio/send_pacer.h"
#include "prismbot/radio/shared_dongle.h"

namespace prismbot {
namespace radio {
namespace {

using std::chrono::milliseconds;

Bytes hex(const std::string& h) {
  Bytes b;
  for (std::size_t i = 0; i + 1 < h.size(); i += 2) {
    b.push_back(static_cast<std::uint8_t>(std::stoul(h.substr(i, 2), nullptr, 16)));
  }
  return b;
}

TEST(Crtp, HeaderReferenceVectors) {
  EXPECT_EQ(crtp::header(2, 1), 0x2D);
  EXPECT_EQ(crtp::header(3, 0), 0x3C);
  EXPECT_EQ(crtp::header(15, 3), 0xFF);
  EXPECT_TRUE(crtp::isNull(0xFF));
  EXPECT_TRUE(crtp::isNull(0xF3));
  EXPECT_FALSE(crtp::isNull(0x3C));
  EXPECT_EQ(crtp::ping(), Bytes{0xFF});
  EXPECT_THROW(crtp::header(16, 0), std::invalid_argument);
  EXPECT_THROW(crtp::header(3, 4), std::invalid_argument);
}

TEST(Crtp, ZeroSetpointIsHeaderAndFourteenZeros) {
  EXPECT_EQ(motorPacket(0, 0), hex("3C" + std::string(28, '0')));
}

TEST(Crtp, MotorPacketExactBytes) {
  // roll 0, pitch 0, yaw = 30000.0f = 0x46EA6000, thrust = 20000 = 0x4E20, little-endian.
  EXPECT_EQ(motorPacket(20000, 30000), hex("3C"
                                           "00000000"
                                           "00000000"
                                           "0060EA46"
                                           "204E"));
  // 65535.0f = 0x477FFF00
  EXPECT_EQ(motorPacket(1, 65535), hex("3C"
                                       "00000000"
                                       "00000000"
                                       "00FF7F47"
                                       "0100"));
}

TEST(Crtp, StockFirmwareParameterByName) {
  // port 2 channel 3, set-by-name 0x00, "motorPowerSet\0m1\0", uint16 type 0x09, 1000 LE.
  Bytes expected = hex("2F00");
  const std::string names = std::string("motorPowerSet") + '\0' + "m1" + '\0';
  expected.insert(expected.end(), names.begin(), names.end());
  expected.push_back(0x09);
  expected.push_back(0xE8);
  expected.push_back(0x03);
  EXPECT_EQ(stockMotorPower(1, 1000), expected);
  EXPECT_EQ(stockMotorsEnable(true).back(), 1);
  EXPECT_EQ(stockMotorsEnable(true)[stockMotorsEnable(true).size() - 2], 0x08);  // uint8
  EXPECT_THROW(stockMotorPower(5, 0), std::invalid_argument);
  EXPECT_THROW(paramSetByName(std::string(25, 'g'), "name", ParamType::UInt16, 0),
               std::invalid_argument);
}

TEST(Status, DecodesAckPowerAndRetransmits) {
  const AckStatus s = decodeStatus(0x31);  // acked after 3 retries
  EXPECT_TRUE(s.acked);
  EXPECT_FALSE(s.power_detector);
  EXPECT_EQ(s.retransmits, 3);
  EXPECT_FALSE(decodeStatus(0x00).acked);
  EXPECT_TRUE(decodeStatus(0x03).power_detector);
  EXPECT_EQ(decodeStatus(0xF1).retransmits, 15);
  EXPECT_EQ(decodeStatus(0x0D).retransmits, 0);  // bits 2-3 are not retries
}

TEST(Uri, ParsesTheEcosystemForms) {
  const RadioUri a = parseRadioUri("radio://0/80/2M/E7E7E7E7E7");
  EXPECT_EQ(a.dongle_index, 0);
  EXPECT_EQ(a.settings.channel, 80);
  EXPECT_EQ(a.settings.rate, DataRate::k2M);
  EXPECT_EQ(a.settings.address, (RadioAddress{{0xE7, 0xE7, 0xE7, 0xE7, 0xE7}}));
  const RadioUri b = parseRadioUri("radio://1/125/250K/0102030405");
  EXPECT_EQ(b.dongle_index, 1);
  EXPECT_EQ(b.settings.rate, DataRate::k250K);
  EXPECT_EQ(b.settings.address, (RadioAddress{{1, 2, 3, 4, 5}}));
  const RadioUri c = parseRadioUri("radio://0/10/1M");
  EXPECT_EQ(c.settings.rate, DataRate::k1M);
  EXPECT_EQ(c.settings.address, (RadioAddress{{0xE7, 0xE7, 0xE7, 0xE7, 0xE7}}));
  EXPECT_EQ(toString(b), "radio://1/125/250K/0102030405");
}

TEST(Uri, ErrorsNameWhatIsWrong) {
  auto why = [](const std::string& uri) {
    try {
      parseRadioUri(uri);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(why("usb://0").find("radio://"), std::string::npos);
  EXPECT_NE(why("radio://0/126/2M").find("channel"), std::string::npos);
  EXPECT_NE(why("radio://0/80/3M").find("data rate"), std::string::npos);
  EXPECT_NE(why("radio://x/80/2M").find("dongle index"), std::string::npos);
  EXPECT_NE(why("radio://0/80/2M/E7E7").find("10 hex digits"), std::string::npos);
  EXPECT_NE(why("radio://0/80/2M/E7E7E7E7ZZ").find("hexadecimal"), std::string::npos);
  EXPECT_NE(why("radio://0/80").find("3 or 4 parts"), std::string::npos);
}

TEST(Firmware, VersionFromBcdDevice) {
  EXPECT_DOUBLE_EQ(firmwareVersion(0x9955), 99.55);
  EXPECT_DOUBLE_EQ(firmwareVersion(0x0003), 0.3);
  EXPECT_LT(firmwareVersion(0x0002), kMinFirmwareVersion);
}

// --- a scripted dongle -------------------------------------------------------

struct FakeDongle {
  struct Call {
    std::string kind;  // "ctrl" or "bulk"
    std::uint8_t request = 0;
    std::uint16_t value = 0;
    Bytes data;
  };
  bool plugged = true;
  bool fail_next_transfer = false;
  std::uint16_t bcd = 0x9955;
  std::uint8_t status = 0x01;  // reply status for every packet
  Bytes ack_payload;           // after the status byte of every reply
  int opens = 0;
  std::vector<Call> calls;
  std::vector<Bytes> packets() const {
    std::vector<Bytes> out;
    for (const Call& c : calls) {
      if (c.kind == "bulk") out.push_back(c.data);
    }
    return out;
  }
};

class FakeTransport : public UsbTransport {
 public:
  explicit FakeTransport(FakeDongle& d) : d_(d), info_{1, 2, d.bcd, ""} {}
  const DongleInfo& info() const override { return info_; }
  void controlOut(std::uint8_t request, std::uint16_t value, const Bytes& data, int) override {
    check();
    d_.calls.push_back({"ctrl", request, value, data});
  }
  void bulkOut(const Bytes& data, int) override {
    check();
    d_.calls.push_back({"bulk", 0, 0, data});
  }
  Bytes bulkIn(int, int) override {
    check();
    Bytes in = d_.ack_payload;
    in.insert(in.begin(), d_.status);
    return in;
  }

 private:
  void check() {
    if (!d_.plugged) throw UsbError(UsbErrorKind::Disconnected, "fake dongle unplugged");
    if (d_.fail_next_transfer) {
      d_.fail_next_transfer = false;
      throw UsbError(UsbErrorKind::Io, "fake I/O error");
    }
  }
  FakeDongle& d_;
  DongleInfo info_;
};

TransportOpener fakeOpener(FakeDongle& d) {
  return [&d](const DongleSelector&) -> std::unique_ptr<UsbTransport> {
    if (!d.plugged) throw UsbError(UsbErrorKind::NotFound, "no fake dongle");
    ++d.opens;
    return std::make_unique<FakeTransport>(d);
  };
}

TEST(Crazyradio, InitSequenceThenOnlyChanges) {
  FakeDongle d;
  Crazyradio radio(fakeOpener(d)(DongleSelector{}));
  RadioSettings s;  // 80 / 2M / E7E7E7E7E7, 0 dBm, ARC 3, ARD 0x80 + 32
  radio.configure(s);
  // The usual init (docs/protocols.md 3): data rate, channel, carrier off,
  // address, power, ARC, ARD, ack on.
  const std::vector<std::pair<int, int>> expected = {
      {0x03, 2}, {0x01, 80}, {0x20, 0}, {0x02, 0}, {0x04, 3}, {0x06, 3}, {0x05, 0xA0}, {0x10, 1}};
  ASSERT_EQ(d.calls.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(d.calls[i].request, expected[i].first) << i;
    EXPECT_EQ(d.calls[i].value, expected[i].second) << i;
  }
  EXPECT_EQ(d.calls[3].data, hex("E7E7E7E7E7"));
  d.calls.clear();
  radio.configure(s);
  EXPECT_TRUE(d.calls.empty());
  s.address[4] = 0xE8;
  radio.configure(s);
  ASSERT_EQ(d.calls.size(), 1u);
  EXPECT_EQ(d.calls[0].request, 0x02);
  EXPECT_EQ(d.calls[0].data, hex("E7E7E7E7E8"));
}

TEST(Crazyradio, RefusesOldFirmware) {
  FakeDongle d;
  d.bcd = 0x0002;
  try {
    Crazyradio radio(fakeOpener(d)(DongleSelector{}));
    FAIL() << "firmware 0.2 accepted";
  } catch (const UsbError& e) {
    EXPECT_NE(std::string(e.what()).find("older than 0.3"), std::string::npos) << e.what();
  }
}

struct LinkFixture : ::testing::Test {
  FakeDongle d;
  std::shared_ptr<SharedDongle> dongle =
      std::make_shared<SharedDongle>(DongleSelector{}, fakeOpener(d), Logger{});
  RobotLinkConfig config;
  SteadyClock::time_point t0 = SteadyClock::now();
  std::unique_ptr<RobotLink> link;
  void SetUp() override {
    dongle->openNow(t0);  // as the nodelet does at start
    link = std::make_unique<RobotLink>(config, dongle, Logger{});
  }
  SteadyClock::time_point at(int ms) const { return t0 + milliseconds(ms); }
};

TEST_F(LinkFixture, ZerosUntilACommandThenTheCommandThenZerosWhenStale) {
  LinkTick t = link->tick(at(0));
  EXPECT_EQ(t.zero_reason, ZeroReason::NoCommand);
  EXPECT_EQ(d.packets().back(), motorPacket(0, 0));
  link->setCommand(MotorPwm{20000, 30000}, at(5));
  t = link->tick(at(10));
  EXPECT_EQ(t.zero_reason, ZeroReason::None);
  EXPECT_EQ(d.packets().back(), motorPacket(20000, 30000));
  t = link->tick(at(205));  // 0.2 s old: still fresh
  EXPECT_EQ(d.packets().back(), motorPacket(20000, 30000));
  t = link->tick(at(206));
  EXPECT_EQ(t.zero_reason, ZeroReason::Stale);
  EXPECT_EQ(d.packets().back(), motorPacket(0, 0));
}

TEST_F(LinkFixture, ACommandIsNewWhenItDiffersOrTheLastAgedOut) {
  EXPECT_TRUE(link->setCommand(MotorPwm{20000, 30000}, at(0)));     // the first
  EXPECT_FALSE(link->setCommand(MotorPwm{20000, 30000}, at(50)));   // the same, fresh
  EXPECT_TRUE(link->setCommand(MotorPwm{20000, 30001}, at(100)));   // another
  EXPECT_FALSE(link->setCommand(MotorPwm{20000, 30001}, at(300)));  // 0.2 s: still fresh
  EXPECT_TRUE(link->setCommand(MotorPwm{20000, 30001}, at(501)));   // aged out: zeros went out
  // Clamped to max_pwm (60000) before the comparison: the same command.
  EXPECT_TRUE(link->setCommand(MotorPwm{65000, 0}, at(510)));
  EXPECT_FALSE(link->setCommand(MotorPwm{60000, 0}, at(520)));
}

TEST(RobotLinkStart, ACommandFromBeforeTheFirstOpenIsNotSent) {
  FakeDongle d;
  auto dongle = std::make_shared<SharedDongle>(DongleSelector{}, fakeOpener(d), Logger{});
  RobotLink link(RobotLinkConfig{}, dongle, Logger{});
  const auto t0 = SteadyClock::now();
  link.setCommand(MotorPwm{20000, 30000}, t0);
  EXPECT_EQ(link.tick(t0).zero_reason, ZeroReason::AfterReconnect);
  EXPECT_EQ(d.packets().back(), motorPacket(0, 0));
}

TEST_F(LinkFixture, ClampsToTheFirmwareCap) {
  link->setCommand(MotorPwm{65535, 100}, at(0));
  link->tick(at(1));
  EXPECT_EQ(d.packets().back(), motorPacket(60000, 100));
  EXPECT_EQ(link->summary(at(2)).clamped_commands, 1u);
}

TEST_F(LinkFixture, UnplugRetriesWithBackoffAndResumesOnlyOnAFreshCommand) {
  link->setCommand(MotorPwm{20000, 30000}, at(0));
  link->tick(at(1));
  ASSERT_EQ(d.opens, 1);
  d.plugged = false;
  LinkTick t = link->tick(at(10));  // the transfer fails: dongle closed
  EXPECT_EQ(t.last.outcome, ExchangeResult::Outcome::Failed);
  EXPECT_EQ(t.last.error_kind, UsbErrorKind::Disconnected);
  // Unplugged: nothing goes out (the reopen times are SharedDongleBackoff's).
  for (int ms = 10; ms < 2000; ms += 10) {
    link->setCommand(MotorPwm{20000, 30000}, at(ms));  // the controller keeps commanding
    t = link->tick(at(ms));
    EXPECT_EQ(t.last.outcome, ExchangeResult::Outcome::NotConnected);
  }
  EXPECT_EQ(link->summary(at(2000)).level, LinkLevel::Error);
  EXPECT_NE(link->summary(at(2000)).message.find("no fake dongle"), std::string::npos);
  d.plugged = true;
  d.calls.clear();
  link->setCommand(MotorPwm{20000, 30000}, at(3995));  // came before the reconnect
  t = link->tick(at(4000));
  ASSERT_EQ(d.opens, 2);
  EXPECT_EQ(t.zero_reason, ZeroReason::AfterReconnect);
  // The reopened dongle got its whole init, then zeros.
  ASSERT_GE(d.calls.size(), 9u);
  EXPECT_EQ(d.calls[0].request, 0x03);
  EXPECT_EQ(d.packets().front(), motorPacket(0, 0));
  t = link->tick(at(4010));
  EXPECT_EQ(d.packets().back(), motorPacket(0, 0));
  link->setCommand(MotorPwm{1000, 2000}, at(4015));
  link->tick(at(4020));
  EXPECT_EQ(d.packets().back(), motorPacket(1000, 2000));
  EXPECT_EQ(link->summary(at(4020)).reconnects, 1u);
}

TEST(SharedDongleBackoff, DoublesToTheLimit) {
  FakeDongle d;
  d.plugged = false;
  int attempts = 0;
  const auto t0 = SteadyClock::now();
  TransportOpener counting = [&](const DongleSelector& w) {
    ++attempts;
    return fakeOpener(d)(w);
  };
  SharedDongle dongle(DongleSelector{}, counting, Logger{});
  std::vector<int> at_ms;
  for (int ms = 0; ms <= 8000; ms += 5) {
    const int before = attempts;
    dongle.exchange(RadioSettings{}, motorPacket(0, 0), t0 + milliseconds(ms));
    if (attempts > before) at_ms.push_back(ms);
  }
  // 0, +0.1, +0.2, +0.4, +0.8, +1.6, then every 2 s.
  const std::vector<int> expected = {0, 100, 300, 700, 1500, 3100, 5100, 7100};
  EXPECT_EQ(at_ms, expected);
}

TEST_F(LinkFixture, StopSendsZerosUntilAcked) {
  link->setCommand(MotorPwm{20000, 30000}, at(0));
  link->tick(at(1));
  d.calls.clear();
  EXPECT_TRUE(link->stopMotors(at(2), 5));
  ASSERT_EQ(d.packets().size(), 1u);
  EXPECT_EQ(d.packets().back(), motorPacket(0, 0));
  d.status = 0x00;  // robot gone: tries every time, reports failure
  d.calls.clear();
  EXPECT_FALSE(link->stopMotors(at(3), 5));
  EXPECT_EQ(d.packets().size(), 5u);
}

TEST_F(LinkFixture, OutOfRangeIsAnErrorAndRetriesAWarning) {
  d.status = 0x00;
  for (int i = 0; i < 20; ++i) link->tick(at(10 * i));
  LinkSummary s = link->summary(at(200));
  EXPECT_EQ(s.level, LinkLevel::Error);
  EXPECT_NE(s.message.find("not answering"), std::string::npos) << s.message;
  EXPECT_DOUBLE_EQ(s.ack_ratio, 0);
  d.status = 0x31;
  for (int i = 20; i < 200; ++i) link->tick(at(10 * i));
  s = link->summary(at(2000));
  EXPECT_EQ(s.level, LinkLevel::Warn);  // every packet needed 3 retries
  EXPECT_DOUBLE_EQ(s.mean_retries, 3);
  EXPECT_DOUBLE_EQ(s.ack_ratio, 1);
  d.status = 0x01;
  for (int i = 200; i < 400; ++i) link->tick(at(10 * i));
  EXPECT_EQ(link->summary(at(4000)).level, LinkLevel::Ok);
}

TEST_F(LinkFixture, AnIoErrorReopensAndReinitialises) {
  link->tick(at(0));
  d.fail_next_transfer = true;
  EXPECT_EQ(link->tick(at(10)).last.outcome, ExchangeResult::Outcome::Failed);
  d.calls.clear();
  EXPECT_EQ(link->tick(at(20)).last.outcome, ExchangeResult::Outcome::Sent);
  EXPECT_EQ(d.opens, 2);
  EXPECT_EQ(d.calls.front().request, 0x03);  // init again
  EXPECT_EQ(link->summary(at(20)).failed, 1u);
}

TEST(StockFirmware, EnablesOncePerConnectionSetsM4LeftM1RightAndDisablesOnStop) {
  FakeDongle d;
  auto dongle = std::make_shared<SharedDongle>(DongleSelector{}, fakeOpener(d), Logger{});
  RobotLinkConfig config;
  config.firmware = Firmware::Stock;
  RobotLink link(config, dongle, Logger{});
  const auto t0 = SteadyClock::now();
  dongle->openNow(t0);
  link.setCommand(MotorPwm{20000, 30000}, t0);
  link.tick(t0);
  std::vector<Bytes> p = d.packets();
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], stockMotorsEnable(true));
  EXPECT_EQ(p[1], stockMotorPower(4, 20000));
  EXPECT_EQ(p[2], stockMotorPower(1, 30000));
  d.calls.clear();
  link.tick(t0 + milliseconds(10));
  EXPECT_EQ(d.packets().size(), 2u);
  d.calls.clear();
  EXPECT_TRUE(link.stopMotors(t0 + milliseconds(20), 3));
  p = d.packets();
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], stockMotorPower(4, 0));
  EXPECT_EQ(p[1], stockMotorPower(1, 0));
  EXPECT_EQ(p[2], stockMotorsEnable(false));
}

// cflib's Param.set_value_raw for "motorPowerSet.m<k>" of type uint16, spelled
// from the packet layout (docs/protocols.md 2): header 0x2F (port 2, channel
// 3), 0x00 (set by name), the group and name each NUL-terminated, the type
// byte 0x09 (uint16) and the value little-endian.
Bytes cflibMotorSet(int k, unsigned pwm) {
  Bytes b = hex("2F00");
  for (char c : std::string("motorPowerSet")) b.push_back(static_cast<std::uint8_t>(c));
  b.push_back(0);
  b.push_back('m');
  b.push_back(static_cast<std::uint8_t>('0' + k));
  b.push_back(0);
  b.push_back(0x09);
  b.push_back(static_cast<std::uint8_t>(pwm & 0xFF));
  b.push_back(static_cast<std::uint8_t>(pwm >> 8));
  return b;
}

// "motorPowerSet.enable" of type uint8 (0x08).
Bytes cflibEnable(bool on) {
  Bytes b = hex("2F00");
  for (char c : std::string("motorPowerSet")) b.push_back(static_cast<std::uint8_t>(c));
  b.push_back(0);
  for (char c : std::string("enable")) b.push_back(static_cast<std::uint8_t>(c));
  b.push_back(0);
  b.push_back(0x08);
  b.push_back(on ? 1 : 0);
  return b;
}

struct StockCase {
  std::vector<int> outputs;
  MotorPwm command;
};

class StockMotors : public ::testing::TestWithParam<StockCase> {};

TEST_P(StockMotors, EveryMotorOnItsOutputInCommandOrderAndZerosOnEveryExit) {
  const StockCase c = GetParam();
  FakeDongle d;
  auto dongle = std::make_shared<SharedDongle>(DongleSelector{}, fakeOpener(d), Logger{});
  RobotLinkConfig config;
  config.firmware = Firmware::Stock;
  config.outputs = c.outputs;
  RobotLink link(config, dongle, Logger{});
  const auto t0 = SteadyClock::now();
  const std::size_t n = c.outputs.size();
  dongle->openNow(t0);
  // Before any command: zeros on every output.
  link.tick(t0);
  std::vector<Bytes> p = d.packets();
  ASSERT_EQ(p.size(), n + 1);
  EXPECT_EQ(p[0], cflibEnable(true));
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(p[i + 1], cflibMotorSet(c.outputs[i], 0));
  d.calls.clear();
  link.setCommand(c.command, t0);
  const LinkTick t = link.tick(t0 + milliseconds(10));
  EXPECT_EQ(t.pwm, c.command);
  EXPECT_EQ(t.packets, static_cast<int>(n));
  p = d.packets();
  ASSERT_EQ(p.size(), n);  // enabled once per connection
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(p[i], cflibMotorSet(c.outputs[i], c.command[static_cast<int>(i)])) << i;
  }
  // A command of another motor count is refused; the robot's own keeps going.
  const MotorPwm other = n == 2 ? MotorPwm{1, 2, 3} : MotorPwm{1, 2};
  EXPECT_THROW(link.setCommand(other, t0 + milliseconds(15)), std::invalid_argument);
  d.calls.clear();
  EXPECT_EQ(link.tick(t0 + milliseconds(20)).pwm, c.command);
  // Stale (the controller died): zeros on every motor.
  d.calls.clear();
  const LinkTick stale = link.tick(t0 + milliseconds(300));
  EXPECT_EQ(stale.zero_reason, ZeroReason::Stale);
  p = d.packets();
  ASSERT_EQ(p.size(), n);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(p[i], cflibMotorSet(c.outputs[i], 0));
  // The way out: every output zeroed, then the motors disabled.
  link.setCommand(c.command, t0 + milliseconds(310));
  d.calls.clear();
  EXPECT_TRUE(link.stopMotors(t0 + milliseconds(320), 3));
  p = d.packets();
  ASSERT_EQ(p.size(), n + 1);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(p[i], cflibMotorSet(c.outputs[i], 0));
  EXPECT_EQ(p[n], cflibEnable(false));
}

INSTANTIATE_TEST_SUITE_P(TwoThreeFour, StockMotors,
                         ::testing::Values(StockCase{{4, 1}, MotorPwm{20000, 30000}},
                                           StockCase{{2, 3, 4}, MotorPwm{1000, 25000, 513}},
                                           StockCase{{3, 1, 4, 2},
                                                     MotorPwm{30000, 0, 12345, 65535 - 5535}}));

TEST(PrismFirmware, ThrustCarriesM4WhicheverMotorOfTheCommandItIs) {
  for (const bool m4_first : {true, false}) {
    FakeDongle d;
    auto dongle = std::make_shared<SharedDongle>(DongleSelector{}, fakeOpener(d), Logger{});
    RobotLinkConfig config;
    config.outputs = m4_first ? std::vector<int>{4, 1} : std::vector<int>{1, 4};
    RobotLink link(config, dongle, Logger{});
    const auto t0 = SteadyClock::now();
    dongle->openNow(t0);
    link.setCommand(MotorPwm{20000, 30000}, t0);
    link.tick(t0);
    const std::vector<Bytes> p = d.packets();
    ASSERT_EQ(p.size(), 1u);
    // thrust = M4's PWM, yaw = M1's (MotorPacketExactBytes spells both).
    EXPECT_EQ(p[0], m4_first ? motorPacket(20000, 30000) : motorPacket(30000, 20000));
  }
}

TEST(Config, OutputsTheFirmwareCannotDriveAreNamed) {
  auto error = [](Firmware fw, std::vector<int> outputs) {
    RobotLinkConfig c;
    c.firmware = fw;
    c.outputs = std::move(outputs);
    try {
      validate(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error(Firmware::Prism, {4, 1}), "");
  EXPECT_EQ(error(Firmware::Stock, {1, 2, 3, 4}), "");
  EXPECT_NE(error(Firmware::Prism, {4, 1, 2}).find("firmware: the Prism firmware's packet"),
            std::string::npos);
  EXPECT_NE(error(Firmware::Prism, {4, 2}).find("firmware"), std::string::npos);
  EXPECT_NE(error(Firmware::Stock, {1, 1}).find("M1 is wired twice"), std::string::npos);
  EXPECT_NE(error(Firmware::Stock, {1, 5}).find("outputs: each must be M1..M4"), std::string::npos);
  EXPECT_NE(error(Firmware::Stock, {1}).find("2 to 4 motors"), std::string::npos);
}

TEST(DongleHub, RobotsNamingOneDongleShareIt) {
  FakeDongle d;
  const auto a = DongleHub::get(DongleSelector{0, ""}, fakeOpener(d), Logger{});
  const auto b = DongleHub::get(DongleSelector{0, ""}, fakeOpener(d), Logger{});
  const auto c = DongleHub::get(DongleSelector{1, ""}, fakeOpener(d), Logger{});
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // Two robots on one dongle: the address switches only between them.
  RobotLinkConfig one, two;
  two.radio.address[4] = 0xE8;
  RobotLink r1(one, a, Logger{}), r2(two, b, Logger{});
  const auto t0 = SteadyClock::now();
  r1.tick(t0);
  r1.tick(t0);
  r2.tick(t0);
  int address_switches = 0;
  for (const auto& call : d.calls) address_switches += call.kind == "ctrl" && call.request == 0x02;
  EXPECT_EQ(address_switches, 2);  // the init's, then robot two's
  EXPECT_EQ(d.opens, 1);
}

TEST(Config, ValidationNamesTheField) {
  RobotLinkConfig c;
  c.command_timeout_s = 3;
  EXPECT_THROW(validate(c), std::invalid_argument);
  c = RobotLinkConfig{};
  c.radio.retries = 16;
  try {
    validate(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("retries"), std::string::npos);
  }
}

// The answer to a set by name, as the firmware's CRTP parameter documentation
// lays it out (port 2, channel 3: 0x00, group and name NUL-terminated, the
// result as an errno), spelled here byte by byte.
Bytes firmwareAnswer(const std::string& group, const std::string& name, std::uint8_t result) {
  Bytes b{0x2F, 0x00};  // a downlink header may carry other link bits: 0x2F, 0x23 alike
  for (char c : group) b.push_back(static_cast<std::uint8_t>(c));
  b.push_back(0);
  for (char c : name) b.push_back(static_cast<std::uint8_t>(c));
  b.push_back(0);
  b.push_back(result);
  return b;
}

TEST(Crtp, ParamSetAnswerFromTheFirmwaresLayout) {
  auto a = parseParamSetAnswer(firmwareAnswer("motorPowerSet", "m4", 2));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->group, "motorPowerSet");
  EXPECT_EQ(a->name, "m4");
  EXPECT_EQ(a->result, 2);
  EXPECT_EQ(paramErrorName(a->result), "no such parameter");
  Bytes other_link_bits = firmwareAnswer("motorPowerSet", "enable", 0);
  other_link_bits[0] = 0x23;
  a = parseParamSetAnswer(other_link_bits);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->result, 0);
  // Not an answer: another port, another command, cut short, an empty ack.
  EXPECT_FALSE(parseParamSetAnswer(hex("3C0000")));
  EXPECT_FALSE(parseParamSetAnswer(hex("2F01")));
  Bytes cut = firmwareAnswer("motorPowerSet", "m4", 2);
  cut.resize(cut.size() - 1);
  EXPECT_FALSE(parseParamSetAnswer(cut));
  EXPECT_FALSE(parseParamSetAnswer(Bytes{}));
}

// A stock firmware built without motorPowerSet answers every write with
// ENOENT: the link says so, by name, as an error, instead of sending on as if
// the robot were driven.
TEST(StockFirmware, AFirmwareThatRefusesTheMotorParameterIsAnError) {
  FakeDongle d;
  auto dongle = std::make_shared<SharedDongle>(DongleSelector{}, fakeOpener(d), Logger{});
  RobotLinkConfig config;
  config.firmware = Firmware::Stock;
  std::vector<std::string> errors;
  Logger log = [&errors](LogLevel level, const std::string& m) {
    if (level == LogLevel::Error) errors.push_back(m);
  };
  RobotLink link(config, dongle, log);
  const auto t0 = SteadyClock::now();
  dongle->openNow(t0);
  link.setCommand(MotorPwm{20000, 30000}, t0);
  link.tick(t0);
  EXPECT_EQ(link.summary(t0).level, LinkLevel::Ok);
  EXPECT_EQ(link.summary(t0).param_errors, 0u);
  d.ack_payload = firmwareAnswer("motorPowerSet", "m4", 2);
  link.tick(t0 + milliseconds(10));
  link.tick(t0 + milliseconds(20));
  const LinkSummary s = link.summary(t0 + milliseconds(20));
  EXPECT_EQ(s.level, LinkLevel::Error);
  EXPECT_GT(s.param_errors, 0u);
  EXPECT_EQ(s.last_param_error, "motorPowerSet.m4: no such parameter");
  EXPECT_NE(s.message.find("motorPowerSet.m4"), std::string::npos) << s.message;
  ASSERT_EQ(errors.size(), 1u) << "said once, not at every packet";
  EXPECT_NE(errors[0].find("without motorPowerSet"), std::string::npos) << errors[0];
}

// The send thread's schedule, driven by hand: it sends whenever due() has come.
struct PacedSends {
  SteadyClock::time_point t0 = SteadyClock::time_point{} + std::chrono::hours(1);
  SendPacer pacer{100.0, t0};  // a 10 ms grid
  std::vector<double> at;      // ms after t0 of each send
  SteadyClock::time_point ms(double v) const {
    return t0 + std::chrono::duration_cast<SteadyClock::duration>(
                    std::chrono::duration<double, std::milli>(v));
  }
  // Runs to `until` ms with changes at `changes` ms (sorted), as the loop does.
  void run(double until, std::vector<double> changes) {
    double now = at.empty() ? 0 : at.back();
    std::size_t c = 0;
    bool changed = false;
    if (at.empty()) {
      pacer.sent(ms(0));
      at.push_back(0);
    }
    while (true) {
      const double due = std::chrono::duration<double, std::milli>(pacer.due(changed) - t0).count();
      const double next_change = c < changes.size() ? changes[c] : 1e18;
      if (next_change < std::max(due, now)) {  // a command came while waiting
        now = next_change;
        changed = true;
        ++c;
        continue;
      }
      now = std::max(due, now);
      if (now > until) return;
      pacer.sent(ms(now));
      at.push_back(now);
      changed = false;
    }
  }
};

TEST(SendPacer, WithoutChangesSendsOnTheGrid) {
  PacedSends s;
  s.run(100.5, {});
  ASSERT_EQ(s.at.size(), 11u);
  for (std::size_t k = 0; k < s.at.size(); ++k) EXPECT_NEAR(s.at[k], 10.0 * k, 1e-6);
}

TEST(SendPacer, AChangeBetweenSendsGoesAtOnceAndTheGridRestartsFromIt) {
  PacedSends s;
  s.run(43.5, {33.0});  // grid 0..30, the change at 33
  ASSERT_GE(s.at.size(), 6u);
  EXPECT_NEAR(s.at[3], 30.0, 1e-6);
  EXPECT_NEAR(s.at[4], 33.0, 1e-6);  // not at 40
  EXPECT_NEAR(s.at[5], 43.0, 1e-6);  // the grid from the change
}

TEST(SendPacer, AStreamOfChangesSendsNoMoreThanTheRateOnAverage) {
  PacedSends s;
  std::vector<double> changes;  // a controller at 240 Hz, every command new
  for (double t = 1.0; t < 10000.0; t += 1000.0 / 240.0) changes.push_back(t);
  s.run(10000.0, changes);
  // 10 s at 100 Hz: the grid's 1000, and at most the changes' credit
  // (2, and a quarter of the rate: 250) more.
  EXPECT_LE(s.at.size(), 1u + 1000u + 250u + 2u);
  EXPECT_GE(s.at.size(), 1000u);
  for (std::size_t k = 1; k < s.at.size(); ++k) EXPECT_LE(s.at[k] - s.at[k - 1], 10.0 + 1e-6);
}

TEST(SendPacer, SparseChangesWaitForNothing) {
  PacedSends s;
  std::vector<double> changes;  // a collector's steps every 500 ms, at odd phases
  for (int k = 0; k < 20; ++k) changes.push_back(7.3 + 500.0 * k + 0.37 * k);
  s.run(10000.0, changes);
  for (double c : changes) {
    const bool sent_at_once =
        std::any_of(s.at.begin(), s.at.end(), [&](double t) { return std::abs(t - c) < 1e-6; });
    EXPECT_TRUE(sent_at_once) << "the change at " << c << " ms";
  }
}

TEST(SendPacer, ASendThatOverrunsTheGridIsLateAndTheGridRestarts) {
  PacedSends s;
  s.pacer.sent(s.ms(0));
  EXPECT_FALSE(s.pacer.late(s.ms(4)));
  EXPECT_TRUE(s.pacer.late(s.ms(25)));  // the send took 25 ms of a 10 ms grid
  EXPECT_EQ(s.pacer.due(false), s.ms(25));
}

}  // namespace
}  // namespace radio
}  // namespace prismbot
