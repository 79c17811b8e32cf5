#include "prismbot/sim/prism_plant.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "prismbot/sim/seed_mix.h"

namespace prismbot {
namespace sim {
namespace {

// A table whose spreads, injected as the OU velocity disturbance, give each step
// the measured spreads as motion capture sees them. Yaw noise turns the forward motion: a yaw-rate
// disturbance g*sd_yaw*xi(u) at time u moves the robot sideways by
// v*(T - u) * (its integral), so the lateral variance it adds is
// v^2 sd_yaw^2 g^2 * integral of (T-u)(T-w) exp(-|u-w|/tau) over the step.
MotionTable injectedNoise(const MotionTable& table, double gain, double tau,
                          const MocapConfig& mocap) {
  const double T = table.stepDt();
  const int n = 200;
  double j = 0.0;
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const double u = (a + 0.5) * T / n, w = (b + 0.5) * T / n;
      j += (T - u) * (T - w) * std::exp(-std::abs(u - w) / tau);
    }
  }
  j *= (T / n) * (T / n);
  // Table 5.1 was measured by motion capture: its spreads hold the jitter of
  // the two frames that bound each step, which the rig adds back.
  const Eigen::Vector3d jitter(2 * mocap.position_noise * mocap.position_noise,
                               2 * mocap.position_noise * mocap.position_noise,
                               2 * mocap.yaw_noise * mocap.yaw_noise);
  std::vector<Eigen::Vector3d> mean, spread;
  for (std::size_t k = 0; k < table.cells(); ++k) {
    const Eigen::Vector3d& m = table.cellMean(k);
    const Eigen::Vector3d& sd = table.cellStd(k);
    const double v = m.x() / T;
    Eigen::Vector3d var = sd.cwiseProduct(sd) - jitter;
    var.y() -= v * v * sd.z() * sd.z() * gain * gain * j;
    // Never below a tenth of the measured spread: the table stays the truth.
    var = var.cwiseMax(0.01 * sd.cwiseProduct(sd));
    mean.push_back(m);
    spread.push_back(var.cwiseSqrt());
  }
  return MotionTable(table.levels(), mean, spread, T, table.motors());
}

}  // namespace

PrismPlant::PrismPlant(const PlantConfig& config, std::uint64_t seed, const Pose2D& start)
    : config_(config), rng_(splitmix(seed)), pose_(start) {
  // Unit OU per axis; its integral over one table step T has variance
  // 2 tau^2 (T/tau - 1 + exp(-T/tau)), so this gain gives each step the table's spread.
  const double T = config_.table.stepDt(), tau = config_.noise.tau;
  const double unit_gain = 1.0 / std::sqrt(2.0 * tau * tau * (T / tau - 1.0 + std::exp(-T / tau)));
  noise_gain_ = config_.noise.scale * unit_gain;
  // A solved plant runs on its hidden table; an unsolved one on the observation,
  // with the noise corrected analytically for jitter and yaw's lateral share.
  if (config_.solve.solved) {
    steady_ = config_.steady;
    injected_noise_ = config_.steady;
  } else {
    steady_ = config_.table;
    injected_noise_ = injectedNoise(config_.table, noise_gain_, tau, config_.mocap);
  }
  for (int i = 0; i < 3; ++i) disturbance_[i] = normal_(rng_);

  battery_used_ = config_.battery.initial_used;
  target_pwm_ = Eigen::VectorXd::Zero(motors());
  motor_pwm_ = Eigen::VectorXd::Zero(motors());

  std::uniform_real_distribution<double> unit(0.0, 1.0);
  lurch_phase_ = unit(rng_);
  // Mean of the raised-cosine pulse, so the lurch keeps the table's mean step.
  const int n = 1000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    sum += std::pow(0.5 + 0.5 * std::cos(2.0 * M_PI * (i + 0.5) / n), config_.lurch.sharpness);
  }
  lurch_mean_ = sum / n;

  std::mt19937_64 floor_rng(splitmix(config_.floor.seed));
  floor_waves_.resize(2 * config_.floor.waves, 3);
  const double k = 2.0 * M_PI / config_.floor.wavelength;
  for (int i = 0; i < floor_waves_.rows(); ++i) {
    const double dir = 2.0 * M_PI * unit(floor_rng);
    floor_waves_.row(i) << k * std::cos(dir), k * std::sin(dir), 2.0 * M_PI * unit(floor_rng);
  }
}

void PrismPlant::setMotors(const MotorPwm& pwm) {
  auto firmware = [&](double v) {
    if (v < config_.firmware.min_pwm) return 0.0;
    return std::min(v, config_.firmware.max_pwm);
  };
  if (pwm.motors() != motors()) {
    throw std::invalid_argument("a command for " + std::to_string(pwm.motors()) +
                                " motors; this plant is a " + std::to_string(motors()) +
                                "-motor robot's");
  }
  for (int i = 0; i < motors(); ++i) target_pwm_[i] = firmware(pwm[i]);
}

double PrismPlant::duty() const {
  // The mean over the motors (two: half their sum).
  return std::min(1.0, motor_pwm_.sum() / motors() / config_.battery.full_duty_pwm);
}

double PrismPlant::batteryFactor() const {
  if (!config_.battery.enabled) return 1.0;
  // Relative to the charge a run starts with: the table is the robot at that charge.
  const double k = 1.0 - config_.battery.end_pwm_factor;
  return (1.0 - k * std::min(battery_used_, 1.0)) / (1.0 - k * config_.battery.initial_used);
}

Eigen::VectorXd PrismPlant::effectivePwm() const {
  Eigen::VectorXd gains(motors());
  for (int i = 0; i < motors(); ++i) gains[i] = config_.legs.gain(i, motors());
  return motor_pwm_.cwiseProduct(gains) * batteryFactor();
}

double PrismPlant::floorField(int first_wave, double x, double y) const {
  const int n = config_.floor.waves;
  double sum = 0.0;
  for (int i = first_wave; i < first_wave + n; ++i) {
    sum += std::cos(floor_waves_(i, 0) * x + floor_waves_(i, 1) * y + floor_waves_(i, 2));
  }
  // Each cosine has variance 1/2: normalised to unit spread.
  return sum / std::sqrt(0.5 * n);
}

double PrismPlant::floorGrip(double x, double y) const {
  if (!config_.floor.enabled) return 1.0;
  return std::clamp(1.0 + config_.floor.amplitude * floorField(0, x, y), 0.2, 1.8);
}

double PrismPlant::floorTurnBias(double x, double y) const {
  if (!config_.floor.enabled) return 0.0;
  return config_.floor.turn_bias * floorField(config_.floor.waves, x, y);
}

double PrismPlant::lurchFactor(double t) const {
  if (!config_.lurch.enabled) return 1.0;
  const double pulse =
      std::pow(0.5 + 0.5 * std::cos(2.0 * M_PI * (t / config_.lurch.period + lurch_phase_)),
               config_.lurch.sharpness);
  return (1.0 - config_.lurch.depth) + config_.lurch.depth * pulse / lurch_mean_;
}

void PrismPlant::step() {
  const double h = config_.physics_dt;
  if (config_.spin_up.enabled) {
    for (int i = 0; i < motors(); ++i) {
      const double tau =
          target_pwm_[i] >= motor_pwm_[i] ? config_.spin_up.tau : config_.spin_up.tau_down;
      motor_pwm_[i] += (target_pwm_[i] - motor_pwm_[i]) * (1.0 - std::exp(-h / tau));
    }
  } else {
    motor_pwm_ = target_pwm_;
  }
  const Eigen::VectorXd pwm = effectivePwm();
  Eigen::Vector3d twist = twistForStep(steady_.mean(pwm.data()), steady_.stepDt());
  twist *= floorGrip(pose_.x, pose_.y) * lurchFactor(time_) * config_.session.grip;
  twist.z() += (floorTurnBias(pose_.x, pose_.y) + config_.session.turn_bias) *
               std::hypot(twist.x(), twist.y());
  if (config_.noise.enabled) {
    const double a = std::exp(-h / config_.noise.tau);
    const double b = std::sqrt(1.0 - a * a);
    for (int i = 0; i < 3; ++i) disturbance_[i] = a * disturbance_[i] + b * normal_(rng_);
    twist += noise_gain_ * injected_noise_.stddev(pwm.data()).cwiseProduct(disturbance_);
  }

  twist_ = twist;
  const Eigen::Vector3d d = stepForTwist(twist, h);
  pose_ = afterStep(pose_, d.x(), d.y(), d.z());

  if (config_.battery.enabled) battery_used_ += h * duty() / config_.battery.capacity;
  time_ += h;
}

}  // namespace sim
}  // namespace prismbot
