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

#include "prismbot/control/excitation_schedule.h"

namespace prismbot {
namespace control {

class CollectorNodelet : public nodelet::Nodelet {
 public:
  ~CollectorNodelet() override;

 private:
  void onInit() override;
  void onPose(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void onStep(const ros::TimerEvent&);
  void send(const MotorPwm& pwm, bool usable);
  void publishCommand(const MotorPwm& pwm, const ros::Time& now);
  void onKeepAlive(const ros::TimerEvent&);
  void logProgress() const;

  std::unique_ptr<ExcitationSchedule> schedule_;
  double stale_timeout_ = 0.2;
  bool shutdown_when_done_ = true;
  int min_subscribers_ = 1;  // on `excitation` (the recorder) before the schedule starts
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

}  // namespace control
}  // namespace prismbot
