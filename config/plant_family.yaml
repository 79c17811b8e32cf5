# The plant family: every robot the thesis' observations cannot tell apart from
# the one they describe, for `prismbot_eval --plant-family config/plant_family.yaml`.
# A member draws each parameter below uniformly in its range, switches on the
# effect it belongs to, and is solved (prismbot_solve_plant) so that it, too,
# measured the thesis' way, gives Table 5.1 back; a draw that cannot is rejected
# and counted. Ranges that observations bound say which; the rest are what a
# real vibration robot on a real rig plausibly has, with the reason.
base: plant_default.yaml  # the nominal member; relative to this file
members: 8                # K when --members is not given
seed: 1                   # member k is the same robot in every run
ranges:
  # s. Not in the table (the solve keeps a step's spread whatever it is);
  # section 5.1 says a disturbance does not outlive a step or two.
  noise.tau: [0.05, 0.5]
  # s. Carry-over into the next step; the 0/0 rows bound the sum to about
  # 4 ms (a larger sum is rejected by the solve).
  latency.command: [0.0, 0.002]
  spin_up.tau: [0.001, 0.002]
  spin_up.tau_down: [0.001, 0.002]
  # s. Cancels in the table (poses are stamped at exposure); Motive's solve and
  # a ROS hop at 120 Hz span this.
  latency.mocap: [0.0, 0.016]
  # A lurch within a step: Table 5.1's spreads allow a depth of about 0.2.
  lurch.depth: [0.0, 0.2]
  lurch.period: [0.2, 0.4]
  # Uneven floor: grip 5 % at most (spreads again) and a curvature of up to
  # 0.3 /m from uneven grip under the two sides.
  floor.amplitude: [0.0, 0.05]
  floor.turn_bias: [0.0, 0.3]
  # Charge used when a run starts (the table is the robot at that charge; it
  # weakens during the run at the base file's rate).
  battery.initial_used: [0.0, 0.6]
  # The hard members: what changed between the collection and the run.
  # rad. Motive aligns a new rigid body's x axis with the world's x axis at
  # creation, so its heading is off by however the robot was placed then, and
  # again each time the body is redefined or a marker re-glued (the thesis
  # robot folds itself: markers move). And a vibration robot's forward is
  # where it walks, not a face of its body: Table 5.1's 30000/30000 step
  # already walks 3 degrees to the right. 0.45 rad is a robot set down
  # 26 degrees off the tape line when its body was made.
  session.yaw_offset: [-0.45, 0.45]
  # Motion against the collection's floor: another patch of floor, worn legs.
  session.grip: [0.8, 1.1]
  # (A member draws in this order: a range added here, last, leaves every
  # earlier draw of every member as it was.)
  # The robot's own senses (the radio's imu and battery topics): no IMU or
  # voltage log of a Prism bot exists, so wide. deg/s: a MEMS gyro's bias
  # after the firmware's calibration at rest, and the shaking at full duty of
  # eccentric masses on a body of a few grams (g for the accelerometer's); V:
  # a small cell's sag at full load.
  imu.gyro_bias: [-2.0, 2.0]
  imu.gyro_vibration: [2.0, 40.0]
  imu.acc_vibration: [0.1, 3.0]
  battery.voltage_sag: [0.05, 0.4]
