// A reference path: a polyline resampled at even arc-length spacing, in the
// world frame, metres. Closed paths (a figure-8) wrap around.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace prismbot {
namespace control {

struct PathProjection {
  double s = 0.0;  // arc length of the nearest point, m, in [0, length)
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // the nearest point
  double heading = 0.0;                             // path tangent direction there, rad
  double distance = 0.0;                            // unsigned, m
  double signed_distance = 0.0;                     // positive left of the direction of travel
};

// What a path file said of its own ends, for the loader's warning.
struct PathFileInfo {
  bool closed_decided = false;  // `closed:` in the YAML, or the caller said
  double end_gap = 0.0;         // m, from the last point as written to the first
  double longest_side = 0.0;    // m, the longest step between consecutive points
  // An open path nobody declared open whose ends are no farther apart than its
  // own points (or a few spacings): likely a closed one whose first point is
  // not repeated at the end.
  bool looksClosed(bool closed, double spacing) const;
};

class Path {
 public:
  // points: at least two distinct points; closed: the last joins the first.
  Path(const std::vector<Eigen::Vector2d>& points, bool closed, double spacing = 0.005);

  // The lemniscate of Gerono, x = a cos t, y = b sin t cos t: 2a wide, b high,
  // starting at the right lobe tip heading +y. Its curvature at the tips is a/b^2.
  static Path figureEight(double a, double b, double spacing = 0.005);
  // A CSV (x,y per line, optional header) or YAML ({closed: bool, points: [[x, y], ...]})
  // file, metres. Throws with the file and line or field on bad input. A CSV
  // path is closed when its last point repeats its first; `closed`, when
  // given, decides instead (for both kinds). info, when given, is filled in.
  static Path loadFile(const std::string& file, double spacing = 0.005,
                       std::optional<bool> closed = std::nullopt, PathFileInfo* info = nullptr);
  // "closed, 1.829 m" or "open, 0.900 m".
  std::string summary() const;
  // summary(), and a warning when the file looks like a closed path loaded open.
  static std::string describeLoaded(const std::string& file, const Path& path,
                                    const PathFileInfo& info);

  // The same path moved by `by` (m), e.g. to set robots side by side.
  Path shifted(const Eigen::Vector2d& by) const;

  double length() const { return length_; }
  double spacing() const { return spacing_; }
  bool closed() const { return closed_; }
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  Eigen::Vector2d pointAt(double s) const;
  double headingAt(double s) const;
  // Signed curvature at s (1/m, positive turning left), from the resampled polyline.
  double curvatureAt(double s) const;

  // The nearest point of the whole path.
  PathProjection nearest(const Eigen::Vector2d& p) const;
  // The nearest point within [s_from, s_to] of arc length (wrapping on a closed path).
  PathProjection nearestInRange(const Eigen::Vector2d& p, double s_from, double s_to) const;
  // The same search, giving only the signed distance (m, positive left of the
  // path), the path's heading (rad) and the arc length (m) there: what a
  // planner's cost map needs, many thousand times per solve.
  void distanceAndHeadingInRange(const Eigen::Vector2d& p, double s_from, double s_to,
                                 double& distance, double& heading, double& s) const;

 private:
  PathProjection projectOnSegment(const Eigen::Vector2d& p, std::size_t i) const;
  std::size_t segmentCount() const { return closed_ ? points_.size() : points_.size() - 1; }
  double wrapS(double s) const;

  std::vector<Eigen::Vector2d> points_;
  std::vector<double> s_;                // arc length at each point
  std::vector<double> segment_heading_;  // rad, of the segment from each point
  double length_ = 0.0;
  double spacing_ = 0.005;
  bool closed_ = false;
};

}  // namespace control
}  // namespace prismbot
