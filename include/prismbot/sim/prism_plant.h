// The simulated Prism bot's body: from the PWM its motors get to its true
// pose on the floor. Deterministic for a seed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "prismbot/common/motor_pwm.h"
#include "prismbot/common/pose2d.h"
#include "prismbot/common/twist.h"
#include "prismbot/sim/plant_config.h"

namespace prismbot {
namespace sim {

using prismbot::stepForTwist;  // common/twist.h: the SE(2) maps
using prismbot::twistForStep;

class PrismPlant {
 public:
  PrismPlant(const PlantConfig& config, std::uint64_t seed, const Pose2D& start);

  // The PWM the firmware now applies (already past any command latency); throws
  // std::invalid_argument for a command of another motor count than the table's.
  void setMotors(const MotorPwm& pwm);
  // Advances the body by one physics step.
  void step();
  // Moves the body by (dx, dy) m in the world: another robot pushed it.
  void displace(double dx, double dy) { pose_.x += dx, pose_.y += dy; }

  double time() const { return time_; }
  const Pose2D& pose() const { return pose_; }
  // Effective PWM at the motors after spin-up and battery, as the table sees it.
  Eigen::VectorXd effectivePwm() const;
  int motors() const { return config_.table.motors(); }
  double batteryFactor() const;
  double floorGrip(double x, double y) const;
  // Curvature (1/m, + = left) that uneven grip under the two sides adds here.
  double floorTurnBias(double x, double y) const;
  double lurchFactor(double t) const;
  const PlantConfig& config() const { return config_; }
  // The last physics step's body twist (vx, vy m/s, wz rad/s): what an IMU on
  // the body feels of its motion.
  const Eigen::Vector3d& bodyTwist() const { return twist_; }
  // The motors' mean PWM over full duty (the battery's full_duty_pwm), 0..1.
  double duty() const;
  // The charge used (0..1; it stays at its start when the battery is off).
  double batteryUsed() const { return battery_used_; }

 private:
  PlantConfig config_;
  MotionTable steady_;  // the mean step the motors drive at each PWM pair
  // The table's spreads less the lateral spread that yaw noise already makes by
  // turning the forward motion within a step: what the disturbance must add.
  MotionTable injected_noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Pose2D pose_;
  double time_ = 0.0;
  Eigen::VectorXd target_pwm_;
  Eigen::VectorXd motor_pwm_;                              // after spin-up
  Eigen::Vector3d disturbance_ = Eigen::Vector3d::Zero();  // unit OU state per axis
  double noise_gain_ = 0.0;  // turns a step's spread into the OU's velocity scale
  double battery_used_ = 0.0;
  Eigen::Vector3d twist_ = Eigen::Vector3d::Zero();
  double lurch_phase_ = 0.0;
  double lurch_mean_ = 1.0;
  double floorField(int first_wave, double x, double y) const;
  // kx, ky, phase per wave: the grip's waves, then the turn bias's.
  Eigen::Matrix<double, Eigen::Dynamic, 3> floor_waves_;
};

}  // namespace sim
}  // namespace prismbot
