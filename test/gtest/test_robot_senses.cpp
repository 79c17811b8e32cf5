// The simulated robot's senses: the gyro's yaw rate is the body's own turn
// (read independently from the plant's pose over a run) plus its bias; the
// shaking grows with the motors' duty as the file says; samples come at the
// file's rate and saturate at the range; pm.vbat falls with the charge used
// and sags under load, by the file's numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "prismbot/sim/robot_senses.h"
#include "prismbot/sim/sim_rig.h"
#include "thesis_table.h"

using namespace prismbot;
using namespace prismbot::sim;

namespace {

struct SensedRun {
  std::vector<ImuSample> samples;
  double turned = 0;  // rad, the plant's own yaw change, unwrapped
  double seconds = 0;
};

SensedRun drive(PlantConfig c, const MotorPwm& pwm, double seconds, std::uint64_t seed = 3) {
  PrismPlant plant(c, seed, Pose2D{});
  RobotSenses senses(c, seed + 100);
  plant.setMotors(pwm);
  SensedRun r;
  double yaw = plant.pose().yaw;
  const int n = static_cast<int>(std::lround(seconds / c.physics_dt));
  for (int i = 0; i < n; ++i) {
    plant.step();
    r.turned += wrapAngle(plant.pose().yaw - yaw);
    yaw = plant.pose().yaw;
    if (auto s = senses.afterStep(plant)) r.samples.push_back(*s);
  }
  r.seconds = seconds;
  return r;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}

double sd(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}

std::vector<double> axis(const SensedRun& r, bool gyro, int i) {
  std::vector<double> out;
  for (const auto& s : r.samples) out.push_back(gyro ? s.gyro[i] : s.acc[i]);
  return out;
}

}  // namespace

TEST(RobotSenses, AtRestTheGyroReadsItsBiasAndTheAccelerometerOneG) {
  PlantConfig c = loadPlantConfig(defaultPlantFile());
  c.noise.enabled = false;  // a body that does not move at all (the 0/0 row still shivers)
  const SensedRun r = drive(c, MotorPwm{0, 0}, 10.0);
  ASSERT_EQ(static_cast<int>(r.samples.size()), static_cast<int>(10.0 * c.imu.rate));
  const auto gz = axis(r, true, 2), az = axis(r, false, 2);
  const double n = static_cast<double>(gz.size());
  EXPECT_NEAR(mean(gz), c.imu.gyro_bias, 4 * c.imu.gyro_noise / std::sqrt(n));
  EXPECT_NEAR(sd(gz), c.imu.gyro_noise, 0.1 * c.imu.gyro_noise);
  EXPECT_NEAR(mean(az), 1.0, 4 * c.imu.acc_noise / std::sqrt(n));
  EXPECT_NEAR(sd(axis(r, false, 0)), c.imu.acc_noise, 0.1 * c.imu.acc_noise);
}

TEST(RobotSenses, DrivingTheGyroReadsTheBodysOwnTurnAndTheShakingOfItsMotors) {
  PlantConfig c = loadPlantConfig(defaultPlantFile());
  const MotorPwm pwm{30000, 10000};  // a turn to the right (Table 5.1)
  const SensedRun r = drive(c, pwm, 20.0);
  const auto gz = axis(r, true, 2);
  // The body's mean turn from its poses, in deg/s, plus the bias.
  const double turn = r.turned / r.seconds * 180.0 / M_PI + c.imu.gyro_bias;
  const double duty = (30000.0 + 10000.0) / 2 / c.battery.full_duty_pwm;
  const double shake = std::hypot(c.imu.gyro_noise, c.imu.gyro_vibration * duty * duty);
  EXPECT_NEAR(mean(gz), turn, 4 * shake / std::sqrt(gz.size()) + 0.02 * std::abs(turn))
      << "turn " << turn;
  EXPECT_LT(turn, -1.0);  // it does turn
  // x and y see only the shaking (the body is flat): its size is the file's.
  EXPECT_NEAR(sd(axis(r, true, 0)), shake, 0.1 * shake);
  EXPECT_NEAR(sd(axis(r, false, 1)), std::hypot(c.imu.acc_noise, c.imu.acc_vibration * duty * duty),
              0.1 * c.imu.acc_vibration * duty * duty);
}

TEST(RobotSenses, TheRangeSaturatesAndTheRateIsTheFiles) {
  PlantConfig c = loadPlantConfig(defaultPlantFile());
  c.imu.rate = 50;
  c.imu.gyro_vibration = 5000;
  c.imu.gyro_range = 250;
  const SensedRun r = drive(c, MotorPwm{30000, 30000}, 2.0);
  EXPECT_EQ(r.samples.size(), 100u);
  int at_range = 0;
  for (const auto& s : r.samples) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(std::abs(s.gyro[i]), 250.0);
      at_range += std::abs(s.gyro[i]) == 250.0;
    }
  }
  EXPECT_GT(at_range, 100);
}

TEST(RobotSenses, TheBatteryVoltageFallsWithTheChargeAndSagsUnderLoad) {
  PlantConfig c = loadPlantConfig(defaultPlantFile());
  const BatteryConfig& b = c.battery;
  EXPECT_DOUBLE_EQ(batteryVoltage(c, 0.0, 0.0), b.voltage_full);
  EXPECT_DOUBLE_EQ(batteryVoltage(c, 1.0, 0.0), b.voltage_empty);
  EXPECT_DOUBLE_EQ(batteryVoltage(c, 0.5, 1.0),
                   0.5 * (b.voltage_full + b.voltage_empty) - b.voltage_sag);
  // A draining robot at full duty for a tenth of its capacity.
  c.battery.enabled = true;
  c.battery.initial_used = 0.2;
  c.battery.capacity = 100;
  PrismPlant plant(c, 1, Pose2D{});
  plant.setMotors(MotorPwm{30000, 30000});
  for (int i = 0; i < 10000; ++i) plant.step();  // 10 s
  EXPECT_NEAR(plant.batteryUsed(), 0.3, 0.002);  // spin-up costs a few ms
  EXPECT_NEAR(batteryVoltage(c, plant.batteryUsed(), plant.duty()),
              b.voltage_full - 0.3 * (b.voltage_full - b.voltage_empty) - b.voltage_sag, 0.01);
}
