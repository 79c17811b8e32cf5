// The contact monitor against geometry worked out by hand: two discs of 0.03 m
// and 0.02 m radius, one still at the origin, the other moving along y = 0.04
// at 0.1 m/s from x = -0.2. Their centres are sqrt(x^2 + 0.04^2) apart, so
// they touch (0.05 m) when |x| < 0.03, from t = 1.7 s to t = 2.3 s, and come
// closest (0.04 m, clearance -0.01 m) at t = 2 s.
#include <gtest/gtest.h>

#include <cmath>

#include "prismbot/sim/contacts.h"

namespace prismbot {
namespace sim {
namespace {

TEST(ContactMonitor, PassingDiscsTouchOnceAndComeClosestAbeam) {
  ContactMonitor m({0.03, 0.02, 0.03});
  for (int k = 0; k <= 400; ++k) {
    const double t = 0.01 * k;
    const double x = -0.2 + 0.1 * t;
    // The third robot stays 1 m away from both.
    m.update(t, {Eigen::Vector2d(0, 0), Eigen::Vector2d(x, 0.04), Eigen::Vector2d(0, 1.0)});
  }
  ASSERT_EQ(m.contacts().size(), 1u);
  EXPECT_EQ(m.contacts()[0].a, 0u);
  EXPECT_EQ(m.contacts()[0].b, 1u);
  EXPECT_NEAR(m.contacts()[0].t, 1.71, 1e-9);  // the first sample with |x| < 0.03
  EXPECT_LT(m.contacts()[0].distance, 0.05);
  // 1.71 .. 2.31, sampled every 0.01 s: the contact lasts until the discs part
  // by kParted (1 mm), at sqrt(0.051^2 - 0.04^2) = 0.0316 m, t = 2.316 s.
  EXPECT_NEAR(m.contactSeconds(), 0.60, 1e-6);
  const PairApproach c = m.closest();
  EXPECT_EQ(c.a, 0u);
  EXPECT_EQ(c.b, 1u);
  EXPECT_NEAR(c.distance, 0.04, 1e-9);
  EXPECT_NEAR(c.clearance, -0.01, 1e-9);
  EXPECT_NEAR(c.t, 2.0, 1e-9);
  ASSERT_EQ(m.approaches().size(), 3u);  // pairs (0,1), (0,2), (1,2)
  EXPECT_NEAR(m.approaches()[1].distance, 1.0, 1e-12);
  EXPECT_NEAR(m.approaches()[2].distance, 0.96, 1e-9);  // abeam too, at t = 2 s
}

TEST(ContactMonitor, RefusesBadInput) {
  EXPECT_THROW(ContactMonitor({0.03, 0.0}), std::invalid_argument);
  ContactMonitor m({0.03, 0.03});
  EXPECT_THROW(m.update(0, {Eigen::Vector2d(0, 0)}), std::invalid_argument);
}

// Two discs of 0.03 m at 0.05 m apart along a 3-4-5 line overlap by 0.01 m:
// each goes 0.005 m back along that line; a third far away does not move.
TEST(PushApart, OverlappingDiscsPartByHalfTheOverlapEachAlongTheirLine) {
  const std::vector<Eigen::Vector2d> p = {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.03, 0.04),
                                          Eigen::Vector2d(1, 1)};
  const std::vector<Eigen::Vector2d> d = pushApart(p, {0.03, 0.03, 0.03});
  EXPECT_NEAR(d[0].x(), -0.005 * 0.6, 1e-12);
  EXPECT_NEAR(d[0].y(), -0.005 * 0.8, 1e-12);
  EXPECT_NEAR(d[1].x(), 0.005 * 0.6, 1e-12);
  EXPECT_NEAR(d[1].y(), 0.005 * 0.8, 1e-12);
  EXPECT_TRUE(d[2].isZero());
  // Moved, they just touch.
  EXPECT_NEAR(((p[1] + d[1]) - (p[0] + d[0])).norm(), 0.06, 1e-12);
}

TEST(PushApart, DiscsThatDoNotOverlapStay) {
  const std::vector<Eigen::Vector2d> d =
      pushApart({Eigen::Vector2d(0, 0), Eigen::Vector2d(0.0601, 0)}, {0.03, 0.03});
  EXPECT_TRUE(d[0].isZero());
  EXPECT_TRUE(d[1].isZero());
  EXPECT_THROW(pushApart({Eigen::Vector2d(0, 0)}, {0.03, 0.03}), std::invalid_argument);
}

}  // namespace
}  // namespace sim
}  // namespace prismbot
