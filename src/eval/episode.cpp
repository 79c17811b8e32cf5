#include "prismbot/eval/episode.h"

#include <cmath>
#include <random>

#include "prismbot/common/travel_direction.h"
#include "prismbot/control/mdp_strategy.h"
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
  control::Rms cte, heading;
  double progress = 0.0, next_tick = 0.0, signed_sum = 0.0, next_trace = 0.0;
  long samples = 0;
  MotorPwm last_command = MotorPwm::zeros(spec.plant.table.motors());
  r.seed = seed;
  while (rig.time() < max_time && !r.completed) {
    const std::vector<sim::MocapSample> frames = rig.step();
    const double now = rig.time();
    if (planner) {
      // Solves that ended by now send their action when they ended (as the
      // controller's onPlan: not to a robot stopped meanwhile).
      for (const auto& [at, action] : planner->due(now)) {
        if (!follower.stopped()) rig.sendCommand(at, action), last_command = action;
      }
      planner->setNow(now);  // the host clock of this step's poses
    }
    for (sim::MocapSample f : frames) {
      f.pose.yaw = wrapAngle(f.pose.yaw - yaw_correction);
      const control::FollowerOutput out = follower.onPose(f.stamp, now, f.pose);
      if (session && session->accepted() + session->rejected() != session_seen) {
        session_seen = session->accepted() + session->rejected();
        r.session.push_back(SessionPoint{f.stamp, session->rotation(), session->rotationSd(),
                                         session->scale(), session->scaleSd(), session->curvature(),
                                         session->curvatureSd()});
      }
      if (out.command) rig.sendCommand(now, *out.command), last_command = *out.command;
      if (!out.accepted) continue;
      cte.add(out.tracking.cross_track);
      signed_sum += out.tracking.cross_track;
      ++samples;
      heading.add(out.tracking.heading);
      progress = out.tracking.progress;
      if (spec.trace_period > 0 && f.stamp >= next_trace) {
        r.trace.push_back(TracePoint{f.stamp, f.pose.x, f.pose.y, f.pose.yaw,
                                     out.tracking.cross_track, progress, last_command});
        // The next multiple of the period (1e-6: a stamp a rounding below one is on it).
        next_trace = (std::floor(f.stamp / spec.trace_period + 1e-6) + 1.0) * spec.trace_period;
      }
      if (progress >= goal || out.tracking.finished) {
        r.completed = true;
        break;
      }
    }
    if (now >= next_tick) {
      if (const auto stop = follower.onTick(now)) rig.sendCommand(now, *stop);
      next_tick += spec.tick_period;
    }
  }
  r.sim_time = rig.time();
  if (planner) r.planner = planner->timing();
  r.mean_cross_track = samples > 0 ? signed_sum / static_cast<double>(samples) : 0.0;
  r.rms_cross_track = cte.value();
  r.rms_heading = heading.value();
  r.laps = progress / path.length();
  r.mean_speed = r.sim_time > 0 ? progress / r.sim_time : 0.0;
  return r;
}

}  // namespace eval
}  // namespace prismbot
