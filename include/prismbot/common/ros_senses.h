// The robot's senses on ROS (the radio's from the robot, the simulated
// robot's own): each sample of a log block as prismbot/LogValues
// on `log`, its IMU variables (gyro.*, acc.*) as sensor_msgs/Imu on `imu` and
// its battery voltage (pm.vbat) as sensor_msgs/BatteryState on `battery`, in
// REP 103 units, all in the robot's namespace.
#pragma once

#include <ros/ros.h>

#include <string>

#include "prismbot/common/log_sample.h"

namespace prismbot {
namespace ros_util {

class SensePublisher {
 public:
  SensePublisher(ros::NodeHandle& nh, std::string frame_id);
  // `stamp`: the sample's robot tick on ROS time.
  void publish(const LogSample& s, const ros::Time& stamp);

 private:
  std::string frame_id_;
  ros::Publisher log_, imu_, battery_;
};

}  // namespace ros_util
}  // namespace prismbot
