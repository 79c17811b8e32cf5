#include "prismbot/control/mdp_strategy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "prismbot/common/travel_direction.h"
#include "prismbot/planner/between_levels.h"

namespace prismbot {
namespace control {
namespace {

// A difference of two angles in [-pi, pi) each, wrapped to [-pi, pi).
inline double wrapNear(double d) {
  return d >= M_PI ? d - 2.0 * M_PI : (d < -M_PI ? d + 2.0 * M_PI : d);
}

}  // namespace

void validate(const MdpParams& p) {
  auto check = [](bool ok, const char* name, const char* why) {
    if (!ok) throw std::invalid_argument(std::string("mdp/") + name + ": " + why);
  };
  validate(costWeights(p));  // w1, w1_squared, w_heading, w2
  check(p.bias_tau >= 0 && p.bias_tau <= 1e4, "bias_tau", "must be in [0, 1e4] s");
  check(p.bias_limit >= 0 && p.bias_limit <= 0.1, "bias_limit", "must be in [0, 0.1] m");
  check(std::isfinite(p.w_progress) && p.w_progress >= 0, "w_progress",
        "must be a finite number >= 0");
  check(std::isfinite(p.w_terminal) && p.w_terminal >= 0, "w_terminal",
        "must be a finite number >= 0");
  check(p.discount > 0 && p.discount <= 1, "discount", "must be in (0, 1]");
  check(p.horizon >= 1 && p.horizon <= 100, "horizon", "must be in [1, 100] steps");
  check(p.grid.nx >= 3 && p.grid.ny >= 3 && p.grid.nh >= 4, "grid",
        "needs at least 3 x 3 cells and 4 headings");
  check(p.grid.cell > 0 && p.grid.cell < 1, "grid/cell", "must be in (0, 1) m");
  check(p.solver == "backward_induction" || p.solver == "policy_iteration", "solver",
        "must be backward_induction or policy_iteration");
  check(p.solver != "policy_iteration" || p.discount < 1, "discount",
        "must be below 1 for policy_iteration");
  check(p.decision == "held" || p.decision == "instant", "decision", "must be held or instant");
  check(p.heading_from == "body" || p.heading_from == "travel", "heading_from",
        "must be body or travel");
  check(p.step > 0 && p.step <= 10, "step", "must be in (0, 10] s");
  check(p.lookahead >= 0 && p.lookahead <= 1, "lookahead", "must be in [0, 1]");
  check(p.replan_period >= 0 && p.replan_period <= 10, "replan_period", "must be in [0, 10] s");
  check(p.replan_cells >= 0.1 && p.replan_cells <= 8, "replan_cells", "must be in [0.1, 8]");
  check(p.replan_ahead > 0 && p.replan_ahead <= 1, "replan_ahead", "must be in (0, 1]");
  check(p.replan_period == 0 || (p.decision == "instant" && p.solver == "backward_induction"),
        "replan_period",
        "reuses a solve for decision instant with backward_induction only (0 "
        "for the others)");
  for (double l : p.levels) check(l >= 0 && l <= 65535, "levels", "each must be in [0, 65535]");
  if (p.learn.enabled) validate(p.learn);
  if (p.session.enabled) {
    validate(p.session);
    check(p.session.window >= p.step - 1e-9, "session_window", "must span a step (>= mdp/step)");
  }
  try {
    planner::validate(p.coarse, p.grid, p.horizon);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("mdp/") + e.what());
  }
  check(!p.coarse.enabled() || p.solver == "backward_induction", "coarse_from",
        "must be 0 for policy_iteration (it has no horizon to split)");
}

MdpStrategy::MdpStrategy(const MdpParams& params, std::shared_ptr<const planner::MotionModel> model)
    : params_(params), model_(std::move(model)) {
  validate(params_);
  if (!model_) throw std::invalid_argument("mdp: no motion model");
  if (std::abs(model_->dt() - params_.step) > 1e-9) {
    throw std::invalid_argument("mdp/step: the planner plans steps of " +
                                std::to_string(params_.step) + " s but " + model_->file() +
                                " describes steps of dt " + std::to_string(model_->dt()) + " s");
  }
  if (!params_.between_levels.empty()) {
    if (model_->trainedLevels().empty()) {
      throw std::invalid_argument("mdp/between_levels: " + model_->file() +
                                  " records no grid of levels it was fitted on (pwm_levels) "
                                  "to plan between");
    }
    try {
      planner::PlannedActions planned = planner::betweenLevels(
          *model_, model_->trainedLevels(), params_.between_levels, model_->robot().motors);
      params_.actions = std::move(planned.commands);
      steps_ = std::move(planned.steps);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("mdp/between_levels: " + std::string(e.what()) + " (" +
                                  model_->file() + ")");
    }
  } else {  // the model's own commands: a table's cells, or a network's grid
    if (params_.actions.empty()) params_.actions = model_->measuredPairs();
    if (params_.actions.empty()) {   // a network answers any command: plan over the levels' grid
      if (params_.levels.empty()) {  // the grid the network was fitted on
        params_.levels = model_->trainedLevels();
        if (params_.levels.empty()) {
          throw std::invalid_argument("mdp/levels: [] plans over the levels " + model_->file() +
                                      " was fitted on, but it records none (pwm_levels: a "
                                      "scattered design); give the levels to plan over");
        }
      }
      params_.actions = levelGrid(params_.levels, model_->robot().motors);  // levels^motors > 0
    }
    for (const MotorPwm& a : params_.actions) {
      if (a.motors() != model_->robot().motors) {
        throw std::invalid_argument("mdp/actions: " + a.toString() + " is a command for " +
                                    std::to_string(a.motors()) + " motors; " + model_->file() +
                                    " models a robot of " + std::to_string(model_->robot().motors));
      }
      steps_.push_back(model_->predict(a));  // throws for a pair a table does not hold
    }
  }
  // Keeps the actions (and their predicted steps) at `kept`, in that order.
  auto keepActions = [this](const std::vector<std::size_t>& kept) {
    std::vector<MotorPwm> actions;
    std::vector<planner::StepGaussian> steps;
    for (std::size_t i : kept) {
      actions.push_back(params_.actions[i]);
      steps.push_back(steps_[i]);
    }
    params_.actions = std::move(actions);
    steps_ = std::move(steps);
  };
  if (params_.min_travel > 0) {
    std::vector<std::size_t> moving;
    for (std::size_t i = 0; i < steps_.size(); ++i) {
      if (steps_[i].mean.head<2>().norm() >= params_.min_travel) moving.push_back(i);
    }
    if (moving.empty()) {
      throw std::invalid_argument("mdp/min_travel: no action of " + model_->file() +
                                  " is predicted to travel " + std::to_string(params_.min_travel) +
                                  " m in a step");
    }
    keepActions(moving);
  }
  if (params_.action_count > 0 &&
      static_cast<std::size_t>(params_.action_count) < params_.actions.size()) {
    keepActions(planner::coveringActions(steps_, static_cast<std::size_t>(params_.action_count)));
  }
  std::vector<Eigen::Vector3d> means;
  for (const planner::StepGaussian& s : steps_) {
    mean_travel_ = std::max(mean_travel_, s.mean.head<2>().norm());
    means.push_back(s.mean);
  }
  if (params_.heading_from == "travel") travel_offset_ = travelDirection(means);
  base_travel_offset_ = travel_offset_;
  nominal_steps_ = steps_;
  if (params_.session.enabled) {
    session_ = std::make_unique<planner::SessionModel>(params_.session);
    snapshot_.enabled = true;
    for (std::size_t a = 0; a < steps_.size(); ++a) steps_[a] = session_->apply(nominal_steps_[a]);
  }
  problem_.grid = params_.grid;
  problem_.actions = static_cast<int>(steps_.size());
  problem_.stencils = buildSeparableStencils(problem_.grid, steps_);
  problem_.state_cost.assign(static_cast<std::size_t>(problem_.grid.states()), 0.0);
  setActionCosts();
  weights_ = prismbot::control::costWeights(params_);
  if (params_.w_progress > 0 || params_.w_terminal > 0) {
    problem_.terminal.assign(problem_.state_cost.size(), 0.0);
  }
  problem_.discount = params_.discount;
  problem_.horizon = params_.horizon;
  solver_ = std::make_unique<planner::TwoScaleSolver>(problem_, steps_, params_.coarse);
  if (params_.replan_period > 0) {
    // One solve now, on no costs, so that the first decision's does not also
    // fault in the solver's memory (some 1 ms more on this machine): a robot's
    // first pose is answered as fast as any.
    solver_->solveFrom(problem_.grid.index(problem_.grid.nx / 2, problem_.grid.ny / 2, 0), 1);
  }
  if (params_.learn.enabled)
    online_ = std::make_unique<planner::OnlineSteps>(nominal_steps_, params_.learn);
}

void MdpStrategy::setActionCosts() {
  problem_.action_cost.clear();
  for (const MotorPwm& a : params_.actions) {
    const double sum = a.total();
    // The thesis' speed term; standing still (sum 0) costs as much as a double can hold sensibly.
    problem_.action_cost.push_back(sum > 0 ? std::exp(std::min(params_.w2 / sum, 50.0))
                                           : std::exp(50.0));
  }
}

MdpCostWeights costWeights(const MdpParams& p) {
  return MdpCostWeights{p.w1, p.w1_squared, p.w_heading, p.w2};
}

void validate(const MdpCostWeights& w) {
  auto check = [](double v, const char* name) {
    if (!std::isfinite(v) || v < 0) {
      throw std::invalid_argument(std::string("mdp/") + name + ": must be a finite number >= 0");
    }
  };
  check(w.w1, "w1"), check(w.w1_squared, "w1_squared"), check(w.w_heading, "w_heading");
  check(w.w2, "w2");
}

void MdpStrategy::setCostWeights(const MdpCostWeights& w) {
  validate(w);
  std::lock_guard<std::mutex> lock(weights_mutex_);
  new_weights_ = w;
  weights_ = w;
}

MdpCostWeights MdpStrategy::costWeights() const {
  std::lock_guard<std::mutex> lock(weights_mutex_);
  return weights_;
}

bool MdpStrategy::learnFrom(double t, const Pose2D& pose) {
  const double interval = t - last_decision_t_;
  const double tol = params_.learn.timing_tolerance * params_.step;
  if (last_action_ >= 0 && std::abs(interval - params_.step) <= tol) {
    // The step the robot made under the last action, in its frame at the
    // start; with a session model, what is left of it in the model's terms.
    const Pose2D d = stepBetween(last_pose_, pose);
    const Eigen::Vector3d step(d.x, d.y, d.yaw);
    online_->observe(last_action_, session_ ? session_->toModel(step) : step);
  }
  if (online_->accepted() - accepted_at_rebuild_ <
      static_cast<unsigned long>(params_.learn.rebuild_every))
    return false;
  accepted_at_rebuild_ = online_->accepted();
  return true;
}

void MdpStrategy::rebuildSteps(bool learnt) {
  std::vector<planner::StepGaussian> steps = online_ ? online_->all() : nominal_steps_;
  if (session_) {
    for (planner::StepGaussian& s : steps) s = session_->apply(s);
    // Unless learning changed them, the stencils stand while no step has
    // moved by the tolerance: a rebuild costs about a solve.
    const double tol = params_.session.rebuild_tolerance;
    const double xy = tol * problem_.grid.cell, yaw = tol * problem_.grid.headingBin();
    bool moved = learnt;
    for (std::size_t a = 0; a < steps.size() && !moved; ++a) {
      const Eigen::Vector3d dm = (steps[a].mean - steps_[a].mean).cwiseAbs();
      const Eigen::Vector3d ds = (steps[a].stddev - steps_[a].stddev).cwiseAbs();
      moved =
          dm.x() > xy || dm.y() > xy || dm.z() > yaw || ds.x() > xy || ds.y() > xy || ds.z() > yaw;
    }
    if (!moved) return;
    travel_offset_ = base_travel_offset_ + session_->rotation();
    mean_travel_ = 0.0;
    for (const planner::StepGaussian& s : steps)
      mean_travel_ = std::max(mean_travel_, s.mean.head<2>().norm());
  }
  steps_ = std::move(steps);
  problem_.stencils = buildSeparableStencils(problem_.grid, steps_);
  solver_ = std::make_unique<planner::TwoScaleSolver>(problem_, steps_, params_.coarse);
  frame_.valid = false;  // a new solver holds no values yet
}

int MdpStrategy::instantAction(int x, int y, int h) const {
  // The robot at a cell centre with its heading a bin's centre.
  return bestAction(slopeAt(x, y, h), problem_.grid.headingOf(h));
}

MdpStrategy::FramePose MdpStrategy::inFrame(const Pose2D& pose) const {
  const planner::GridSpec& g = problem_.grid;
  const double dx = pose.x - frame_.ox, dy = pose.y - frame_.oy;
  FramePose f;
  f.x = (frame_.c * dx + frame_.s * dy) / g.cell;
  f.y = (-frame_.s * dx + frame_.c * dy) / g.cell;
  f.heading = wrapAngle(pose.yaw - frame_.rot);
  // Bin ih's centre at ih, unwrapped to lie within half a turn of the solve's bin.
  double dh = (f.heading + M_PI) / g.headingBin() - 0.5 - frame_.h;
  dh -= g.nh * std::round(dh / g.nh);
  f.h = frame_.h + dh;
  return f;
}

double MdpStrategy::frameDistance(const FramePose& f) const {
  return std::max({std::abs(f.x - frame_.x), std::abs(f.y - frame_.y), std::abs(f.h - frame_.h)});
}

int MdpStrategy::reusedAction(const Pose2D& pose) const {
  const planner::GridSpec& g = problem_.grid;
  const FramePose f = inFrame(pose);
  if (frameDistance(f) > params_.replan_cells) return -1;
  const int x0 = static_cast<int>(std::floor(f.x)), y0 = static_cast<int>(std::floor(f.y));
  const int h0 = static_cast<int>(std::floor(f.h));
  if (x0 < 0 || x0 + 1 >= g.nx || y0 < 0 || y0 + 1 >= g.ny) return -1;  // the window's edge
  const double tx = f.x - x0, ty = f.y - y0, th = f.h - h0;
  // The value's slope at the pose: the slopes at the eight cells around it,
  // blended trilinearly (the solve's values hold there: solveFrom's
  // margin); each action's step turned by the robot's own heading.
  ValueSlope d;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      for (int k = 0; k < 2; ++k) {
        const double w = (i ? tx : 1 - tx) * (j ? ty : 1 - ty) * (k ? th : 1 - th);
        if (w <= 0) continue;
        const ValueSlope c = slopeAt(x0 + i, y0 + j, ((h0 + k) % g.nh + g.nh) % g.nh);
        d.gx += w * c.gx, d.gy += w * c.gy, d.gh += w * c.gh;
        d.hxx += w * c.hxx, d.hyy += w * c.hyy, d.hhh += w * c.hhh, d.hxy += w * c.hxy;
      }
    }
  }
  return bestAction(d, f.heading);
}

MdpStrategy::ValueSlope MdpStrategy::slopeAt(int x, int y, int h) const {
  const planner::GridSpec& g = problem_.grid;
  const std::vector<float>& v = solver_->value();
  // Offsets to the neighbours on each axis: one each side, or only the one
  // inside where the window ends (headings wrap).
  const int x0 = x > 0 ? -1 : 0, x1 = x < g.nx - 1 ? 1 : 0;
  const int y0 = y > 0 ? -1 : 0, y1 = y < g.ny - 1 ? 1 : 0;
  auto at = [&](int dx, int dy, int dh) {
    const int ih = ((h + dh) % g.nh + g.nh) % g.nh;
    return static_cast<double>(v[static_cast<std::size_t>(g.index(x + dx, y + dy, ih))]);
  };
  const double c = at(0, 0, 0);
  ValueSlope d;
  d.gx = (at(x1, 0, 0) - at(x0, 0, 0)) / std::max(1, x1 - x0);
  d.gy = (at(0, y1, 0) - at(0, y0, 0)) / std::max(1, y1 - y0);
  d.gh = 0.5 * (at(0, 0, 1) - at(0, 0, -1));
  d.hxx = x1 - x0 == 2 ? at(1, 0, 0) - 2 * c + at(-1, 0, 0) : 0.0;
  d.hyy = y1 - y0 == 2 ? at(0, 1, 0) - 2 * c + at(0, -1, 0) : 0.0;
  d.hhh = at(0, 0, 1) - 2 * c + at(0, 0, -1);
  d.hxy = (at(x1, y1, 0) - at(x1, y0, 0) - at(x0, y1, 0) + at(x0, y0, 0)) /
          (std::max(1, x1 - x0) * std::max(1, y1 - y0));
  return d;
}

int MdpStrategy::bestAction(const ValueSlope& d, double heading) const {
  const planner::GridSpec& g = problem_.grid;
  const double hc = std::cos(heading), hs = std::sin(heading);
  std::vector<double>& scores = scores_;
  scores.resize(steps_.size());
  for (std::size_t a = 0; a < steps_.size(); ++a) {
    const Eigen::Vector3d& m = steps_[a].mean;
    const Eigen::Vector3d& sd = steps_[a].stddev;
    const double u = (hc * m.x() - hs * m.y()) / g.cell, w = (hs * m.x() + hc * m.y()) / g.cell;
    const double turn = m.z() / g.headingBin();
    // The step's spread in the planning frame (cells^2, bins^2).
    const double sx2 = sd.x() * sd.x() / (g.cell * g.cell),
                 sy2 = sd.y() * sd.y() / (g.cell * g.cell);
    const double suu = hc * hc * sx2 + hs * hs * sy2, sww = hs * hs * sx2 + hc * hc * sy2;
    const double suw = hc * hs * (sx2 - sy2);
    const double sh2 = sd.z() * sd.z() / (g.headingBin() * g.headingBin());
    scores[a] = problem_.action_cost[a] + d.gx * u + d.gy * w + d.gh * turn +
                0.5 * (d.hxx * suu + 2 * d.hxy * suw + d.hyy * sww + d.hhh * sh2);
  }
  return static_cast<int>(std::min_element(scores.begin(), scores.end()) - scores.begin());
}

MotorPwm MdpStrategy::decide(double t, const Pose2D& pose, const TrackingError& error,
                             const Path& path) {
  {
    std::lock_guard<std::mutex> lock(weights_mutex_);
    if (new_weights_) {  // a live change: this decision's costs are built with it
      params_.w1 = new_weights_->w1, params_.w1_squared = new_weights_->w1_squared;
      params_.w_heading = new_weights_->w_heading;
      if (params_.w2 != new_weights_->w2) params_.w2 = new_weights_->w2, setActionCosts();
      new_weights_.reset();
      frame_.valid = false;  // the values are the old costs
    }
  }
  bool rebuild = false, learnt = false;
  if (session_) {
    // The model's step (learnt, where learning is on) of the action held since the last pose.
    planner::StepGaussian held;
    if (last_action_ >= 0) {
      const auto a = static_cast<std::size_t>(last_action_);
      held = online_ ? online_->current(last_action_) : nominal_steps_[a];
    }
    const std::size_t before = session_->accepted();
    session_window_.onPose(t, pose, last_action_ >= 0 ? &held : nullptr, params_.step, *session_);
    rebuild = session_->accepted() != before;
    if (rebuild || session_->rejected() != snapshot_.rejected) {
      std::lock_guard<std::mutex> lock(snapshot_mutex_);
      snapshot_ = SessionSnapshot{true,
                                  session_->accepted(),
                                  session_->rejected(),
                                  session_->rotation(),
                                  session_->rotationSd(),
                                  session_->scale(),
                                  session_->scaleSd(),
                                  session_->curvature(),
                                  session_->curvatureSd()};
    }
  }
  if (online_ && learnFrom(t, pose)) rebuild = learnt = true;
  const bool reusing = params_.replan_period > 0;
  if (rebuild && reusing && frame_.valid) {
    // Rebuilt and solved ahead, between decisions (prepareNext); until then
    // the last solve's values stand (a step moved by a tenth of a cell).
    pending_rebuild_ = true, pending_learnt_ = pending_learnt_ || learnt;
  } else if (rebuild) {
    rebuildSteps(learnt || pending_learnt_);
    pending_rebuild_ = pending_learnt_ = false;
  }
  if (params_.bias_tau > 0) {
    const double dt = std::isfinite(last_t_) ? std::clamp(t - last_t_, 0.0, params_.bias_tau) : 0.0;
    bias_ += error.cross_track * dt / params_.bias_tau;  // integral: settles at a zero mean
    bias_ = std::clamp(bias_, -params_.bias_limit, params_.bias_limit);
    last_t_ = t;
  }
  last_request_ = Request{t, pose, error, &path};
  if (reusing && frame_.valid && t - frame_.t < params_.replan_period) {
    const int action = reusedAction(pose);
    if (action >= 0) {
      ++reuses_;
      return finishDecision(t, pose, action);
    }
  }
  return finishDecision(t, pose, solveAt(t, pose, error, path));
}

bool MdpStrategy::prepareNext() {
  if (params_.replan_period <= 0 || !last_request_) return false;
  if (pending_rebuild_) {
    rebuildSteps(pending_learnt_);  // invalidates the frame if the steps moved
    pending_rebuild_ = pending_learnt_ = false;
  }
  const Request& r = *last_request_;
  // Solved again once the values are replan_ahead as old, or the robot that
  // far from where they placed it, of what a decision may use.
  if (frame_.valid && r.t - frame_.t < params_.replan_ahead * params_.replan_period &&
      frameDistance(inFrame(r.pose)) < params_.replan_ahead * params_.replan_cells)
    return false;
  solveAt(r.t, r.pose, r.error, *r.path);
  ++ahead_;
  return true;
}

int MdpStrategy::solveAt(double t, const Pose2D& pose, const TrackingError& error,
                         const Path& path) {
  const planner::GridSpec& g = problem_.grid;
  const bool stationary = params_.solver == "policy_iteration";
  const bool instant = params_.decision == "instant";
  // The planning frame: rotated and shifted so that the robot sits exactly on
  // a cell centre with its heading exactly a bin centre (the stencils are the
  // same in any such frame), so the decision sees the robot's pose without
  // rounding; the window is centred where the robot will be partway into the
  // horizon.
  const int robot_h = g.binOf(pose.yaw);
  const double rot = pose.yaw - g.headingOf(robot_h);
  const double c = std::cos(rot), s = std::sin(rot);
  const double ahead = params_.lookahead * params_.horizon * mean_travel_ * 0.5;  // m
  const double travel = g.headingOf(robot_h) + travel_offset_;  // rad, planning frame
  const double ahead_u = ahead * std::cos(travel) / g.cell;     // cells
  const double ahead_v = ahead * std::sin(travel) / g.cell;
  const int robot_x =
      std::clamp(static_cast<int>(std::lround(0.5 * (g.nx - 1) - ahead_u)), 0, g.nx - 1);
  const int robot_y =
      std::clamp(static_cast<int>(std::lround(0.5 * (g.ny - 1) - ahead_v)), 0, g.ny - 1);
  // World position of cell (ix, iy): origin + R(rot) (ix, iy) cell.
  const double ox = pose.x - g.cell * (c * robot_x - s * robot_y);
  const double oy = pose.y - g.cell * (s * robot_x + c * robot_y);
  const double reach = std::hypot(g.nx * g.cell, g.ny * g.cell);
  // Per cell: the path's distance cost and its heading in the planning frame
  // (one path query a cell); then per heading plane, the cells in memory order.
  const std::size_t cells = static_cast<std::size_t>(g.nx) * g.ny;
  cell_off_path_.resize(cells), cell_heading_.resize(cells), cell_progress_.resize(cells);
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const Eigen::Vector2d p(ox + g.cell * (c * ix - s * iy), oy + g.cell * (s * ix + c * iy));
      double distance = 0, heading = 0, along = 0;
      path.distanceAndHeadingInRange(p, error.path_position - reach, error.path_position + reach,
                                     distance, heading, along);
      // Progress from the robot's path position, m (wrapped on a closed path).
      double progress = along - error.path_position;
      if (path.closed()) progress -= path.length() * std::round(progress / path.length());
      const std::size_t k = static_cast<std::size_t>(iy) * g.nx + ix;
      const double off = distance + bias_;  // m
      cell_off_path_[k] = params_.w1 * std::abs(off) + params_.w1_squared * off * off;
      cell_heading_[k] = wrapAngle(heading - rot);  // the path's heading in the planning frame
      cell_progress_[k] = progress;
    }
  }
  for (int ih = 0; ih < g.nh; ++ih) {
    const double h = wrapAngle(g.headingOf(ih) + travel_offset_);
    double* stage = &problem_.state_cost[static_cast<std::size_t>(ih) * cells];
    for (std::size_t k = 0; k < cells; ++k) {
      stage[k] = cell_off_path_[k] + params_.w_heading * std::abs(wrapNear(h - cell_heading_[k]));
    }
    if (!problem_.terminal.empty()) {
      double* end = &problem_.terminal[static_cast<std::size_t>(ih) * cells];
      for (std::size_t k = 0; k < cells; ++k) {
        end[k] = params_.w_terminal * stage[k] - params_.w_progress * cell_progress_[k];
      }
    }
  }
  const int start = g.index(robot_x, robot_y, robot_h);
  solver_->costsChanged();
  if (stationary) {
    solver_->solvePolicyIteration();
  } else {
    // The margin around the robot whose stage-0 values the instant decision
    // reads: its neighbours, and with reuse every cell the robot may reach
    // before the next solve and theirs.
    const int margin = !instant ? 0
                       : params_.replan_period > 0
                           ? static_cast<int>(std::ceil(params_.replan_cells)) + 2
                           : 1;
    solver_->solveFrom(start, margin);
  }
  ++solves_;
  frame_ = Frame{true, t, ox, oy, rot, c, s, robot_x, robot_y, robot_h};
  return instant ? instantAction(robot_x, robot_y, robot_h) : solver_->firstAction(start);
}

MotorPwm MdpStrategy::finishDecision(double t, const Pose2D& pose, int action) {
  const bool stationary = params_.solver == "policy_iteration";
  // The predicted mean path, for rviz: the stage policies along the mean
  // steps, read in the last solve's frame.
  const planner::GridSpec& g = problem_.grid;
  auto stateOf = [&](const Pose2D& q) {
    const FramePose f = inFrame(q);
    const int ix = std::clamp(static_cast<int>(std::lround(f.x)), 0, g.nx - 1);
    const int iy = std::clamp(static_cast<int>(std::lround(f.y)), 0, g.ny - 1);
    return g.index(ix, iy, g.binOf(f.heading));
  };
  plan_.assign(1, pose);
  for (int k = 0; k < params_.horizon; ++k) {
    const Pose2D& q = plan_.back();
    const int a = k == 0 ? action : solver_->action(stationary ? 0 : k, stateOf(q));
    const Eigen::Vector3d& d = steps_[static_cast<std::size_t>(a)].mean;
    plan_.push_back(afterStep(q, d.x(), d.y(), d.z()));
  }
  last_decision_t_ = t;
  last_pose_ = pose;
  last_action_ = action;
  return params_.actions[static_cast<std::size_t>(action)];
}

}  // namespace control
}  // namespace prismbot
