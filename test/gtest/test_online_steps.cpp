// Learning while it runs: the refined Gaussian moves from the model's to the
// observed steps' moments, forgets, and stays bounded under bad data.
#include <gtest/gtest.h>

#include <random>

#include "prismbot/planner/online_steps.h"

namespace prismbot {
namespace planner {
namespace {

StepGaussian prior() {
  StepGaussian s;
  s.mean = Eigen::Vector3d(0.020, 0.0, 0.05);
  s.stddev = Eigen::Vector3d(0.0014, 0.0007, 0.02);
  return s;
}

TEST(OnlineSteps, ConvergesTowardsTheObservedMomentsByTheBlend) {
  OnlineLearningParams p;
  p.enabled = true;
  OnlineSteps learn({prior()}, p);
  std::mt19937 rng(3);
  std::normal_distribution<double> nx(0.017, 0.002), ny(0.0005, 0.0007), nyaw(-0.06, 0.03);
  for (int k = 0; k < 2000; ++k) learn.observe(0, Eigen::Vector3d(nx(rng), ny(rng), nyaw(rng)));
  // With memory M the data weigh M (a geometric sum), the prior w0:
  // mean = (w0 * prior + M * observed) / (w0 + M).
  const double w0 = p.prior_weight, m = p.memory;
  const StepGaussian s = learn.current(0);
  EXPECT_NEAR(s.mean.x(), (w0 * 0.020 + m * 0.017) / (w0 + m), 0.0006);
  EXPECT_NEAR(s.mean.z(), (w0 * 0.05 + m * -0.06) / (w0 + m), 0.01);
  EXPECT_EQ(learn.rejected(), 0u);
}

TEST(OnlineSteps, RejectsOutliersAndStaysWithinTheShiftBound) {
  OnlineLearningParams p;
  p.enabled = true;
  OnlineSteps learn({prior()}, p);
  // A bad stretch: tracking glitches 10 cm away are all rejected.
  for (int k = 0; k < 100; ++k) EXPECT_FALSE(learn.observe(0, Eigen::Vector3d(0.12, 0, 0)));
  EXPECT_EQ(learn.current(0).mean, prior().mean);
  // A drift that creeps in by small steps is followed only up to the bound.
  for (int k = 0; k < 3000; ++k) {
    const StepGaussian now = learn.current(0);
    learn.observe(0, now.mean + Eigen::Vector3d(0.0025, 0, 0.09));
  }
  const StepGaussian s = learn.current(0);
  // It reaches the bound and goes no further.
  EXPECT_LE(s.mean.x(), prior().mean.x() + p.max_shift_xy + 1e-12);
  EXPECT_GT(s.mean.x(), prior().mean.x() + p.max_shift_xy - 1e-6);
  EXPECT_LE(s.mean.z(), prior().mean.z() + p.max_shift_yaw + 1e-12);
  EXPECT_GT(s.mean.z(), prior().mean.z() + p.max_shift_yaw - 1e-4);
  EXPECT_LE(s.stddev.x(), 3 * prior().stddev.x() + 1e-4);
}

TEST(OnlineSteps, ForgetsOldData) {
  OnlineLearningParams p;
  p.enabled = true;
  p.memory = 10;
  OnlineSteps learn({prior()}, p);
  for (int k = 0; k < 200; ++k) learn.observe(0, Eigen::Vector3d(0.018, 0, 0.05));
  for (int k = 0; k < 200; ++k) learn.observe(0, Eigen::Vector3d(0.022, 0, 0.05));
  // The first stretch has decayed by 0.9^200: only the second and the prior remain.
  EXPECT_NEAR(learn.current(0).mean.x(), (10 * 0.020 + 10 * 0.022) / 20, 1e-9);
}

TEST(OnlineSteps, OtherActionsAndBadInputUntouched) {
  OnlineLearningParams p;
  p.enabled = true;
  StepGaussian other = prior();
  other.mean.z() = -0.1;
  OnlineSteps learn({prior(), other}, p);
  for (int k = 0; k < 50; ++k) learn.observe(0, Eigen::Vector3d(0.019, 0, 0.04));
  EXPECT_EQ(learn.current(1).mean, other.mean);
  EXPECT_FALSE(learn.observe(5, Eigen::Vector3d::Zero()));
  EXPECT_FALSE(learn.observe(0, Eigen::Vector3d(NAN, 0, 0)));
  p.memory = 0;
  EXPECT_THROW(OnlineSteps({prior()}, p), std::invalid_argument);
}

}  // namespace
}  // namespace planner
}  // namespace prismbot
