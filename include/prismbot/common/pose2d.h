// Planar pose and angle helpers shared by every part (SI units, REP 103).
#pragma once

#include <cmath>

namespace prismbot {

// A pose in the world frame: metres, and yaw in radians counter-clockwise about z.
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

// Wraps an angle to [-pi, pi).
inline double wrapAngle(double a) {
  const double two_pi = 2.0 * M_PI;
  double w = std::fmod(a + M_PI, two_pi);
  if (w < 0.0) w += two_pi;
  return w - M_PI;
}

// Yaw (rad, counter-clockwise about z) of a unit quaternion (x, y, z, w).
inline double yawFromQuaternion(double x, double y, double z, double w) {
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

// The pose after a step given in the robot's frame at the step's start: dx
// forward and dy left (m), dyaw counter-clockwise (rad).
inline Pose2D afterStep(const Pose2D& p, double dx, double dy, double dyaw) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  return Pose2D{p.x + c * dx - s * dy, p.y + s * dx + c * dy, wrapAngle(p.yaw + dyaw)};
}

// The step from `from` to `to` in the robot's frame at `from` (afterStep's
// inverse): x forward and y left (m), yaw the turn counter-clockwise (rad).
inline Pose2D stepBetween(const Pose2D& from, const Pose2D& to) {
  const double c = std::cos(from.yaw), s = std::sin(from.yaw);
  const double wx = to.x - from.x, wy = to.y - from.y;
  return Pose2D{c * wx + s * wy, -s * wx + c * wy, wrapAngle(to.yaw - from.yaw)};
}

inline bool isFinite(const Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}

// A quaternion that can be an orientation: finite and of norm near 1. A
// tracker's float rounding stays far inside 1 +- 0.1; a zeroed or garbage one does not.
inline bool isOrientation(double x, double y, double z, double w) {
  const double n2 = x * x + y * y + z * z + w * w;
  return std::isfinite(n2) && std::abs(std::sqrt(n2) - 1.0) <= 0.1;
}

// The planar pose of a position and quaternion; its yaw is NaN (so the pose is
// not finite, and is rejected) when the quaternion is no orientation.
inline Pose2D planarPose(double x, double y, double qx, double qy, double qz, double qw) {
  return Pose2D{x, y,
                isOrientation(qx, qy, qz, qw) ? yawFromQuaternion(qx, qy, qz, qw) : std::nan("")};
}

}  // namespace prismbot
