# config/mdp_step_any_robot.yaml for robots of three or four motors: the
# weights that file had before its squared cross-track term (w_heading 1,
# bias_tau 2, horizon 10). It plans over the 32 actions whose predicted steps
# cover what the robot can do (of the 64 or 81 commands of the collection's
# grid) and 36 heading bins: a solve's time grows with both. The network plans
# over the levels it was trained on (levels: [], its file's pwm_levels). Not
# tuned per robot. Every field is described in config/mdp.yaml; how the values
# were chosen: docs/results/2026-12-22-config-tuning.md.
mdp:
  model_file: ""
  step: 0.5
  w1: 300
  w2: 20000
  w_heading: 1
  bias_tau: 2
  bias_limit: 0.003
  w_progress: 150
  w_terminal: 10
  discount: 0.95
  horizon: 10
  solver: backward_induction
  decision: held
  nx: 41
  ny: 41
  nh: 36
  cell: 0.003
  coarse_from: 3
  coarse_cell_factor: 2
  coarse_heading_factor: 2
  lookahead: 0.5
  heading_from: travel
  levels: []  # the model file's pwm_levels, the collection's: a network plans where it was trained
  action_count: 32  # the 32 actions whose predicted steps cover the rest (planner/action_selection.h)
  min_travel: 0.006
