# config/mdp.yaml (a new command at every pose, decision instant) for a robot
# of any placement of its motors: the heading error from the robot's direction
# of travel, no action predicted to travel less than 6 mm a step, a progress
# reward and a terminal weight; for three or four motors the 32 actions that
# cover the rest (action_count). Every field is described in config/mdp.yaml;
# how the values were chosen: docs/results/2026-12-22-config-tuning.md.
mdp:
  model_file: ""
  step: 0.5
  w1: 300
  w2: 30000
  w_heading: 1
  bias_tau: 2
  bias_limit: 0.003
  w_progress: 150
  w_terminal: 10
  discount: 0.95
  horizon: 10
  solver: backward_induction
  decision: instant
  nx: 41
  ny: 41
  nh: 36
  cell: 0.0025
  coarse_from: 3
  coarse_cell_factor: 2
  coarse_heading_factor: 2
  lookahead: 0.5
  heading_from: travel
  levels: []  # the model file's pwm_levels: a network plans over the grid it was fitted on
  action_count: 32
  min_travel: 0.006
