// Learning while it runs: the planner's step Gaussians refined from the steps
// the robot is seen to make, as exponentially forgetting per-action moments
// blended with the learned model's own Gaussian (its prior). Bounded three
// ways, so a bad stretch of data cannot wreck the model: an observation far
// from the current estimate is rejected (gate), the prior keeps a fixed
// weight, and the mean may move only so far from the prior's.
#pragma once

#include <vector>

#include "prismbot/planner/motion_model.h"

namespace prismbot {
namespace planner {

struct OnlineLearningParams {
  bool enabled = false;
  double memory = 40.0;           // steps: the forgetting time constant (effective samples)
  double prior_weight = 10.0;     // pseudo-steps of the model's own Gaussian
  double gate = 4.0;              // reject a step farther than this many sigma on any axis
  double gate_floor_xy = 0.003;   // m: the gate's sigma is at least this
  double gate_floor_yaw = 0.1;    // rad
  double max_shift_xy = 0.010;    // m: the mean stays this close to the prior's
  double max_shift_yaw = 0.30;    // rad
  int rebuild_every = 8;          // accepted steps between rebuilding the planner's stencils
  double timing_tolerance = 0.2;  // a step is one only if it took (1 +- this) x dt
};
void validate(const OnlineLearningParams& p);  // throws std::invalid_argument naming the field

class OnlineSteps {
 public:
  OnlineSteps(std::vector<StepGaussian> prior, const OnlineLearningParams& params);
  // One observed step of `action` (robot frame at its start: dx, dy m, dyaw rad).
  // Returns false when the gate rejects it.
  bool observe(int action, const Eigen::Vector3d& delta);
  StepGaussian current(int action) const;
  std::vector<StepGaussian> all() const;
  unsigned long accepted() const { return accepted_; }
  unsigned long rejected() const { return rejected_; }

 private:
  struct Moments {
    double weight = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  };
  std::vector<StepGaussian> prior_;
  std::vector<Moments> moments_;
  OnlineLearningParams params_;
  unsigned long accepted_ = 0, rejected_ = 0;
};

}  // namespace planner
}  // namespace prismbot
