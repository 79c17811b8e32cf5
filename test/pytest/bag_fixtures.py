"""Small bags with known motion, written by the tests themselves."""
import math

import rosbag
import rospy
from geometry_msgs.msg import PoseStamped

from prismbot.msg import ExcitationStep, MotorCommand


def pose_msg(t, x, y, yaw):
    p = PoseStamped()
    p.header.stamp = rospy.Time.from_sec(t)
    p.header.frame_id = "world"
    p.pose.position.x, p.pose.position.y = x, y
    p.pose.orientation.z, p.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return p


def cmd_msg(t, *pwm):
    c = MotorCommand()
    c.header.stamp = rospy.Time.from_sec(t)
    c.pwm = list(pwm)
    return c


def write_bag(path, commands, motion, t_end, rate=100.0, gaps=(), excitation=None,
              jump_at=None, ns="/prismbot/"):
    """commands: [(t, pwm_0, ..., pwm_m-1)]; motion(t) -> (x, y, yaw); gaps: [(t0, t1)] without
    poses; excitation: [(t, pwm_0, ..., pwm_m-1, usable)]; jump_at: a time where the clock jumps 100 s ahead."""
    def clock(t):
        return t + 100.0 if jump_at is not None and t >= jump_at else t

    with rosbag.Bag(path, "w") as bag:
        for t, *pwm in commands:
            bag.write(ns + "cmd", cmd_msg(clock(t), *pwm), rospy.Time.from_sec(clock(t)))
        for t, *pwm, usable in excitation or ():
            e = ExcitationStep()
            e.header.stamp = rospy.Time.from_sec(t)
            e.pwm, e.duration, e.usable = list(pwm), 0.5, usable
            bag.write(ns + "excitation", e, rospy.Time.from_sec(t))
        n = int(round(t_end * rate))
        for k in range(n + 1):
            t = 1.0 + k / rate
            if any(a <= t <= b for a, b in gaps):
                continue
            bag.write(ns + "pose", pose_msg(clock(t), *motion(t)), rospy.Time.from_sec(clock(t)))
