#!/usr/bin/env python3
"""rostest node: rviz subscribes to the path, trail, robot marker and TF, logs
no error while the robot drives a stretch of the trail, and is still running
at the end."""
import sys
import threading
import time
import unittest

import rosgraph
import rosnode
import rospy
import rostest
from nav_msgs.msg import Path
from rosgraph_msgs.msg import Log

SHOWN = ["/prismbot/reference_path", "/prismbot/trail", "/prismbot/robot_marker", "/tf"]


class RvizChecker(unittest.TestCase):
    def test_rviz_loads(self):
        errors = []
        trail_poses = [0]
        rospy.Subscriber("/rosout", Log, lambda m: errors.append(m.msg)
                         if m.name == "/rviz" and m.level >= Log.ERROR else None)

        def on_trail(msg):
            trail_poses[0] = len(msg.poses)

        rospy.Subscriber("/prismbot/trail", Path, on_trail)
        master = rosgraph.Master("/rviz_checker")
        deadline = time.monotonic() + 120
        missing = SHOWN
        while missing:
            self.assertLess(time.monotonic(), deadline, "rviz never subscribed to %s" % missing)
            subscribers = {topic: nodes for topic, nodes in master.getSystemState()[1]}
            missing = [t for t in SHOWN if "/rviz" not in subscribers.get(t, [])]
            time.sleep(0.2)
        # Let the robot draw a stretch of trail (200 trail poses, about 10 s of sim)
        # while rviz renders it; any error it logs in that time fails the test.
        while trail_poses[0] < 200:
            self.assertLess(time.monotonic(), deadline, "the trail never grew")
            time.sleep(0.2)
        self.assertEqual(errors, [])
        # And it still runs: a crashed rviz leaves its subscriptions with the master.
        self.assertTrue(rosnode.rosnode_ping("/rviz", max_count=1), "rviz is not running")


if __name__ == "__main__":
    rospy.init_node("rviz_checker")
    rostest.rosrun("prismbot", "rviz_loads_config", RvizChecker, sys.argv)
