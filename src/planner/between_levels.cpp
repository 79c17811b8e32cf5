#include "prismbot/planner/between_levels.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace prismbot {
namespace planner {
namespace {

std::string pwmText(double level) { return std::to_string(static_cast<long>(level)); }

}  // namespace

PlannedActions betweenLevels(const MotionModel& model, const std::vector<double>& levels,
                             const std::vector<double>& between, int motors) {
  if (levels.size() < 2 || !std::is_sorted(levels.begin(), levels.end()) ||
      std::adjacent_find(levels.begin(), levels.end()) != levels.end()) {
    throw std::invalid_argument("the model's levels must be at least two, ascending");
  }
  std::vector<double> all = levels;
  for (double b : between) {
    if (!(b > levels.front() && b < levels.back())) {
      throw std::invalid_argument(pwmText(b) + " is not between the model's levels " +
                                  pwmText(levels.front()) + " and " + pwmText(levels.back()));
    }
    if (std::find(all.begin(), all.end(), b) != all.end()) {
      throw std::invalid_argument(pwmText(b) + " is one of the model's levels or given twice");
    }
    all.push_back(b);
  }
  std::sort(all.begin(), all.end());
  // The model's steps at its own grid, in levelGrid order (a throw names a missing cell).
  std::vector<StepGaussian> grid;
  for (const MotorPwm& c : levelGrid(levels, motors)) grid.push_back(model.predict(c));
  PlannedActions out;
  out.commands = levelGrid(all, motors);
  const std::size_t n = levels.size();
  for (const MotorPwm& c : out.commands) {
    // Per motor: the grid cell below and the fraction of the way to the next.
    std::vector<std::size_t> lo(static_cast<std::size_t>(motors));
    std::vector<double> t(static_cast<std::size_t>(motors));
    for (int m = 0; m < motors; ++m) {
      const double v = c[m];
      const std::size_t k = std::min<std::size_t>(
          static_cast<std::size_t>(std::upper_bound(levels.begin(), levels.end(), v) -
                                   levels.begin()) -
              1,
          n - 2);
      lo[static_cast<std::size_t>(m)] = k;
      t[static_cast<std::size_t>(m)] = (v - levels[k]) / (levels[k + 1] - levels[k]);
    }
    StepGaussian s;
    s.mean.setZero(), s.stddev.setZero();
    for (unsigned corner = 0; corner < (1u << motors); ++corner) {
      double w = 1;
      std::size_t index = 0;  // levelGrid order: motor 0 the slowest to change
      for (int m = 0; m < motors; ++m) {
        const bool up = (corner >> m) & 1u;
        const std::size_t mm = static_cast<std::size_t>(m);
        w *= up ? t[mm] : 1 - t[mm];
        index = index * n + lo[mm] + (up ? 1 : 0);
      }
      if (w == 0) continue;
      s.mean += w * grid[index].mean;
      s.stddev += w * grid[index].stddev;
    }
    out.steps.push_back(s);
  }
  return out;
}

}  // namespace planner
}  // namespace prismbot
