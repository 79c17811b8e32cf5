#include "prismbot/collect/collector_nodelet.h"

#include <algorithm>
#include <pluginlib/class_list_macros.hpp>
#include <sstream>

#include "prismbot/ExcitationStep.h"
#include "prismbot/MotorCommand.h"
#include "prismbot/collect/command_list.h"
#include "prismbot/common/ros_motor_command.h"
#include "prismbot/common/ros_params.h"
#include "prismbot/common/ros_robot.h"

namespace prismbot {
namespace collect {

CollectorNodelet::~CollectorNodelet() {
  if (cmd_pub_ && ros::ok()) send(MotorPwm::zeros(params_.excitation.motors), false);
}

void CollectorNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  try {
    const ros_util::ParamReader p(pnh, collectorParamTable());
    for (const std::string& w : p.unknown()) NODELET_WARN_STREAM("collector: " << w);
    ExcitationParams& ex = params_.excitation;
    ros_util::refuseRenamedRobotParameter(pnh);
    params_.robot = p.text("robot_file");
    ex.motors = ros_util::loadRobot(pnh.resolveName("robot_file"), params_.robot).motorCount();
    ex.levels = p.numbers("levels");
    params_.commands_file = p.text("commands_file");
    if (!params_.commands_file.empty()) {
      try {
        ex.commands = loadCommandList(params_.commands_file);
      } catch (const std::invalid_argument& e) {
        p.fail("commands_file", e.what());
      }
    }
    ex.repeats = p.whole("repeats");
    ex.delay_probes = p.whole("delay_probes");
    ex.step = p.number("step");
    ex.seed = static_cast<std::uint64_t>(p.whole("seed"));
    ex.area.x_min = p.number("area/x_min");
    ex.area.x_max = p.number("area/x_max");
    ex.area.y_min = p.number("area/y_min");
    ex.area.y_max = p.number("area/y_max");
    ex.area.margin = p.number("area/margin");
    ex.return_pwm = p.number("return_pwm");
    ex.return_gain = p.number("return_gain");
    ex.return_mode = p.text("return_mode");
    ex.return_facing = p.number("return_facing");
    params_.stale_timeout = p.number("stale_timeout");
    params_.shutdown_when_done = p.flag("shutdown_when_done");
    params_.min_subscribers = p.whole("min_subscribers");
    try {
      schedule_ = std::make_unique<ExcitationSchedule>(params_.excitation);
    } catch (const std::invalid_argument& e) {
      throw ros_util::ParameterError("parameter " + pnh.getNamespace() + "/" + e.what());
    }
  } catch (const std::exception& e) {
    NODELET_FATAL_STREAM("collector not started: " << e.what());
    throw;
  }
  cmd_pub_ = nh.advertise<MotorCommand>("cmd", 10);
  step_pub_ = nh.advertise<prismbot::ExcitationStep>("excitation", 10);
  pose_sub_ =
      nh.subscribe("pose", 10, &CollectorNodelet::onPose, this, ros::TransportHints().tcpNoDelay());
  step_timer_ =
      nh.createTimer(ros::Duration(params_.excitation.step), &CollectorNodelet::onStep, this);
  // The step's command again every 50 ms, so the radio's command timeout
  // (0.2 s) only fires when the collector is gone.
  keepalive_timer_ = nh.createTimer(ros::Duration(0.05), &CollectorNodelet::onKeepAlive, this);
  NODELET_INFO_STREAM("collector: "
                      << schedule_->commands() << " commands of " << params_.excitation.motors
                      << " motors x " << params_.excitation.repeats << " steps of "
                      << params_.excitation.step << " s = " << schedule_->plannedDuration() / 60.0
                      << " min of robot time, plus returns from the edge");
}

void CollectorNodelet::onPose(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  const auto& q = msg->pose.orientation;
  const Pose2D p = planarPose(msg->pose.position.x, msg->pose.position.y, q.x, q.y, q.z, q.w);
  if (!isFinite(p)) return;  // no fresh pose: the schedule pauses on its stale timeout
  std::lock_guard<std::mutex> lock(mutex_);
  pose_ = p;
  pose_stamp_ = msg->header.stamp;
}

MotorCommand CollectorNodelet::publishCommand(const MotorPwm& pwm, const ros::Time& now) {
  const MotorCommand cmd = ros_util::motorCommand(pwm, now);
  cmd_pub_.publish(cmd);
  current_ = pwm;
  return cmd;
}

void CollectorNodelet::onKeepAlive(const ros::TimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (current_) publishCommand(*current_, ros::Time::now());
}

void CollectorNodelet::send(const MotorPwm& pwm, bool usable, bool probe) {
  const ros::Time now = ros::Time::now();
  const MotorCommand cmd = publishCommand(pwm, now);
  prismbot::ExcitationStep step;
  step.header.stamp = now;
  step.index = schedule_
                   ? static_cast<std::uint32_t>(schedule_->usableSteps() +
                                                schedule_->returnSteps() + schedule_->probeSteps())
                   : 0;
  step.pwm = cmd.pwm;
  step.duration = schedule_ ? schedule_->params().step : 0.0;
  step.usable = usable;
  step.probe = probe;
  step_pub_.publish(step);
}

void CollectorNodelet::logProgress() const {
  const std::vector<int>& c = schedule_->usableCounts();
  std::ostringstream s;
  s << "collector: " << schedule_->usableSteps() << "/" << schedule_->totalUsableSteps()
    << " usable steps, " << schedule_->returnSteps() << " returns; per command (kPWM):";
  for (std::size_t i = 0; i < c.size(); ++i) {
    s << " ";
    const MotorPwm p = schedule_->commandPwm(i);
    for (int m = 0; m < p.motors(); ++m) s << (m ? "/" : "") << p[m] / 1000;
    s << ":" << c[i];
  }
  NODELET_INFO_STREAM(s.str());
}

void CollectorNodelet::onStep(const ros::TimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  const bool stale = !pose_ || (ros::Time::now() - pose_stamp_).toSec() > params_.stale_timeout;
  if (stale) {
    // No pose, no data and no safe way to keep the robot inside: stop and wait.
    if (!paused_) NODELET_WARN("collector: no fresh pose, motors stopped, schedule paused");
    paused_ = true;
    send(MotorPwm::zeros(params_.excitation.motors), false);
    return;
  }
  if (paused_) NODELET_INFO("collector: pose back, schedule resumed");
  paused_ = false;
  // A step nobody records, or no robot hears, is a step lost: wait for both first.
  if (schedule_->usableSteps() + schedule_->returnSteps() == 0 &&
      (static_cast<int>(step_pub_.getNumSubscribers()) < params_.min_subscribers ||
       cmd_pub_.getNumSubscribers() == 0)) {
    NODELET_INFO_THROTTLE(5.0, "collector: waiting for the robot on %s and %d recorder(s) on %s",
                          cmd_pub_.getTopic().c_str(), params_.min_subscribers,
                          step_pub_.getTopic().c_str());
    send(MotorPwm::zeros(params_.excitation.motors), false);
    return;
  }
  if (schedule_->done()) {
    send(MotorPwm::zeros(params_.excitation.motors), false);
    finished_ = true;
    logProgress();
    NODELET_INFO("collector: schedule complete, motors stopped");
    if (params_.shutdown_when_done) ros::requestShutdown();
    return;
  }
  const ExcitationStep s = schedule_->next(*pose_);
  send(s.pwm, s.usable, s.probe);
  if ((s.index + 1) % 40 == 0) logProgress();
}

}  // namespace collect
}  // namespace prismbot

PLUGINLIB_EXPORT_CLASS(prismbot::collect::CollectorNodelet, nodelet::Nodelet)
