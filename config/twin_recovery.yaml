# Hidden robots for scripts/twin_recovery: every effect fit_plant identifies,
# drawn at random (uniformly in each range) on top of plant_default.yaml, so
# that a recovery test cannot pass by varying only what the estimators
# already handle. A robot nobody here chose: another table (a damaged build),
# any correlation time, a lurch slower than a step, more jitter, delays of a
# few ms, a draining battery. A draw the plant solver cannot solve is drawn
# again and counted.
# SI units: m, rad, s; PWM raw.
base: plant_default.yaml  # relative to this file
ranges:
  # The table: every cell's mean scaled by one factor per side of the robot
  # (a weak or strong leg turns it), spreads by one factor.
  table.left_scale: [0.7, 1.15]
  table.right_scale: [0.7, 1.15]
  table.spread_scale: [0.8, 1.4]
  # s: from far shorter than a step to a step.
  noise.tau: [0.05, 0.5]
  # Lurch: on in half the draws; its period anywhere fit_plant searches.
  lurch.probability: 0.5
  lurch.period: [0.2, 2.0]
  lurch.depth: [0.05, 0.2]
  # s: a radio hop, motors spinning up and down.
  latency.command: [0.0, 0.004]
  spin_up.tau: [0.001, 0.004]
  spin_up.tau_down: [0.001, 0.004]
  # s: Motive's solve and a ROS hop; cancels in every statistic (stamped at
  # exposure), but fit_plant reads it from each pose's arrival.
  latency.mocap: [0.0, 0.016]
  # Battery: draining in half the draws, from any starting charge; capacity in
  # s of running at full duty (a full charge in 10 to 40 min).
  battery.probability: 0.5
  battery.capacity: [600, 2400]
  battery.initial_used: [0.0, 0.6]
  # m and rad per frame.
  mocap.position_noise: [0.00001, 0.00004]
  mocap.yaw_noise: [0.0005, 0.002]
