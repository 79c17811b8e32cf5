# The MDP controller with one command per model step (the thesis' regime,
# command_period = mdp/step). Every field is described in config/mdp.yaml; how
# the values were chosen (on the tuning paths and seeds, never the figure-8 or
# the evaluation seeds): docs/results/2026-12-22-config-tuning.md.
mdp:
  model_file: ""
  step: 0.5
  w1: 100
  w1_squared: 100000  # 1/m^2: the squared cross-track term (the score is an RMS); chosen on the tuning paths, docs/results/2026-12-22-session-model.md
  w2: 20000
  w_heading: 1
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
  heading_from: body
  levels: [0, 5000, 10000, 15000, 20000, 25000, 30000]
  action_count: 0  # 0: every action; n: the n whose predicted steps cover the rest (robots of 3-4 motors)
  min_travel: 0.004  # m per step: without the standing and near-standing actions a robot that has not yet learnt its session cannot stall (docs/results/2026-12-22-session-model.md)
  session_model: true  # the session model (every session_* field: config/mdp.yaml)
