#include "prismbot/estimation/model_motion.h"

#include <set>
#include <stdexcept>
#include <string>

#include "prismbot/common/level_interpolation.h"
#include "prismbot/common/twist.h"
#include "prismbot/planner/between_levels.h"

namespace prismbot {
namespace estimation {
namespace {

// Without the model's answer for a command the robot's motion is unknown: no
// motion, and this spread (m^2/s, m^2/s, rad^2/s), 10 mm and 0.1 rad in a second.
const Eigen::Vector3d kUnknownMotionVariance(1e-4, 1e-4, 1e-2);

}  // namespace

ModelMotion::ModelMotion(std::shared_ptr<const planner::MotionModel> model, int motors)
    : model_(std::move(model)), motors_(motors) {
  if (!model_) throw std::invalid_argument("no model");
  const std::string why = planner::motorCountMismatch(*model_, motors_);
  if (!why.empty()) throw std::invalid_argument(why);
  if (model_->answersAnyPair()) return;
  levels_ = model_->trainedLevels();
  if (levels_.empty()) {
    std::set<double> seen;
    for (const MotorPwm& m : model_->measuredPairs()) seen.insert(m[0]);
    levels_.assign(seen.begin(), seen.end());
  }
  // The table's steps at its own grid (betweenLevels names a missing cell).
  try {
    for (const planner::StepGaussian& g :
         planner::betweenLevels(*model_, levels_, {}, motors_).steps) {
      grid_mean_.push_back(g.mean);
      grid_sd_.push_back(g.stddev);
    }
  } catch (const std::out_of_range& e) {
    throw std::invalid_argument(e.what());
  }
}

planner::StepGaussian ModelMotion::stepFor(const MotorPwm& pwm) const {
  if (levels_.empty()) return model_->predict(pwm);
  std::vector<double> v(static_cast<std::size_t>(motors_));
  for (int i = 0; i < motors_; ++i) v[static_cast<std::size_t>(i)] = pwm[i];
  planner::StepGaussian g;
  g.mean = interpolateOnLevels(levels_, motors_, grid_mean_, v.data());
  g.stddev = interpolateOnLevels(levels_, motors_, grid_sd_, v.data());
  return g;
}

CommandMotion ModelMotion::forCommand(const MotorPwm& pwm) const {
  if (pwm.motors() != motors_) {
    throw std::invalid_argument("a command for " + std::to_string(pwm.motors()) +
                                " motors; the model is a " + std::to_string(motors_) +
                                "-motor robot's");
  }
  CommandMotion m;
  try {
    const planner::StepGaussian step = stepFor(pwm);
    m.twist = twistForStep(step.mean, model_->dt());
    m.variance_per_s = step.stddev.cwiseProduct(step.stddev) / model_->dt();
  } catch (const std::out_of_range&) {
    m.known = false;
    m.variance_per_s = kUnknownMotionVariance;
  }
  return m;
}

}  // namespace estimation
}  // namespace prismbot
