#include "prismbot/planner/session_model.h"

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>
#include <string>

#include "prismbot/common/twist.h"

namespace prismbot {
namespace planner {

void validate(const SessionModelParams& p) {
  auto check = [](bool ok, const char* name, const char* why) {
    if (!ok) throw std::invalid_argument(std::string("mdp/session_") + name + ": " + why);
  };
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  auto nonnegative = [](double v) { return std::isfinite(v) && v >= 0; };
  check(positive(p.prior_rotation_sd) && p.prior_rotation_sd <= M_PI, "prior_rotation_sd",
        "must be in (0, pi] rad");
  check(positive(p.prior_scale_sd) && p.prior_scale_sd <= 1, "prior_scale_sd", "must be in (0, 1]");
  check(positive(p.prior_curvature_sd) && p.prior_curvature_sd <= 100, "prior_curvature_sd",
        "must be in (0, 100] rad/m");
  check(nonnegative(p.drift_rotation), "drift_rotation", "must be >= 0 rad per step");
  check(nonnegative(p.drift_scale), "drift_scale", "must be >= 0 per step");
  check(nonnegative(p.drift_curvature), "drift_curvature", "must be >= 0 rad/m per step");
  check(p.noise_inflation >= 1 && p.noise_inflation <= 100, "noise_inflation",
        "must be in [1, 100]");
  check(positive(p.noise_floor_xy) && p.noise_floor_xy < 1, "noise_floor_xy",
        "must be in (0, 1) m");
  check(positive(p.noise_floor_yaw) && p.noise_floor_yaw < 1, "noise_floor_yaw",
        "must be in (0, 1) rad");
  check(positive(p.gate), "gate", "must be a positive number of sigma");
  check(p.window > 0 && p.window <= 60, "window", "must be in (0, 60] s");
  check(nonnegative(p.rebuild_tolerance) && p.rebuild_tolerance <= 10, "rebuild_tolerance",
        "must be in [0, 10] cells");
}

namespace {

// How today's step (x, y, yaw) depends on the state (a, b, c, k) for the
// model's step (px, py, pz) over `d` m of travel: the observation's matrix,
// exact, since the step is linear in the state.
Eigen::Matrix<double, 3, 4> jacobian(double px, double py, double pz, double d) {
  Eigen::Matrix<double, 3, 4> h;
  h << px, -py, 0, 0, py, px, 0, 0, 0, 0, pz, d;
  return h;
}

}  // namespace

SessionModel::SessionModel(const SessionModelParams& params) : params_(params) {
  validate(params_);
  x_ << 1.0, 0.0, 1.0, 0.0;
  // At theta 0 and s 1, a moves with the scale and b with the rotation.
  const double ss = params_.prior_scale_sd, sr = params_.prior_rotation_sd;
  p_ = Eigen::Vector4d(ss * ss, sr * sr, ss * ss,
                       params_.prior_curvature_sd * params_.prior_curvature_sd)
           .asDiagonal();
}

bool SessionModel::observe(const Eigen::Vector3d& predicted,
                           const Eigen::Vector3d& predicted_variance,
                           const Eigen::Vector3d& observed, double steps, double travel) {
  steps = std::max(steps, 0.0);
  // The random walk since the last observation.
  const double q_ab = 0.5 * (params_.drift_rotation * params_.drift_rotation +
                             params_.drift_scale * params_.drift_scale);
  p_.diagonal() += steps * Eigen::Vector4d(q_ab, q_ab, params_.drift_scale * params_.drift_scale,
                                           params_.drift_curvature * params_.drift_curvature);
  const double px = predicted.x(), py = predicted.y(), pz = predicted.z();
  const double d = std::isfinite(travel) ? travel : std::hypot(px, py);
  const Eigen::Matrix<double, 3, 4> h = jacobian(px, py, pz, d);
  const double fxy = params_.noise_floor_xy * params_.noise_floor_xy * steps;
  const double fyaw = params_.noise_floor_yaw * params_.noise_floor_yaw * steps;
  const double k2 = params_.noise_inflation * params_.noise_inflation;
  const Eigen::Vector3d r(std::max(k2 * predicted_variance.x(), fxy),
                          std::max(k2 * predicted_variance.y(), fxy),
                          std::max(k2 * predicted_variance.z(), fyaw));
  Eigen::Vector3d innovation = observed - h * x_;
  innovation.z() = wrapAngle(innovation.z());
  const Eigen::Matrix3d s = h * p_ * h.transpose() + Eigen::Matrix3d(r.asDiagonal());
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(s);
  if (ldlt.info() != Eigen::Success || !innovation.allFinite()) {
    ++rejected_;
    return false;
  }
  if (innovation.dot(ldlt.solve(innovation)) > params_.gate * params_.gate) {
    ++rejected_;
    return false;
  }
  const Eigen::Matrix<double, 4, 3> gain = (ldlt.solve(h * p_)).transpose();  // P H' S^-1
  x_ += gain * innovation;
  // Joseph form: stays symmetric and positive however the gain rounds.
  const Eigen::Matrix4d i_kh = Eigen::Matrix4d::Identity() - gain * h;
  p_ = i_kh * p_ * i_kh.transpose() + gain * Eigen::Matrix3d(r.asDiagonal()) * gain.transpose();
  ++accepted_;
  return true;
}

StepGaussian SessionModel::apply(const StepGaussian& nominal) const {
  const double a = x_[0], b = x_[1], c = x_[2], k = x_[3];
  const double px = nominal.mean.x(), py = nominal.mean.y(), pz = nominal.mean.z();
  const double d = std::hypot(px, py);
  StepGaussian out;
  out.mean = Eigen::Vector3d(a * px - b * py, b * px + a * py, c * pz + k * d);
  // The model's own spread, turned and scaled with the step.
  const double s2 = a * a + b * b, theta = std::atan2(b, a);
  const double co = std::cos(theta), si = std::sin(theta);
  const double vx = nominal.stddev.x() * nominal.stddev.x();
  const double vy = nominal.stddev.y() * nominal.stddev.y();
  Eigen::Vector3d var(s2 * (co * co * vx + si * si * vy), s2 * (si * si * vx + co * co * vy),
                      c * c * nominal.stddev.z() * nominal.stddev.z());
  if (params_.plan_with_uncertainty) {
    const Eigen::Matrix<double, 3, 4> j = jacobian(px, py, pz, d);
    var += (j * p_ * j.transpose()).diagonal();
  }
  out.stddev = var.cwiseSqrt();
  return out;
}

Eigen::Vector3d SessionModel::toModel(const Eigen::Vector3d& observed) const {
  const double a = x_[0], b = x_[1], c = x_[2], k = x_[3];
  const double s2 = std::max(a * a + b * b, 1e-6);
  const double px = (a * observed.x() + b * observed.y()) / s2;
  const double py = (-b * observed.x() + a * observed.y()) / s2;
  const double turn = std::abs(c) > 0.05 ? c : (c < 0 ? -0.05 : 0.05);
  return Eigen::Vector3d(px, py, (observed.z() - k * std::hypot(px, py)) / turn);
}

double SessionModel::rotation() const { return std::atan2(x_[1], x_[0]); }

double SessionModel::rotationSd() const {
  const double s2 = std::max(x_.head<2>().squaredNorm(), 1e-12);
  const Eigen::Vector2d g(-x_[1] / s2, x_[0] / s2);
  return std::sqrt(g.dot(p_.topLeftCorner<2, 2>() * g));
}

double SessionModel::scale() const { return x_.head<2>().norm(); }

double SessionModel::scaleSd() const {
  const double s = std::max(scale(), 1e-9);
  const Eigen::Vector2d g(x_[0] / s, x_[1] / s);
  return std::sqrt(g.dot(p_.topLeftCorner<2, 2>() * g));
}

double SessionModel::curvatureSd() const { return std::sqrt(p_(3, 3)); }

void SessionWindow::openAt(double t, const Pose2D& pose) {
  open_ = true;
  t0_ = t_last_ = t;
  start_ = last_ = pose;
  predicted_.setZero();
  variance_.setZero();
  travel_ = 0;
}

bool SessionWindow::onPose(double t, const Pose2D& pose, const StepGaussian* held, double step,
                           SessionModel& model) {
  const double dt = t - t_last_;
  // A gap (a stop, an occlusion, a restart) or nothing held: begin again here.
  if (!open_ || !held || !(dt > 0) || dt > 2.0 * step || !isFinite(pose)) {
    openAt(t, pose);
    return false;
  }
  // This interval's share of the held step: its twist held for dt (the
  // robot's frame at the interval's start), turned by the heading the robot
  // had then relative to the window's start (the rigid body's offset cancels).
  const double share = dt / step;
  const double turn = wrapAngle(last_.yaw - start_.yaw);
  const double co = std::cos(turn), si = std::sin(turn);
  const Eigen::Vector3d m = stepForTwist(twistForStep(held->mean, step), dt);
  predicted_ += Eigen::Vector3d(co * m.x() - si * m.y(), si * m.x() + co * m.y(), m.z());
  const Eigen::Vector3d v = held->stddev.cwiseProduct(held->stddev) * share;
  variance_ +=
      Eigen::Vector3d(co * co * v.x() + si * si * v.y(), si * si * v.x() + co * co * v.y(), v.z());
  travel_ += m.head<2>().norm();
  t_last_ = t;
  last_ = pose;
  // A window of (nearly) `window` seconds: a pose a little early still closes it.
  if (t - t0_ < model.params().window - 0.05 * step) return false;
  const Pose2D d = stepBetween(start_, pose);
  model.observe(predicted_, variance_, Eigen::Vector3d(d.x, d.y, d.yaw), (t - t0_) / step, travel_);
  openAt(t, pose);
  return true;
}

}  // namespace planner
}  // namespace prismbot
