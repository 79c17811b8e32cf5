#include <gtest/gtest.h>

#include "prismbot/eval/batch.h"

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
