# How well the robot follows the reference path, at the time of one pose.
Header header
# Signed distance to the nearest point of the path, m; positive when the robot
# is left of the path's direction of travel.
float64 cross_track_error
# Robot yaw minus the path tangent's direction, rad, wrapped to [-pi, pi);
# positive when the robot points left of the path.
float64 heading_error
# Arc length travelled along the path since the start, m (counts laps on a
# closed path; can decrease when the robot backs up).
float64 progress
# Arc-length position on the path, m, in [0, path_length).
float64 path_position
float64 path_length
# Completed laps of a closed path (0 on an open path until its end is reached).
uint32 lap
# True when the end of an open path has been reached.
bool finished
