#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

#include "prismbot/control/mdp_strategy.h"
#include "prismbot/control/tracking.h"

using namespace prismbot;
using namespace prismbot::control;

namespace {

std::shared_ptr<const planner::MotionModel> thesisTable() {
  return planner::loadMotionModel(std::string(PRISMBOT_CONFIG_DIR) +
                                  "/models/recovered_table_5_1_gaussian_table.yaml");
}

MdpParams params(const std::string& decision) {
  MdpParams p;
  p.decision = decision;
  p.w1 = 300, p.w2 = 30000, p.grid.nx = p.grid.ny = 41, p.grid.nh = 36, p.grid.cell = 0.0025;
  return p;
}

// The turn (rad per step, positive left) of the pair a strategy sends at a pose
// beside a straight path along +x.
double turnAt(const MdpParams& p, double y, double yaw) {
  const auto model = thesisTable();
  MdpStrategy mdp(p, model);
  const Path path({{-1.0, 0.0}, {1.0, 0.0}}, false);
  PathTracker tracker(path);
  const Pose2D pose{0.0, y, yaw};
  return model->predict(mdp.decide(0.0, pose, tracker.update(pose), path)).mean.z();
}
double turnAt(const std::string& decision, double y, double yaw) {
  return turnAt(params(decision), y, yaw);
}

}  // namespace

// Geometry, not the planner's numbers: a robot beside the path turns towards
// it, one aimed away turns back, with either way of picking the action.
TEST(MdpStrategy, SteersBackTowardsAStraightPath) {
  for (const std::string decision : {"held", "instant"}) {
    EXPECT_LT(turnAt(decision, 0.004, 0.0), 0.0) << decision << ": left of the path";
    EXPECT_GT(turnAt(decision, -0.004, 0.0), 0.0) << decision << ": right of the path";
    EXPECT_LT(turnAt(decision, 0.0, 0.3), 0.0) << decision << ": aimed left";
    EXPECT_GT(turnAt(decision, 0.0, -0.3), 0.0) << decision << ": aimed right";
  }
}

// The squared cross-track term alone (no linear term, no heading term) is a
// cost of being off the path: beside it, the robot turns back towards it.
TEST(MdpStrategy, SquaredCrossTrackAloneSteersBack) {
  MdpParams p = params("held");
  p.w1 = 0, p.w_heading = 0, p.w1_squared = 1e5;
  EXPECT_LT(turnAt(p, 0.006, 0.0), 0.0) << "left of the path";
  EXPECT_GT(turnAt(p, -0.006, 0.0), 0.0) << "right of the path";
}

TEST(MdpStrategy, UnknownDecisionIsRefusedByName) {
  try {
    MdpStrategy mdp(params("sometimes"), thesisTable());
    FAIL() << "accepted decision: sometimes";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mdp/decision"), std::string::npos) << e.what();
  }
}

TEST(MdpStrategy, BadHeadingReferenceAndTravelAreRefusedByName) {
  auto message = [](MdpParams p) {
    try {
      MdpStrategy mdp(p, thesisTable());
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  MdpParams p = params("held");
  p.heading_from = "nose";
  EXPECT_NE(message(p).find("mdp/heading_from"), std::string::npos) << message(p);
  p = params("held");
  p.w_heading = -1;
  EXPECT_NE(message(p).find("mdp/w_heading"), std::string::npos) << message(p);
  p = params("held");
  p.w1_squared = -1;
  EXPECT_NE(message(p).find("mdp/w1_squared"), std::string::npos) << message(p);
  p = params("held");
  p.min_travel = 0.05;  // Table 5.1's longest step is 21.6 mm
  EXPECT_NE(message(p).find("mdp/min_travel"), std::string::npos) << message(p);
}

// Table 5.1: the four pairs with neither motor above 10000 do not move the
// robot (their means are within 0.01 mm of zero); with min_travel 1 mm the
// planner never sends one, wherever the robot is.
TEST(MdpStrategy, MinTravelLeavesOutTheCommandsThatDoNotMove) {
  const auto model = thesisTable();
  const Path path({{-1.0, 0.0}, {1.0, 0.0}}, false);
  for (double y : {-0.02, 0.0, 0.01}) {
    for (double yaw : {-2.5, -0.5, 0.0, 1.0, 3.0}) {
      MdpParams p = params("held");
      p.min_travel = 0.001;
      MdpStrategy mdp(p, model);
      PathTracker tracker(path);
      const Pose2D pose{0.0, y, yaw};
      const MotorPwm sent = mdp.decide(0.0, pose, tracker.update(pose), path);
      EXPECT_GE(model->predict(sent).mean.head<2>().norm(), 0.001)
          << sent.toString() << " at y " << y << ", yaw " << yaw;
    }
  }
}

// levels: [] plans over the grid the network's file says it was fitted on:
// 3 levels on two motors are 9 commands; a file that records none is refused
// by name, and explicit levels still win.
TEST(MdpStrategy, EmptyLevelsPlanOverTheNetworksOwnGrid) {
  const std::string source =
      std::string(PRISMBOT_CONFIG_DIR) + "/models/recovered_table_5_1_mlp.yaml";
  const std::string file = ::testing::TempDir() + "/mlp_on_three_levels.yaml";
  {
    std::ifstream in(source);
    std::ofstream out(file);
    out << in.rdbuf() << "\npwm_levels: [0, 20000, 30000]\n";
  }
  MdpParams p = params("held");
  p.levels.clear();
  EXPECT_EQ(MdpStrategy(p, planner::loadMotionModel(file)).problem().actions, 9);
  try {
    MdpStrategy mdp(p, planner::loadMotionModel(source));
    FAIL() << "planned over no levels";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mdp/levels"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("pwm_levels"), std::string::npos) << e.what();
  }
  EXPECT_EQ(MdpStrategy(params("held"), planner::loadMotionModel(file)).problem().actions, 16);
}

// A live retune (dynamic_reconfigure) reaches the next decision: the speed
// term exp(w2 / sum of PWM) at w2 = 1e6 outweighs any path cost (exp(1e6 /
// 60000) against exp(1e6 / 50000)), so the fastest pair is all that is left;
// with coarse stages too (their action costs follow the problem's). A bad
// weight is refused by name and changes nothing.
TEST(MdpStrategy, ChangedCostWeightsChangeTheNextDecision) {
  for (int coarse_from : {0, 4}) {
    MdpParams p = params("held");
    p.coarse.from = coarse_from;
    MdpStrategy mdp(p, thesisTable());
    const Path path({{-1.0, 0.0}, {1.0, 0.0}}, false);
    PathTracker tracker(path);
    const Pose2D pose{0.0, 0.004, 0.3};  // beside the path, aimed away: it would turn
    const MotorPwm before = mdp.decide(0.0, pose, tracker.update(pose), path);
    EXPECT_NE(before[0], before[1]) << "turns back at first";
    MdpCostWeights w = mdp.costWeights();
    EXPECT_EQ(w.w2, 30000);
    w.w2 = 1e6;
    mdp.setCostWeights(w);
    const MotorPwm after = mdp.decide(0.0, pose, tracker.update(pose), path);
    EXPECT_EQ(after[0], 30000u) << coarse_from;
    EXPECT_EQ(after[1], 30000u) << coarse_from;
    MdpCostWeights bad = w;
    bad.w1 = -1;
    try {
      mdp.setCostWeights(bad);
      ADD_FAILURE() << "a negative w1 was taken";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("mdp/w1:"), std::string::npos) << e.what();
    }
    EXPECT_EQ(mdp.costWeights().w1, p.w1);
  }
}

// Reusing a solve (replan_period) decides as a fresh solve would. A robot
// drives the figure-8 on the model's mean steps, a pose every 1/120 s with
// the table's spread as its disturbance, steered by a strategy that reuses
// its solves and solves ahead between poses (prepareNext, as the planner's
// worker calls it); at every pose a strategy that solves at every decision is
// asked too. The expectation is that fresh solve: how much the reused action
// gives up in its scores (the score of the action sent against the best,
// over the spread of every action's), against what a solve at every pose
// itself gives up by sending its action one pose late (the fresh action of
// the pose before, scored at this one), as the live planner's worker does
// while it solves. Neither strategy has a session model or integral action,
// the state that would let the two drift apart.
TEST(MdpStrategy, AReusedSolveDecidesAsAFreshOneWould) {
  const auto model = thesisTable();
  MdpParams full = params("instant");
  full.w1_squared = 1e5, full.coarse.from = 3, full.min_travel = 0.004;
  MdpParams reused = full;
  reused.replan_period = 0.2, reused.replan_cells = 2;  // config/mdp.yaml's
  MdpStrategy fresh(full, model), b(reused, model);
  ASSERT_EQ(fresh.actions(), b.actions());
  const Path path = Path::figureEight(0.3, 0.3);
  PathTracker tracker(path);
  Pose2D pose{0.3, 0.0, M_PI / 2};  // the right lobe's tip, heading +y
  std::mt19937 rng(7);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double dt = 1.0 / 120, share = dt / full.step;  // a pose's share of a step
  const int poses = 30 * 120;
  int same = 0, late_same = 0;
  double lost = 0, late_lost = 0, progress = 0;
  MotorPwm before;
  for (int k = 0; k < poses; ++k) {
    const double t = k * dt;
    const TrackingError e = tracker.update(pose);
    progress = e.progress;
    const MotorPwm sent = b.decide(t, pose, e, path);
    b.prepareNext();
    const MotorPwm best = fresh.decide(t, pose, e, path);
    const std::vector<double>& s = fresh.instantScores();
    const double lo = *std::min_element(s.begin(), s.end());
    const double spread = *std::max_element(s.begin(), s.end()) - lo;
    auto given_up = [&](const MotorPwm& c) {
      const auto i = std::find(fresh.actions().begin(), fresh.actions().end(), c);
      return (s[static_cast<std::size_t>(i - fresh.actions().begin())] - lo) / spread;
    };
    same += sent == best, lost += given_up(sent);
    if (k > 0) late_same += before == best, late_lost += given_up(before);
    before = best;
    const planner::StepGaussian step = model->predict(sent);
    pose = afterStep(pose, share * step.mean.x() + std::sqrt(share) * step.stddev.x() * unit(rng),
                     share * step.mean.y() + std::sqrt(share) * step.stddev.y() * unit(rng),
                     share * step.mean.z() + std::sqrt(share) * step.stddev.z() * unit(rng));
  }
  std::cout << "reused: the fresh action in " << same << " of " << poses << " poses, "
            << 100 * lost / poses
            << " % of the scores' spread given up; one pose late: " << late_same << ", "
            << 100 * late_lost / (poses - 1) << " %; solves " << b.solves() << " ("
            << b.solvesAhead() << " ahead)\n";
  EXPECT_GT(progress, 0.6) << "m along the path in 30 s: it follows it";
  // Every decision reused a solve, solved, or (the first, before any solve
  // ahead) stood still.
  EXPECT_EQ(b.stills(), 1u);
  EXPECT_EQ(b.reuses() + (b.solves() - b.solvesAhead()) + b.stills(),
            static_cast<unsigned long>(poses));
  // Two cells at some 25 mm/s take 0.2 s, and a solve ahead comes at half
  // of either: some 10 a second, against 120 at every pose.
  EXPECT_LT(b.solves(), static_cast<unsigned long>(poses / 8)) << b.solves();
  EXPECT_LT(b.solves() - b.solvesAhead(), static_cast<unsigned long>(poses / 50))
      << "decisions that waited for a solve";
  // The tolerance stated in docs/controller.md (Reusing a solve): the fresh
  // action in at least 40 % of the poses, and no more than 12 % of the
  // scores' spread given up on average (a fresh action one pose late: 1.6 %;
  // the lap's error is what decides, measured there: no worse).
  EXPECT_GE(same, 0.4 * poses);
  EXPECT_LE(lost, 0.12 * poses);
}

// The same drive with the solves ahead on a thread of their own, as the
// planner's worker runs them (AsyncStrategy, preparesConcurrently): prepareNext
// called over and over on a second thread while the decisions go on. Every
// decision still reused a solve, solved, or stood still for the first values,
// the second thread's solves were taken up, and the robot follows the path.
TEST(MdpStrategy, SolvesAheadOnAnotherThreadAreTakenUp) {
  const auto model = thesisTable();
  MdpParams p = params("instant");
  p.w1_squared = 1e5, p.coarse.from = 3, p.min_travel = 0.004;
  p.replan_period = 0.2, p.replan_cells = 2;
  MdpStrategy b(p, model);
  ASSERT_TRUE(b.preparesConcurrently());
  const Path path = Path::figureEight(0.3, 0.3);
  PathTracker tracker(path);
  Pose2D pose{0.3, 0.0, M_PI / 2};
  const double dt = 1.0 / 120, share = dt / p.step;
  const int poses = 30 * 120;
  std::atomic<bool> done{false};
  std::thread ahead([&] {
    while (!done) b.prepareNext();
  });
  double progress = 0;
  for (int k = 0; k < poses; ++k) {
    const TrackingError e = tracker.update(pose);
    progress = e.progress;
    const planner::StepGaussian step = model->predict(b.decide(k * dt, pose, e, path));
    pose = afterStep(pose, share * step.mean.x(), share * step.mean.y(), share * step.mean.z());
  }
  done = true;
  ahead.join();
  std::cout << "solves " << b.solves() << " (" << b.solvesAhead() << " ahead), reuses "
            << b.reuses() << ", stood still " << b.stills() << "\n";
  EXPECT_GE(b.stills(), 1u);
  EXPECT_EQ(b.reuses() + (b.solves() - b.solvesAhead()) + b.stills(),
            static_cast<unsigned long>(poses));
  EXPECT_GT(b.solvesAhead(), 0u);
  EXPECT_GT(b.reuses(), 0u);
  EXPECT_GT(progress, 0.6) << "m along the path in 30 s: it follows it";
}
