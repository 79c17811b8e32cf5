# A Prism bot predicted from its motors' placement: scripts/plant_from_placement
# config/robots/prism_mirrored.yaml (the model and its assumptions: src/prismbot/plant/plant_from_placement.py),
# from config/plant_default.yaml's observed table (the thesis robot,
# Table 5.1) and config/robots/prism_thesis.yaml.
# Every effect other than the table is the base plant's; field meanings:
# config/plant_default.yaml.
name: prism_mirrored
table:
  dt: 0.5
  pwm_levels: [0, 10000, 20000, 30000]
  cells:
  - left: 0
    right: 0
    mean: [0.0, 1.0e-06, 0.0]
    std: [4.2e-05, 4.4e-05, 0.002]
  - left: 0
    right: 10000
    mean: [-1.0e-06, -1.0e-06, 0.0]
    std: [0.000278, 0.000163, 0.003]
  - left: 0
    right: 20000
    mean: [0.003375, -0.000319, -0.114]
    std: [0.000799, 0.000571, 0.042]
  - left: 0
    right: 30000
    mean: [0.011454, 0.00045, -0.239]
    std: [0.000691, 0.000472, 0.04]
  - left: 10000
    right: 0
    mean: [2.0e-06, 1.0e-06, 0.0]
    std: [7.9e-05, 7.1e-05, 0.004]
  - left: 10000
    right: 10000
    mean: [0.0, 1.0e-06, 0.0]
    std: [0.000199, 0.000102, 0.009]
  - left: 10000
    right: 20000
    mean: [0.003764, -3.2e-05, -0.11]
    std: [0.000576, 0.000503, 0.02]
  - left: 10000
    right: 30000
    mean: [0.010906, 0.000157, -0.221]
    std: [0.000863, 0.000343, 0.031]
  - left: 20000
    right: 0
    mean: [0.004289, 0.000526, 0.095]
    std: [0.000352, 0.000491, 0.013]
  - left: 20000
    right: 10000
    mean: [0.004289, 0.000234, 0.086]
    std: [0.000561, 0.000497, 0.015]
  - left: 20000
    right: 20000
    mean: [0.011996, -0.000933, 0.041]
    std: [0.001066, 0.000696, 0.014]
  - left: 20000
    right: 30000
    mean: [0.014195, -0.00192, -0.117]
    std: [0.001015, 0.000472, 0.027]
  - left: 30000
    right: 0
    mean: [0.011266, 0.002638, 0.235]
    std: [0.000926, 0.000606, 0.023]
  - left: 30000
    right: 10000
    mean: [0.012533, 0.0021, 0.238]
    std: [0.001819, 0.001182, 0.037]
  - left: 30000
    right: 20000
    mean: [0.017116, -1.2e-05, 0.163]
    std: [0.00131, 0.000723, 0.024]
  - left: 30000
    right: 30000
    mean: [0.02155, -0.001207, 0.05]
    std: [0.001367, 0.000703, 0.02]
physics_dt: 0.001
noise: {enabled: true, tau: 0.25, scale: 1.0}
spin_up: {enabled: true, tau: 0.0015, tau_down: 0.0015}
latency: {enabled: true, command: 0.001, mocap: 0.008}
legs: {left_gain: 1.0, right_gain: 1.0}
battery: {enabled: false, capacity: 1200, initial_used: 0.3, end_pwm_factor: 0.8, full_duty_pwm: 30000}
floor: {enabled: false, amplitude: 0.05, turn_bias: 0.3, wavelength: 0.12, waves: 6, seed: 7}
lurch: {enabled: false, period: 0.3, depth: 0.2, sharpness: 4}
session: {yaw_offset: 0.0, grip: 1.0}
mocap: {rate: 120, position_noise: 2.0e-05, yaw_noise: 0.001, calibration_error: 0.0005, calibration_wavelength: 0.4,
  drop_probability: 0.0}
firmware: {min_pwm: 1000, max_pwm: 60000, watchdog_stop: 2.0}
