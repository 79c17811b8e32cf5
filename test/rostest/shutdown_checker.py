#!/usr/bin/env python3
"""rostest node: drives the controller with poses, sends it SIGINT, and checks
that its last command is a zero."""
import math
import os
import signal
import sys
import threading
import time
import unittest

import rosgraph
import rospy
import rostest
import xmlrpc.client
from geometry_msgs.msg import PoseStamped

from prismbot.msg import MotorCommand


def node_pid(name):
    api = rosgraph.Master("/shutdown_checker").lookupNode(name)
    code, _, pid = xmlrpc.client.ServerProxy(api).getPid("/shutdown_checker")
    assert code == 1, "cannot get the pid of %s" % name
    return pid


class ShutdownChecker(unittest.TestCase):
    def test_sigint_sends_zero_last(self):
        commands = []
        lock = threading.Lock()

        def on_cmd(msg):
            with lock:
                commands.append(tuple(msg.pwm))

        sub = rospy.Subscriber("cmd", MotorCommand, on_cmd, tcp_nodelay=True)
        pub = rospy.Publisher("pose", PoseStamped, queue_size=10, tcp_nodelay=True)
        deadline = time.monotonic() + 30
        while pub.get_num_connections() == 0 or sub.get_num_connections() == 0:
            self.assertLess(time.monotonic(), deadline, "controller never connected")
            time.sleep(0.01)
        rate = rospy.Rate(120)
        # Drive until the controller answers with a moving command.
        while True:
            self.assertLess(time.monotonic(), deadline, "no driving command")
            p = PoseStamped()
            p.header.stamp = rospy.Time.now()
            p.header.frame_id = "world"
            p.pose.position.x = 0.3
            p.pose.orientation.z = math.sin(math.pi / 4)
            p.pose.orientation.w = math.cos(math.pi / 4)
            pub.publish(p)
            with lock:
                if commands and commands[-1] != (0, 0):
                    break
            rate.sleep()
        pid = node_pid("/prismbot/controller")
        os.kill(pid, signal.SIGINT)
        # Wait for the process to go away (it is our child's sibling: poll /proc).
        while os.path.exists("/proc/%d" % pid):
            self.assertLess(time.monotonic(), deadline + 30, "controller did not exit")
            time.sleep(0.01)
        # Our connection closes once its end of stream is read: everything the
        # controller sent before exiting has then been delivered to on_cmd.
        while sub.get_num_connections() > 0:
            self.assertLess(time.monotonic(), deadline + 30, "connection never closed")
            time.sleep(0.01)
        with lock:
            self.assertTrue(commands, "no commands at all")
            self.assertEqual(commands[-1], (0, 0), "last command %s" % (commands[-1],))


if __name__ == "__main__":
    rospy.init_node("shutdown_checker")
    rostest.rosrun("prismbot", "shutdown_stops_motors", ShutdownChecker, sys.argv)
