// Finite-horizon backward induction on the planner's grid, using the
// separable stencils: per stage, per heading and action, the next value is
// first mixed over the heading kernel (headings wrap), then the plane kernel
// runs over the padded plane (the edge clamp is in the padding), so every
// kernel entry is one fixed offset in memory and the inner loops run over
// contiguous cells. Values are single precision (relative error ~1e-7 a
// backup, far below anything a learned model resolves), which halves the
// memory traffic.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "prismbot/planner/aligned_buffer.h"
#include "prismbot/planner/mdp_grid.h"

namespace prismbot {
namespace planner {

// Stage cost g(s, a) = state_cost[s] + action_cost[a] (the thesis' cost is of this form).
struct GridProblem {
  GridSpec grid;
  SeparableStencils stencils;  // plane: grid.nh * actions; heading: actions
  int actions = 0;
  std::vector<double> state_cost;   // grid.states()
  std::vector<double> action_cost;  // actions
  std::vector<double> terminal;     // cost after the last step per state; empty: zero
  double discount = 0.9;
  int horizon = 10;
};

class GridSolver {
 public:
  // Throws std::invalid_argument for an empty action set or sizes that do not fit.
  // horizon > 0 solves that many of the problem's first steps instead of its
  // whole horizon (the fine stages of a TwoScaleSolver; their terminal comes
  // from setTerminal()).
  explicit GridSolver(const GridProblem& problem, int horizon = 0);
  // Every state at every stage (the benchmark's full solve).
  void solve();
  // Only the states `start` can reach at each stage (a box of rows and a range
  // of headings that grows by the kernels' reach per step), widened by
  // `margin` rows and headings (at stage 0: the start's neighbours, for a
  // value gradient): the same values and actions there, fewer backups. Other
  // states hold stale numbers.
  // heading_margin < 0: the same as margin.
  void solveFrom(int start, int margin = 0, int heading_margin = -1);
  // Policy iteration, the thesis' solver, on the infinite-horizon discounted
  // problem (discount < 1; horizon and terminal cost unused): from the last
  // policy iteration's policy (greedy on zero at first), evaluate the policy by
  // repeated backups until the value moves less than `tolerance`, improve it
  // greedily, and stop when no state changes its action (or after
  // max_rounds). Returns the rounds taken; value() and firstAction() hold the
  // result. Slow next to solveFrom (every state, dozens of sweeps): for the
  // one-command-per-step regime.
  int solvePolicyIteration(double tolerance = 1e-4, int max_rounds = 50, int max_sweeps = 500);
  // Call after the problem's state or terminal costs changed.
  void costsChanged();
  // The cost after the last stage solved, in place of the problem's terminal
  // (until the next costsChanged()): rows y_lo..y_hi of the headings h_first,
  // h_first + 1, ... (h_count of them, wrapping), each row's nx values written
  // by fill(iy, ih, row). The other states keep the terminal they had.
  void setTerminal(int y_lo, int y_hi, int h_first, int h_count,
                   const std::function<void(int iy, int ih, float* row)>& fill);
  // The per-step reach of the kernels: cells along x or y, heading bins each way.
  int reachCells() const { return reach_xy_; }
  int turnBelow() const { return -turn_lo_; }
  int turnAbove() const { return turn_hi_; }

  // Stage 0's values, grid.index order: every state after solve() and policy
  // iteration, the rows and headings of stage 0's range after solveFrom().
  const std::vector<float>& value() const { return value_; }
  int action(int stage, int state) const {
    return policy_[static_cast<std::size_t>(stage) * volume_ + paddedIndex(state)];
  }
  int firstAction(int state) const { return action(0, state); }
  std::size_t backups() const { return backups_; }  // state-action backups in the last solve

 private:
  struct StageRange {
    int y_lo, y_hi;        // rows, inclusive
    int h_first, h_count;  // headings h_first, h_first + 1, ... (wrapping)
  };
  // Values live in the padded layout the kernels read: per heading a plane of
  // py_ rows of px_ cells (m_ pad cells on every side, holding the edge's
  // value), planes plane_stride_ apart (whole cache lines, so a turn's offset
  // keeps a load's alignment). A stage writes its values straight into the
  // next stage's input; only the pad is filled afterwards.
  std::size_t paddedIndex(int state) const;
  void run(const std::vector<StageRange>& ranges);
  // Policy iteration's backup of every state from v into out: greedy (min over
  // actions, its policy stored) or under its stored policy.
  void sweep(const float* v, bool greedy, float* out);
  // One backup of the states in r from v into out (padded layout). Greedy:
  // each cell's best action goes to policy (a padded volume); else each cell
  // takes the action policy holds.
  void backupStage(const float* v, const StageRange& r, bool greedy, std::uint8_t* policy,
                   float* out);
  // Fills the pad of r's rows and headings in a padded volume: edge columns
  // and, at the grid's edges, the edge rows (the edge clamp).
  void fillPad(float* v, const StageRange& r) const;
  void toPadded(const std::vector<double>& in, AlignedBuffer<float>& out) const;
  void extractValue(const float* v, const StageRange& r);

  const GridProblem& p_;
  int horizon_ = 0;
  std::size_t states_ = 0, backups_ = 0;
  int m_ = 0, px_ = 0, py_ = 0;
  int reach_xy_ = 0, turn_lo_ = 0, turn_hi_ = 0;  // per-step kernel reach, cells and bins
  struct Kernel {
    std::vector<long> offset;  // flat: in the padded plane, or from plane 0 (turns)
    std::vector<float> weight;
    int row_lo = 0, row_hi = 0;  // the rows it reaches (plane kernels)
    int entries() const { return static_cast<int>(weight.size()); }
  };
  std::vector<Kernel> plane_;  // per (ih, a)
  std::vector<Kernel> turn_;   // per (ih, a)
  std::vector<int> order_;     // the actions in the order backed up
  std::vector<float> action_cost_;
  std::vector<float> value_;
  // Spans start on a whole line, up to a line before their first cell, so the
  // plane kernels' reads of the mixed plane reach up to a line before its cell
  // 0: it has kFront floats there.
  static constexpr std::size_t kFront = perLine<float>();
  std::size_t plane_stride_ = 0, volume_ = 0;   // floats: a plane, all headings
  AlignedBuffer<float> state_cost_, terminal_;  // padded
  AlignedBuffer<float> values_[2];              // padded, the stages alternate
  AlignedBuffer<float> mixed_, best_;
  // horizon x padded volume; policy iteration's policy is stage 0's
  AlignedBuffer<std::uint8_t> policy_;
  bool pi_started_ = false;
};

}  // namespace planner
}  // namespace prismbot
