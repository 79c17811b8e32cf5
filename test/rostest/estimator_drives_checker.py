#!/usr/bin/env python3
"""rostest node: the baseline driving on the pose estimate. Occluded for
0.5 s (sim_bot's tracked false) it keeps commanding (no zero command); occluded
for good, it stops: zeros on cmd once the estimate's position standard
deviation has passed max_position_sd, within stale_timeout (plus a tick) of
the first estimate it refused, as the README's safety table says."""
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseWithCovarianceStamped
from std_msgs.msg import Bool

from prismbot.msg import MotorCommand


def position_sd(m):
    a, b, d = m.pose.covariance[0], m.pose.covariance[1], m.pose.covariance[7]
    return math.sqrt(0.5 * (a + d) + math.sqrt(0.25 * (a - d) ** 2 + b * b))


class EstimatorDrives(unittest.TestCase):
    def test_short_occlusion_drives_on_long_one_stops(self):
        lock = threading.Lock()
        cmds, estimates = [], []
        rospy.Subscriber("cmd", MotorCommand,
                         lambda m: (lock.acquire(), cmds.append((rospy.Time.now(), m)),
                                    lock.release()))
        rospy.Subscriber("pose_estimate", PoseWithCovarianceStamped,
                         lambda m: (lock.acquire(), estimates.append(m), lock.release()))
        tracked = rospy.Publisher("sim_bot/tracked", Bool, queue_size=1, latch=True)
        bound = rospy.get_param("controller/max_position_sd")
        stale = rospy.get_param("controller/stale_timeout")

        def wait(predicate, seconds, what):
            end = time.monotonic() + seconds
            while time.monotonic() < end:
                with lock:
                    if predicate():
                        return
                time.sleep(0.05)
            self.fail("timed out waiting for " + what)

        # Driving: non-zero commands.
        wait(lambda: sum(any(m.pwm) for _, m in cmds) > 20, 60, "the controller driving")
        tracked.publish(Bool(False))
        start = rospy.Time.now()
        rospy.sleep(0.5)
        tracked.publish(Bool(True))
        with lock:
            during = [m for t, m in cmds if t >= start]
        with lock:
            sds = [position_sd(e) for e in estimates if e.header.stamp >= start]
        self.assertTrue(during and all(any(m.pwm) for m in during[2:]),
                        "a 0.5 s occlusion stopped the robot: %s; estimate sd up to %.2f mm"
                        % ([tuple(m.pwm) for m in during], 1e3 * max(sds or [0])))
        rospy.sleep(2.0)
        tracked.publish(Bool(False))  # for good
        wait(lambda: any(position_sd(e) > bound for e in estimates[-50:]), 120,
             "the estimate's doubt to pass the bound")
        with lock:
            first_refused = next(e.header.stamp for e in estimates if position_sd(e) > bound)
        wait(lambda: cmds and not any(cmds[-1][1].pwm), 10, "zeros")
        with lock:
            first_zero = next(t for t, m in cmds if t >= first_refused and not any(m.pwm))
        self.assertLess((first_zero - first_refused).to_sec(), stale + 0.1)


if __name__ == "__main__":
    rospy.init_node("estimator_drives_checker")
    rostest.rosrun("prismbot", "estimator_drives_through_occlusions", EstimatorDrives, sys.argv)
