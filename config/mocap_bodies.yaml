# Which rigid body in Motive is which robot. Each entry: `name` (the rigid
# body's name in Motive; NatNet learns names from the model definitions, VRPN
# uses them as tracker names) or `id` (NatNet streaming id), and `robot`: the
# namespace that gets <robot>/pose and TF world -> <robot>/base_link.
# Create the rigid body in Motive with its x axis along the robot's forward
# direction, so yaw 0 is the robot facing world x.
bodies:
  - name: prismbot
    robot: prismbot
