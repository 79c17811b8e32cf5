# Two motors staggered on one side (thesis chapter 2: "when the motors are
# staggered this algorithm becomes less intuitive"): both on the right, one
# at the front pushing forward (its moment turns the robot left), one at the
# back with its spin axis turned 60 degrees so that it pushes forward and to
# the left from behind the centre (its moment turns the robot right).
format: prismbot-robot/1
name: prism_staggered
firmware: prism
pwm_max: 30000
motors:
  - {name: front, output: M4, position: [0.012, -0.010], axis: [0.0, -1.0], like: right}
  - {name: back, output: M1, position: [-0.012, -0.010], axis: [0.866, -0.5], like: right}
