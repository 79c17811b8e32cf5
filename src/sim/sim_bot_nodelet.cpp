#include "prismbot/sim/sim_bot_nodelet.h"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <rosgraph_msgs/Clock.h>

#include <chrono>
#include <pluginlib/class_list_macros.hpp>

#include "prismbot/common/ros_diagnostics.h"
#include "prismbot/common/ros_motor_command.h"
#include "prismbot/common/ros_params.h"
#include "prismbot/common/ros_pose.h"
#include "prismbot/sim/plant_solver.h"

namespace prismbot {
namespace sim {

SimBotNodelet::~SimBotNodelet() {
  diagnostics_.reset();  // no report of a half-destroyed nodelet
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void SimBotNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  PlantConfig plant;
  try {
    const ros_util::ParamReader p(pnh, simBotParamTable());
    for (const std::string& w : p.unknown()) NODELET_WARN_STREAM("sim bot: " << w);
    params_.plant_file = p.text("plant_file");
    if (params_.plant_file.empty()) p.fail("plant_file", "is required and not set");
    params_.seed = p.whole("seed");
    params_.speedup = p.number("speedup");
    params_.publish_clock = p.flag("publish_clock");
    params_.clock_start = p.number("clock_start");
    params_.start.x = p.number("start_x");
    params_.start.y = p.number("start_y");
    params_.start.yaw = p.number("start_yaw");
    params_.world_frame = p.text("world_frame");
    params_.base_frame = p.text("base_frame");
    if (params_.base_frame.empty()) {
      params_.base_frame = ros_util::robotNameFromNamespace(nh.getNamespace()) + "/base_link";
    }
    params_.publish_tf = p.flag("publish_tf");
    params_.lockstep = p.flag("lockstep");
    params_.lockstep_timeout = p.number("lockstep_timeout");
    params_.senses = p.flag("senses");
    params_.battery_period = p.number("battery_period");
    if (!params_.publish_clock && params_.speedup != 1.0) {
      p.fail("speedup", "must be 1 when publish_clock is false (the sim then runs on wall time)");
    }
    plant = loadSolvedPlant(params_.plant_file);
  } catch (const std::exception& e) {
    NODELET_FATAL_STREAM("sim bot not started: " << e.what());
    throw;
  }

  rig_ = std::make_unique<SimRig>(plant, static_cast<std::uint64_t>(params_.seed), params_.start);
  if (params_.senses) {
    rig_->enableSenses(true);
    senses_ = std::make_unique<ros_util::SensePublisher>(nh, params_.base_frame);
  }
  base_time_ = params_.publish_clock ? params_.clock_start : ros::WallTime::now().toSec();

  pose_pub_ = nh.advertise<geometry_msgs::PoseStamped>("pose", 10);
  if (params_.publish_clock) clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  if (params_.publish_tf) tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  cmd_sub_ =
      nh.subscribe("cmd", 10, &SimBotNodelet::onCommand, this, ros::TransportHints().tcpNoDelay());
  tracked_sub_ = pnh.subscribe("tracked", 1, &SimBotNodelet::onTracked, this);
  lockstep_ = params_.lockstep && params_.publish_clock && params_.speedup != 1.0;
  if (lockstep_) {
    answer_sub_ = nh.subscribe("planner_answer", 100, &SimBotNodelet::onAnswer, this,
                               ros::TransportHints().tcpNoDelay());
  }
  diagnostics_ = std::make_unique<ros_util::DiagnosticsTask>(
      getNodeHandle(), getPrivateNodeHandle(), getName(), "sim bot lockstep",
      ros_util::robotNameFromNamespace(getNodeHandle().getNamespace()), 1.0,
      [this](diagnostic_updater::DiagnosticStatusWrapper& st) { fillDiagnostics(st); },
      ros_util::DiagnosticsTask::Clock::wall);

  NODELET_INFO_STREAM("sim bot '" << plant.name << "' from " << params_.plant_file << ", seed "
                                  << params_.seed << ", speed-up " << params_.speedup << ", "
                                  << plant.mocap.rate << " Hz mocap on " << pose_pub_.getTopic());
  running_ = true;
  thread_ = std::thread(&SimBotNodelet::run, this);
}

void SimBotNodelet::onCommand(const MotorCommand::ConstPtr& msg) {
  // In lockstep the planner's commands come from its answers, each at the end
  // of its solve; on cmd they would arrive early. What else comes on cmd while
  // a planner answers repeats the held command, except the stops: applied now.
  const std::optional<MotorPwm> pwm = commandOf(msg->pwm);
  if (!pwm || (answering_ && !pwm->isZero())) return;
  std::lock_guard<std::mutex> lock(rig_mutex_);
  // The command reaches the robot from the sim's present, whatever its stamp says.
  rig_->sendCommand(rig_->time(), *pwm);
}

std::optional<MotorPwm> SimBotNodelet::commandOf(const std::vector<std::uint16_t>& pwm) {
  try {
    return ros_util::fromPwmField(pwm, rig_->plant().motors());
  } catch (const std::invalid_argument& e) {
    const unsigned long n = ++rejected_commands_;
    NODELET_WARN_THROTTLE(1.0, "sim bot: command dropped (%lu so far): %s", n, e.what());
    return std::nullopt;
  }
}

void SimBotNodelet::onTracked(const std_msgs::Bool::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(rig_mutex_);
  rig_->setTracking(msg->data);
  NODELET_INFO("sim bot: motion capture %s", msg->data ? "tracking" : "occluded");
}

void SimBotNodelet::onAnswer(const PlannerAnswer::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(answer_mutex_);
    answers_.push_back(*msg);
    newest_answered_ = std::max(newest_answered_, msg->header.stamp.toSec() - base_time_);
    if (!answering_) NODELET_INFO("sim bot: the planner answers: lockstep on");
    answering_ = true;
  }
  answered_.notify_all();
}

void SimBotNodelet::awaitAnswer(double newest_stamp) {
  std::unique_lock<std::mutex> lock(answer_mutex_);
  const bool answered =
      answered_.wait_for(lock, std::chrono::duration<double>(params_.lockstep_timeout),
                         [&] { return !running_ || newest_answered_ >= newest_stamp - 1e-6; });
  if (!answered && running_) {
    answering_ = false;
    ++stats_.timeouts;
    NODELET_WARN(
        "sim bot: no planner answer for %.1f s of wall time: running free until the "
        "planner answers again",
        params_.lockstep_timeout);
  }
}

void SimBotNodelet::applyAnswers() {
  std::lock_guard<std::mutex> lock(answer_mutex_);
  while (!answers_.empty()) {
    const PlannerAnswer a = answers_.front();
    answers_.pop_front();
    ++stats_.answers;
    const double stamp = a.header.stamp.toSec() - base_time_;
    // The frame it answers (older ones were answered too, or replaced).
    double arrival = -1.0;
    while (!waiting_.empty() && waiting_.front().first <= stamp + 1e-6) {
      arrival = waiting_.front().second;
      waiting_.pop_front();
    }
    if (!a.solved || arrival < 0) continue;
    ++stats_.solves;
    stats_.max_solve = std::max(stats_.max_solve, a.solve_time);
    // The live worker starts a pose's solve when it arrives, or when the last
    // solve ends if that is later (an overrun: the pose waited).
    if (arrival < planner_free_at_ - 1e-9) ++stats_.overruns;
    const double end = std::max(arrival, planner_free_at_) + a.solve_time;
    planner_free_at_ = end;
    const std::optional<MotorPwm> pwm = commandOf(a.pwm);
    if (a.sent && pwm) {
      std::lock_guard<std::mutex> rig_lock(rig_mutex_);
      rig_->sendCommand(end, *pwm);
    }
  }
}

void SimBotNodelet::fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  LockstepStats now;
  {
    std::lock_guard<std::mutex> lock(answer_mutex_);
    now = stats_;
  }
  auto add = [&st](const std::string& key, const std::string& value) {
    ros_util::addValue(st, key, value);
  };
  add("lockstep", !lockstep_ ? "off" : (answering_ ? "on" : "waiting for a planner"));
  add("planner answers", std::to_string(now.answers));
  add("planner solves", std::to_string(now.solves));
  add("planner overruns", std::to_string(now.overruns));
  add("answer timeouts", std::to_string(now.timeouts));
  add("max solve ms", ros_util::formatNumber(1e3 * now.max_solve, "%.3f"));
  st.level = now.overruns > 0 ? diagnostic_msgs::DiagnosticStatus::WARN
                              : diagnostic_msgs::DiagnosticStatus::OK;
  st.message = now.overruns > 0 ? std::to_string(now.overruns) +
                                      " poses came while the planner's last solve still ran"
                                : (lockstep_ ? "in step with the planner" : "lockstep off");
}

void SimBotNodelet::publish(const MocapSample& s) {
  geometry_msgs::PoseStamped pose;
  pose.header.stamp = toRos(s.stamp);
  pose.header.frame_id = params_.world_frame;
  ros_util::setPlanarPose(pose.pose, s.pose.x, s.pose.y, s.pose.yaw);
  pose_pub_.publish(pose);
  if (tf_) tf_->sendTransform(ros_util::transformTo(pose, params_.base_frame));
}

void SimBotNodelet::publishSenses(const std::vector<ImuSample>& imu, double now, double volts) {
  // As the radio would give them: the firmware's names and units, its tick in ms.
  for (const ImuSample& s : imu) {
    LogSample l;
    l.block = "imu";
    l.tick_ms = static_cast<std::uint32_t>(std::llround(1e3 * s.t)) & 0xFFFFFF;
    l.values = {{"gyro.x", s.gyro.x()}, {"gyro.y", s.gyro.y()}, {"gyro.z", s.gyro.z()},
                {"acc.x", s.acc.x()},   {"acc.y", s.acc.y()},   {"acc.z", s.acc.z()}};
    senses_->publish(l, toRos(s.t));
  }
  if (now + 1e-9 >= next_battery_) {
    next_battery_ = now + params_.battery_period;
    LogSample l;
    l.block = "battery";
    l.tick_ms = static_cast<std::uint32_t>(std::llround(1e3 * now)) & 0xFFFFFF;
    l.values = {{"pm.vbat", volts}};
    senses_->publish(l, toRos(now));
  }
}

void SimBotNodelet::run() {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  const double clock_period = 0.004;  // s of sim time between /clock messages at least
  double next_clock = 0.0;
  while (running_ && ros::ok()) {
    std::vector<MocapSample> frames;
    std::vector<ImuSample> imu;
    double now = 0.0, volts = 0.0;
    {
      std::lock_guard<std::mutex> lock(rig_mutex_);
      frames = rig_->step();
      now = rig_->time();
      if (senses_) {
        imu = rig_->takeImu();
        volts = rig_->batteryVoltage();
      }
    }
    if (senses_) publishSenses(imu, now, volts);
    if (params_.publish_clock && (now >= next_clock || !frames.empty())) {
      rosgraph_msgs::Clock c;
      c.clock = toRos(now);
      clock_pub_.publish(c);
      next_clock = now + clock_period;
    }
    if (lockstep_ && !frames.empty()) {
      std::lock_guard<std::mutex> lock(answer_mutex_);
      for (const MocapSample& f : frames) waiting_.emplace_back(f.stamp, now);
      // Unanswered frames from before the planner answered are not waited for.
      while (waiting_.size() > 1000) waiting_.pop_front();
    }
    for (const MocapSample& f : frames) publish(f);
    if (lockstep_) {
      if (answering_ && !frames.empty()) awaitAnswer(frames.back().stamp);
      applyAnswers();
    }
    if (params_.speedup > 0.0) {
      const auto due = wall_start + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(now / params_.speedup));
      // Sleep only in slices of a couple of ms: finer sleeps cost more than they keep.
      if (due - Clock::now() > std::chrono::milliseconds(2)) std::this_thread::sleep_until(due);
    }
  }
}

}  // namespace sim
}  // namespace prismbot

PLUGINLIB_EXPORT_CLASS(prismbot::sim::SimBotNodelet, nodelet::Nodelet)
