# Placeholder until prismbot_tune_diff_drive writes the tuned values.
diff_drive:
  pwm_nominal: 22000
  gain: 6000
  scale_factor: 20
  pwm_min: 0
  pwm_max: 30000
