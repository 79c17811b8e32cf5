// The planner's action subset against hand-worked picks and a brute-force
// k-centre optimum (farthest-point sampling is within twice its radius).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "prismbot/planner/action_selection.h"

using namespace prismbot::planner;

namespace {

StepGaussian step(double dx, double dy, double dyaw) {
  StepGaussian s;
  s.mean = Eigen::Vector3d(dx, dy, dyaw);
  return s;
}

}  // namespace

TEST(CoveringActions, OnALineTheEndsThenTheMiddle) {
  std::vector<StepGaussian> steps;
  for (int i = 0; i <= 10; ++i) steps.push_back(step(1e-3 * i, 0, 0));
  const std::vector<std::size_t> picked = coveringActions(steps, 3);
  EXPECT_EQ(picked, (std::vector<std::size_t>{10, 0, 5}));
  EXPECT_EQ(coveringActions(steps, 0).size(), steps.size());   // 0: all
  EXPECT_EQ(coveringActions(steps, 99).size(), steps.size());  // more than there are: all
}

TEST(CoveringActions, WithinTwiceTheBestCoverageOfAnySubset) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<StepGaussian> steps;
    for (int i = 0; i < 11; ++i) steps.push_back(step(0.02 * u(rng), 0.01 * u(rng), 0.3 * u(rng)));
    // The same per-axis units as the selection: the spread of the means.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero(), var = Eigen::Vector3d::Zero();
    for (const auto& s : steps) mean += s.mean / 11.0;
    for (const auto& s : steps) var += (s.mean - mean).cwiseAbs2() / 11.0;
    const Eigen::Vector3d scale = var.cwiseSqrt();
    auto radius = [&](const std::vector<std::size_t>& set) {
      double worst = 0;
      for (const auto& s : steps) {
        double best = INFINITY;
        for (std::size_t j : set) {
          best = std::min(best, (s.mean - steps[j].mean).cwiseQuotient(scale).norm());
        }
        worst = std::max(worst, best);
      }
      return worst;
    };
    const std::size_t k = 3;
    double optimum = INFINITY;
    for (std::size_t a = 0; a < 11; ++a) {
      for (std::size_t b = a + 1; b < 11; ++b) {
        for (std::size_t c = b + 1; c < 11; ++c) optimum = std::min(optimum, radius({a, b, c}));
      }
    }
    const std::vector<std::size_t> picked = coveringActions(steps, k);
    ASSERT_EQ(picked.size(), k);
    EXPECT_EQ(std::set<std::size_t>(picked.begin(), picked.end()).size(), k);  // no repeats
    EXPECT_LE(radius(picked), 2.0 * optimum + 1e-12) << trial;
  }
}
