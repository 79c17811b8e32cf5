#include "prismbot/sim/motion_table.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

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
  const std::size_t n = levels_.size();
  auto locate = [&](double v, std::size_t& i, double& f) {
    v = std::clamp(v, levels_.front(), levels_.back());
    i = static_cast<std::size_t>(std::upper_bound(levels_.begin(), levels_.end(), v) -
                                 levels_.begin());
    i = std::clamp<std::size_t>(i, 1, n - 1) - 1;
    f = (v - levels_[i]) / (levels_[i + 1] - levels_[i]);
  };
  if (motors_ == 2) {  // the thesis robot's bilinear form, term for term
    std::size_t i = 0, j = 0;
    double fl = 0.0, fr = 0.0;
    locate(pwm[0], i, fl);
    locate(pwm[1], j, fr);
    const Eigen::Vector3d& a = grid[i * n + j];
    const Eigen::Vector3d& b = grid[i * n + j + 1];
    const Eigen::Vector3d& c = grid[(i + 1) * n + j];
    const Eigen::Vector3d& d = grid[(i + 1) * n + j + 1];
    return (1 - fl) * ((1 - fr) * a + fr * b) + fl * ((1 - fr) * c + fr * d);
  }
  std::array<std::size_t, kMaxMotors> lower{};
  std::array<double, kMaxMotors> frac{};
  for (int m = 0; m < motors_; ++m) locate(pwm[m], lower[m], frac[m]);
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (unsigned corner = 0; corner < (1u << motors_); ++corner) {
    double w = 1.0;
    std::size_t index = 0;
    for (int m = 0; m < motors_; ++m) {
      const bool upper = (corner >> (motors_ - 1 - m)) & 1u;
      w *= upper ? frac[m] : 1.0 - frac[m];
      index = index * n + lower[m] + (upper ? 1 : 0);
    }
    if (w != 0.0) out += w * grid[index];
  }
  return out;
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
