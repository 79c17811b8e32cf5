# The thesis robot (the default): two eccentric-mass motors "on either side of
# the robot and perpendicular to the edge" (thesis, chapter 2), wired to the
# Crazyflie's M4 (left) and M1 (right), driven through the Prism firmware's
# two-motor packet. The thesis gives no dimensions: the positions are this
# file's assumption (15 mm either side of the centre, a Crazyflie-sized body);
# they set how far other placements turn the robot (plant_from_placement.py), not
# this robot's steps, which are Table 5.1.
format: prismbot-robot/1
name: prism_thesis
firmware: prism      # prism: the Prism firmware's packet (2 motors); stock: motorPowerSet (M1-M4)
pwm_max: 30000       # the learned range's top (the firmware takes 0..65535)
motors:              # in command order: MotorCommand's first PWM is the first motor's
  - {name: left, output: M4, position: [0.0, 0.015], axis: [0.0, 1.0], like: left}
  - {name: right, output: M1, position: [0.0, -0.015], axis: [0.0, -1.0], like: right}
# position: m in the body frame (x forward, y left); axis: the mass's spin axis
# in the body's plane (its push is at right angles to it, forward for the
# thesis motors); like: the thesis motor it is built like (the same motor,
# mass and legs), whose single-motor rows of Table 5.1 it moves by.
