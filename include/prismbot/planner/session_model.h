// The session model: what changed between the collection the learned model was
// fitted to and the robot as it is today, as four numbers shared by every
// action. The model predicts a step p = (px, py, pyaw) in the robot's frame at
// the step's start; today's robot makes
//   translation = s R(theta) (px, py)      (a = s cos theta, b = s sin theta)
//   turn        = c pyaw + k |(px, py)|
// theta: the rigid body's heading offset seen in the tracked frame (a body
// redefined, a marker re-glued) and the walking direction's drift; s: a speed
// scale (grip, battery); c: a scale of the turns; k: a turn bias in rad per
// metre of travel (an uneven floor, a worn leg). The four enter linearly, so
// every step the robot makes, whatever its action, is one observation of a
// Kalman filter over x = (a, b, c, k), its posterior kept as a mean and a
// covariance; a random walk lets them drift (the battery drains). Applied to
// the planner's steps, the posterior's own width widens the steps' spreads, so
// a planner early in a run does not commit to a direction it has not seen.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "prismbot/common/pose2d.h"
#include "prismbot/planner/motion_model.h"

namespace prismbot {
namespace planner {

struct SessionModelParams {
  bool enabled = false;
  // Prior: the collection's robot (theta 0, every scale 1, no bias), this wide.
  double prior_rotation_sd = 0.5;   // rad
  double prior_scale_sd = 0.2;      // of s and of c, relative
  double prior_curvature_sd = 0.5;  // rad/m
  // Random walk per model step: how fast today's robot may change within a run.
  double drift_rotation = 0.002;   // rad
  double drift_scale = 0.002;      // relative
  double drift_curvature = 0.005;  // rad/m
  // An observation's noise: the model's spreads times `noise_inflation` (the
  // steps' disturbance is correlated, so consecutive steps are not independent
  // draws), and no less than the floors.
  double noise_inflation = 1.5;
  double noise_floor_xy = 0.0005;  // m per step
  double noise_floor_yaw = 0.01;   // rad per step
  // An observation whose innovation lies farther than this many sigma (its
  // Mahalanobis distance over the three axes) is rejected and counted.
  double gate = 6.0;
  // Plan on the steps widened by the posterior's width (false: on its mean only).
  bool plan_with_uncertainty = true;
  // s: the motion over at least this long makes one observation (it must span
  // a model step or more: the model predicts whole steps).
  double window = 0.5;
  // The planner's stencils are rebuilt when a step's mean or spread has moved
  // by more than this fraction of a grid cell (translation) or heading bin
  // (turn) since they were built: a rebuild costs about a solve.
  double rebuild_tolerance = 0.1;
};
// Throws std::invalid_argument naming the parameter (mdp/session_<name>).
void validate(const SessionModelParams& p);

class SessionModel {
 public:
  explicit SessionModel(const SessionModelParams& params);

  // One observation over `steps` model steps (1 for a held action): the
  // model's predicted displacement in the frame at its start, its variance
  // per axis and the distance travelled on the way (m; NaN: the
  // displacement's length), and the displacement observed. Returns false when
  // gated out.
  bool observe(const Eigen::Vector3d& predicted, const Eigen::Vector3d& predicted_variance,
               const Eigen::Vector3d& observed, double steps = 1.0, double travel = NAN);
  // The model's step as today's robot makes it: mean mapped through the
  // posterior mean; spreads rotated and scaled, and widened by the posterior's
  // covariance unless plan_with_uncertainty is off.
  StepGaussian apply(const StepGaussian& nominal) const;
  // A step of today's robot back in the model's terms (apply's mean inverted).
  Eigen::Vector3d toModel(const Eigen::Vector3d& observed) const;

  double rotation() const;  // theta, rad
  double rotationSd() const;
  double scale() const;  // s
  double scaleSd() const;
  double turnScale() const { return x_[2]; }  // c
  double curvature() const { return x_[3]; }  // k, rad/m
  double curvatureSd() const;
  const Eigen::Vector4d& mean() const { return x_; }
  const Eigen::Matrix4d& covariance() const { return p_; }
  unsigned long accepted() const { return accepted_; }
  unsigned long rejected() const { return rejected_; }
  const SessionModelParams& params() const { return params_; }

 private:
  SessionModelParams params_;
  Eigen::Vector4d x_;
  Eigen::Matrix4d p_;
  unsigned long accepted_ = 0, rejected_ = 0;
};

// Turns the poses a controller sees, and the action it held between them, into
// the session model's observations: the model's predicted displacement summed
// over a window of at least params.window seconds (each pose interval's share
// of its held action's step, turned by the heading the robot had then) against
// the displacement observed over the same window. With one command per model
// step each window is one held step; with a new command at every pose, the
// sum of the poses' shares.
class SessionWindow {
 public:
  // At each pose: `held` is the model's step (in its own terms) of the action
  // held since the previous pose, or null when none was (a stop). Returns true
  // when a window closed and the model took (or gated) its observation.
  bool onPose(double t, const Pose2D& pose, const StepGaussian* held, double step,
              SessionModel& model);
  void restart() { open_ = false; }

 private:
  bool open_ = false;
  double t0_ = 0, t_last_ = 0;
  Pose2D start_, last_;
  Eigen::Vector3d predicted_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d variance_ = Eigen::Vector3d::Zero();
  double travel_ = 0;  // m, predicted
  void openAt(double t, const Pose2D& pose);
};

}  // namespace planner
}  // namespace prismbot
