#include "prismbot/common/level_interpolation.h"

#include <algorithm>
#include <array>

#include "prismbot/common/motor_pwm.h"

namespace prismbot {

Eigen::Vector3d interpolateOnLevels(const std::vector<double>& levels, int motors,
                                    const std::vector<Eigen::Vector3d>& grid, const double* pwm) {
  const std::size_t n = levels.size();
  auto locate = [&](double v, std::size_t& i, double& f) {
    v = std::clamp(v, levels.front(), levels.back());
    i = static_cast<std::size_t>(std::upper_bound(levels.begin(), levels.end(), v) -
                                 levels.begin());
    i = std::clamp<std::size_t>(i, 1, n - 1) - 1;
    f = (v - levels[i]) / (levels[i + 1] - levels[i]);
  };
  if (motors == 2) {  // the thesis robot's bilinear form, term for term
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
  for (int m = 0; m < motors; ++m) locate(pwm[m], lower[m], frac[m]);
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (unsigned corner = 0; corner < (1u << motors); ++corner) {
    double w = 1.0;
    std::size_t index = 0;
    for (int m = 0; m < motors; ++m) {
      const bool upper = (corner >> (motors - 1 - m)) & 1u;
      w *= upper ? frac[m] : 1.0 - frac[m];
      index = index * n + lower[m] + (upper ? 1 : 0);
    }
    if (w != 0.0) out += w * grid[index];
  }
  return out;
}

}  // namespace prismbot
