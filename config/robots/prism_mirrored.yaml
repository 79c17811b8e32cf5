# The thesis robot with its motors' wires crossed: the first motor in command
# order (output M4) is the one on the right. Its left command turns it left,
# so the differential drive's sign (thesis Algorithm 1) is wrong for it.
format: prismbot-robot/1
name: prism_mirrored
firmware: prism
pwm_max: 30000
motors:
  - {name: first, output: M4, position: [0.0, -0.015], axis: [0.0, -1.0], like: right}
  - {name: second, output: M1, position: [0.0, 0.015], axis: [0.0, 1.0], like: left}
