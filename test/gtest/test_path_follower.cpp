#include <gtest/gtest.h>

#include <cmath>

#include "prismbot/control/path_follower.h"

using namespace prismbot;
using namespace prismbot::control;

namespace {

class Counting : public Strategy {
 public:
  MotorPwm decide(double, const Pose2D&, const TrackingError&, const Path&) override {
    ++calls;
    return MotorPwm{20000, 20000};
  }
  std::string name() const override { return "counting"; }
  int motors() const override { return 2; }
  int calls = 0;
};

}  // namespace

TEST(PathFollower, StopsWhenThePoseIsStaleOrMissing) {
  const Path path({{0, 0}, {1, 0}}, false);
  PathFollower f(path, std::make_unique<Counting>(), FollowerParams{});
  EXPECT_EQ(f.onTick(0.0), (MotorPwm{0, 0}));  // no pose yet
  const FollowerOutput out = f.onPose(1.0, 1.0, Pose2D{0.1, 0, 0});
  ASSERT_TRUE(out.command);
  EXPECT_EQ(*out.command, (MotorPwm{20000, 20000}));
  EXPECT_FALSE(f.onTick(1.19));                 // fresh
  EXPECT_EQ(f.onTick(1.21), (MotorPwm{0, 0}));  // 0.2 s old
  EXPECT_TRUE(f.stopped());
}

TEST(PathFollower, NonFinitePoseStopsAndOldFramesAreIgnored) {
  const Path path({{0, 0}, {1, 0}}, false);
  PathFollower f(path, std::make_unique<Counting>(), FollowerParams{});
  f.onPose(1.0, 1.0, Pose2D{0.1, 0, 0});
  const FollowerOutput bad = f.onPose(1.01, 1.01, Pose2D{NAN, 0, 0});
  EXPECT_FALSE(bad.accepted);
  EXPECT_EQ(*bad.command, (MotorPwm{0, 0}));
  EXPECT_EQ(f.rejectedPoses(), 1u);
  EXPECT_FALSE(f.onPose(0.9, 1.02, Pose2D{0.1, 0, 0}).accepted);  // older than the last
}

TEST(PathFollower, CommandPeriodHoldsEachCommand) {
  const Path path({{0, 0}, {1, 0}}, false);
  auto strategy = std::make_unique<Counting>();
  Counting* counter = strategy.get();
  FollowerParams params;
  params.command_period = 0.5;
  PathFollower f(path, std::move(strategy), params);
  int commands = 0;
  for (int i = 0; i < 120 * 5; ++i) {  // 5 s of poses at 120 Hz
    const double t = i / 120.0;
    if (f.onPose(t, t, Pose2D{0.1 + 1e-4 * i, 0, 0}).command) ++commands;
  }
  EXPECT_EQ(commands, 10);
  EXPECT_EQ(counter->calls, 10);
}

TEST(PathFollower, StopsAtTheEndOfAnOpenPath) {
  const Path path({{0, 0}, {0.1, 0}}, false);
  PathFollower f(path, std::make_unique<Counting>(), FollowerParams{});
  f.onPose(0.0, 0.0, Pose2D{0.0, 0, 0});
  const FollowerOutput end = f.onPose(0.1, 0.1, Pose2D{0.1, 0, 0});
  EXPECT_TRUE(end.tracking.finished);
  EXPECT_EQ(*end.command, (MotorPwm{0, 0}));
}

TEST(PathFollower, BadParametersAreNamed) {
  const Path path({{0, 0}, {1, 0}}, false);
  FollowerParams p;
  p.stale_timeout = 0;
  try {
    PathFollower f(path, std::make_unique<Counting>(), p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stale_timeout"), std::string::npos);
  }
}
