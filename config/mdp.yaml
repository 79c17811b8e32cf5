# The MDP controller on a learned model (the thesis' section 4.3), for
# `controller: mdp` with a new command at every pose. Stage cost
# g = w1 * |cross-track error| + |heading error| + exp(w2 / (PWM_left + PWM_right));
# discount and horizon as the thesis. With a new command at every pose an
# action lasts one pose, not a step, so the action is picked by `decision:
# instant` (below). config/mdp_step.yaml holds the parameters for one command
# per model step. How the values were chosen (paths, seeds, candidates):
# docs/results/2026-12-22-config-tuning.md.
mdp:
  model_file: ""  # prismbot-model/1 file from fit_models (a Gaussian table or a network); required
  step: 0.5  # s per planning step; the model's dt must equal it
  w1: 300  # 1/m: cross-track weight against the heading error (rad)
  w1_squared: 100000  # 1/m^2: weight of the squared cross-track error, beyond the thesis' linear one (0: the thesis' cost); the score is an RMS, which a linear cost undervalues. Chosen on the tuning paths: docs/results/2026-12-22-session-model.md
  w2: 30000  # PWM: the speed term exp(w2 / (left + right)); larger favours faster pairs
  w_heading: 1  # weight of the heading error, rad (1: the thesis' cost)
  bias_tau: 2  # s: integral action, the aim shifted by the integrated cross-track error over this (0: off, the thesis)
  bias_limit: 0.003  # m: bound on that shift
  w_progress: 0  # 1/m: reward for progress along the path over the horizon (0: the thesis' cost)
  w_terminal: 0  # the end state's path cost counted this many extra times (0: the thesis' cost)
  discount: 0.9  # per step
  horizon: 10  # steps solved by backward induction at every decision
  solver: backward_induction  # or policy_iteration (the thesis' infinite-horizon solve; slow, for command_period = step)
  # held (the thesis): the policy's first action, as if held a whole step.
  # instant: the action that lowers the stage-0 cost-to-go most in the instant
  # it lasts (action cost + value gradient . mean step + 1/2 trace(spread x
  # value curvature), by differences on the grid at the robot): for a new
  # command at every pose.
  decision: instant
  nx: 41  # planning grid cells along the planning frame's x
  ny: 41  # ... and y
  nh: 36  # heading bins over a full turn
  cell: 0.0025  # m per grid cell
  # The horizon's steps from coarse_from on are solved on a grid
  # coarse_cell_factor times coarser in x-y and coarse_heading_factor times in
  # heading (0: the exact solve of every step on the grid above). 3/2/2 took
  # the controller's solve from 2.2-2.6 ms to 0.8-0.9 ms (this file) and from
  # 3.2/8.2 ms to 1.2/2.3 ms (mdp_step.yaml, table/network) with the same
  # path error on the tuning peanut, seeds 101-104, with the solve time
  # charged (prismbot_eval --planner-time measured; see docs/planner_speed.md).
  coarse_from: 3  # steps; in [0, horizon - 1]
  coarse_cell_factor: 2  # in [1, 8]
  coarse_heading_factor: 2  # divides nh
  replan_period: 0.2  # s: a decision this soon after the last solve, the robot within replan_cells of where it placed it, takes the instant action from that solve's values at the robot's pose instead of solving again (0: a solve at every decision); docs/controller.md, Reusing a solve
  replan_cells: 2  # cells (and heading bins) the robot may move from the last solve's placement before a solve; in [0.1, 8]
  replan_ahead: 0.75  # between decisions, the next solve is made at the last pose once the values are this fraction of either limit old or far; in (0, 1]
  lookahead: 0.5  # centre the grid this fraction of half the horizon's travel ahead of the robot
  heading_from: body  # the heading error from the body x axis (the thesis), or travel: from where the model says the robot goes when it goes straight, its longest step that turns less than 0.15 rad (common/travel_direction.h; motors pushing off the body axis)
  levels: [0, 10000, 20000, 30000]  # PWM levels whose pairs a network plans over ([]: the levels its file says it was fitted on, pwm_levels; a table: its measured pairs)
  between_levels: []  # PWM levels to plan at between the levels of the grid the model was fitted on (its pwm_levels; not `levels` above), its steps interpolated there (planner/between_levels.h); []: only the model's own
  action_count: 0  # 0: every action; n: the n whose predicted steps cover the rest (robots of 3-4 motors)
  min_travel: 0.004  # m per step: leave out actions predicted to travel less (0: every action); without standing still, a robot that has not yet learnt its session cannot stall
  # The session model (planner/session_model.h): what changed since the
  # collection, four numbers shared by every action, estimated from every
  # step the robot makes and applied to the planner's steps at once. Today's
  # robot makes translation s R(theta) p_xy and turn c p_yaw + k |p_xy| of the
  # model's step p; (s cos theta, s sin theta, c, k) are a Kalman filter's
  # state, starting from the collection's robot (0 rad, scales 1, no bias).
  session_model: true  # false: plan on the model as it was fitted
  session_prior_rotation_sd: 0.5  # rad: how far off the rigid body may be at the start
  session_prior_scale_sd: 0.2  # relative: speed and turn scales against the model's
  session_prior_curvature_sd: 0.5  # rad/m: a steady turn bias
  session_drift_rotation: 0.002  # rad per step: how fast the rotation may drift
  session_drift_scale: 0.002  # per step: the scales' drift (the battery drains)
  session_drift_curvature: 0.005  # rad/m per step
  session_noise_inflation: 1.5  # an observation's noise is the model's spread times this (its disturbance is correlated from step to step)
  session_noise_floor_xy: 0.0005  # m per step: no observation is trusted more
  session_noise_floor_yaw: 0.01  # rad per step
  session_gate: 6  # sigma: an observation farther from the prediction is rejected (a tracking glitch)
  session_plan_with_uncertainty: true  # the steps' spreads widened by the posterior's width (false: its mean only)
  session_window: 0.5  # s of motion per observation, at least mdp/step (with a new command at every pose, the poses' shares of their steps)
  session_rebuild_tolerance: 0.1  # the stencils are rebuilt when a step moved by this fraction of a cell or heading bin
