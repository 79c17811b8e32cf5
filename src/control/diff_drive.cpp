#include "prismbot/control/diff_drive.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace prismbot {
namespace control {

void validate(const DiffDriveParams& p) {
  auto check = [](bool ok, const char* name, const char* why) {
    if (!ok) throw std::invalid_argument(std::string("diff_drive/") + name + ": " + why);
  };
  check(std::isfinite(p.pwm_min) && p.pwm_min >= 0 && p.pwm_min <= 65535, "pwm_min",
        "must be in [0, 65535]");
  check(std::isfinite(p.pwm_max) && p.pwm_max <= 65535 && p.pwm_max > p.pwm_min, "pwm_max",
        "must be above pwm_min and at most 65535");
  check(std::isfinite(p.pwm_nominal) && p.pwm_nominal >= p.pwm_min && p.pwm_nominal <= p.pwm_max,
        "pwm_nominal", "must lie in [pwm_min, pwm_max]");
  check(std::isfinite(p.gain) && p.gain >= 0, "gain", "must be a finite number >= 0");
  check(std::isfinite(p.scale_factor) && p.scale_factor >= 0, "scale_factor",
        "must be a finite number >= 0");
  check(p.steer_sign == 1 || p.steer_sign == -1, "steer_sign", "must be 1 or -1");
  MotorPwm::checkCount(p.motors);
  check(p.left_motor >= 0 && p.left_motor < p.motors, "left_motor",
        "must be a motor of the robot (0 to its motor count - 1)");
  check(p.right_motor >= 0 && p.right_motor < p.motors && p.right_motor != p.left_motor,
        "right_motor", "must be a motor of the robot other than left_motor");
}

DiffDriveStrategy::DiffDriveStrategy(const DiffDriveParams& params) : params_(params) {
  validate(params_);
}

void DiffDriveStrategy::setParams(const DiffDriveParams& params) {
  DiffDriveParams next = params;
  next.motors = params_.motors;
  next.left_motor = params_.left_motor, next.right_motor = params_.right_motor;
  validate(next);
  params_ = next;
}

MotorPwm DiffDriveStrategy::decide(double, const Pose2D&, const TrackingError& error, const Path&) {
  const double e = params_.steer_sign * (-params_.scale_factor * error.cross_track - error.heading);
  auto clampPwm = [&](double v) {
    return static_cast<unsigned>(std::lround(std::clamp(v, params_.pwm_min, params_.pwm_max)));
  };
  MotorPwm pwm = MotorPwm::zeros(params_.motors);
  pwm[params_.left_motor] = clampPwm(params_.pwm_nominal - params_.gain * e);
  pwm[params_.right_motor] = clampPwm(params_.pwm_nominal + params_.gain * e);
  return pwm;
}

}  // namespace control
}  // namespace prismbot
