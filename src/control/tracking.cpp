#include "prismbot/control/tracking.h"

#include <algorithm>

namespace prismbot {
namespace control {

PathTracker::PathTracker(const Path& path, double window, double relocate_margin)
    : path_(path), window_(window), relocate_margin_(relocate_margin) {}

void PathTracker::reset() {
  started_ = false;
  last_s_ = 0.0;
  progress_ = 0.0;
}

TrackingError PathTracker::update(const Pose2D& pose) {
  const Eigen::Vector2d p(pose.x, pose.y);
  PathProjection proj;
  if (!started_) {
    proj = path_.nearest(p);
    started_ = true;
    last_s_ = proj.s;
    // A closed path's laps count from where the robot joins it.
  } else {
    proj = path_.nearestInRange(p, last_s_ - window_, last_s_ + window_);
    // Lost the branch (a jump, a long occlusion): take the global nearest if clearly closer.
    if (proj.distance > relocate_margin_) {
      const PathProjection global = path_.nearest(p);
      if (global.distance + relocate_margin_ < proj.distance) proj = global;
    }
    double ds = proj.s - last_s_;
    if (path_.closed()) ds = std::remainder(ds, path_.length());
    progress_ += ds;
    last_s_ = proj.s;
  }
  TrackingError e;
  e.cross_track = proj.signed_distance;
  e.path_heading = proj.heading;
  e.heading = wrapAngle(pose.yaw - proj.heading);
  e.path_position = proj.s;
  e.progress = progress_;
  if (path_.closed()) {
    e.lap = progress_ > 0.0 ? static_cast<unsigned>(progress_ / path_.length()) : 0;
  } else {
    e.finished = path_.length() - proj.s < 1e-3 + 1e-9;
  }
  return e;
}

}  // namespace control
}  // namespace prismbot
