# Two motors staggered on one side (thesis chapter 2: "when the motors are
# staggered this algorithm becomes less intuitive"): both on the right, one
# at the front pushing forward (its moment turns the robot left), one at the
# back with its spin axis turned 90 degrees so that it pushes to the left
# from behind the centre (its moment turns the robot right). Its tightest
# turns (scripts/plant_from_placement --print): 53 mm radius left, 48 mm
# right. With the axis turned 60 degrees, the tightest right turn was 77 mm,
# wider than the figure-8's tightest bend (66 mm): no controller could
# follow that robot there.
format: prismbot-robot/1
name: prism_staggered
firmware: prism
pwm_max: 30000
motors:
  - {name: front, output: M4, position: [0.012, -0.010], axis: [0.0, -1.0], like: right}
  - {name: back, output: M1, position: [-0.012, -0.010], axis: [1.0, 0.0], like: right}
