#include "prismbot/planner/grid_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "prismbot/planner/grid_kernels.h"

namespace prismbot {
namespace planner {

GridSolver::GridSolver(const GridProblem& p, int horizon)
    : p_(p), horizon_(horizon > 0 ? horizon : p.horizon) {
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
  if (horizon_ < 1) throw std::invalid_argument("planner: the horizon must be at least 1 step");
  for (const auto& s : p.stencils.plane) {
    for (const PlaneEntry& e : s) m_ = std::max({m_, std::abs(e.dx), std::abs(e.dy)});
  }
  int mh = 0;
  turn_lo_ = std::numeric_limits<int>::max(), turn_hi_ = std::numeric_limits<int>::min();
  for (const auto& s : p.stencils.heading) {
    for (const HeadingEntry& e : s) {
      mh = std::max(mh, std::abs(e.dh));
      turn_lo_ = std::min(turn_lo_, e.dh), turn_hi_ = std::max(turn_hi_, e.dh);
    }
  }
  if (mh >= g.nh) throw std::invalid_argument("planner: a step turns more than a full turn");
  reach_xy_ = m_;
  px_ = g.nx + 2 * m_;
  py_ = g.ny + 2 * m_;
  plane_stride_ = wholeLines<float>(static_cast<std::size_t>(px_) * py_ + kernels::slack());
  volume_ = plane_stride_ * static_cast<std::size_t>(g.nh);
  for (const auto& s : p.stencils.plane) {
    Kernel k;
    for (const PlaneEntry& e : s) {
      k.offset.push_back(static_cast<long>(e.dy) * px_ + e.dx);
      k.weight.push_back(static_cast<float>(p.discount * e.p));  // discounted here, once
      k.row_lo = std::min(k.row_lo, e.dy), k.row_hi = std::max(k.row_hi, e.dy);
    }
    plane_.push_back(k);
  }
  // A turn's offsets from plane 0 to the planes it mixes, per heading
  // (headings wrap).
  for (int ih = 0; ih < g.nh; ++ih) {
    for (const auto& s : p.stencils.heading) {
      Kernel k;
      for (const HeadingEntry& e : s) {
        k.offset.push_back(((ih + e.dh) % g.nh + g.nh) % g.nh * static_cast<long>(plane_stride_));
        k.weight.push_back(static_cast<float>(e.p));
      }
      turn_.push_back(k);
    }
  }
  // Actions that turn alike read the same planes: one after the other, those
  // planes are still in the L1 cache.
  for (int a = 0; a < p.actions; ++a) order_.push_back(a);
  auto bins = [&](int a) {
    std::vector<int> dh;
    for (const HeadingEntry& e : p.stencils.heading[static_cast<std::size_t>(a)])
      dh.push_back(e.dh);
    return dh;
  };
  std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) { return bins(a) < bins(b); });
  states_ = static_cast<std::size_t>(g.states());
  value_.assign(states_, 0.0f);
  for (auto& v : values_) v.assign(volume_ + kernels::slack(), 0.0f);
  mixed_.assign(kFront + plane_stride_, 0.0f);
  best_.assign(plane_stride_, 0.0f);
  policy_.assign(volume_ * static_cast<std::size_t>(horizon_) + kernels::slack(), 0);
  costsChanged();
}

void GridSolver::costsChanged() {
  action_cost_.assign(p_.action_cost.begin(), p_.action_cost.end());
  toPadded(p_.state_cost, state_cost_);
  // Called at every pose: without a terminal cost the volume is zeroed in
  // place, not padded from a vector of zeros made for the call; when the
  // horizon is cut short (a TwoScaleSolver's fine stages) setTerminal() sets
  // the terminal before every solve, so it is left alone.
  if (horizon_ != p_.horizon && !terminal_.empty()) return;
  if (p_.terminal.empty()) {
    terminal_.assign(volume_ + kernels::slack(), 0.0f);
  } else {
    toPadded(p_.terminal, terminal_);
  }
}

std::size_t GridSolver::paddedIndex(int state) const {
  const GridSpec& g = p_.grid;
  const int ih = state / (g.nx * g.ny), iy = (state / g.nx) % g.ny, ix = state % g.nx;
  return static_cast<std::size_t>(ih) * plane_stride_ + static_cast<std::size_t>(iy + m_) * px_ +
         static_cast<std::size_t>(ix + m_);
}

void GridSolver::setTerminal(int y_lo, int y_hi, int h_first, int h_count,
                             const std::function<void(int iy, int ih, float* row)>& fill) {
  const GridSpec& g = p_.grid;
  const StageRange r{std::max(0, y_lo), std::min(g.ny - 1, y_hi),
                     h_count >= g.nh ? 0 : (h_first % g.nh + g.nh) % g.nh, std::min(h_count, g.nh)};
  for (int n = 0; n < r.h_count; ++n) {
    const int ih = (r.h_first + n) % g.nh;
    for (int iy = r.y_lo; iy <= r.y_hi; ++iy) {
      fill(iy, ih, terminal_.data() + paddedIndex(g.index(0, iy, ih)));
    }
  }
  fillPad(terminal_.data(), r);
}

void GridSolver::toPadded(const std::vector<double>& in, AlignedBuffer<float>& out) const {
  const GridSpec& g = p_.grid;
  // Every cell of every row is written: only the first call allocates.
  if (out.size() != volume_ + kernels::slack()) out.assign(volume_ + kernels::slack(), 0.0f);
  for (int ih = 0; ih < g.nh; ++ih) {
    for (int y = 0; y < py_; ++y) {
      const int iy = std::clamp(y - m_, 0, g.ny - 1);  // edges clamp
      const double* src = &in[static_cast<std::size_t>(g.index(0, iy, ih))];
      float* dst =
          &out[static_cast<std::size_t>(ih) * plane_stride_ + static_cast<std::size_t>(y) * px_];
      std::fill(dst, dst + m_, static_cast<float>(src[0]));
      std::transform(src, src + g.nx, dst + m_, [](double x) { return static_cast<float>(x); });
      std::fill(dst + m_ + g.nx, dst + px_, static_cast<float>(src[g.nx - 1]));
    }
  }
}

void GridSolver::fillPad(float* v, const StageRange& r) const {
  const GridSpec& g = p_.grid;
  for (int n = 0; n < r.h_count; ++n) {
    float* plane = v + static_cast<std::size_t>((r.h_first + n) % g.nh) * plane_stride_;
    auto row = [&](int y) { return plane + static_cast<std::size_t>(y) * px_; };
    for (int iy = r.y_lo; iy <= r.y_hi; ++iy) {
      float* cells = row(iy + m_);
      std::fill(cells, cells + m_, cells[m_]);
      std::fill(cells + m_ + g.nx, cells + px_, cells[m_ + g.nx - 1]);
    }
    if (r.y_lo == 0) {
      for (int y = 0; y < m_; ++y) std::copy(row(m_), row(m_ + 1), row(y));
    }
    if (r.y_hi == g.ny - 1) {
      for (int y = m_ + g.ny; y < py_; ++y) std::copy(row(m_ + g.ny - 1), row(m_ + g.ny), row(y));
    }
  }
}

void GridSolver::extractValue(const float* v, const StageRange& r) {
  const GridSpec& g = p_.grid;
  for (int n = 0; n < r.h_count; ++n) {
    const int ih = (r.h_first + n) % g.nh;
    for (int iy = r.y_lo; iy <= r.y_hi; ++iy) {
      const float* cells = v + paddedIndex(g.index(0, iy, ih));
      std::copy(cells, cells + g.nx, &value_[static_cast<std::size_t>(g.index(0, iy, ih))]);
    }
  }
}

void GridSolver::solve() {
  const GridSpec& g = p_.grid;
  std::vector<StageRange> all(static_cast<std::size_t>(horizon_), {0, g.ny - 1, 0, g.nh});
  run(all);
}

void GridSolver::solveFrom(int start, int margin, int heading_margin) {
  const GridSpec& g = p_.grid;
  if (heading_margin < 0) heading_margin = margin;
  const int ih0 = start / (g.nx * g.ny), iy0 = (start / g.nx) % g.ny;
  std::vector<StageRange> ranges;
  for (int k = 0; k < horizon_; ++k) {
    StageRange r;
    r.y_lo = std::max(0, iy0 - k * reach_xy_ - margin);
    r.y_hi = std::min(g.ny - 1, iy0 + k * reach_xy_ + margin);
    r.h_count = std::min(g.nh, k * (turn_hi_ - turn_lo_) + 1 + 2 * heading_margin);
    r.h_first =
        r.h_count == g.nh ? 0 : ((ih0 + k * turn_lo_ - heading_margin) % g.nh + g.nh) % g.nh;
    ranges.push_back(r);
  }
  run(ranges);
}

void GridSolver::sweep(const float* v, bool greedy, float* out) {
  const GridSpec& g = p_.grid;
  const StageRange all{0, g.ny - 1, 0, g.nh};
  backupStage(v, all, greedy, policy_.data(), out);
  fillPad(out, all);
}

int GridSolver::solvePolicyIteration(double tolerance, int max_rounds, int max_sweeps) {
  if (!(p_.discount < 1.0)) {
    throw std::invalid_argument("planner: policy iteration needs a discount below 1");
  }
  const GridSpec& g = p_.grid;
  backups_ = 0;
  // The value starts from the last solve's stage 0 (any finite start converges).
  float* cur = values_[0].data();
  float* next = values_[1].data();
  if (!pi_started_) {
    pi_started_ = true;
    std::fill(values_[0].begin(), values_[0].end(), 0.0f);
    sweep(cur, true, next);  // greedy on zero
    std::swap(cur, next);
  }
  // The policy at the states (not the pad) is what has to settle.
  auto same_policy = [&](const std::vector<std::uint8_t>& before) {
    for (int ih = 0; ih < g.nh; ++ih) {
      for (int iy = 0; iy < g.ny; ++iy) {
        const std::size_t j = paddedIndex(g.index(0, iy, ih));
        if (!std::equal(&before[j], &before[j] + g.nx, &policy_[j])) return false;
      }
    }
    return true;
  };
  int round = 0;
  for (round = 1; round <= max_rounds; ++round) {
    // Evaluate the policy: backups under it until the value settles (the pad
    // holds copies of states, so it can be compared too).
    for (int k = 0; k < max_sweeps; ++k) {
      sweep(cur, false, next);
      float moved = 0.0f;
      for (std::size_t j = 0; j < volume_; ++j) moved = std::max(moved, std::abs(next[j] - cur[j]));
      std::swap(cur, next);
      if (moved < tolerance) break;
    }
    // Improve it: greedy on the evaluated value; done when no action changes.
    const std::vector<std::uint8_t> before(policy_.begin(), policy_.begin() + volume_);
    sweep(cur, true, next);
    const bool stable = same_policy(before);
    std::swap(cur, next);
    if (stable) break;
  }
  if (cur != values_[0].data()) std::swap(values_[0], values_[1]);
  extractValue(values_[0].data(), {0, g.ny - 1, 0, g.nh});
  return std::min(round, max_rounds);
}

void GridSolver::run(const std::vector<StageRange>& ranges) {
  backups_ = 0;
  const float* in = terminal_.data();
  for (int stage = horizon_ - 1; stage >= 0; --stage) {
    // Stage 0 ends in values_[0], where policy iteration starts.
    float* out = values_[stage % 2].data();
    const StageRange& r = ranges[static_cast<std::size_t>(stage)];
    backupStage(in, r, true, &policy_[static_cast<std::size_t>(stage) * volume_], out);
    fillPad(out, r);
    in = out;
  }
  extractValue(in, ranges.front());
}

void GridSolver::backupStage(const float* v, const StageRange& r, bool greedy, std::uint8_t* policy,
                             float* out) {
  const GridSpec& g = p_.grid;
  // Spans start on a whole cache line: every mixing load and store, and every
  // load and store of the best values, lies on whole lines.
  // The rows of the range as one flat span of the padded plane; the pad
  // columns inside it are computed too, and overwritten by fillPad (so are the
  // cells up to a line before the span's first, outside the range).
  const std::size_t j0 = lineStart<float>(static_cast<std::size_t>(r.y_lo + m_) * px_ + m_);
  const std::size_t j1 = static_cast<std::size_t>(r.y_hi + m_) * px_ + m_ + g.nx;
  for (int n = 0; n < r.h_count; ++n) {
    const int ih = (r.h_first + n) % g.nh;
    const std::size_t plane = static_cast<std::size_t>(ih) * plane_stride_;
    float* best = best_.data();
    std::uint8_t* arg = policy + plane;
    for (const int a : order_) {
      // Mix the next value over this action's turn (the same for every
      // heading; headings wrap), on the rows the plane kernel will read.
      const Kernel& turn = turn_[static_cast<std::size_t>(ih * p_.actions + a)];
      const Kernel& kernel = plane_[static_cast<std::size_t>(ih * p_.actions + a)];
      const std::size_t m0 =
          lineStart<float>(static_cast<std::size_t>(r.y_lo + m_ + kernel.row_lo) * px_);
      const std::size_t m1 = static_cast<std::size_t>(r.y_hi + m_ + kernel.row_hi + 1) * px_;
      float* mixed = mixed_.data() + kFront;
      kernels::weightedSum(mixed + m0, v + m0, turn.offset.data(), turn.weight.data(),
                           turn.entries(), m1 - m0);
      // Then over the plane kernel of this heading and action: keeping the
      // best action, or where the held policy takes this one.
      const float cost = action_cost_[static_cast<std::size_t>(a)];
      if (greedy) {
        kernels::backup(best + j0, arg + j0, mixed + j0, kernel.offset.data(), kernel.weight.data(),
                        kernel.entries(), cost, static_cast<std::uint8_t>(a), a == order_.front(),
                        j1 - j0);
      } else {
        kernels::policyBackup(best + j0, arg + j0, mixed + j0, kernel.offset.data(),
                              kernel.weight.data(), kernel.entries(), cost,
                              static_cast<std::uint8_t>(a), j1 - j0);
      }
    }
    backups_ += static_cast<std::size_t>(p_.actions) * (r.y_hi - r.y_lo + 1) * g.nx;
    kernels::finish(out + plane + j0, state_cost_.data() + plane + j0, best + j0, j1 - j0);
  }
}

}  // namespace planner
}  // namespace prismbot
