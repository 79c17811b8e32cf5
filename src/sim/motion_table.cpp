#include "prismbot/sim/motion_table.h"

#include <algorithm>
#include <stdexcept>

namespace prismbot {
namespace sim {

MotionTable::MotionTable(std::vector<double> levels, std::vector<Eigen::Vector3d> mean,
                         std::vector<Eigen::Vector3d> std, double step_dt)
    : levels_(std::move(levels)), mean_(std::move(mean)), std_(std::move(std)), step_dt_(step_dt) {
  const std::size_t n = levels_.size();
  if (n < 2) throw std::invalid_argument("motion table needs at least two PWM levels");
  for (std::size_t i = 1; i < n; ++i) {
    if (!(levels_[i] > levels_[i - 1])) {
      throw std::invalid_argument("motion table PWM levels must be strictly ascending");
    }
  }
  if (mean_.size() != n * n || std_.size() != n * n) {
    throw std::invalid_argument("motion table needs one cell per (left, right) pair");
  }
  if (!(step_dt_ > 0.0)) throw std::invalid_argument("motion table step dt must be positive");
}

Eigen::Vector3d MotionTable::interpolate(const std::vector<Eigen::Vector3d>& grid, double left,
                                         double right) const {
  const std::size_t n = levels_.size();
  auto locate = [&](double v, std::size_t& i, double& f) {
    v = std::clamp(v, levels_.front(), levels_.back());
    i = static_cast<std::size_t>(std::upper_bound(levels_.begin(), levels_.end(), v) -
                                 levels_.begin());
    i = std::clamp<std::size_t>(i, 1, n - 1) - 1;
    f = (v - levels_[i]) / (levels_[i + 1] - levels_[i]);
  };
  std::size_t i = 0, j = 0;
  double fl = 0.0, fr = 0.0;
  locate(left, i, fl);
  locate(right, j, fr);
  const Eigen::Vector3d& a = grid[i * n + j];
  const Eigen::Vector3d& b = grid[i * n + j + 1];
  const Eigen::Vector3d& c = grid[(i + 1) * n + j];
  const Eigen::Vector3d& d = grid[(i + 1) * n + j + 1];
  return (1 - fl) * ((1 - fr) * a + fr * b) + fl * ((1 - fr) * c + fr * d);
}

Eigen::Vector3d MotionTable::mean(double left, double right) const {
  return interpolate(mean_, left, right);
}

Eigen::Vector3d MotionTable::stddev(double left, double right) const {
  return interpolate(std_, left, right);
}

}  // namespace sim
}  // namespace prismbot
