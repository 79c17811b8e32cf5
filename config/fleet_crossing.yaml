# Ten Prism bots whose figure-8s overlap (format prismbot-fleet/1): five
# across and two up, each 0.5 m from its neighbour across and 0.2 m from the
# one above, while a figure-8 is 0.6 m wide and 0.3 m high, so every path
# crosses its neighbours' several times a lap. shared_floor: true allows it:
# the robots give way to each other (docs/fleet.md, A shared floor), and the
# simulated ones push each other on contact.
# Each starts at its own point of its lap (start: a point of the figure-8,
# facing along it; the phases spread by the golden ratio), so robots meet
# where the paths cross.
# scripts/crossing_experiment runs it with and without giving way.
format: prismbot-fleet/1
shared_floor: true

defaults:
  controller: mdp
  params_file: mdp_step.yaml
  command_period: 0.5

radio:
  dongle_capacity: 500
robots:
  - {name: cross01, uri: radio://0/80/2M/E7E7E7E701, path_offset: [0.0, 0.0], start: [0.3000, 0.0000, 1.5708]}
  - {name: cross02, uri: radio://0/80/2M/E7E7E7E702, path_offset: [0.5, 0.0], start: [0.2788, 0.1494, 0.1287]}
  - {name: cross03, uri: radio://0/80/2M/E7E7E7E703, path_offset: [1.0, 0.0], start: [1.0742, 0.0719, -2.4056]}
  - {name: cross04, uri: radio://0/80/2M/E7E7E7E704, path_offset: [1.5, 0.0], start: [1.6825, -0.1449, -0.3162]}
  - {name: cross05, uri: radio://0/80/2M/E7E7E7E705, path_offset: [2.0, 0.0], start: [1.7046, -0.0515, 1.7541]}
  - {name: cross06, uri: radio://0/80/2M/E7E7E7E706, path_offset: [0.0, 0.2], start: [0.2531, 0.3359, 2.4732]}
  - {name: cross07, uri: radio://0/80/2M/E7E7E7E707, path_offset: [0.5, 0.2], start: [0.4221, 0.2752, -0.7306]}
  - {name: cross08, uri: radio://0/80/2M/E7E7E7E708, path_offset: [1.0, 0.2], start: [0.8617, 0.0773, -2.5666]}
  - {name: cross09, uri: radio://0/80/2M/E7E7E7E709, path_offset: [1.5, 0.2], start: [1.7818, 0.1033, 1.1491]}
  - {name: cross10, uri: radio://0/80/2M/E7E7E7E70A, path_offset: [2.0, 0.2], start: [1.7227, 0.3058, 1.0770]}
