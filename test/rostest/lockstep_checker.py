#!/usr/bin/env python3
"""rostest node: stands in for the controller's planner against the simulated
robot in lockstep. It answers every pose on planner_answer (as the controller
does); one answer plans full speed with a stated solve time of 0.3 s, and the
robot must stay still until 0.3 s (plus the plant's 1 ms command latency and
spin-up) after that pose arrived, and then move. Then every pose is answered
with a 50 ms solve, six 120 Hz frames long: the sim must count nearly every
one of those poses as an overrun in its diagnostics."""
import math
import threading
import unittest

import rospy
import rostest

from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped

from prismbot.msg import MotorCommand, PlannerAnswer

PLAN_AT_POSE = 30       # the pose whose answer plans full speed
SOLVE = 0.3             # s, its stated solve time
SLOW_FROM = 200         # poses from here on are answered with slow solves
SLOW_SOLVE = 0.05       # s
SLOW_POSES = 40
FULL = 30000


class Connected(rospy.SubscribeListener):
    """Set when the sim subscribes to the answers (answers sent before are lost)."""

    def __init__(self):
        super().__init__()
        self.event = threading.Event()

    def peer_subscribe(self, topic_name, topic_publish, peer_publish):
        self.event.set()


class LockstepChecker(unittest.TestCase):
    def test_lockstep(self):
        connected = Connected()
        answers = rospy.Publisher("planner_answer", PlannerAnswer, queue_size=100,
                                  subscriber_listener=connected)
        cmd = rospy.Publisher("cmd", MotorCommand, queue_size=10)
        poses = []  # (stamp s, x, y)
        lock = threading.Lock()
        done = threading.Event()
        overruns = []
        counted = threading.Event()

        def answer(stamp, solve_time=None):
            a = PlannerAnswer()
            a.header.stamp = stamp
            if solve_time is not None:
                a.solved, a.sent, a.pwm, a.solve_time = True, True, [FULL, FULL], solve_time
            answers.publish(a)

        def on_pose(msg):
            with lock:
                poses.append((msg.header.stamp.to_sec(), msg.pose.position.x, msg.pose.position.y))
                n = len(poses)
            if n == PLAN_AT_POSE or SLOW_FROM <= n < SLOW_FROM + SLOW_POSES:
                # As the controller: the command on cmd (ignored in lockstep), then the answer.
                m = MotorCommand()
                m.header.stamp = rospy.Time.now()
                m.pwm = [FULL, FULL]
                cmd.publish(m)
                answer(msg.header.stamp, SOLVE if n == PLAN_AT_POSE else SLOW_SOLVE)
            else:
                answer(msg.header.stamp)
            if n >= SLOW_FROM + SLOW_POSES + 20:
                done.set()

        def on_diagnostics(msg):
            for status in msg.status:
                if status.name.endswith("sim bot lockstep"):
                    values = {kv.key: kv.value for kv in status.values}
                    overruns.append(int(values["planner overruns"]))
                    if overruns[-1] >= SLOW_POSES - 2:
                        counted.set()

        rospy.Subscriber("/diagnostics", DiagnosticArray, on_diagnostics)
        self.assertTrue(connected.event.wait(60), "the sim never subscribed to planner_answer")
        rospy.Subscriber("pose", PoseStamped, on_pose, queue_size=100, tcp_nodelay=True)
        self.assertTrue(done.wait(150), "the sim stopped publishing poses")
        with lock:
            record = list(poses)
        # The pose the plan answered arrived at most one physics step after it
        # was exposed plus the mocap latency; the robot is still until the
        # solve ends and starts moving within half a second after.
        t_plan = record[PLAN_AT_POSE - 1][0]
        x0, y0 = record[PLAN_AT_POSE - 1][1:]
        moved = [(t, math.hypot(x - x0, y - y0)) for t, x, y in record[PLAN_AT_POSE:SLOW_FROM]]
        still = [d for t, d in moved if t < t_plan + SOLVE]
        later = [d for t, d in moved if t > t_plan + SOLVE + 0.5]
        self.assertGreater(len(still), 20)
        # Standing still: within the motion capture's jitter (0.02 mm) of the start.
        self.assertLess(max(still), 2e-4, "the robot moved before the solve ended")
        self.assertTrue(later, "no poses half a second after the solve")
        self.assertGreater(max(later), 2e-3, "the planned command was never applied")
        # Every slow solve but the first starts late: nearly every one is an overrun.
        # (The sim reports once a second of wall time.)
        self.assertTrue(counted.wait(15), "overruns in the lockstep diagnostics: %s" % overruns[-3:])
        self.assertGreaterEqual(overruns[-1], SLOW_POSES - 2)
        self.assertLessEqual(overruns[-1], SLOW_POSES)


if __name__ == "__main__":
    rospy.init_node("lockstep_checker")
    rostest.rosrun("prismbot", "lockstep_checker", LockstepChecker)
