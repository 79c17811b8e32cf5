#include "prismbot/control/mdp_strategy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace prismbot {
namespace control {

void validate(const MdpParams& p) {
  auto check = [](bool ok, const char* name, const char* why) {
    if (!ok) throw std::invalid_argument(std::string("mdp/") + name + ": " + why);
  };
  check(std::isfinite(p.w1) && p.w1 >= 0, "w1", "must be a finite number >= 0");
  check(std::isfinite(p.w2) && p.w2 >= 0, "w2", "must be a finite number >= 0");
  check(p.discount > 0 && p.discount <= 1, "discount", "must be in (0, 1]");
  check(p.horizon >= 1 && p.horizon <= 100, "horizon", "must be in [1, 100] steps");
  check(p.grid.nx >= 3 && p.grid.ny >= 3 && p.grid.nh >= 4, "grid",
        "needs at least 3 x 3 cells and 4 headings");
  check(p.grid.cell > 0 && p.grid.cell < 1, "grid/cell", "must be in (0, 1) m");
  check(p.lookahead >= 0 && p.lookahead <= 1, "lookahead", "must be in [0, 1]");
  for (double l : p.levels) check(l >= 0 && l <= 65535, "levels", "each must be in [0, 65535]");
}

MdpStrategy::MdpStrategy(const MdpParams& params, std::shared_ptr<const MotionModel> model)
    : params_(params), model_(std::move(model)) {
  validate(params_);
  if (!model_) throw std::invalid_argument("mdp: no motion model");
  if (params_.actions.empty()) params_.actions = model_->measuredPairs();
  if (params_.actions.empty()) {  // a network answers any pair: plan over the levels' grid
    for (double l : params_.levels) {
      for (double r : params_.levels) {
        params_.actions.push_back(MotorPwm{static_cast<unsigned>(l), static_cast<unsigned>(r)});
      }
    }
  }
  if (params_.actions.empty()) throw std::invalid_argument("mdp/levels: the action set is empty");
  for (const MotorPwm& a : params_.actions) {
    steps_.push_back(model_->predict(a));  // throws for a pair a table does not hold
    mean_travel_ = std::max(mean_travel_, steps_.back().mean.head<2>().norm());
  }
  problem_.grid = params_.grid;
  problem_.actions = static_cast<int>(steps_.size());
  problem_.stencils = buildSeparableStencils(problem_.grid, steps_);
  problem_.state_cost.assign(static_cast<std::size_t>(problem_.grid.states()), 0.0);
  for (const MotorPwm& a : params_.actions) {
    const double sum = static_cast<double>(a.left) + static_cast<double>(a.right);
    // The thesis' speed term; standing still (sum 0) costs as much as a double can hold sensibly.
    problem_.action_cost.push_back(sum > 0 ? std::exp(std::min(params_.w2 / sum, 50.0))
                                           : std::exp(50.0));
  }
  problem_.discount = params_.discount;
  problem_.horizon = params_.horizon;
  solver_ = std::make_unique<GridSolver>(problem_);
}

MotorPwm MdpStrategy::decide(double, const Pose2D& pose, const TrackingError& error,
                             const Path& path) {
  GridSpec& g = problem_.grid;
  // Centre the window where the robot will be halfway through the horizon.
  const double ahead = params_.lookahead * params_.horizon * mean_travel_ * 0.5;
  const double cx = pose.x + ahead * std::cos(pose.yaw), cy = pose.y + ahead * std::sin(pose.yaw);
  g.origin_x = cx - 0.5 * (g.nx - 1) * g.cell;
  g.origin_y = cy - 0.5 * (g.ny - 1) * g.cell;
  const double reach = std::hypot(g.nx * g.cell, g.ny * g.cell);
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const Eigen::Vector2d p(g.origin_x + ix * g.cell, g.origin_y + iy * g.cell);
      const PathProjection proj =
          path.nearestInRange(p, error.path_position - reach, error.path_position + reach);
      for (int ih = 0; ih < g.nh; ++ih) {
        problem_.state_cost[static_cast<std::size_t>(g.index(ix, iy, ih))] =
            params_.w1 * proj.distance + std::abs(wrapAngle(g.headingOf(ih) - proj.heading));
      }
    }
  }
  auto stateOf = [&](const Pose2D& q) {
    const int ix =
        std::clamp(static_cast<int>(std::lround((q.x - g.origin_x) / g.cell)), 0, g.nx - 1);
    const int iy =
        std::clamp(static_cast<int>(std::lround((q.y - g.origin_y) / g.cell)), 0, g.ny - 1);
    int ih = static_cast<int>(std::floor((wrapAngle(q.yaw) + M_PI) / g.headingBin()));
    ih = std::clamp(ih, 0, g.nh - 1);
    return g.index(ix, iy, ih);
  };
  const int start = stateOf(pose);
  solver_->costsChanged();
  solver_->solveFrom(start);
  const int action = solver_->firstAction(start);
  // The predicted mean path, for rviz.
  plan_.assign(1, pose);
  for (int k = 0; k < params_.horizon; ++k) {
    const Pose2D& q = plan_.back();
    const Eigen::Vector3d& d =
        steps_[static_cast<std::size_t>(solver_->action(k, stateOf(q)))].mean;
    const double c = std::cos(q.yaw), s = std::sin(q.yaw);
    plan_.push_back(
        Pose2D{q.x + c * d.x() - s * d.y(), q.y + s * d.x() + c * d.y(), wrapAngle(q.yaw + d.z())});
  }
  return params_.actions[static_cast<std::size_t>(action)];
}

}  // namespace control
}  // namespace prismbot
