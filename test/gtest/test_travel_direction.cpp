#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "prismbot/common/travel_direction.h"

using prismbot::travelDirection;

// A robot whose fastest step is a spin (a four-motor robot's: 0.36 rad, sliding
// 40 degrees off) goes straight where its longest straight step goes.
TEST(TravelDirection, TheLongestStraightStepNotTheFastestSpin) {
  const std::vector<Eigen::Vector3d> steps = {
      {0.0248, -0.0205, 0.36}, {0.010, 0.010, 0.05}, {0.0, 0.016, 0.149}, {0.0, 0.0, 0.0}};
  EXPECT_NEAR(travelDirection(steps), M_PI / 2, 1e-12);  // 0.149 < 0.15: straight
}

TEST(TravelDirection, TheFastestWhenNoStepIsStraightAndZeroWithoutSteps) {
  EXPECT_NEAR(travelDirection({{0.01, -0.01, 0.3}, {0.0, 0.02, -0.4}}), M_PI / 2, 1e-12);
  EXPECT_EQ(travelDirection({}), 0.0);
  EXPECT_EQ(travelDirection({{0.0, 0.0, 0.0}}), 0.0);
}
