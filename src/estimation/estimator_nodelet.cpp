#include "prismbot/estimation/estimator_nodelet.h"

#include <geometry_msgs/PoseWithCovarianceStamped.h>

#include <pluginlib/class_list_macros.hpp>

#include "prismbot/common/ros_motor_command.h"
#include "prismbot/common/ros_params.h"
#include "prismbot/common/ros_robot.h"

namespace prismbot {
namespace estimation {

EstimatorNodelet::~EstimatorNodelet() { diagnostics_.reset(); }

void EstimatorNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  try {
    const ros_util::ParamReader p(pnh, estimatorParamTable());
    for (const std::string& w : p.unknown()) NODELET_WARN_STREAM("estimator: " << w);
    params_.model_file = p.text("model_file");
    if (params_.model_file.empty()) p.fail("model_file", "is required and not set");
    params_.robot_file = p.text("robot_file");
    params_.use_gyro = p.flag("use_gyro");
    params_.publish_rate = p.number("publish_rate");
    params_.world_frame = p.text("world_frame");
    params_.diagnostics_period = p.number("diagnostics_period");
    EstimatorConfig& f = params_.filter;
    f.pose_sd = p.number("pose_sd");
    f.yaw_sd = p.number("yaw_sd");
    f.yaw_rate_sd = p.number("yaw_rate_sd");
    f.yaw_rate_timeout = p.number("yaw_rate_timeout");
    f.motion_spread_scale = p.number("motion_spread_scale");
    f.history = p.number("history");
    f.gate = p.number("gate");
    f.reset_after = p.whole("reset_after");
    const RobotDescription robot =
        ros_util::loadRobot(pnh.resolveName("robot_file"), params_.robot_file);
    try {
      motion_ = std::make_unique<ModelMotion>(planner::loadMotionModel(params_.model_file),
                                              robot.motorCount());
    } catch (const std::exception& e) {
      p.fail("model_file", e.what());
    }
    filter_ = std::make_unique<PoseEstimator>(f);
  } catch (const std::exception& e) {
    NODELET_FATAL_STREAM("estimator not started: " << e.what());
    throw;
  }
  estimate_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("pose_estimate", 10);
  pose_sub_ =
      nh.subscribe("pose", 50, &EstimatorNodelet::onPose, this, ros::TransportHints().tcpNoDelay());
  cmd_sub_ = nh.subscribe("cmd", 10, &EstimatorNodelet::onCommand, this,
                          ros::TransportHints().tcpNoDelay());
  if (params_.use_gyro) {
    imu_sub_ = nh.subscribe("imu", 200, &EstimatorNodelet::onImu, this,
                            ros::TransportHints().tcpNoDelay());
  }
  timer_ =
      nh.createTimer(ros::Duration(1.0 / params_.publish_rate), &EstimatorNodelet::onTimer, this);
  diagnostics_ = std::make_unique<ros_util::DiagnosticsTask>(
      nh, pnh, getName(), "pose estimate", params_.model_file, params_.diagnostics_period,
      [this](diagnostic_updater::DiagnosticStatusWrapper& st) { fillDiagnostics(st); },
      ros_util::DiagnosticsTask::Clock::ros);
  NODELET_INFO_STREAM("estimator on " << params_.model_file
                                      << (params_.use_gyro ? ", with the gyro" : ", no gyro"));
}

void EstimatorNodelet::onPose(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  const auto& q = msg->pose.orientation;
  const Pose2D p = planarPose(msg->pose.position.x, msg->pose.position.y, q.x, q.y, q.z, q.w);
  std::lock_guard<std::mutex> lock(mutex_);
  filter_->addPose(msg->header.stamp.toSec(), p);
}

void EstimatorNodelet::onImu(const sensor_msgs::Imu::ConstPtr& msg) {
  if (msg->angular_velocity_covariance[0] < 0) return;  // no gyro in this sample
  std::lock_guard<std::mutex> lock(mutex_);
  filter_->addYawRate(msg->header.stamp.toSec(), msg->angular_velocity.z);
}

void EstimatorNodelet::onCommand(const MotorCommand::ConstPtr& msg) {
  CommandMotion m;
  try {
    m = motion_->forCommand(ros_util::fromPwmField(msg->pwm, motion_->motors()));
  } catch (const std::invalid_argument&) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++bad_commands_;
    return;  // not this robot's command
  }
  const double t =
      msg->header.stamp.isZero() ? ros::Time::now().toSec() : msg->header.stamp.toSec();
  std::lock_guard<std::mutex> lock(mutex_);
  if (!m.known) ++unanswered_commands_;
  filter_->setMotion(t, m.twist, m.variance_per_s);
}

void EstimatorNodelet::onTimer(const ros::TimerEvent&) {
  const ros::Time now = ros::Time::now();
  PoseEstimate e;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    e = filter_->at(now.toSec());
    last_sd_ = e.valid ? e.positionSd() : -1;
  }
  if (!e.valid) return;
  geometry_msgs::PoseWithCovarianceStamped m;
  m.header.stamp = now;
  m.header.frame_id = params_.world_frame;
  m.pose.pose.position.x = e.pose.x;
  m.pose.pose.position.y = e.pose.y;
  m.pose.pose.orientation.z = std::sin(0.5 * e.pose.yaw);
  m.pose.pose.orientation.w = std::cos(0.5 * e.pose.yaw);
  // Row-major 6x6 over (x, y, z, roll, pitch, yaw): the plane's three, the
  // rest unknown and large.
  const int index[3] = {0, 1, 5};
  for (int i = 0; i < 6; ++i) m.pose.covariance[7 * i] = 1e6;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m.pose.covariance[6 * index[i] + index[j]] = e.covariance(i, j);
  }
  estimate_pub_.publish(m);
}

void EstimatorNodelet::fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto add = [&st](const std::string& key, const std::string& value) {
    ros_util::addValue(st, key, value);
  };
  st.level = last_sd_ < 0 ? diagnostic_msgs::DiagnosticStatus::WARN
                          : diagnostic_msgs::DiagnosticStatus::OK;
  st.message = last_sd_ < 0 ? "no pose yet" : "estimating";
  add("position sd mm", last_sd_ < 0 ? "none" : ros_util::formatNumber(1e3 * last_sd_, "%.3f"));
  add("poses fused", std::to_string(filter_->posesFused()));
  add("poses too late", std::to_string(filter_->posesTooLate()));
  add("poses gated", std::to_string(filter_->posesGated()));
  add("restarts", std::to_string(filter_->resets()));
  add("commands of another motor count", std::to_string(bad_commands_));
  add("commands the model has no step for", std::to_string(unanswered_commands_));
  add("gyro", params_.use_gyro ? "used" : "not used");
}

}  // namespace estimation
}  // namespace prismbot

PLUGINLIB_EXPORT_CLASS(prismbot::estimation::EstimatorNodelet, nodelet::Nodelet)
