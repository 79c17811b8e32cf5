// The pose estimator against a simulated robot whose motion is the filter's
// own model (a mean body twist and a random walk about it, integrated at
// 1 ms), a motion capture that sees it at 120 Hz and delivers each pose 12 ms
// late, and a gyro at 100 Hz. Expectations: the truth of that simulation, and
// the chi-square law (a consistent filter's normalised error has the
// state's dimension as its mean).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <deque>
#include <random>

#include "prismbot/common/twist.h"
#include "prismbot/estimation/pose_estimator.h"

namespace prismbot {
namespace estimation {
namespace {

constexpr double kSimDt = 0.001;  // s
constexpr double kMocapDt = 1 / 120.0;
constexpr double kLatency = 0.012;   // s from exposure to the estimator
constexpr double kJitter = 2e-5;     // m, the plants' motion-capture jitter
constexpr double kYawJitter = 1e-3;  // rad

struct Rig {
  explicit Rig(unsigned seed, Eigen::Vector3d mean = {0.024, 0.0, 0.3},
               Eigen::Vector3d var = {1e-6, 1e-6, 4e-4})
      : rng(seed), mean(mean), var(var), est(config()) {
    est.setMotion(0, mean, var);
  }
  static EstimatorConfig config() {
    EstimatorConfig c;
    c.pose_sd = kJitter;
    c.yaw_sd = kYawJitter;
    return c;
  }
  // Advances the truth by one simulation step; delivers due poses and gyro.
  void step(bool tracked, bool gyro, Eigen::Vector3d model_twist) {
    std::normal_distribution<double> n(0, 1);
    Eigen::Vector3d twist = mean;
    for (int i = 0; i < 3; ++i) twist[i] += std::sqrt(var[i] / kSimDt) * n(rng);
    const Eigen::Vector3d d = stepForTwist(twist, kSimDt);
    truth = afterStep(truth, d.x(), d.y(), d.z());
    t += kSimDt;
    if (model_twist != last_model) {
      est.setMotion(t, model_twist, var);
      last_model = model_twist;
    }
    if (t >= next_pose - 1e-12) {
      next_pose += kMocapDt;
      if (tracked) {
        in_flight.push_back({t + kLatency, t,
                             Pose2D{truth.x + kJitter * n(rng), truth.y + kJitter * n(rng),
                                    truth.yaw + kYawJitter * n(rng)}});
      }
    }
    while (!in_flight.empty() && in_flight.front().arrives <= t + 1e-12) {
      est.addPose(in_flight.front().exposed, in_flight.front().pose);
      last_seen = in_flight.front().pose;
      in_flight.pop_front();
    }
    turned += d.z();
    if (t >= next_gyro - 1e-12) {
      // A gyro's sample is its filter's mean over the period: the turn since
      // the last one over its time, with the sensor's noise.
      next_gyro += 0.01;
      if (gyro) est.addYawRate(t, turned / 0.01 + 0.02 * n(rng));
      turned = 0;
    }
  }
  void run(double seconds, bool tracked = true, bool gyro = true) {
    const int n = static_cast<int>(std::lround(seconds / kSimDt));
    for (int i = 0; i < n; ++i) step(tracked, gyro, mean);
  }
  Eigen::Vector3d error(const PoseEstimate& e) const {
    return {e.pose.x - truth.x, e.pose.y - truth.y, wrapAngle(e.pose.yaw - truth.yaw)};
  }

  struct InFlight {
    double arrives, exposed;
    Pose2D pose;
  };
  std::mt19937 rng;
  Eigen::Vector3d mean, var;
  PoseEstimator est;
  Pose2D truth, last_seen;
  double t = 0, next_pose = 0, next_gyro = 0.01, turned = 0;
  Eigen::Vector3d last_model{mean};
  std::deque<InFlight> in_flight;
};

TEST(PoseEstimator, NowIsLatencyCompensated) {
  Rig rig(1);
  rig.run(1.0);
  double est2 = 0, raw2 = 0;
  int n = 0;
  for (int k = 0; k < 200; ++k) {
    rig.run(0.01);
    const PoseEstimate e = rig.est.at(rig.t);
    ASSERT_TRUE(e.valid);
    est2 += rig.error(e).head<2>().squaredNorm();
    raw2 += std::pow(rig.last_seen.x - rig.truth.x, 2) + std::pow(rig.last_seen.y - rig.truth.y, 2);
    ++n;
  }
  // The last pose seen lags 12 ms or more at 24 mm/s (0.3 mm and up); the
  // estimate now has only the 12 ms of the robot's own random walk left
  // (0.15 mm): under half the lag's error.
  EXPECT_LT(std::sqrt(est2 / n), 0.5 * std::sqrt(raw2 / n))
      << std::sqrt(est2 / n) << " vs " << std::sqrt(raw2 / n);
}

TEST(PoseEstimator, ItsCovarianceIsItsError) {
  // Normalised estimation error squared over 40 robots and 10 times each,
  // half of them 0.5 s into an occlusion: its mean is 3 for a consistent
  // filter (the 99.9 % band of a mean of 400 such is about 2.5-3.6). Below
  // it is a filter that claims more doubt than it has (here the gyro's noise
  // is counted on top of the model's turn spread: 2.4), which an occlusion
  // bound may take; above it, one that claims less, which it must not.
  double nees = 0;
  int n = 0;
  for (unsigned seed = 0; seed < 40; ++seed) {
    Rig rig(100 + seed);
    rig.run(0.5);
    for (int k = 0; k < 10; ++k) {
      const bool occluded = k % 2 == 1;
      rig.run(occluded ? 0.5 : 0.2, !occluded);
      const PoseEstimate e = rig.est.at(rig.t);
      const Eigen::Vector3d err = rig.error(e);
      nees += err.dot(e.covariance.ldlt().solve(err));
      ++n;
    }
  }
  nees /= n;
  RecordProperty("mean_nees", std::to_string(nees));
  EXPECT_GT(nees, 2.0);
  EXPECT_LT(nees, 3.6);
}

TEST(PoseEstimator, AnOcclusionIsPredictedThroughWithAGrowingEllipse) {
  Rig rig(7);
  rig.run(1.0);
  const double sd0 = rig.est.at(rig.t).positionSd();
  double last_sd = sd0;
  for (int k = 0; k < 100; ++k) {  // 1 s without poses
    rig.run(0.01, false);
    const PoseEstimate e = rig.est.at(rig.t);
    EXPECT_GE(e.positionSd(), last_sd - 1e-12);
    last_sd = e.positionSd();
  }
  const PoseEstimate end = rig.est.at(rig.t);
  EXPECT_GT(end.positionSd(), 5 * sd0);
  EXPECT_LT(rig.error(end).head<2>().norm(), 4 * end.positionSd());
  rig.run(0.1);  // poses again: the ellipse shrinks back
  EXPECT_LT(rig.est.at(rig.t).positionSd(), 3 * sd0);
}

TEST(PoseEstimator, TheGyroCarriesTheTurnTheModelGetsWrong) {
  // The robot turns at 0.5 rad/s; the model's twist says it goes straight.
  for (const bool gyro : {true, false}) {
    SCOPED_TRACE(gyro ? "with the gyro" : "without");
    Rig rig(3, {0.02, 0.0, 0.5});
    rig.est.setMotion(0, {0.02, 0.0, 0.0}, rig.var);
    const Eigen::Vector3d wrong(0.02, 0.0, 0.0);
    rig.last_model = wrong;
    for (int i = 0; i < 1000; ++i) rig.step(true, gyro, wrong);
    for (int i = 0; i < 1000; ++i) rig.step(false, gyro, wrong);  // 1 s occluded
    const double yaw_error = std::abs(rig.error(rig.est.at(rig.t)).z());
    if (gyro) {
      EXPECT_LT(yaw_error, 0.05);
    } else {
      EXPECT_GT(yaw_error, 0.3);
    }
  }
}

TEST(PoseEstimator, LateOutlyingAndMovedPosesAreHandled) {
  Rig rig(5);
  rig.run(1.0);
  // Older than the history: dropped and counted.
  const unsigned long late = rig.est.posesTooLate();
  EXPECT_FALSE(rig.est.addPose(rig.t - 0.8, rig.truth));
  EXPECT_EQ(rig.est.posesTooLate(), late + 1);
  // One pose 5 cm off: the gate drops it.
  Pose2D off = rig.truth;
  off.x += 0.05;
  EXPECT_FALSE(rig.est.addPose(rig.t, off));
  EXPECT_EQ(rig.est.posesGated(), 1u);
  // The robot picked up and set down 10 cm away: five poses there restart it.
  rig.truth.x += 0.1;
  for (int i = 0; i < 10; ++i) rig.step(true, true, rig.mean);
  rig.run(0.2);
  EXPECT_EQ(rig.est.resets(), 1u);
  EXPECT_LT(rig.error(rig.est.at(rig.t)).head<2>().norm(), 1e-3);
  // Nothing before the first pose.
  PoseEstimator fresh;
  EXPECT_FALSE(fresh.at(0).valid);
  EXPECT_FALSE(fresh.addPose(0, Pose2D{std::nan(""), 0, 0}));
}

TEST(PoseEstimator, BadSettingsAreNamed) {
  EstimatorConfig c;
  c.pose_sd = 0;
  try {
    PoseEstimator e(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pose_sd"), std::string::npos);
  }
  c = EstimatorConfig{};
  c.reset_after = 0;
  EXPECT_THROW(PoseEstimator{c}, std::invalid_argument);
}

}  // namespace
}  // namespace estimation
}  // namespace prismbot
