#!/usr/bin/env python3
"""rostest node: the mocap nodelet against test servers on loopback.

Expectations come from outside the code under test: the capture's README
(test/data/natnet-3.0-motive-2.1) for the replayed Motive session, the
Y-up to Z-up rule of docs/protocols.md, and what the test servers are told
to send (circles of 0.5 m at 0.02 m height, a clock offset for VRPN).
"""
import math
import os
import signal
import subprocess
import unittest

import rospy
import rostest
from prismbot_test_tools import port, Diagnostics, TopicLog, built_tool
from geometry_msgs.msg import PoseStamped

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
CAPTURE = os.path.join(REPO, "test", "data", "natnet-3.0-motive-2.1",
                       "traffic.pcapng")


class MocapLoopback(unittest.TestCase):
    def test_replayed_motive_capture_gives_518_racequad_poses_z_up(self):
        poses = TopicLog("/racequad/pose", PoseStamped)
        diag = Diagnostics("/mocap_replay")
        poses.wait_connected()
        server = subprocess.Popen([built_tool("natnet_test_server"), "--replay", CAPTURE, "--unicast",
                                   "--wait-for-models", "--command-port", str(port(20))])
        try:
            self.assertEqual(server.wait(120), 0)
            poses.wait(lambda: len(poses.entries) >= 518, 30, "518 poses")
            d = diag.wait_for(lambda v: int(v["frames"]) >= 518, 10, "518 frames in diagnostics")
        finally:
            server.kill()
        self.assertEqual(len(poses.entries), 518)
        self.assertEqual(d["malformed (dropped)"], "0")
        received, first = poses.entries[0]
        self.assertEqual(first.header.frame_id, "world")
        # README: position (0.1744466, 1.4471314, -0.7343040) Y-up -> (x, -z, y);
        # quaternion (-0.05459423, 0.5099482, 0.04370357, -0.8573577) -> (qx, -qz, qy, qw).
        p, q = first.pose.position, first.pose.orientation
        for got, want in ((p.x, 0.1744466), (p.y, 0.7343040), (p.z, 1.4471314),
                          (q.x, -0.05459423), (q.y, -0.04370357), (q.z, 0.5099482),
                          (q.w, -0.8573577)):
            self.assertAlmostEqual(got, want, places=6)
        # Stamped at mid-exposure: (transmit - mid-exposure) / clock = (1416497748722 -
        # 1416497730518) / 3312787 Hz = 5.495 ms before the frame left Motive.
        self.assertLessEqual(first.header.stamp.to_sec(), received - 0.005495 + 1e-4)
        stamps = [m.header.stamp.to_sec() for _, m in poses.entries]
        self.assertTrue(all(b > a for a, b in zip(stamps, stamps[1:])))

    def test_natnet_41_multicast_occlusion_and_garbage(self):
        robot1 = TopicLog("/robot1/pose", PoseStamped)
        robot2 = TopicLog("/robot2/pose", PoseStamped)
        diag = Diagnostics("/mocap_multicast")
        robot1.wait_connected()
        server = subprocess.Popen([built_tool("natnet_test_server"), "--version", "4.1", "--bodies",
                                   "robot1,robot2", "--occlude-last", "--garbage",
                                   "--wait-for-models", "--command-port", str(port(30)),
                                   "--data-port", str(port(31)), "--frames", "240"])
        try:
            self.assertEqual(server.wait(120), 0)
            robot1.wait(lambda: len(robot1.entries) >= 240, 30, "240 robot1 poses")
            d = diag.wait_for(lambda v: int(v["frames"]) >= 240, 10, "240 frames")
        finally:
            server.kill()
        self.assertEqual(d["NatNet version"], "4.1.0.0")
        self.assertEqual(d["malformed (dropped)"], "3")  # truncated, huge count, noise
        self.assertEqual(d["occluded bodies (not published)"], "240")
        self.assertEqual(len(robot2.entries), 0)  # never tracked: nothing published
        for _, m in robot1.entries:  # a 0.5 m circle on the floor, 0.02 m up (Z-up)
            p = m.pose.position
            self.assertAlmostEqual(math.hypot(p.x, p.y), 0.5, places=5)
            self.assertAlmostEqual(p.z, 0.02, places=6)
            o = m.pose.orientation
            self.assertAlmostEqual(o.x, 0, places=6)
            self.assertAlmostEqual(o.y, 0, places=6)
        # The server put mid-exposure 4 ms before transmit: the reported latency includes it.
        self.assertGreater(float(d["robot1 latency mean ms"]), 3.9)

    def test_vrpn_stamps_with_the_server_clock_and_reconnects(self):
        poses = TopicLog("/vrpn/robot1/pose", PoseStamped)
        diag = Diagnostics("/vrpn/mocap_vrpn")
        poses.wait_connected()
        # The first server runs until the client has had 100 poses (a fixed
        # lifetime failed on a busy machine, where connecting took longer), then
        # goes as Ctrl-C stops it: the client must come back to the second.
        first = subprocess.Popen([built_tool("vrpn_test_server"), "--port", str(port(40)), "--trackers",
                                  "robot1,robot2", "--clock-offset", "1000"])
        try:
            poses.wait(lambda: len(poses.entries) >= 100, 60, "VRPN poses")
            first.send_signal(signal.SIGINT)
            self.assertEqual(first.wait(30), 0)
        finally:
            first.kill()
        for received, m in poses.entries[:100]:
            self.assertAlmostEqual(m.header.stamp.to_sec() - received, 1000, delta=0.5)
            self.assertAlmostEqual(math.hypot(m.pose.position.x, m.pose.position.y), 0.5,
                                   places=6)
            self.assertAlmostEqual(m.pose.position.z, 0.02, places=9)
        n = len(poses.entries)
        second = subprocess.Popen([built_tool("vrpn_test_server"), "--port", str(port(40)), "--trackers",
                                   "robot1,robot2", "--clock-offset", "2000"])
        try:
            poses.wait(lambda: len(poses.entries) >= n + 50, 30, "poses after the server came back")
            d = diag.wait_for(lambda v: int(v["reconnects"]) >= 1, 10, "a counted reconnect")
        finally:
            second.terminate()
            second.wait(10)
        received, m = poses.entries[-1]
        self.assertAlmostEqual(m.header.stamp.to_sec() - received, 2000, delta=0.5)
        self.assertEqual(d["connected"], "true")
        self.assertEqual(d["last error"], "")  # the lost connection's error went with it

    def vrpn_poses(self, topic, port, tracker, count, what):
        """Starts a VRPN test server on port with one tracker and waits for count poses."""
        poses = TopicLog(topic, PoseStamped)
        poses.wait_connected()
        server = subprocess.Popen([built_tool("vrpn_test_server"), "--port", str(port),
                                   "--trackers", tracker])
        try:
            poses.wait(lambda: len(poses.entries) >= count, 30, what)
        finally:
            server.terminate()
            server.wait(10)

    def test_vrpn_udp_callback(self):
        self.vrpn_poses("/vrpn_callback/robot1/pose", port(50), "robot1", 50,
                        "poses by UDP call-back")

    def test_one_rigid_body_in_the_root_namespace_is_the_default_robot(self):
        self.vrpn_poses("/prismbot/pose", port(60), "prismbot", 20, "/prismbot/pose from mocap_root")

if __name__ == "__main__":
    rospy.init_node("mocap_checker")
    rostest.rosrun("prismbot", "mocap_loopback", MocapLoopback)
