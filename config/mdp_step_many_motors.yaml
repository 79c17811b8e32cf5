# config/mdp_step_any_robot.yaml for robots of three or four motors: the
# weights that file had before its squared cross-track term (w_heading 1,
# bias_tau 2, horizon 10; the three- and four-motor rows of the morphology
# experiment come from these). Horizon 16 over 32 actions took a median 9.6 ms
# a solve on the four-motor table here (another run beside it), over the
# frame, and that file's new weights stalled the four-motor table on the
# tuning peanut and ellipse (0 of 3 laps, seeds 101-103). It plans over the
# 32 actions whose predicted steps cover what the robot can do (of the 64 or
# 81 commands of the collection's grid, a table's cells or the network's
# grid) and 36 heading bins: a solve's time grows with both, and these keep every shipped robot's median within one 120 Hz frame
# here (4.0-5.2 ms on this 2-core AMD EPYC; with 48 actions and 72 bins 14-18
# ms; tools/morphology_experiment.sh prints the solve times). The network plans
# over the levels it was trained on (levels: [], its file's pwm_levels): over 7
# levels per motor it extrapolated, and failed the four-motor robot (34.4 mm at
# 11.6 mm/s). Not tuned per robot.
# Every field is described in config/mdp.yaml.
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
