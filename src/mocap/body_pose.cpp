#include "prismbot/mocap/body_pose.h"

#include <cmath>

#include "prismbot/common/pose2d.h"

namespace prismbot {
namespace mocap {

bool plausible(const BodyPose& p) {
  for (double x : p.position) {
    if (!std::isfinite(x)) return false;
  }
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

}  // namespace mocap
}  // namespace prismbot
