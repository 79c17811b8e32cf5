#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "prismbot/eval/batch.h"
#include "prismbot/eval/eval_options.h"

using namespace prismbot;

namespace {

eval::EpisodeSpec spec() {
  eval::EpisodeSpec s;
  s.plant = sim::loadPlantConfig(std::string(PRISMBOT_CONFIG_DIR) + "/plant_default.yaml");
  control::loadStrategyParams(std::string(PRISMBOT_CONFIG_DIR) + "/diff_drive.yaml", s.strategy);
  s.laps = 0.3;
  return s;
}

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
