# A Prism bot predicted from its motors' placement: scripts/plant_from_placement
# config/robots/prism_staggered.yaml (the model and its assumptions: src/prismbot/plant/plant_from_placement.py),
# from config/plant_default.yaml's observed table (the thesis robot,
# Table 5.1) and config/robots/prism_thesis.yaml.
# Every effect other than the table is the base plant's; field meanings:
# config/plant_default.yaml.
name: prism_staggered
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
    mean: [0.0, 3.0e-06, -7.75e-05]
    std: [6.98e-05, 8.01e-05, 0.004]
  - left: 0
    right: 20000
    mean: [-0.000525, 0.00429, -0.0786489]
    std: [0.0004908, 0.0003522, 0.013]
  - left: 0
    right: 30000
    mean: [-0.002637, 0.011267, -0.2391725]
    std: [0.0006059, 0.0009261, 0.023]
  - left: 10000
    right: 0
    mean: [2.0e-06, 1.0e-06, -1.43e-05]
    std: [7.9e-05, 7.1e-05, 0.004]
  - left: 10000
    right: 10000
    mean: [4.0e-06, 4.0e-06, -9.18e-05]
    std: [6.95e-05, 7.07e-05, 0.0106163]
  - left: 10000
    right: 20000
    mean: [-0.0005245, 0.004096, -0.0811633]
    std: [0.0004575, 0.0003643, 0.0117825]
  - left: 10000
    right: 30000
    mean: [-0.0030495, 0.010908, -0.2286868]
    std: [0.0008724, 0.0014798, 0.0292457]
  - left: 20000
    right: 0
    mean: [0.004289, 0.000526, 0.0732747]
    std: [0.000352, 0.000491, 0.013]
  - left: 20000
    right: 10000
    mean: [0.0042875, 0.000334, 0.0706972]
    std: [0.000364, 0.0004577, 0.0117825]
  - left: 20000
    right: 20000
    mean: [0.002625, 0.000483, 0.0546258]
    std: [0.0006239, 0.000624, 0.0060757]
  - left: 20000
    right: 30000
    mean: [-0.0009605, 0.0113285, -0.1313978]
    std: [0.0006345, 0.0011735, 0.0152446]
  - left: 30000
    right: 0
    mean: [0.011266, 0.002638, 0.1995883]
    std: [0.000926, 0.000606, 0.023]
  - left: 30000
    right: 10000
    mean: [0.0108515, 0.002281, 0.2100108]
    std: [0.0014797, 0.0008725, 0.0292457]
  - left: 30000
    right: 20000
    mean: [0.0081285, 0.0064635, 0.1554393]
    std: [0.0011735, 0.0006347, 0.0152446]
  - left: 30000
    right: 30000
    mean: [0.004335, 0.015074, 0.0144158]
    std: [0.0012282, 0.0012283, 0.0141435]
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
