#include "prismbot/planner/action_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace prismbot {
namespace planner {

std::vector<std::size_t> coveringActions(const std::vector<StepGaussian>& steps,
                                         std::size_t count) {
  const std::size_t n = steps.size();
  std::vector<std::size_t> picked;
  if (count == 0 || count >= n) {
    for (std::size_t i = 0; i < n; ++i) picked.push_back(i);
    return picked;
  }
  // Each axis in units of its spread over the actions' means (1 when they agree).
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), scale = Eigen::Vector3d::Zero();
  for (const StepGaussian& s : steps) mean += s.mean;
  mean /= static_cast<double>(n);
  for (const StepGaussian& s : steps) scale += (s.mean - mean).cwiseAbs2();
  scale = (scale / static_cast<double>(n)).cwiseSqrt();
  for (int a = 0; a < 3; ++a) {
    if (!(scale[a] > 0)) scale[a] = 1.0;
  }
  std::vector<Eigen::Vector3d> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = steps[i].mean.cwiseQuotient(scale);
  std::size_t first = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (steps[i].mean.head<2>().norm() > steps[first].mean.head<2>().norm()) first = i;
  }
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  std::size_t next = first;
  while (picked.size() < count) {
    picked.push_back(next);
    const std::size_t last = next;
    double farthest = -1.0;
    for (std::size_t i = 0; i < n; ++i) {
      nearest[i] = std::min(nearest[i], (x[i] - x[last]).squaredNorm());
      if (nearest[i] > farthest) farthest = nearest[i], next = i;
    }
  }
  return picked;
}

}  // namespace planner
}  // namespace prismbot
