#include "prismbot/mocap/body_pose.h"

#include <cmath>

#include "prismbot/common/pose2d.h"

namespace prismbot {
namespace mocap {

bool plausible(const BodyPose& p) {
  for (double x : p.position) {
    if (!std::isfinite(x)) return false;
  }
  // A stamp ROS time can hold (seconds in 32 bits): a frame whose exposure
  // field wrapped (put before the stream's clock began) is dropped, not
  // thrown on by the nodelet.
  if (!(p.stamp_s >= 0 && p.stamp_s < 4294967295.0)) return false;
  const auto& q = p.orientation;
  return isOrientation(q[0], q[1], q[2], q[3]);
}

void ClockMapper::observe(double server_send_s, double arrival_s) {
  const double offset = arrival_s - server_send_s;
  while (!samples_.empty() && samples_.back().second >= offset) samples_.pop_back();
  samples_.emplace_back(arrival_s, offset);
  while (samples_.size() > 1 && samples_.front().first < arrival_s - window_s_) {
    samples_.pop_front();
  }
}

void yUpToZUp(BodyPose& p) {
  const auto y_up = [](std::array<double, 3> v) {
    return std::array<double, 3>{{v[0], -v[2], v[1]}};
  };
  p.position = y_up(p.position);
  const std::array<double, 3> q = y_up({{p.orientation[0], p.orientation[1], p.orientation[2]}});
  p.orientation = {{q[0], q[1], q[2], p.orientation[3]}};
}

void removeYawOffset(BodyPose& p, double yaw_offset) {
  if (yaw_offset == 0.0) return;
  // q' = q * (0, 0, sin(-o/2), cos(-o/2)): a rotation in the body's own frame.
  const double s = std::sin(-0.5 * yaw_offset), c = std::cos(-0.5 * yaw_offset);
  const double x = p.orientation[0], y = p.orientation[1], z = p.orientation[2],
               w = p.orientation[3];
  p.orientation = {{x * c + y * s, y * c - x * s, z * c + w * s, w * c - z * s}};
}

}  // namespace mocap
}  // namespace prismbot
