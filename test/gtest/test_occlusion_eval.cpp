// Occlusions in the batch evaluator, and the estimator between the motion
// capture and the follower (eval/occlusions.h, EpisodeSpec::estimator). The
// expectations are the rules themselves: one occlusion in each interval, a
// pose older than stale_timeout stops the motors until the next one arrives,
// and an estimate past max_position_sd is not taken.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "eval_spec.h"
#include "prismbot/planner/motion_model.h"

using namespace prismbot;

namespace {

eval::EpisodeSpec spec() { return test::baselineSpec(0.4); }

eval::EstimatorUse estimator() {
  return eval::defaultEstimatorUse(planner::loadMotionModel(
      std::string(PRISMBOT_CONFIG_DIR) + "/models/main_job_gaussian_table.yaml"));
}

}  // namespace

TEST(Occlusions, OneOfTheGivenLengthInEachIntervalWithTrackingBetween) {
  eval::OcclusionSpec o;
  o.duration = 1.0;
  o.interval = 4.0;
  const auto w = eval::occlusionWindows(o, 100.0, 3);
  ASSERT_GE(w.size(), 24u);
  ASSERT_LE(w.size(), 25u);
  for (std::size_t i = 0; i < w.size(); ++i) {
    EXPECT_NEAR(w[i].second - w[i].first, 1.0, 1e-12);
    EXPECT_GE(w[i].first, 4.0 * static_cast<double>(i) + 0.5);
    EXPECT_LE(w[i].second, 4.0 * static_cast<double>(i + 1) - 0.5 + 1e-12);
    EXPECT_LE(w[i].second, 100.0);
  }
  EXPECT_EQ(eval::occlusionWindows(o, 100.0, 3), w);
  EXPECT_NE(eval::occlusionWindows(o, 100.0, 4), w);
  o.duration = 0;
  EXPECT_TRUE(eval::occlusionWindows(o, 100.0, 3).empty());
}

TEST(Occlusions, ALengthThatLeavesNoTrackingIsNamed) {
  eval::OcclusionSpec o;
  o.duration = 4.5;
  o.interval = 5.0;
  try {
    eval::validate(o);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("occlusion interval"), std::string::npos);
  }
  o.duration = -1;
  EXPECT_THROW(eval::validate(o), std::invalid_argument);
}

TEST(Occlusions, OnMotionCaptureEachOneLongerThanTheStaleTimeoutIsAStop) {
  const control::Path path = control::Path::figureEight(0.3, 0.3);
  eval::EpisodeSpec s = spec();
  s.occlusion.duration = 1.0;
  s.occlusion.interval = 4.0;
  const eval::EpisodeResult r = eval::runEpisode(s, path, 2);
  ASSERT_GE(r.occlusions, 3);
  EXPECT_EQ(r.stops, r.occlusions);
  // Each stop lasts from stale_timeout after the last pose's exposure until
  // the first pose after the occlusion arrives (the mocap's latency later),
  // counted at the staleness check's period.
  const double stale = s.follower.stale_timeout, tick = s.tick_period;
  EXPECT_GE(r.stopped_time, r.occlusions * (1.0 - stale - 2 * tick));
  EXPECT_LE(r.stopped_time, r.occlusions * (1.0 - stale + s.plant.latency.mocap + 2 * tick));

  s.occlusion.duration = 0.5 * stale;  // shorter than the stale rule: never a stop
  const eval::EpisodeResult brief = eval::runEpisode(s, path, 2);
  EXPECT_GE(brief.occlusions, 3);
  EXPECT_EQ(brief.stops, 0);
}

TEST(Occlusions, TheEstimatorDrivesThroughThemAndStopsPastItsBound) {
  const control::Path path = control::Path::figureEight(0.3, 0.3);
  eval::EpisodeSpec s = spec();
  s.occlusion.duration = 1.0;
  s.occlusion.interval = 4.0;
  s.estimator = estimator();
  const eval::EpisodeResult r = eval::runEpisode(s, path, 2);
  ASSERT_GE(r.occlusions, 3);
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.stops, 0);
  EXPECT_EQ(r.estimates_refused, 0u);
  // Driven on the model's step through a second, the robot stays near the
  // path: the true pose's error is the unoccluded run's, give or take.
  eval::EpisodeSpec clear = spec();
  const eval::EpisodeResult c = eval::runEpisode(clear, path, 2);
  EXPECT_LT(r.rms_true_cross_track, 1.5 * c.rms_true_cross_track + 0.0005);

  // A bound tighter than a second's drift: each occlusion ends in a stop.
  s.estimator->max_position_sd = 0.0005;
  const eval::EpisodeResult tight = eval::runEpisode(s, path, 2);
  EXPECT_EQ(tight.stops, tight.occlusions);
  EXPECT_GT(tight.estimates_refused, 0u);
}

TEST(Occlusions, TheTruePosesErrorIsTheMeasuredOnesWithoutOcclusion) {
  // The motion capture's jitter (0.02 mm) and calibration (a fraction of a
  // millimetre) are all that separate the two when every pose is seen.
  const control::Path path = control::Path::figureEight(0.3, 0.3);
  const eval::EpisodeResult r = eval::runEpisode(spec(), path, 5);
  EXPECT_NEAR(r.rms_true_cross_track, r.rms_cross_track,
              0.3 * r.rms_cross_track + spec().plant.mocap.calibration_error);
  EXPECT_EQ(r.occlusions, 0);
  EXPECT_EQ(r.stops, 0);
}
