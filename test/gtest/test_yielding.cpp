// The give-way rule against crossings worked out by hand. Robot 1 drives
// along y = 0 in +x at the cruising speed 0.03 m/s from x = -d; robot 0
// (priority) drives along x = 0 in +y from y = -d at 0.03 m/s. Both reach
// the origin at t = d / 0.03; at time t they are sqrt(2) |d - 0.03 t| apart,
// under the reach 0.075 m (two 0.03 m footprints and 0.015 m margin) once
// |d - 0.03 t| < 0.0530: from t = 3.23 s for d = 0.15 m, from 1.23 s for
// d = 0.09 m.
#include <gtest/gtest.h>

#include <memory>

#include "prismbot/control/yielding.h"

namespace prismbot {
namespace control {
namespace {

Path line(double x0, double y0, double x1, double y1) {
  return Path({Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1)}, false, 0.001);
}

Floor::Seen robot(double x, double y, double vx, double vy, int priority) {
  Floor::Seen s;
  s.position = Eigen::Vector2d(x, y);
  s.velocity = Eigen::Vector2d(vx, vy);
  s.radius = 0.03;
  s.priority = priority;
  s.known = true;
  return s;
}

TEST(GiveWay, TheRobotWithoutPriorityStopsBeforeTheCrossing) {
  YieldParams p;
  p.horizon = 5.0;
  const Path mine = line(-0.15, 0, 1, 0);
  const std::vector<Floor::Seen> seen = {robot(0, -0.15, 0, 0.03, 0), robot(-0.15, 0, 0.03, 0, 1)};
  const GiveWay g = giveWay(1, Eigen::Vector2d(-0.15, 0), 0.0, mine, seen, p);
  EXPECT_TRUE(g.yielded);
  EXPECT_EQ(g.to, 0u);
  EXPECT_FALSE(g.standing);
  EXPECT_NEAR(g.in, 3.3, 1e-9);  // the first 0.1 s instant after 3.23 s
  // The one with priority goes on: the conflict is beyond its `imminent` (1.5 s).
  const Path its = line(0, -0.15, 0, 1);
  EXPECT_FALSE(giveWay(0, Eigen::Vector2d(0, -0.15), 0.0, its, seen, p).yielded);
}

TEST(GiveWay, WithinImminentPriorityStopsForOneThatDidNotGiveWay) {
  const YieldParams p;
  const Path its = line(0, -0.09, 0, 1);
  const std::vector<Floor::Seen> seen = {robot(0, -0.09, 0, 0.03, 0), robot(-0.09, 0, 0.03, 0, 1)};
  const GiveWay g = giveWay(0, Eigen::Vector2d(0, -0.09), 0.0, its, seen, p);
  EXPECT_TRUE(g.yielded);
  EXPECT_EQ(g.to, 1u);
  EXPECT_NEAR(g.in, 1.3, 1e-9);
}

TEST(GiveWay, FarApartOrBeyondTheHorizonNobodyStops) {
  YieldParams p;
  p.horizon = 1.0;  // the conflict at 1.3 s is beyond it
  p.imminent = 1.0;
  const Path mine = line(-0.09, 0, 1, 0);
  const std::vector<Floor::Seen> seen = {robot(0, -0.09, 0, 0.03, 0), robot(-0.09, 0, 0.03, 0, 1)};
  EXPECT_FALSE(giveWay(1, Eigen::Vector2d(-0.09, 0), 0.0, mine, seen, p).yielded);
  // Its path 0.2 m to the side of the other's: never nearer than 0.2 m.
  const std::vector<Floor::Seen> apart = {robot(0.2, -0.5, 0, 0.03, 0),
                                          robot(-0.09, 0, 0.03, 0, 1)};
  EXPECT_FALSE(giveWay(1, Eigen::Vector2d(-0.09, 0), 0.0, mine, apart, YieldParams()).yielded);
}

TEST(GiveWay, StandingInTheWayOfPriorityItGoesOn) {
  // Robot 1 stands at the origin, on robot 0's line, robot 0 coming 0.1 m
  // away: standing, it is reached at once; going on it clears the line.
  const Path mine = line(0, 0, 1, 0);
  const std::vector<Floor::Seen> seen = {robot(0, -0.1, 0, 0.03, 0), robot(0, 0, 0, 0, 1)};
  EXPECT_FALSE(giveWay(1, Eigen::Vector2d(0, 0), 0.0, mine, seen, YieldParams()).yielded);
}

TEST(GiveWay, AStandingRobotIsAvoidedOnlyWhenAboutToBeReached) {
  // Robot 0 (priority) drives at robot 1, standing 0.2 m ahead on its line.
  YieldParams p;
  const Path its = line(0, 0, 1, 0);
  const std::vector<Floor::Seen> seen = {robot(0, 0, 0.03, 0, 0), robot(0.2, 0, 0, 0, 1)};
  // 0.2 - 0.075 = 0.125 m to go: 4.2 s at 0.03 m/s, beyond `imminent`.
  p.imminent = 2.5;
  EXPECT_FALSE(giveWay(0, Eigen::Vector2d(0, 0), 0.0, its, seen, p).yielded);
  p.imminent = 5.0;
  p.horizon = 5.0;
  const GiveWay g = giveWay(0, Eigen::Vector2d(0, 0), 0.0, its, seen, p);
  EXPECT_TRUE(g.yielded);
  EXPECT_TRUE(g.standing);
  EXPECT_NEAR(g.in, 4.2, 1e-9);
}

TEST(Floor, VelocityFromTheWindowAndNoneWhenStale) {
  Floor f({{"a", 0.03, 0, nullptr}}, 0.5, 1.0);
  for (int k = 0; k <= 60; ++k) f.observe(0, 0.01 * k, Eigen::Vector2d(0.02 * 0.01 * k, 0));
  const std::vector<Floor::Seen> s = f.seen(0.6);
  ASSERT_TRUE(s[0].known);
  EXPECT_NEAR(s[0].velocity.x(), 0.02, 1e-9);
  EXPECT_NEAR(s[0].position.x(), 0.012, 1e-12);
  EXPECT_TRUE(f.seen(2.0)[0].velocity.isZero());  // 1.4 s without a pose
}

}  // namespace
}  // namespace control
}  // namespace prismbot
