# Differential-drive baseline (thesis Algorithm 1), tuned by
#   prismbot_tune_diff_drive --write config/diff_drive_step.yaml
# on plant config/plant_default.yaml, 10 tuning seeds from 101, grid of nominal PWM x gain x scale factor;
# the lowest mean RMS cross-track error that completes every run at a mean
# speed of at least 20 mm/s.
# steering error e = -scale_factor * cross_track - heading_error (rad, + = left)
# left = pwm_nominal - gain * e, right = pwm_nominal + gain * e, clamped.
diff_drive:
  pwm_nominal: 20000  # PWM of both motors on the path
  gain: 96000  # PWM per rad of steering error
  scale_factor: 48  # rad of steering per m of cross-track error
  pwm_min: 0  # clamp, PWM
  pwm_max: 30000  # clamp, PWM (the learned range ends at 30000)
  steer_sign: 1  # 1: Algorithm 1; -1: the motors' sides swapped
  left_motor: 0  # the motor (robot file's order) on the left side
  right_motor: 1  # the motor on the right side (a robot's other motors stay off)
# best gains for each nominal PWM on the tuning seeds (the error-speed front):
# pwm_nominal, gain, scale_factor, rms_cross_track_mm, rms_heading_rad, speed_mm_s
#   16000, 56000, 72, 1.45062, 0.0851543, 12.26
#   18000, 80000, 51, 1.78789, 0.0817419, 17.6437
#   20000, 96000, 48, 1.97381, 0.0925689, 22.3071
#   22000, 68000, 56, 2.3796, 0.101717, 25.5354
#   24000, 68000, 60, 2.68561, 0.110997, 27.88
#   26000, 68000, 51, 3.05165, 0.107542, 30.2506
#   28000, 112000, 42, 3.17952, 0.100065, 30.7117
#   30000, 136000, 40, 3.07262, 0.0939139, 31.8764
