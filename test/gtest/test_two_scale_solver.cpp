// The two-scale solve: exact where it must be (no coarse stages; a coarse
// grid that is the fine grid), and, with a really coarser grid for the far
// steps, a first action whose cost under the exact solve is within a small
// regret of the optimum, on the thesis' own table and a path cost.
#include <gtest/gtest.h>

#include <random>

#include "grid_reference.h"
#include "prismbot/planner/two_scale_solver.h"

using namespace prismbot;
using namespace prismbot::planner;

namespace {

std::vector<StepGaussian> thesisSteps() {
  const auto model = loadMotionModel(std::string(PRISMBOT_CONFIG_DIR) +
                                     "/models/recovered_table_5_1_gaussian_table.yaml");
  std::vector<StepGaussian> steps;
  for (const MotorPwm& a : model->measuredPairs()) steps.push_back(model->predict(a));
  return steps;
}

// The planner's problem on the shipped grid (config/mdp.yaml): a circle of
// radius 8 cm through the window, cost w1 |distance| + |heading error| (the
// thesis' form, computed here from the circle, not by the controller), action
// cost exp(w2 / (left + right)).
GridProblem circleProblem(const std::vector<StepGaussian>& steps, int nh) {
  GridProblem p;
  p.grid.nx = 41, p.grid.ny = 41, p.grid.nh = nh, p.grid.cell = 0.0025;
  p.actions = static_cast<int>(steps.size());
  p.stencils = buildSeparableStencils(p.grid, steps);
  const double cx = 0.0, cy = -0.03, radius = 0.08;  // window centre at (0.05, 0.05)
  for (int ih = 0; ih < p.grid.nh; ++ih) {
    for (int iy = 0; iy < p.grid.ny; ++iy) {
      for (int ix = 0; ix < p.grid.nx; ++ix) {
        const double x = ix * p.grid.cell, y = iy * p.grid.cell;
        const double d = std::hypot(x - cx, y - cy) - radius;
        const double tangent = std::atan2(y - cy, x - cx) + M_PI / 2;  // counter-clockwise
        p.state_cost.push_back(300.0 * std::abs(d) +
                               std::abs(wrapAngle(p.grid.headingOf(ih) - tangent)));
      }
    }
  }
  const auto model = loadMotionModel(std::string(PRISMBOT_CONFIG_DIR) +
                                     "/models/recovered_table_5_1_gaussian_table.yaml");
  for (const MotorPwm& a : model->measuredPairs()) {
    const double sum = a.total();
    p.action_cost.push_back(sum > 0 ? std::exp(std::min(30000.0 / sum, 50.0)) : std::exp(50.0));
  }
  return p;
}

}  // namespace

TEST(TwoScaleSolver, WithoutCoarseStagesItIsTheExactSolve) {
  const auto steps = thesisSteps();
  const GridProblem p = circleProblem(steps, 36);
  GridSolver exact(p);
  TwoScaleSolver two(p, steps, CoarseStages{});
  const int start = p.grid.index(20, 20, 9);
  exact.solveFrom(start, 1);
  two.solveFrom(start, 1);
  EXPECT_EQ(two.value()[start], exact.value()[start]);
  EXPECT_EQ(two.firstAction(start), exact.firstAction(start));
}

TEST(TwoScaleSolver, ACoarseGridAsFineAsTheGridGivesTheExactSolve) {
  // Factors 1: the "coarse" grid is the fine one and the interpolation hits
  // its nodes, so the split horizon must give the whole horizon's answer:
  // this checks the terminal handed over, its reach and the stage lookup.
  const auto steps = thesisSteps();
  const GridProblem p = circleProblem(steps, 36);
  GridSolver exact(p);
  exact.solve();
  for (int from : {1, 3, 9}) {
    TwoScaleSolver two(p, steps, CoarseStages{from, 1, 1});
    for (const int start : {p.grid.index(20, 20, 9), p.grid.index(3, 35, 30)}) {
      two.solveFrom(start, 1);
      EXPECT_NEAR(two.value()[start], exact.value()[start], 2e-6 * exact.value()[start])
          << "from " << from;
      EXPECT_EQ(two.firstAction(start), exact.firstAction(start)) << "from " << from;
      // Every stage's action along the start's row agrees, coarse stages too.
      for (int k = 0; k < p.horizon; ++k) {
        EXPECT_EQ(two.action(k, start), exact.action(k, start)) << "stage " << k;
      }
    }
    two.solve();
    for (int s = 0; s < p.grid.states(); s += 97) {
      EXPECT_NEAR(two.value()[s], exact.value()[s], 2e-6 * exact.value()[s]) << "state " << s;
    }
  }
}

TEST(TwoScaleSolver, CoarseFarStepsCostLittleUnderTheExactSolve) {
  // The shipped split (config/mdp.yaml: from 3, cells and bins twice as
  // large) on 30 random starts near the circle: the first action it takes,
  // costed by the exact solve (the generic solver on the spelled-out MDP), is
  // optimal or within 0.5 % of the optimal cost-to-go, 0.1 % on average.
  const auto steps = thesisSteps();
  for (int nh : {36, 72}) {
    const GridProblem p = circleProblem(steps, nh);
    const SparseMdp m = spellOut(p);
    const MdpSolution after =
        backwardInduction(m, p.horizon - 1, p.discount, Eigen::VectorXd::Zero(m.states));
    const MdpSolution best =
        backwardInduction(m, p.horizon, p.discount, Eigen::VectorXd::Zero(m.states));
    TwoScaleSolver two(p, steps, CoarseStages{3, 2, 2});
    GridSolver exact(p);
    std::mt19937 rng(nh);
    std::uniform_int_distribution<int> cell(8, 32), heading(0, nh - 1);
    double regret_sum = 0, regret_max = 0;
    int same = 0;
    const int starts = 30;
    for (int i = 0; i < starts; ++i) {
      const int start = p.grid.index(cell(rng), cell(rng), heading(rng));
      two.solveFrom(start);
      exact.solveFrom(start);
      const double v = best.value[start];
      const double regret =
          (firstActionCost(m, after.value, p.discount, start, two.firstAction(start)) - v) / v;
      EXPECT_GE(regret, -1e-9);
      regret_sum += regret, regret_max = std::max(regret_max, regret);
      same += two.firstAction(start) == exact.firstAction(start);
      // The coarse steps change the cost-to-go (their cells spread a step
      // wider), not its scale: measured up to 8 %.
      EXPECT_NEAR(two.value()[start], v, 0.10 * v) << "start " << start;
    }
    EXPECT_LE(regret_max, 0.005) << nh << " headings";
    EXPECT_LE(regret_sum / starts, 0.001) << nh << " headings";
    EXPECT_GE(same, starts * 3 / 4) << nh << " headings: the same first action as the exact solve";
    // Fewer backups: the point of it.
    EXPECT_LT(two.backups() * 2, exact.backups()) << nh << " headings";
  }
}

TEST(TwoScaleSolver, BadSplitsAreRefusedByName) {
  const auto steps = thesisSteps();
  const GridProblem p = circleProblem(steps, 36);
  auto message = [&](CoarseStages c) {
    try {
      TwoScaleSolver two(p, steps, c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({10, 2, 2}).find("coarse_from"), std::string::npos);  // horizon 10
  EXPECT_NE(message({3, 2, 5}).find("coarse_heading_factor"), std::string::npos);
  EXPECT_NE(message({3, 0, 1}).find("coarse_cell_factor"), std::string::npos);
  EXPECT_NE(message({3, 30, 1}).find("coarse_cell_factor"), std::string::npos);
  EXPECT_EQ(message({3, 2, 2}), "accepted");
}
