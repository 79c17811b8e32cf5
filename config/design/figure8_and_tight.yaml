# A design task (format prismbot-task/1) for scripts/design_robot: the
# figure-8 the thesis robot follows, and the same figure at 0.4 of its size,
# whose bends (26 mm radius at the lobes' ends) are tighter than the thesis
# robot's tightest predicted turn (30 mm right, 45 mm left:
# scripts/plant_from_placement config/robots/prism_thesis.yaml --print).
format: prismbot-task/1
name: figure8_and_tight
# s each command is held (the MDP's model step); 0: a new command at every pose.
regime: 0.5
# Evaluation seeds per path and member (the start pose's offset and the plant's noise).
seeds: 3
# m/s: the thesis robot's speed over these paths (28.1 mm/s: scripts/design_robot
# --reference config/robots/prism_thesis.yaml); a design whose
# slowest member averages less over them is
# penalised by the shortfall (1 mm of error per mm/s).
min_speed: 0.028
paths:
  - {name: figure-8, figure8: [0.3, 0.3]}      # half-width and height, m
  - {name: tight figure-8, figure8: [0.12, 0.12]}
design:
  motors: [2, 4]        # motor counts searched (2 on the Prism firmware, 3-4 on stock)
  half_length: 0.015    # m: the body's outline, x forward, about its centre
  half_width: 0.018     # m, y left
  kinds: [left, right]  # each motor is built like one of the thesis motors
  min_spacing: 0.008    # m between motors' centres: a design with two nearer is not built (pruned)
  motor_radius: 0.0035  # m: a 7 mm coin motor's disc stays inside the outline (its centre this far in)
# plant_from_placement's assumptions, each a factor on its term (1: as its
# docstring states): a design is scored on `members` predicted plants, the
# nominal one and the rest drawn uniformly in these ranges with `seed`.
assumptions:
  members: 3
  seed: 7
  turn_per_moment: [0.7, 1.3]    # how much a push's moment turns the body (k)
  pair_interaction: [0.5, 1.5]   # the pair terms in the mean
  spread: [0.8, 1.25]            # each motor's extra variance
