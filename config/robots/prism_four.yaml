# Four motors, every Crazyflie output (stock firmware): the thesis robot's
# left and right motors pushing forward at its sides, and a front motor that
# pushes left at the nose and a back one that pushes right at the tail
# (together they turn it on the spot; each alone turns and drifts it
# sideways). Wired in an order that is not M1-M4 (command order: front M3,
# left M1, back M4, right M2), so that the mapping is the robot file's, not the
# outputs' numbering. Built like the thesis motors (like:);
# plant_from_placement.py predicts its steps from Table 5.1. Positions: m,
# body frame (x forward, y left); axis: the mass's spin axis, which turns the
# push of the thesis motor it is like by the angle between their axes.
format: prismbot-robot/1
name: prism_four
firmware: stock      # motorPowerSet: one packet per motor per send (NO firmware watchdog)
pwm_max: 30000
motors:              # in command order: MotorCommand's pwm[0] is the first motor's
  - {name: front, output: M3, position: [0.012, 0.0], axis: [-1.0, 0.0], like: left}
  - {name: left, output: M1, position: [0.0, 0.015], axis: [0.0, 1.0], like: left}
  - {name: back, output: M4, position: [-0.012, 0.0], axis: [-1.0, 0.0], like: right}
  - {name: right, output: M2, position: [0.0, -0.015], axis: [0.0, -1.0], like: right}
