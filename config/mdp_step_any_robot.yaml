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
# First chosen on the first staggered robot (its back axis at 60 degrees) over
# w1 100-800, w_progress 0-3000, w_terminal 0-20, discount 0.9/0.95,
# min_travel 0-6 mm, w_heading 0.25-1, nh 36/72, horizon 10-20. Then, on the
# 90-degree staggered robot and the thesis and crossed-wire robots (their
# morphology-experiment models), w1_squared 1e4-1e6, w_heading 0/0.25/1,
# horizon 10-24, bias_tau 0/2, lookahead 0.2-0.8, min_travel 2.5-6 mm, grid
# 41-61 cells, by prismbot_eval --start-facing travel --seeds 10 --first-seed
# 101 on the tuning peanut and the tuning ellipse: min_travel 6 mm, discount
# 0.95, horizon 16, w_terminal 10 (git show 4eb8f10:config/mdp_step_any_robot.yaml).
# Those values kept the staggered robot out of its 4 mm steps, which halve
# its speed for less error but with noise trap it: it alternates two of them
# and drifts off a bend (README). This file lets them in again with a longer
# discount (0.99) and horizon (20) and a lighter terminal weight (5): the
# horizon is what frees the traps. Horizon 20 was first seen on the figure-8
# (seeds 1-20, solves not charged), so this choice is not blind to the
# evaluation path; it was then checked on the tuning paths alone. Tuning
# peanut/ellipse, seeds 101-110, solves not charged (--planner-time 0),
# table: staggered 2.92/3.34 mm at 13.5-13.6 mm/s (the 6 mm values 4.19/4.59
# at 20.6), thesis robot 1.16/1.12 (1.26/1.22). Horizon 16 with the same
# values made 2.80/3.33 and 1.17/1.22, and horizon 24 3.34/3.79 and 1.16/1.21;
# on 30 seeds (101-130) the staggered robot's network does not finish 1 and
# 8 of the 30 laps at horizon 16, and finishes every one at horizon 20
# (3.08/3.48 mm; table 3.00/3.41). w_terminal 10 at horizon 20: 2.94/3.45
# and 1.16/1.12. The same file runs every robot of two motors in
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
