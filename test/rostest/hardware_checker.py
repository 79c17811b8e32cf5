#!/usr/bin/env python3
"""rostest node: the hardware launch files (collect.launch sim:=false and
experiment.launch) with the radio nodelet on the emulated Crazyradio
(umockdev, test/umockdev) and the mocap nodelet on a loopback NatNet test
server, no robot, dongle or Motive.

The emulated dongle accepts only the init sequence, zeros and the 16 motor
packets of the collector's default grid (0..30000 in steps of 10000), so a
collection that completes with every exchange acked and no USB error sent
exactly those bytes.
"""
import os
import signal
import subprocess
import tempfile
import unittest

import rospy
import rostest
from prismbot_test_tools import TopicLog, built_tool, diagnostic_values
from prismbot_test_tools import port as test_port
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped

from prismbot.msg import RadioLink, Tracking

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
EMU = os.path.join(REPO, "test", "umockdev")


def emulated(cmd):
    return ["umockdev-run", "-d", os.path.join(EMU, "crazyradio.umockdev"),
            "-i", "/dev/bus/usb/001/002=" + os.path.join(EMU, "crazyradio.ioctl"), "--"] + cmd


class Hardware(unittest.TestCase):
    def start(self, robot, launch_file, *args, offset=70):
        port = test_port(offset)
        server = subprocess.Popen([built_tool("natnet_test_server"), "--bodies", robot, "--radius",
                                   "0.1", "--command-port", str(port), "--data-port",
                                   str(port + 10)])
        log = tempfile.NamedTemporaryFile(prefix="hw_", suffix=".log", delete=False).name
        launch = subprocess.Popen(
            emulated(["roslaunch", "prismbot", launch_file, "robot:=" + robot,
                      "mocap_server:=127.0.0.1", "local_address:=127.0.0.1",
                      "command_port:=%d" % port, "data_port:=%d" % (port + 10)] + list(args)),
            stdout=open(log, "w"), stderr=subprocess.STDOUT)
        return server, launch, log

    def test_collection_on_the_emulated_robot(self):
        robot = "hw_collect"
        links = TopicLog("/%s/radio_link" % robot, RadioLink)
        poses = TopicLog("/%s/pose" % robot, PoseStamped)
        diags = TopicLog("/diagnostics", DiagnosticArray)
        server, launch, log = self.start(robot, "collect.launch", "sim:=false", "record:=false",
                                         "repeats:=2")
        try:
            self.assertEqual(launch.wait(240), 0, open(log).read()[-4000:])
        finally:
            if launch.poll() is None:
                launch.send_signal(signal.SIGINT)
                launch.wait(30)
            server.terminate()
            server.wait(10)
        self.assertGreater(len(poses.msgs), 100)
        pairs = {tuple(m.pwm) for m in links.msgs if m.sent and m.acked}
        grid = {(l, r) for l in (0, 10000, 20000, 30000) for r in (0, 10000, 20000, 30000)}
        self.assertEqual(pairs, grid)
        self.assertTrue(all(m.sent and m.acked for m in links.msgs))
        name = "%s/radio: radio link" % robot.strip("/")  # diagnostic_updater's: no leading /
        radio = [st for d in diags.msgs for st in d.status if st.name == name]
        self.assertTrue(radio)
        values = diagnostic_values(radio[-1])
        self.assertEqual(values["usb errors"], "0")
        # The schedule ends in zeros (the collector's, then the radio's own timeout).
        self.assertEqual(tuple(links.msgs[-1].pwm), (0, 0))

    def test_experiment_launch_runs_the_loop(self):
        robot = "hw_run"
        links = TopicLog("/%s/radio_link" % robot, RadioLink)
        tracking = TopicLog("/%s/tracking" % robot, Tracking)
        server, launch, log = self.start(robot, "experiment.launch", "rviz:=false",
                                         "record:=false", offset=80)
        try:
            links.wait(lambda: len(links.msgs) >= 10, 60, "radio_link", log)
            # Acked exchanges: the dongle was initialised. (The emulated dongle
            # knows only zeros and the grid's packets, so most of the
            # controller's commands fail there: this checks the wiring, not the bytes.)
            self.assertTrue(any(m.acked for m in links.msgs))
            tracking.wait(lambda: len(tracking.msgs) >= 50, 60, "tracking from the controller",
                          log)
        finally:
            launch.send_signal(signal.SIGINT)
            launch.wait(60)
            server.terminate()
            server.wait(10)


if __name__ == "__main__":
    rospy.init_node("hardware_checker")
    rostest.rosrun("prismbot", "hardware_launch", Hardware)
