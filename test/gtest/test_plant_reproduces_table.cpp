// With only the table and its noise on, one control step of the simulated robot
// has Table 5.1's mean and spread for every PWM pair, in the robot frame, as
// motion capture would measure it.
#include <gtest/gtest.h>

#include <cmath>

#include "prismbot/sim/prism_plant.h"
#include "thesis_table.h"

using namespace prismbot;
using namespace prismbot::sim;

namespace {

PlantConfig tableAndNoiseOnly() {
  PlantConfig c = loadPlantConfig(defaultPlantFile());
  for (const char* e : {"spin_up", "latency", "battery", "floor", "lurch"}) disableEffect(c, e);
  return c;
}

// Robot-frame delta from a to b, yaw wrapped.
Eigen::Vector3d delta(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return Eigen::Vector3d(c * dx + s * dy, -s * dx + c * dy, wrapAngle(b.yaw - a.yaw));
}

}  // namespace

TEST(PlantReproducesTable, EveryPairsMeanAndSpreadInTheRobotFrame) {
  const PlantConfig config = tableAndNoiseOnly();
  const int steps = 3000;
  const int per_step = static_cast<int>(std::lround(config.table.stepDt() / config.physics_dt));
  for (const ThesisCell& cell : loadThesisTable()) {
    PrismPlant plant(config, 42, Pose2D{});
    plant.setMotors(MotorPwm{static_cast<unsigned>(cell.left), static_cast<unsigned>(cell.right)});
    for (int i = 0; i < per_step; ++i) plant.step();  // let the disturbance settle
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum_sq = Eigen::Vector3d::Zero();
    for (int k = 0; k < steps; ++k) {
      const Pose2D before = plant.pose();
      for (int i = 0; i < per_step; ++i) plant.step();
      const Eigen::Vector3d d = delta(before, plant.pose());
      sum += d;
      sum_sq += d.cwiseProduct(d);
    }
    const Eigen::Vector3d mean = sum / steps;
    // Table 5.1 is what motion capture measured: the true spread plus the
    // jitter of the two frames that bound each step.
    const double pj = config.mocap.position_noise, yj = config.mocap.yaw_noise;
    const Eigen::Vector3d jitter(2 * pj * pj, 2 * pj * pj, 2 * yj * yj);
    const Eigen::Vector3d sd = (sum_sq / steps - mean.cwiseProduct(mean) + jitter).cwiseSqrt();
    for (int a = 0; a < 3; ++a) {
      // The disturbance persists about a step, so neighbouring steps correlate:
      // the standard error uses a third of the samples as independent.
      const double se = cell.std[a] / std::sqrt(steps / 3.0);
      EXPECT_NEAR(mean[a], cell.mean[a], 4.0 * se + 1e-7)
          << "mean of axis " << a << " at " << cell.left << "," << cell.right;
      EXPECT_NEAR(sd[a], cell.std[a], 0.10 * cell.std[a])
          << "spread of axis " << a << " at " << cell.left << "," << cell.right;
    }
  }
}

TEST(PlantReproducesTable, TwistRoundTripsTheStepExactly) {
  for (const ThesisCell& cell : loadThesisTable()) {
    const Eigen::Vector3d back = stepForTwist(twistForStep(cell.mean, 0.5), 0.5);
    EXPECT_LT((back - cell.mean).norm(), 1e-12);
  }
}
