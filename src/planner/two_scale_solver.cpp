#include "prismbot/planner/two_scale_solver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace prismbot {
namespace planner {

namespace {

// Cells of the coarse grid over a fine axis of n cells: coarse cell i is
// centred on fine cell factor * i, the last one at or past the fine edge.
int coarseCount(int n, int factor) { return (n - 1 + factor - 1) / factor + 1; }

}  // namespace

void validate(const CoarseStages& c, const GridSpec& fine, int horizon) {
  auto check = [](bool ok, const std::string& name, const std::string& why) {
    if (!ok) throw std::invalid_argument("coarse_" + name + ": " + why);
  };
  check(c.from >= 0 && c.from < horizon, "from",
        "must be in [0, horizon - 1] steps (0: off), is " + std::to_string(c.from));
  if (!c.enabled()) return;
  check(c.cell_factor >= 1 && c.cell_factor <= 8, "cell_factor", "must be in [1, 8]");
  check(c.heading_factor >= 1 && fine.nh % c.heading_factor == 0, "heading_factor",
        "must be at least 1 and divide the " + std::to_string(fine.nh) + " heading bins");
  check(fine.nh / c.heading_factor >= 4, "heading_factor", "leaves fewer than 4 heading bins");
  check(coarseCount(fine.nx, c.cell_factor) >= 3 && coarseCount(fine.ny, c.cell_factor) >= 3,
        "cell_factor", "leaves fewer than 3 x 3 coarse cells");
}

TwoScaleSolver::TwoScaleSolver(const GridProblem& problem, const std::vector<StepGaussian>& steps,
                               const CoarseStages& coarse)
    : p_(problem), coarse_(coarse) {
  validate(coarse_, p_.grid, p_.horizon);
  if (!coarse_.enabled()) {
    fine_ = std::make_unique<GridSolver>(p_);
    return;
  }
  if (steps.size() != static_cast<std::size_t>(p_.actions)) {
    throw std::invalid_argument("planner: one step Gaussian per action is needed");
  }
  fine_ = std::make_unique<GridSolver>(p_, coarse_.from);
  GridProblem& c = coarse_problem_;
  c.grid = p_.grid;
  c.grid.nx = coarseCount(p_.grid.nx, coarse_.cell_factor);
  c.grid.ny = coarseCount(p_.grid.ny, coarse_.cell_factor);
  c.grid.nh = p_.grid.nh / coarse_.heading_factor;
  c.grid.cell = p_.grid.cell * coarse_.cell_factor;
  c.actions = p_.actions;
  c.stencils = buildSeparableStencils(c.grid, steps);
  c.action_cost = p_.action_cost;
  c.discount = p_.discount;
  c.horizon = p_.horizon - coarse_.from;
  c.state_cost.assign(static_cast<std::size_t>(c.grid.states()), 0.0);
  if (!p_.terminal.empty()) c.terminal.assign(c.state_cost.size(), 0.0);
  deriveCoarseCosts();
  coarse_solver_ = std::make_unique<GridSolver>(coarse_problem_);
  // Where each fine cell and bin lies between coarse ones.
  const double k = coarse_.cell_factor, kh = coarse_.heading_factor;
  auto axis = [](int n, int coarse_n, double factor) {
    std::vector<Axis> out;
    for (int i = 0; i < n; ++i) {
      const double u = i / factor;
      const int lo = std::min(static_cast<int>(u), coarse_n - 2);
      out.push_back({lo, lo + 1, static_cast<float>(u - lo)});
    }
    return out;
  };
  x_axis_ = axis(p_.grid.nx, c.grid.nx, k);
  y_axis_ = axis(p_.grid.ny, c.grid.ny, k);
  for (int ih = 0; ih < p_.grid.nh; ++ih) {
    // A fine bin's centre in coarse bins: (ih + 1/2) / kh - 1/2; headings wrap.
    const double u = (ih + 0.5) / kh - 0.5;
    const int h0 = static_cast<int>(std::floor(u));
    const int lo = (h0 % c.grid.nh + c.grid.nh) % c.grid.nh;
    h_axis_.push_back({lo, (lo + 1) % c.grid.nh, static_cast<float>(u - h0)});
  }
}

void TwoScaleSolver::deriveCoarseCosts() {
  const GridSpec &f = p_.grid, &c = coarse_problem_.grid;
  const int k = coarse_.cell_factor, kh = coarse_.heading_factor;
  for (int ih = 0; ih < c.nh; ++ih) {
    for (int iy = 0; iy < c.ny; ++iy) {
      const int fy = std::min(k * iy, f.ny - 1);
      for (int ix = 0; ix < c.nx; ++ix) {
        const int fx = std::min(k * ix, f.nx - 1);
        double cost = 0, end = 0;
        for (int h = kh * ih; h < kh * ih + kh; ++h) {
          const std::size_t s = static_cast<std::size_t>(f.index(fx, fy, h));
          cost += p_.state_cost[s];
          if (!p_.terminal.empty()) end += p_.terminal[s];
        }
        const std::size_t s = static_cast<std::size_t>(c.index(ix, iy, ih));
        coarse_problem_.state_cost[s] = cost / kh;
        if (!p_.terminal.empty()) coarse_problem_.terminal[s] = end / kh;
      }
    }
  }
}

void TwoScaleSolver::costsChanged() {
  fine_->costsChanged();
  if (!coarse_.enabled()) return;
  coarse_problem_.action_cost = p_.action_cost;  // a live change of the speed term
  deriveCoarseCosts();
  coarse_solver_->costsChanged();
}

int TwoScaleSolver::coarseState(int state) const {
  const GridSpec &f = p_.grid, &c = coarse_problem_.grid;
  const int ih = state / (f.nx * f.ny), iy = (state / f.nx) % f.ny, ix = state % f.nx;
  const double k = coarse_.cell_factor;
  return c.index(std::min(c.nx - 1, static_cast<int>(std::lround(ix / k))),
                 std::min(c.ny - 1, static_cast<int>(std::lround(iy / k))),
                 ih / coarse_.heading_factor);
}

void TwoScaleSolver::interpolateTerminal(int y_lo, int y_hi, int h_first, int h_count) {
  const GridSpec& c = coarse_problem_.grid;
  const std::vector<float>& v = coarse_solver_->value();
  auto row = [&](int h, int y) { return &v[static_cast<std::size_t>(c.index(0, y, h))]; };
  fine_->setTerminal(y_lo, y_hi, h_first, h_count, [&](int iy, int ih, float* out) {
    const Axis &y = y_axis_[static_cast<std::size_t>(iy)],
               &h = h_axis_[static_cast<std::size_t>(ih)];
    const float *a0 = row(h.lo, y.lo), *a1 = row(h.lo, y.hi), *b0 = row(h.hi, y.lo),
                *b1 = row(h.hi, y.hi);
    // (1 - t) a + t b: exact at t = 0 and t = 1, so a coarse grid as fine as
    // the grid hands over its values unchanged.
    auto lerp = [](float a, float b, float t) { return (1.0f - t) * a + t * b; };
    for (std::size_t ix = 0; ix < x_axis_.size(); ++ix) {
      const int x0 = x_axis_[ix].lo, x1 = x_axis_[ix].hi;
      const float tx = x_axis_[ix].t;
      auto bilinear = [&](const float* r0, const float* r1) {
        return lerp(lerp(r0[x0], r0[x1], tx), lerp(r1[x0], r1[x1], tx), y.t);
      };
      out[ix] = lerp(bilinear(a0, a1), bilinear(b0, b1), h.t);
    }
  });
}

void TwoScaleSolver::solve() {
  if (coarse_.enabled()) {
    coarse_solver_->solve();
    interpolateTerminal(0, p_.grid.ny - 1, 0, p_.grid.nh);
  }
  fine_->solve();
}

void TwoScaleSolver::solveFrom(int start, int margin) {
  if (coarse_.enabled()) {
    // The fine stages read the terminal up to `from` steps of reach (and the
    // margin) from the start; the coarse solve covers that, one coarse cell
    // and bin more for the interpolation and the start's rounding.
    const int reach = coarse_.from * fine_->reachCells() + margin;
    const int turns = coarse_.from * std::max(fine_->turnBelow(), fine_->turnAbove()) + margin;
    const int margin_c = reach / coarse_.cell_factor + 2;
    const int heading_margin_c = turns / coarse_.heading_factor + 2;
    coarse_solver_->solveFrom(coarseState(start), margin_c, heading_margin_c);
    const GridSpec& g = p_.grid;
    const int ih0 = start / (g.nx * g.ny), iy0 = (start / g.nx) % g.ny;
    interpolateTerminal(iy0 - reach, iy0 + reach, ih0 - turns, 2 * turns + 1);
  }
  fine_->solveFrom(start, margin);
}

int TwoScaleSolver::solvePolicyIteration() {
  if (coarse_.enabled()) {
    throw std::logic_error("planner: policy iteration has no coarse stages");
  }
  return fine_->solvePolicyIteration();
}

int TwoScaleSolver::action(int stage, int state) const {
  if (!coarse_.enabled() || stage < coarse_.from) return fine_->action(stage, state);
  return coarse_solver_->action(stage - coarse_.from, coarseState(state));
}

std::size_t TwoScaleSolver::backups() const {
  return fine_->backups() + (coarse_.enabled() ? coarse_solver_->backups() : 0);
}

}  // namespace planner
}  // namespace prismbot
