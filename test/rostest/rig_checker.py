#!/usr/bin/env python3
"""rostest node: experiment.launch sim:=false, unchanged, against the
simulated rig (prismbot.rig): the driver's packets reach a Crazyradio
answered live, a Prism firmware decodes them into the motors of a simulated
Prism bot, and a Motive streams that body's pose back (NatNet 3.0, Y-up, as
Motive does by default). The loop is closed through every convention the
real floor crosses: Motive's axes, the Prism packet's motor order, the
robot file's wiring.

Expectations: the figure-8 lap (its length, 1.829 m, from the controller's
own tracking) completes within 150 s; the body itself, by its true poses
(the rig's log, not anything the driver or controller says), drives at
least the lap's length; its RMS cross-track is that of a working
diff-drive lap (under 5 mm: sim.launch's laps on this plant are 1-2 mm).
"""
import math
import os
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from prismbot_test_tools import TopicLog
from prismbot_test_tools import port as test_port

from prismbot.msg import Tracking
from prismbot.rig.rig import Rig
from prismbot import share

ROBOT = "rig1"
LAP = 1.829  # m, the figure-8 (a = b = 0.3 m)


class RigLap(unittest.TestCase):
    def test_the_hardware_launch_drives_the_rig_round_the_figure8(self):
        port = test_port(80)
        # The figure-8 starts at its right lobe's tip heading +y.
        rig = Rig(share.config("plant_default.yaml"), body=ROBOT, start=(0.3, 0.0, math.pi / 2),
                  command_port=port, data_port=port + 10)
        tracking = TopicLog("/%s/tracking" % ROBOT, Tracking)
        log = tempfile.NamedTemporaryFile(prefix="rig_lap_", suffix=".log", delete=False).name
        launch = subprocess.Popen(
            ["roslaunch", "prismbot", "experiment.launch", "sim:=false", "robot:=" + ROBOT,
             "mocap_server:=127.0.0.1", "local_address:=127.0.0.1", "command_port:=%d" % port,
             "data_port:=%d" % (port + 10), "record:=false", "rviz:=false"],
            stdout=open(log, "w"), stderr=subprocess.STDOUT, env=rig.env(),
            start_new_session=True)
        try:
            tracking.wait(lambda: bool(tracking.msgs) and tracking.msgs[-1].progress >= LAP, 150,
                          "the lap's end", log)
        finally:
            if launch.poll() is None:
                launch.send_signal(2)
                try:
                    launch.wait(60)
                except subprocess.TimeoutExpired:
                    launch.kill()
            rig.stop()  # the body's log is whole once its plant has stopped
            tracking.sub.unregister()
        cte = [m.cross_track_error for m in tracking.msgs]
        rms = math.sqrt(sum(c * c for c in cte) / len(cte))
        poses = rig.poses()
        travelled = sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(poses, poses[1:]))
        print("rig lap: %.3f m tracked, the body drove %.3f m, RMS cross-track %.2f mm, "
              "%d packets" % (tracking.msgs[-1].progress, travelled, 1e3 * rms, rig.robot.packets))
        self.assertGreater(travelled, 0.95 * LAP)
        self.assertLess(rms, 0.005)
        self.assertEqual(rig.bed.handler.errors, [])


if __name__ == "__main__":
    rospy.init_node("rig_checker")
    rostest.rosrun("prismbot", "rig_lap", RigLap, sys.argv)
