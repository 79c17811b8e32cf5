# config/mdp_step.yaml for robots of three or four motors: the same planner
# and weights, over the 48 actions whose predicted steps cover what the robot
# can do (of 7^3 = 343 or 7^4 = 2401 on the network's levels, of 64 or 256 on
# a table's cells): a solve's time grows with the action count, and 48 keeps
# every shipped robot's within one 120 Hz frame (tools/morphology_experiment.sh
# prints the solve times). Not tuned per robot. Every other field and its
# meaning: config/mdp_step.yaml.
mdp:
  model_file: ""
  step: 0.5
  w1: 100
  w2: 20000
  bias_tau: 0
  bias_limit: 0.003
  w_progress: 0
  w_terminal: 0
  discount: 0.9
  horizon: 10
  solver: backward_induction
  decision: held
  nx: 41
  ny: 41
  nh: 72
  cell: 0.003
  coarse_from: 3
  coarse_cell_factor: 2
  coarse_heading_factor: 2
  lookahead: 0.5
  levels: [0, 5000, 10000, 15000, 20000, 25000, 30000]
  action_count: 48  # the 48 actions whose predicted steps cover the rest (planner/action_selection.h)
