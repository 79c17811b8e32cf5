# The MDP controller with one command per model step for a robot of any
# placement of two motors (config/robots/*.yaml): the thesis' cost plus a
# squared cross-track term (w1_squared; the score is an RMS, and a linear cost
# lets one large excursion pay for several small errors), no action the model
# predicts to travel less than 6 mm a step (a robot that cannot turn without
# travelling otherwise finds standing still cheapest and stalls), a reward for
# progress, a terminal weight and a longer discount and horizon. No heading
# term (w_heading 0): a robot whose motors push it sideways travels in
# another direction under each command, so no one heading is right for it;
# heading_from: travel still centres the grid ahead along its straight travel.
# First chosen on the first staggered robot (its back axis at 60 degrees) over
# w1 100-800, w_progress 0-3000, w_terminal 0-20, discount 0.9/0.95,
# min_travel 0-6 mm, w_heading 0.25-1, nh 36/72, horizon 10-20. Then, on the
# 90-degree staggered robot and the thesis and crossed-wire robots (their
# morphology-experiment models), w1_squared 1e4-1e6, w_heading 0/0.25/1,
# horizon 10-24, bias_tau 0/2, lookahead 0.2-0.8, min_travel 2.5-6 mm, grid
# 41-61 cells: by prismbot_eval --start-facing travel --seeds 10 --first-seed
# 101 on the tuning peanut and the tuning ellipse, never the figure-8, the
# other paths or the evaluation seeds. These values against the previous
# ones (w_heading 1, bias_tau 2, horizon 10, no squared term), table and
# network: staggered 4.20/4.68 and 4.29/4.80 mm at 20-21 mm/s (were 5.28/5.78
# and 5.39/5.88 at 22-23), thesis 1.32/1.23 and 1.32/1.24 at 33-34 (were
# 1.46/1.43 and 1.45/1.45 at 31), crossed wires 1.27/1.27 and 1.26/1.24 (were
# 1.39/1.40 and 1.39/1.42). Letting the 4 mm steps back in (min_travel 4 mm)
# halves the staggered robot's speed (12.6-13.0 mm/s) for 2.80/3.26 and
# 2.88/3.37 mm; on the figure-8 the robot then creeps by them and the network
# does not finish 2 of 10 laps (README, the morphology experiment): not
# taken. The lookahead leaves the robot near the back of the
# fine window at this horizon; 0.3 (further in) was worse on the staggered
# robot (4.82/5.52). The same file runs every robot of two motors in
# tools/morphology_experiment.sh; not tuned per robot. Every field is
# described in config/mdp.yaml.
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
  w_terminal: 10
  discount: 0.95
  horizon: 16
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
