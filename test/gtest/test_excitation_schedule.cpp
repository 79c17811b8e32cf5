// The collection's schedule on a robot stood in for by a kinematic model of
// its own (not the simulator): each pair moves it forward by the sum of its
// PWM and turns it by their difference, with the sign of the thesis robot or
// of one whose wires are crossed. Steering back by the steps seen keeps
// either inside the tracked area and finishes the schedule; the thesis'
// differential-drive return does that for the thesis robot only.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <vector>

#include "prismbot/collect/command_list.h"
#include "prismbot/collect/excitation_schedule.h"

using namespace prismbot;
using namespace prismbot::collect;

namespace {

struct Outcome {
  bool finished = false;
  std::size_t returns = 0;
  double worst_outside = 0.0;  // m beyond the tracked area's edge, at worst
};

// turn_sign +1: the right motor faster turns left (the thesis robot); -1: crossed wires.
// travel: rad between the body's x axis and where it goes (motors pushing it sideways).
Outcome run(const std::string& mode, double turn_sign, double travel = 0.0) {
  ExcitationParams p;
  p.return_mode = mode;
  p.repeats = 20;
  ExcitationSchedule s(p);
  Pose2D pose{0.0, 0.0, 0.3};
  Outcome o;
  for (int k = 0; k < 20000 && !s.done(); ++k) {
    const ExcitationStep st = s.next(pose);
    // Below 12000 a motor does nothing; above, 20 mm per step at 30000 each.
    auto drive = [](unsigned u) { return std::max(0.0, (u - 12000.0) / 18000.0); };
    const double l = drive(st.pwm[0]), r = drive(st.pwm[1]);
    const double forward = 0.010 * (l + r), turn = turn_sign * 0.24 * (r - l);
    const double heading = pose.yaw + travel + 0.5 * turn;
    pose.x += forward * std::cos(heading);
    pose.y += forward * std::sin(heading);
    pose.yaw = wrapAngle(pose.yaw + turn);
    const TrackedArea& a = p.area;
    o.worst_outside = std::max(
        {o.worst_outside, a.x_min - pose.x, pose.x - a.x_max, a.y_min - pose.y, pose.y - a.y_max});
  }
  o.finished = s.done();
  o.returns = s.returnSteps();
  return o;
}

}  // namespace

TEST(ExcitationSchedule, StepsSeenBringAnyRobotBack) {
  for (double sign : {1.0, -1.0}) {
    const Outcome o = run("seen", sign);
    EXPECT_TRUE(o.finished) << "turn sign " << sign;
    EXPECT_LT(o.returns, 320u) << "turn sign " << sign;  // fewer returns than usable steps
    EXPECT_LE(o.worst_outside, 0.0) << "turn sign " << sign;
  }
}

// A robot that travels 60 degrees off its axis (the staggered robot's 55): the
// return faces the centre by where the robot goes, not by its x axis, so it
// still needs fewer returns than usable steps.
TEST(ExcitationSchedule, StepsSeenBringASidewaysTravellingRobotBack) {
  for (double travel : {1.05, -1.05}) {
    const Outcome o = run("seen", 1.0, travel);
    EXPECT_TRUE(o.finished) << "travel " << travel;
    EXPECT_LT(o.returns, 320u) << "travel " << travel;
    EXPECT_LE(o.worst_outside, 0.0) << "travel " << travel;
  }
}

TEST(ExcitationSchedule, TheDifferentialDriveReturnFailsWithCrossedWires) {
  const Outcome thesis = run("steer", 1.0);
  EXPECT_TRUE(thesis.finished);
  EXPECT_LE(thesis.worst_outside, 0.0);
  const Outcome crossed = run("steer", -1.0);
  EXPECT_TRUE(!crossed.finished || crossed.worst_outside > 0.0 || crossed.returns > 1000u);
}

TEST(ExcitationSchedule, AnUnknownReturnModeIsNamed) {
  ExcitationParams p;
  p.return_mode = "hope";
  try {
    ExcitationSchedule s(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("return_mode"), std::string::npos);
  }
}

TEST(ExcitationSchedule, ARobotOfMMotorsGetsEveryCommandOfTheGridRepeatsTimes) {
  for (int motors : {2, 3, 4}) {
    ExcitationParams p;
    p.motors = motors;
    p.return_mode = "seen";
    p.repeats = 2;
    p.levels = {0, 15000, 30000};
    ExcitationSchedule s(p);
    const std::size_t cells = motors == 2 ? 9 : motors == 3 ? 27 : 81;  // 3^motors
    ASSERT_EQ(s.commands(), cells);
    // The grid's order: motor 0 the slowest to change (two motors: left * n + right).
    EXPECT_EQ(s.commandPwm(1)[motors - 1], 15000u);
    for (int m = 0; m < motors; ++m) EXPECT_EQ(s.commandPwm(cells - 1)[m], 30000u);
    std::map<std::vector<unsigned>, int> sent;
    Pose2D centre{0, 0, 0};  // the robot never moves: no returns
    while (!s.done()) {
      const ExcitationStep st = s.next(centre);
      ASSERT_EQ(st.pwm.motors(), motors);
      ASSERT_TRUE(st.usable);
      ++sent[std::vector<unsigned>(st.pwm.begin(), st.pwm.end())];
    }
    EXPECT_EQ(sent.size(), cells);
    for (const auto& [pwm, n] : sent) EXPECT_EQ(n, 2);
    EXPECT_EQ(s.next(centre).pwm, MotorPwm::zeros(motors));  // done: stopped
  }
}

TEST(ExcitationSchedule, OnlyTwoMotorsHaveASideToSteerBy) {
  ExcitationParams p;
  p.motors = 3;
  p.return_mode = "steer";
  try {
    ExcitationSchedule s(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("return_mode: steer drives a left and a right motor"),
              std::string::npos)
        << e.what();
  }
}

TEST(ExcitationSchedule, DelayProbesFollowTheDesignStillThenFullSpeedAndNeverForTheTable) {
  // The probes' contract (ExcitationParams::delay_probes): after every usable
  // step of the design, N pairs of a still step and one with every motor at
  // the top level, in that order, each marked a probe and not usable; a
  // return in between starts the probe again from still. A robot standing in
  // the middle never returns, one at the edge always does first.
  ExcitationParams p;
  p.repeats = 2;
  p.levels = {0, 15000, 25000};
  p.delay_probes = 4;
  ExcitationSchedule s(p);
  const Pose2D middle{0.0, 0.0, 0.0}, edge{p.area.x_max, 0.0, 0.0};
  std::size_t design = 0;
  while (s.usableSteps() < s.totalUsableSteps()) {
    EXPECT_FALSE(s.next(middle).probe);
    ++design;
  }
  EXPECT_EQ(design, 9u * 2u);
  EXPECT_FALSE(s.done());
  std::vector<ExcitationStep> probes;
  // One probe's still step, then a return cuts it: the next probe step is still again.
  probes.push_back(s.next(middle));
  const ExcitationStep back = s.next(edge);
  EXPECT_FALSE(back.probe);
  EXPECT_FALSE(back.usable);
  while (!s.done()) probes.push_back(s.next(middle));
  ASSERT_EQ(probes.size(), 1u + 2u * 4u);
  for (std::size_t i = 0; i < probes.size(); ++i) {
    EXPECT_TRUE(probes[i].probe) << i;
    EXPECT_FALSE(probes[i].usable) << i;
    const bool still = i == 0 || (i - 1) % 2 == 0;
    for (int m = 0; m < 2; ++m) EXPECT_EQ(probes[i].pwm[m], still ? 0u : 25000u) << i;
  }
  EXPECT_EQ(s.probeSteps(), probes.size());
  EXPECT_DOUBLE_EQ(s.plannedDuration(), (18 + 8) * p.step);
  // Done: zeros, neither usable nor a probe.
  const ExcitationStep after = s.next(middle);
  EXPECT_FALSE(after.probe);
  EXPECT_EQ(after.pwm[0], 0u);
  p.delay_probes = -1;
  EXPECT_THROW(ExcitationSchedule{p}, std::invalid_argument);
}

TEST(CommandList, ADesignsCommandsAreSentRepeatsTimesEachAndBadLinesNamed) {
  const std::string path = ::testing::TempDir() + "design.txt";
  std::ofstream(path)
      << "# front left back right\n1000, 2000, 3000, 4000\n\n30000 0 0 30000  # x\n";
  const std::vector<MotorPwm> commands = loadCommandList(path);
  ASSERT_EQ(commands.size(), 2u);
  EXPECT_EQ(commands[0], (MotorPwm{1000, 2000, 3000, 4000}));
  EXPECT_EQ(commands[1], (MotorPwm{30000, 0, 0, 30000}));
  ExcitationParams p;
  p.motors = 4;
  p.return_mode = "seen";
  p.repeats = 3;
  p.commands = commands;
  ExcitationSchedule s(p);
  EXPECT_EQ(s.commands(), 2u);
  std::map<std::vector<unsigned>, int> sent;
  while (!s.done()) {
    const ExcitationStep st = s.next(Pose2D{});
    ++sent[std::vector<unsigned>(st.pwm.begin(), st.pwm.end())];
  }
  EXPECT_EQ(sent.size(), 2u);
  for (const auto& [pwm, n] : sent) EXPECT_EQ(n, 3);
  p.motors = 3;  // the design is not this robot's
  EXPECT_THROW(ExcitationSchedule{p}, std::invalid_argument);

  auto error = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      loadCommandList(path);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("1000 2000\n1000 2000 3000\n").find("design.txt line 2: 3 values"),
            std::string::npos);
  EXPECT_NE(error("1000 70000\n").find("line 1: '70000' is not a PWM"), std::string::npos);
  EXPECT_NE(error("1000 x2\n").find("'x2' is not a PWM"), std::string::npos);
  EXPECT_NE(error("# nothing\n").find("no commands"), std::string::npos);
  EXPECT_NE(error("5\n").find("1 values"), std::string::npos);
}
