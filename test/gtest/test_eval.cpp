#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "eval_spec.h"
#include "prismbot/common/command_line.h"
#include "prismbot/eval/batch.h"
#include "prismbot/eval/eval_options.h"
#include "prismbot/eval/trajectory.h"
#include "prismbot/sim/plant_solver.h"

using namespace prismbot;

namespace {

eval::EpisodeSpec spec() { return test::baselineSpec(0.3); }

}  // namespace

TEST(Eval, DeterministicForASeedAndDifferentAcrossSeeds) {
  const control::Path path = control::Path::figureEight(0.3, 0.3);
  const eval::EpisodeSpec s = spec();
  const eval::EpisodeResult a = eval::runEpisode(s, path, 4);
  const eval::EpisodeResult b = eval::runEpisode(s, path, 4);
  const eval::EpisodeResult c = eval::runEpisode(s, path, 5);
  EXPECT_TRUE(a.completed);
  EXPECT_EQ(a.rms_cross_track, b.rms_cross_track);
  EXPECT_EQ(a.sim_time, b.sim_time);
  EXPECT_NE(a.rms_cross_track, c.rms_cross_track);
}

TEST(Eval, StartPoseDependsOnTheSeedOnlyNotTheController) {
  const control::Path path = control::Path::figureEight(0.3, 0.3);
  eval::EpisodeSpec s = spec();
  const Pose2D a = eval::startPose(path, s, 7);
  s.strategy.diff_drive.gain *= 2;
  s.strategy.name = "something_else";
  const Pose2D b = eval::startPose(path, s, 7);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.yaw, b.yaw);
  EXPECT_LT(std::hypot(a.x - 0.3, a.y), 0.03);  // near the path's start
}

TEST(Eval, AStoppedRobotNeverCompletes) {
  const control::Path path = control::Path::figureEight(0.3, 0.3);
  eval::EpisodeSpec s = spec();
  s.strategy.diff_drive.pwm_nominal = 0;
  s.strategy.diff_drive.gain = 0;
  s.max_time_per_lap = 20;
  const eval::EpisodeResult r = eval::runEpisode(s, path, 1);
  EXPECT_FALSE(r.completed);
  EXPECT_LT(r.laps, 0.01);
}

namespace {

prismbot::eval::EvalOptions parse(std::vector<std::string> args) {
  args.insert(args.begin(), "prismbot_eval");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return prismbot::eval::parseEvalOptions(static_cast<int>(argv.size()), argv.data(), "", false);
}

std::string errorOf(std::vector<std::string> args) {
  try {
    parse(std::move(args));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(EvalOptions, AnUnknownControllerIsNamedWithTheKnownOnes) {
  EXPECT_EQ(errorOf({"--controller", "pid"}),
            "--controller: unknown controller 'pid' (known: diff_drive, mdp)");
  EXPECT_EQ(parse({"--controller", "mdp"}).controller, "mdp");
}

TEST(EvalOptions, CountsAreWholeNumbersInRange) {
  EXPECT_NE(errorOf({"--seeds", "2.7"}).find("'2.7' is not a whole number"), std::string::npos);
  EXPECT_NE(errorOf({"--seeds", "0"}).find("is not a whole number from 1"), std::string::npos);
  EXPECT_NE(errorOf({"--first-seed", "-1"}).find("'-1' is not a whole number from 0"),
            std::string::npos);
  const prismbot::eval::EvalOptions o = parse({"--seeds", "3", "--first-seed", "101"});
  EXPECT_EQ(o.seeds, 3);
  EXPECT_EQ(o.first_seed, 101u);
}

TEST(EvalOptions, NoSolveRunsThePlantFileAsItIs) {
  const prismbot::eval::EvalOptions o = parse({"--no-solve"});
  EXPECT_FALSE(o.solve);
  EXPECT_FALSE(prismbot::eval::makeSpec(o).plant.solve.solved);
  EXPECT_NE(errorOf({"--no-solve", "--plant-family", "f.yaml"}).find("not with --plant-family"),
            std::string::npos);
}

TEST(EvalOptions, TheEstimatorsOptionsNeedItAndItNeedsAModel) {
  EXPECT_EQ(errorOf({"--pose-source", "vicon"}),
            "--pose-source: 'vicon' is not mocap or estimator");
  EXPECT_NE(errorOf({"--no-gyro"}).find("need --pose-source estimator"), std::string::npos);
  EXPECT_NE(errorOf({"--pose-source", "estimator"}).find("needs a learned model"),
            std::string::npos);
  const prismbot::eval::EvalOptions o =
      parse({"--controller", "mdp", "--model", "m.yaml", "--pose-source", "estimator"});
  EXPECT_EQ(o.estimator_model, "m.yaml");  // the MDP's own model unless told
  EXPECT_NE(errorOf({"--occlusion", "-1"}).find("--occlusion"), std::string::npos);
}

// The staggered robot's plant (config/plant_staggered.yaml): driven straight
// (both motors at 30000, a turn of 0.014 rad a step) it goes 4.3 mm forward
// and 15.1 mm left, 74 degrees off its x axis; the thesis robot's 3 degrees
// right (Table 5.1: 21.55 mm, -1.21 mm).
TEST(Eval, TravelDirectionIsWhereThePlantGoesStraight) {
  const auto plant = [](const char* name) {
    return sim::loadPlantConfig(std::string(PRISMBOT_CONFIG_DIR) + "/" + name);
  };
  EXPECT_NEAR(eval::travelDirection(plant("plant_staggered.yaml")), std::atan2(15.074, 4.335),
              1e-6);
  EXPECT_NEAR(eval::travelDirection(plant("plant_default.yaml")), std::atan2(-1.207, 21.550), 2e-3);
}

TEST(Eval, StartFacingTravelTurnsTheStartByTheTravelDirection) {
  const control::Path path = control::Path::figureEight(0.3, 0.3);
  eval::EpisodeSpec s = spec();
  const Pose2D body = eval::startPose(path, s, 3);
  s.start_yaw_offset = 0.96;
  const Pose2D travel = eval::startPose(path, s, 3);
  EXPECT_EQ(body.x, travel.x);
  EXPECT_EQ(body.y, travel.y);
  EXPECT_NEAR(wrapAngle(body.yaw - travel.yaw), 0.96, 1e-12);  // travel direction on the path
  EXPECT_EQ(errorOf({"--start-facing", "sideways"}),
            "--start-facing: 'sideways' is not body or travel");
  EXPECT_TRUE(parse({"--start-facing", "travel"}).start_facing_travel);
}

// The trajectory file: the header, the path's points 5 mm apart, then each
// run's poses every kTracePeriod s of sim time, in the follower's terms.
TEST(Eval, TrajectoryFileHoldsThePathAndEveryRunsPoses) {
  const control::Path path = control::Path::figureEight(0.3, 0.3);
  eval::EpisodeSpec s = spec();
  s.trace_period = eval::kTracePeriod;
  std::vector<eval::BatchSummary> batches(1);
  batches[0].label = "dd";
  batches[0].runs.push_back(eval::runEpisode(s, path, 2));
  const eval::EpisodeResult& r = batches[0].runs[0];
  ASSERT_FALSE(r.trace.empty());
  // One a period from the first pose the follower took (the mocap's latency: 8 ms).
  EXPECT_NEAR(static_cast<double>(r.trace.size()), r.sim_time / eval::kTracePeriod, 1.5);
  for (std::size_t i = 1; i < r.trace.size(); ++i) {
    ASSERT_NEAR(r.trace[i].t - r.trace[i - 1].t, eval::kTracePeriod, 1.0 / 120 + 1e-9) << i;
  }
  const std::string file = ::testing::TempDir() + "trajectory.csv";
  eval::writeTrajectories(file, path, batches);
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "kind,label,seed,t,x,y,yaw,cross_track,progress,command");
  int path_rows = 0, pose_rows = 0;
  while (std::getline(in, line)) {
    if (line.rfind("path,", 0) == 0) ++path_rows;
    if (line.rfind("pose,dd,2,", 0) == 0) ++pose_rows;
  }
  EXPECT_EQ(path_rows, static_cast<int>(std::floor(path.length() / 0.005)) + 1);
  EXPECT_EQ(pose_rows, static_cast<int>(r.trace.size()));
  EXPECT_THROW(eval::writeTrajectories("/nonexistent/dir/t.csv", path, batches),
               std::runtime_error);
}

// The staggered robot (both motors on one side; it travels 74 degrees off its
// axis and cannot turn without travelling) on the model of its own 3.6-minute
// collection: with the thesis' cost (heading from the body axis, every
// action) the MDP does not complete the figure-8 within the time limit, or
// strays from it by centimetres; with the parameters for any robot (no
// heading term, no action that travels under 4 mm, a squared cross-track
// term) it completes it, within four times the thesis robot's figure on the
// thesis' own files (1.6-1.7 mm; the morphology experiment has the ten seeds).
TEST(Eval, TheStaggeredRobotCompletesTheFigureEightOnlyWithTheCostForAnyPlacement) {
  const std::string config = PRISMBOT_CONFIG_DIR;
  const control::Path path = control::Path::figureEight(0.3, 0.3);
  eval::EpisodeSpec s;
  s.plant = sim::loadSolvedPlant(config + "/plant_staggered.yaml", {});
  s.start_yaw_offset = eval::travelDirection(s.plant);
  s.follower.command_period = 0.5;
  s.planner_time = eval::parsePlannerTime("0");
  s.strategy.name = "mdp";
  auto runWith = [&](const std::string& params, std::uint64_t seed) {
    control::loadStrategyParams(config + "/" + params, s.strategy);
    s.strategy.mdp.model_file = config + "/models/prism_staggered_gaussian_table.yaml";
    return eval::runEpisode(s, path, seed);
  };
  for (std::uint64_t seed : {1, 2}) {
    const eval::EpisodeResult thesis_cost = runWith("mdp_step.yaml", seed);
    EXPECT_TRUE(!thesis_cost.completed || thesis_cost.rms_cross_track > 0.02) << "seed " << seed;
    const eval::EpisodeResult any = runWith("mdp_step_any_robot.yaml", seed);
    EXPECT_TRUE(any.completed) << "seed " << seed;
    EXPECT_LT(any.rms_cross_track, 4 * 0.0017) << "seed " << seed;
  }
}

// The evaluator's JSON is JSON whatever the labels and figures: a label with
// quotes and a backslash comes back as it was, a run that never moved (NaN)
// is null, not the invalid `nan`.
TEST(EvalJson, LabelsAreEscapedAndNonFiniteFiguresAreNull) {
  eval::BatchSummary s;
  s.label = "mdp \"step\" \\ table";
  s.mean_rms_cross_track = std::nan("");
  std::ostringstream out;
  eval::printJson(out, {s});
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_EQ(j["runs"][0]["label"], s.label);
  EXPECT_TRUE(j["runs"][0]["mean"]["rms_cross_track_m"].is_null()) << out.str();
}

// The programs' one parser: a misspelt option is named with the nearest
// known one, a missing value is named, --help prints the usage and stops.
TEST(CommandLine, MistakesAreNamedAndHelpStops) {
  EXPECT_EQ(errorOf({"--sedes", "3"}),
            "unknown option '--sedes' (did you mean --seeds?) (see --help)");
  EXPECT_EQ(errorOf({"--nonsense"}), "unknown option '--nonsense' (see --help)");
  EXPECT_EQ(errorOf({"--plant"}), "--plant needs a value");
  EXPECT_EQ(errorOf({"--figure8-size", "0.3"}), "--figure8-size needs 2 values");
  EXPECT_EQ(errorOf({"stray"}), "unexpected argument 'stray' (see --help)");
  const prismbot::eval::EvalOptions o = parse({"--figure8-size", "0.4", "0.2", "--open"});
  EXPECT_EQ(o.figure8_a, 0.4);
  EXPECT_EQ(o.figure8_b, 0.2);
  prismbot::CommandLine cl("usage: x\n");
  std::string seen;
  cl.option("--out", [&](const std::string& v) { seen = v; });
  std::vector<std::string> args{"x", "--out", "a.bag", "--help", "--out", "b.bag"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  std::ostringstream help;
  EXPECT_FALSE(cl.parse(static_cast<int>(argv.size()), argv.data(), help));
  EXPECT_EQ(help.str(), "usage: x\n");
  EXPECT_EQ(seen, "a.bag") << "nothing after --help is taken";
}
