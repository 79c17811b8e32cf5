# The simulated Prism bot on a worn battery (learning while it runs): as
# plant_default.yaml, but the charge lasts 4 minutes of full duty and an empty
# battery drives like 60 % of the PWM, so the robot weakens during a run.
# The simulated Prism bot: the robot of the thesis (shared/seed), as measured.
# Every field is documented here; a different robot (a replaced leg, another
# build) is a different file. SI units: m, rad, s; PWM is the raw firmware value.
name: prismbot_weak_battery

# One control step of the real robot, thesis Table 5.1
# (shared/data/prism_bot_gaussian_table_5_1.csv, mm converted to m): for each
# PWM pair, the mean and spread of (dx, dy, dyaw) in the robot frame at the
# step's start. Between pairs the plant interpolates bilinearly; beyond the last
# level (30000) it holds the last level's motion.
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

# Velocity disturbance: an Ornstein-Uhlenbeck process per body axis, scaled so
# that one table step's displacement has the table's spread.
noise:
  enabled: true
  tau: 0.5    # s, how long a disturbance persists (about one step)
  scale: 1.0  # multiplies the table's spread

# Eccentric-mass motors do not reach speed at once: first-order lag on PWM,
# slower down than up since nothing brakes a coasting motor.
spin_up:
  enabled: true
  tau: 0.05       # s, speeding up
  tau_down: 0.08  # s, slowing down

# Command latency (host -> radio -> firmware) and motion-capture latency
# (exposure -> pose on the host; poses stay stamped with the exposure time).
latency:
  enabled: true
  command: 0.025  # s (ROS, radio at 100 Hz with acks, firmware loop)
  mocap: 0.020    # s (Motive solve, VRPN streaming, ROS)

# A 250 mAh cell runs the robot about 20 minutes. As it drains, the motors get
# less voltage: the PWM the table sees is scaled down linearly with charge used.
# Per-side strength of the drive, each motor's PWM scaled before the table is
# read (plant_damaged_leg.yaml weakens the right side).
legs:
  left_gain: 1.0
  right_gain: 1.0
battery:
  enabled: true
  capacity: 240        # s of running at full duty: a worn battery
  initial_used: 0.2    # fraction of the charge used when the run starts
  end_pwm_factor: 0.6  # effective PWM factor of an empty battery
  full_duty_pwm: 30000 # mean PWM counted as full duty for the drain

# The floor's grip varies from place to place: the motion is scaled by a smooth
# random field 1 + amplitude * (sum of plane waves), and uneven grip under the
# two sides bends the path by a second such field (turn_bias, curvature). The
# same floor for every run unless `seed` changes.
floor:
  enabled: true
  amplitude: 0.2    # relative spread of the grip
  turn_bias: 1.0    # 1/m, spread of the added curvature (radius 1 m at one sigma)
  wavelength: 0.12  # m
  waves: 6
  seed: 7

# High-speed video showed the robot barely moving for a few motor cycles and
# then lurching: the motion is concentrated in raised-cosine pulses, same mean.
lurch:
  enabled: true
  period: 0.3     # s between lurches
  depth: 0.7      # 0 = steady, 1 = all motion in the lurch
  sharpness: 4    # exponent of the pulse (higher = shorter lurch)

# Motion capture as the host sees it. OptiTrack's "0.5 mm per marker" is its
# accuracy: a smooth error over the volume (calibration), not frame-to-frame
# jitter; Table 5.1's spread at 0/0 (0.042 mm, 0.002 rad per step) bounds the
# jitter to a few hundredths of a mm (the plant injects the table's spread less
# what this jitter adds back, so the measured spreads stay Table 5.1's).
mocap:
  rate: 120                    # Hz
  position_noise: 0.00002      # m, jitter per axis and frame
  yaw_noise: 0.001             # rad, jitter per frame
  calibration_error: 0.0005    # m, spread of the smooth error per axis
  calibration_wavelength: 0.4  # m
  drop_probability: 0.0        # chance that a frame is lost

# The Prism bot firmware: PWM below min_pwm is sent as 0, above max_pwm capped;
# with no setpoint for watchdog_stop seconds it stops the motors (before that it
# keeps the last PWM: a host that goes quiet leaves the robot driving).
firmware:
  min_pwm: 1000
  max_pwm: 60000
  watchdog_stop: 2.0  # s
