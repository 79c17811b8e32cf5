# Differential-drive baseline (thesis Algorithm 1), tuned by
#   prismbot_tune_diff_drive --write config/diff_drive_step.yaml
# on plant /work/main/config/plant_default.yaml, 5 tuning seeds from 101, grid of nominal PWM x gain x scale factor;
# the lowest mean RMS cross-track error that completes every run at a mean
# speed of at least 20 mm/s.
# steering error e = -scale_factor * cross_track - heading_error (rad, + = left)
# left = pwm_nominal - gain * e, right = pwm_nominal + gain * e, clamped.
diff_drive:
  pwm_nominal: 22000  # PWM of both motors on the path
  gain: 96000  # PWM per rad of steering error
  scale_factor: 34  # rad of steering per m of cross-track error
  pwm_min: 0  # clamp, PWM
  pwm_max: 30000  # clamp, PWM (the learned range ends at 30000)
# best gains for each nominal PWM on the tuning seeds (the error-speed front):
# pwm_nominal, gain, scale_factor, rms_cross_track_mm, rms_heading_rad, speed_mm_s
#   16000, 40000, 84, 1.59717, 0.110568, 9.84468
#   18000, 80000, 48, 2.10153, 0.0985569, 14.7735
#   20000, 80000, 34, 2.71132, 0.0907388, 18.6703
#   22000, 96000, 34, 2.82696, 0.100272, 21.7441
#   24000, 192000, 35, 3.0743, 0.127979, 21.4549
#   26000, 136000, 34, 3.08133, 0.103619, 24.2331
#   28000, 224000, 35, 3.23044, 0.119463, 22.6979
#   30000, 160000, 40, 3.5227, 0.11993, 24.9621
