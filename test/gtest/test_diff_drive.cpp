#include <gtest/gtest.h>

#include "prismbot/control/diff_drive.h"

using namespace prismbot;
using namespace prismbot::control;

namespace {

MotorPwm decide(const DiffDriveParams& p, double cross_track, double heading) {
  DiffDriveStrategy s(p);
  TrackingError e;
  e.cross_track = cross_track;
  e.heading = heading;
  const Path path({{0, 0}, {1, 0}}, false);
  return s.decide(0.0, Pose2D{}, e, path);
}

}  // namespace

TEST(DiffDrive, OnThePathBothMotorsRunNominal) {
  DiffDriveParams p;
  p.pwm_nominal = 22000;
  const MotorPwm m = decide(p, 0.0, 0.0);
  EXPECT_EQ(m.left, 22000u);
  EXPECT_EQ(m.right, 22000u);
}

TEST(DiffDrive, HandComputedSteering) {
  DiffDriveParams p;
  p.pwm_nominal = 20000;
  p.gain = 10000;
  p.scale_factor = 20;
  // 5 mm left of the path, heading straight: e = -20 * 0.005 = -0.1 rad (turn right):
  // left = 20000 + 1000, right = 20000 - 1000.
  MotorPwm m = decide(p, 0.005, 0.0);
  EXPECT_EQ(m.left, 21000u);
  EXPECT_EQ(m.right, 19000u);
  // On the path pointing 0.2 rad right of it: e = +0.2, turn left.
  m = decide(p, 0.0, -0.2);
  EXPECT_EQ(m.left, 18000u);
  EXPECT_EQ(m.right, 22000u);
  // Errors that cancel: left of the path but already turning back.
  m = decide(p, 0.005, -0.1);
  EXPECT_EQ(m.left, 20000u);
  EXPECT_EQ(m.right, 20000u);
}

TEST(DiffDrive, ClampsToTheValidRange) {
  DiffDriveParams p;
  p.pwm_nominal = 25000;
  p.gain = 50000;
  const MotorPwm m = decide(p, 0.0, -1.0);
  EXPECT_EQ(m.left, 0u);
  EXPECT_EQ(m.right, 30000u);
}

TEST(DiffDrive, BadParametersAreNamed) {
  DiffDriveParams p;
  p.gain = -1;
  try {
    DiffDriveStrategy s(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("diff_drive/gain"), std::string::npos);
  }
  p = DiffDriveParams{};
  p.pwm_nominal = 40000;
  EXPECT_THROW(DiffDriveStrategy{p}, std::invalid_argument);
}
