// The learned model's step for a command, as the estimator's motion between
// poses: a body twist (vx, vy m/s, wz rad/s) and its variance per second
// (the step's spread over its dt). A table answers only at its levels; a
// command between them (the baseline's) gets the interpolation of the steps
// around it, by the rule the simulator reads its table with
// (common/level_interpolation.h). The estimator nodelet and the batch
// evaluator both turn commands into motion here.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "prismbot/common/motor_pwm.h"
#include "prismbot/planner/motion_model.h"

namespace prismbot {
namespace estimation {

struct CommandMotion {
  Eigen::Vector3d twist = Eigen::Vector3d::Zero();           // m/s, m/s, rad/s (body frame)
  Eigen::Vector3d variance_per_s = Eigen::Vector3d::Zero();  // m^2/s, m^2/s, rad^2/s
  bool known = true;  // false: the model has no step for this pair (motion unknown)
};

class ModelMotion {
 public:
  // Throws std::invalid_argument saying why the model cannot serve a robot of
  // `motors` motors (another motor count, a table with a missing cell).
  ModelMotion(std::shared_ptr<const planner::MotionModel> model, int motors);

  // Throws std::invalid_argument for a command of another motor count. A pair
  // the model has no step for is no motion with a spread that grows fast
  // (known = false), so a bound on the estimate's doubt soon stops the robot.
  CommandMotion forCommand(const MotorPwm& pwm) const;
  int motors() const { return motors_; }

 private:
  planner::StepGaussian stepFor(const MotorPwm& pwm) const;

  std::shared_ptr<const planner::MotionModel> model_;
  int motors_;
  std::vector<double> levels_;  // empty: the model answers any pair
  std::vector<Eigen::Vector3d> grid_mean_, grid_sd_;
};

}  // namespace estimation
}  // namespace prismbot
