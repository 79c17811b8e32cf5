# Three motors (stock Crazyflie firmware: the Prism packet carries two): the
# thesis robot's left (M4) and right (M1) motors, and a third at the back on
# M2 whose mass spins about the body's x axis, so it pushes sideways, a
# thesis left motor turned a quarter turn (plant_from_placement.py predicts
# its steps from Table 5.1; the thesis never built one). Positions: m, body
# frame (x forward, y left), as in prism_thesis.yaml.
format: prismbot-robot/1
name: prism_three
firmware: stock      # motorPowerSet: one packet per motor per send (NO firmware watchdog)
pwm_max: 30000
motors:              # in command order: MotorCommand's pwm[0] is the first motor's
  - {name: left, output: M1, position: [0.0, 0.015], axis: [0.0, 1.0], like: left}
  - {name: right, output: M2, position: [0.0, -0.015], axis: [0.0, -1.0], like: right}
  - {name: tail, output: M4, position: [-0.012, 0.0], axis: [1.0, 0.0], like: left}
