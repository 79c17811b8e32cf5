#include "prismbot/control/collector_nodelet.h"

#include <algorithm>
#include <pluginlib/class_list_macros.hpp>
#include <sstream>

#include "prismbot/ExcitationStep.h"
#include "prismbot/MotorCommand.h"
#include "prismbot/common/ros_params.h"

namespace prismbot {
namespace control {

CollectorNodelet::~CollectorNodelet() {
  if (cmd_pub_ && ros::ok()) send(MotorPwm{0, 0}, false);
}

void CollectorNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  ExcitationParams ex;
  try {
    const ros_util::ParamReader p(pnh);
    if (pnh.hasParam("levels")) {
      std::vector<double> levels;
      if (!pnh.getParam("levels", levels)) p.fail("levels", "expected a list of PWM values");
      ex.levels = levels;
    }
    ex.repeats = p.getInt("repeats", ex.repeats, 1, 100000);
    ex.step = p.getDouble("step", ex.step, 0.01, 10);
    ex.seed = static_cast<std::uint64_t>(p.getInt("seed", 1, 0, 1 << 30));
    ex.area.x_min = p.getDouble("area/x_min", ex.area.x_min, -100, 100);
    ex.area.x_max = p.getDouble("area/x_max", ex.area.x_max, -100, 100);
    ex.area.y_min = p.getDouble("area/y_min", ex.area.y_min, -100, 100);
    ex.area.y_max = p.getDouble("area/y_max", ex.area.y_max, -100, 100);
    ex.area.margin = p.getDouble("area/margin", ex.area.margin, 0, 10);
    ex.return_pwm = p.getDouble("return_pwm", ex.return_pwm, 0, 65535);
    ex.return_gain = p.getDouble("return_gain", ex.return_gain, 0, 1e7);
    stale_timeout_ = p.getDouble("stale_timeout", stale_timeout_, 0.01, 5);
    shutdown_when_done_ = p.getBool("shutdown_when_done", shutdown_when_done_);
    min_subscribers_ = p.getInt("min_subscribers", min_subscribers_, 0, 100);
    try {
      schedule_ = std::make_unique<ExcitationSchedule>(ex);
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
  step_timer_ = nh.createTimer(ros::Duration(ex.step), &CollectorNodelet::onStep, this);
  // The step's command again every 50 ms, so the radio's command timeout
  // (0.2 s) only fires when the collector is gone.
  keepalive_timer_ = nh.createTimer(ros::Duration(0.05), &CollectorNodelet::onKeepAlive, this);
  NODELET_INFO_STREAM("collector: " << schedule_->pairs() << " PWM pairs x " << ex.repeats
                                    << " steps of " << ex.step
                                    << " s = " << schedule_->plannedDuration() / 60.0
                                    << " min of robot time, plus returns from the edge");
}

void CollectorNodelet::onPose(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  const auto& q = msg->pose.orientation;
  Pose2D p{msg->pose.position.x, msg->pose.position.y, yawFromQuaternion(q.x, q.y, q.z, q.w)};
  if (!isFinite(p)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  pose_ = p;
  pose_stamp_ = msg->header.stamp;
}

void CollectorNodelet::publishCommand(const MotorPwm& pwm, const ros::Time& now) {
  MotorCommand cmd;
  cmd.header.stamp = now;
  cmd.left = static_cast<std::uint16_t>(pwm.left);
  cmd.right = static_cast<std::uint16_t>(pwm.right);
  cmd_pub_.publish(cmd);
  current_ = pwm;
}

void CollectorNodelet::onKeepAlive(const ros::TimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (current_) publishCommand(*current_, ros::Time::now());
}

void CollectorNodelet::send(const MotorPwm& pwm, bool usable) {
  const ros::Time now = ros::Time::now();
  publishCommand(pwm, now);
  MotorCommand cmd;
  cmd.left = static_cast<std::uint16_t>(pwm.left);
  cmd.right = static_cast<std::uint16_t>(pwm.right);
  prismbot::ExcitationStep step;
  step.header.stamp = now;
  step.index = schedule_
                   ? static_cast<std::uint32_t>(schedule_->usableSteps() + schedule_->returnSteps())
                   : 0;
  step.left = cmd.left;
  step.right = cmd.right;
  step.duration = schedule_ ? schedule_->params().step : 0.0;
  step.usable = usable;
  step_pub_.publish(step);
}

void CollectorNodelet::logProgress() const {
  const std::vector<int>& c = schedule_->usableCounts();
  std::ostringstream s;
  s << "collector: " << schedule_->usableSteps() << "/" << schedule_->totalUsableSteps()
    << " usable steps, " << schedule_->returnSteps() << " returns; per pair:";
  for (std::size_t i = 0; i < c.size(); ++i) {
    const MotorPwm p = schedule_->pairPwm(i);
    s << " " << p.left / 1000 << "k/" << p.right / 1000 << "k:" << c[i];
  }
  NODELET_INFO_STREAM(s.str());
}

void CollectorNodelet::onStep(const ros::TimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  const bool stale = !pose_ || (ros::Time::now() - pose_stamp_).toSec() > stale_timeout_;
  if (stale) {
    // No pose, no data and no safe way to keep the robot inside: stop and wait.
    if (!paused_) NODELET_WARN("collector: no fresh pose, motors stopped, schedule paused");
    paused_ = true;
    send(MotorPwm{0, 0}, false);
    return;
  }
  if (paused_) NODELET_INFO("collector: pose back, schedule resumed");
  paused_ = false;
  // A step nobody records, or no robot hears, is a step lost: wait for both first.
  if (schedule_->usableSteps() + schedule_->returnSteps() == 0 &&
      (static_cast<int>(step_pub_.getNumSubscribers()) < min_subscribers_ ||
       cmd_pub_.getNumSubscribers() == 0)) {
    NODELET_INFO_THROTTLE(5.0, "collector: waiting for the robot on %s and %d recorder(s) on %s",
                          cmd_pub_.getTopic().c_str(), min_subscribers_,
                          step_pub_.getTopic().c_str());
    send(MotorPwm{0, 0}, false);
    return;
  }
  if (schedule_->done()) {
    send(MotorPwm{0, 0}, false);
    finished_ = true;
    logProgress();
    NODELET_INFO("collector: schedule complete, motors stopped");
    if (shutdown_when_done_) ros::requestShutdown();
    return;
  }
  const ExcitationStep s = schedule_->next(*pose_);
  send(s.pwm, s.usable);
  if ((s.index + 1) % 40 == 0) logProgress();
}

}  // namespace control
}  // namespace prismbot

PLUGINLIB_EXPORT_CLASS(prismbot::control::CollectorNodelet, nodelet::Nodelet)
