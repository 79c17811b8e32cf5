# A Prism bot predicted from its motors' placement: scripts/plant_from_placement
# config/robots/prism_staggered.yaml (the model and its assumptions: src/prismbot/plant_from_placement.py),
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
    mean: [1.0e-06, 2.7e-06, -5.85e-05]
    std: [7.22e-05, 7.79e-05, 0.004]
  - left: 0
    right: 20000
    mean: [0.0016899, 0.0039779, -0.0415036]
    std: [0.0004601, 0.0003916, 0.013]
  - left: 0
    right: 30000
    mean: [0.0033494, 0.0110761, -0.1500118]
    std: [0.0006998, 0.0008573, 0.023]
  - left: 10000
    right: 0
    mean: [2.0e-06, 1.0e-06, -1.43e-05]
    std: [7.9e-05, 7.1e-05, 0.004]
  - left: 10000
    right: 10000
    mean: [5.0e-06, 3.7e-06, -7.28e-05]
    std: [7.16e-05, 6.86e-05, 0.0106163]
  - left: 10000
    right: 20000
    mean: [0.0016904, 0.0037839, -0.0440179]
    std: [0.0004366, 0.0003891, 0.0117825]
  - left: 10000
    right: 30000
    mean: [0.0029369, 0.0107171, -0.1395261]
    std: [0.0010581, 0.0013533, 0.0292457]
  - left: 20000
    right: 0
    mean: [0.004289, 0.000526, 0.0732747]
    std: [0.000352, 0.000491, 0.013]
  - left: 20000
    right: 10000
    mean: [0.0042885, 0.0003337, 0.0707162]
    std: [0.0003647, 0.0004571, 0.0117825]
  - left: 20000
    right: 20000
    mean: [0.0048399, 0.0001709, 0.0917711]
    std: [0.0006194, 0.0006285, 0.0060757]
  - left: 20000
    right: 30000
    mean: [0.0050259, 0.0111376, -0.0422371]
    std: [0.0008082, 0.0010615, 0.0152446]
  - left: 30000
    right: 0
    mean: [0.011266, 0.002638, 0.1995883]
    std: [0.000926, 0.000606, 0.023]
  - left: 30000
    right: 10000
    mean: [0.0108525, 0.0022807, 0.2100298]
    std: [0.0014801, 0.0008718, 0.0292457]
  - left: 30000
    right: 20000
    mean: [0.0103434, 0.0061514, 0.1925847]
    std: [0.0011764, 0.0006292, 0.0152446]
  - left: 30000
    right: 30000
    mean: [0.0103214, 0.0148831, 0.1035765]
    std: [0.0013159, 0.0011337, 0.0141435]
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
