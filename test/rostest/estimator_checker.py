#!/usr/bin/env python3
"""rostest node: the estimator on the simulated robot. Driving at 20000/20000
(Table 5.1: about 7 mm a step), the estimate follows the motion capture's
poses; occluded for 1 s (sim_bot's tracked false), it keeps moving, its
ellipse grows, and when poses return the first one lies within 4 of its
standard deviations of what it predicted for that exposure."""
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from std_msgs.msg import Bool

from prismbot.msg import MotorCommand


class EstimatorChecker(unittest.TestCase):
    def test_through_an_occlusion(self):
        lock = threading.Lock()
        poses, estimates = [], []
        rospy.Subscriber("pose", PoseStamped, lambda m: (lock.acquire(), poses.append(m),
                                                          lock.release()))
        rospy.Subscriber("pose_estimate", PoseWithCovarianceStamped,
                         lambda m: (lock.acquire(), estimates.append(m), lock.release()))
        cmd = rospy.Publisher("cmd", MotorCommand, queue_size=10)
        tracked = rospy.Publisher("sim_bot/tracked", Bool, queue_size=1, latch=True)

        def drive(seconds):
            end = time.monotonic() + seconds
            while time.monotonic() < end:
                m = MotorCommand(pwm=[20000, 20000])
                m.header.stamp = rospy.Time.now()
                cmd.publish(m)
                time.sleep(0.05)

        deadline = time.monotonic() + 60
        while True:
            with lock:
                if estimates and poses:
                    break
            self.assertLess(time.monotonic(), deadline, "no pose_estimate")
            time.sleep(0.1)
        drive(3.0)
        with lock:
            n_est = len(estimates)
            sd_before = math.sqrt(max(estimates[-1].pose.covariance[0],
                                      estimates[-1].pose.covariance[7]))
            last_pose = poses[-1]
        tracked.publish(Bool(False))
        drive(1.0)
        with lock:
            occluded = estimates[n_est:]
            moved = math.hypot(occluded[-1].pose.pose.position.x - last_pose.pose.position.x,
                               occluded[-1].pose.pose.position.y - last_pose.pose.position.y)
            sd_end = math.sqrt(max(occluded[-1].pose.covariance[0],
                                   occluded[-1].pose.covariance[7]))
            n_pose = len(poses)
        self.assertGreater(len(occluded), 50)
        self.assertGreater(moved, 0.005, "the estimate did not move through the occlusion")
        self.assertGreater(sd_end, 2 * sd_before)
        tracked.publish(Bool(True))
        drive(0.5)
        with lock:
            back = poses[n_pose]
            before = [e for e in estimates if e.header.stamp <= back.header.stamp][-1]
        # The estimate published just before the first pose back, against it
        # (the robot moves under 1 mm in the time between them).
        err = math.hypot(before.pose.pose.position.x - back.pose.position.x,
                         before.pose.pose.position.y - back.pose.position.y)
        print("first pose back: %.2f mm from the estimate (its sd %.2f mm at the end of "
              "the occlusion, %.3f before)" % (1e3 * err, 1e3 * sd_end, 1e3 * sd_before))
        self.assertLess(err, 4 * sd_end + 0.001, (err, sd_end))


if __name__ == "__main__":
    rospy.init_node("estimator_checker")
    rostest.rosrun("prismbot", "estimator_through_an_occlusion", EstimatorChecker, sys.argv)
