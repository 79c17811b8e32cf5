# config/mdp_step.yaml for robots of three or four motors: the same planner
# and weights, over the 48 actions whose predicted steps cover what the robot
# can do (of the 64 or 256 commands of the collection's four levels, a
# table's cells or the network's grid): a solve's time grows with the action
# count, and 48 keeps every shipped robot's within one 120 Hz frame
# (tools/morphology_experiment.sh prints the solve times). The network plans
# over the levels it was trained on: over 7 levels per motor it extrapolated,
# and failed the four-motor robot (34.4 mm at 11.6 mm/s; on these, 1.71 mm at
# 25.1 mm/s, prismbot_eval --plant config/plant_four.yaml). Not tuned per
# robot. Every other field and its meaning: config/mdp_step.yaml.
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
  levels: [0, 10000, 20000, 30000]  # the collection's: a network plans where it was trained
  action_count: 48  # the 48 actions whose predicted steps cover the rest (planner/action_selection.h)
