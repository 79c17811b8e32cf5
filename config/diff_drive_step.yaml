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
#   16000, 56000, 63, 1.46808, 0.0856266, 9.55392
#   18000, 56000, 56, 1.98968, 0.0959283, 14.0212
#   20000, 80000, 40, 2.48383, 0.094666, 18.7168
#   22000, 112000, 40, 2.86236, 0.109863, 21.578
#   24000, 160000, 40, 3.19092, 0.12274, 22.1838
#   26000, 136000, 30, 3.42156, 0.100024, 24.8761
#   28000, 136000, 40, 3.15284, 0.113001, 25.6265
#   30000, 192000, 40, 3.58796, 0.123013, 25.0364
