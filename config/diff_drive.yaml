# Differential-drive baseline (thesis Algorithm 1), tuned by
#   prismbot_tune_diff_drive --write config/diff_drive.yaml
# on plant config/plant_default.yaml, 10 tuning seeds from 101, grid of nominal PWM x gain x scale factor;
# the lowest mean RMS cross-track error that completes every run at a mean
# speed of at least 20 mm/s.
# steering error e = -scale_factor * cross_track - heading_error (rad, + = left)
# left = pwm_nominal - gain * e, right = pwm_nominal + gain * e, clamped.
diff_drive:
  pwm_nominal: 20000  # PWM of both motors on the path
  gain: 224000  # PWM per rad of steering error
  scale_factor: 126  # rad of steering per m of cross-track error
  pwm_min: 0  # clamp, PWM
  pwm_max: 30000  # clamp, PWM (the learned range ends at 30000)
  steer_sign: 1  # 1: Algorithm 1; -1: the motors' sides swapped
  left_motor: 0  # the motor (robot file's order) on the left side
  right_motor: 1  # the motor on the right side (a robot's other motors stay off)
# best gains for each nominal PWM on the tuning seeds (the error-speed front):
# pwm_nominal, gain, scale_factor, rms_cross_track_mm, rms_heading_rad, speed_mm_s
#   16000, 224000, 90, 1.11859, 0.0804854, 12.916
#   18000, 224000, 108, 1.17115, 0.0904267, 18.2493
#   20000, 224000, 126, 1.25124, 0.102632, 22.6861
#   22000, 224000, 90, 1.33981, 0.0909649, 25.8473
#   24000, 224000, 90, 1.57683, 0.0951282, 28.5266
#   26000, 224000, 108, 1.50433, 0.100382, 30.5568
#   28000, 224000, 94.5, 1.66244, 0.0970455, 32.4408
#   30000, 224000, 108, 1.7051, 0.105243, 32.5671
