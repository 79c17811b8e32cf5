#!/usr/bin/env python3
"""rostest node: a fleet with sim:=false on the simulated rig. Three robots
on one Crazyradio (each at its own address, its own body and rigid body),
driven by the fleet launch that scripts/fleet_launch generates from a fleet
file, unchanged, as it would drive them in the room: the radio manager, the
motion capture's bodies file, a controller per robot.

Each robot runs the fleet file's default controller: the MDP on the
recovered Table 5.1's Gaussian table, one command per 0.5 s step.

Expectations: every robot's figure-8 lap (1.829 m by its own tracking)
completes within 200 s; each body, by its true poses (the rig's logs), drives
at least the lap's length and stays within 5 mm RMS of its own path, and
its RMS cross-track lies within the spread of the same controller's laps on
the same plant in simulation (prismbot_eval, 10 seeds: from the least less
one sd to the most plus one sd), so no robot was driven by another's
commands or poses.
"""
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np
import rospy
import rostest
import yaml
from prismbot_test_tools import TopicLog
from prismbot_test_tools import port as test_port
from rig_checker import LAP, off_path, simulated_spread, stop

from prismbot import share
from prismbot.fleet import fleet_launch
from prismbot.msg import Tracking
from prismbot.rig.rig import Rig, fleet_robots

ROBOTS = ["rigfleet1", "rigfleet2", "rigfleet3"]
SPACING = 0.8  # m between the figure-8s' centres along x


class RigFleet(unittest.TestCase):
    def test_a_fleet_launch_with_sim_false_drives_every_body_round_its_path(self):
        work = tempfile.mkdtemp(prefix="rig_fleet_")
        fleet = os.path.join(work, "fleet.yaml")
        with open(fleet, "w") as f:
            yaml.safe_dump({"format": "prismbot-fleet/1", "robots": [
                {"name": n, "uri": "radio://0/80/2M/E7E7E7E7%02X" % (k + 1),
                 "path_offset": [SPACING * k, 0.0]}
                for k, n in enumerate(ROBOTS)]}, f)
        self.assertEqual(fleet_launch.main([fleet, "--out", work, "--write-only"]), 0)
        port = test_port(92)
        rig = Rig(share.config("plant_default.yaml"), robots=fleet_robots(fleet),
                  command_port=port, data_port=port + 1)
        tracking = {n: TopicLog("/%s/tracking" % n, Tracking) for n in ROBOTS}
        log = os.path.join(work, "launch.log")
        launch = subprocess.Popen(
            ["roslaunch", os.path.join(work, "fleet.launch"), "sim:=false", "rviz:=false",
             "mocap_server:=127.0.0.1", "local_address:=127.0.0.1",
             "command_port:=%d" % port, "data_port:=%d" % (port + 1)],
            stdout=open(log, "w"), stderr=subprocess.STDOUT, env=rig.env(),
            start_new_session=True)
        try:
            for n, t in tracking.items():
                t.wait(lambda t=t: bool(t.msgs) and t.msgs[-1].progress >= LAP, 200,
                       "%s's lap" % n, log)
        finally:
            stop(launch)
            rig.stop()
            for t in tracking.values():
                t.sub.unregister()
        results = []
        for k, n in enumerate(ROBOTS):
            poses = rig.poses(k)
            travelled = sum(np.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(poses, poses[1:]))
            shifted = [(p[0], p[1] - SPACING * k, p[2]) + tuple(p[3:]) for p in poses[::12]]
            off = off_path(shifted)
            rms = float((off ** 2).mean() ** 0.5)
            cte = [m.cross_track_error for m in tracking[n].msgs]
            print("rig fleet: %s drove %.3f m, %.2f mm RMS off its path (its true poses; "
                  "%.2f mm by its tracking), %d packets"
                  % (n, travelled, 1e3 * rms, 1e3 * float(np.sqrt(np.mean(np.square(cte)))),
                     rig.robots[k].packets))
            results.append((n, travelled, rms, float(np.sqrt(np.mean(np.square(cte))))))
        low, high = simulated_spread("rig fleet", [
            "--controller", "mdp", "--command-period", "0.5", "--model",
            share.config("models", "recovered_table_5_1_gaussian_table.yaml"), "--params",
            share.config("mdp_step.yaml")])
        for n, travelled, rms, tracked in results:
            self.assertGreater(travelled, 0.95 * LAP, n)
            self.assertLess(rms, 0.005, n)
            self.assertGreater(tracked, low, n)
            self.assertLess(tracked, high, n)
        self.assertEqual(rig.bed.handler.errors, [])


if __name__ == "__main__":
    rospy.init_node("rig_fleet_checker")
    rostest.rosrun("prismbot", "rig_fleet", RigFleet, sys.argv)
