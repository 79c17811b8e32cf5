#include "prismbot/sim/robot_senses.h"

#include <algorithm>
#include <cmath>

namespace prismbot {
namespace sim {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kGravity = 9.80665;  // m/s^2 per g

double saturate(double v, double range) { return std::clamp(v, -range, range); }

}  // namespace

double batteryVoltage(const PlantConfig& c, double used, double duty) {
  const BatteryConfig& b = c.battery;
  const double u = std::clamp(used, 0.0, 1.0);
  return b.voltage_full - (b.voltage_full - b.voltage_empty) * u -
         b.voltage_sag * std::clamp(duty, 0.0, 1.0);
}

RobotSenses::RobotSenses(const PlantConfig& config, std::uint64_t seed)
    : imu_(config.imu), period_(1.0 / config.imu.rate), rng_(seed) {}

std::optional<ImuSample> RobotSenses::afterStep(const PrismPlant& plant) {
  if (!imu_.enabled) return std::nullopt;
  const Eigen::Vector3d& w = plant.bodyTwist();
  const double h = plant.config().physics_dt;
  if (!started_) {
    started_ = true;
    last_v_ = w.head<2>();
    next_ = plant.time() - h + period_;  // the run's start, one period on
  }
  // The body's acceleration in its own frame: dv/dt + w x v.
  const Eigen::Vector2d v = w.head<2>();
  const Eigen::Vector2d dv = (v - last_v_) / h;
  last_v_ = v;
  acc_sum_ += Eigen::Vector2d(dv.x() - w.z() * v.y(), dv.y() + w.z() * v.x());
  twist_sum_ += w;
  shake_sum_ += plant.duty() * plant.duty();
  ++n_;
  if (plant.time() < next_ - 0.5 * h) return std::nullopt;
  next_ += period_;
  const double shake = shake_sum_ / n_;
  ImuSample s;
  s.t = plant.time();
  const Eigen::Vector3d mean_twist = twist_sum_ / n_;
  const Eigen::Vector2d mean_acc = acc_sum_ / n_;
  for (int i = 0; i < 3; ++i) {
    const double body = i == 2 ? kRadToDeg * mean_twist.z() + imu_.gyro_bias : 0.0;
    const double sd = std::hypot(imu_.gyro_noise, imu_.gyro_vibration * shake);
    s.gyro[i] = saturate(body + sd * normal_(rng_), imu_.gyro_range);
    const double a = i < 2 ? mean_acc[i] / kGravity : 1.0;
    const double sd_a = std::hypot(imu_.acc_noise, imu_.acc_vibration * shake);
    s.acc[i] = saturate(a + sd_a * normal_(rng_), imu_.acc_range);
  }
  twist_sum_.setZero();
  acc_sum_.setZero();
  shake_sum_ = 0;
  n_ = 0;
  return s;
}

}  // namespace sim
}  // namespace prismbot
