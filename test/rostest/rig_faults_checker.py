#!/usr/bin/env python3
"""rostest node: the README's safety table measured on the simulated rig
(prismbot.rig) as the time from a fault to the robot's body standing still,
by its own true poses, not by what leaves the driver.

Each fault on a fresh rig and a fresh experiment.launch sim:=false (the
diff drive on the figure-8) with a master of its own, so that the master
too can be killed, after 8 s of driving:
  controller  the controller's nodelet manager killed outright (kill -9)
  driver      the radio driver killed outright (roslaunch respawns it)
  motive      the rig's Motive killed: no more poses
  master      the ROS master killed while everything else runs
  dongle      the Crazyradio pulled out: every USB call fails
  occluded    Motive loses the body's markers: its frames go on, the body
              in them untracked
Standing still: from then on the body stays within 0.5 mm of where it was
for the rest of the 5 s watched. The driver is the exception: its respawned
successor sends zeros first, then takes the controller's commands again, so
the robot pauses rather than stops; there the time is to its motors' zeros
(what the firmware applies, from the rig's log), and it must drive again. Bounds: the README's table (under 0.4 s
from the fault to zeros on the air for all but the dongle, whose robot the
Prism firmware's 2 s watchdog stops), plus 0.3 s for the motors to spin
down and the body to settle.
"""
import math
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest

from prismbot import processes, share
from prismbot.bench.bench_radio import free_port
from prismbot.rig.rig import Rig
from prismbot_test_tools import port as test_port

SETTLE = 0.3  # s for the motors to spin down and the body to stop
BOUND = {"controller": 0.4 + SETTLE, "driver": 0.4 + SETTLE, "motive": 0.4 + SETTLE,
         "master": 0.4 + SETTLE, "dongle": 2.0 + 0.2 + SETTLE, "occluded": 0.4 + SETTLE}


def standing_still_from(poses, since, still=0.0005):
    """The first pose time at or after `since` from which every later pose is
    within `still` m of it; None if the body never settles."""
    after = [p for p in poses if p[0] >= since]
    for i, p in enumerate(after):
        if all(math.hypot(q[1] - p[1], q[2] - p[2]) < still for q in after[i:]):
            return p[0] if i + 1 < len(after) else None
    return None


def poll(predicate, timeout, what):
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError("timed out waiting for " + what)
        time.sleep(0.1)  # polling a file the rig writes; no event to wait on


class RigFaults(unittest.TestCase):
    def run_fault(self, fault, offset):
        port = test_port(offset)
        rig = Rig(share.config("plant_default.yaml"), body="faults", start=(0.3, 0.0, math.pi / 2),
                  command_port=port, data_port=port + 1)
        env = dict(rig.env(), ROS_MASTER_URI="http://127.0.0.1:%d" % free_port())
        log = tempfile.NamedTemporaryFile(prefix="rig_%s_" % fault, suffix=".log",
                                          delete=False).name
        launch = subprocess.Popen(
            ["roslaunch", "prismbot", "experiment.launch", "sim:=false", "robot:=faults",
             "mocap_server:=127.0.0.1", "local_address:=127.0.0.1", "command_port:=%d" % port,
             "data_port:=%d" % (port + 1), "record:=false", "rviz:=false"],
            stdout=open(log, "w"), stderr=subprocess.STDOUT, env=env, start_new_session=True)
        try:
            def driven_for(seconds):
                moving = [p[0] for p in rig.poses() if any(p[4:])]
                return bool(moving) and moving[-1] - moving[0] > seconds
            poll(lambda: driven_for(8.0), 120, "8 s of driving (%s)" % open(log).read()[-2000:])
            if fault == "controller":
                victims = processes.below(launch.pid, "__name:=manager")
            elif fault == "driver":
                victims = processes.below(launch.pid, "radio_node", "__name:=radio")
            elif fault == "master":
                victims = processes.below(launch.pid, "rosmaster")
            else:
                victims = []
            if fault in ("controller", "driver", "master"):
                self.assertEqual(len(victims), 1, (fault, victims))
                os.kill(victims[0], signal.SIGKILL)
            elif fault == "motive":
                rig.procs[0].kill()
            elif fault == "dongle":
                rig.unplug()
            elif fault == "occluded":
                rig.occlude()
            t_fault = time.time()
            poll(lambda: rig.poses()[-1][0] > t_fault + 5.0, 30, "5 s watched after the fault")
        finally:
            if launch.poll() is None:
                os.killpg(launch.pid, signal.SIGINT)
                try:
                    launch.wait(60)
                except subprocess.TimeoutExpired:
                    os.killpg(launch.pid, signal.SIGKILL)
            rig.stop()
        poses = rig.poses()
        if fault == "driver":
            zero = next((p[0] for p in poses if p[0] >= t_fault and not any(p[4:])), None)
            self.assertIsNotNone(zero, "the respawned driver never sent zeros")
            self.assertTrue(any(any(p[4:]) for p in poses if p[0] > zero), "never drove again")
            print("rig fault %-10s: the motors at zero %.2f s after it, then driven again "
                  "(bound %.2f s)" % (fault, zero - t_fault, BOUND[fault]))
            self.assertLess(zero - t_fault, BOUND[fault], fault)
            return zero - t_fault
        still = standing_still_from(poses, t_fault)
        self.assertIsNotNone(still, "%s: the body never stood still" % fault)
        print("rig fault %-10s: the body stood still %.2f s after it (bound %.2f s)"
              % (fault, still - t_fault, BOUND[fault]))
        self.assertLess(still - t_fault, BOUND[fault], fault)
        return still - t_fault

    def test_controller_killed(self):
        self.run_fault("controller", 60)

    def test_driver_killed(self):
        self.run_fault("driver", 62)

    def test_motive_killed(self):
        self.run_fault("motive", 64)

    def test_master_killed(self):
        self.run_fault("master", 66)

    def test_dongle_pulled(self):
        self.run_fault("dongle", 68)

    def test_body_occluded(self):
        self.run_fault("occluded", 70)


if __name__ == "__main__":
    rospy.init_node("rig_faults_checker")
    rostest.rosrun("prismbot", "rig_faults", RigFaults, sys.argv)
