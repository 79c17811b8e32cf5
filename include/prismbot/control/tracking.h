// Tracking metrics: the one definition of how far the robot is from its path
// that the controller, the evaluator and the bag scripts all use.
#pragma once

#include <cmath>
#include <cstddef>

#include "prismbot/common/pose2d.h"
#include "prismbot/control/path.h"

namespace prismbot {
namespace control {

struct TrackingError {
  double cross_track = 0.0;    // m, signed, positive left of the path
  double heading = 0.0;        // rad, robot yaw minus path tangent, in [-pi, pi)
  double progress = 0.0;       // m of arc length since the start (laps included)
  double path_position = 0.0;  // m, in [0, length)
  double path_heading = 0.0;   // rad, tangent at the nearest point
  unsigned lap = 0;
  bool finished = false;  // reached the end of an open path
};

// Follows the robot's position along the path. The nearest point is searched
// near the last one, so at a figure-8's crossing it stays on the branch the
// robot is on; it falls back to the whole path when the robot is far away.
class PathTracker {
 public:
  explicit PathTracker(const Path& path, double window = 0.1, double relocate_margin = 0.05);

  TrackingError update(const Pose2D& pose);
  void reset();
  const Path& path() const { return path_; }

 private:
  const Path& path_;
  double window_;
  double relocate_margin_;
  bool started_ = false;
  double last_s_ = 0.0;
  double progress_ = 0.0;
};

// Running root-mean-square.
class Rms {
 public:
  void add(double v) {
    sum_sq_ += v * v;
    ++n_;
  }
  double value() const { return n_ ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : 0.0; }
  std::size_t count() const { return n_; }

 private:
  double sum_sq_ = 0.0;
  std::size_t n_ = 0;
};

}  // namespace control
}  // namespace prismbot
