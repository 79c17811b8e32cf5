// The planner's solve in two scales of grid: the first `from` steps of the
// horizon on the planner's grid, the steps after them on a grid `cell_factor`
// times coarser in x and y and `heading_factor` times in heading, over the
// same window. Why: the robot's reachable set is small only in the first
// steps (the exact reachable-set solve already skips what it cannot reach),
// while the far steps cover the whole window and are discounted (0.9^k) and
// smooth, so a coarse grid answers them at a quarter to an eighth of the
// backups. The coarse values at step `from` are interpolated onto the fine
// grid (bilinear in x-y, linear in heading, which wraps) as the fine stages'
// terminal cost. from = 0 is the exact solve of the whole horizon on the
// fine grid. The coarse grid's state costs are the fine grid's at the coarse
// cells' centres (the mean over the fine heading bins a coarse bin holds), so
// the caller fills only the fine problem.
#pragma once

#include <memory>
#include <vector>

#include "prismbot/planner/grid_solver.h"
#include "prismbot/planner/motion_model.h"

namespace prismbot {
namespace planner {

struct CoarseStages {
  int from = 0;            // the first step on the coarse grid; 0: off (the exact solve)
  int cell_factor = 2;     // coarse cell = this many fine cells along x and y
  int heading_factor = 1;  // coarse heading bin = this many fine bins
  bool enabled() const { return from > 0; }
};
// Throws std::invalid_argument naming the field: factors below 1, a heading
// factor that does not divide the headings, `from` not inside the horizon.
void validate(const CoarseStages& c, const GridSpec& fine, int horizon);

class TwoScaleSolver {
 public:
  // `problem` (the fine grid, its costs, the whole horizon) is referenced, as
  // GridSolver does: change its costs, then call costsChanged(). `steps` are
  // the actions' Gaussians the coarse kernels are built from.
  TwoScaleSolver(const GridProblem& problem, const std::vector<StepGaussian>& steps,
                 const CoarseStages& coarse);
  TwoScaleSolver(const TwoScaleSolver&) = delete;  // its solvers refer to its members
  TwoScaleSolver& operator=(const TwoScaleSolver&) = delete;
  // As GridSolver::solveFrom and solve.
  void solveFrom(int start, int margin = 0);
  void solve();
  // The exact solver's policy iteration (only without coarse stages).
  int solvePolicyIteration();
  // After the problem's state, terminal or action costs changed.
  void costsChanged();

  const std::vector<float>& value() const { return fine_->value(); }
  // The action at a fine state: from the fine policy for the first `from`
  // steps, from the coarse cell the state lies in after them.
  int action(int stage, int state) const;
  int firstAction(int state) const { return fine_->firstAction(state); }
  std::size_t backups() const;

 private:
  int coarseState(int fine_state) const;
  void deriveCoarseCosts();
  // The fine stages' terminal on rows y_lo..y_hi of h_count headings from h_first.
  void interpolateTerminal(int y_lo, int y_hi, int h_first, int h_count);

  const GridProblem& p_;
  CoarseStages coarse_;
  std::unique_ptr<GridSolver> fine_;
  GridProblem coarse_problem_;
  std::unique_ptr<GridSolver> coarse_solver_;
  struct Axis {
    int lo, hi;  // the coarse cells (bins) either side
    float t;     // the fine one's fraction of the way from lo to hi
  };
  std::vector<Axis> x_axis_, y_axis_, h_axis_;  // per fine cell or bin
};

}  // namespace planner
}  // namespace prismbot
