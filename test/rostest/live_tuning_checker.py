#!/usr/bin/env python3
"""rostest node: the controller's gains retuned live (dynamic_reconfigure) on a
running simulated lap, and its next commands follow them.

Expectations from the strategies' own definitions, not the code's output:
the differential drive (thesis Algorithm 1) sends nominal -+ gain * e, so with
gain 0 both motors get exactly the nominal PWM, and with any gain each
unclamped command's two PWMs sum to twice the nominal. The MDP's speed term is
exp(w2 / sum of the PWMs): with w2 = 1e6 it outweighs every path cost by
orders of magnitude (exp(1e6 / 60000) against exp(1e6 / 50000)), so the only
command left is the fastest, both motors at the model's top level (30000). A
change the strategy's validation refuses (a nominal PWM above pwm_max) is
named in the reply's values (the running ones kept) and changes no command.
"""
import sys
import threading
import time
import unittest

import dynamic_reconfigure.client
import rospy
import rostest

from prismbot.msg import MotorCommand


class Commands:
    def __init__(self):
        self.cond = threading.Condition()
        self.msgs = []  # (receive wall time, pwm tuple)
        rospy.Subscriber("cmd", MotorCommand, self.on, queue_size=1000)

    def on(self, m):
        with self.cond:
            self.msgs.append((time.monotonic(), tuple(m.pwm)))
            self.cond.notify_all()

    def after(self, t0):
        with self.cond:
            return [p for t, p in self.msgs if t > t0]

    def wait_for(self, predicate, timeout, what):
        """Waits (wall time) until predicate() holds over the commands received."""
        with self.cond:
            if not self.cond.wait_for(predicate, timeout):
                raise AssertionError("timed out (%.0f s wall) waiting for %s; last commands %s"
                                     % (timeout, what, [p for _, p in self.msgs[-10:]]))


class Retune(unittest.TestCase):
    def settle(self, cmds, t0, ok, what, count=40, timeout=120):
        """After t0: waits for the first command that satisfies ok (the change
        reached the strategy; one decided before it may still be in flight),
        then for `count` more, and returns those."""
        def enough():
            seen = cmds.after(t0)
            first = next((i for i, p in enumerate(seen) if ok(p)), None)
            return first is not None and len(seen) - first > count
        cmds.wait_for(enough, timeout, what)
        seen = cmds.after(t0)
        first = next(i for i, p in enumerate(seen) if ok(p))
        return seen[first + 1:]



class DiffDrive(Retune):
    def test_diff_drive_gains(self):
        cmds = Commands()
        client = dynamic_reconfigure.client.Client("controller/diff_drive", timeout=60)
        start = client.get_configuration(timeout=30)
        # The server starts from what runs (config/diff_drive.yaml as loaded).
        self.assertEqual(start["gain"], rospy.get_param("controller/diff_drive/gain"))
        self.assertEqual(start["pwm_max"], 30000)
        cmds.wait_for(lambda: any(p != (0, 0) for _, p in cmds.msgs), 120, "the robot driving")
        t0 = time.monotonic()
        reply = client.update_configuration({"gain": 0.0, "pwm_nominal": 15000.0})
        self.assertEqual((reply["gain"], reply["pwm_nominal"]), (0.0, 15000.0))
        later = self.settle(cmds, t0, lambda p: p == (15000, 15000), "gain 0 at nominal 15000")
        self.assertTrue(all(p == (15000, 15000) for p in later), later)
        # A gain again: every unclamped command sums to twice the new nominal.
        t1 = time.monotonic()
        client.update_configuration({"gain": 100000.0, "pwm_nominal": 18000.0})
        later = self.settle(cmds, t1, lambda p: p != (15000, 15000), "gain 100000 at 18000")
        unclamped = [p for p in later if all(0 < v < 30000 for v in p)]
        self.assertGreater(len(unclamped), 10, later)
        self.assertTrue(all(abs(sum(p) - 36000) <= 1 for p in unclamped), unclamped)
        self.assertGreater(len({p for p in unclamped}), 3, "steering, not a constant command")
        # Refused: a nominal PWM above pwm_max. The reply keeps what runs.
        t2 = time.monotonic()
        reply = client.update_configuration({"pwm_nominal": 40000.0})
        self.assertEqual(reply["pwm_nominal"], 18000.0)
        cmds.wait_for(lambda: len(cmds.after(t2)) > 40, 120, "commands after the refusal")
        unclamped = [p for p in cmds.after(t2) if all(0 < v < 30000 for v in p)]
        self.assertTrue(unclamped and all(abs(sum(p) - 36000) <= 1 for p in unclamped), unclamped)



class Mdp(Retune):
    def test_mdp_weights(self):
        cmds = Commands()
        client = dynamic_reconfigure.client.Client("controller/mdp", timeout=60)
        start = client.get_configuration(timeout=30)
        self.assertEqual(start["w2"], rospy.get_param("controller/mdp/w2"))
        cmds.wait_for(lambda: len([p for _, p in cmds.msgs if p != (0, 0)]) > 20, 180,
                      "the robot driving")
        t0 = time.monotonic()
        client.update_configuration({"w2": 1e6})
        later = self.settle(cmds, t0, lambda p: p == (30000, 30000), "w2 1e6: the fastest command")
        self.assertTrue(all(p == (30000, 30000) for p in later), later)
        t1 = time.monotonic()
        client.update_configuration({"w2": start["w2"]})
        # Back to the file's weight: steering again (unequal motors), which the
        # fastest-only regime above never sends.
        later = self.settle(cmds, t1, lambda p: p[0] != p[1], "w2 back: a turning command")
        # Refused: a negative weight is out of the cfg's range and is clamped
        # to 0 by dynamic_reconfigure itself; a NaN reaches the strategy,
        # which refuses it and keeps what runs.
        reply = client.update_configuration({"w1": float("nan")})
        self.assertEqual(reply["w1"], start["w1"])


if __name__ == "__main__":
    rospy.init_node("live_tuning_checker")
    strategy = rospy.get_param("~strategy")
    rostest.rosrun("prismbot", "live_tuning_" + strategy,
                   {"diff_drive": DiffDrive, "mdp": Mdp}[strategy], sys.argv)
