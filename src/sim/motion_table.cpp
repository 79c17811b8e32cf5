#include "prismbot/sim/motion_table.h"

#include <stdexcept>
#include <string>

#include "prismbot/common/level_interpolation.h"
#include "prismbot/common/motor_pwm.h"

namespace prismbot {
namespace sim {

MotionTable::MotionTable(std::vector<double> levels, std::vector<Eigen::Vector3d> mean,
                         std::vector<Eigen::Vector3d> std, double step_dt, int motors)
    : levels_(std::move(levels)),
      mean_(std::move(mean)),
      std_(std::move(std)),
      step_dt_(step_dt),
      motors_(motors) {
  const std::size_t n = levels_.size();
  if (n < 2) throw std::invalid_argument("motion table needs at least two PWM levels");
  for (std::size_t i = 1; i < n; ++i) {
    if (!(levels_[i] > levels_[i - 1])) {
      throw std::invalid_argument("motion table PWM levels must be strictly ascending");
    }
  }
  MotorPwm::checkCount(motors_);
  std::size_t cells = 1;
  for (int m = 0; m < motors_; ++m) cells *= n;
  if (mean_.size() != cells || std_.size() != cells) {
    throw std::invalid_argument("motion table needs one cell per command of the grid (" +
                                std::to_string(cells) + ")");
  }
  if (!(step_dt_ > 0.0)) throw std::invalid_argument("motion table step dt must be positive");
}

Eigen::Vector3d MotionTable::interpolate(const std::vector<Eigen::Vector3d>& grid,
                                         const double* pwm) const {
  return interpolateOnLevels(levels_, motors_, grid, pwm);
}

Eigen::Vector3d MotionTable::mean(const double* pwm) const { return interpolate(mean_, pwm); }
Eigen::Vector3d MotionTable::stddev(const double* pwm) const { return interpolate(std_, pwm); }

Eigen::Vector3d MotionTable::mean(double left, double right) const {
  if (motors_ != 2) throw std::invalid_argument("mean(left, right) of a table of more motors");
  const double pwm[2] = {left, right};
  return interpolate(mean_, pwm);
}

Eigen::Vector3d MotionTable::stddev(double left, double right) const {
  if (motors_ != 2) throw std::invalid_argument("stddev(left, right) of a table of more motors");
  const double pwm[2] = {left, right};
  return interpolate(std_, pwm);
}

}  // namespace sim
}  // namespace prismbot
