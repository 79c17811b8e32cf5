#include <gtest/gtest.h>

#include <algorithm>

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
