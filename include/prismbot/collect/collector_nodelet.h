// The system-identification collector as a nodelet: runs the excitation
// schedule against the robot (real or simulated), one command per step on
// `cmd`, each step announced on `excitation`, keeping the robot inside the
// tracked area. Stops the motors and pauses when the pose goes stale.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include <memory>
#include <mutex>
#include <optional>

#include "prismbot/MotorCommand.h"
#include "prismbot/collect/collector_params.h"
#include "prismbot/common/motor_pwm.h"

namespace prismbot {
namespace collect {

class CollectorNodelet : public nodelet::Nodelet {
 public:
  ~CollectorNodelet() override;

 private:
  void onInit() override;
  void onPose(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void onStep(const ros::TimerEvent&);
  void send(const MotorPwm& pwm, bool usable, bool probe = false);
  // Publishes the command and returns it as sent.
  MotorCommand publishCommand(const MotorPwm& pwm, const ros::Time& now);
  void onKeepAlive(const ros::TimerEvent&);
  void logProgress() const;

  std::unique_ptr<ExcitationSchedule> schedule_;
  CollectorParams params_;
  std::mutex mutex_;
  std::optional<Pose2D> pose_;
  ros::Time pose_stamp_;
  ros::Publisher cmd_pub_, step_pub_;
  ros::Subscriber pose_sub_;
  ros::Timer step_timer_, keepalive_timer_;
  std::optional<MotorPwm> current_;  // the command of the running step
  bool paused_ = false;
  bool finished_ = false;
};

}  // namespace collect
}  // namespace prismbot
