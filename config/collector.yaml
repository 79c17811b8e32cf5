# Parameters of the system-identification collector (prismbot/Collector,
# collector_node): it sends every pair of PWM levels `repeats` times, each
# held for `step` s, in a shuffled order, steering the robot back when it
# nears the tracked area's edge. Read once at start; a bad value stops the
# nodelet with the parameter's name, an unknown one is warned about. These
# are the defaults (src/collect/collector_params.cpp; a test keeps the two equal).

# The robot file (config/robots/*.yaml) whose motors are excited: the grid is
# every motor at every level, levels^motors commands. "": the thesis robot.
robot_file: ""
# PWM levels on each motor (raw firmware PWM, 0..65535).
levels: [0, 10000, 20000, 30000]
# Instead of the levels' grid: a design's commands, one per line, a PWM per
# motor (scripts/active_design writes them), each sent `repeats` times. "": the grid.
commands_file: ""
# Usable steps per PWM pair (20: 320 steps, about 3.6 minutes of robot time).
repeats: 20
# After the design, delay probes: each a still step then one with every motor
# at the top level, not for the table: a still-to-moving and a moving-to-still
# change more for fit_plant's delays. Each costs two steps (1 s) of robot time
# (docs/fitting.md).
delay_probes: 0
# s each command is held: the model's dt.
step: 0.5
# Shuffle seed.
seed: 1
# The tracked area, m, world frame, and how close to its edge (m) the robot
# may come before it is steered back.
area:
  x_min: -0.4
  x_max: 0.4
  y_min: -0.3
  y_max: 0.3
  margin: 0.08
# Steering back: PWM of both motors, and PWM per rad of heading error towards the centre.
return_pwm: 22000.0
return_gain: 12000.0
# How: steer (the differential drive above: the thesis robot, its left motor
# on the left) or seen (the pair whose mean step seen so far in the run brings
# the robot closest to the centre, facing it, of the pairs that move it at
# least 1 mm: any placement of the motors).
return_mode: steer
# m per rad: how much seen weighs the heading error towards the centre after the step.
return_facing: 0.1
# s without a fresh pose before the motors stop.
stale_timeout: 0.2
# Exit (and so end the launch) when the schedule is complete.
shutdown_when_done: true
# Subscribers on `excitation` (the recorder) to wait for before starting.
min_subscribers: 1
