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
      nominal_steps_ = std::move(planned.steps);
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
      nominal_steps_.push_back(model_->predict(a));  // throws for a pair a table does not hold
    }
  }
  // Keeps the actions (and their predicted steps) at `kept`, in that order.
  auto keepActions = [this](const std::vector<std::size_t>& kept) {
    std::vector<MotorPwm> actions;
    std::vector<planner::StepGaussian> steps;
    for (std::size_t i : kept) {
      actions.push_back(params_.actions[i]);
      steps.push_back(nominal_steps_[i]);
    }
    params_.actions = std::move(actions);
    nominal_steps_ = std::move(steps);
  };
  if (params_.min_travel > 0) {
    std::vector<std::size_t> moving;
    for (std::size_t i = 0; i < nominal_steps_.size(); ++i) {
      if (nominal_steps_[i].mean.head<2>().norm() >= params_.min_travel) moving.push_back(i);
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
    keepActions(
        planner::coveringActions(nominal_steps_, static_cast<std::size_t>(params_.action_count)));
  }
  std::vector<Eigen::Vector3d> means;
  auto set = std::make_shared<StepSet>();
  for (const planner::StepGaussian& st : nominal_steps_) {
    set->mean_travel = std::max(set->mean_travel, st.mean.head<2>().norm());
    means.push_back(st.mean);
  }
  if (params_.heading_from == "travel") set->travel_offset = travelDirection(means);
  base_travel_offset_ = set->travel_offset;
  set->steps = nominal_steps_;
  if (params_.session.enabled) {
    session_ = std::make_unique<planner::SessionModel>(params_.session);
    snapshot_.enabled = true;
    for (planner::StepGaussian& st : set->steps) st = session_->apply(st);
  }
  steps_ = std::move(set);
  costs_ = weights_ = prismbot::control::costWeights(params_);
  SolveInput start;
  start.weights = costs_, start.steps = steps_;
  auto make = [&] {
    auto sol = std::make_unique<Solution>();
    planner::GridProblem& problem = sol->problem;
    problem.grid = params_.grid;
    problem.actions = static_cast<int>(nominal_steps_.size());
    problem.state_cost.assign(static_cast<std::size_t>(problem.grid.states()), 0.0);
    if (params_.w_progress > 0 || params_.w_terminal > 0) {
      problem.terminal.assign(problem.state_cost.size(), 0.0);
    }
    problem.discount = params_.discount;
    problem.horizon = params_.horizon;
    makeCurrent(*sol, start);
    if (params_.replan_period > 0) {
      // One solve now, on no costs, so that the first decision's does not also
      // fault in the solver's memory (some 1 ms more on this machine): a robot's
      // first pose is answered as fast as any.
      sol->solver->solveFrom(problem.grid.index(problem.grid.nx / 2, problem.grid.ny / 2, 0), 1);
    }
    return sol;
  };
  front_ = make();
  if (params_.replan_period > 0) back_ = make();  // the solves ahead's
  if (params_.learn.enabled)
    online_ = std::make_unique<planner::OnlineSteps>(nominal_steps_, params_.learn);
}

void MdpStrategy::makeCurrent(Solution& s, const SolveInput& in) const {
  if (s.w2 != in.weights.w2) {
    // The thesis' speed term; standing still (sum 0) costs as much as a double can hold sensibly.
    s.problem.action_cost.clear();
    for (const MotorPwm& a : params_.actions) {
      const double sum = a.total();
      s.problem.action_cost.push_back(sum > 0 ? std::exp(std::min(in.weights.w2 / sum, 50.0))
                                              : std::exp(50.0));
    }
    s.w2 = in.weights.w2;
  }
  if (s.steps != in.steps) {  // a new StepSet: the stencils and a solver on them (about a solve)
    s.problem.stencils = buildSeparableStencils(s.problem.grid, in.steps->steps);
    s.solver =
        std::make_unique<planner::TwoScaleSolver>(s.problem, in.steps->steps, params_.coarse);
    s.steps = in.steps;
    s.frame.valid = false;  // a new solver holds no values yet
  }
  s.costs_version = in.costs_version;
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

void MdpStrategy::updateSteps(bool learnt) {
  auto set = std::make_shared<StepSet>(*steps_);
  set->steps = online_ ? online_->all() : nominal_steps_;
  if (session_) {
    for (planner::StepGaussian& st : set->steps) st = session_->apply(st);
    // Unless learning changed them, the steps stand while none has moved by
    // the tolerance: new stencils cost about a solve.
    const double tol = params_.session.rebuild_tolerance;
    const double xy = tol * params_.grid.cell, yaw = tol * params_.grid.headingBin();
    bool moved = learnt;
    for (std::size_t a = 0; a < set->steps.size() && !moved; ++a) {
      const Eigen::Vector3d dm = (set->steps[a].mean - steps_->steps[a].mean).cwiseAbs();
      const Eigen::Vector3d ds = (set->steps[a].stddev - steps_->steps[a].stddev).cwiseAbs();
      moved =
          dm.x() > xy || dm.y() > xy || dm.z() > yaw || ds.x() > xy || ds.y() > xy || ds.z() > yaw;
    }
    if (!moved) return;
    set->travel_offset = base_travel_offset_ + session_->rotation();
    set->mean_travel = 0.0;
    for (const planner::StepGaussian& st : set->steps)
      set->mean_travel = std::max(set->mean_travel, st.mean.head<2>().norm());
  }
  steps_ = std::move(set);
}

void MdpStrategy::reset() {
  bias_ = 0.0, last_t_ = NAN, last_decision_t_ = NAN;
  had_values_ = false, first_pose_t_ = NAN;
  front_->frame.valid = false;
  ++costs_version_;  // a solve ahead still running is not taken up
  {
    std::lock_guard<std::mutex> lock(ahead_mutex_);
    last_input_.reset();
    back_ready_ = false;
  }
  session_window_.restart();
}

MdpStrategy::SolveInput MdpStrategy::inputNow(double t, const Pose2D& pose,
                                              const TrackingError& error, const Path& path) const {
  SolveInput in;
  in.t = t, in.pose = pose, in.error = error, in.path = &path, in.bias = bias_;
  in.weights = costs_, in.costs_version = costs_version_, in.steps = steps_;
  in.front = currentFrame();
  return in;
}

MdpStrategy::Frame MdpStrategy::currentFrame() const {
  Frame f = front_->frame;
  if (front_->steps != steps_ || front_->costs_version != costs_version_) f.valid = false;
  return f;
}

MotorPwm MdpStrategy::decide(double t, const Pose2D& pose, const TrackingError& error,
                             const Path& path) {
  {
    std::lock_guard<std::mutex> lock(weights_mutex_);
    if (new_weights_) {  // a live change: this decision's costs are built with it
      costs_ = *new_weights_;
      new_weights_.reset();
      ++costs_version_;
      front_->frame.valid = false;  // the values are the old costs
    }
  }
  if (back_) {
    // The solve ahead's values, once made (on the steps and costs now, and
    // newer than the values in hand), are the decisions' from here on. Never
    // waits for the solve ahead's thread (it may be held off a core with the
    // lock): a decision that finds it taken leaves the values to the next.
    std::unique_lock<std::mutex> lock(ahead_mutex_, std::try_to_lock);
    if (lock.owns_lock() && back_ready_) {
      back_ready_ = false;
      if (back_->frame.valid && back_->steps == steps_ && back_->costs_version == costs_version_ &&
          (!front_->frame.valid || back_->frame.t >= front_->frame.t))
        std::swap(front_, back_);
    }
  }
  bool changed = false, learnt = false;
  if (session_) {
    // The model's step (learnt, where learning is on) of the action held since the last pose.
    planner::StepGaussian held;
    if (last_action_ >= 0) {
      const auto a = static_cast<std::size_t>(last_action_);
      held = online_ ? online_->current(last_action_) : nominal_steps_[a];
    }
    const std::size_t before = session_->accepted();
    session_window_.onPose(t, pose, last_action_ >= 0 ? &held : nullptr, params_.step, *session_);
    changed = session_->accepted() != before;
    if (changed || session_->rejected() != snapshot_.rejected) {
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
  if (online_ && learnFrom(t, pose)) changed = learnt = true;
  // New steps: a decision that solves plans on them; one that reuses the
  // values in hand keeps their steps until the solve ahead (a step moved by
  // a tenth of a cell).
  if (changed) updateSteps(learnt);
  if (params_.bias_tau > 0) {
    const double dt = std::isfinite(last_t_) ? std::clamp(t - last_t_, 0.0, params_.bias_tau) : 0.0;
    bias_ += error.cross_track * dt / params_.bias_tau;  // integral: settles at a zero mean
    bias_ = std::clamp(bias_, -params_.bias_limit, params_.bias_limit);
    last_t_ = t;
  }
  if (back_ && !front_->frame.valid && !had_values_) {
    // No values yet since the start (or a reset): the robot stands still
    // until the first solve ahead ends (a pose or two), where a decision
    // would make the pose after it wait for a full solve; past replan_period
    // without one, a decision solves.
    if (!std::isfinite(first_pose_t_)) first_pose_t_ = t;
    if (t - first_pose_t_ < params_.replan_period) {
      ++stills_;
      plan_.assign(1, pose);
      last_decision_t_ = t, last_pose_ = pose, last_action_ = -1;
      std::unique_lock<std::mutex> lock(ahead_mutex_, std::try_to_lock);
      if (lock.owns_lock()) last_input_ = inputNow(t, pose, error, path);
      return MotorPwm::zeros(motors());
    }
  }
  SolveInput in = inputNow(t, pose, error, path);
  int action = -1;
  if (params_.replan_period > 0 && front_->frame.valid &&
      t - front_->frame.t < params_.replan_period) {
    action = reusedAction(pose);
    if (action >= 0) ++reuses_;
  }
  if (action < 0) action = solveNow(in);
  had_values_ = true;
  const MotorPwm command = finishDecision(t, pose, action);
  if (back_) {
    in.front = currentFrame();  // the frame this decision left
    std::unique_lock<std::mutex> lock(ahead_mutex_, std::try_to_lock);  // as above
    if (lock.owns_lock()) last_input_ = std::move(in);
  }
  return command;
}

bool MdpStrategy::prepareNext() {
  if (!back_) return false;
  SolveInput in;
  {
    std::lock_guard<std::mutex> lock(ahead_mutex_);
    if (!last_input_ || back_ready_) return false;  // none yet, or one not yet taken up
    in = *last_input_;
  }
  if (!solveDue(in)) return false;
  solveAt(*back_, in);
  ++ahead_;
  std::lock_guard<std::mutex> lock(ahead_mutex_);
  back_ready_ = true;
  return true;
}

bool MdpStrategy::solveDue(const SolveInput& in) const {
  // Solved again once the values are replan_ahead as old, or the robot that
  // far from where they placed it, of what a decision may use.
  const Frame& f = in.front;
  return !f.valid || in.t - f.t >= params_.replan_ahead * params_.replan_period ||
         frameDistance(f, inFrame(f, in.pose)) >= params_.replan_ahead * params_.replan_cells;
}

int MdpStrategy::solveNow(const SolveInput& in) {
  solveAt(*front_, in);
  const Frame& f = front_->frame;
  return params_.decision == "instant"
             ? instantAction(*front_, f.x, f.y, f.h)
             : front_->solver->firstAction(params_.grid.index(f.x, f.y, f.h));
}

void MdpStrategy::solveAt(Solution& sol, const SolveInput& in) {
  makeCurrent(sol, in);
  const planner::GridSpec& g = sol.problem.grid;
  const Pose2D& pose = in.pose;
  const Path& path = *in.path;
  const StepSet& steps = *sol.steps;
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
  const double ahead = params_.lookahead * params_.horizon * steps.mean_travel * 0.5;  // m
  const double travel = g.headingOf(robot_h) + steps.travel_offset;  // rad, planning frame
  const double ahead_u = ahead * std::cos(travel) / g.cell;          // cells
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
  sol.cell_off_path.resize(cells), sol.cell_heading.resize(cells), sol.cell_progress.resize(cells);
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const Eigen::Vector2d p(ox + g.cell * (c * ix - s * iy), oy + g.cell * (s * ix + c * iy));
      double distance = 0, heading = 0, along = 0;
      path.distanceAndHeadingInRange(p, in.error.path_position - reach,
                                     in.error.path_position + reach, distance, heading, along);
      // Progress from the robot's path position, m (wrapped on a closed path).
      double progress = along - in.error.path_position;
      if (path.closed()) progress -= path.length() * std::round(progress / path.length());
      const std::size_t k = static_cast<std::size_t>(iy) * g.nx + ix;
      const double off = distance + in.bias;  // m
      sol.cell_off_path[k] = in.weights.w1 * std::abs(off) + in.weights.w1_squared * off * off;
      sol.cell_heading[k] = wrapAngle(heading - rot);  // the path's heading in the planning frame
      sol.cell_progress[k] = progress;
    }
  }
  for (int ih = 0; ih < g.nh; ++ih) {
    const double h = wrapAngle(g.headingOf(ih) + steps.travel_offset);
    double* stage = &sol.problem.state_cost[static_cast<std::size_t>(ih) * cells];
    for (std::size_t k = 0; k < cells; ++k) {
      stage[k] =
          sol.cell_off_path[k] + in.weights.w_heading * std::abs(wrapNear(h - sol.cell_heading[k]));
    }
    if (!sol.problem.terminal.empty()) {
      double* end = &sol.problem.terminal[static_cast<std::size_t>(ih) * cells];
      for (std::size_t k = 0; k < cells; ++k) {
        end[k] = params_.w_terminal * stage[k] - params_.w_progress * sol.cell_progress[k];
      }
    }
  }
  const int start = g.index(robot_x, robot_y, robot_h);
  sol.solver->costsChanged();
  if (stationary) {
    sol.solver->solvePolicyIteration();
  } else {
    // The margin around the robot whose stage-0 values the instant decision
    // reads: its neighbours, and with reuse every cell the robot may reach
    // before the next solve and theirs.
    const int margin = !instant ? 0
                       : params_.replan_period > 0
                           ? static_cast<int>(std::ceil(params_.replan_cells)) + 2
                           : 1;
    sol.solver->solveFrom(start, margin);
  }
  ++solves_;
  sol.frame = Frame{true, in.t, ox, oy, rot, c, s, robot_x, robot_y, robot_h};
}

}  // namespace control
}  // namespace prismbot
