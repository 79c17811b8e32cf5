#include "prismbot/radio/radio_nodelet.h"

#include <ros/master.h>

#include <pluginlib/class_list_macros.hpp>

#include "prismbot/RadioLink.h"
#include "prismbot/common/ros_diagnostics.h"
#include "prismbot/common/ros_motor_command.h"
#include "prismbot/common/ros_params.h"
#include "prismbot/radio/ros_radio_params.h"
#include "prismbot/radio/send_pacer.h"

namespace prismbot {
namespace radio {
namespace {

std::uint8_t diagnosticLevel(LinkLevel l) {
  switch (l) {
    case LinkLevel::Ok:
      return diagnostic_msgs::DiagnosticStatus::OK;
    case LinkLevel::Warn:
      return diagnostic_msgs::DiagnosticStatus::WARN;
    case LinkLevel::Error:
      return diagnostic_msgs::DiagnosticStatus::ERROR;
  }
  return diagnostic_msgs::DiagnosticStatus::ERROR;
}

}  // namespace

RadioNodelet::~RadioNodelet() {
  diagnostics_.reset();  // no report of a half-destroyed nodelet
  {
    std::lock_guard<std::mutex> lock(wake_mutex_);
    running_ = false;
  }
  wake_.notify_all();
  if (sender_.joinable()) sender_.join();  // within one send
  // The way out (unload, SIGINT and SIGTERM through the node shim): zeros
  // until the robot acknowledges them, before waiting for the master watch
  // (asleep for up to master_check_period, or in a slow master call): the
  // zeros follow the last command within one send period.
  const bool acked = link_ && link_->stopMotors(SteadyClock::now(), params_.stop_tries);
  if (master_watch_.joinable()) master_watch_.join();
  if (!link_) return;
  if (acked) {
    NODELET_INFO("motors stopped: the robot acknowledged zeros");
  } else {
    NODELET_ERROR(
        "could not confirm the motors stopped (no ack to %d zero packets); the "
        "Prism firmware's own watchdog stops them 2 s after the last packet%s",
        params_.stop_tries,
        params_.link.firmware == Firmware::Stock
            ? ", BUT STOCK FIRMWARE HAS NO WATCHDOG: power the robot off"
            : "");
  }
}

void RadioNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  try {
    params_ = readRadioParams(pnh);
    const Logger log = ros_util::rosLogger(getName());
    dongle_ = DongleHub::get(params_.dongle, libusbOpener(log), log);
    link_ = std::make_unique<RobotLink>(params_.link, dongle_, log);
    try {
      dongle_->openNow(SteadyClock::now());
    } catch (const UsbError& e) {
      if (e.kind() == UsbErrorKind::AccessDenied || e.kind() == UsbErrorKind::Busy ||
          !params_.wait_for_dongle) {
        throw;
      }
      NODELET_ERROR_STREAM(e.what() << "; retrying until it appears (wait_for_dongle)");
    }
  } catch (const std::exception& e) {
    NODELET_FATAL_STREAM("radio not started: " << e.what());
    link_.reset();
    throw;
  }
  if (params_.link.firmware == Firmware::Stock) {
    NODELET_WARN(
        "firmware: stock. Stock Crazyflie firmware has NO motor watchdog: if this "
        "driver, the radio or the dongle dies, the motors keep the last PWM until the "
        "robot is powered off. Flash the Prism bot firmware for anything unattended.");
  }
  link_pub_ = nh.advertise<RadioLink>("radio_link", 100);
  if (!params_.link.logging.blocks.empty()) {
    senses_ = std::make_unique<ros_util::SensePublisher>(
        nh, params_.frame_id.empty()
                ? ros_util::robotNameFromNamespace(nh.getNamespace()) + "/base_link"
                : params_.frame_id);
  }
  cmd_sub_ =
      nh.subscribe("cmd", 10, &RadioNodelet::onCommand, this, ros::TransportHints().tcpNoDelay());
  diagnostics_ = std::make_unique<ros_util::DiagnosticsTask>(
      getNodeHandle(), getPrivateNodeHandle(), getName(), "radio link", params_.uri,
      params_.diagnostics_period,
      [this](diagnostic_updater::DiagnosticStatusWrapper& st) { fillDiagnostics(st); },
      ros_util::DiagnosticsTask::Clock::wall);
  running_ = true;
  sender_ = std::thread(&RadioNodelet::sendLoop, this);
  if (params_.master_check_period > 0)
    master_watch_ = std::thread(&RadioNodelet::watchMaster, this);
  NODELET_INFO_STREAM("radio " << params_.uri << " on " << dongle_->describe() << ", "
                               << params_.send_rate << " Hz, zeros after "
                               << params_.link.command_timeout_s << " s without cmd");
}

void RadioNodelet::onCommand(const MotorCommand::ConstPtr& msg) {
  // Without a master the command is not taken: it goes stale, and zeros go out.
  if (!master_ok_) return;
  try {
    const bool changed =
        link_->setCommand(ros_util::fromPwmField(msg->pwm, link_->motors()), SteadyClock::now());
    if (changed && params_.send_on_change) {
      {
        std::lock_guard<std::mutex> lock(wake_mutex_);
        changed_ = true;
      }
      wake_.notify_one();
    }
  } catch (const std::invalid_argument& e) {
    // Not this robot's command: dropped and counted; the last good one ages out.
    const unsigned long n = ++bad_commands_;
    NODELET_WARN_THROTTLE(1.0, "radio: command dropped (%lu so far): %s", n, e.what());
  }
}

void RadioNodelet::watchMaster() {
  const auto period = std::chrono::duration<double>(params_.master_check_period);
  while (running_) {
    const bool ok = ros::master::check();
    if (ok != master_ok_.exchange(ok)) {
      if (ok) {
        NODELET_INFO("the ROS master answers again: commands are taken");
      } else {
        NODELET_ERROR_STREAM("the ROS master does not answer: commands are ignored, zeros after "
                             << params_.link.command_timeout_s << " s");
      }
    }
    std::this_thread::sleep_for(period);
  }
}

void RadioNodelet::sendLoop() {
  SendPacer pacer(params_.send_rate, SteadyClock::now());
  while (running_) {
    const auto now = SteadyClock::now();
    const LinkTick t = link_->tick(now);
    pacer.sent(now);
    ++ticks_;
    if (senses_ && !t.samples.empty()) {
      // The samples' stamps are on the steady clock: onto ROS time through now.
      const ros::Time ros_now = ros::Time::now();
      const double steady_now = std::chrono::duration<double>(now.time_since_epoch()).count();
      for (const LogSample& s : t.samples) {
        senses_->publish(s, ros_now - ros::Duration(std::max(0.0, steady_now - s.stamp_s)));
      }
    }
    if (params_.publish_link) {
      RadioLink m;
      m.header.stamp = ros::Time::now();
      m.pwm = ros_util::pwmField(t.pwm);
      m.sent = t.last.outcome == ExchangeResult::Outcome::Sent;
      m.acked = m.sent && t.last.reply.ack.acked;
      m.retries = static_cast<std::uint8_t>(t.last.reply.ack.retransmits);
      m.status = t.last.reply.status;
      m.round_trip_ms = static_cast<float>(1e3 * t.last.round_trip_s);
      if (t.zero_reason != ZeroReason::None) m.zero_reason = toString(t.zero_reason);
      link_pub_.publish(m);
    }
    // A steady grid: a late tick is counted and the grid restarts from now
    // rather than bursting to catch up.
    if (pacer.late(SteadyClock::now())) ++late_ticks_;
    // Until the grid's next send, or sooner for a changed command.
    std::unique_lock<std::mutex> lock(wake_mutex_);
    for (auto due = pacer.due(changed_); running_ && SteadyClock::now() < due;
         due = pacer.due(changed_)) {
      wake_.wait_until(lock, due);
    }
    changed_ = false;
  }
}

void RadioNodelet::fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  const auto now = SteadyClock::now();
  const LinkSummary s = link_->summary(now);
  st.level = diagnosticLevel(s.level);
  st.message = s.message;
  auto add = [&st](const std::string& key, const std::string& value) {
    ros_util::addValue(st, key, value);
  };
  const auto number = ros_util::formatNumber;
  const unsigned long ticks = ticks_;
  const double elapsed = last_report_ == SteadyClock::time_point{}
                             ? 0
                             : std::chrono::duration<double>(now - last_report_).count();
  add("dongle", s.dongle);
  add("dongle firmware", number(s.firmware, "%.2f"));
  add("connected", s.connected ? "true" : "false");
  add("send rate Hz", number(elapsed > 0 ? (ticks - last_ticks_) / elapsed : 0, "%.1f"));
  // What this robot was given (the fleet's share of its dongle) and what the
  // dongle carries for every robot on it.
  add("target send rate Hz", number(params_.send_rate, "%.1f"));
  add("robots on this dongle", std::to_string(dongle_->links()));
  const unsigned long exchanges = dongle_->exchanges();
  add("dongle packets/s",
      number(elapsed > 0 ? (exchanges - last_exchanges_) / elapsed : 0, "%.1f"));
  add("late ticks", std::to_string(late_ticks_.load()));
  add("packets sent", std::to_string(s.sent));
  add("packets acked", std::to_string(s.acked));
  add("ack ratio", number(s.ack_ratio, "%.3f"));
  add("mean retries", number(s.mean_retries, "%.2f"));
  add("mean round trip ms", number(s.mean_rtt_ms, "%.3f"));
  add("max round trip ms", number(s.max_rtt_ms, "%.3f"));
  add("usb errors", std::to_string(s.failed));
  add("ticks without dongle", std::to_string(s.not_connected));
  add("reconnects", std::to_string(s.reconnects));
  add("clamped commands", std::to_string(s.clamped_commands));
  add("firmware parameter errors", std::to_string(s.param_errors));
  add("dropped commands (wrong motor count)", std::to_string(bad_commands_.load()));
  std::string outputs;
  for (int o : params_.link.outputs) outputs += (outputs.empty() ? "M" : ", M") + std::to_string(o);
  add("motor outputs", outputs);
  add("command age s", s.command_age_s < 0 ? "none" : number(s.command_age_s, "%.3f"));
  add("zeros because", toString(s.zero_reason));
  add("last usb error", s.last_error);
  add("firmware mode", params_.link.firmware == Firmware::Prism ? "prism" : "stock (NO watchdog)");
  add("logging", s.logging + (s.logging_error.empty() ? "" : ": " + s.logging_error));
  add("log samples", std::to_string(s.log_samples));
  add("log packets malformed", std::to_string(s.log_malformed));
  add("ROS master", params_.master_check_period <= 0 ? "not checked"
                    : master_ok_                     ? "answers"
                                                     : "does not answer: commands ignored");

  last_ticks_ = ticks;
  last_exchanges_ = exchanges;
  last_report_ = now;
}

}  // namespace radio
}  // namespace prismbot

PLUGINLIB_EXPORT_CLASS(prismbot::radio::RadioNodelet, nodelet::Nodelet)
