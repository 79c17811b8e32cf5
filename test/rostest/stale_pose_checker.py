#!/usr/bin/env python3
"""rostest node: feeds the controller poses on the figure-8, stops, and
measures how long until it commands zero. Also sends a non-finite pose."""
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped

from prismbot.msg import MotorCommand

STALE_LIMIT = 0.3  # s, the bound


class StalePoseChecker(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.commands = []  # (wall time, left, right)
        self.sub = rospy.Subscriber("cmd", MotorCommand, self.on_cmd, tcp_nodelay=True)
        self.pub = rospy.Publisher("pose", PoseStamped, queue_size=10, tcp_nodelay=True)
        deadline = time.monotonic() + 30
        while self.pub.get_num_connections() == 0 or self.sub.get_num_connections() == 0:
            self.assertLess(time.monotonic(), deadline, "controller never connected")
            rospy.sleep(0.01)

    def on_cmd(self, msg):
        with self.lock:
            self.commands.append((time.monotonic(), msg.pwm[0], msg.pwm[1]))

    def stream(self, seconds, yaw_offset=0.0, x=0.3, y=0.0):
        rate = rospy.Rate(120)
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            p = PoseStamped()
            p.header.stamp = rospy.Time.now()
            p.header.frame_id = "world"
            p.pose.position.x = x
            p.pose.position.y = y
            yaw = math.pi / 2 + yaw_offset
            p.pose.orientation.z = math.sin(yaw / 2)
            p.pose.orientation.w = math.cos(yaw / 2)
            self.pub.publish(p)
            rate.sleep()
        return time.monotonic()

    def wait_for(self, predicate, after, timeout):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with self.lock:
                for t, l, r in self.commands:
                    if t >= after and predicate(l, r):
                        return t
            rospy.sleep(0.005)
        return None

    def test_stale_pose_stops(self):
        start = time.monotonic()
        last_pose = self.stream(1.0)
        moving = self.wait_for(lambda l, r: l > 0 and r > 0, start, 1.0)
        self.assertIsNotNone(moving, "no driving command while poses streamed")
        stopped = self.wait_for(lambda l, r: l == 0 and r == 0, last_pose, 2.0)
        self.assertIsNotNone(stopped, "no zero command after the pose stream stopped")
        rospy.loginfo("zero command %.3f s after the last pose", stopped - last_pose)
        self.assertLessEqual(stopped - last_pose, STALE_LIMIT)

    def test_nonfinite_pose_stops(self):
        start = time.monotonic()
        self.stream(0.5)
        self.assertIsNotNone(self.wait_for(lambda l, r: l > 0, start, 1.0))
        sent = time.monotonic()
        self.stream(0.05, x=float("nan"))
        stopped = self.wait_for(lambda l, r: l == 0 and r == 0, sent, 1.0)
        self.assertIsNotNone(stopped, "a NaN pose did not stop the motors")
        self.assertLessEqual(stopped - sent, 0.1)


if __name__ == "__main__":
    rospy.init_node("stale_pose_checker")
    rostest.rosrun("prismbot", "stale_pose_stops_motors", StalePoseChecker, sys.argv)
