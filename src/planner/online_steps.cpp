#include "prismbot/planner/online_steps.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace prismbot {
namespace planner {

void validate(const OnlineLearningParams& p) {
  auto check = [](bool ok, const char* name, const char* why) {
    if (!ok) throw std::invalid_argument(std::string("mdp/learn/") + name + ": " + why);
  };
  check(p.memory >= 1 && p.memory <= 1e6, "memory", "must be in [1, 1e6] steps");
  check(p.prior_weight > 0 && p.prior_weight <= 1e6, "prior_weight", "must be in (0, 1e6] steps");
  check(p.gate > 0 && std::isfinite(p.gate), "gate", "must be a positive number of sigma");
  check(p.gate_floor_xy > 0 && p.gate_floor_yaw > 0, "gate_floor", "must be positive");
  check(p.max_shift_xy >= 0 && p.max_shift_yaw >= 0, "max_shift", "must be >= 0");
  check(p.rebuild_every >= 1, "rebuild_every", "must be at least 1 step");
  check(p.timing_tolerance > 0 && p.timing_tolerance < 1, "timing_tolerance", "must be in (0, 1)");
}

OnlineSteps::OnlineSteps(std::vector<StepGaussian> prior, const OnlineLearningParams& params)
    : prior_(std::move(prior)), moments_(prior_.size()), params_(params) {
  validate(params_);
}

StepGaussian OnlineSteps::current(int action) const {
  const StepGaussian& p = prior_.at(static_cast<std::size_t>(action));
  const Moments& m = moments_[static_cast<std::size_t>(action)];
  const double w0 = params_.prior_weight;
  const double w = w0 + m.weight;
  StepGaussian s;
  const Eigen::Vector3d prior_sq = p.stddev.cwiseProduct(p.stddev) + p.mean.cwiseProduct(p.mean);
  s.mean = (w0 * p.mean + m.sum) / w;
  const Eigen::Vector3d var = (w0 * prior_sq + m.sum_sq) / w - s.mean.cwiseProduct(s.mean);
  const Eigen::Vector3d limit(params_.max_shift_xy, params_.max_shift_xy, params_.max_shift_yaw);
  for (int i = 0; i < 3; ++i) {
    s.mean[i] = std::clamp(s.mean[i], p.mean[i] - limit[i], p.mean[i] + limit[i]);
    // The spread may grow to three times the prior's, never shrink below half.
    s.stddev[i] = std::clamp(std::sqrt(std::max(var[i], 0.0)), 0.5 * p.stddev[i],
                             3.0 * p.stddev[i] + (i < 2 ? 1e-4 : 1e-3));
  }
  return s;
}

bool OnlineSteps::observe(int action, const Eigen::Vector3d& delta) {
  if (action < 0 || action >= static_cast<int>(prior_.size()) || !delta.allFinite()) {
    ++rejected_;
    return false;
  }
  const StepGaussian now = current(action);
  const Eigen::Vector3d floor(params_.gate_floor_xy, params_.gate_floor_xy, params_.gate_floor_yaw);
  for (int i = 0; i < 3; ++i) {
    if (std::abs(delta[i] - now.mean[i]) > params_.gate * std::max(now.stddev[i], floor[i])) {
      ++rejected_;
      return false;
    }
  }
  Moments& m = moments_[static_cast<std::size_t>(action)];
  const double keep = 1.0 - 1.0 / params_.memory;
  m.weight = keep * m.weight + 1.0;
  m.sum = keep * m.sum + delta;
  m.sum_sq = keep * m.sum_sq + delta.cwiseProduct(delta);
  ++accepted_;
  return true;
}

std::vector<StepGaussian> OnlineSteps::all() const {
  std::vector<StepGaussian> out;
  for (std::size_t a = 0; a < prior_.size(); ++a) out.push_back(current(static_cast<int>(a)));
  return out;
}

}  // namespace planner
}  // namespace prismbot
