# The MDP controller on a learned model (the thesis' section 4.3), for
# `controller: mdp`. Stage cost g = w1 * |cross-track error| + |heading error|
# + exp(w2 / (PWM_left + PWM_right)); discount and horizon as the thesis.
# Weights tuned by tools/tune_mdp.sh on the tuning path
# config/paths/tuning_ellipse.csv (never the figure-8), tuning seeds 101-103.
mdp:
  model_file: ""  # prismbot-model/1 file from fit_models (a Gaussian table or a network); required
  step: 0.5  # s per planning step; the model's dt must equal it
  w1: 300  # 1/m: cross-track weight against the heading error (rad)
  w2: 20000  # PWM: the speed term exp(w2 / (left + right)); larger favours faster pairs
  w_progress: 0  # 1/m: reward for progress along the path over the horizon (0: the thesis' cost)
  w_terminal: 0  # the end state's path cost counted this many extra times (0: the thesis' cost)
  discount: 0.9  # per step
  horizon: 10  # steps solved by backward induction at every decision
  solver: backward_induction  # or policy_iteration (the thesis' infinite-horizon solve; slow, for command_period = step)
  nx: 41  # planning grid cells along the planning frame's x
  ny: 41  # ... and y
  nh: 36  # heading bins over a full turn
  cell: 0.006  # m per grid cell
  lookahead: 0.5  # centre the grid this fraction of half the horizon's travel ahead of the robot
  levels: [0, 10000, 20000, 30000]  # PWM levels whose pairs a network plans over (a table: its measured pairs)
