# Parameters of the path-following controller (prismbot/Controller,
# controller_node), besides its strategy's own section (diff_drive/ or mdp/,
# in config/diff_drive.yaml, config/mdp.yaml and the others). Read once at
# start; a bad value stops the nodelet with the parameter's name, an unknown
# one is warned about. These are the defaults
# (src/control/controller_params.cpp; a test keeps the two equal).

# The strategy: diff_drive (thesis Algorithm 1) or mdp (the planner on a learned model).
controller: diff_drive
# The robot file (config/robots/*.yaml): its motor count is every command's;
# an mdp model of another count is refused. "": the thesis robot.
robot_file: ""
# s each command is held; 0: a new command at every pose. With mdp: 0 or mdp/step.
command_period: 0.0
# s without a fresh pose before the motors stop.
stale_timeout: 0.2
# Zero command once an open path is finished.
stop_at_end: true
# The path: a CSV of x,y lines in metres or YAML {closed: true, points: [...]};
# "": the figure-8 (lemniscate of Gerono) of half-width figure8_a and height figure8_b, m.
path_file: ""
# Whether path_file is closed: auto (a CSV is closed when its last point repeats
# its first; a YAML says closed:), true or false. The loaded path is printed as
# closed or open with its length, with a warning when it looks like a closed
# path loaded open.
path_closed: auto
figure8_a: 0.3
figure8_b: 0.3
# m between the resampled path's points.
path_spacing: 0.005
# m added to every path point (robots side by side).
path_offset: [0.0, 0.0]
world_frame: world
# "": <robot name>/base_link, the robot name being the namespace's last part.
base_frame: ""
# Hz: how often a stale pose is looked for (at least twice per stale_timeout).
tick_rate: 50.0
# Where the pose comes from: mocap (the pose topic) or estimator
# (pose_estimate, from prismbot/Estimator: latency-compensated, predicted
# through occlusions). With the estimator an estimate whose position's
# standard deviation exceeds max_position_sd (m) is not taken: a long
# occlusion then goes stale after stale_timeout and stops the motors, as a
# missing pose does.
pose_source: mocap
max_position_sd: 0.003
# Poses kept in the trail, and every n-th pose goes into it.
trail_length: 2000
trail_decimation: 6
# s between /diagnostics reports.
diagnostics_period: 1.0
# s: a held command is sent again this often (the radio zeros a command older than its timeout).
command_keepalive: 0.05
# A shared floor (docs/fleet.md, A shared floor): the fleet's robots, their
# namespaces space-separated in priority order (this one among them; the first
# gives way to nobody), each one's pose and reference_path heard; "": this
# robot drives as if alone. scripts/fleet_launch writes it for a fleet file
# with shared_floor: true.
floor_robots: ""
# m, each one's footprint in that order ([]: footprint_radius for every one).
floor_radii: []
footprint_radius: 0.03
# Giving way (control/yielding.h): s of the others' way predicted, m kept
# beyond both footprints, m/s robots are predicted at along their paths, and
# s within which even a robot without priority is not run into.
give_way_horizon: 3.0
give_way_margin: 0.015
give_way_cruise_speed: 0.03
give_way_imminent: 1.5
