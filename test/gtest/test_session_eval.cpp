// The session model and the rig calibration on the simulated robot, against
// the offsets the test itself gives the robot: the MDP's estimate converges
// within 20 steps, and the calibration recovers drawn offsets within the
// uncertainty it states, in under 30 s of robot time.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "prismbot/control/strategy_factory.h"
#include "prismbot/eval/calibration.h"
#include "prismbot/eval/episode.h"
#include "prismbot/planner/motion_model.h"
#include "prismbot/sim/plant_config.h"

using namespace prismbot;

namespace {

const std::string kConfig = PRISMBOT_CONFIG_DIR;
const std::string kModel = kConfig + "/models/main_job_gaussian_table.yaml";

}  // namespace

TEST(SessionEval, TheHeadingOffsetConvergesWithinTwentySteps) {
  // A robot whose rigid body is 0.4 rad off: its steps are seen turned by -0.4.
  eval::EpisodeSpec s;
  s.plant = sim::loadPlantConfig(kConfig + "/plant_default.yaml");
  s.plant.session.yaw_offset = 0.4;
  s.strategy.name = "mdp";
  control::loadStrategyParams(kConfig + "/mdp_step.yaml", s.strategy);
  s.strategy.mdp.model_file = kModel;
  s.strategy.mdp.session.enabled = true;
  s.follower.command_period = 0.5;
  s.laps = 0.25;
  s.planner_time = eval::parsePlannerTime("0");
  const control::Path path = control::Path::figureEight(0.3, 0.3);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const eval::EpisodeResult r = eval::runEpisode(s, path, seed);
    ASSERT_GE(r.session.size(), 20u) << "seed " << seed;
    // After its 20th step (and every step from then on in this run).
    for (std::size_t i = 19; i < r.session.size(); ++i) {
      EXPECT_NEAR(r.session[i].rotation, -0.4, 0.05) << "seed " << seed << " step " << i + 1;
    }
    EXPECT_LT(r.session[19].rotation_sd, 0.05);
  }
}

TEST(SessionEval, CalibrationRecoversDrawnOffsetsWithinItsStatedUncertainty) {
  const auto model = planner::loadMotionModel(kModel);
  sim::PlantConfig plant = sim::loadPlantConfig(kConfig + "/plant_default.yaml");
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> offset(-0.6, 0.6);
  const int draws = 10;
  int within_2sd = 0;
  for (int d = 0; d < draws; ++d) {
    plant.session.yaw_offset = offset(rng);
    const planner::BodyCalibration c =
        eval::calibrateOnPlant(plant, *model, static_cast<std::uint64_t>(d + 1));
    EXPECT_LT(c.robot_time, 30.0);
    EXPECT_GT(c.yaw_offset_sd, 0.0);
    EXPECT_LT(c.yaw_offset_sd, 0.05);  // useful: a few degrees at most
    const double error = std::abs(c.yaw_offset - plant.session.yaw_offset);
    EXPECT_LT(error, 3 * c.yaw_offset_sd) << "offset " << plant.session.yaw_offset;
    within_2sd += error <= 2 * c.yaw_offset_sd;
  }
  // A 2-sd interval covers the truth about 95 % of the time: 8 of 10 at least.
  EXPECT_GE(within_2sd, 8);
}

TEST(SessionEval, ACalibratedRunCorrectsThePosesByTheCalibration) {
  eval::EpisodeSpec s;
  s.plant = sim::loadPlantConfig(kConfig + "/plant_default.yaml");
  s.plant.session.yaw_offset = -0.3;
  control::loadStrategyParams(kConfig + "/diff_drive_step.yaml", s.strategy);
  s.follower.command_period = 0.5;
  s.laps = 0.2;
  s.calibration_model = planner::loadMotionModel(kModel);
  const eval::EpisodeResult r = eval::runEpisode(s, control::Path::figureEight(0.3, 0.3), 4);
  EXPECT_NEAR(r.calibration.yaw_offset, -0.3, 3 * r.calibration.yaw_offset_sd);
  // The run's heading error is against the corrected yaw: small, not 0.3.
  EXPECT_LT(r.rms_heading, 0.2);
}
