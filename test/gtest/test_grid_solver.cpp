// The planner's transitions conserve mass and keep the step's mean; the fast
// grid solver equals the generic solver (itself checked by brute force).
#include <gtest/gtest.h>

#include <random>

#include "prismbot/control/grid_solver.h"
#include "prismbot/control/mdp_solver.h"

using namespace prismbot;
using namespace prismbot::control;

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

TEST(GridSolver, EqualsTheGenericSolverOnTheSameMdp) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 5; ++trial) {
    GridProblem p;
    p.grid.nx = 9, p.grid.ny = 7, p.grid.nh = 8, p.grid.cell = 0.004 + 0.004 * unit(rng);
    const auto actions = someActions();
    p.actions = static_cast<int>(actions.size());
    p.stencils = buildStencils(p.grid, actions);
    for (int s = 0; s < p.grid.states(); ++s) p.state_cost.push_back(unit(rng));
    for (int a = 0; a < p.actions; ++a) p.action_cost.push_back(0.5 * unit(rng));
    p.horizon = 4;
    GridSolver fast(p);
    fast.solve();

    SparseMdp m;  // the same MDP, spelled out state by state with the edge clamp
    m.states = p.grid.states();
    m.actions = p.actions;
    m.offset.push_back(0);
    for (int ih = 0; ih < p.grid.nh; ++ih) {
      for (int iy = 0; iy < p.grid.ny; ++iy) {
        for (int ix = 0; ix < p.grid.nx; ++ix) {
          ASSERT_EQ(static_cast<int>(m.offset.size() - 1), p.grid.index(ix, iy, ih) * m.actions);
          for (int a = 0; a < m.actions; ++a) {
            for (const StencilEntry& e : p.stencils[ih * m.actions + a]) {
              m.next.push_back(successor(p.grid, ix, iy, ih, e));
              m.prob.push_back(e.p);
            }
            m.offset.push_back(static_cast<int>(m.next.size()));
            m.cost.push_back(p.state_cost[p.grid.index(ix, iy, ih)] + p.action_cost[a]);
          }
        }
      }
    }
    validate(m);
    const MdpSolution ref =
        backwardInduction(m, p.horizon, p.discount, Eigen::VectorXd::Zero(m.states));
    for (int s = 0; s < m.states; ++s) {
      EXPECT_NEAR(fast.value()[s], ref.value[s], 1e-9) << "state " << s;
      EXPECT_EQ(fast.firstAction(s), ref.policy[s]) << "state " << s;
    }
  }
}

TEST(GridSolver, EmptyActionSetIsRefused) {
  GridProblem p;
  p.actions = 0;
  EXPECT_THROW(GridSolver{p}, std::invalid_argument);
}
