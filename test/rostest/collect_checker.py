#!/usr/bin/env python3
"""rostest node: during a collection run, every PWM pair of the grid is sent
`repeats` times as a usable step, each step's command matches its announcement,
and the run ends with the motors stopped."""
import sys
import threading
import time
import unittest

import rospy
import rostest

from prismbot.msg import ExcitationStep, MotorCommand


class CollectChecker(unittest.TestCase):
    def test_every_pair(self):
        repeats = rospy.get_param("~repeats")
        lock = threading.Lock()
        steps, commands = [], []
        rospy.Subscriber("excitation", ExcitationStep,
                         lambda m: (lock.acquire(), steps.append(m), lock.release()))
        rospy.Subscriber("cmd", MotorCommand,
                         lambda m: (lock.acquire(), commands.append((m.left, m.right)), lock.release()))
        grid = [(l, r) for l in (0, 10000, 20000, 30000) for r in (0, 10000, 20000, 30000)]
        deadline = time.monotonic() + 200
        while True:
            with lock:
                usable = [(s.left, s.right) for s in steps if s.usable]
                ended = len(usable) == repeats * len(grid) and commands and commands[-1] == (0, 0) \
                    and steps[-1].usable is False
            if ended:
                break
            self.assertLess(time.monotonic(), deadline, "run did not complete: %d usable steps"
                            % len(usable))
            time.sleep(0.1)
        for pair in grid:
            self.assertEqual(usable.count(pair), repeats, pair)
        # Each announced step was sent as a command. The two subscriptions may join at
        # slightly different moments, so compare the streams from their common end.
        with lock:
            announced = [(s.left, s.right) for s in steps]
            sent = list(commands)
        n = min(len(announced), len(sent))
        self.assertGreaterEqual(n, repeats * len(grid))
        self.assertEqual(announced[-n:], sent[-n:])


if __name__ == "__main__":
    rospy.init_node("collect_checker")
    rostest.rosrun("prismbot", "collect_run_covers_every_pair", CollectChecker, sys.argv)
