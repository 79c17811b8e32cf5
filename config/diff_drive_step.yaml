# Differential-drive baseline (thesis Algorithm 1), tuned by
#   prismbot_tune_diff_drive --write config/diff_drive_step.yaml
# on plant config/plant_default.yaml, 10 tuning seeds from 101, grid of nominal PWM x gain x scale factor;
# the lowest mean RMS cross-track error that completes every run at a mean
# speed of at least 20 mm/s.
# steering error e = -scale_factor * cross_track - heading_error (rad, + = left)
# left = pwm_nominal - gain * e, right = pwm_nominal + gain * e, clamped.
diff_drive:
  pwm_nominal: 22000  # PWM of both motors on the path
  gain: 112000  # PWM per rad of steering error
  scale_factor: 40  # rad of steering per m of cross-track error
  pwm_min: 0  # clamp, PWM
  pwm_max: 30000  # clamp, PWM (the learned range ends at 30000)
# best gains for each nominal PWM on the tuning seeds (the error-speed front):
# pwm_nominal, gain, scale_factor, rms_cross_track_mm, rms_heading_rad, speed_mm_s
#   16000, 68000, 72, 1.44741, 0.0931968, 9.6728
#   18000, 68000, 60, 1.83034, 0.0985025, 13.9939
#   20000, 80000, 40, 2.29309, 0.0877595, 18.3956
#   22000, 112000, 40, 2.67849, 0.103629, 21.3777
#   24000, 112000, 34, 2.99308, 0.0983692, 23.6166
#   26000, 80000, 40, 3.14465, 0.103275, 25.888
#   28000, 160000, 34, 3.20519, 0.103391, 25.0757
#   30000, 192000, 34, 3.50207, 0.1088, 25.368
