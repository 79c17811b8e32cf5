#!/usr/bin/env python3
"""rostest node: during a collection run, every PWM pair of the grid is sent
`repeats` times as a usable step, each step's command matches its announcement,
and the run ends with the motors stopped; the robot's senses come with it
(imu at the plant file's 100 Hz, battery at 10 Hz, in SI units)."""
import sys
import threading
import time
import unittest

import rospy
import rostest

from sensor_msgs.msg import BatteryState, Imu

from prismbot.msg import ExcitationStep, MotorCommand


class CollectChecker(unittest.TestCase):
    def test_every_pair(self):
        repeats = rospy.get_param("~repeats")
        lock = threading.Lock()
        steps, commands = [], []
        rospy.Subscriber("excitation", ExcitationStep,
                         lambda m: (lock.acquire(), steps.append(m), lock.release()))
        rospy.Subscriber("cmd", MotorCommand,
                         lambda m: (lock.acquire(), commands.append(m), lock.release()))
        imus, batteries = [], []
        rospy.Subscriber("imu", Imu, lambda m: (lock.acquire(), imus.append(m), lock.release()),
                         queue_size=1000)
        rospy.Subscriber("battery", BatteryState,
                         lambda m: (lock.acquire(), batteries.append(m), lock.release()))
        grid = [(l, r) for l in (0, 10000, 20000, 30000) for r in (0, 10000, 20000, 30000)]
        deadline = time.monotonic() + 200
        while True:
            with lock:
                usable = [tuple(s.pwm) for s in steps if s.usable]
                ended = len(usable) == repeats * len(grid) and commands and \
                    tuple(commands[-1].pwm) == (0, 0) and steps[-1].usable is False
            if ended:
                break
            self.assertLess(time.monotonic(), deadline, "run did not complete: %d usable steps"
                            % len(usable))
            time.sleep(0.1)
        for pair in grid:
            self.assertEqual(usable.count(pair), repeats, pair)
        # Each announced step was sent as a command at the same instant (the
        # collector also repeats the running step's command every 50 ms, so the
        # radio's command timeout holds; those repeats carry later stamps).
        with lock:
            sent = {(m.header.stamp,) + tuple(m.pwm) for m in commands}
            first_cmd = min(m.header.stamp for m in commands)
            announced = [(s.header.stamp,) + tuple(s.pwm) for s in steps
                         if s.header.stamp >= first_cmd]
        self.assertGreaterEqual(len(announced), repeats * len(grid))
        self.assertEqual([a for a in announced if a not in sent], [])
        # Between two steps (0.5 s) the command went out again about 9 times.
        self.assertGreater(len(commands), 5 * len(announced))
        # The senses over the run's own (simulated) time.
        with lock:
            span = (commands[-1].header.stamp - first_cmd).to_sec()
            in_run = [m for m in imus if first_cmd <= m.header.stamp <= commands[-1].header.stamp]
            volts = [m.voltage for m in batteries]
        self.assertGreater(len(in_run), 0.9 * 100 * span, (len(in_run), span))
        self.assertAlmostEqual(sum(m.linear_acceleration.z for m in in_run) / len(in_run),
                               9.80665, delta=0.2)
        self.assertGreater(len(volts), 0.9 * 10 * span)
        self.assertTrue(all(3.0 < v < 4.3 for v in volts), volts[:5])

if __name__ == "__main__":
    rospy.init_node("collect_checker")
    rostest.rosrun("prismbot", "collect_run_covers_every_pair", CollectChecker, sys.argv)
