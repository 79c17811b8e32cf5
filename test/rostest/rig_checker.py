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
least the lap's length; its RMS cross-track lies within the spread of the
same controller's laps on the same plant in simulation (prismbot_eval, 10
seeds: from the least less one sd to the most plus one sd). Both
controllers: the diff drive over NatNet 3.0 Y-up, the MDP (on the main job's
learned table) over NatNet 4.1 Z-up.
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from prismbot_test_tools import TopicLog, built_tool
from prismbot_test_tools import port as test_port

from prismbot.msg import Tracking
from prismbot.rig.rig import Rig
from prismbot import share

ROBOT = "rig1"
LAP = 1.829  # m, the figure-8 (a = b = 0.3 m)


def off_path(poses):
    """Each true position's distance (m) from the figure-8, the lemniscate of
    Gerono x = 0.3 cos t, y = 0.3 sin t cos t, sampled every 0.5 mm."""
    import numpy as np
    t = np.linspace(0, 2 * np.pi, 4000)
    path = np.c_[0.3 * np.cos(t), 0.3 * np.sin(t) * np.cos(t)]
    xy = np.array([[p[1], p[2]] for p in poses])
    return np.sqrt(((xy[:, None, :] - path[None, ::1, :]) ** 2).sum(-1)).min(axis=1)


def simulated_spread(what, args):
    """The bounds a rig lap's RMS cross-track must lie within: the same
    controller's laps on the same plant in simulation (prismbot_eval ARGS, 10
    seeds), from the least less one sd to the most plus one sd (m)."""
    sim = json.loads(subprocess.run(
        [built_tool("prismbot_eval"), "--seeds", "10", "--plant",
         share.config("plant_default.yaml"), "--json"] + list(args), check=True,
        capture_output=True, text=True).stdout)["runs"][0]["per_seed"]
    laps = [r["rms_cross_track_m"] for r in sim]
    mean = sum(laps) / len(laps)
    sd = math.sqrt(sum((x - mean) ** 2 for x in laps) / (len(laps) - 1))
    print("%s: simulated laps %.2f-%.2f mm (mean %.2f, sd %.2f)"
          % (what, 1e3 * min(laps), 1e3 * max(laps), 1e3 * mean, 1e3 * sd))
    return min(laps) - sd, max(laps) + sd


def stop(launch):
    if launch.poll() is None:
        launch.send_signal(2)
        try:
            launch.wait(60)
        except subprocess.TimeoutExpired:
            launch.kill()


class RigLap(unittest.TestCase):
    def start(self, robot, port, wiring=None, up="y", launch_args=(), version="3.0",
              stream="natnet", plant="plant_default.yaml", kind="prism", body_offset=(0, 0, 0)):
        """The rig and experiment.launch sim:=false under it; (rig, tracking, launch, log)."""
        # The figure-8 starts at its right lobe's tip heading +y.
        rig = Rig(share.config(plant), body=robot, start=(0.3, 0.0, math.pi / 2), kind=kind,
                  wiring=wiring, up=up, version=version, command_port=port, data_port=port + 1,
                  stream=stream, vrpn_port=port, body_offset=body_offset)
        if stream == "vrpn":
            launch_args = ["mocap_stream:=vrpn", "vrpn_port:=%d" % port] + list(launch_args)
        tracking = TopicLog("/%s/tracking" % robot, Tracking)
        log = tempfile.NamedTemporaryFile(prefix="rig_lap_", suffix=".log", delete=False).name
        launch = subprocess.Popen(
            ["roslaunch", "prismbot", "experiment.launch", "sim:=false", "robot:=" + robot,
             "mocap_server:=127.0.0.1", "local_address:=127.0.0.1", "command_port:=%d" % port,
             "data_port:=%d" % (port + 1), "record:=false", "rviz:=false"] + list(launch_args),
            stdout=open(log, "w"), stderr=subprocess.STDOUT, env=rig.env(),
            start_new_session=True)
        return rig, tracking, launch, log

    def lap(self, robot, port, controller, model=None, **kw):
        """One figure-8 lap of experiment.launch sim:=false on the rig, checked
        against the same controller's simulated laps on the same plant."""
        extra = ["controller:=" + controller] + (["model_file:=" + model] if model else [])
        rig, tracking, launch, log = self.start(robot, port, launch_args=extra + kw.pop("args", []),
                                                **kw)
        try:
            tracking.wait(lambda: bool(tracking.msgs) and tracking.msgs[-1].progress >= LAP, 150,
                          "the lap's end", log)
        finally:
            stop(launch)
            rig.stop()  # the body's log is whole once its plant has stopped
            tracking.sub.unregister()
        cte = [m.cross_track_error for m in tracking.msgs]
        rms = math.sqrt(sum(c * c for c in cte) / len(cte))
        poses = rig.poses()
        travelled = sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(poses, poses[1:]))
        print("rig lap (%s): %.3f m tracked, the body drove %.3f m, RMS cross-track %.2f mm, "
              "%d packets" % (controller, tracking.msgs[-1].progress, travelled, 1e3 * rms,
                              rig.robot.packets))
        self.assertGreater(travelled, 0.95 * LAP)
        low, high = simulated_spread("rig lap (%s): %.2f mm" % (controller, 1e3 * rms),
                                     ["--controller", controller] +
                                     (["--model", model] if model else []))
        self.assertGreater(rms, low)
        self.assertLess(rms, high)
        off = off_path(poses[::12])
        print("rig lap (%s): the body %.2f mm RMS off the path (its true poses)"
              % (controller, 1e3 * float((off ** 2).mean() ** 0.5)))
        self.assertLess(float((off ** 2).mean() ** 0.5), 0.005)
        self.assertEqual(rig.bed.handler.errors, [])

    def test_the_hardware_launch_drives_the_rig_round_the_figure8(self):
        # The diff drive, Motive's defaults: NatNet 3.0, Y-up.
        self.lap(ROBOT, test_port(80), "diff_drive")

    def test_the_mdp_drives_the_rig_round_the_figure8(self):
        # The MDP on the main job's learned table, Motive 3's NatNet 4.1
        # streaming Z-up, the listener told so.
        self.lap("rig5", test_port(88), "mdp", share.config("models/main_job_gaussian_table.yaml"),
                 up="z", version="4.1", args=["up_axis:=z"])

    def test_motors_wired_the_other_way_round_show_on_the_floor(self):
        # The robot built with its motors swapped (plant motor 0 on M1, not
        # M4) while the robot file says the thesis robot's wiring: every turn
        # the controller asks for goes the other way. 40 s of driving leave
        # the body far off the path, where the right wiring keeps it within
        # a few mm (the lap above).
        rig, tracking, launch, log = self.start("rig2", test_port(82), wiring=(1, 4))
        try:
            tracking.wait(lambda: bool(tracking.msgs) and
                          tracking.msgs[-1].header.stamp.to_sec() -
                          tracking.msgs[0].header.stamp.to_sec() > 40, 120, "40 s of tracking",
                          log)
        finally:
            stop(launch)
            rig.stop()
            tracking.sub.unregister()
        worst = off_path(rig.poses()[::12]).max()
        print("rig, motors swapped: the body up to %.1f mm off the path in 40 s, %.3f m of "
              "progress" % (1e3 * worst, tracking.msgs[-1].progress))
        self.assertGreater(worst, 0.03)


    def drive(self, robot, port, seconds, **kw):
        """seconds of tracking under start(...): the body's true distances off the path."""
        rig, tracking, launch, log = self.start(robot, port, **kw)
        try:
            tracking.wait(lambda: bool(tracking.msgs) and
                          tracking.msgs[-1].header.stamp.to_sec() -
                          tracking.msgs[0].header.stamp.to_sec() > seconds, 120 + seconds,
                          "%g s of tracking" % seconds, log)
        finally:
            stop(launch)
            rig.stop()
            tracking.sub.unregister()
        return off_path(rig.poses()[::12]), log  # 10 Hz of the body's poses

    def test_the_listener_must_be_told_motives_up_axis(self):
        # Motive streaming Z-up: the listener left at its Y-up default reads
        # the height for the floor's y, and the body (its true poses) leaves
        # the path within 40 s; told (up_axis:=z), it stays within a few mm,
        # streamed as NatNet 4.1 (Motive 3) there, where the lap is 3.0.
        wrong, log = self.drive("rig3", test_port(84), 40, up="z")
        print("rig, Z-up read as Y-up: the body up to %.1f mm off the path in 40 s"
              % (1e3 * wrong.max()))
        self.assertGreater(wrong.max(), 0.03, open(log).read()[-2000:])
        right, log = self.drive("rig4", test_port(86), 40, up="z", launch_args=["up_axis:=z"],
                                version="4.1")
        rms = float((right ** 2).mean() ** 0.5)
        print("rig, Z-up read as Z-up (NatNet 4.1): the body %.2f mm RMS off the path in 40 s"
              % (1e3 * rms))
        self.assertLess(rms, 0.005, open(log).read()[-2000:])


    def test_motive_over_vrpn_drives_the_rig(self):
        # Motive's VRPN server in place of NatNet (Y-up, stamps on its clock).
        off, log = self.drive("rig6", test_port(94), 40, stream="vrpn")
        rms = float((off ** 2).mean() ** 0.5)
        print("rig, Motive over VRPN: the body %.2f mm RMS off the path in 40 s" % (1e3 * rms))
        self.assertLess(rms, 0.005, open(log).read()[-2000:])


    def test_the_listener_must_be_told_the_rigid_bodys_axes(self):
        # Motive's rigid body made with its x axis a quarter turn left of the
        # robot's forward (its axes are the room's when it is made), and its
        # pivot 5 mm ahead of the robot's centre. Left untold, every heading
        # is a quarter turn off: the diff drive still follows, crabwise, more
        # than 5 mm RMS off the path in 40 s; told (yaw_offset:=1.5708, as
        # scripts/calibrate_body would find), it is within the few mm of the
        # right settings' laps.
        offset = (0.005, 0.0, math.pi / 2)
        wrong, log = self.drive("rig8", test_port(98), 40, body_offset=offset)
        wrong_rms = float((wrong ** 2).mean() ** 0.5)
        print("rig, the rigid body turned a quarter turn, untold: the body %.2f mm RMS off the "
              "path in 40 s" % (1e3 * wrong_rms))
        self.assertGreater(wrong_rms, 0.005, open(log).read()[-2000:])
        right, log = self.drive("rig9", test_port(98), 40, body_offset=offset,
                                launch_args=["yaw_offset:=%.6f" % (math.pi / 2)])
        rms = float((right ** 2).mean() ** 0.5)
        print("rig, the rigid body turned a quarter turn, told: the body %.2f mm RMS off the "
              "path in 40 s" % (1e3 * rms))
        self.assertLess(rms, 0.005, open(log).read()[-2000:])

    def test_a_stock_firmware_four_motor_robot_drives_the_rig(self):
        # The four-motor robot on stock firmware (motorPowerSet writes by name,
        # M1-M4 as config/robots/prism_four.yaml wires them), driven by the MDP
        # on its learned network: the body stays on the path.
        four = share.config("robots", "prism_four.yaml")
        off, log = self.drive("rig7", test_port(96), 40, plant="plant_four.yaml", kind="stock",
                              wiring=(3, 1, 4, 2), launch_args=[
                                  "robot_file:=" + four, "controller:=mdp",
                                  "params_file:=" + share.config("mdp_any_robot.yaml"),
                                  "model_file:=" + share.config("models", "prism_four_mlp.yaml")])
        rms = float((off ** 2).mean() ** 0.5)
        print("rig, four motors on stock firmware: the body %.2f mm RMS off the path in 40 s"
              % (1e3 * rms))
        self.assertLess(rms, 0.005, open(log).read()[-2000:])


if __name__ == "__main__":
    rospy.init_node("rig_checker")
    rostest.rosrun("prismbot", "rig_lap", RigLap, sys.argv)
