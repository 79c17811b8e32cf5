#!/usr/bin/env python3
"""rostest node: waits for the controller to complete laps and checks the RMS
cross-track error of the whole run from its tracking messages; with
~expect_plan, also that the planner published its plan and reported its
solves in /diagnostics."""
import math
import sys
import threading
import unittest

import rospy
import rostest

from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Path

from prismbot.msg import MotorCommand, Tracking


class LapChecker(unittest.TestCase):
    def test_lap(self):
        laps = rospy.get_param("~laps", 1)
        limit = rospy.get_param("~max_rms_cross_track")
        timeout = rospy.get_param("~timeout", 300.0)
        done = threading.Event()
        errors = []
        commands = []

        def on_tracking(msg):
            errors.append(msg.cross_track_error)
            if msg.lap >= laps:
                done.set()

        rospy.Subscriber("tracking", Tracking, on_tracking)
        rospy.Subscriber("cmd", MotorCommand, lambda m: commands.append(tuple(m.pwm)))
        plans, solves = [], []
        rospy.Subscriber("plan", Path, lambda m: plans.append(len(m.poses)))

        def on_diagnostics(msg):
            for status in msg.status:
                for kv in status.values:
                    if kv.key == "planner solves":
                        solves.append(int(kv.value))

        rospy.Subscriber("/diagnostics", DiagnosticArray, on_diagnostics)
        # Wall-clock timeout: the run is on sim time, which stops if the sim dies.
        self.assertTrue(done.wait(timeout), "no completed lap within %.0f s (saw %d poses)"
                        % (timeout, len(errors)))
        rms = math.sqrt(sum(e * e for e in errors) / len(errors))
        rospy.loginfo("lap done: %d poses, RMS cross-track %.2f mm", len(errors), rms * 1e3)
        self.assertTrue(any(l > 0 or r > 0 for l, r in commands), "robot never commanded to move")
        self.assertLess(rms, limit, "RMS cross-track %.2f mm over the lap" % (rms * 1e3))
        if rospy.get_param("~expect_plan", False):
            horizon = rospy.get_param("controller/mdp/horizon", 10)
            self.assertTrue(plans, "no plan published")
            self.assertEqual(max(plans), horizon + 1, "a plan is the pose and one per step")
            self.assertTrue(solves and max(solves) > 0, "no planner solves in /diagnostics")


if __name__ == "__main__":
    rospy.init_node("lap_checker")
    rostest.rosrun("prismbot", "baseline_completes_lap", LapChecker, sys.argv)
