#include "prismbot/radio/robot_link.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace prismbot {
namespace radio {

void validate(const RobotLinkConfig& c) {
  auto check = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };
  check(c.radio.channel >= 0 && c.radio.channel <= 125, "channel must be 0..125");
  check(c.radio.power >= 0 && c.radio.power <= 3, "power must be 0..3 (-18, -12, -6, 0 dBm)");
  check(c.radio.retries >= 0 && c.radio.retries <= 15, "retries must be 0..15");
  check(c.radio.ack_payload_bytes >= 0 && c.radio.ack_payload_bytes <= 32,
        "ack_payload_bytes must be 0..32");
  check(c.command_timeout_s > 0 && c.command_timeout_s <= 1.0,
        "command_timeout must be in (0, 1] s: the firmware keeps driving for 2 s on its own");
  check(c.max_pwm >= 1000 && c.max_pwm <= 60000, "max_pwm must be 1000..60000");
  check(c.window >= 1, "window must be at least 1");
  check(c.error_ack_ratio >= 0 && c.error_ack_ratio <= c.warn_ack_ratio && c.warn_ack_ratio <= 1,
        "need 0 <= error_ack_ratio <= warn_ack_ratio <= 1");
  check(c.no_ack_error_s > 0, "no_ack_error must be positive");
  check(static_cast<int>(c.outputs.size()) >= kMinMotors &&
            static_cast<int>(c.outputs.size()) <= kMaxMotors,
        "outputs: a Prism bot has 2 to 4 motors");
  for (std::size_t i = 0; i < c.outputs.size(); ++i) {
    check(c.outputs[i] >= 1 && c.outputs[i] <= 4, "outputs: each must be M1..M4 (1..4)");
    for (std::size_t j = 0; j < i; ++j) {
      check(c.outputs[i] != c.outputs[j],
            "outputs: M" + std::to_string(c.outputs[i]) + " is wired twice");
    }
  }
  if (c.firmware == Firmware::Prism) {
    const bool m4_m1 = c.outputs.size() == 2 && ((c.outputs[0] == 4 && c.outputs[1] == 1) ||
                                                 (c.outputs[0] == 1 && c.outputs[1] == 4));
    check(m4_m1,
          "firmware: the Prism firmware's packet drives exactly M4 and M1; a robot of other "
          "outputs or more motors needs the stock firmware");
  }
  check(c.log_polls >= 0 && c.log_polls <= 8, "log_polls must be 0..8");
  check(c.log_budget_s >= 0, "log_budget_s must not be negative");
  if (!c.logging.blocks.empty()) validate(c.logging);
}

namespace {

double seconds(SteadyClock::time_point t) {
  return std::chrono::duration<double>(t.time_since_epoch()).count();
}

// An ack payload that holds a packet (an empty one, or a null packet, holds none).
bool carriesPacket(const Bytes& payload) { return !payload.empty() && !crtp::isNull(payload[0]); }

}  // namespace

const char* toString(ZeroReason r) {
  switch (r) {
    case ZeroReason::None:
      return "none";
    case ZeroReason::NoCommand:
      return "no command yet";
    case ZeroReason::Stale:
      return "command timed out";
    case ZeroReason::AfterReconnect:
      return "waiting for a command newer than the reconnect";
    case ZeroReason::Stopping:
      return "stopping";
  }
  return "?";
}

RobotLink::RobotLink(RobotLinkConfig config, std::shared_ptr<SharedDongle> dongle, Logger log)
    : config_(std::move(config)), dongle_(std::move(dongle)), log_(std::move(log)) {
  validate(config_);
  command_ = MotorPwm::zeros(motors());
  if (dongle_) dongle_->attach();
}

RobotLink::~RobotLink() {
  if (dongle_) dongle_->detach();
}

bool RobotLink::setCommand(const MotorPwm& pwm, SteadyClock::time_point now) {
  if (pwm.motors() != motors()) {
    throw std::invalid_argument("a command of " + std::to_string(pwm.motors()) +
                                " PWM values for a robot of " + std::to_string(motors()) +
                                " motors");
  }
  std::lock_guard<std::mutex> lock(mutex_);
  // New to the robot: none before, or the last one aged out (zeros went out since).
  bool clamped = false,
       changed = !have_command_ || std::chrono::duration<double>(now - command_time_).count() >
                                       config_.command_timeout_s;
  for (int i = 0; i < motors(); ++i) {
    clamped = clamped || pwm[i] > config_.max_pwm;
    const unsigned v = std::min<unsigned>(pwm[i], config_.max_pwm);
    changed = changed || command_[i] != v;
    command_[i] = v;
  }
  if (clamped) ++totals_.clamped_commands;
  command_time_ = now;
  command_generation_ = dongle_->generation();
  have_command_ = true;
  return changed;
}

ExchangeResult RobotLink::exchange(const SharedDongle::PacketMaker& make,
                                   SteadyClock::time_point now) {
  ExchangeResult r = dongle_->exchange(config_.radio, make, now);
  if (r.generation > seen_generation_) {
    if (seen_generation_ > 0) ++totals_.reconnects;
    seen_generation_ = r.generation;
  }
  if (r.outcome == ExchangeResult::Outcome::NotConnected) {
    ++totals_.not_connected;
    return r;
  }
  if (r.outcome == ExchangeResult::Outcome::Failed) {
    ++totals_.failed;
    window_.push_back({false, 0, 0});
  } else {
    ++totals_.sent;
    if (r.reply.ack.acked) {
      ++totals_.acked;
      last_ack_ = now;
      ever_acked_ = true;
    }
    window_.push_back({r.reply.ack.acked, r.reply.ack.retransmits, r.round_trip_s});
    if (r.reply.ack.acked && logging_ && carriesPacket(r.reply.payload)) {
      for (auto& s : logging_->handle(r.reply.payload, seconds(now))) samples_.push_back(s);
    }
    // A stock firmware's answer to one of our parameter writes: an error
    // means the robot is not driven (a firmware without motorPowerSet stays
    // still), which must not go unsaid.
    if (r.reply.ack.acked && config_.firmware == Firmware::Stock) {
      if (const auto a = parseParamSetAnswer(r.reply.payload); a && a->result != 0) {
        ++totals_.param_errors;
        const std::string what = a->group + "." + a->name + ": " + paramErrorName(a->result);
        if (what != totals_.last_param_error) {
          logTo(log_, LogLevel::Error,
                "the firmware refused the parameter write " + what +
                    (a->result == 2 ? " (a firmware built without motorPowerSet cannot be "
                                      "driven: flash one with it, or the Prism firmware)"
                                    : ""));
        }
        totals_.last_param_error = what;
      }
    }
    totals_.max_rtt_ms = std::max(totals_.max_rtt_ms, 1e3 * r.round_trip_s);
  }
  while (static_cast<int>(window_.size()) > config_.window) window_.pop_front();
  return r;
}

void RobotLink::choose(SteadyClock::time_point now, unsigned long generation, LinkTick& t) const {
  ZeroReason reason = ZeroReason::None;
  if (!have_command_) {
    reason = ZeroReason::NoCommand;
  } else if (std::chrono::duration<double>(now - command_time_).count() >
             config_.command_timeout_s) {
    reason = ZeroReason::Stale;
  } else if (command_generation_ != generation) {
    reason = ZeroReason::AfterReconnect;
  }
  t.pwm = reason == ZeroReason::None ? command_ : MotorPwm::zeros(motors());
  t.zero_reason = reason;
}

LinkTick RobotLink::tick(SteadyClock::time_point now) {
  const auto started = SteadyClock::now();  // the tick's own duration, whatever `now` says
  std::lock_guard<std::mutex> lock(mutex_);
  if (started_ == SteadyClock::time_point{}) started_ = now;
  LinkTick t;
  t.pwm = MotorPwm::zeros(motors());
  unsigned long chosen_on = 0;
  // Chosen once the dongle is open, so the first packet after a reconnect is
  // zeros; a later packet of the same tick on a newer connection is zeros too.
  auto pick = [&](unsigned long g) {
    if (chosen_on == 0) {
      chosen_on = g;
      choose(now, g, t);
    } else if (g != chosen_on) {
      t.pwm = MotorPwm::zeros(motors());
      t.zero_reason = ZeroReason::AfterReconnect;
    }
  };
  // Motor i of the command (command order) on its output.
  auto stockMotor = [&](int i) {
    return [&, i](unsigned long g) {
      pick(g);
      return stockMotorPower(config_.outputs[static_cast<std::size_t>(i)],
                             static_cast<std::uint16_t>(t.pwm[i]));
    };
  };
  if (config_.firmware == Firmware::Prism) {
    t.packets = 1;
    t.last = exchange(
        [&](unsigned long g) {
          pick(g);
          return prismPacket(t.pwm);
        },
        now);
  } else {
    // motorPowerSet.enable once per connection, then every motor in command
    // order (the thesis robot: M4, its left, then M1, its right).
    bool enabling = false;
    t.last = exchange(
        [&](unsigned long g) {
          enabling = stock_enabled_generation_ != g;
          if (!enabling) return stockMotor(0)(g);
          pick(g);
          return stockMotorsEnable(true);
        },
        now);
    t.packets = 1;
    int next = enabling ? 0 : 1;
    if (t.last.outcome == ExchangeResult::Outcome::Sent && enabling) {
      stock_enabled_generation_ = t.last.generation;
    }
    for (; next < motors() && t.last.outcome == ExchangeResult::Outcome::Sent; ++next) {
      t.last = exchange(stockMotor(next), now);
      ++t.packets;
    }
  }
  logTick(now, started, t);
  if (t.last.outcome == ExchangeResult::Outcome::NotConnected) {
    t.zero_reason = ZeroReason::AfterReconnect;  // nothing went out; resume only when fresh
    t.pwm = MotorPwm::zeros(motors());
    t.packets = 0;
  }
  if (t.zero_reason != zero_reason_ && t.zero_reason != ZeroReason::None) {
    logTo(log_, LogLevel::Warn, std::string("sending zeros: ") + toString(t.zero_reason));
  }
  zero_reason_ = t.zero_reason;
  return t;
}

void RobotLink::logTick(SteadyClock::time_point now, SteadyClock::time_point started, LinkTick& t) {
  // Every few ticks a request goes out even past the budget (a slow link
  // still gets logging set up, at a fifth of the rate).
  constexpr int kForcedEvery = 5;
  auto in_budget = [&] {
    return std::chrono::duration<double>(SteadyClock::now() - started).count() <
           config_.log_budget_s;
  };
  const bool acked = t.last.outcome == ExchangeResult::Outcome::Sent && t.last.reply.ack.acked;
  if (!config_.logging.blocks.empty() && acked &&
      (!logging_ || logging_generation_ != t.last.generation)) {
    // The motor packet's own payload was read before the client existed.
    logging_ = std::make_unique<LogClient>(config_.logging, log_);
    logging_generation_ = t.last.generation;
  }
  if (logging_ && acked) {
    ExchangeResult r = t.last;
    if (in_budget() || ++ticks_without_request_ >= kForcedEvery) {
      if (const auto request = logging_->nextRequest(seconds(now))) {
        r = exchange([&request](unsigned long) { return *request; }, now);
        ++t.log_packets;
        ticks_without_request_ = 0;
      }
    }
    for (int i = 0; i < config_.log_polls && r.outcome == ExchangeResult::Outcome::Sent &&
                    r.reply.ack.acked && carriesPacket(r.reply.payload) && in_budget();
         ++i) {
      r = exchange([](unsigned long) { return crtp::ping(); }, now);
      ++t.log_packets;
    }
  }
  t.samples = std::move(samples_);
  samples_.clear();
}

bool RobotLink::stopMotors(SteadyClock::time_point now, int tries) {
  std::lock_guard<std::mutex> lock(mutex_);
  zero_reason_ = ZeroReason::Stopping;
  have_command_ = false;
  auto acked = [this, now](const Bytes& packet) {
    const ExchangeResult r = exchange([&packet](unsigned long) { return packet; }, now);
    return r.outcome == ExchangeResult::Outcome::Sent && r.reply.ack.acked;
  };
  for (int i = 0; i < tries; ++i) {
    if (config_.firmware == Firmware::Prism) {
      if (acked(motorPacket(0, 0))) return true;
      continue;
    }
    bool all = true;
    for (int output : config_.outputs) all = all && acked(stockMotorPower(output, 0));
    if (all && acked(stockMotorsEnable(false))) return true;
  }
  return false;
}

Bytes RobotLink::prismPacket(const MotorPwm& pwm) const {
  const int m4 = config_.outputs[0] == 4 ? 0 : 1;
  return motorPacket(static_cast<std::uint16_t>(pwm[m4]), static_cast<std::uint16_t>(pwm[1 - m4]));
}

LinkSummary RobotLink::summary(SteadyClock::time_point now) const {
  std::lock_guard<std::mutex> lock(mutex_);
  LinkSummary s = totals_;
  s.connected = dongle_->connected();
  s.dongle = dongle_->describe();
  s.firmware = dongle_->firmware();
  s.last_error = dongle_->lastError();
  s.zero_reason = zero_reason_;
  s.command_age_s =
      have_command_ ? std::chrono::duration<double>(now - command_time_).count() : -1.0;
  if (logging_) {
    s.logging = LogClient::toString(logging_->state());
    s.logging_error = logging_->error();
    s.log_samples = logging_->samples();
    s.log_malformed = logging_->malformed();
  } else if (!config_.logging.blocks.empty()) {
    s.logging = "waiting for the robot";
  }
  int acked = 0, retries = 0, timed = 0;
  double rtt = 0;
  for (const Sample& x : window_) {
    if (x.acked) {
      ++acked;
      retries += x.retries;
    }
    if (x.rtt_s > 0) {
      rtt += x.rtt_s;
      ++timed;
    }
  }
  s.ack_ratio = window_.empty() ? 0 : static_cast<double>(acked) / window_.size();
  s.mean_retries = acked > 0 ? static_cast<double>(retries) / acked : 0;
  s.mean_rtt_ms = timed > 0 ? 1e3 * rtt / timed : 0;
  const double since_ack =
      std::chrono::duration<double>(now - (ever_acked_ ? last_ack_ : started_)).count();
  const bool running = started_ != SteadyClock::time_point{};
  char b[200];
  if (!s.connected) {
    s.level = LinkLevel::Error;
    s.message =
        "no dongle: " + (s.last_error.empty() ? std::string("not opened yet") : s.last_error);
  } else if (s.param_errors > 0) {
    s.level = LinkLevel::Error;
    s.message = "the firmware refused a motor parameter (" + s.last_param_error +
                "): the robot is not driven";
  } else if (window_.size() >= 10 && s.ack_ratio < config_.error_ack_ratio) {
    s.level = LinkLevel::Error;
    std::snprintf(b, sizeof b,
                  "robot not answering: %.0f%% of packets acked (out of range, off, or on "
                  "another channel/address?)",
                  100 * s.ack_ratio);
    s.message = b;
  } else if (running && since_ack > config_.no_ack_error_s) {
    s.level = LinkLevel::Error;
    std::snprintf(b, sizeof b, "no ack from the robot for %.2f s", since_ack);
    s.message = b;
  } else if (s.ack_ratio < config_.warn_ack_ratio || s.mean_retries > 2) {
    s.level = LinkLevel::Warn;
    std::snprintf(b, sizeof b, "weak link: %.0f%% acked, %.1f retries per packet",
                  100 * s.ack_ratio, s.mean_retries);
    s.message = b;
  } else if (!s.logging_error.empty()) {
    // The motors are driven; the robot's senses are not read.
    s.level = LinkLevel::Warn;
    s.message = "logging failed: " + s.logging_error;
  } else {
    s.level = LinkLevel::Ok;
    s.message = zero_reason_ == ZeroReason::None
                    ? "driving"
                    : std::string("sending zeros: ") + toString(zero_reason_);
  }
  return s;
}

}  // namespace radio
}  // namespace prismbot
