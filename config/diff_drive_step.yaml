# Differential-drive baseline (thesis Algorithm 1), tuned by
#   prismbot_tune_diff_drive --write config/diff_drive_step.yaml
# on plant config/plant_default.yaml, 10 tuning seeds from 101, grid of nominal PWM x gain x scale factor;
# the lowest mean RMS cross-track error that completes every run at a mean
# speed of at least 20 mm/s.
# steering error e = -scale_factor * cross_track - heading_error (rad, + = left)
# left = pwm_nominal - gain * e, right = pwm_nominal + gain * e, clamped.
diff_drive:
  pwm_nominal: 22000  # PWM of both motors on the path
  gain: 56000  # PWM per rad of steering error
  scale_factor: 48  # rad of steering per m of cross-track error
  pwm_min: 0  # clamp, PWM
  pwm_max: 30000  # clamp, PWM (the learned range ends at 30000)
# best gains for each nominal PWM on the tuning seeds (the error-speed front):
# pwm_nominal, gain, scale_factor, rms_cross_track_mm, rms_heading_rad, speed_mm_s
#   16000, 56000, 51, 1.69824, 0.0812105, 9.64832
#   18000, 68000, 48, 2.1865, 0.0972209, 14.512
#   20000, 68000, 48, 2.71028, 0.112575, 18.7806
#   22000, 56000, 48, 3.29095, 0.124419, 21.8162
#   24000, 112000, 35, 3.29588, 0.110433, 23.265
#   26000, 224000, 48, 3.33458, 0.156249, 21.1216
#   28000, 224000, 30, 3.87368, 0.119551, 22.9408
#   30000, 136000, 40, 3.90505, 0.124926, 25.7665
