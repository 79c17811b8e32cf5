#include "prismbot/eval/eval_options.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "prismbot/common/command_line.h"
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
  const double any = HUGE_VAL;
  CommandLine cl(usage);
  cl.option("--controller",
            [&](const std::string& v) {
              if (!control::isStrategy(v)) {
                throw std::invalid_argument("--controller: unknown controller '" + v +
                                            "' (known: " + control::strategyNames() + ")");
              }
              o.controller = v;
            })
      .option("--params", o.params_file)
      .option("--model", o.model_file)
      .option("--plant", o.plant_file)
      .flag("--no-solve", [&] { o.solve = false; })
      .option("--path", o.path_file)
      .flag("--closed", [&] { o.path_closed = true; })
      .flag("--open", [&] { o.path_closed = false; })
      .values("--figure8-size", 2,
              [&](const std::vector<std::string>& v) {
                o.figure8_a = realNumber("--figure8-size", v[0], 0, any);
                o.figure8_b = realNumber("--figure8-size", v[1], 0, any);
              })
      .option("--seeds",
              [&](const std::string& v) {
                o.seeds = static_cast<int>(wholeNumber("--seeds", v, 1, 100000));
              })
      .option("--first-seed",
              [&](const std::string& v) {
                o.first_seed =
                    static_cast<std::uint64_t>(wholeNumber("--first-seed", v, 0, 1LL << 53));
              })
      .option("--laps",
              [&](const std::string& v) {
                o.laps = realNumber("--laps", v, 0, any);
                if (!(o.laps > 0)) throw std::invalid_argument("--laps must be positive");
              })
      .option("--command-period",
              [&](const std::string& v) {
                o.command_period = realNumber("--command-period", v, 0, any);
              })
      .option("--planner-time",
              [&](const std::string& v) {
                parsePlannerTime(v);  // a bad value stops here, named
                o.planner_time = v;
              })
      .option("--disable", [&](const std::string& v) { o.disabled.push_back(v); })
      .option("--start-facing",
              [&](const std::string& v) {
                if (v != "body" && v != "travel")
                  throw std::invalid_argument("--start-facing: '" + v + "' is not body or travel");
                o.start_facing_travel = v == "travel";
              })
      .option("--calibrate", o.calibration_model)
      .option(
          "--pose-source",
          [&](const std::string& v) {
            if (v != "mocap" && v != "estimator")
              throw std::invalid_argument("--pose-source: '" + v + "' is not mocap or estimator");
            o.pose_source = v;
          })
      .option("--estimator-model", o.estimator_model)
      .flag("--no-gyro", [&] { o.use_gyro = false; })
      .option("--max-position-sd",
              [&](const std::string& v) {
                o.max_position_sd = realNumber("--max-position-sd", v, 0.01, 1000);
              })
      .option("--occlusion",
              [&](const std::string& v) { o.occlusion = realNumber("--occlusion", v, 0, 60); })
      .option("--occlusion-interval",
              [&](const std::string& v) {
                o.occlusion_interval = realNumber("--occlusion-interval", v, 1, 3600);
              })
      .option("--mocap-latency", [&](const std::string& v) {
        o.mocap_latency = realNumber("--mocap-latency", v, 0, 1);
      });
  if (tuner) {
    cl.option("--write", o.write_file).option("--min-speed", [&](const std::string& v) {
      o.min_speed = realNumber("--min-speed", v, 0, any);
    });
  } else {
    cl.option("--plant-family", o.family_file)
        .option("--members",
                [&](const std::string& v) {
                  o.members = static_cast<int>(wholeNumber("--members", v, 1, 1000));
                })
        .flag("--ablation", [&] { o.ablation = true; })
        .flag("--json", [&] { o.json = true; })
        .option("--trajectory", o.trajectory_file)
        .option("--session-trace", o.session_file);
  }
  if (!cl.parse(argc, argv)) std::exit(0);  // --help
  const bool estimator = o.pose_source == "estimator";
  if (!estimator && (!o.estimator_model.empty() || !o.use_gyro || o.max_position_sd >= 0))
    throw std::invalid_argument(
        "--estimator-model, --no-gyro and --max-position-sd need --pose-source estimator");
  if (estimator && o.estimator_model.empty()) o.estimator_model = o.model_file;
  if (estimator && o.estimator_model.empty())
    throw std::invalid_argument(
        "--pose-source estimator: the estimator needs a learned model (--estimator-model FILE, "
        "or --model FILE)");
  if (o.mocap_latency >= 0 && !o.family_file.empty())
    throw std::invalid_argument("--mocap-latency: not with --plant-family (its members draw it)");
  if (!o.solve && !o.family_file.empty())
    throw std::invalid_argument("--no-solve: not with --plant-family (its members are solved)");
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
  if (o.family_file.empty() && o.solve) {
    spec.plant = sim::loadSolvedPlant(o.plant_file, o.disabled);
  } else if (o.family_file.empty()) {
    // The observation itself, with the noise's analytic correction (plant_config.h):
    // no solve (seconds to minutes for three or four motors), a little less faithful.
    spec.plant = sim::loadPlantConfig(o.plant_file);
    for (const std::string& e : o.disabled) sim::disableEffect(spec.plant, e);
  }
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
  spec.occlusion.duration = o.occlusion;
  spec.occlusion.interval = o.occlusion_interval;
  validate(spec.occlusion);
  if (o.mocap_latency >= 0) spec.plant.latency.mocap = o.mocap_latency;
  if (o.pose_source == "estimator") {
    EstimatorUse u = defaultEstimatorUse(planner::loadMotionModel(o.estimator_model));
    u.use_gyro = o.use_gyro;
    if (o.max_position_sd >= 0) u.max_position_sd = 1e-3 * o.max_position_sd;
    spec.estimator = u;
  }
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

bool reportsSenses(const EvalOptions& o) { return o.occlusion > 0 || o.pose_source != "mocap"; }

std::vector<std::uint64_t> seedList(const EvalOptions& o) {
  std::vector<std::uint64_t> seeds;
  for (int i = 0; i < o.seeds; ++i) seeds.push_back(o.first_seed + static_cast<std::uint64_t>(i));
  return seeds;
}

}  // namespace eval
}  // namespace prismbot
