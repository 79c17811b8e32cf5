// The robot's senses on ROS: each sample of a log block as prismbot/LogValues
// on `log`, its IMU variables (gyro.*, acc.*) as sensor_msgs/Imu on `imu` and
// its battery voltage (pm.vbat) as sensor_msgs/BatteryState on `battery`, in
// REP 103 units, all in the robot's namespace.
#pragma once

#include <ros/ros.h>

#include <string>

#include "prismbot/radio/log_client.h"

namespace prismbot {
namespace radio {

class SensePublisher {
 public:
  SensePublisher(ros::NodeHandle& nh, std::string frame_id);
  // `stamp`: the sample's robot tick on ROS time.
  void publish(const LogSample& s, const ros::Time& stamp);

 private:
  std::string frame_id_;
  ros::Publisher log_, imu_, battery_;
};

}  // namespace radio
}  // namespace prismbot
