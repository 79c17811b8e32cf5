// What the simulated robot's Crazyflie logs of itself (plant_config.h's
// ImuConfig and the battery's voltage): the IMU and pm.vbat, sampled from the
// plant's body as it steps. Deterministic for a seed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <random>

#include "prismbot/sim/prism_plant.h"

namespace prismbot {
namespace sim {

struct ImuSample {
  double t = 0;                                    // s, the plant's clock
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();  // deg/s (gyro.x/y/z)
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();   // g (acc.x/y/z), 1 on z at rest
};

// pm.vbat (V) of a plant now: its charge used and its load.
double batteryVoltage(const PlantConfig& c, double used, double duty);

class RobotSenses {
 public:
  RobotSenses(const PlantConfig& config, std::uint64_t seed);
  // After each plant step: a sample when one is due (every 1/imu.rate s).
  std::optional<ImuSample> afterStep(const PrismPlant& plant);

 private:
  ImuConfig imu_;
  double period_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double next_ = 0;
  // The sample's mean over its period (a sensor's anti-alias filter): body
  // twist, acceleration and the motors' duty squared.
  Eigen::Vector3d twist_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d last_v_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d acc_sum_ = Eigen::Vector2d::Zero();
  double shake_sum_ = 0;
  int n_ = 0;
  bool started_ = false;
};

}  // namespace sim
}  // namespace prismbot
