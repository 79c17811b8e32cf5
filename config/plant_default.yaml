# The simulated Prism bot: the robot of the thesis (shared/seed), as measured.
# The plant is its observations. `table` is what was observed: one step per PWM
# pair measured the thesis' way (a collection holding each pair for one step in
# shuffled order, poses at the step's ends, then the Gaussian fit). The steady
# response and the noise the simulator runs on are hidden and solved from it
# (prismbot_solve_plant), so that the same measurement of the simulated robot
# gives this table back whatever the effects below do to it. Each effect's size
# comes from an observation, named beside it; what no observation pins is a
# range in config/plant_family.yaml, and this file holds its nominal member.
# A different robot (a replaced leg, another build) is a different file;
# scripts/fit_plant writes one from a recorded collection.
# SI units: m, rad, s; PWM is the raw firmware value.
name: prismbot_thesis

# Observed: one control step of the real robot, thesis Table 5.1
# (shared/data/prism_bot_gaussian_table_5_1.csv, mm converted to m): for each
# PWM pair, the mean and spread of (dx, dy, dyaw) in the robot frame at the
# step's start, as motion capture measured them. Between pairs the plant
# interpolates bilinearly; beyond the last level (30000) it holds the last
# level's motion.
table:
  dt: 0.5  # s per step: the thesis' top speed ~0.04 m/s against 21.55 mm at 30000/30000
  pwm_levels: [0, 10000, 20000, 30000]
  cells:
    - {left: 0, right: 0, mean: [0, 0.000001, 0], std: [0.000042, 0.000044, 0.002]}
    - {left: 0, right: 10000, mean: [0.000002, 0.000001, 0], std: [0.000079, 0.000071, 0.004]}
    - {left: 0, right: 20000, mean: [0.004289, 0.000526, 0.095], std: [0.000352, 0.000491, 0.013]}
    - {left: 0, right: 30000, mean: [0.011266, 0.002638, 0.235], std: [0.000926, 0.000606, 0.023]}
    - {left: 10000, right: 0, mean: [-0.000001, -0.000001, 0], std: [0.000278, 0.000163, 0.003]}
    - {left: 10000, right: 10000, mean: [0, 0.000001, 0], std: [0.000199, 0.000102, 0.009]}
    - {left: 10000, right: 20000, mean: [0.004289, 0.000234, 0.086], std: [0.000561, 0.000497, 0.015]}
    - {left: 10000, right: 30000, mean: [0.012533, 0.0021, 0.238], std: [0.001819, 0.001182, 0.037]}
    - {left: 20000, right: 0, mean: [0.003375, -0.000319, -0.114], std: [0.000799, 0.000571, 0.042]}
    - {left: 20000, right: 10000, mean: [0.003764, -0.000032, -0.11], std: [0.000576, 0.000503, 0.02]}
    - {left: 20000, right: 20000, mean: [0.011996, -0.000933, 0.041], std: [0.001066, 0.000696, 0.014]}
    - {left: 20000, right: 30000, mean: [0.017116, -0.000012, 0.163], std: [0.00131, 0.000723, 0.024]}
    - {left: 30000, right: 0, mean: [0.011454, 0.00045, -0.239], std: [0.000691, 0.000472, 0.04]}
    - {left: 30000, right: 10000, mean: [0.010906, 0.000157, -0.221], std: [0.000863, 0.000343, 0.031]}
    - {left: 30000, right: 20000, mean: [0.014195, -0.00192, -0.117], std: [0.001015, 0.000472, 0.027]}
    - {left: 30000, right: 30000, mean: [0.02155, -0.001207, 0.05], std: [0.001367, 0.000703, 0.02]}

physics_dt: 0.001  # s, integration step of the body

# Velocity disturbance: an Ornstein-Uhlenbeck process per body axis, its size
# solved so that each step has the table's spread. Its correlation time is not
# in the table (the gain keeps a step's spread whatever tau is). Section 5.1:
# "the current velocity had very little significance to the change in
# velocity", so a disturbance does not outlive a step: tau below the 0.5 s step.
# Figure 5.2 (the same command from the same start is predictable for ~100 mm,
# 0-2 s) holds for any tau in the family's range [0.05, 0.5] s.
noise:
  enabled: true
  tau: 0.25   # s, nominal
  scale: 1.0  # multiplies the solved spread (1: the table's)

# Carry-over of the previous command into a step: the command latency plus the
# motors' spin-down. The 0/0 rows bound it: a 0/0 step follows a moving one
# about 15 times in 16, yet Table 5.1 has it at 0.000 +- 0.042 mm. Solved and
# measured (prismbot_solve_plant), 1 ms latency and 1.5 ms spin-up reproduce the table with margin (2 ms each is at the edge of a 100-step collection); 4 ms latency
# with 3 ms spin-down already makes the 0/0 spread 3.7 times what the criterion
# allows. Figure 5.1 agrees: the robot reaches full speed "almost instantaneously".
spin_up:
  enabled: true
  tau: 0.0015      # s, first-order lag of the motors speeding up
  tau_down: 0.0015 # s, slowing down
latency:
  enabled: true
  command: 0.001  # s, host to motors: one radio packet with its ack, then the firmware
  # s, exposure to pose on the host. Not in the table (poses are stamped at
  # exposure, so a step's ends shift together); nominal of the family's
  # [0, 0.016] s, which spans Motive's solve and a ROS hop at 120 Hz.
  mocap: 0.008

# Per-side strength of the drive, each motor's PWM scaled before the table is
# read: 1 for the robot that was measured (plant_damaged_leg.yaml weakens one).
legs:
  left_gain: 1.0
  right_gain: 1.0

# Effects no observation of the thesis shows; off in the nominal robot, ranges
# in config/plant_family.yaml. When on, the solve still returns the table: the
# table then is their average over the collection. The battery excepted: the
# solve runs without it, so the table is the robot at the charge a run starts
# with (initial_used), and the battery drains from there (fit_plant adds a
# drain's share back to the bag's table: docs/simulation.md).
# Battery: a 250 mAh cell runs the robot about 20 minutes; the PWM the table
# sees is scaled down linearly with the charge used.
battery:
  enabled: false
  capacity: 1200       # s of running at full duty on one charge
  initial_used: 0.3    # fraction of the charge used when the run starts
  end_pwm_factor: 0.8  # effective PWM factor of an empty battery
  full_duty_pwm: 30000 # mean PWM counted as full duty for the drain
  # What pm.vbat reads (V), whether or not the battery drains the motors: full
  # to empty with the charge used, less the sag at full duty. A one-cell
  # LiPo's figures; no Prism bot's voltage is measured (family: the sag).
  voltage_full: 4.2
  voltage_empty: 3.4
  voltage_sag: 0.15
# Floor: grip varying over the floor (a smooth random field) and the curvature
# uneven grip under the two sides adds. The same floor every run unless `seed` changes.
floor:
  enabled: false
  amplitude: 0.05   # relative spread of the grip; Table 5.1's spreads allow about 0.05
  turn_bias: 0.3    # 1/m, spread of the added curvature
  wavelength: 0.12  # m
  waves: 6
  seed: 7
# Lurch: the motion concentrated in raised-cosine pulses within a step, same mean.
lurch:
  enabled: false
  period: 0.3     # s between lurches
  depth: 0.2      # 0 = steady, 1 = all motion in the lurch; Table 5.1's spreads allow about 0.2
  sharpness: 4    # exponent of the pulse (higher = shorter lurch)

# What changed since the collection session (zero: the session the table was
# measured in). The family's hard members set these; see plant_family.yaml.
session:
  yaw_offset: 0.0  # rad, Motive's rigid-body x axis less the robot's forward direction
  grip: 1.0        # motion scale against the collection's floor
  turn_bias: 0.0   # rad/m, a steady curvature of the walk (a worn leg, a sloping rig)

# Motion capture as the host sees it. OptiTrack's "0.5 mm per marker" is its
# accuracy: a smooth error over the volume (calibration), not frame-to-frame
# jitter. The 0/0 rows (0.042 mm, 0.002 rad per step, which hold two frames'
# jitter) bound the jitter to a few hundredths of a mm: 0.02 mm and 1 mrad.
mocap:
  rate: 120                    # Hz
  position_noise: 0.00002      # m, jitter per axis and frame
  yaw_noise: 0.001             # rad, jitter per frame
  calibration_error: 0.0005    # m, spread of the smooth error per axis
  calibration_wavelength: 0.4  # m
  drop_probability: 0.0        # chance that a frame is lost

# The Crazyflie's IMU as its firmware logs it (gyro.* deg/s, acc.* g: the
# radio's imu topic): the body's own turn and acceleration (1 g on z at
# rest), plus the eccentric masses' shaking, which grows with the motors'
# duty squared (their centripetal force), plus the sensor's noise and its
# bias on z, at `rate`, saturated at its range. No IMU log of a Prism bot
# exists: the shaking and the bias are assumptions, drawn over wide ranges in
# config/plant_family.yaml.
imu:
  enabled: true
  rate: 100             # Hz, the log block's
  gyro_noise: 0.3       # deg/s per sample, motors still (the sensor's own)
  gyro_bias: 0.5        # deg/s on z, constant through a run
  gyro_vibration: 8.0   # deg/s per axis at full duty
  gyro_range: 2000      # deg/s
  acc_noise: 0.004      # g per sample, motors still
  acc_vibration: 0.6    # g per axis at full duty
  acc_range: 16         # g

# The Prism bot firmware: PWM below min_pwm is sent as 0, above max_pwm capped;
# with no setpoint for watchdog_stop seconds it stops the motors (before that it
# keeps the last PWM: a host that goes quiet leaves the robot driving).
firmware:
  min_pwm: 1000
  max_pwm: 60000
  watchdog_stop: 2.0  # s
