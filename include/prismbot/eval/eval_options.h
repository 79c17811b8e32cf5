// Command-line options shared by prismbot_eval and prismbot_tune_diff_drive.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "prismbot/control/path.h"
#include "prismbot/eval/episode.h"

namespace prismbot {
namespace eval {

struct EvalOptions {
  std::string controller = "diff_drive";
  std::string params_file;  // default: config/<controller>[_step].yaml of this package
  std::string model_file;   // --model: the mdp strategy's learned model
  std::string plant_file;   // default: config/plant_default.yaml
  bool solve = true;        // --no-solve: run the plant file unsolved (a search's fast look)
  std::string family_file;  // --plant-family: run on its members instead
  int members = 0;          // --members K (0: the family file's own count)
  std::string path_file;    // empty: the figure-8
  std::optional<bool> path_closed;  // --closed / --open: decides over the file
  double figure8_a = 0.3, figure8_b = 0.3;
  int seeds = 10;
  std::uint64_t first_seed = 1;
  double laps = 1.0;
  double command_period = 0.0;
  std::vector<std::string> disabled;
  std::string planner_time = "measured";  // --planner-time: measured | 0 | seconds per solve
  bool ablation = false;
  bool json = false;
  bool start_facing_travel = false;  // --start-facing travel (else body)
  std::string trajectory_file;       // --trajectory: every run's poses as CSV (trajectory.h)
  std::string session_file;          // --session-trace: the MDP's session estimates as CSV
  std::string calibration_model;     // --calibrate MODEL: calibrate the rig against it first
  // The robot's own senses: where the follower's pose comes from, and
  // occlusions of its markers (eval/occlusions.h).
  std::string pose_source = "mocap";  // --pose-source: mocap | estimator
  std::string estimator_model;        // --estimator-model (default: --model)
  bool use_gyro = true;               // --no-gyro: the estimator without the IMU
  double max_position_sd = -1;        // --max-position-sd MM (-1: the controller's default)
  double occlusion = 0.0;             // --occlusion S, each occlusion's length
  double occlusion_interval = 5.0;    // --occlusion-interval S
  double mocap_latency = -1;          // --mocap-latency S (-1: the plant file's)
  std::string write_file;             // tuner: where to write the tuned parameters
  double min_speed = 0.02;            // tuner: m/s the chosen gains must reach on average
};

std::string defaultConfigDir();

// Parses argv; prints usage and exits on --help, throws std::invalid_argument on bad options.
EvalOptions parseEvalOptions(int argc, char** argv, const std::string& usage, bool tuner);

control::Path loadPath(const EvalOptions& o);
EpisodeSpec makeSpec(const EvalOptions& o);
// Whether a run's report has the true pose's error, stops and occlusions
// (printStopsRow): with occlusions or a pose source other than mocap.
bool reportsSenses(const EvalOptions& o);
std::vector<std::uint64_t> seedList(const EvalOptions& o);

}  // namespace eval
}  // namespace prismbot
