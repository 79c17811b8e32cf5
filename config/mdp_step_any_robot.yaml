# The MDP controller with one command per model step for a robot of any
# placement of two motors (config/robots/*.yaml): the thesis' cost plus a
# squared cross-track term (w1_squared; the score is an RMS, and a linear cost
# lets one large excursion pay for several small errors), no action the model
# predicts to travel less than 4 mm a step (a robot that cannot turn without
# travelling otherwise finds standing still cheapest and stalls), a reward for
# progress, a terminal weight and a longer discount and horizon. No heading
# term (w_heading 0): a robot whose motors push it sideways travels in
# another direction under each command, so no one heading is right for it;
# heading_from: travel still centres the grid ahead along its straight travel.
# The same file runs every robot of two motors; not tuned per robot. Every
# field is described in config/mdp.yaml; how the values were chosen:
# docs/results/2026-12-22-config-tuning.md.
mdp:
  model_file: ""
  step: 0.5
  w1: 300
  w1_squared: 100000
  w2: 20000
  w_heading: 0
  bias_tau: 0
  bias_limit: 0.003
  w_progress: 150
  w_terminal: 5
  discount: 0.99
  horizon: 20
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
  min_travel: 0.004
