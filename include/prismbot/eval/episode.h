// One closed-loop run of a controller against the simulated robot, with no ROS:
// the same plant, rig and follower the nodelets use, stepped in one thread.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "prismbot/control/path.h"
#include "prismbot/control/path_follower.h"
#include "prismbot/control/strategy_factory.h"
#include "prismbot/estimation/pose_estimator.h"
#include "prismbot/eval/charged_planner.h"
#include "prismbot/eval/occlusions.h"
#include "prismbot/planner/body_calibration.h"
#include "prismbot/sim/plant_config.h"

namespace prismbot {
namespace eval {

// The estimator in the loop, as experiment.launch estimator:=true runs it: the
// follower takes the estimate (published at publish_rate, stamped now) instead
// of the motion capture's poses, and none whose position's largest standard
// deviation passes max_position_sd, so a long occlusion goes stale and stops.
struct EstimatorUse {
  std::shared_ptr<const planner::MotionModel> model;  // the command's step
  estimation::EstimatorConfig filter;
  bool use_gyro = true;            // the simulated IMU's yaw rate
  double publish_rate = 120;       // Hz
  double max_position_sd = 0.003;  // m
};
// The estimator nodelet's and the controller's parameter defaults, on `model`.
EstimatorUse defaultEstimatorUse(std::shared_ptr<const planner::MotionModel> model);

struct EpisodeSpec {
  sim::PlantConfig plant;
  control::StrategyConfig strategy;
  control::FollowerParams follower;
  double laps = 1.0;                // run until this much of the path is covered
  double max_time_per_lap = 300;    // s; a run that is slower counts as not completed
  double start_lateral_sd = 0.005;  // m, spread of the start pose across the path
  double start_heading_sd = 0.1;    // rad
  // rad added to the start's heading: the robot's direction of travel turned
  // onto the path (travelDirection), or 0: its body x axis along the path.
  double start_yaw_offset = 0.0;
  double tick_period = 0.02;  // s, the staleness check's period
  // A planner's solve time (control::plansAsynchronously) is charged so.
  PlannerTime planner_time;
  // s between the poses kept in EpisodeResult::trace (0: none kept).
  double trace_period = 0.0;
  // rad subtracted from every reported yaw: a rig calibration's yaw_offset,
  // as the mocap listener applies it (0: uncalibrated).
  double yaw_correction = 0.0;
  // When set: before each run the rig is calibrated against this model on the
  // same robot (eval/calibration.h, another seed's placement), and its
  // yaw_offset is the run's yaw_correction.
  std::shared_ptr<const planner::MotionModel> calibration_model;
  // The markers hidden at random times (none by default).
  OcclusionSpec occlusion;
  // Unset: the follower takes the motion capture's poses.
  std::optional<EstimatorUse> estimator;
};

// The MDP's session estimate after one of its observations (session_model.h).
struct SessionPoint {
  double t;                        // s
  double rotation, rotation_sd;    // rad
  double scale, scale_sd;          // against the model's
  double curvature, curvature_sd;  // rad/m
};

// One pose of a run as the follower saw it, for trajectory plots.
struct TracePoint {
  double t, x, y, yaw;  // s, m, m, rad (world frame)
  double cross_track;   // m, signed (left +)
  double progress;      // m along the path
  MotorPwm command;     // the last command sent to the robot by then
};

struct EpisodeResult {
  std::uint64_t seed = 0;
  double rms_cross_track = 0.0;  // m
  double rms_heading = 0.0;      // rad
  // m: the robot's true position's cross-track at every frame the motion
  // capture exposes (occluded or not), the error an occlusion cannot hide.
  double rms_true_cross_track = 0.0;
  int stops = 0;              // times the stale rule stopped a driving robot
  double stopped_time = 0.0;  // s the stale rule held the motors at zero after the first pose
  int occlusions = 0;         // occlusions begun during the run
  unsigned long estimates_refused = 0;  // estimates past max_position_sd
  double mean_cross_track = 0.0;        // m, signed (left +): the run's bias
  double mean_speed = 0.0;              // m/s along the path
  double laps = 0.0;                    // path lengths covered
  double sim_time = 0.0;                // s
  bool completed = false;
  PlannerTiming planner;          // empty for a strategy answered in the pose callback
  std::vector<TracePoint> trace;  // every spec.trace_period s of the run
  // The MDP's session estimate at each change (empty without a session model).
  std::vector<SessionPoint> session;
  // The rig calibration's before the run (yaw_offset 0 and steps 0 without one).
  planner::BodyCalibration calibration;
};

// The start pose for a seed: the path's start, offset across it and turned a
// little; the same for every controller.
Pose2D startPose(const control::Path& path, const EpisodeSpec& spec, std::uint64_t seed);

// rad from the body x axis: where the plant goes when it goes straight (its
// table's cells by common/travel_direction.h).
double travelDirection(const sim::PlantConfig& plant);

EpisodeResult runEpisode(const EpisodeSpec& spec, const control::Path& path, std::uint64_t seed);

}  // namespace eval
}  // namespace prismbot
