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
  scale_factor: 84  # rad of steering per m of cross-track error
  pwm_min: 0  # clamp, PWM
  pwm_max: 30000  # clamp, PWM (the learned range ends at 30000)
# best gains for each nominal PWM on the tuning seeds (the error-speed front):
# pwm_nominal, gain, scale_factor, rms_cross_track_mm, rms_heading_rad, speed_mm_s
#   16000, 160000, 94.5, 1.08346, 0.0884011, 10.343
#   18000, 192000, 76.5, 1.24368, 0.083452, 14.6999
#   20000, 192000, 72, 1.38019, 0.0852159, 18.9142
#   22000, 224000, 84, 1.38766, 0.0932229, 21.5863
#   24000, 224000, 63, 1.56917, 0.0832143, 24.1585
#   26000, 192000, 72, 1.52412, 0.0886725, 26.0886
#   28000, 224000, 76.5, 1.64154, 0.0930079, 27.0121
#   30000, 224000, 72, 1.87371, 0.0959374, 28.0674
