// The session model against steps made by a known rotation, scale and turn
// bias: it recovers them, its posterior narrows as 1/sqrt(steps), it maps a
// step by hand-worked geometry, and the window sums a held step's shares.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "prismbot/planner/session_model.h"

namespace prismbot {
namespace planner {
namespace {

// Three actions of the thesis robot's size: straight on, a left and a right bend.
std::vector<StepGaussian> actions() {
  auto step = [](double x, double y, double yaw) {
    StepGaussian s;
    s.mean = Eigen::Vector3d(x, y, yaw);
    s.stddev = Eigen::Vector3d(0.0012, 0.0010, 0.03);
    return s;
  };
  return {step(0.016, -0.001, -0.02), step(0.010, 0.002, 0.25), step(0.011, -0.003, -0.30)};
}

struct Truth {
  double theta, s, c, k;
  // The step today's robot makes for the model's `p`, noise-free.
  Eigen::Vector3d make(const Eigen::Vector3d& p) const {
    const double co = std::cos(theta), si = std::sin(theta);
    return Eigen::Vector3d(s * (co * p.x() - si * p.y()), s * (si * p.x() + co * p.y()),
                           c * p.z() + k * std::hypot(p.x(), p.y()));
  }
};

SessionModelParams noDrift() {
  SessionModelParams p;
  p.enabled = true;
  p.drift_rotation = p.drift_scale = p.drift_curvature = 0.0;
  p.noise_inflation = 1.0;
  return p;
}

// Feeds `n` steps of random actions, each with the action's own noise.
void feed(SessionModel& m, const Truth& truth, int n, std::mt19937& rng) {
  const std::vector<StepGaussian> a = actions();
  std::uniform_int_distribution<int> pick(0, static_cast<int>(a.size()) - 1);
  std::normal_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    const StepGaussian& s = a[static_cast<std::size_t>(pick(rng))];
    Eigen::Vector3d z = truth.make(s.mean);
    for (int j = 0; j < 3; ++j) z[j] += s.stddev[j] * unit(rng);
    m.observe(s.mean, s.stddev.cwiseProduct(s.stddev), z);
  }
}

TEST(SessionModel, RecoversAKnownRotationScaleAndTurnBias) {
  const Truth truth{0.4, 0.85, 1.1, 0.5};
  int covered_theta = 0, covered_s = 0, covered_k = 0;
  const int draws = 40;
  for (int d = 0; d < draws; ++d) {
    SessionModel m(noDrift());
    std::mt19937 rng(100 + d);
    feed(m, truth, 200, rng);
    EXPECT_EQ(m.rejected(), 0u);
    // Precise (200 steps of ~13 mm at ~1 mm of noise), and never far off its own width.
    EXPECT_LT(m.rotationSd(), 0.01);
    EXPECT_LT(m.scaleSd(), 0.01);
    EXPECT_NEAR(m.rotation(), truth.theta, 4 * m.rotationSd());
    EXPECT_NEAR(m.scale(), truth.s, 4 * m.scaleSd());
    EXPECT_NEAR(m.turnScale(), truth.c, 4 * std::sqrt(m.covariance()(2, 2)));
    EXPECT_NEAR(m.curvature(), truth.k, 4 * m.curvatureSd());
    covered_theta += std::abs(m.rotation() - truth.theta) <= 2 * m.rotationSd();
    covered_s += std::abs(m.scale() - truth.s) <= 2 * m.scaleSd();
    covered_k += std::abs(m.curvature() - truth.k) <= 2 * m.curvatureSd();
  }
  // A 2-sigma interval covers the truth about 95 % of the time: at least 34 of 40.
  EXPECT_GE(covered_theta, 34);
  EXPECT_GE(covered_s, 34);
  EXPECT_GE(covered_k, 34);
}

TEST(SessionModel, PosteriorNarrowsAsOneOverTheRootOfTheSteps) {
  // Far past the prior's weight, quadrupling the data halves the width.
  const Truth truth{-0.3, 1.05, 1.0, 0.0};
  std::vector<double> sd;
  for (int n : {100, 400, 1600}) {
    SessionModel m(noDrift());
    std::mt19937 rng(7);
    feed(m, truth, n, rng);
    sd.push_back(m.rotationSd());
  }
  EXPECT_NEAR(sd[0] / sd[1], 2.0, 0.15);
  EXPECT_NEAR(sd[1] / sd[2], 2.0, 0.1);
  // And it is the width of least squares: per translation axis the step's
  // noise over sqrt(sum of |p|^2) of the 1600 steps (sigma ~1.1 mm, |p| ~13 mm).
  EXPECT_GT(sd[2], 0.0011 / (0.018 * 40));
  EXPECT_LT(sd[2], 0.0011 / (0.009 * 40));
}

TEST(SessionModel, AppliesTheEstimateByGeometry) {
  SessionModelParams p = noDrift();
  p.plan_with_uncertainty = false;
  SessionModel m(p);
  // A quarter turn at scale 2: feed noise-free steps until it is learnt.
  const Truth truth{M_PI / 2, 2.0, 1.0, 0.0};
  StepGaussian fwd;
  fwd.mean = Eigen::Vector3d(0.010, 0.0, 0.0);
  fwd.stddev = Eigen::Vector3d(0.001, 0.001, 0.01);
  StepGaussian side = fwd;
  side.mean = Eigen::Vector3d(0.0, 0.010, 0.1);
  for (int i = 0; i < 400; ++i) {
    for (const StepGaussian* s : {&fwd, &side})
      m.observe(s->mean, s->stddev.cwiseProduct(s->stddev), truth.make(s->mean));
  }
  EXPECT_NEAR(m.rotation(), M_PI / 2, 1e-3);
  EXPECT_NEAR(m.scale(), 2.0, 1e-3);
  const StepGaussian out = m.apply(fwd);
  // 10 mm forward, turned a quarter left and doubled: 20 mm to the left.
  EXPECT_NEAR(out.mean.x(), 0.0, 5e-5);
  EXPECT_NEAR(out.mean.y(), 0.020, 5e-5);
  // Its spread turns with it: the x spread is now the y one, doubled.
  StepGaussian narrow = fwd;
  narrow.stddev = Eigen::Vector3d(0.003, 0.001, 0.01);
  const StepGaussian turned = m.apply(narrow);
  EXPECT_NEAR(turned.stddev.x(), 0.002, 1e-5);
  EXPECT_NEAR(turned.stddev.y(), 0.006, 1e-5);
  // toModel undoes apply.
  const Eigen::Vector3d back = m.toModel(m.apply(side).mean);
  EXPECT_NEAR((back - side.mean).norm(), 0.0, 1e-9);
}

TEST(SessionModel, WidensTheStepsByWhatItDoesNotKnow) {
  SessionModel m(noDrift());
  StepGaussian fwd;
  fwd.mean = Eigen::Vector3d(0.015, 0.0, 0.0);
  fwd.stddev = Eigen::Vector3d(0.001, 0.001, 0.02);
  // Before any step: the prior's rotation (0.5 rad) spreads a 15 mm step
  // sideways by 7.5 mm, and its scale (0.2) along by 3 mm.
  const StepGaussian wide = m.apply(fwd);
  EXPECT_NEAR(wide.stddev.y(), std::hypot(0.001, 0.5 * 0.015), 1e-9);
  EXPECT_NEAR(wide.stddev.x(), std::hypot(0.001, 0.2 * 0.015), 1e-9);
  std::mt19937 rng(3);
  feed(m, Truth{0.0, 1.0, 1.0, 0.0}, 300, rng);
  EXPECT_LT(m.apply(fwd).stddev.y(), 0.0011);
}

TEST(SessionModel, GatesAnOutlierAndCountsIt) {
  SessionModel m(noDrift());
  std::mt19937 rng(5);
  feed(m, Truth{0.1, 1.0, 1.0, 0.0}, 100, rng);
  const double before = m.rotation();
  // A tracking glitch: the robot jumps 10 cm sideways in a step.
  const StepGaussian s = actions()[0];
  EXPECT_FALSE(m.observe(s.mean, s.stddev.cwiseProduct(s.stddev), Eigen::Vector3d(0, 0.1, 0)));
  EXPECT_EQ(m.rejected(), 1u);
  EXPECT_EQ(m.rotation(), before);
}

TEST(SessionModel, DriftLetsItFollowAChange) {
  SessionModelParams p = noDrift();
  p.drift_rotation = 0.01;
  SessionModel m(p);
  std::mt19937 rng(11);
  feed(m, Truth{0.0, 1.0, 1.0, 0.0}, 500, rng);
  // A marker knocked: 0.2 rad from now on. 60 steps later it is there.
  feed(m, Truth{0.2, 1.0, 1.0, 0.0}, 60, rng);
  EXPECT_NEAR(m.rotation(), 0.2, 0.03);
}

TEST(SessionModel, BadParametersAreNamed) {
  SessionModelParams p;
  p.prior_rotation_sd = -1;
  try {
    SessionModel m(p);
    FAIL() << "accepted a negative prior";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mdp/session_prior_rotation_sd"), std::string::npos);
  }
  p = SessionModelParams();
  p.window = 0;
  EXPECT_THROW(SessionModel{p}, std::invalid_argument);
}

TEST(SessionWindow, SumsTheSharesOfAHeldStepIntoOne) {
  // A robot that does what the model says, seen at 120 poses a second: the
  // held step (an arc: 12 mm on, 0.3 rad of turn) split into the 60 shares of
  // one 0.5 s step; each window of the shares is one observation of the step.
  SessionModel m(noDrift());
  SessionWindow w;
  StepGaussian held;
  held.stddev = Eigen::Vector3d(0.001, 0.001, 0.02);
  const double dt = 0.5, turn = 0.3, chord = 0.012;
  // The arc's displacement in its start frame: the chord, half the turn to the left.
  held.mean = Eigen::Vector3d(chord * std::cos(turn / 2), chord * std::sin(turn / 2), turn);
  const int n = 60;
  Pose2D pose{0.1, 0.2, 1.0};
  EXPECT_FALSE(w.onPose(0.0, pose, nullptr, dt, m));
  int closed = 0;
  for (int i = 1; i <= 10 * n; ++i) {
    // Each share is a 1/n arc of the same curvature.
    const double t = turn / n;
    const double r = chord / (2 * std::sin(turn / 2));  // the arc's radius
    const double share_chord = 2 * r * std::sin(t / 2);
    pose = afterStep(pose, share_chord * std::cos(t / 2), share_chord * std::sin(t / 2), t);
    closed += w.onPose(i * dt / n, pose, &held, dt, m);
  }
  EXPECT_EQ(closed, 10);
  EXPECT_EQ(m.accepted(), 10u);
  // The model said what the robot did: nothing to learn, to rounding.
  EXPECT_NEAR(m.rotation(), 0.0, 1e-6);
  EXPECT_NEAR(m.scale(), 1.0, 1e-6);
  EXPECT_NEAR(m.curvature(), 0.0, 1e-4);
  // A gap longer than two steps starts again rather than spanning it.
  EXPECT_FALSE(w.onPose(10 * 0.5 + 1.5, pose, &held, 0.5, m));
  EXPECT_EQ(m.accepted(), 10u);
}

}  // namespace
}  // namespace planner
}  // namespace prismbot
