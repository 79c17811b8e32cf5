#include "prismbot/control/grid_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "prismbot/control/grid_kernels.h"

namespace prismbot {
namespace control {

GridSolver::GridSolver(const GridProblem& p) : p_(p) {
  const GridSpec& g = p.grid;
  if (p.actions < 1) throw std::invalid_argument("planner: the action set is empty");
  if (p.actions > 255) throw std::invalid_argument("planner: more than 255 actions");
  if (p.stencils.plane.size() != static_cast<std::size_t>(g.nh * p.actions) ||
      p.stencils.heading.size() != static_cast<std::size_t>(p.actions) ||
      p.state_cost.size() != static_cast<std::size_t>(g.states()) ||
      p.action_cost.size() != static_cast<std::size_t>(p.actions) ||
      (!p.terminal.empty() && p.terminal.size() != static_cast<std::size_t>(g.states()))) {
    throw std::invalid_argument("planner: problem sizes do not fit the grid");
  }
  if (p.horizon < 1) throw std::invalid_argument("planner: the horizon must be at least 1 step");
  for (const auto& s : p.stencils.plane) {
    for (const PlaneEntry& e : s) m_ = std::max({m_, std::abs(e.dx), std::abs(e.dy)});
  }
  turn_lo_ = std::numeric_limits<int>::max(), turn_hi_ = std::numeric_limits<int>::min();
  for (const auto& s : p.stencils.heading) {
    for (const HeadingEntry& e : s) {
      mh_ = std::max(mh_, std::abs(e.dh));
      turn_lo_ = std::min(turn_lo_, e.dh), turn_hi_ = std::max(turn_hi_, e.dh);
    }
  }
  if (mh_ >= g.nh) throw std::invalid_argument("planner: a step turns more than a full turn");
  reach_xy_ = m_;
  px_ = g.nx + 2 * m_;
  py_ = g.ny + 2 * m_;
  ph_ = g.nh + 2 * mh_;
  plane_stride_ = wholeLines<float>(static_cast<std::size_t>(px_) * py_ + kernels::slack());
  for (const auto& s : p.stencils.plane) {
    Kernel k;
    for (const PlaneEntry& e : s) {
      k.offset.push_back(static_cast<long>(e.dy) * px_ + e.dx);
      k.weight.push_back(static_cast<float>(e.p));
      k.row_lo = std::min(k.row_lo, e.dy), k.row_hi = std::max(k.row_hi, e.dy);
    }
    plane_.push_back(k);
  }
  for (const auto& s : p.stencils.heading) {
    Kernel k;
    for (const HeadingEntry& e : s) {
      k.offset.push_back(e.dh * static_cast<long>(plane_stride_));
      k.weight.push_back(static_cast<float>(e.p));
    }
    turn_.push_back(k);
  }
  states_ = static_cast<std::size_t>(g.states());
  padded_.assign(plane_stride_ * static_cast<std::size_t>(ph_) + kernels::slack(), 0.0f);
  value_.assign(states_, 0.0f);
  next_ = value_;
  mixed_.assign(kFront + plane_stride_, 0.0f);
  best_.assign(plane_stride_, 0.0f);
  arg_.assign(plane_stride_, 0);
  policy_.assign(states_ * static_cast<std::size_t>(p.horizon), 0);
  costsChanged();
}

void GridSolver::costsChanged() {
  state_cost_.assign(p_.state_cost.begin(), p_.state_cost.end());
  action_cost_.assign(p_.action_cost.begin(), p_.action_cost.end());
  terminal_.assign(p_.terminal.begin(), p_.terminal.end());
  if (terminal_.empty()) terminal_.assign(states_, 0.0f);
}

void GridSolver::pad(const std::vector<float>& v) {
  const GridSpec& g = p_.grid;
  for (int h = 0; h < ph_; ++h) {
    const int ih = ((h - mh_) % g.nh + g.nh) % g.nh;  // heading wraps
    for (int y = 0; y < py_; ++y) {
      const int iy = std::clamp(y - m_, 0, g.ny - 1);  // edges clamp
      const float* src = &v[static_cast<std::size_t>(g.index(0, iy, ih))];
      float* dst =
          &padded_[static_cast<std::size_t>(h) * plane_stride_ + static_cast<std::size_t>(y) * px_];
      std::fill(dst, dst + m_, src[0]);
      std::copy(src, src + g.nx, dst + m_);
      std::fill(dst + m_ + g.nx, dst + px_, src[g.nx - 1]);
    }
  }
}

void GridSolver::solve() {
  const GridSpec& g = p_.grid;
  std::vector<StageRange> all(static_cast<std::size_t>(p_.horizon), {0, g.ny - 1, 0, g.nh});
  run(all);
}

void GridSolver::solveFrom(int start, int margin) {
  const GridSpec& g = p_.grid;
  const int ih0 = start / (g.nx * g.ny), iy0 = (start / g.nx) % g.ny;
  std::vector<StageRange> ranges;
  for (int k = 0; k < p_.horizon; ++k) {
    StageRange r;
    r.y_lo = std::max(0, iy0 - k * reach_xy_ - margin);
    r.y_hi = std::min(g.ny - 1, iy0 + k * reach_xy_ + margin);
    r.h_count = std::min(g.nh, k * (turn_hi_ - turn_lo_) + 1 + 2 * margin);
    r.h_first = r.h_count == g.nh ? 0 : ((ih0 + k * turn_lo_ - margin) % g.nh + g.nh) % g.nh;
    ranges.push_back(r);
  }
  run(ranges);
}

void GridSolver::sweep(const std::vector<float>& v, bool greedy, std::vector<float>& out) {
  const GridSpec& g = p_.grid;
  backupStage(v, {0, g.ny - 1, 0, g.nh}, greedy, pi_policy_.data(), plane_stride_, policy_.data(),
              out);
}

int GridSolver::solvePolicyIteration(double tolerance, int max_rounds, int max_sweeps) {
  if (!(p_.discount < 1.0)) {
    throw std::invalid_argument("planner: policy iteration needs a discount below 1");
  }
  backups_ = 0;
  if (pi_policy_.empty()) {
    pi_policy_.assign(plane_stride_ * static_cast<std::size_t>(p_.grid.nh), 0);
    std::fill(value_.begin(), value_.end(), 0.0f);
    sweep(value_, true, next_);  // greedy on zero
    value_.swap(next_);
  }
  int round = 0;
  for (round = 1; round <= max_rounds; ++round) {
    // Evaluate the policy: backups under it until the value settles.
    for (int k = 0; k < max_sweeps; ++k) {
      sweep(value_, false, next_);
      float moved = 0.0f;
      for (std::size_t s = 0; s < states_; ++s)
        moved = std::max(moved, std::abs(next_[s] - value_[s]));
      value_.swap(next_);
      if (moved < tolerance) break;
    }
    // Improve it: greedy on the evaluated value; done when no action changes.
    const std::vector<std::uint8_t> before(policy_.begin(), policy_.begin() + states_);
    sweep(value_, true, next_);
    const bool stable = std::equal(before.begin(), before.end(), policy_.begin());
    value_.swap(next_);
    if (stable) break;
  }
  return std::min(round, max_rounds);
}

void GridSolver::run(const std::vector<StageRange>& ranges) {
  value_ = terminal_;
  backups_ = 0;
  for (int stage = p_.horizon - 1; stage >= 0; --stage) {
    backupStage(value_, ranges[static_cast<std::size_t>(stage)], true, arg_.data(), 0,
                &policy_[static_cast<std::size_t>(stage) * states_], next_);
    value_.swap(next_);
  }
}

void GridSolver::backupStage(const std::vector<float>& v, const StageRange& r, bool greedy,
                             std::int32_t* args, std::size_t arg_stride, std::uint8_t* policy,
                             std::vector<float>& out) {
  const GridSpec& g = p_.grid;
  const float discount = static_cast<float>(p_.discount);
  pad(v);
  // Spans start on a whole cache line: every mixing load and store, and every
  // load and store of the best values, lies on whole lines.
  // The rows of the range as one flat span of the padded plane; the pad
  // columns inside it are computed too and thrown away.
  const std::size_t j0 = lineStart<float>(static_cast<std::size_t>(r.y_lo + m_) * px_ + m_);
  const std::size_t j1 = static_cast<std::size_t>(r.y_hi + m_) * px_ + m_ + g.nx;
  for (int n = 0; n < r.h_count; ++n) {
    const int ih = (r.h_first + n) % g.nh;
    float* best = best_.data();
    std::int32_t* arg = args + static_cast<std::size_t>(ih) * arg_stride;
    if (greedy) {
      std::fill(best + j0, best + j1 + kernels::slack(), std::numeric_limits<float>::infinity());
    }
    for (int a = 0; a < p_.actions; ++a) {
      // Mix the next value over this action's turn (the same for every
      // heading), on the rows the plane kernel will read.
      const Kernel& turn = turn_[static_cast<std::size_t>(a)];
      const Kernel& kernel = plane_[static_cast<std::size_t>(ih * p_.actions + a)];
      const std::size_t m0 =
          lineStart<float>(static_cast<std::size_t>(r.y_lo + m_ + kernel.row_lo) * px_);
      const std::size_t m1 = static_cast<std::size_t>(r.y_hi + m_ + kernel.row_hi + 1) * px_;
      float* mixed = mixed_.data() + kFront;
      kernels::weightedSum(mixed + m0,
                           &padded_[static_cast<std::size_t>(ih + mh_) * plane_stride_ + m0],
                           turn.offset.data(), turn.weight.data(), turn.entries(), m1 - m0);
      // Then over the plane kernel of this heading and action: keeping the
      // best action, or where the held policy takes this one.
      const float cost = action_cost_[static_cast<std::size_t>(a)];
      if (greedy) {
        kernels::backup(best + j0, arg + j0, mixed + j0, kernel.offset.data(), kernel.weight.data(),
                        kernel.entries(), cost, discount, a, j1 - j0);
      } else {
        kernels::policyBackup(best + j0, arg + j0, mixed + j0, kernel.offset.data(),
                              kernel.weight.data(), kernel.entries(), cost, discount, a, j1 - j0);
      }
    }
    backups_ += static_cast<std::size_t>(p_.actions) * (r.y_hi - r.y_lo + 1) * g.nx;
    for (int iy = r.y_lo; iy <= r.y_hi; ++iy) {
      const std::size_t s = static_cast<std::size_t>(g.index(0, iy, ih));
      const std::size_t j = static_cast<std::size_t>(iy + m_) * px_ + m_;
      kernels::finish(&out[s], &policy[s], &state_cost_[s], best + j, arg + j,
                      static_cast<std::size_t>(g.nx));
    }
  }
}

}  // namespace control
}  // namespace prismbot
