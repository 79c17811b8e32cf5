// The planner's transitions conserve mass and keep the step's mean; the fast
// grid solver equals the generic solver (itself checked by brute force).
#include <gtest/gtest.h>

#include <random>

#include "grid_reference.h"
#include "mdp_solver.h"
#include "prismbot/planner/grid_solver.h"

using namespace prismbot;
using namespace prismbot::planner;

namespace {

std::vector<StepGaussian> someActions() {
  // Steps like Table 5.1's: forward, turning left, turning right, standing.
  std::vector<StepGaussian> a(4);
  a[0].mean = {0.0215, -0.0012, 0.05}, a[0].stddev = {0.0014, 0.0007, 0.02};
  a[1].mean = {0.0113, 0.0026, 0.235}, a[1].stddev = {0.0009, 0.0006, 0.023};
  a[2].mean = {0.0115, 0.0005, -0.239}, a[2].stddev = {0.0007, 0.0005, 0.04};
  a[3].mean = {0.0, 0.0, 0.0}, a[3].stddev = {4e-5, 4e-5, 0.002};
  return a;
}

}  // namespace

TEST(MdpGrid, EachStencilHasUnitMassAndTheStepsMean) {
  GridSpec g;
  const auto actions = someActions();
  const Stencils st = buildStencils(g, actions);
  for (int ih = 0; ih < g.nh; ++ih) {
    const double c = std::cos(g.headingOf(ih)), s = std::sin(g.headingOf(ih));
    for (std::size_t a = 0; a < actions.size(); ++a) {
      double mass = 0, mx = 0, my = 0, mh = 0;
      for (const StencilEntry& e : st[ih * actions.size() + a]) {
        EXPECT_GT(e.p, 0.0);
        mass += e.p;
        mx += e.p * e.dx * g.cell;
        my += e.p * e.dy * g.cell;
        mh += e.p * e.dh * g.headingBin();
      }
      const Eigen::Vector3d m = actions[a].mean;
      EXPECT_NEAR(mass, 1.0, 1e-12);
      EXPECT_NEAR(mx, c * m.x() - s * m.y(), 1e-12);
      EXPECT_NEAR(my, s * m.x() + c * m.y(), 1e-12);
      EXPECT_NEAR(mh, m.z(), 1e-12);
    }
  }
}

TEST(MdpGrid, StencilSpreadFollowsTheGaussian) {
  GridSpec g;
  g.cell = 0.0005;  // fine cells, so the splitting adds little spread of its own
  std::vector<StepGaussian> a(1);
  a[0].mean = {0.01, 0.0, 0.0};
  a[0].stddev = {0.002, 0.001, 0.0};
  const Stencils st = buildStencils(g, a);
  const int ih = g.nh / 2;  // heading bin centred at +5 degrees
  const double c = std::cos(g.headingOf(ih)), s = std::sin(g.headingOf(ih));
  double mx = 0, vx = 0;
  for (const StencilEntry& e : st[ih]) mx += e.p * e.dx * g.cell;
  for (const StencilEntry& e : st[ih]) vx += e.p * std::pow(e.dx * g.cell - mx, 2);
  // World x variance of the rotated Gaussian plus at most a quarter cell^2 from the splits.
  const double expected = c * c * 0.002 * 0.002 + s * s * 0.001 * 0.001;
  EXPECT_NEAR(vx, expected, 0.25 * g.cell * g.cell);
}

TEST(MdpGrid, EdgeSuccessorsAreClampedIntoTheGrid) {
  GridSpec g;
  g.nx = 5, g.ny = 4, g.nh = 8;
  const Stencils st = buildStencils(g, someActions());
  for (int ih = 0; ih < g.nh; ++ih) {
    for (const auto& stencil : st) {
      double mass = 0;
      for (const StencilEntry& e : stencil) {
        const int j = successor(g, 0, g.ny - 1, ih, e);  // a corner cell
        EXPECT_GE(j, 0);
        EXPECT_LT(j, g.states());
        mass += e.p;
      }
      EXPECT_NEAR(mass, 1.0, 1e-12);
    }
  }
}

namespace {

GridProblem randomProblem(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  GridProblem p;
  p.grid.nx = 9, p.grid.ny = 7, p.grid.nh = 8, p.grid.cell = 0.004 + 0.004 * unit(rng);
  const auto actions = someActions();
  p.actions = static_cast<int>(actions.size());
  p.stencils = buildSeparableStencils(p.grid, actions);
  for (int s = 0; s < p.grid.states(); ++s) p.state_cost.push_back(unit(rng));
  for (int a = 0; a < p.actions; ++a) p.action_cost.push_back(0.5 * unit(rng));
  p.horizon = 4;
  return p;
}

// A grid big enough that the robot's reach from its middle leaves states out.
GridProblem largerRandomProblem(std::mt19937& rng) {
  GridProblem p = randomProblem(rng);
  p.grid.nx = 25, p.grid.ny = 23, p.grid.nh = 16, p.grid.cell = 0.003;
  p.stencils = buildSeparableStencils(p.grid, someActions());
  p.state_cost.clear();
  std::uniform_real_distribution<double> unit(0, 1);
  for (int s = 0; s < p.grid.states(); ++s) p.state_cost.push_back(unit(rng));
  return p;
}

}  // namespace

TEST(MdpGrid, SeparableKernelsMultiplyToTheMergedStencil) {
  GridSpec g;
  const auto actions = someActions();
  const SeparableStencils sep = buildSeparableStencils(g, actions);
  const Stencils merged = combine(sep, g.nh);
  for (std::size_t i = 0; i < merged.size(); ++i) {
    double plane = 0, turn = 0;
    for (const PlaneEntry& e : sep.plane[i]) plane += e.p;
    for (const HeadingEntry& e : sep.heading[i % actions.size()]) turn += e.p;
    EXPECT_NEAR(plane, 1.0, 1e-12);
    EXPECT_NEAR(turn, 1.0, 1e-12);
    EXPECT_EQ(merged[i].size(), sep.plane[i].size() * sep.heading[i % actions.size()].size());
  }
}

TEST(GridSolver, EqualsTheGenericSolverOnTheSameMdp) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 5; ++trial) {
    const GridProblem p = randomProblem(rng);
    GridSolver fast(p);
    fast.solve();
    const SparseMdp m = spellOut(p);
    const MdpSolution ref =
        backwardInduction(m, p.horizon, p.discount, Eigen::VectorXd::Zero(m.states));
    const MdpSolution after =
        backwardInduction(m, p.horizon - 1, p.discount, Eigen::VectorXd::Zero(m.states));
    for (int s = 0; s < m.states; ++s) {
      // Single precision: relative 1e-6.
      EXPECT_NEAR(fast.value()[s], ref.value[s], 1e-6 * std::abs(ref.value[s])) << "state " << s;
      // The action taken is optimal (a near-tie may go either way in single precision).
      EXPECT_NEAR(firstActionCost(m, after.value, p.discount, s, fast.firstAction(s)), ref.value[s],
                  1e-6 * std::abs(ref.value[s]))
          << "state " << s;
    }
  }
}

TEST(GridSolver, ReachableSetSolveEqualsTheFullSolveWhereTheRobotCanBe) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    const GridProblem p = largerRandomProblem(rng);
    GridSolver full(p), from(p);
    full.solve();
    const int start = p.grid.index(12, 3 + trial, 2 * trial);
    from.solveFrom(start);
    EXPECT_LT(from.backups(), full.backups());
    EXPECT_NEAR(from.value()[start], full.value()[start], 1e-6 * full.value()[start]);
    EXPECT_EQ(from.firstAction(start), full.firstAction(start));
    // Along every successor of the start, the second step's action agrees too.
    const Stencils merged = combine(p.stencils, p.grid.nh);
    const int ih = start / (p.grid.nx * p.grid.ny);
    for (const StencilEntry& e : merged[ih * p.actions + full.firstAction(start)]) {
      const int next = successor(p.grid, 12, 3 + trial, ih, e);
      EXPECT_EQ(from.action(1, next), full.action(1, next));
    }
  }
}

TEST(GridSolver, AMarginAlsoSolvesTheStartsNeighbours) {
  std::mt19937 rng(23);
  const GridProblem p = largerRandomProblem(rng);
  GridSolver full(p), from(p);
  full.solve();
  from.solveFrom(p.grid.index(12, 11, 5), 1);
  for (int dh = -1; dh <= 1; ++dh) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int s = p.grid.index(12 + dx, 11 + dy, (5 + dh + 16) % 16);
        EXPECT_NEAR(from.value()[s], full.value()[s], 1e-6 * full.value()[s])
            << "neighbour " << dx << " " << dy << " " << dh;
      }
    }
  }
}

TEST(GridSolver, NewCostsAndATerminalCostAreTheOnesSolved) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> unit(0, 1);
  GridProblem p = randomProblem(rng);
  GridSolver fast(p);  // solves the problem it refers to, as it is at each call
  fast.solve();
  for (double& c : p.state_cost) c = 3.0 * unit(rng);
  for (int s = 0; s < p.grid.states(); ++s) p.terminal.push_back(10.0 * unit(rng));
  fast.costsChanged();
  fast.solve();
  const SparseMdp m = spellOut(p);
  Eigen::VectorXd terminal(m.states);
  for (int s = 0; s < m.states; ++s) terminal[s] = p.terminal[static_cast<std::size_t>(s)];
  const MdpSolution ref = backwardInduction(m, p.horizon, p.discount, terminal);
  for (int s = 0; s < m.states; ++s) {
    EXPECT_NEAR(fast.value()[s], ref.value[s], 1e-6 * std::abs(ref.value[s])) << "state " << s;
  }
}

TEST(GridSolver, PolicyIterationAfterAReachableSetSolveStillConverges) {
  // The reachable-set solve leaves stale numbers outside its reach, where
  // policy iteration then starts from: its answer must not depend on them.
  std::mt19937 rng(31);
  const GridProblem p = randomProblem(rng);
  GridSolver fast(p);
  fast.solveFrom(p.grid.index(4, 3, 2));
  fast.solvePolicyIteration(1e-6, 100, 2000);
  const MdpSolution ref = policyIteration(spellOut(p), p.discount);
  for (int s = 0; s < p.grid.states(); ++s) {
    EXPECT_NEAR(fast.value()[s], ref.value[s], 1e-5 * std::abs(ref.value[s])) << "state " << s;
  }
}

TEST(GridSolver, PolicyIterationEqualsTheGenericPolicyIteration) {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 3; ++trial) {
    const GridProblem p = randomProblem(rng);
    GridSolver fast(p);
    const int rounds = fast.solvePolicyIteration(1e-6, 100, 2000);
    EXPECT_LT(rounds, 100) << "policy iteration did not settle";
    const SparseMdp m = spellOut(p);
    const MdpSolution ref = policyIteration(m, p.discount);
    for (int s = 0; s < m.states; ++s) {
      EXPECT_NEAR(fast.value()[s], ref.value[s], 1e-5 * std::abs(ref.value[s])) << "state " << s;
      EXPECT_NEAR(firstActionCost(m, ref.value, p.discount, s, fast.firstAction(s)), ref.value[s],
                  1e-5 * std::abs(ref.value[s]))
          << "state " << s;
    }
    // A long horizon of backward induction converges to the same values.
    GridProblem longer = p;
    longer.horizon = 300;
    GridSolver bi(longer);
    bi.solve();
    for (int s = 0; s < m.states; ++s) {
      EXPECT_NEAR(bi.value()[s], ref.value[s], 1e-5 * std::abs(ref.value[s])) << "state " << s;
    }
  }
}

TEST(GridSolver, EmptyActionSetIsRefused) {
  GridProblem p;
  p.actions = 0;
  EXPECT_THROW(GridSolver{p}, std::invalid_argument);
}
