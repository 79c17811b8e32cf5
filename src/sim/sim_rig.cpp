#include "prismbot/sim/sim_rig.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace prismbot {
namespace sim {

SimRig::SimRig(const PlantConfig& config, std::uint64_t seed, const Pose2D& start)
    : plant_(config, seed, start),
      rng_(seed ^ 0x6d6f636170ull),
      senses_(config, seed ^ 0x696d75ull) {
  // The calibration is a property of the mocap system, not of the run: fixed waves.
  std::mt19937_64 cal(0x63616c6962ull);
  const double k = 2.0 * M_PI / config.mocap.calibration_wavelength;
  for (int i = 0; i < calibration_waves_.rows(); ++i) {
    const double dir = 2.0 * M_PI * unit_(cal);
    calibration_waves_.row(i) << k * std::cos(dir), k * std::sin(dir), 2.0 * M_PI * unit_(cal),
        2.0 * M_PI * unit_(cal);
  }
}

Eigen::Vector2d SimRig::calibrationError(double x, double y) const {
  Eigen::Vector2d e = Eigen::Vector2d::Zero();
  for (int i = 0; i < calibration_waves_.rows(); ++i) {
    const double a = calibration_waves_(i, 0) * x + calibration_waves_(i, 1) * y;
    e += Eigen::Vector2d(std::cos(a + calibration_waves_(i, 2)),
                         std::cos(a + calibration_waves_(i, 3)));
  }
  // Each cosine has variance 1/2: scaled to the configured spread per axis.
  return e * plant_.config().mocap.calibration_error / std::sqrt(0.5 * calibration_waves_.rows());
}

void SimRig::sendCommand(double t, const MotorPwm& pwm) {
  if (pwm.motors() != plant_.motors()) {
    throw std::invalid_argument("a command for " + std::to_string(pwm.motors()) +
                                " motors; the plant is a " + std::to_string(plant_.motors()) +
                                "-motor robot's");
  }
  const LatencyConfig& l = plant_.config().latency;
  const double at = t + (l.enabled ? l.command : 0.0);
  // Commands arrive in the order sent; a later one never overtakes.
  while (!commands_.empty() && commands_.back().apply_at > at) commands_.pop_back();
  commands_.push_back({at, pwm});
}

std::vector<MocapSample> SimRig::step() {
  const double eps = 1e-9;
  while (!commands_.empty() && commands_.front().apply_at <= plant_.time() + eps) {
    plant_.setMotors(commands_.front().pwm);
    last_setpoint_ = commands_.front().apply_at;
    commands_.pop_front();
  }
  if (plant_.time() - last_setpoint_ > plant_.config().firmware.watchdog_stop) {
    plant_.setMotors(MotorPwm::zeros(plant_.motors()));
  }
  const Pose2D before = plant_.pose();
  const double then = plant_.time();
  plant_.step();
  if (senses_on_) {
    if (auto s = senses_.afterStep(plant_)) imu_.push_back(*s);
  }
  const double now = plant_.time();
  const PlantConfig& c = plant_.config();

  // Frames are exposed on the mocap's own clock, at multiples of its period.
  const double period = 1.0 / c.mocap.rate;
  while (next_frame_ <= now + eps) {
    const bool dropped = c.mocap.drop_probability > 0.0 && unit_(rng_) < c.mocap.drop_probability;
    if (tracked_ && !dropped) {
      MocapSample s;
      s.stamp = next_frame_;
      // The pose at the exposure itself, between the physics steps around it
      // (frames at 120 Hz fall between 1 ms steps).
      const double u = std::clamp((next_frame_ - then) / std::max(now - then, 1e-12), 0.0, 1.0);
      const Pose2D& after = plant_.pose();
      s.pose.x = before.x + u * (after.x - before.x);
      s.pose.y = before.y + u * (after.y - before.y);
      s.pose.yaw = wrapAngle(before.yaw + u * wrapAngle(after.yaw - before.yaw));
      const Eigen::Vector2d bias = calibrationError(s.pose.x, s.pose.y);
      s.pose.x += bias.x() + c.mocap.position_noise * normal_(rng_);
      s.pose.y += bias.y() + c.mocap.position_noise * normal_(rng_);
      s.pose.yaw = wrapAngle(s.pose.yaw + c.session.yaw_offset + c.mocap.yaw_noise * normal_(rng_));
      in_flight_.push_back(s);
    }
    ++frame_index_;
    next_frame_ = frame_index_ * period;
  }

  std::vector<MocapSample> arrived;
  const double latency = c.latency.enabled ? c.latency.mocap : 0.0;
  while (!in_flight_.empty() && in_flight_.front().stamp + latency <= now + eps) {
    arrived.push_back(in_flight_.front());
    in_flight_.pop_front();
  }
  return arrived;
}

std::vector<ImuSample> SimRig::takeImu() {
  std::vector<ImuSample> out;
  out.swap(imu_);
  return out;
}

double SimRig::batteryVoltage() const {
  return sim::batteryVoltage(plant_.config(), plant_.batteryUsed(), plant_.duty());
}

}  // namespace sim
}  // namespace prismbot
