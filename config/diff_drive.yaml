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
  scale_factor: 76.5  # rad of steering per m of cross-track error
  pwm_min: 0  # clamp, PWM
  pwm_max: 30000  # clamp, PWM (the learned range ends at 30000)
# best gains for each nominal PWM on the tuning seeds (the error-speed front):
# pwm_nominal, gain, scale_factor, rms_cross_track_mm, rms_heading_rad, speed_mm_s
#   16000, 96000, 76.5, 1.34019, 0.083963, 12.1367
#   18000, 224000, 76.5, 1.36106, 0.0859682, 18.5742
#   20000, 224000, 76.5, 1.50517, 0.0896084, 20.9632
#   22000, 192000, 60, 1.61992, 0.0841849, 23.4867
#   24000, 160000, 84, 1.71567, 0.10171, 24.7497
#   26000, 224000, 84, 1.68149, 0.100323, 25.1613
#   28000, 192000, 72, 1.75807, 0.0939956, 27.1397
#   30000, 224000, 72, 1.92818, 0.095814, 27.3947
