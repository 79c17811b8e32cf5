// The evaluator's charged planner against a schedule worked out by hand from
// how the live controller's worker behaves (control/async_strategy.h): each
// pose is answered with the held action, a solve's action goes out when its
// time is up, poses during a solve wait and only the newest is solved.
#include <gtest/gtest.h>

#include "prismbot/eval/charged_planner.h"

using namespace prismbot;

namespace {

// Answers each pose with a PWM pair that names it: left = the pose's x in mm.
class Echo : public control::Strategy {
 public:
  explicit Echo(std::vector<double>* solved) : solved_(solved) {}
  MotorPwm decide(double t, const Pose2D& pose, const control::TrackingError&,
                  const control::Path&) override {
    solved_->push_back(t);
    return MotorPwm{static_cast<unsigned>(std::lround(pose.x * 1e3)), 1};
  }
  std::string name() const override { return "echo"; }
  int motors() const override { return 2; }

 private:
  std::vector<double>* solved_;
};

struct Rig {
  std::vector<double> solved;
  control::Path path = control::Path::figureEight(0.3, 0.3);
  eval::ChargedPlanner planner;
  explicit Rig(const std::string& time)
      : planner(std::make_unique<Echo>(&solved), eval::parsePlannerTime(time)) {}
  // A pose exposed at t that arrives at the host at `now`, with x = mm / 1000.
  MotorPwm pose(double now, unsigned mm) {
    planner.setNow(now);
    Pose2D p;
    p.x = mm * 1e-3;
    return planner.decide(now - 0.001, p, control::TrackingError{}, path);
  }
};

}  // namespace

TEST(ChargedPlanner, InstantAnswersEachPoseWithItsOwnSolve) {
  Rig r("0");
  EXPECT_EQ(r.pose(0.010, 5), (MotorPwm{5, 1}));
  EXPECT_EQ(r.pose(0.020, 6), (MotorPwm{6, 1}));
  EXPECT_TRUE(r.planner.due(1.0).empty());
  EXPECT_EQ(r.planner.timing().solves, 2u);
  EXPECT_EQ(r.planner.timing().overruns, 0u);
}

TEST(ChargedPlanner, ABudgetSendsEachActionWhenItsSolveEnds) {
  // 25 ms per solve, poses every 10 ms from 10 ms on:
  //   10: free -> solve pose 1 until 35       20, 30: wait (overruns; 20 dropped)
  //   35: send 1; solve pose 30 until 60      40, 50: wait (overruns; 40 dropped)
  //   60: send 3 (the pose of 30); solve pose 50 until 85
  Rig r("0.025");
  EXPECT_EQ(r.pose(0.010, 1), (MotorPwm{0, 0}));  // nothing held yet
  EXPECT_TRUE(r.planner.due(0.034).empty());
  EXPECT_EQ(r.pose(0.020, 2), (MotorPwm{0, 0}));
  EXPECT_EQ(r.pose(0.030, 3), (MotorPwm{0, 0}));
  auto sent = r.planner.due(0.036);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_NEAR(sent[0].first, 0.035, 1e-12);
  EXPECT_EQ(sent[0].second, (MotorPwm{1, 1}));
  EXPECT_EQ(r.pose(0.040, 4), (MotorPwm{1, 1}));  // the held action
  EXPECT_EQ(r.pose(0.050, 5), (MotorPwm{1, 1}));
  sent = r.planner.due(0.090);  // both remaining solves end by then
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_NEAR(sent[0].first, 0.060, 1e-12);
  EXPECT_EQ(sent[0].second, (MotorPwm{3, 1}));
  EXPECT_NEAR(sent[1].first, 0.085, 1e-12);
  EXPECT_EQ(sent[1].second, (MotorPwm{5, 1}));
  const eval::PlannerTiming& t = r.planner.timing();
  EXPECT_EQ(t.solves, 3u);
  EXPECT_EQ(t.overruns, 4u);
  EXPECT_EQ(t.dropped, 2u);
  EXPECT_NEAR(t.charged_s, 0.075, 1e-12);
  ASSERT_EQ(r.solved.size(), 3u);  // the poses exposed at 9, 29 and 49 ms
  EXPECT_NEAR(r.solved[1], 0.029, 1e-12);
  EXPECT_NEAR(r.solved[2], 0.049, 1e-12);
}

TEST(ChargedPlanner, MeasuredChargesTheSolvesWallTime) {
  Rig r("measured");
  r.pose(0.010, 7);
  ASSERT_EQ(r.planner.timing().solve_s.size(), 1u);
  const double wall = r.planner.timing().solve_s[0];
  EXPECT_NEAR(r.planner.timing().charged_s, wall, 1e-15);
  const auto sent = r.planner.due(1.0);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_NEAR(sent[0].first, 0.010 + wall, 1e-12);
}

TEST(ChargedPlanner, ABadTimeIsRefusedByName) {
  for (const char* bad : {"", "fast", "-1", "1e9", "nan"}) {
    try {
      eval::parsePlannerTime(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--planner-time"), std::string::npos);
    }
  }
}

namespace {

// Echo that also has work between decisions (the MDP's solve ahead), which takes no time.
class EchoAhead : public Echo {
 public:
  using Echo::Echo;
  bool prepareNext() override { return ++prepares % 2 == 1; }  // work after every other call
  int prepares = 0;
};

}  // namespace

// The work between decisions is done right after each solve, as the live
// worker does when no pose waits, and counted when there was some; when it
// takes no time the schedule is the one without it (the 25 ms budget's above).
TEST(ChargedPlanner, WorkBetweenDecisionsFollowsEachSolve) {
  std::vector<double> solved;
  auto inner = std::make_unique<EchoAhead>(&solved);
  EchoAhead* ahead = inner.get();
  eval::ChargedPlanner planner(std::move(inner), eval::parsePlannerTime("0.025"));
  const control::Path path = control::Path::figureEight(0.3, 0.3);
  std::vector<std::pair<double, MotorPwm>> sent;
  for (int k = 1; k <= 5; ++k) {
    const double now = 0.010 * k;
    for (const auto& s : planner.due(now)) sent.push_back(s);
    planner.setNow(now);
    Pose2D p;
    p.x = k * 1e-3;
    planner.decide(now - 0.001, p, control::TrackingError{}, path);
  }
  for (const auto& s : planner.due(1.0)) sent.push_back(s);
  ASSERT_EQ(sent.size(), 3u);
  EXPECT_NEAR(sent[0].first, 0.035, 1e-9);
  EXPECT_EQ(sent[0].second, (MotorPwm{1, 1}));
  EXPECT_NEAR(sent[1].first, 0.060, 1e-9);
  EXPECT_EQ(sent[1].second, (MotorPwm{3, 1}));
  EXPECT_NEAR(sent[2].first, 0.085, 1e-9);
  EXPECT_EQ(sent[2].second, (MotorPwm{5, 1}));
  EXPECT_EQ(ahead->prepares, 3);  // once after each of the three solves
  EXPECT_EQ(planner.timing().prepares, 2u);
  EXPECT_EQ(planner.timing().waits, 0u);
}
