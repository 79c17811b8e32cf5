# The example fleet (format prismbot-fleet/1): fifty Prism bots on five
# Crazyradios, ten per dongle, one motion-capture stream. What a user edits to
# run a fleet is this file only: scripts/fleet_launch turns it into the launch
# (fleet.launch, sim:=true|false), the motion-capture body map and the rviz
# view; scripts/fleet_check validates it. Relative file names are looked up
# beside this file, then in the package's config/.
format: prismbot-fleet/1

# Every robot's, unless its entry says otherwise (any of these keys).
defaults:
  robot_file: ""            # config/robots/*.yaml; "": the thesis robot
  plant_file: plant_default.yaml  # the simulated robot (sim:=true only)
  controller: mdp            # diff_drive or mdp
  params_file: mdp_step.yaml # the strategy's parameters (mdp: and diff_drive: sections)
  model_file: models/recovered_table_5_1_gaussian_table.yaml  # the MDP's learned model
  path: figure8              # figure8 (0.6 m x 0.3 m), or a path file (CSV/YAML, m)
  command_period: 0.5        # s each command is held (the thesis' regime); 0: every pose
  footprint_radius: 0.03     # m: the robot as a disc, for contacts and path clearance
  machine: local             # the machines: entry its controller runs on
  send_rate: 100            # Hz: packets per second wanted; the dongle may grant less
  # The controller nodelet's own parameters (config/controller.yaml). Fifty
  # trails of 2000 poses at 20 Hz are some 200 MB/s to rviz: a fleet keeps
  # shorter, sparser trails (100 s at 4 Hz).
  controller_params: {trail_length: 400, trail_decimation: 30}

radio:
  dongle_capacity: 500       # exchanges/s one Crazyradio PA carries (docs/fleet.md: Radio capacity)
  command_timeout: 0.2       # s: the radio's deadman (config/radio.yaml)
  machine: local             # the machine with the dongles: runs the radios and motion capture

# Two paths must stay this far apart beyond both footprints (m).
clearance: 0.02

# Where controllers run (roslaunch <machine>). A robot on another machine needs
# ROS_MASTER_URI pointing here, ROS_IP set on both, and clocks in sync (docs/fleet.md).
machines:
  local: {address: localhost}

# Each robot: name (its namespace and TF prefix), uri (radio://dongle/channel/rate/address),
# rigid_body (Motive's name; default: the name), path_offset [x, y] m, seed (sim).
robots:
  - {name: prism01, uri: radio://0/80/2M/E7E7E7E701, path_offset: [-3.6, 1.6]}
  - {name: prism02, uri: radio://0/80/2M/E7E7E7E702, path_offset: [-2.8, 1.6], path: paths/rounded_square.csv}
  - {name: prism03, uri: radio://0/80/2M/E7E7E7E703, path_offset: [-2.0, 1.6], path: paths/lopsided_figure8.csv}
  - {name: prism04, uri: radio://0/80/2M/E7E7E7E704, path_offset: [-1.2, 1.6]}
  - {name: prism05, uri: radio://0/80/2M/E7E7E7E705, path_offset: [-0.4, 1.6], path: paths/rounded_square.csv}
  - {name: prism06, uri: radio://0/80/2M/E7E7E7E706, path_offset: [0.4, 1.6], path: paths/lopsided_figure8.csv}
  - {name: prism07, uri: radio://0/80/2M/E7E7E7E707, path_offset: [1.2, 1.6]}
  - {name: prism08, uri: radio://0/80/2M/E7E7E7E708, path_offset: [2.0, 1.6], path: paths/rounded_square.csv, plant_file: plant_weak_battery.yaml}
  - {name: prism09, uri: radio://0/80/2M/E7E7E7E709, path_offset: [2.8, 1.6], path: paths/lopsided_figure8.csv}
  - {name: prism10, uri: radio://0/80/2M/E7E7E7E70A, path_offset: [3.6, 1.6]}
  - {name: prism11, uri: radio://1/80/2M/E7E7E7E70B, path_offset: [-3.6, 0.8], path: paths/rounded_square.csv}
  - {name: prism12, uri: radio://1/80/2M/E7E7E7E70C, path_offset: [-2.8, 0.8], path: paths/lopsided_figure8.csv}
  - {name: prism13, uri: radio://1/80/2M/E7E7E7E70D, path_offset: [-2.0, 0.8]}
  - {name: prism14, uri: radio://1/80/2M/E7E7E7E70E, path_offset: [-1.2, 0.8], path: paths/rounded_square.csv}
  - {name: prism15, uri: radio://1/80/2M/E7E7E7E70F, path_offset: [-0.4, 0.8], path: paths/lopsided_figure8.csv}
  - {name: prism16, uri: radio://1/80/2M/E7E7E7E710, path_offset: [0.4, 0.8]}
  - {name: prism17, uri: radio://1/80/2M/E7E7E7E711, path_offset: [1.2, 0.8], path: paths/rounded_square.csv}
  - {name: prism18, uri: radio://1/80/2M/E7E7E7E712, path_offset: [2.0, 0.8], path: paths/lopsided_figure8.csv, plant_file: plant_weak_battery.yaml}
  - {name: prism19, uri: radio://1/80/2M/E7E7E7E713, path_offset: [2.8, 0.8]}
  - {name: prism20, uri: radio://1/80/2M/E7E7E7E714, path_offset: [3.6, 0.8], path: paths/rounded_square.csv}
  - {name: prism21, uri: radio://2/80/2M/E7E7E7E715, path_offset: [-3.6, 0.0], path: paths/lopsided_figure8.csv}
  - {name: prism22, uri: radio://2/80/2M/E7E7E7E716, path_offset: [-2.8, 0.0]}
  - {name: prism23, uri: radio://2/80/2M/E7E7E7E717, path_offset: [-2.0, 0.0], path: paths/rounded_square.csv}
  - {name: prism24, uri: radio://2/80/2M/E7E7E7E718, path_offset: [-1.2, 0.0], path: paths/lopsided_figure8.csv}
  - {name: prism25, uri: radio://2/80/2M/E7E7E7E719, path_offset: [-0.4, 0.0], robot_file: robots/prism_four.yaml, plant_file: plant_four.yaml, params_file: mdp_step_many_motors.yaml, model_file: models/prism_four_mlp.yaml}
  - {name: prism26, uri: radio://2/80/2M/E7E7E7E71A, path_offset: [0.4, 0.0], path: paths/rounded_square.csv}
  - {name: prism27, uri: radio://2/80/2M/E7E7E7E71B, path_offset: [1.2, 0.0], path: paths/lopsided_figure8.csv}
  - {name: prism28, uri: radio://2/80/2M/E7E7E7E71C, path_offset: [2.0, 0.0], plant_file: plant_weak_battery.yaml}
  - {name: prism29, uri: radio://2/80/2M/E7E7E7E71D, path_offset: [2.8, 0.0], path: paths/rounded_square.csv}
  - {name: prism30, uri: radio://2/80/2M/E7E7E7E71E, path_offset: [3.6, 0.0], path: paths/lopsided_figure8.csv}
  - {name: prism31, uri: radio://3/80/2M/E7E7E7E71F, path_offset: [-3.6, -0.8]}
  - {name: prism32, uri: radio://3/80/2M/E7E7E7E720, path_offset: [-2.8, -0.8], path: paths/rounded_square.csv}
  - {name: prism33, uri: radio://3/80/2M/E7E7E7E721, path_offset: [-2.0, -0.8], path: paths/lopsided_figure8.csv}
  - {name: prism34, uri: radio://3/80/2M/E7E7E7E722, path_offset: [-1.2, -0.8]}
  - {name: prism35, uri: radio://3/80/2M/E7E7E7E723, path_offset: [-0.4, -0.8], path: paths/rounded_square.csv}
  - {name: prism36, uri: radio://3/80/2M/E7E7E7E724, path_offset: [0.4, -0.8], path: paths/lopsided_figure8.csv}
  - {name: prism37, uri: radio://3/80/2M/E7E7E7E725, path_offset: [1.2, -0.8]}
  - {name: prism38, uri: radio://3/80/2M/E7E7E7E726, path_offset: [2.0, -0.8], path: paths/rounded_square.csv, plant_file: plant_weak_battery.yaml}
  - {name: prism39, uri: radio://3/80/2M/E7E7E7E727, path_offset: [2.8, -0.8], path: paths/lopsided_figure8.csv}
  - {name: prism40, uri: radio://3/80/2M/E7E7E7E728, path_offset: [3.6, -0.8]}
  - {name: prism41, uri: radio://4/80/2M/E7E7E7E729, path_offset: [-3.6, -1.6], path: paths/rounded_square.csv}
  - {name: prism42, uri: radio://4/80/2M/E7E7E7E72A, path_offset: [-2.8, -1.6], path: paths/lopsided_figure8.csv}
  - {name: prism43, uri: radio://4/80/2M/E7E7E7E72B, path_offset: [-2.0, -1.6]}
  - {name: prism44, uri: radio://4/80/2M/E7E7E7E72C, path_offset: [-1.2, -1.6], path: paths/rounded_square.csv}
  - {name: prism45, uri: radio://4/80/2M/E7E7E7E72D, path_offset: [-0.4, -1.6], path: paths/lopsided_figure8.csv}
  - {name: prism46, uri: radio://4/80/2M/E7E7E7E72E, path_offset: [0.4, -1.6]}
  - {name: prism47, uri: radio://4/80/2M/E7E7E7E72F, path_offset: [1.2, -1.6], path: paths/rounded_square.csv}
  - {name: prism48, uri: radio://4/80/2M/E7E7E7E730, path_offset: [2.0, -1.6], path: paths/lopsided_figure8.csv, plant_file: plant_weak_battery.yaml}
  - {name: prism49, uri: radio://4/80/2M/E7E7E7E731, path_offset: [2.8, -1.6]}
  - {name: prism50, uri: radio://4/80/2M/E7E7E7E732, path_offset: [3.6, -1.6], path: paths/rounded_square.csv, robot_file: robots/prism_four.yaml, plant_file: plant_four.yaml, params_file: mdp_step_many_motors.yaml, model_file: models/prism_four_mlp.yaml}
