// The thesis' differential-drive baseline (Algorithm 1), a P controller: the
// signed steering error e = -scale_factor * cross_track - heading_error (rad;
// positive means turn left), and left = nominal - gain * e, right = nominal +
// gain * e, clamped. Algorithm 1 writes the sign of the angle term by which side
// of the path the robot is on; with both errors signed left-positive that is
// this one formula. steer_sign -1 swaps which motor speeds up (a robot whose
// first motor in command order turns it left, config/robots/prism_mirrored.yaml);
// with two motors that is also every other assignment of motors to sides. On a
// robot of more motors, left_motor and right_motor (command-order indices)
// are its two sides and the others stay off.
#pragma once

#include "prismbot/common/motor_pwm.h"
#include "prismbot/control/strategy.h"

namespace prismbot {
namespace control {

struct DiffDriveParams {
  double pwm_nominal = 22000;  // PWM of both motors on the path
  double gain = 10000;         // PWM per radian of steering error
  double scale_factor = 20;    // rad of steering per metre of cross-track error
  double pwm_min = 0;
  double pwm_max = 30000;
  double steer_sign = 1;  // +1: the thesis' Algorithm 1; -1: the motors' sides swapped
  int left_motor = 0;     // the motor (command order) on the left side
  int right_motor = 1;    // the motor on the right side
  int motors = 2;         // the robot's (its robot file's), not a parameter
};

// Throws std::invalid_argument naming the parameter and why.
void validate(const DiffDriveParams& p);

class DiffDriveStrategy : public Strategy {
 public:
  explicit DiffDriveStrategy(const DiffDriveParams& params);
  MotorPwm decide(double t, const Pose2D& pose, const TrackingError& error,
                  const Path& path) override;
  std::string name() const override { return "diff_drive"; }
  int motors() const override { return params_.motors; }
  const DiffDriveParams& params() const { return params_; }
  // New gains (a live retune): validated first, so a bad set throws
  // std::invalid_argument naming the parameter and the old ones stay.
  // The motor count and sides cannot change.
  void setParams(const DiffDriveParams& params);

 private:
  DiffDriveParams params_;
};

}  // namespace control
}  // namespace prismbot
