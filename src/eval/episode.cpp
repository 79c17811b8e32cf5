#include "prismbot/eval/episode.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "prismbot/common/travel_direction.h"
#include "prismbot/control/controller_params.h"
#include "prismbot/control/mdp_strategy.h"
#include "prismbot/estimation/estimator_params.h"
#include "prismbot/estimation/model_motion.h"
#include "prismbot/eval/calibration.h"
#include "prismbot/sim/sim_rig.h"

namespace prismbot {
namespace eval {

Pose2D startPose(const control::Path& path, const EpisodeSpec& spec, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 7919 + 17);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Vector2d p0 = path.pointAt(0.0);
  const double heading = path.headingAt(0.0);
  const double lateral = spec.start_lateral_sd * normal(rng);
  Pose2D start;
  start.x = p0.x() - std::sin(heading) * lateral;
  start.y = p0.y() + std::cos(heading) * lateral;
  start.yaw = wrapAngle(heading - spec.start_yaw_offset + spec.start_heading_sd * normal(rng));
  return start;
}

double travelDirection(const sim::PlantConfig& plant) {
  std::vector<Eigen::Vector3d> means;
  for (std::size_t c = 0; c < plant.table.cells(); ++c) means.push_back(plant.table.cellMean(c));
  return prismbot::travelDirection(means);
}

EstimatorUse defaultEstimatorUse(std::shared_ptr<const planner::MotionModel> model) {
  const estimation::EstimatorNodeletParams nodelet;
  EstimatorUse u;
  u.model = std::move(model);
  u.filter = nodelet.filter;
  u.use_gyro = nodelet.use_gyro;
  u.publish_rate = nodelet.publish_rate;
  u.max_position_sd = control::ControllerParams().max_position_sd;
  return u;
}

EpisodeResult runEpisode(const EpisodeSpec& spec, const control::Path& path, std::uint64_t seed) {
  EpisodeResult r;
  double yaw_correction = spec.yaw_correction;
  if (spec.calibration_model) {
    r.calibration = calibrateOnPlant(spec.plant, *spec.calibration_model, seed + 7000003);
    yaw_correction = r.calibration.yaw_offset;
  }
  sim::SimRig rig(spec.plant, seed, startPose(path, spec, seed));
  std::unique_ptr<control::Strategy> strategy = control::makeStrategy(spec.strategy);
  ChargedPlanner* planner = nullptr;  // owned by the follower
  if (control::plansAsynchronously(spec.strategy.name)) {
    auto charged = std::make_unique<ChargedPlanner>(std::move(strategy), spec.planner_time);
    planner = charged.get();
    strategy = std::move(charged);
  }
  // The MDP itself, to read its session estimate (owned by the follower).
  const control::MdpStrategy* mdp =
      dynamic_cast<const control::MdpStrategy*>(planner ? &planner->inner() : strategy.get());
  const planner::SessionModel* session = mdp ? mdp->session() : nullptr;
  unsigned long session_seen = 0;
  control::PathFollower follower(path, std::move(strategy), spec.follower);

  const double goal = spec.laps * path.length();
  const double max_time = spec.max_time_per_lap * spec.laps;
  const std::vector<std::pair<double, double>> windows =
      occlusionWindows(spec.occlusion, max_time, seed);
  std::size_t window = 0;
  // The estimator between the motion capture and the follower, when asked for.
  std::unique_ptr<estimation::ModelMotion> motion;
  std::unique_ptr<estimation::PoseEstimator> filter;
  double publish_period = 0.0, next_publish = 0.0;
  if (spec.estimator) {
    motion =
        std::make_unique<estimation::ModelMotion>(spec.estimator->model, spec.plant.table.motors());
    filter = std::make_unique<estimation::PoseEstimator>(spec.estimator->filter);
    publish_period = 1.0 / spec.estimator->publish_rate;
    rig.enableSenses(spec.estimator->use_gyro);
  }
  auto send = [&](double t, const MotorPwm& pwm) {
    rig.sendCommand(t, pwm);
    if (!filter) return;
    const estimation::CommandMotion m = motion->forCommand(pwm);
    filter->setMotion(t, m.twist, m.variance_per_s);
  };
  control::PathTracker truth(path);  // the true pose's, at each exposure
  const double frame_period = 1.0 / spec.plant.mocap.rate;
  double next_truth = 0.0;
  control::Rms cte, heading, true_cte;
  double progress = 0.0, next_tick = 0.0, signed_sum = 0.0, next_trace = 0.0;
  long samples = 0;
  MotorPwm last_command = MotorPwm::zeros(spec.plant.table.motors());
  // One pose for the follower (the motion capture's or the estimate); true
  // when the run is complete.
  auto follow = [&](double stamp, double now, const Pose2D& pose) {
    const control::FollowerOutput out = follower.onPose(stamp, now, pose);
    if (session && session->accepted() + session->rejected() != session_seen) {
      session_seen = session->accepted() + session->rejected();
      r.session.push_back(SessionPoint{stamp, session->rotation(), session->rotationSd(),
                                       session->scale(), session->scaleSd(), session->curvature(),
                                       session->curvatureSd()});
    }
    if (out.command) send(now, *out.command), last_command = *out.command;
    if (!out.accepted) return false;
    cte.add(out.tracking.cross_track);
    signed_sum += out.tracking.cross_track;
    ++samples;
    heading.add(out.tracking.heading);
    progress = out.tracking.progress;
    if (spec.trace_period > 0 && stamp >= next_trace) {
      r.trace.push_back(TracePoint{stamp, pose.x, pose.y, pose.yaw, out.tracking.cross_track,
                                   progress, last_command});
      // The next multiple of the period (1e-6: a stamp a rounding below one is on it).
      next_trace = (std::floor(stamp / spec.trace_period + 1e-6) + 1.0) * spec.trace_period;
    }
    return progress >= goal || out.tracking.finished;
  };
  r.seed = seed;
  while (rig.time() < max_time && !r.completed) {
    while (window < windows.size() && windows[window].second <= rig.time()) ++window;
    const bool occluded = window < windows.size() && windows[window].first <= rig.time();
    if (occluded) r.occlusions = std::max(r.occlusions, static_cast<int>(window) + 1);
    rig.setTracking(!occluded);
    const std::vector<sim::MocapSample> frames = rig.step();
    const double now = rig.time();
    if (now >= next_truth - 1e-9) {
      true_cte.add(truth.update(rig.plant().pose()).cross_track);
      next_truth += frame_period;
    }
    if (planner) {
      // Solves that ended by now send their action when they ended (as the
      // controller's onPlan: not to a robot stopped meanwhile).
      for (const auto& [at, action] : planner->due(now)) {
        if (!follower.stopped()) send(at, action), last_command = action;
      }
      planner->setNow(now);  // the host clock of this step's poses
    }
    for (sim::MocapSample f : frames) {
      f.pose.yaw = wrapAngle(f.pose.yaw - yaw_correction);
      if (filter) {
        filter->addPose(f.stamp, f.pose);
      } else if (follow(f.stamp, now, f.pose)) {
        r.completed = true;
        break;
      }
    }
    if (filter) {
      for (const sim::ImuSample& s : rig.takeImu())
        filter->addYawRate(s.t, s.gyro.z() * M_PI / 180);
      if (now >= next_publish - 1e-9) {
        next_publish += publish_period;
        const estimation::PoseEstimate e = filter->at(now);
        if (e.valid && e.positionSd() <= spec.estimator->max_position_sd) {
          if (follow(now, now, e.pose)) r.completed = true;
        } else if (e.valid) {
          ++r.estimates_refused;
        }
      }
    }
    if (now >= next_tick) {
      const bool driving = !follower.stopped();
      if (const auto stop = follower.onTick(now)) {
        send(now, *stop);
        if (driving) ++r.stops;
        if (samples > 0) r.stopped_time += spec.tick_period;
      }
      next_tick += spec.tick_period;
    }
  }
  r.sim_time = rig.time();
  if (planner) r.planner = planner->timing();
  r.mean_cross_track = samples > 0 ? signed_sum / static_cast<double>(samples) : 0.0;
  r.rms_cross_track = cte.value();
  r.rms_heading = heading.value();
  r.rms_true_cross_track = true_cte.value();
  r.laps = progress / path.length();
  r.mean_speed = r.sim_time > 0 ? progress / r.sim_time : 0.0;
  return r;
}

}  // namespace eval
}  // namespace prismbot
