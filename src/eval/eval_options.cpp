#include "prismbot/eval/eval_options.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "prismbot/common/share_dir.h"
#include "prismbot/control/strategy_factory.h"
#include "prismbot/eval/trajectory.h"
#include "prismbot/planner/motion_model.h"
#include "prismbot/sim/plant_solver.h"

namespace prismbot {
namespace eval {

std::string defaultConfigDir() {
  const char* env = std::getenv("PRISMBOT_CONFIG_DIR");
  return env ? env : shareDir() + "/config";
}

EvalOptions parseEvalOptions(int argc, char** argv, const std::string& usage, bool tuner) {
  EvalOptions o;
  o.plant_file = defaultConfigDir() + "/plant_default.yaml";
  if (tuner) o.seeds = 10, o.first_seed = 101;  // tuning seeds never overlap the evaluation's
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    // A whole number in [min, max]: "2.7" or "-1" for a count is an error, not 2 or 2^64 - 1.
    auto whole = [&](long long min, long long max) {
      const std::string v = value();
      char* end = nullptr;
      errno = 0;
      const long long n = std::strtoll(v.c_str(), &end, 10);
      if (end == v.c_str() || *end || errno == ERANGE || n < min || n > max) {
        throw std::invalid_argument(a + ": '" + v + "' is not a whole number from " +
                                    std::to_string(min) + " to " + std::to_string(max));
      }
      return n;
    };
    auto number = [&]() {
      const std::string v = value();
      char* end = nullptr;
      const double d = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end)
        throw std::invalid_argument(a + ": '" + v + "' is not a number");
      return d;
    };
    if (a == "-h" || a == "--help") {
      std::cout << usage;
      std::exit(0);
    } else if (a == "--controller") {
      o.controller = value();
      if (!control::isStrategy(o.controller)) {
        throw std::invalid_argument("--controller: unknown controller '" + o.controller +
                                    "' (known: " + control::strategyNames() + ")");
      }
    } else if (a == "--params") {
      o.params_file = value();
    } else if (a == "--model") {
      o.model_file = value();
    } else if (a == "--plant") {
      o.plant_file = value();
    } else if (a == "--plant-family" && !tuner) {
      o.family_file = value();
    } else if (a == "--members" && !tuner) {
      o.members = static_cast<int>(whole(1, 1000));
    } else if (a == "--path") {
      o.path_file = value();
    } else if (a == "--closed" || a == "--open") {
      o.path_closed = a == "--closed";
    } else if (a == "--figure8-size") {
      o.figure8_a = number();
      o.figure8_b = number();
    } else if (a == "--seeds") {
      o.seeds = static_cast<int>(whole(1, 100000));
    } else if (a == "--first-seed") {
      o.first_seed = static_cast<std::uint64_t>(whole(0, 1LL << 53));
    } else if (a == "--laps") {
      o.laps = number();
      if (!(o.laps > 0)) throw std::invalid_argument("--laps must be positive");
    } else if (a == "--command-period") {
      o.command_period = number();
    } else if (a == "--planner-time") {
      o.planner_time = value();
      parsePlannerTime(o.planner_time);  // a bad value stops here, named
    } else if (a == "--disable") {
      o.disabled.push_back(value());
    } else if (a == "--ablation" && !tuner) {
      o.ablation = true;
    } else if (a == "--json" && !tuner) {
      o.json = true;
    } else if (a == "--start-facing") {
      const std::string v = value();
      if (v != "body" && v != "travel")
        throw std::invalid_argument("--start-facing: '" + v + "' is not body or travel");
      o.start_facing_travel = v == "travel";
    } else if (a == "--trajectory" && !tuner) {
      o.trajectory_file = value();
    } else if (a == "--session-trace" && !tuner) {
      o.session_file = value();
    } else if (a == "--calibrate") {
      o.calibration_model = value();
    } else if (a == "--write" && tuner) {
      o.write_file = value();
    } else if (a == "--min-speed" && tuner) {
      o.min_speed = number();
    } else {
      throw std::invalid_argument("unknown option '" + a + "' (see --help)");
    }
  }
  if (o.members > 0 && o.family_file.empty())
    throw std::invalid_argument("--members needs --plant-family FILE");
  if (!o.family_file.empty() && !o.disabled.empty())
    throw std::invalid_argument(
        "--disable: a family's members are drawn with their effects; "
        "narrow the family file instead");
  if (o.params_file.empty()) {
    // The controller's own tuned file for the command regime: <controller>_step.yaml
    // when each command is held, else <controller>.yaml.
    const std::string base = defaultConfigDir() + "/" + o.controller;
    o.params_file = base + ".yaml";
    if (o.command_period > 0 && std::ifstream(base + "_step.yaml"))
      o.params_file = base + "_step.yaml";
  }
  return o;
}

control::Path loadPath(const EvalOptions& o) {
  if (o.path_file.empty()) return control::Path::figureEight(o.figure8_a, o.figure8_b);
  control::PathFileInfo info;
  control::Path path = control::Path::loadFile(o.path_file, 0.005, o.path_closed, &info);
  std::cerr << "path " << control::Path::describeLoaded(o.path_file, path, info) << "\n";
  return path;
}

EpisodeSpec makeSpec(const EvalOptions& o) {
  EpisodeSpec spec;
  // With a family, every member brings its own solved plant: solving the
  // plant file too would only cost start-up time (a solve is ~3 s).
  if (o.family_file.empty()) spec.plant = sim::loadSolvedPlant(o.plant_file, o.disabled);
  spec.strategy.name = o.controller;
  control::loadStrategyParams(o.params_file, spec.strategy);
  if (!o.model_file.empty()) spec.strategy.mdp.model_file = o.model_file;
  spec.follower.command_period = o.command_period;
  control::validate(spec.follower);
  if (o.controller == "mdp" && o.command_period > 0 &&
      std::abs(o.command_period - spec.strategy.mdp.step) > 1e-9) {
    throw std::invalid_argument("--command-period: the MDP plans steps of mdp/step = " +
                                std::to_string(spec.strategy.mdp.step) +
                                " s; hold commands for that step or use 0");
  }
  spec.laps = o.laps;
  if (o.start_facing_travel) {
    if (!o.family_file.empty())
      throw std::invalid_argument("--start-facing travel: not with --plant-family");
    spec.start_yaw_offset = travelDirection(spec.plant);
  }
  if (!o.trajectory_file.empty()) spec.trace_period = kTracePeriod;
  if (!o.calibration_model.empty())
    spec.calibration_model = planner::loadMotionModel(o.calibration_model);
  spec.planner_time = parsePlannerTime(o.planner_time);
  // The robot is the plant: its motor count is every command's (a family's
  // members are thesis robots).
  const int motors = o.family_file.empty() ? spec.plant.table.motors() : 2;
  // Fail here, with its message, on bad parameters or a model of another robot.
  if (!control::fitStrategyToMotors(spec.strategy, motors)) {
    throw std::invalid_argument("--model: " + spec.strategy.mdp.model_file + " is a model of a " +
                                "robot of other motors than " + o.plant_file + "'s " +
                                std::to_string(motors));
  }
  return spec;
}

std::vector<std::uint64_t> seedList(const EvalOptions& o) {
  std::vector<std::uint64_t> seeds;
  for (int i = 0; i < o.seeds; ++i) seeds.push_back(o.first_seed + static_cast<std::uint64_t>(i));
  return seeds;
}

}  // namespace eval
}  // namespace prismbot
