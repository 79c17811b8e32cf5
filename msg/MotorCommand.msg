# One raw PWM per motor (0..65535; the learned range is up to the robot file's
# pwm_max), in the robot description's motor order (config/robots/*.yaml): 2 to
# 4 values. The thesis robot: [left (M4), right (M1)].
# Until 2026-12 this message had two fields, uint16 left and uint16 right; bags
# of that version still load (src/prismbot/motor_command.py).
Header header
uint16[] pwm
