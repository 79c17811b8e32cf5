// Each realism effect does what the plant file says it does.
#include <gtest/gtest.h>

#include <cmath>

#include "prismbot/sim/sim_rig.h"
#include "thesis_table.h"

using namespace prismbot;
using namespace prismbot::sim;

namespace {

// The default plant with one effect on (the nominal robot has battery, floor
// and lurch off; their sizes in the file are what a family member uses).
PlantConfig only(const std::string& keep) {
  PlantConfig c = loadPlantConfig(defaultPlantFile());
  for (const char* const* e = effectNames(); *e; ++e) {
    if (keep != *e) disableEffect(c, *e);
  }
  c.battery.enabled |= keep == "battery";
  c.floor.enabled |= keep == "floor";
  c.lurch.enabled |= keep == "lurch";
  return c;
}

double distance(const Pose2D& a, const Pose2D& b) { return std::hypot(b.x - a.x, b.y - a.y); }

Eigen::Vector3d tableMean(double l, double r) {
  // Bilinear interpolation of the CSV itself, as the independent expectation.
  const auto cells = loadThesisTable();
  auto at = [&](double x, double y) {
    for (const auto& c : cells) {
      if (c.left == x && c.right == y) return c.mean;
    }
    return Eigen::Vector3d(Eigen::Vector3d::Constant(NAN));
  };
  const double l0 = std::min(20000.0, std::floor(l / 10000) * 10000);
  const double r0 = std::min(20000.0, std::floor(r / 10000) * 10000);
  const double fl = (l - l0) / 10000, fr = (r - r0) / 10000;
  return (1 - fl) * ((1 - fr) * at(l0, r0) + fr * at(l0, r0 + 10000)) +
         fl * ((1 - fr) * at(l0 + 10000, r0) + fr * at(l0 + 10000, r0 + 10000));
}

}  // namespace

TEST(PlantEffects, SpinUpIsAFirstOrderLagOfItsTimeConstant) {
  PlantConfig c = only("spin_up");
  c.spin_up.tau = 0.05;  // whole physics steps, so the lag can be read at tau
  c.spin_up.tau_down = 0.08;
  PrismPlant plant(c, 1, Pose2D{});
  plant.setMotors(MotorPwm{30000, 20000});
  const int n = static_cast<int>(std::lround(c.spin_up.tau / c.physics_dt));
  for (int i = 0; i < n; ++i) plant.step();
  EXPECT_NEAR(plant.effectivePwm().x(), 30000 * (1 - std::exp(-1.0)), 30);
  EXPECT_NEAR(plant.effectivePwm().y(), 20000 * (1 - std::exp(-1.0)), 30);
  for (int i = 0; i < 10 * n; ++i) plant.step();
  EXPECT_NEAR(plant.effectivePwm().x(), 30000, 30000 * 1e-4);
  // Coasting down with its own time constant.
  plant.setMotors(MotorPwm{0, 20000});
  const int m = static_cast<int>(std::lround(c.spin_up.tau_down / c.physics_dt));
  for (int i = 0; i < m; ++i) plant.step();
  EXPECT_NEAR(plant.effectivePwm().x(), 30000 * std::exp(-1.0), 30);
  EXPECT_NEAR(plant.effectivePwm().y(), 20000, 30);  // already there
}

TEST(PlantEffects, CommandLatencyDelaysTheMotorsAndMocapDeliversLateWithTheExposureStamp) {
  PlantConfig c = only("latency");
  c.mocap.position_noise = 0.0;
  c.mocap.yaw_noise = 0.0;
  c.mocap.calibration_error = 0.0;
  SimRig rig(c, 1, Pose2D{});
  rig.sendCommand(0.0, MotorPwm{30000, 30000});
  std::vector<std::pair<double, Pose2D>> truth;  // (time, true pose) per physics step
  double first_motion = -1.0;
  std::vector<double> lags;
  for (int i = 0; i < 1000; ++i) {
    for (const MocapSample& s : rig.step()) {
      lags.push_back(rig.time() - s.stamp);
      for (const auto& [t, p] : truth) {
        if (std::abs(t - s.stamp) < 1e-9) {
          EXPECT_LT(distance(p, s.pose), 1e-6) << "at " << t;
        }
      }
    }
    truth.emplace_back(rig.time(), rig.plant().pose());
    if (first_motion < 0 && rig.plant().effectivePwm().x() > 0) first_motion = rig.time();
  }
  EXPECT_NEAR(first_motion, c.latency.command + c.physics_dt, 1.5e-3);
  ASSERT_FALSE(lags.empty());
  for (double lag : lags) EXPECT_NEAR(lag, c.latency.mocap, 1.5e-3);
}

TEST(PlantEffects, BatteryWeakensTheRobotOverTwentyMinutesOfFullDuty) {
  PlantConfig c = only("battery");
  c.battery.initial_used = 0.0;
  PrismPlant plant(c, 1, Pose2D{});
  plant.setMotors(MotorPwm{30000, 30000});
  auto speed = [&]() {  // mean body speed over 10 table steps, m/s
    const Pose2D a = plant.pose();
    for (int i = 0; i < 5000; ++i) plant.step();
    return distance(a, plant.pose()) / 5.0;
  };
  const double fresh = speed();
  while (plant.time() < 1200.0) plant.step();
  const double tired = speed();
  EXPECT_NEAR(plant.batteryFactor(), c.battery.end_pwm_factor, 0.01);
  // An empty cell makes 30000 act like 30000 * end_pwm_factor (24000) in the table.
  const Eigen::Vector3d full = tableMean(30000, 30000), weak = tableMean(24000, 24000);
  EXPECT_NEAR(fresh, full.head<2>().norm() / 0.5, 0.03 * fresh);
  EXPECT_NEAR(tired, weak.head<2>().norm() / 0.5, 0.03 * tired);
  EXPECT_LT(tired, 0.85 * fresh);
}

TEST(PlantEffects, FloorGripVariesFromPlaceToPlaceWithItsAmplitude) {
  const PlantConfig c = only("floor");
  PrismPlant plant(c, 1, Pose2D{});
  double sum = 0, sum_sq = 0;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double g = plant.floorGrip(i * 0.01, j * 0.01);  // a 2 m x 2 m floor
      sum += g;
      sum_sq += g * g;
    }
  }
  const double mean = sum / (n * n), sd = std::sqrt(sum_sq / (n * n) - mean * mean);
  EXPECT_NEAR(mean, 1.0, 0.05);
  EXPECT_NEAR(sd, c.floor.amplitude, 0.3 * c.floor.amplitude);
  double bias_sq = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) bias_sq += std::pow(plant.floorTurnBias(i * 0.01, j * 0.01), 2);
  }
  EXPECT_NEAR(std::sqrt(bias_sq / (n * n)), c.floor.turn_bias, 0.3 * c.floor.turn_bias);
  // Driving straight (a pair that goes straight on a flat floor) bends by the bias:
  // the robot's yaw rate is the bias times its speed.
  PrismPlant driving(c, 1, Pose2D{0.05, 0.07, 0.3});
  driving.setMotors(MotorPwm{30000, 30000});
  const Eigen::Vector3d step = tableMean(30000, 30000);
  for (int i = 0; i < 10; ++i) driving.step();
  const double expected_rate =
      step.z() / 0.5 * plant.floorGrip(0.05, 0.07) +
      plant.floorTurnBias(0.05, 0.07) * plant.floorGrip(0.05, 0.07) * step.head<2>().norm() / 0.5;
  EXPECT_NEAR((driving.pose().yaw - 0.3) / driving.time(), expected_rate,
              0.05 * std::abs(expected_rate));
  // The same floor for every run seed.
  PrismPlant other(c, 99, Pose2D{});
  EXPECT_DOUBLE_EQ(plant.floorGrip(0.1, 0.2), other.floorGrip(0.1, 0.2));
}

TEST(PlantEffects, LurchConcentratesMotionButKeepsTheMeanStep) {
  PlantConfig c = only("lurch");
  c.lurch.depth = 0.7;  // deep, so the pulse shows (the family allows 0.2)
  PrismPlant plant(c, 1, Pose2D{});
  double mean = 0, lo = 1e9, hi = 0;
  const int n = 3000;
  for (int i = 0; i < n; ++i) {
    const double f = plant.lurchFactor(c.lurch.period * i / n);
    mean += f / n;
    lo = std::min(lo, f);
    hi = std::max(hi, f);
  }
  EXPECT_NEAR(mean, 1.0, 1e-3);
  EXPECT_NEAR(lo, 1.0 - c.lurch.depth, 1e-3);
  EXPECT_GT(hi, 2.0);
  // Over whole lurch periods the robot gets as far as a steady one.
  PrismPlant steady(only("none"), 1, Pose2D{});
  plant.setMotors(MotorPwm{30000, 20000});
  steady.setMotors(MotorPwm{30000, 20000});
  const int periods = 30;
  const int n_steps = static_cast<int>(std::lround(periods * c.lurch.period / c.physics_dt));
  for (int i = 0; i < n_steps; ++i) plant.step(), steady.step();
  EXPECT_NEAR(plant.pose().yaw, steady.pose().yaw, 0.01 * std::abs(steady.pose().yaw));
  EXPECT_LT(distance(plant.pose(), steady.pose()), 0.01 * distance(Pose2D{}, steady.pose()));
}

TEST(PlantEffects, MocapRateNoiseAndDrops) {
  PlantConfig c = only("none");
  c.mocap.drop_probability = 0.2;
  SimRig rig(c, 5, Pose2D{});
  const Eigen::Vector2d bias = rig.calibrationError(0.0, 0.0);
  int frames = 0;
  double sum_sq = 0;
  while (rig.time() < 100.0 - 1e-9) {
    for (const MocapSample& s : rig.step()) {
      ++frames;
      sum_sq += std::pow(s.pose.x - bias.x(), 2);  // the robot stands at the origin
    }
  }
  EXPECT_NEAR(frames, 0.8 * 12000, 4 * std::sqrt(12000 * 0.2 * 0.8));
  EXPECT_NEAR(std::sqrt(sum_sq / frames), c.mocap.position_noise, 0.05 * c.mocap.position_noise);
  // The calibration error is smooth over the volume with the configured spread.
  double cal_sq = 0;
  for (int i = 0; i < 100; ++i) {
    for (int j = 0; j < 100; ++j) cal_sq += rig.calibrationError(i * 0.03, j * 0.03).squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(cal_sq / 2e4), c.mocap.calibration_error, 0.3 * c.mocap.calibration_error);
  EXPECT_LT((rig.calibrationError(0.1, 0.1) - rig.calibrationError(0.101, 0.1)).norm(), 2e-5);
}

TEST(PlantEffects, FirmwareWatchdogStopsTheMotorsAfterTwoSecondsWithoutASetpoint) {
  const PlantConfig c = only("none");
  SimRig rig(c, 1, Pose2D{});
  rig.sendCommand(0.0, MotorPwm{30000, 30000});
  while (rig.time() < 1.9) rig.step();
  EXPECT_GT(rig.plant().effectivePwm().x(), 0.0);  // still driving on the last setpoint
  while (rig.time() < 2.1) rig.step();
  EXPECT_EQ(rig.plant().effectivePwm().x(), 0.0);
}
