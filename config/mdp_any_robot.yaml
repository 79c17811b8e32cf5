# config/mdp.yaml (a new command at every pose, decision instant) for a robot
# of any placement of its motors: the heading error from the robot's direction
# of travel and no action predicted to travel less than 6 mm a step, as
# config/mdp_step_any_robot.yaml had them until it let the 4 mm steps in (git
# show 4eb8f10:config/mdp_step_any_robot.yaml); for three or four motors the
# 32 actions that cover the rest (action_count). From that file it also took
# the progress reward, the terminal weight and the discount (w_progress 150,
# w_terminal 10, discount 0.95; not changed with it since): without a terminal cost the staggered
# robot wanders from the path (22.3 mm on the tuning peanut, seeds 101-102,
# and 265 mm on the figure-8 in the morphology experiment); with it 4.87 and
# 5.22 mm on the tuning peanut and ellipse. On the other robots' tables
# (same paths and seeds) it changed little: thesis 0.62/0.65 -> 0.59/0.62 mm
# (35.6 -> 31.9 mm/s), three motors 0.42/0.41 -> 0.42/0.40, four 0.48/0.50 ->
# 0.47/0.47, damaged 0.33/0.35 -> 0.38/0.36 (prismbot_eval --seeds 2
# --first-seed 101 --command-period 0 --start-facing travel, the morphology
# experiment's models). Not tuned further: the every-pose row of
# tools/morphology_experiment.sh. Every field is described in config/mdp.yaml.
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
