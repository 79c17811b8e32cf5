# Parameters of the simulated Prism bot (prismbot/SimBot, sim_bot_node): it
# stands in for the radio, the robot and the motion capture, on the same
# topics. Read once at start; a bad value stops the nodelet with the
# parameter's name, an unknown one is warned about. These are the defaults
# (src/sim/sim_bot_params.cpp; a test keeps the two equal).

# The simulated robot (a plant YAML such as config/plant_default.yaml); required.
plant_file: ""
# Random seed of the plant's noise and the motion capture.
seed: 1
# Sim seconds per wall second (0: as fast as the CPU goes). Must be 1 when
# publish_clock is false.
speedup: 1.0
# Drive /clock (sim time); false runs on wall time.
publish_clock: true
# s: sim time at the start (ROS treats time 0 as unset).
clock_start: 1.0
# Start pose in the world frame: m, m, rad (counter-clockwise from x).
start_x: 0.3
start_y: 0.0
start_yaw: 1.5707963267948966
world_frame: world
# "": <robot name>/base_link, the robot name being the namespace's last part.
base_frame: ""
publish_tf: true
# Faster than real time (speedup != 1): wait for the controller's planner to
# answer each pose (its planner_answer topic, published by the MDP's worker)
# and apply the planned command after the solve's own wall time in sim time,
# so the planner never falls behind a sped-up robot; overruns (a pose that
# came while the previous solve would still run) are counted in the sim's
# diagnostics. Without a planner (diff_drive) nothing answers and the sim
# runs free.
lockstep: true
# s of wall time without an answer before the sim stops waiting (and runs
# free until answers come again).
lockstep_timeout: 0.5
# The simulated robot's own senses, on the topics the radio gives a real one:
# imu (sensor_msgs/Imu), battery (sensor_msgs/BatteryState) and log
# (prismbot/LogValues), from the plant file's imu and battery fields.
senses: true
# s between battery messages (the radio's default battery block: 100 ms).
battery_period: 0.1
