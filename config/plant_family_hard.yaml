# A harder plant family than plant_family.yaml: the same robot, solved to give
# Table 5.1 back, in sessions further from the one it was collected in. Read
# by `prismbot_eval --plant-family config/plant_family_hard.yaml`, drawn as
# plant_family.yaml is (each parameter uniform in its range, the member solved
# with the session's changes at zero). What is the same as plant_family.yaml
# is what Table 5.1 bounds; what is wider is what a table cannot see, with the
# reason.
base: plant_default.yaml  # the nominal member; relative to this file
members: 8                # K when --members is not given
seed: 2                   # another draw than plant_family.yaml's
ranges:
  # Bounded by the table, as in plant_family.yaml.
  noise.tau: [0.05, 0.5]           # s
  latency.command: [0.0, 0.002]    # s
  spin_up.tau: [0.001, 0.002]      # s
  spin_up.tau_down: [0.001, 0.002] # s
  latency.mocap: [0.0, 0.016]      # s
  lurch.depth: [0.0, 0.2]
  lurch.period: [0.2, 0.4]         # s
  floor.amplitude: [0.0, 0.05]
  floor.turn_bias: [0.0, 0.3]      # 1/m
  # A battery anywhere from full to nearly flat when the run starts (the table
  # is the robot at the run's starting charge; a flat battery drains the same
  # way, and what it costs in speed against the collection is session.grip).
  battery.initial_used: [0.0, 0.9]
  # rad. A rigid body made with the robot set down anywhere within 46 degrees
  # of the world's x axis (plant_family.yaml: 26), or a marker moved that far
  # round the body's centre.
  session.yaw_offset: [-0.8, 0.8]
  # Speed against the collection: another floor (a smoother one slips), worn
  # legs and a battery further down than the collection's (Table 5.1's robot
  # at 80 % of its charge used walks about 0.85 as fast).
  session.grip: [0.6, 1.15]
  # rad/m. A steady curvature of the walk: a worn or re-glued leg, a rig that
  # slopes across (0.6 /m walks a circle of 1.7 m radius when told to go
  # straight: about a fifth of the figure-8's own curvature at its tips).
  session.turn_bias: [-0.6, 0.6]
