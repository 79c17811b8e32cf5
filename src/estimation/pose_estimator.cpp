#include "prismbot/estimation/pose_estimator.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "prismbot/common/checks.h"
#include "prismbot/common/twist.h"

namespace prismbot {
namespace estimation {

void validate(const EstimatorConfig& c) {
  requirePositive(c.pose_sd, "pose_sd");
  requirePositive(c.yaw_sd, "yaw_sd");
  requirePositive(c.yaw_rate_sd, "yaw_rate_sd");
  requirePositive(c.yaw_rate_timeout, "yaw_rate_timeout");
  requirePositive(c.motion_spread_scale, "motion_spread_scale");
  requirePositive(c.history, "history");
  requirePositive(c.gate, "gate");
  if (c.reset_after < 1) throw std::invalid_argument("reset_after must be at least 1");
}

double PoseEstimate::positionSd() const {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(covariance.topLeftCorner<2, 2>());
  return std::sqrt(std::max(eig.eigenvalues().maxCoeff(), 0.0));
}

PoseEstimator::PoseEstimator(EstimatorConfig config) : config_(config) { validate(config_); }

Eigen::Matrix3d PoseEstimator::poseCovariance() const {
  const double p = config_.pose_sd * config_.pose_sd;
  return Eigen::Vector3d(p, p, config_.yaw_sd * config_.yaw_sd).asDiagonal();
}

void PoseEstimator::propagate(State& s, double t) const {
  const double h = t - s.t;
  if (h <= 0) return;
  Eigen::Vector3d twist = s.twist;
  Eigen::Vector3d var = s.variance * (h * config_.motion_spread_scale);
  if (s.t - s.yaw_rate_t <= config_.yaw_rate_timeout) {
    // The gyro's turn replaces the model's mean turn (it saw the last
    // period's); the model's spread about it stays (the next period's turn
    // is not seen yet), with the gyro's noise held over the interval.
    twist.z() = s.yaw_rate;
    var.z() += std::pow(config_.yaw_rate_sd * h, 2);
  }
  const Eigen::Vector3d d = stepForTwist(twist, h);
  const double c = std::cos(s.x.z()), sn = std::sin(s.x.z());
  const double wx = c * d.x() - sn * d.y(), wy = sn * d.x() + c * d.y();
  s.x.x() += wx;
  s.x.y() += wy;
  s.x.z() = wrapAngle(s.x.z() + d.z());
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 2) = -wy;
  F(1, 2) = wx;
  Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
  G(0, 0) = c;
  G(0, 1) = -sn;
  G(1, 0) = sn;
  G(1, 1) = c;
  s.P = F * s.P * F.transpose() + G * var.asDiagonal() * G.transpose();
  s.t = t;
}

void PoseEstimator::update(State& s, const Eigen::Vector3d& z) const {
  Eigen::Vector3d y = z - s.x;
  y.z() = wrapAngle(y.z());
  const Eigen::Matrix3d R = poseCovariance();
  const Eigen::Matrix3d S = s.P + R;
  const Eigen::Matrix3d K = s.P * S.inverse();
  s.x += K * y;
  s.x.z() = wrapAngle(s.x.z());
  const Eigen::Matrix3d I_K = Eigen::Matrix3d::Identity() - K;
  s.P = I_K * s.P * I_K.transpose() + K * R * K.transpose();  // Joseph form: stays symmetric
}

void PoseEstimator::apply(State& s, const Event& e) const {
  propagate(s, e.t);
  switch (e.kind) {
    case Kind::Motion:
      s.twist = e.a;
      s.variance = e.b;
      break;
    case Kind::YawRate:
      s.yaw_rate = e.a.x();
      s.yaw_rate_t = e.t;
      break;
    case Kind::Pose:
      update(s, e.a);
      break;
  }
}

PoseEstimator::State PoseEstimator::replay(double t) const {
  State s = anchor_;
  for (const Event& e : events_) {
    if (e.t > t) break;
    apply(s, e);
  }
  propagate(s, t);
  return s;
}

void PoseEstimator::insert(const Event& e) {
  const auto at = std::upper_bound(events_.begin(), events_.end(), e.t,
                                   [](double t, const Event& x) { return t < x.t; });
  events_.insert(at, e);
  newest_ = std::max(newest_, e.t);
  fold();
}

void PoseEstimator::fold() {
  const double cutoff = newest_ - config_.history;
  auto end = events_.begin();
  while (end != events_.end() && end->t < cutoff) apply(anchor_, *end++);
  events_.erase(events_.begin(), end);
}

void PoseEstimator::restart(double t, const Pose2D& pose) {
  // What moves the robot is kept (the latest motion and yaw rate, and those
  // after t); every pose before is forgotten.
  State latest = started_ ? replay(std::max(newest_, t)) : anchor_;
  std::vector<Event> keep;
  for (const Event& e : events_) {
    if (e.t > t && e.kind != Kind::Pose) keep.push_back(e);
  }
  State s;
  s.t = t;
  s.x = Eigen::Vector3d(pose.x, pose.y, wrapAngle(pose.yaw));
  s.P = poseCovariance();
  s.twist = latest.twist;
  s.variance = latest.variance;
  s.yaw_rate = latest.yaw_rate;
  s.yaw_rate_t = latest.yaw_rate_t;
  anchor_ = s;
  events_ = keep;
  newest_ = std::max(t, started_ ? newest_ : t);
  started_ = true;
  gated_in_row_ = 0;
}

void PoseEstimator::setMotion(double t, const Eigen::Vector3d& twist,
                              const Eigen::Vector3d& variance_per_s) {
  if (!started_) {
    anchor_.twist = twist;
    anchor_.variance = variance_per_s;
    return;
  }
  insert({std::max(t, anchor_.t), Kind::Motion, twist, variance_per_s});
}

void PoseEstimator::addYawRate(double t, double yaw_rate) {
  if (!started_) {
    anchor_.yaw_rate = yaw_rate;
    anchor_.yaw_rate_t = t;
    return;
  }
  insert({std::max(t, anchor_.t), Kind::YawRate, Eigen::Vector3d(yaw_rate, 0, 0),
          Eigen::Vector3d::Zero()});
}

bool PoseEstimator::addPose(double t, const Pose2D& pose) {
  if (!isFinite(pose) || !std::isfinite(t)) return false;
  if (!started_) {
    restart(t, pose);
    ++fused_;
    return true;
  }
  if (t < anchor_.t || t < newest_ - config_.history) {
    ++too_late_;
    return false;
  }
  const Eigen::Vector3d z(pose.x, pose.y, wrapAngle(pose.yaw));
  const State s = replay(t);
  Eigen::Vector3d y = z - s.x;
  y.z() = wrapAngle(y.z());
  const Eigen::Matrix3d S = s.P + poseCovariance();
  const double chi2 = y.dot(S.ldlt().solve(y));
  if (chi2 > config_.gate) {
    ++gated_;
    if (++gated_in_row_ < config_.reset_after) return false;
    // Poses that keep disagreeing are the robot moved (picked up, pushed):
    // start again at this one.
    restart(t, pose);
    ++resets_;
    ++fused_;
    return true;
  }
  gated_in_row_ = 0;
  insert({t, Kind::Pose, z, Eigen::Vector3d::Zero()});
  ++fused_;
  return true;
}

PoseEstimate PoseEstimator::at(double t) const {
  PoseEstimate out;
  if (!started_) return out;
  const State s = replay(std::max(t, anchor_.t));
  out.valid = true;
  out.t = s.t;
  out.pose = Pose2D{s.x.x(), s.x.y(), s.x.z()};
  out.covariance = s.P;
  return out;
}

}  // namespace estimation
}  // namespace prismbot
