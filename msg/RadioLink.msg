# One exchange with a robot over the Crazyradio, as the radio nodelet did it
# (published on radio_link at the send rate, for rosbag and link debugging).
Header header        # stamp: when the packet went out
uint16[] pwm         # PWM put on the wire, one per motor (MotorCommand's order)
bool sent            # false: no dongle, nothing went out
bool acked           # the robot acknowledged (status bit 0)
uint8 retries        # retransmissions the dongle needed (status bits 4-7)
uint8 status         # the dongle's raw status byte
float32 round_trip_ms
string zero_reason   # why zeros were sent; empty while driving
