// The planner's grid problem as a generic sparse MDP (every state, every
// merged stencil entry, the edge clamp), for the generic solver of
// mdp_solver.h to check the fast solvers against.
#pragma once

#include <gtest/gtest.h>

#include "mdp_solver.h"
#include "prismbot/planner/grid_solver.h"

namespace prismbot {
namespace planner {

// The grid problem spelled out state by state with the edge clamp, for the generic solver.
inline SparseMdp spellOut(const GridProblem& p) {
  const Stencils merged = combine(p.stencils, p.grid.nh);
  SparseMdp m;
  m.states = p.grid.states();
  m.actions = p.actions;
  m.offset.push_back(0);
  for (int ih = 0; ih < p.grid.nh; ++ih) {
    for (int iy = 0; iy < p.grid.ny; ++iy) {
      for (int ix = 0; ix < p.grid.nx; ++ix) {
        EXPECT_EQ(static_cast<int>(m.offset.size() - 1), p.grid.index(ix, iy, ih) * m.actions);
        for (int a = 0; a < m.actions; ++a) {
          for (const StencilEntry& e : merged[ih * m.actions + a]) {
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
  return m;
}

// The expected cost of taking `a` in `s` first and acting optimally after, in double precision.
inline double firstActionCost(const SparseMdp& m, const Eigen::VectorXd& after, double discount,
                              int s, int a) {
  const int sa = s * m.actions + a;
  double q = m.cost[sa];
  for (int e = m.offset[sa]; e < m.offset[sa + 1]; ++e)
    q += discount * m.prob[e] * after[m.next[e]];
  return q;
}

}  // namespace planner
}  // namespace prismbot
