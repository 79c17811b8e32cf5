// The thesis' MDP controller on a learned model: at every decision, a grid of
// states is laid around where the robot will be, each (cell, heading) costs
// w1 * |cross-track error| + |heading error| against the path, each action
// exp(w2 / (sum of the motors' PWM)); the 10-step discounted problem is solved by
// backward induction over the model's Gaussian transitions and the first action
// of the policy at the robot's state is sent.
#pragma once

#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "prismbot/common/motor_pwm.h"
#include "prismbot/control/strategy.h"
#include "prismbot/planner/action_selection.h"
#include "prismbot/planner/grid_solver.h"
#include "prismbot/planner/motion_model.h"
#include "prismbot/planner/online_steps.h"
#include "prismbot/planner/session_model.h"
#include "prismbot/planner/two_scale_solver.h"

namespace prismbot {
namespace control {

struct MdpParams {
  std::string model_file;
  double step = 0.5;  // s: the planner's step; the model's dt must equal it
  double w1 = 100.0;  // 1/m: weight of the cross-track error against the heading error (rad)
  // 1/m^2: weight of the squared cross-track error (0: the thesis' cost, which
  // is linear in it). The figure scored is an RMS, which a linear cost
  // undervalues: it trades one large excursion for several small errors.
  double w1_squared = 0.0;
  double w_heading = 1.0;  // weight of the heading error (rad; 1: the thesis' cost)
  double w2 = 20000.0;     // PWM: the speed term exp(w2 / (sum of the motors' PWM))
  // Integral action (0: off, the thesis): the planner aims at the path shifted
  // by the integral of the robot's cross-track error over bias_tau (s), which
  // drives a steady offset that the learned model's errors leave to zero; the
  // shift is bounded by bias_limit (m), so a bad stretch cannot wind it up.
  double bias_tau = 0.0;
  double bias_limit = 0.003;
  // Beyond the thesis' cost (0 keeps it exact): a reward per metre of progress
  // along the path over the horizon, as a terminal cost -w_progress * (s_end -
  // s_now) (the telescoped sum of per-step progress), and a terminal weight
  // that charges the end state's path cost that many times more (a stand-in
  // for the steps beyond the horizon).
  double w_progress = 0.0;  // 1/m
  double w_terminal = 0.0;  // multiples of the end state's stage cost
  double discount = 0.9;
  int horizon = 10;
  // backward_induction: the finite horizon above, only the states the robot can
  // reach (fast: every pose); policy_iteration: the thesis' infinite-horizon
  // solve of every state (slow: for one command per step).
  std::string solver = "backward_induction";
  // How the action is picked from the solved values. held (the thesis): the
  // first step of the policy, the action as if it were held a whole step.
  // instant: for a new command at every pose, where an action lasts one pose
  // before the next decision: the action whose instantaneous effect lowers the
  // cost-to-go most, action cost + gradient . mean step + 1/2 trace(spread x
  // curvature) of the stage-0 values at the robot (the short-step limit of the
  // same backup, taken from the grid by differences).
  std::string decision = "held";
  planner::GridSpec grid;  // nx, ny, nh, cell; placed at each solve
  // Reusing a solve (decision instant only): a decision within replan_period
  // (s) of the last solve, the robot within replan_cells cells (and heading
  // bins) of where that solve placed it, takes the instant action from that
  // solve's values at the robot's pose in its frame (interpolated between
  // the cells around it) instead of solving again. The values are the same
  // problem's: the path and the model do not move, only the robot does (a
  // third of a millimetre a pose). 0: a solve at every decision.
  double replan_period = 0.0;
  double replan_cells = 1.0;
  // Between decisions (prepareNext) the next solve is made ahead of need, at
  // the last decision's pose, once the values in hand are this fraction of
  // either limit old or far.
  double replan_ahead = 0.75;
  // The steps from coarse.from on solved on a coarser grid (see
  // two_scale_solver.h); from 0: the exact solve of the whole horizon.
  planner::CoarseStages coarse;
  double lookahead = 0.5;  // fraction of the horizon's travel to centre the grid ahead
  // What the heading error is measured from. body (the thesis): the robot's x
  // axis. travel: where the model predicts the robot goes when it goes
  // straight (common/travel_direction.h), for a robot whose motors push it off
  // its body axis (two motors staggered on one side travel some 74 degrees off
  // it); the grid's lookahead follows the same direction.
  std::string heading_from = "body";
  std::vector<MotorPwm> actions;  // empty: the model's measured pairs (a table), or
  // every motor at each of these (a network; []: the grid its file records)
  std::vector<double> levels = {0, 10000, 20000, 30000};
  // PWM levels to plan at between the levels of the grid the model was fitted
  // on (its file's pwm_levels, not `levels`), each motor's, with the model's
  // steps interpolated there (planner/between_levels.h); [] (the thesis): only
  // the model's own. A robot whose commands travel in far-apart directions
  // zig-zags between them; commands in between give it the directions in
  // between.
  std::vector<double> between_levels;
  // 0: plan over every action above. n: over the n whose predicted steps
  // cover the model's best (planner/action_selection.h): a robot of more
  // motors has levels^motors commands and a solve's time grows with them.
  int action_count = 0;
  // m per step: actions whose predicted mean translation is shorter are left
  // out (0: every action, the thesis). A robot that cannot turn without
  // travelling (staggered motors) otherwise finds standing still cheaper than
  // any turn that drifts it off the path, and stalls.
  double min_travel = 0.0;
  planner::OnlineLearningParams learn;  // learning while it runs (one command per step only)
  // The session model (planner/session_model.h): a rotation, a speed scale, a
  // turn scale and a turn bias shared by every action, estimated from every
  // step the robot makes and applied to the planner's steps; learning while it
  // runs, where on, learns what is left after it.
  planner::SessionModelParams session;
};

void validate(const MdpParams& p);  // throws std::invalid_argument naming the parameter

// The cost weights a user retunes live (dynamic_reconfigure): the stage cost's
// and the speed term's. The rest of MdpParams shapes the problem (its grid,
// actions, horizon, terminal) and is read once at start.
struct MdpCostWeights {
  double w1 = 0, w1_squared = 0, w_heading = 0, w2 = 0;  // as MdpParams
};
MdpCostWeights costWeights(const MdpParams& p);
// Throws std::invalid_argument naming the weight ("mdp/w1: ...").
void validate(const MdpCostWeights& w);

// The session model's estimate at its last observation, for another thread
// (the controller's diagnostics) to read while the planner runs.
struct SessionSnapshot {
  bool enabled = false;
  unsigned long accepted = 0, rejected = 0;
  double rotation = 0, rotation_sd = 0;    // rad
  double scale = 1, scale_sd = 0;          // against the model's
  double curvature = 0, curvature_sd = 0;  // rad/m
};

class MdpStrategy : public Strategy {
 public:
  MdpStrategy(const MdpParams& params, std::shared_ptr<const planner::MotionModel> model);
  const planner::MotionModel& model() const { return *model_; }
  // The planning problem of the last decision's values (its grid, kernels and costs).
  const planner::GridProblem& problem() const { return front_->problem; }
  MotorPwm decide(double t, const Pose2D& pose, const TrackingError& error,
                  const Path& path) override;
  // With replan_period: the solve for the next decisions, at the last
  // decision's pose, once the values in hand are replan_ahead of the way to
  // either limit or planned on steps or costs since changed. It solves into
  // values of its own, which the first decision after it takes up; so it may
  // run on another thread while decisions go on (preparesConcurrently):
  // decide() on one thread, prepareNext() on one other. The first solve too:
  // until it ends (at most replan_period) the robot stands still (zeros).
  bool prepareNext() override;
  bool preparesConcurrently() const override { return params_.replan_period > 0; }
  std::string name() const override { return "mdp"; }
  int motors() const override { return model_->robot().motors; }
  // The session model is kept: it describes the robot, not the run. The
  // decisions' thread, as decide().
  void reset() override;
  // The planner's thread only; sessionSnapshot() from any thread.
  const planner::SessionModel* session() const { return session_.get(); }
  SessionSnapshot sessionSnapshot() const {
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    return snapshot_;
  }
  // New cost weights from any thread (validated here: throws
  // std::invalid_argument naming the weight), taken by the next decide().
  void setCostWeights(const MdpCostWeights& w);
  MdpCostWeights costWeights() const;
  // The planner's steps now (the session model's and learning's applied), in action order.
  const std::vector<planner::StepGaussian>& steps() const { return steps_->steps; }
  // The commands planned over, in action order (the scores' order).
  const std::vector<MotorPwm>& actions() const { return params_.actions; }
  // decision instant: every action's score at the robot in the last decision
  // (the instantaneous rate of cost-to-go; the action sent is the lowest).
  const std::vector<double>& instantScores() const { return scores_; }
  // Decisions that solved, and that reused the last solve (replan_period).
  unsigned long solves() const { return solves_; }  // every solve, ahead or in a decision
  unsigned long solvesAhead() const { return ahead_; }
  unsigned long reuses() const { return reuses_; }
  // Decisions that stood still for the first values (replan_period: the
  // first solve is made ahead, not in a decision).
  unsigned long stills() const { return stills_; }
  // The mean path predicted under the policy from the last decision (world frame).
  std::vector<Pose2D> plan() const override { return plan_; }

 private:
  // The planner's steps as a solve plans on them: each action's Gaussian, the
  // fastest one's travel and the heading error's reference. Never changed
  // once made: a change (the session model's, learning's) is a new one.
  struct StepSet {
    std::vector<planner::StepGaussian> steps;
    double mean_travel = 0.0;    // m per step of the fastest action
    double travel_offset = 0.0;  // rad: the heading error's reference from the body x axis
  };
  // A solve's planning frame: world position of cell (ix, iy) is
  // (ox, oy) + R(rot) (ix, iy) cell; the robot was placed at (x, y, h).
  struct Frame {
    bool valid = false;
    double t = 0, ox = 0, oy = 0, rot = 0, c = 1, s = 0;
    int x = 0, y = 0, h = 0;
  };
  // What a solve makes and a decision reads: the steps it planned on, its
  // problem (stencils, costs), its solver's values and its frame. Two with
  // replan_period: the decisions read the front one while a solve ahead fills
  // the back one (its solver refers to its problem: never moved).
  struct Solution {
    std::shared_ptr<const StepSet> steps;
    unsigned long costs_version = 0;  // of the cost weights its costs were made with
    double w2 = NAN;                  // of problem.action_cost
    planner::GridProblem problem;
    std::unique_ptr<planner::TwoScaleSolver> solver;
    Frame frame;
    // Per grid cell at its solve: path cost, path heading, progress.
    std::vector<double> cell_off_path, cell_heading, cell_progress;
  };
  // What a solve needs of a decision: its pose and path, the aim's shift,
  // the cost weights and the steps then.
  struct SolveInput {
    double t = 0;
    Pose2D pose;
    TrackingError error;
    const Path* path = nullptr;
    double bias = 0;  // m
    MdpCostWeights weights;
    unsigned long costs_version = 0;
    std::shared_ptr<const StepSet> steps;
    Frame front;  // the frame of the values the decision read
  };

  MdpParams params_;
  std::shared_ptr<const planner::MotionModel> model_;
  mutable std::mutex weights_mutex_;
  std::optional<MdpCostWeights> new_weights_;  // under weights_mutex_, until the next decide()
  MdpCostWeights weights_;                     // under weights_mutex_: the latest set
  MdpCostWeights costs_;                       // the decisions': the weights they plan with
  unsigned long costs_version_ = 0;            // the decisions': changes of the cost weights
  std::shared_ptr<const StepSet> steps_;       // the decisions': the steps now
  std::unique_ptr<Solution> front_, back_;
  // A solution's steps (stencils and solver) and action costs made the input's.
  void makeCurrent(Solution& s, const SolveInput& in) const;
  std::vector<Pose2D> plan_;
  double bias_ = 0.0;  // m, the integrated cross-track error: the aim's shift
  double last_t_ = NAN;
  // Learning while it runs: the last decision's time, pose and action; true
  // when enough was learnt to plan on it.
  bool learnFrom(double t, const Pose2D& pose);
  // The planner's steps from the model's (learnt, and through the session
  // model), a new StepSet when they changed; `learnt`: learning changed them
  // (else only a session estimate that moved a step far enough counts).
  void updateSteps(bool learnt);
  std::vector<planner::StepGaussian> nominal_steps_;  // the model's, for the kept actions
  double base_travel_offset_ = 0.0;                   // rad: travel_offset of the model itself
  std::unique_ptr<planner::SessionModel> session_;
  planner::SessionWindow session_window_;
  mutable std::mutex snapshot_mutex_;
  SessionSnapshot snapshot_;
  // decision instant: the action at grid cell (x, y) and heading bin h of a
  // solution (every action's score there into scores_).
  int instantAction(const Solution& s, int x, int y, int h) const;
  // The stage-0 value's gradient and curvature at a state (cells, heading bins).
  struct ValueSlope {
    double gx = 0, gy = 0, gh = 0, hxx = 0, hyy = 0, hhh = 0, hxy = 0;
  };
  ValueSlope slopeAt(const Solution& s, int x, int y, int h) const;
  // Every action's score from a slope, the robot at `heading` (rad, planning
  // frame), into scores_; returns the lowest's action.
  int bestAction(const Solution& s, const ValueSlope& d, double heading) const;
  // The instant action at `pose` from the front solution's values, or -1
  // when the pose is too far from where that solve placed the robot.
  int reusedAction(const Pose2D& pose) const;
  // The rest of a decision: the predicted plan, the last decision's record, the command.
  MotorPwm finishDecision(double t, const Pose2D& pose, int action);
  // A solve into `s` with the robot at the input's pose (a new frame), its
  // steps and costs made the input's first (makeCurrent).
  void solveAt(Solution& s, const SolveInput& in);
  // A solve in the decision (front): its action at the robot.
  int solveNow(const SolveInput& in);
  // A pose in a solve's frame: cells, the heading bin (continuous, bin ih's
  // centre at ih, within half a turn of the solve's), and the heading (rad).
  struct FramePose {
    double x = 0, y = 0, h = 0, heading = 0;
  };
  FramePose inFrame(const Frame& f, const Pose2D& pose) const;
  // How far it lies from where that solve placed the robot: the largest of
  // its offsets in cells and heading bins.
  double frameDistance(const Frame& f, const FramePose& p) const;
  // Whether values solved at the input's front frame are due for a solve ahead.
  bool solveDue(const SolveInput& in) const;
  SolveInput inputNow(double t, const Pose2D& pose, const TrackingError& error,
                      const Path& path) const;
  // The front solution's frame, not valid where its values were planned on
  // other steps or costs than the decisions' now (then due for a solve).
  Frame currentFrame() const;
  // Between the decisions' thread and the solves ahead: the last decision's
  // input, and the back solution's state.
  mutable std::mutex ahead_mutex_;
  std::optional<SolveInput> last_input_;  // under ahead_mutex_
  bool back_ready_ = false;               // under ahead_mutex_: solved, not yet taken up
  std::atomic<unsigned long> ahead_{0}, solves_{0};
  // Since the start or a reset: whether a decision has had values, and the
  // first pose's time (the robot stands still until the first solve ahead).
  bool had_values_ = false;
  double first_pose_t_ = NAN;
  unsigned long reuses_ = 0, stills_ = 0;
  mutable std::vector<double> scores_;  // per action: the last decision's scores
  std::unique_ptr<planner::OnlineSteps> online_;
  double last_decision_t_ = NAN;
  Pose2D last_pose_;
  int last_action_ = -1;
  unsigned long accepted_at_rebuild_ = 0;
};

}  // namespace control
}  // namespace prismbot
