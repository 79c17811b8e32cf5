#include "prismbot/planner/between_levels.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "prismbot/common/level_interpolation.h"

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
  std::vector<Eigen::Vector3d> mean, stddev;
  for (const MotorPwm& c : levelGrid(levels, motors)) {
    const StepGaussian s = model.predict(c);
    mean.push_back(s.mean), stddev.push_back(s.stddev);
  }
  PlannedActions out;
  out.commands = levelGrid(all, motors);
  for (const MotorPwm& c : out.commands) {
    double pwm[kMaxMotors];
    for (int m = 0; m < motors; ++m) pwm[m] = c[m];
    StepGaussian s;
    s.mean = interpolateOnLevels(levels, motors, mean, pwm);
    s.stddev = interpolateOnLevels(levels, motors, stddev, pwm);
    out.steps.push_back(s);
  }
  return out;
}

}  // namespace planner
}  // namespace prismbot
