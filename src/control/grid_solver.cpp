#include "prismbot/control/grid_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace prismbot {
namespace control {

GridSolver::GridSolver(const GridProblem& p) : p_(p) {
  const GridSpec& g = p.grid;
  if (p.actions < 1) throw std::invalid_argument("planner: the action set is empty");
  if (p.stencils.size() != static_cast<std::size_t>(g.nh * p.actions) ||
      p.state_cost.size() != static_cast<std::size_t>(g.states()) ||
      p.action_cost.size() != static_cast<std::size_t>(p.actions)) {
    throw std::invalid_argument("planner: problem sizes do not fit the grid");
  }
  for (const auto& s : p.stencils) {
    for (const StencilEntry& e : s) {
      margin_xy_ = std::max({margin_xy_, std::abs(e.dx), std::abs(e.dy)});
      margin_h_ = std::max(margin_h_, std::abs(e.dh));
    }
  }
  if (margin_h_ >= g.nh) throw std::invalid_argument("planner: a step turns more than a full turn");
  px_ = g.nx + 2 * margin_xy_;
  py_ = g.ny + 2 * margin_xy_;
  ph_ = g.nh + 2 * margin_h_;
  for (const auto& s : p.stencils) {
    std::vector<std::pair<long, double>> o;
    for (const StencilEntry& e : s) {
      o.emplace_back((static_cast<long>(e.dh) * py_ + e.dy) * px_ + e.dx, e.p);
    }
    offsets_.push_back(o);
  }
  padded_.assign(static_cast<std::size_t>(px_) * py_ * ph_, 0.0);
  value_.assign(static_cast<std::size_t>(g.states()), 0.0);
  next_ = value_;
  q_.assign(static_cast<std::size_t>(g.nx), 0.0);
  policy_.assign(static_cast<std::size_t>(g.states()), 0);
}

void GridSolver::pad(const std::vector<double>& v) {
  const GridSpec& g = p_.grid;
  for (int h = 0; h < ph_; ++h) {
    const int ih = ((h - margin_h_) % g.nh + g.nh) % g.nh;  // heading wraps
    for (int y = 0; y < py_; ++y) {
      const int iy = std::clamp(y - margin_xy_, 0, g.ny - 1);  // edges clamp
      const double* src = &v[static_cast<std::size_t>(g.index(0, iy, ih))];
      double* dst = &padded_[(static_cast<std::size_t>(h) * py_ + y) * px_];
      std::fill(dst, dst + margin_xy_, src[0]);
      std::copy(src, src + g.nx, dst + margin_xy_);
      std::fill(dst + margin_xy_ + g.nx, dst + px_, src[g.nx - 1]);
    }
  }
}

void GridSolver::solve() {
  const GridSpec& g = p_.grid;
  std::fill(value_.begin(), value_.end(), 0.0);
  for (int stage = 0; stage < p_.horizon; ++stage) {
    pad(value_);
    for (int ih = 0; ih < g.nh; ++ih) {
      for (int iy = 0; iy < g.ny; ++iy) {
        const std::size_t row = static_cast<std::size_t>(g.index(0, iy, ih));
        double* best = &next_[row];
        int* arg = &policy_[row];
        std::fill(best, best + g.nx, std::numeric_limits<double>::infinity());
        const double* base =
            &padded_[((static_cast<std::size_t>(ih + margin_h_)) * py_ + iy + margin_xy_) * px_ +
                     margin_xy_];
        for (int a = 0; a < p_.actions; ++a) {
          std::fill(q_.begin(), q_.end(), 0.0);
          for (const auto& [offset, prob] :
               offsets_[static_cast<std::size_t>(ih * p_.actions + a)]) {
            const double* v = base + offset;
            for (int ix = 0; ix < g.nx; ++ix) q_[ix] += prob * v[ix];
          }
          const double ca = p_.action_cost[static_cast<std::size_t>(a)];
          for (int ix = 0; ix < g.nx; ++ix) {
            const double q = ca + p_.discount * q_[ix];
            if (q < best[ix]) {
              best[ix] = q;
              arg[ix] = a;
            }
          }
        }
        const double* cs = &p_.state_cost[row];
        for (int ix = 0; ix < g.nx; ++ix) best[ix] += cs[ix];
      }
    }
    value_.swap(next_);
  }
}

}  // namespace control
}  // namespace prismbot
