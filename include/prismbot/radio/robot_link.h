// One robot on the radio, the safety core of the radio nodelet (no ROS).
// Every tick sends the latest motor command, or zeros when there is none,
// when it is older than command_timeout, or when the dongle has been
// reopened since it arrived (a robot never resumes on a command from before
// a reconnect). It keeps the link-quality figures that go to diagnostics.
#pragma once

#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "prismbot/common/motor_pwm.h"
#include "prismbot/common/robot_description.h"
#include "prismbot/radio/log_client.h"
#include "prismbot/radio/shared_dongle.h"

namespace prismbot {
namespace radio {

// The robot description's firmware: Prism (the Prism bot fork: legacy
// commander packet, M4 and M1, firmware watchdog) or Stock (stock Crazyflie
// firmware: motorPowerSet parameters, M1-M4, NO watchdog).
using Firmware = RobotFirmware;

struct RobotLinkConfig {
  RadioSettings radio;
  Firmware firmware = Firmware::Prism;
  // The Crazyflie output (1..4 for M1..M4) of each motor, in command order
  // (the robot file's): the thesis robot's left motor is on M4, its right on M1.
  std::vector<int> outputs{4, 1};
  double command_timeout_s = 0.2;  // older commands are replaced by zeros
  std::uint16_t max_pwm = 60000;   // the firmware's own cap
  int window = 100;                // exchanges the link quality is computed over
  double warn_ack_ratio = 0.9;     // below: WARN
  double error_ack_ratio = 0.5;    // below: ERROR (robot out of range or off)
  double no_ack_error_s = 0.5;     // no ack for this long: ERROR
  // The robot's own senses over CRTP logging (log_client.h); no blocks: off.
  // Requests go out after a tick's motor packets, one per tick, and only to a
  // robot that acknowledged them; the motor packets never wait for them.
  LogClientConfig logging;
  // Pings after a tick's packets while the robot's answers carry data (the
  // firmware queues its log packets and sends one per ack), at most this many.
  int log_polls = 2;
  // Logging's share of a tick: no logging exchange starts once the tick has
  // taken this long (s; the nodelet gives 0.4 of its send period), save one
  // request every few ticks so that a slow link still sets logging up.
  double log_budget_s = 0.004;
};
// Throws std::invalid_argument naming the field (outputs that the firmware
// cannot drive included: the Prism packet carries M4 and M1 only).
void validate(const RobotLinkConfig& c);

enum class ZeroReason { None, NoCommand, Stale, AfterReconnect, Stopping };
const char* toString(ZeroReason r);

struct LinkTick {
  MotorPwm pwm;  // what this tick put on the wire, one per motor (command order)
  ZeroReason zero_reason = ZeroReason::None;
  ExchangeResult last;  // the tick's last motor packet
  int packets = 0;      // motor packets sent this tick
  int log_packets = 0;  // logging requests and pings sent after them
  // What the robot's log blocks held, stamped on the steady clock (s since its epoch).
  std::vector<LogSample> samples;
};

enum class LinkLevel { Ok, Warn, Error };

struct LinkSummary {
  LinkLevel level = LinkLevel::Error;
  std::string message;
  bool connected = false;
  unsigned long sent = 0, acked = 0, failed = 0, not_connected = 0, reconnects = 0;
  unsigned long clamped_commands = 0;
  // Stock firmware: parameter writes the firmware answered with an error
  // (its answer rides on a later ack), and the last, e.g.
  // "motorPowerSet.m4: no such parameter".
  unsigned long param_errors = 0;
  std::string last_param_error;
  double ack_ratio = 0;     // over the window
  double mean_retries = 0;  // over the acked packets of the window
  double mean_rtt_ms = 0, max_rtt_ms = 0;
  double command_age_s = -1;  // -1: no command yet
  // Logging: "off", the client's state ("streaming", ...), and why it failed.
  std::string logging = "off";
  std::string logging_error;
  unsigned long log_samples = 0, log_malformed = 0;
  ZeroReason zero_reason = ZeroReason::NoCommand;
  std::string dongle;
  double firmware = 0;
  std::string last_error;
};

class RobotLink {
 public:
  RobotLink(RobotLinkConfig config, std::shared_ptr<SharedDongle> dongle, Logger log);
  ~RobotLink();
  RobotLink(const RobotLink&) = delete;
  RobotLink& operator=(const RobotLink&) = delete;

  // Throws std::invalid_argument for a command of another motor count (nothing changes).
  // True when the PWMs (after clamping) differ from the last command's, or
  // there was none, or it aged out (command_timeout): a command the robot
  // has not been sent yet.
  bool setCommand(const MotorPwm& pwm, SteadyClock::time_point now);
  int motors() const { return static_cast<int>(config_.outputs.size()); }
  LinkTick tick(SteadyClock::time_point now);
  // The way out: zeros (and, on stock firmware, the motors disabled), sent up
  // to `tries` times until the robot acknowledges. True when acknowledged.
  bool stopMotors(SteadyClock::time_point now, int tries);
  LinkSummary summary(SteadyClock::time_point now) const;
  const RobotLinkConfig& config() const { return config_; }

 private:
  struct Sample {
    bool acked;
    int retries;
    double rtt_s;
  };
  ExchangeResult exchange(const SharedDongle::PacketMaker& make, SteadyClock::time_point now);
  // The Prism firmware's packet for a command: thrust drives M4, yaw M1.
  Bytes prismPacket(const MotorPwm& pwm) const;
  // What to send on a dongle opened `generation` times.
  void choose(SteadyClock::time_point now, unsigned long generation, LinkTick& t) const;
  // The tick's logging exchanges, after its motor packets.
  void logTick(SteadyClock::time_point now, SteadyClock::time_point started, LinkTick& t);

  const RobotLinkConfig config_;
  const std::shared_ptr<SharedDongle> dongle_;
  const Logger log_;
  mutable std::mutex mutex_;
  bool have_command_ = false;
  MotorPwm command_;
  SteadyClock::time_point command_time_{};
  unsigned long command_generation_ = 0;
  unsigned long stock_enabled_generation_ = 0;
  unsigned long seen_generation_ = 0;
  ZeroReason zero_reason_ = ZeroReason::NoCommand;
  std::deque<Sample> window_;
  SteadyClock::time_point started_{};
  SteadyClock::time_point last_ack_{};
  bool ever_acked_ = false;
  LinkSummary totals_;
  // A new client for each connection of the dongle (the robot may have been
  // restarted meanwhile): its blocks are reset and made again.
  std::unique_ptr<LogClient> logging_;
  unsigned long logging_generation_ = 0;
  int ticks_without_request_ = 0;
  std::vector<LogSample> samples_;  // decoded from this tick's ack payloads
};

}  // namespace radio
}  // namespace prismbot
