#include <gtest/gtest.h>

#include <cmath>

#include "prismbot/control/tracking.h"

using namespace prismbot;
using namespace prismbot::control;

TEST(Tracking, PointLeftOfAStraightPathIsPositive) {
  const Path p({{0, 0}, {1, 0}}, false);
  PathTracker t(p);
  const TrackingError e = t.update(Pose2D{0.5, 0.01, 0.2});
  EXPECT_NEAR(e.cross_track, 0.01, 1e-12);
  EXPECT_NEAR(e.heading, 0.2, 1e-12);  // pointing 0.2 rad left of the path
  EXPECT_NEAR(e.path_position, 0.5, 1e-12);
  const TrackingError r = t.update(Pose2D{0.52, -0.004, -0.1});
  EXPECT_NEAR(r.cross_track, -0.004, 1e-12);
  EXPECT_NEAR(r.progress, 0.02, 1e-12);
}

TEST(Tracking, HeadingErrorWrapsAcrossPi) {
  const Path p({{1, 0}, {0, 0}}, false);  // heading pi (towards -x)
  PathTracker t(p);
  // Robot yaw just past -pi, i.e. 0.1 rad counter-clockwise of the path's pi.
  EXPECT_NEAR(t.update(Pose2D{0.5, 0, -M_PI + 0.1}).heading, 0.1, 1e-9);
  EXPECT_NEAR(t.update(Pose2D{0.5, 0, M_PI - 0.1}).heading, -0.1, 1e-9);
  // Exactly opposite: -pi (the range is [-pi, pi)).
  EXPECT_NEAR(t.update(Pose2D{0.5, 0, 0.0}).heading, -M_PI, 1e-9);
}

TEST(Tracking, WrapAngleRange) {
  EXPECT_DOUBLE_EQ(wrapAngle(M_PI), -M_PI);
  EXPECT_NEAR(wrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(-7 * M_PI), -M_PI, 1e-9);
  EXPECT_NEAR(wrapAngle(0.3 + 20 * M_PI), 0.3, 1e-9);
}

TEST(Tracking, ProgressAndLapsAroundACircle) {
  std::vector<Eigen::Vector2d> pts;
  const double r = 0.2;
  for (int i = 0; i < 720; ++i)
    pts.emplace_back(r * std::cos(i * M_PI / 360), r * std::sin(i * M_PI / 360));
  const Path p(pts, true);
  PathTracker t(p);
  TrackingError e;
  for (int i = 0; i <= 2 * 400 + 100; ++i) {  // two and a quarter laps, counter-clockwise
    const double a = i * 2 * M_PI / 400;
    e = t.update(Pose2D{(r + 0.003) * std::cos(a), (r + 0.003) * std::sin(a), a + M_PI / 2});
    EXPECT_NEAR(e.cross_track, -0.003, 1e-4);  // outside a left-turning circle = right
  }
  EXPECT_EQ(e.lap, 2u);
  EXPECT_NEAR(e.progress, 2.25 * p.length(), 1e-3);
}

TEST(Tracking, StaysOnItsBranchThroughTheFigureEightCrossing) {
  const Path p = Path::figureEight(0.3, 0.3);
  PathTracker t(p);
  // Follow the true curve through the centre crossing (t = pi/2) with an offset
  // that makes the other branch as near as this one.
  double max_heading = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const double s = 0.15 + 0.2 * i / 400.0 * 1.0;  // from before to after the crossing
    const Eigen::Vector2d q = p.pointAt(s);
    const double h = p.headingAt(s);
    const TrackingError e = t.update(Pose2D{q.x(), q.y(), h});
    max_heading = std::max(max_heading, std::abs(e.heading));
  }
  EXPECT_LT(max_heading, 0.05);  // the other branch crosses at about 90 degrees
}
