# Parameters of the radio nodelet (prismbot/Radio, radio_node): one robot on a
# Crazyradio PA. Read once at start; a bad value stops the nodelet with the
# parameter's name. Several robots can share one dongle (same dongle index,
# different address or channel), each nodelet in its own namespace.

# radio://<dongle index>/<channel 0-125>/<250K|1M|2M>[/<address, 10 hex digits>]
uri: radio://0/80/2M/E7E7E7E7E7
# Choose the dongle by its USB serial instead of the URI's index ("" = by index).
dongle_serial: ""
# The robot file (config/robots/*.yaml): its motors in command order, the
# Crazyflie output (M1-M4) each is wired to, and its firmware. "": the thesis
# robot (left on M4, right on M1, Prism firmware).
robot_file: ""
# The firmware the robot runs; "": the robot file's.
# prism: the Prism bot firmware fork (legacy commander packet: M4's PWM in
#        thrust, M1's in yaw; 2 motors only; its watchdog stops the motors 2 s
#        after the last packet).
# stock: stock Crazyflie firmware through the motorPowerSet parameters, any of
#        M1-M4 (one packet per motor per send). IT HAS NO WATCHDOG: if the
#        driver, radio or dongle dies the motors keep the last PWM until the
#        robot is switched off. The driver warns at start.
firmware: ""
# Packets per second to the robot; the latest command is repeated (Hz, 10..1000).
send_rate: 100.0
# true: a command unlike the last goes out at once, and the sends' grid restarts
# from it; false: it waits for the grid's next send, up to 1/send_rate (0-10 ms
# at 100 Hz), and a collection's steps then carry that much of the command
# before them (docs/rig.md).
send_on_change: true
# Zeros replace a command older than this (s, at most 1; at least 2 sends per timeout).
command_timeout: 0.2
# Commands above this are clamped (and counted); the firmware's own cap is 60000.
max_pwm: 60000
# Transmit power: -18, -12, -6 or 0 dBm.
power_dbm: 0
# Auto-retransmit count of the nRF24 (0..15) and the ack payload size the dongle waits for (bytes).
retries: 3
ack_payload_bytes: 32
# Zero packets sent on the way out (unload, SIGINT, SIGTERM) until one is acked.
stop_tries: 5
# true: a missing dongle at start is an ERROR in diagnostics and is retried
# (0.1 s doubling to 2 s); false: the nodelet does not start. A dongle that
# cannot be opened (permissions, in use) always stops it.
wait_for_dongle: true
# Publish every exchange on radio_link (prismbot/RadioLink) for rosbag and debugging.
publish_link: true
# Link quality over the last link_window exchanges: WARN below warn_ack_ratio
# (or more than 2 retries per packet), ERROR below error_ack_ratio or with no
# ack for no_ack_error seconds.
link_window: 100
warn_ack_ratio: 0.9
error_ack_ratio: 0.5
no_ack_error: 0.5
# Seconds between /diagnostics reports.
diagnostics_period: 1.0
# s between checks that the ROS master answers (0: no check). While it does
# not, commands are ignored, so zeros go out after command_timeout: without a
# master nothing can restart or reach the nodes (a respawned driver, a new
# controller, an operator's rostopic), so the robot stops rather than drive on
# on the controller's old connection.
master_check_period: 0.1
# The robot's own senses over CRTP logging: the robot file's log blocks
# (without a `logging:` key, its IMU every 10 ms and battery every 100 ms)
# published on imu (sensor_msgs/Imu), battery (sensor_msgs/BatteryState) and
# log (prismbot/LogValues). Requests and pings go out after each tick's motor
# packet, never before it; a robot that does not answer them (a firmware
# without logging) leaves the motors driven and the diagnostics at WARN.
logging: true
# Pings after a tick's packets while the robot's acks carry its log packets (0..8).
log_polls: 2
# Where a robot's TOC is kept, by the firmware's CRC ("": $ROS_HOME/prismbot/toc).
toc_cache: ""
# frame_id of imu, battery and log ("": <robot name>/base_link, the name being
# the namespace's last part).
frame_id: ""
