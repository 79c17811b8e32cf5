// A planar pose into a ROS pose message (z = 0, yaw about z), and that pose as
// the transform to a body's frame, for every part that publishes one.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>

#include <cmath>
#include <string>

namespace prismbot {
namespace ros_util {

inline void setPlanarPose(geometry_msgs::Pose& out, double x, double y, double yaw) {
  out.position.x = x;
  out.position.y = y;
  out.orientation.z = std::sin(0.5 * yaw);
  out.orientation.w = std::cos(0.5 * yaw);
}

// The transform from pose.header.frame_id to child at the pose's stamp.
inline geometry_msgs::TransformStamped transformTo(const geometry_msgs::PoseStamped& pose,
                                                   const std::string& child) {
  geometry_msgs::TransformStamped t;
  t.header = pose.header;
  t.child_frame_id = child;
  t.transform.translation.x = pose.pose.position.x;
  t.transform.translation.y = pose.pose.position.y;
  t.transform.translation.z = pose.pose.position.z;
  t.transform.rotation = pose.pose.orientation;
  return t;
}

}  // namespace ros_util
}  // namespace prismbot
