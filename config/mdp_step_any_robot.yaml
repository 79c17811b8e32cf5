# The MDP controller with one command per model step for a robot of any
# placement of two motors (config/robots/*.yaml): the thesis' cost with the
# heading error taken from the robot's direction of travel (the model's
# fastest step: a robot whose motors push it sideways travels off its body
# axis), no action the model predicts to travel less than 6 mm a step (a robot
# that cannot turn without travelling otherwise finds standing still cheapest
# and stalls), a reward for progress, a terminal weight and a longer discount.
# Chosen on the first staggered robot (its back axis at 60 degrees; the model of a
# 20-repeat collection) over w1 100-800, w_progress 0-3000, w_terminal 0-20,
# discount 0.9/0.95, min_travel 0-6 mm, w_heading 0.25-1, nh 36/72, horizon
# 10-20, by prismbot_eval --start-facing travel on the tuning peanut and the
# tuning ellipse, tuning seeds 101-105 (2.32 and 2.41 mm at 22 mm/s; the
# thesis' mdp_step.yaml stalls there); never the figure-8, the other paths or
# the evaluation seeds. The same file runs every robot of two motors in
# tools/morphology_experiment.sh; not tuned per robot. Every field is described
# in config/mdp.yaml.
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
  nh: 72
  cell: 0.003
  coarse_from: 3
  coarse_cell_factor: 2
  coarse_heading_factor: 2
  lookahead: 0.5
  heading_from: travel
  levels: [0, 10000, 20000, 30000]
  action_count: 0  # 0: every action; n: the n whose predicted steps cover the rest (robots of 3-4 motors)
  min_travel: 0.006
