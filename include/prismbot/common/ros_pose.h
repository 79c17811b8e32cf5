// A planar pose into a ROS pose message (z = 0, yaw about z), for every part
// that publishes one.
#pragma once

#include <geometry_msgs/Pose.h>

#include <cmath>

namespace prismbot {
namespace ros_util {

inline void setPlanarPose(geometry_msgs::Pose& out, double x, double y, double yaw) {
  out.position.x = x;
  out.position.y = y;
  out.orientation.z = std::sin(0.5 * yaw);
  out.orientation.w = std::cos(0.5 * yaw);
}

}  // namespace ros_util
}  // namespace prismbot
