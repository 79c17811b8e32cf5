// Finite-horizon backward induction on the planner's grid, using the
// per-(heading, action) stencils: the value is padded with the edge clamp and
// the heading wrap, so each stencil entry is one fixed offset in memory and
// the inner loop runs over contiguous cells.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "prismbot/control/mdp_grid.h"

namespace prismbot {
namespace control {

// Stage cost g(s, a) = state_cost[s] + action_cost[a] (the thesis' cost is of this form).
struct GridProblem {
  GridSpec grid;
  Stencils stencils;  // grid.nh * actions
  int actions = 0;
  std::vector<double> state_cost;   // grid.states()
  std::vector<double> action_cost;  // actions
  double discount = 0.9;
  int horizon = 10;
};

class GridSolver {
 public:
  explicit GridSolver(const GridProblem& problem);
  // Solves from a zero terminal value; value() and firstAction() hold the result.
  void solve();
  const std::vector<double>& value() const { return value_; }
  int firstAction(int state) const { return policy_[static_cast<std::size_t>(state)]; }

 private:
  void pad(const std::vector<double>& v);

  const GridProblem& p_;
  int margin_xy_ = 0, margin_h_ = 0, px_ = 0, py_ = 0, ph_ = 0;
  std::vector<std::vector<std::pair<long, double>>> offsets_;  // per stencil: (offset, p)
  std::vector<double> padded_, value_, next_, q_;
  std::vector<int> policy_;
};

}  // namespace control
}  // namespace prismbot
