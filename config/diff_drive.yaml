# Differential-drive baseline (thesis Algorithm 1), tuned by
#   prismbot_tune_diff_drive --write config/diff_drive.yaml
# on plant /work/main/config/plant_default.yaml, 5 tuning seeds from 101, grid of nominal PWM x gain x scale factor;
# the lowest mean RMS cross-track error that completes every run at a mean
# speed of at least 20 mm/s.
# steering error e = -scale_factor * cross_track - heading_error (rad, + = left)
# left = pwm_nominal - gain * e, right = pwm_nominal + gain * e, clamped.
diff_drive:
  pwm_nominal: 20000  # PWM of both motors on the path
  gain: 136000  # PWM per rad of steering error
  scale_factor: 76.5  # rad of steering per m of cross-track error
  pwm_min: 0  # clamp, PWM
  pwm_max: 30000  # clamp, PWM (the learned range ends at 30000)
# best gains for each nominal PWM on the tuning seeds (the error-speed front):
# pwm_nominal, gain, scale_factor, rms_cross_track_mm, rms_heading_rad, speed_mm_s
#   16000, 160000, 108, 1.15885, 0.0972916, 15.4275
#   18000, 224000, 76.5, 1.33911, 0.0834942, 18.4933
#   20000, 136000, 76.5, 1.39064, 0.0878572, 20.9937
#   22000, 80000, 90, 1.67805, 0.103298, 23.1112
#   24000, 192000, 60, 1.73819, 0.0849424, 25.2075
#   26000, 224000, 84, 1.71108, 0.0990978, 24.936
#   28000, 224000, 90, 1.69716, 0.103728, 25.4467
#   30000, 224000, 76.5, 1.93881, 0.0962371, 27.0278
