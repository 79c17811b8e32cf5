// The robot's pose now, from what is known about it (no ROS): motion-capture
// poses at their exposure stamps (late by Motive's solve and the hop), the
// gyro's yaw rate, and the learned model's step for the command being sent
// (as a body twist with its spread). An extended Kalman filter on (x, y, yaw)
// in the world frame (REP 103: m, rad), with a pose that arrives late fused
// at its own time and the rest replayed after it, so the estimate now is
// latency-compensated, and predicted on through occlusions with its
// covariance growing.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "prismbot/common/pose2d.h"

namespace prismbot {
namespace estimation {

struct EstimatorConfig {
  double pose_sd = 0.00005;          // m, a motion-capture position's noise
  double yaw_sd = 0.002;             // rad, its yaw's
  double yaw_rate_sd = 0.02;         // rad/s, the gyro's noise on a yaw rate
  double yaw_rate_timeout = 0.05;    // s: an older yaw rate is not used (the model's turn is)
  double motion_spread_scale = 1.0;  // the model's step spread is scaled by this
  double history = 0.5;  // s: poses this late are fused in their place; older ones dropped
  double gate = 16.27;   // chi-square (3 dof, 0.999) of a pose's innovation; beyond: dropped
  int reset_after = 5;   // poses dropped by the gate in a row, after which it restarts at a pose
};
// Throws std::invalid_argument naming the field.
void validate(const EstimatorConfig& c);

struct PoseEstimate {
  bool valid = false;  // false before the first pose
  double t = 0;        // s
  Pose2D pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // (x, y, yaw)
  // The position's largest standard deviation (m): what an occlusion bound checks.
  double positionSd() const;
};

class PoseEstimator {
 public:
  explicit PoseEstimator(EstimatorConfig config = {});

  // From t on the robot moves by this body twist (vx, vy m/s, wz rad/s: the
  // model's step for the command over its dt), spreading by `variance_per_s`
  // (the step's variance over its dt, per axis).
  void setMotion(double t, const Eigen::Vector3d& twist, const Eigen::Vector3d& variance_per_s);
  // The gyro's yaw rate (rad/s) at t: the turn from t until the next one.
  void addYawRate(double t, double yaw_rate);
  // A motion-capture pose exposed at t. False when it is dropped: older than
  // `history` before the newest input, or beyond the gate.
  bool addPose(double t, const Pose2D& pose);
  // The estimate at t (at least the oldest input kept).
  PoseEstimate at(double t) const;

  unsigned long posesFused() const { return fused_; }
  unsigned long posesTooLate() const { return too_late_; }
  unsigned long posesGated() const { return gated_; }
  unsigned long resets() const { return resets_; }

 private:
  enum class Kind { Motion, YawRate, Pose };
  struct Event {
    double t;
    Kind kind;
    Eigen::Vector3d a, b;  // motion: twist, variance; yaw rate: (rate, 0, 0); pose: (x, y, yaw)
  };
  struct State {
    double t = 0;
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
    Eigen::Vector3d twist = Eigen::Vector3d::Zero(), variance = Eigen::Vector3d::Zero();
    double yaw_rate = 0, yaw_rate_t = -1e300;
  };
  void propagate(State& s, double t) const;
  void apply(State& s, const Event& e) const;
  void update(State& s, const Eigen::Vector3d& z) const;
  Eigen::Matrix3d poseCovariance() const;  // a motion-capture pose's noise
  State replay(double t) const;            // from the anchor through every event up to t
  void insert(const Event& e);
  void fold();  // events older than the newest minus history go into the anchor
  void restart(double t, const Pose2D& pose);

  EstimatorConfig config_;
  bool started_ = false;
  State anchor_;
  std::vector<Event> events_;  // after the anchor, in time order
  double newest_ = -1e300;
  int gated_in_row_ = 0;
  unsigned long fused_ = 0, too_late_ = 0, gated_ = 0, resets_ = 0;
};

}  // namespace estimation
}  // namespace prismbot
