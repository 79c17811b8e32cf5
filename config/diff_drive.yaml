# Differential-drive baseline (thesis Algorithm 1), tuned by
#   prismbot_tune_diff_drive --write config/diff_drive.yaml
# on plant config/plant_default.yaml, 10 tuning seeds from 101, grid of nominal PWM x gain x scale factor;
# the lowest mean RMS cross-track error that completes every run at a mean
# speed of at least 20 mm/s.
# steering error e = -scale_factor * cross_track - heading_error (rad, + = left)
# left = pwm_nominal - gain * e, right = pwm_nominal + gain * e, clamped.
diff_drive:
  pwm_nominal: 22000  # PWM of both motors on the path
  gain: 224000  # PWM per rad of steering error
  scale_factor: 76.5  # rad of steering per m of cross-track error
  pwm_min: 0  # clamp, PWM
  pwm_max: 30000  # clamp, PWM (the learned range ends at 30000)
# best gains for each nominal PWM on the tuning seeds (the error-speed front):
# pwm_nominal, gain, scale_factor, rms_cross_track_mm, rms_heading_rad, speed_mm_s
#   16000, 136000, 94.5, 1.09052, 0.0898818, 10.678
#   18000, 224000, 76.5, 1.28298, 0.0849892, 16.0957
#   20000, 192000, 63, 1.59597, 0.0859383, 19.5498
#   22000, 224000, 76.5, 1.55339, 0.0916295, 22.2832
#   24000, 192000, 60, 1.64187, 0.0860039, 25.0829
#   26000, 192000, 60, 1.61457, 0.0855057, 26.9189
#   28000, 224000, 72, 1.74467, 0.0936954, 27.4407
#   30000, 224000, 84, 1.85894, 0.102494, 27.3684
