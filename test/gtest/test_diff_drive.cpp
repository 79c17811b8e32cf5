#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "prismbot/common/yaml_fields.h"
#include "prismbot/control/diff_drive.h"
#include "prismbot/control/strategy_factory.h"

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
  EXPECT_EQ(m[0], 22000u);
  EXPECT_EQ(m[1], 22000u);
}

TEST(DiffDrive, HandComputedSteering) {
  DiffDriveParams p;
  p.pwm_nominal = 20000;
  p.gain = 10000;
  p.scale_factor = 20;
  // 5 mm left of the path, heading straight: e = -20 * 0.005 = -0.1 rad (turn right):
  // left = 20000 + 1000, right = 20000 - 1000.
  MotorPwm m = decide(p, 0.005, 0.0);
  EXPECT_EQ(m[0], 21000u);
  EXPECT_EQ(m[1], 19000u);
  // On the path pointing 0.2 rad right of it: e = +0.2, turn left.
  m = decide(p, 0.0, -0.2);
  EXPECT_EQ(m[0], 18000u);
  EXPECT_EQ(m[1], 22000u);
  // Errors that cancel: left of the path but already turning back.
  m = decide(p, 0.005, -0.1);
  EXPECT_EQ(m[0], 20000u);
  EXPECT_EQ(m[1], 20000u);
}

TEST(DiffDrive, ANegativeSteerSignSwapsTheSides) {
  // The same errors as above with the motors' sides swapped: 5 mm left of the
  // path, heading straight, the first motor (now on the right) slows.
  DiffDriveParams p;
  p.pwm_nominal = 20000;
  p.gain = 10000;
  p.scale_factor = 20;
  p.steer_sign = -1;
  const MotorPwm m = decide(p, 0.005, 0.0);
  EXPECT_EQ(m[0], 19000u);
  EXPECT_EQ(m[1], 21000u);
  p.steer_sign = 0.5;
  try {
    DiffDriveStrategy s(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("diff_drive/steer_sign"), std::string::npos);
  }
}

TEST(DiffDrive, ClampsToTheValidRange) {
  DiffDriveParams p;
  p.pwm_nominal = 25000;
  p.gain = 50000;
  const MotorPwm m = decide(p, 0.0, -1.0);
  EXPECT_EQ(m[0], 0u);
  EXPECT_EQ(m[1], 30000u);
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

namespace {

// A parameter file written for the test, and what loading it for `controller` says.
std::string loadError(const std::string& name, const std::string& text,
                      const std::string& controller = "diff_drive") {
  const std::string file = ::testing::TempDir() + name;
  std::ofstream out(file);
  out << text;
  out.close();
  if (!out) return "cannot write " + file;
  prismbot::control::StrategyConfig c;
  c.name = controller;
  try {
    prismbot::control::loadStrategyParams(file, c);
  } catch (const prismbot::YamlError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// The examples: `gian:` ran the built-in gain; the MDP's file with the
// differential drive ran on defaults. Both now fail, naming what is wrong.
TEST(StrategyParams, AMisspeltKeyOrAMissingSectionIsAnError) {
  std::string e = loadError("gian.yaml", "diff_drive:\n  pwm_nominal: 22000\n  gian: 224000\n");
  EXPECT_NE(e.find("gian.yaml: diff_drive.gian: unknown key (did you mean 'gain'?)"),
            std::string::npos)
      << e;
  e = loadError("mdp_only.yaml", "mdp:\n  w1: 300\n");
  EXPECT_NE(e.find("has no 'diff_drive:' section"), std::string::npos) << e;
  e = loadError("section.yaml", "diff_driv:\n  gain: 1\n");
  EXPECT_NE(e.find("diff_driv: unknown key (did you mean 'diff_drive'?)"), std::string::npos) << e;
  EXPECT_EQ(loadError("good.yaml", "diff_drive:\n  gain: 1000\n"), "");
}

TEST(StrategyParams, EveryShippedParameterFileHasOnlyKnownKeys) {
  for (const auto& [file, controller] :
       std::vector<std::pair<std::string, std::string>>{{"diff_drive", "diff_drive"},
                                                        {"diff_drive_step", "diff_drive"},
                                                        {"mdp", "mdp"},
                                                        {"mdp_step", "mdp"},
                                                        {"mdp_step_learn", "mdp"}}) {
    prismbot::control::StrategyConfig c;
    c.name = controller;
    EXPECT_NO_THROW(
        prismbot::control::loadStrategyParams(PRISMBOT_CONFIG_DIR "/" + file + ".yaml", c))
        << file;
  }
}

TEST(DiffDrive, OnARobotOfFourMotorsItsTwoSidesAreTheAssignedMotors) {
  DiffDriveParams p;
  p.motors = 4;
  p.left_motor = 3;
  p.right_motor = 1;
  p.pwm_nominal = 20000;
  p.gain = 10000;
  p.scale_factor = 20;
  // As HandComputedSteering: 5 mm left of the path, e = -0.1 rad: left 21000, right 19000.
  const MotorPwm m = decide(p, 0.005, 0.0);
  EXPECT_EQ(m, (MotorPwm{0, 19000, 0, 21000}));
  p.right_motor = 3;
  EXPECT_THROW(DiffDriveStrategy{p}, std::invalid_argument);  // both sides on one motor
  p.right_motor = 4;
  EXPECT_THROW(DiffDriveStrategy{p}, std::invalid_argument);  // no such motor
}

// A live retune: the next command follows the new gains (the hand-computed
// case above at twice the gain), a bad set is refused by name and the running
// gains stay, and the motor sides cannot be changed by it.
TEST(DiffDrive, RetunedGainsReachTheNextCommand) {
  DiffDriveParams p;
  p.pwm_nominal = 20000, p.gain = 10000, p.scale_factor = 20;
  DiffDriveStrategy s(p);
  TrackingError e;
  e.cross_track = 0.005;  // e = -0.1 rad
  const Path path({{0, 0}, {1, 0}}, false);
  DiffDriveParams q = p;
  q.gain = 20000;
  q.left_motor = 1, q.right_motor = 0;  // ignored: the robot's sides are not a gain
  s.setParams(q);
  MotorPwm m = s.decide(0.0, Pose2D{}, e, path);
  EXPECT_EQ(m[0], 22000u);
  EXPECT_EQ(m[1], 18000u);
  DiffDriveParams bad = s.params();
  bad.pwm_nominal = 40000;  // above pwm_max
  try {
    s.setParams(bad);
    ADD_FAILURE() << "a nominal PWM above pwm_max was taken";
  } catch (const std::invalid_argument& x) {
    EXPECT_NE(std::string(x.what()).find("diff_drive/pwm_nominal"), std::string::npos) << x.what();
  }
  m = s.decide(0.0, Pose2D{}, e, path);
  EXPECT_EQ(m[0], 22000u);
  EXPECT_EQ(m[1], 18000u);
}
