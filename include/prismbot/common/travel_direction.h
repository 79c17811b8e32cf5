// Where a robot goes when it goes straight, from its steps (dx, dy m; dyaw
// rad, robot frame): the direction of the longest translation among the steps
// that turn less than kStraightTurn, or of the longest of all when none does.
// A robot whose motors push it sideways travels off its body axis (two motors
// staggered on one side: some 74 degrees); its fastest step of all may be a
// spin (a four-motor robot's fastest turns 0.36 rad and slides 40 degrees off).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace prismbot {

constexpr double kStraightTurn = 0.15;  // rad per step: at most this is going straight

// rad from the body x axis (0 for no steps or none that moves).
inline double travelDirection(const std::vector<Eigen::Vector3d>& steps) {
  const Eigen::Vector3d* best = nullptr;
  for (int pass = 0; pass < 2 && !best; ++pass) {
    for (const Eigen::Vector3d& s : steps) {
      if (pass == 0 && std::abs(s.z()) >= kStraightTurn) continue;
      if (s.head<2>().norm() > (best ? best->head<2>().norm() : 0.0)) best = &s;
    }
  }
  return best ? std::atan2(best->y(), best->x()) : 0.0;
}

}  // namespace prismbot
