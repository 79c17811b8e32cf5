// A step and the constant body twist that makes it: the SE(2) exponential and
// log maps. The simulated robot moves by twists; the planner's model predicts
// whole steps; a share of a step held for part of its time is its twist's.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace prismbot {

// (sin t / t, (1 - cos t) / t), with series near zero.
inline void arcFactors(double t, double& s, double& c) {
  if (std::abs(t) < 1e-6) {
    s = 1.0 - t * t / 6.0;
    c = t / 2.0;
  } else {
    s = std::sin(t) / t;
    c = (1.0 - std::cos(t)) / t;
  }
}

// Displacement in the start frame (dx, dy m, dyaw rad) after holding `twist`
// (vx, vy m/s, wz rad/s, body frame) for `dt` s.
inline Eigen::Vector3d stepForTwist(const Eigen::Vector3d& twist, double dt) {
  const double th = twist.z() * dt;
  double s = 0.0, c = 0.0;
  arcFactors(th, s, c);
  const double vx = twist.x() * dt, vy = twist.y() * dt;
  return Eigen::Vector3d(s * vx - c * vy, c * vx + s * vy, th);
}

// The inverse: the twist held over `dt` that moves the robot by `delta`.
inline Eigen::Vector3d twistForStep(const Eigen::Vector3d& delta, double dt) {
  double s = 0.0, c = 0.0;
  arcFactors(delta.z(), s, c);
  const double det = s * s + c * c;  // never 0 for |dyaw| < 2 pi
  const double vx = (s * delta.x() + c * delta.y()) / det;
  const double vy = (-c * delta.x() + s * delta.y()) / det;
  return Eigen::Vector3d(vx, vy, delta.z()) / dt;
}

}  // namespace prismbot
