// The mocap nodelet's per-robot statistics, worked by hand.
#include <gtest/gtest.h>

#include "prismbot/mocap/latency_stats.h"

using prismbot::mocap::PoseStreamReport;
using prismbot::mocap::PoseStreamStats;

TEST(PoseStreamStats, MeansMaximaAndRateOverOnePeriodThenANewOne) {
  PoseStreamStats s;
  s.add(10.0, 0.001, 2e-6);
  s.add(10.1, 0.002, 4e-6);
  s.add(10.2, 0.006, 3e-6);
  const PoseStreamReport r = s.report(10.25, 0.5, 0.5);
  EXPECT_DOUBLE_EQ(r.rate_hz, 6.0);  // 3 poses in 0.5 s
  EXPECT_DOUBLE_EQ(r.latency_mean_s, 0.003);
  EXPECT_DOUBLE_EQ(r.latency_max_s, 0.006);
  EXPECT_DOUBLE_EQ(r.handling_mean_s, 3e-6);
  EXPECT_DOUBLE_EQ(r.handling_max_s, 4e-6);
  EXPECT_FALSE(r.stale);
  // The next period starts empty: no poses, and 1 s after the last one it is stale.
  const PoseStreamReport next = s.report(11.25, 1.0, 0.5);
  EXPECT_DOUBLE_EQ(next.rate_hz, 0.0);
  EXPECT_DOUBLE_EQ(next.latency_mean_s, 0.0);
  EXPECT_DOUBLE_EQ(next.latency_max_s, 0.0);
  EXPECT_TRUE(next.stale);
}

TEST(PoseStreamStats, NoPoseEverIsStaleAndTheFirstReportHasNoRate) {
  PoseStreamStats s;
  EXPECT_TRUE(s.report(5.0, 1.0, 0.5).stale);
  s.add(5.1, 0.001, 1e-6);
  EXPECT_DOUBLE_EQ(s.report(5.2, 0.0, 0.5).rate_hz, 0.0);  // no period yet
}
