# One data packet of a CRTP log block the robot streams (the robot file's
# `logging:`), as the firmware logged it: variables by their firmware names
# and in the firmware's units (gyro.* deg/s, acc.* g, pm.vbat V). The IMU and
# battery variables also go out in SI units as sensor_msgs/Imu and
# sensor_msgs/BatteryState.
Header header        # stamp: the robot's own tick on the host's clock
string block         # the block's name in the robot file
uint32 tick_ms       # the firmware's millisecond tick (24 bits)
string[] names       # e.g. gyro.z
float64[] values
