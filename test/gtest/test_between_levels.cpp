// Planning between a model's levels: against tables whose steps are known
// functions of the command, worked out here, not by the code under test.
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "prismbot/control/mdp_strategy.h"
#include "prismbot/planner/between_levels.h"

using namespace prismbot;
using namespace prismbot::planner;

namespace {

using StepOf = std::function<StepGaussian(const MotorPwm&)>;

// A table over `levels` for `motors` motors whose cells are step(command).
std::shared_ptr<GaussianTableModel> table(const std::vector<double>& levels, int motors,
                                          const StepOf& step, bool record_levels = true) {
  std::vector<GaussianTableModel::Cell> cells;
  for (const MotorPwm& c : levelGrid(levels, motors)) cells.push_back({c, 20, step(c)});
  auto model = std::make_shared<GaussianTableModel>(0.5, "hand.yaml", std::move(cells));
  model->setRobot({"hand", motors});
  if (record_levels) model->setTrainedLevels(levels);
  return model;
}

// A step multilinear in the motors' PWM: interpolation between cells must give
// it back exactly at every command in between.
StepGaussian multilinear(const MotorPwm& c) {
  StepGaussian s;
  double product = 1;
  for (int m = 0; m < c.motors(); ++m) product *= c[m] / 30000.0;
  s.mean = Eigen::Vector3d(1e-3 * c[0] / 30000.0, 2e-3 * c[c.motors() - 1] / 30000.0, product);
  s.stddev = Eigen::Vector3d(1e-4 + 1e-4 * product, 2e-4, 1e-2 * c[0] / 30000.0);
  return s;
}

}  // namespace

TEST(BetweenLevels, AMultilinearTableIsItselfAtEveryCommandBetween) {
  for (int motors : {2, 3}) {
    const auto model = table({0, 10000, 30000}, motors, multilinear);
    const PlannedActions p = betweenLevels(*model, {0, 10000, 30000}, {5000, 20000, 25000}, motors);
    std::size_t expected = 1;
    for (int m = 0; m < motors; ++m) expected *= 6;  // 0, 5000, 10000, 20000, 25000, 30000
    ASSERT_EQ(p.commands.size(), expected);
    ASSERT_EQ(p.steps.size(), expected);
    EXPECT_EQ(p.commands.front(), MotorPwm::zeros(motors));
    for (std::size_t i = 0; i < p.commands.size(); ++i) {
      const StepGaussian truth = multilinear(p.commands[i]);
      EXPECT_LT((p.steps[i].mean - truth.mean).norm(), 1e-12) << p.commands[i].toString();
      EXPECT_LT((p.steps[i].stddev - truth.stddev).norm(), 1e-12) << p.commands[i].toString();
    }
  }
}

TEST(BetweenLevels, OneMovingCellSharesItsStepByTheDistanceToIt) {
  // Only (30000, 30000) moves: 12 mm ahead, spread 1 mm. At (15000, 30000) the
  // robot is half-way from the cell at (0, 30000) to it: 6 mm, spread 0.5 mm;
  // at (15000, 15000) a quarter of the way (the product of the halves).
  const auto model = table({0, 30000}, 2, [](const MotorPwm& c) {
    StepGaussian s;
    if (c[0] == 30000 && c[1] == 30000) s.mean.x() = 0.012, s.stddev.x() = 0.001;
    return s;
  });
  const PlannedActions p = betweenLevels(*model, {0, 30000}, {15000}, 2);
  ASSERT_EQ(p.commands.size(), 9u);
  auto stepAt = [&](unsigned a, unsigned b) {
    for (std::size_t i = 0; i < p.commands.size(); ++i) {
      if (p.commands[i] == MotorPwm({a, b})) return p.steps[i];
    }
    ADD_FAILURE() << a << "/" << b << " not planned";
    return StepGaussian();
  };
  EXPECT_NEAR(stepAt(15000, 30000).mean.x(), 0.006, 1e-15);
  EXPECT_NEAR(stepAt(15000, 30000).stddev.x(), 0.0005, 1e-15);
  EXPECT_NEAR(stepAt(15000, 15000).mean.x(), 0.003, 1e-15);
  EXPECT_NEAR(stepAt(30000, 30000).mean.x(), 0.012, 1e-15);
  EXPECT_EQ(stepAt(0, 15000).mean.norm(), 0.0);
}

TEST(BetweenLevels, ALevelOutsideOrOnTheGridIsNamed) {
  const auto model = table({0, 10000, 30000}, 2, multilinear);
  auto message = [&](const std::vector<double>& between) {
    try {
      betweenLevels(*model, {0, 10000, 30000}, between, 2);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({35000}).find("35000 is not between"), std::string::npos) << message({35000});
  EXPECT_NE(message({0}).find("0 is not between"), std::string::npos) << message({0});
  EXPECT_NE(message({10000}).find("10000 is one of"), std::string::npos) << message({10000});
  EXPECT_NE(message({20000, 20000}).find("20000 is one of the model's levels or given twice"),
            std::string::npos);
}

TEST(BetweenLevels, TheMdpPlansOverTheFinerGridOrSaysWhyNot) {
  control::MdpParams p;
  p.grid.nx = p.grid.ny = 21, p.grid.nh = 36, p.grid.cell = 0.0025, p.horizon = 4;
  p.between_levels = {20000};
  const auto model = table({0, 10000, 30000}, 2, multilinear);
  control::MdpStrategy mdp(p, model);
  EXPECT_EQ(mdp.problem().actions, 16);  // 4 levels a motor
  // A table that does not say which grid it was fitted on has nothing to plan between.
  const auto unrecorded = table({0, 10000, 30000}, 2, multilinear, false);
  try {
    control::MdpStrategy refused(p, unrecorded);
    ADD_FAILURE() << "a model without pwm_levels was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mdp/between_levels: hand.yaml records no grid"),
              std::string::npos)
        << e.what();
  }
  p.between_levels = {40000};
  EXPECT_THROW(control::MdpStrategy(p, model), std::invalid_argument);
}
