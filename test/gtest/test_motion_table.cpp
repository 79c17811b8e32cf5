#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "prismbot/sim/plant_config.h"
#include "thesis_table.h"

using prismbot::sim::loadPlantConfig;

TEST(MotionTable, DefaultPlantHoldsTable51AtTheMeasuredPairs) {
  const auto table = loadPlantConfig(defaultPlantFile()).table;
  EXPECT_DOUBLE_EQ(table.stepDt(), 0.5);
  for (const ThesisCell& c : loadThesisTable()) {
    EXPECT_LT((table.mean(c.left, c.right) - c.mean).cwiseAbs().maxCoeff(), 1e-9)
        << c.left << "," << c.right;
    EXPECT_LT((table.stddev(c.left, c.right) - c.std).cwiseAbs().maxCoeff(), 1e-9)
        << c.left << "," << c.right;
  }
}

TEST(MotionTable, InterpolatesBilinearlyBetweenPairsAndClampsOutside) {
  const auto table = loadPlantConfig(defaultPlantFile()).table;
  const auto cells = loadThesisTable();
  auto at = [&](double l, double r) {
    for (const auto& c : cells) {
      if (c.left == l && c.right == r) return c.mean;
    }
    ADD_FAILURE() << "no cell " << l << "," << r;
    return Eigen::Vector3d(Eigen::Vector3d::Zero());
  };
  // Centre of the square between 20000 and 30000 on both motors: mean of its corners.
  const Eigen::Vector3d expect =
      (at(20000, 20000) + at(20000, 30000) + at(30000, 20000) + at(30000, 30000)) / 4.0;
  EXPECT_LT((table.mean(25000, 25000) - expect).norm(), 1e-12);
  // A quarter of the way along one edge.
  EXPECT_LT((table.mean(20000, 12500) - (0.75 * at(20000, 10000) + 0.25 * at(20000, 20000))).norm(),
            1e-12);
  // Continuous across a measured level: no jump, only the slope times the step.
  EXPECT_LT((table.mean(20000 - 1e-3, 20000) - table.mean(20000 + 1e-3, 20000)).norm(), 1e-7);
  // Beyond the measured range: the last level's motion.
  EXPECT_LT((table.mean(35000, 30000) - at(30000, 30000)).norm(), 1e-12);
}

namespace {

// A function multilinear in each PWM: what a table of it must interpolate exactly.
Eigen::Vector3d multilinear(const std::vector<double>& u) {
  double prod = 1.0, sum = 0.0;
  for (std::size_t m = 0; m < u.size(); ++m) {
    prod *= 1.0 + u[m] * 1e-4;
    sum += (m + 1.0) * u[m] * 1e-7;
  }
  return Eigen::Vector3d(sum, 1e-3 * prod, -sum);
}

}  // namespace

TEST(MotionTable, ThreeAndFourMotorsAreMultilinearBetweenCellsAndClampOutside) {
  const std::vector<double> levels = {0, 10000, 30000};
  for (int motors : {3, 4}) {
    std::vector<Eigen::Vector3d> mean, std;
    std::size_t cells = 1;
    for (int m = 0; m < motors; ++m) cells *= levels.size();
    // The cells in levelGrid order, spelled out here: motor 0 the slowest to change.
    for (std::size_t k = 0; k < cells; ++k) {
      std::vector<double> u(static_cast<std::size_t>(motors));
      std::size_t rest = k;
      for (int m = motors - 1; m >= 0; --m, rest /= levels.size()) u[m] = levels[rest % 3];
      mean.push_back(multilinear(u));
      std.push_back(multilinear(u).cwiseAbs());
    }
    const prismbot::sim::MotionTable table(levels, mean, std, 0.5, motors);
    EXPECT_EQ(table.cells(), cells);
    EXPECT_EQ(table.cellPwm(1)[motors - 1], 10000u);
    EXPECT_EQ(table.cellPwm(cells - 1)[0], 30000u);
    const std::vector<std::vector<double>> at = {
        {5000, 20000, 29999, 0}, {30000, 0, 15000, 7000}, {1, 2, 3, 4}, {10000, 10000, 10000, 0}};
    for (std::vector<double> u : at) {
      u.resize(static_cast<std::size_t>(motors));
      EXPECT_LT((table.mean(u.data()) - multilinear(u)).cwiseAbs().maxCoeff(), 1e-12);
    }
    std::vector<double> beyond(static_cast<std::size_t>(motors), 40000.0), top = beyond;
    std::fill(top.begin(), top.end(), 30000.0);
    EXPECT_LT((table.mean(beyond.data()) - multilinear(top)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_THROW(table.mean(0.0, 0.0), std::invalid_argument);  // not a two-motor table
  }
}
