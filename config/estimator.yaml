# Parameters of the estimator nodelet (prismbot/Estimator): the robot's pose
# now, fused from motion capture (pose, stamped at exposure), the gyro's yaw
# rate (imu, from the radio or the simulated robot) and the learned model's
# step for the command being sent (cmd). Publishes pose_estimate
# (geometry_msgs/PoseWithCovarianceStamped: x, y and yaw with their
# covariance, at the time of publishing). Read once at start; a bad value
# stops the nodelet with the parameter's name.

# The learned model (prismbot-model/1) whose step for each command is the
# motion between poses. Required.
model_file: ""
# The robot file (config/robots/*.yaml); "": the thesis robot.
robot_file: ""
# Take the yaw rate from imu's angular_velocity.z; false: the model's turn alone.
use_gyro: true
# Hz of pose_estimate.
publish_rate: 120.0
world_frame: world
# s between /diagnostics reports.
diagnostics_period: 1.0
# m and rad: a motion-capture pose's noise per axis (the plants' jitter is
# 0.02 mm and 1 mrad; the calibration's smooth error is not noise: it moves
# the whole estimate alike).
pose_sd: 0.00005
yaw_sd: 0.002
# rad/s: the gyro's noise on a yaw rate; s: an older yaw rate is not used.
yaw_rate_sd: 0.02
yaw_rate_timeout: 0.05
# The model's step spread is scaled by this for the motion between poses.
motion_spread_scale: 1.0
# s: a pose this late (Motive's solve and the hop) is fused at its own time.
history: 0.5
# Chi-square (3 dof) beyond which a pose is dropped as an outlier (16.27:
# 1 in 1000 of good ones); reset_after such poses in a row restart the
# estimate at the newest (the robot was moved by hand).
gate: 16.27
reset_after: 5
