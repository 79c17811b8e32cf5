// The measured motion of one control step as a continuous function of the
// command (one PWM per motor): multilinear interpolation between the cells of
// a Gaussian table over a grid of levels (thesis Table 5.1 for two motors:
// bilinear), in the robot frame at the step's start, SI units.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "prismbot/common/motor_pwm.h"

namespace prismbot {
namespace sim {

class MotionTable {
 public:
  // levels: ascending PWM levels shared by every motor (at least two).
  // mean/std: levels.size()^motors cells in levelGrid order (motor 0's level
  // the slowest to change; two motors: index left * n + right); each (dx m, dy m, dyaw rad).
  MotionTable(std::vector<double> levels, std::vector<Eigen::Vector3d> mean,
              std::vector<Eigen::Vector3d> std, double step_dt, int motors = 2);
  MotionTable() = default;

  // PWM outside the measured range is clamped to it: the table says nothing
  // beyond. pwm: motors() values.
  Eigen::Vector3d mean(const double* pwm) const;
  Eigen::Vector3d stddev(const double* pwm) const;
  // A two-motor table at (left, right).
  Eigen::Vector3d mean(double left, double right) const;
  Eigen::Vector3d stddev(double left, double right) const;

  double stepDt() const { return step_dt_; }
  int motors() const { return motors_; }
  const std::vector<double>& levels() const { return levels_; }
  // The grid's cells, in levelGrid order: their command and their Gaussian.
  std::size_t cells() const { return mean_.size(); }
  MotorPwm cellPwm(std::size_t cell) const { return gridCommand(levels_, motors_, cell); }
  const Eigen::Vector3d& cellMean(std::size_t cell) const { return mean_.at(cell); }
  const Eigen::Vector3d& cellStd(std::size_t cell) const { return std_.at(cell); }

 private:
  Eigen::Vector3d interpolate(const std::vector<Eigen::Vector3d>& grid, const double* pwm) const;
  std::vector<double> levels_;
  std::vector<Eigen::Vector3d> mean_;
  std::vector<Eigen::Vector3d> std_;
  double step_dt_ = 0.5;
  int motors_ = 2;
};

}  // namespace sim
}  // namespace prismbot
