# Four motors, every Crazyflie output (stock firmware): a front and a back
# motor pushing forward, and a left and a right one pushing sideways, wired
# in an order that is not M1-M4 (command order: front M3, left M1, back M4,
# right M2) so that the mapping is the robot file's, not the outputs'
# numbering. Built like the thesis motors (like:); plant_from_placement.py
# predicts its steps from Table 5.1. Positions: m, body frame (x forward, y left).
format: prismbot-robot/1
name: prism_four
firmware: stock      # motorPowerSet: one packet per motor per send (NO firmware watchdog)
pwm_max: 30000
motors:              # in command order: MotorCommand's pwm[0] is the first motor's
  - {name: front, output: M3, position: [0.012, 0.0], axis: [0.0, 1.0], like: left}
  - {name: left, output: M1, position: [0.0, 0.012], axis: [-1.0, 0.0], like: left}
  - {name: back, output: M4, position: [-0.012, 0.0], axis: [0.0, -1.0], like: right}
  - {name: right, output: M2, position: [0.0, -0.012], axis: [-1.0, 0.0], like: right}
