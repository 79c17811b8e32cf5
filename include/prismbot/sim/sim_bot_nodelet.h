// The simulated Prism bot as a nodelet: stands in for radio, robot and motion
// capture on the same topics (cmd in; pose and TF out) and drives /clock.
#pragma once

#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

#include "prismbot/MotorCommand.h"
#include "prismbot/sim/sim_bot_params.h"
#include "prismbot/sim/sim_rig.h"
#include "std_msgs/Bool.h"

namespace prismbot {
namespace sim {

class SimBotNodelet : public nodelet::Nodelet {
 public:
  ~SimBotNodelet() override;

 private:
  void onInit() override;
  void run();
  void onCommand(const MotorCommand::ConstPtr& msg);
  void onTracked(const std_msgs::Bool::ConstPtr& msg);
  void publish(const MocapSample& sample);
  ros::Time toRos(double t) const { return ros::Time(base_time_ + t); }

  SimBotParams params_;
  std::unique_ptr<SimRig> rig_;
  std::mutex rig_mutex_;
  double base_time_ = 0.0;
  ros::Publisher pose_pub_, clock_pub_;
  ros::Subscriber cmd_sub_, tracked_sub_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
  std::thread thread_;
  std::atomic<bool> running_{false};
};

}  // namespace sim
}  // namespace prismbot
