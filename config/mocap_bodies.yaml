# Which rigid body in Motive is which robot. Each entry: `name` (the rigid
# body's name in Motive; NatNet learns names from the model definitions, VRPN
# uses them as tracker names) or `id` (NatNet streaming id), and `robot`: the
# namespace that gets <robot>/pose and TF world -> <robot>/base_link.
# Create the rigid body in Motive with its x axis along the robot's forward
# direction, so yaw 0 is the robot facing world x. `yaw_offset` (rad,
# optional, 0 when absent): the rigid body's x axis less the robot's forward,
# removed from every pose; scripts/calibrate_body measures it at the start of
# a session and writes it here.
bodies:
  - name: prismbot
    robot: prismbot
    yaw_offset: 0.0
