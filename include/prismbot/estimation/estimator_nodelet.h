// The estimator nodelet: pose (motion capture, stamped at exposure), imu and
// cmd in, pose_estimate out, the robot's pose now with its covariance. The
// filter is PoseEstimator (ROS-free); this reads parameters, turns each
// command into the learned model's step and publishes at publish_rate.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>

#include <memory>
#include <mutex>

#include "prismbot/MotorCommand.h"
#include "prismbot/common/ros_diagnostics.h"
#include "prismbot/estimation/estimator_params.h"
#include "prismbot/estimation/model_motion.h"
#include "prismbot/estimation/pose_estimator.h"

namespace prismbot {
namespace estimation {

class EstimatorNodelet : public nodelet::Nodelet {
 public:
  ~EstimatorNodelet() override;

 private:
  void onInit() override;
  void onPose(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void onImu(const sensor_msgs::Imu::ConstPtr& msg);
  void onCommand(const MotorCommand::ConstPtr& msg);
  void onTimer(const ros::TimerEvent&);
  void fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);

  EstimatorNodeletParams params_;
  std::unique_ptr<ModelMotion> motion_;  // the command's step, from the model
  std::mutex mutex_;
  std::unique_ptr<PoseEstimator> filter_;
  unsigned long bad_commands_ = 0, unanswered_commands_ = 0;
  double last_sd_ = -1;
  ros::Subscriber pose_sub_, imu_sub_, cmd_sub_;
  ros::Publisher estimate_pub_;
  ros::Timer timer_;
  std::unique_ptr<ros_util::DiagnosticsTask> diagnostics_;
};

}  // namespace estimation
}  // namespace prismbot
