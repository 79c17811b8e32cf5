#!/usr/bin/env python3
"""rostest node: a radio manager killed outright (kill -9) under load reaches
every robot of its dongle with zeros within 0.5 s of the kill, observed on
the air: ten robots of a fleet file (scripts/fleet_launch, sim:=false, radios
only) on one Crazyradio answered live (prismbot.rig: umockdev's ioctl
handler, the driver's own libusb path), whose every packet is kept with the
time it reached the dongle.

Expectations, from the issue and the Prism firmware: every robot's first
packet from the respawned manager (a new client of the dongle; the killed
one's packets still in flight are not its) is the zero setpoint (the Prism
motor packet with both PWMs 0, written here with struct.pack, not the
driver's encoder), within 0.5 s, in each of 10 kills, while both cores are
taken by two busy loops this test starts (and ends); after each respawn the
robots drive again.
"""
import os
import signal
import struct
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest
import yaml

from prismbot import processes
from prismbot.msg import MotorCommand
from prismbot.rig.crazyradio import Crazyradio
from prismbot.rig.usbfs import Testbed

PKG = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
EMU = os.path.join(PKG, "test", "umockdev")
DEVICE = "/dev/bus/usb/001/002"
ROBOTS = 10
KILLS = 10
DEADLINE = 0.5  # s from the kill to every robot's first zeros (the bar)
ZEROS = b"\x3c" + struct.pack("<fffH", 0.0, 0.0, 0.0, 0)


def address(k):
    return "E7E7E7E7%02X" % k


def driving(k):
    """Robot k's command as the checker sends it: left 1000 k, right 0."""
    return b"\x3c" + struct.pack("<fffH", 0.0, 0.0, 0.0, 1000 * k)


class ZerosFirst(unittest.TestCase):
    def setUp(self):
        self.work = tempfile.mkdtemp(prefix="zeros_first_")
        robots = [{"name": "emu%d" % k, "uri": "radio://0/80/2M/" + address(k),
                   "path_offset": [1.0 * k, 0.0]} for k in range(1, ROBOTS + 1)]
        with open(os.path.join(self.work, "fleet.yaml"), "w") as f:
            yaml.safe_dump({"format": "prismbot-fleet/1", "robots": robots}, f)
        self.log = open(os.path.join(self.work, "launch.log"), "w")
        subprocess.run([sys.executable, os.path.join(PKG, "scripts", "fleet_launch"),
                        os.path.join(self.work, "fleet.yaml"), "--out", self.work,
                        "--write-only"], check=True, stdout=self.log, stderr=subprocess.STDOUT)
        self.radio = Crazyradio()
        self.bed = Testbed(os.path.join(EMU, "crazyradio.umockdev"), DEVICE, self.radio)
        self.pubs = {k: rospy.Publisher("/emu%d/cmd" % k, MotorCommand, queue_size=10,
                                        tcp_nodelay=True) for k in range(1, ROBOTS + 1)}
        self.procs = []

    def tearDown(self):
        for p in reversed(self.procs):
            if p.poll() is None:
                p.send_signal(signal.SIGINT)
                try:
                    p.wait(60)
                except subprocess.TimeoutExpired:
                    os.killpg(p.pid, signal.SIGKILL)
                    p.wait(10)
        self.log.close()
        self.assertEqual(self.bed.handler.errors, [])

    def start(self, args, **kw):
        p = subprocess.Popen(args, start_new_session=True, **kw)
        self.procs.append(p)
        return p

    def drive_until(self, since, what, timeout=60):
        """Commands every robot at 50 Hz until each one's command is on the air
        (after `since`)."""
        rate = rospy.Rate(50)
        t0 = time.monotonic()
        while True:
            seen = {p.address for p in self.radio.packets(since=since)
                    if p.data == driving(int(p.address[-2:], 16))}
            if len(seen) == ROBOTS:
                return
            self.assertLess(time.monotonic() - t0, timeout, "%s: driving %s" % (what, seen))
            for k, pub in self.pubs.items():
                pub.publish(MotorCommand(pwm=[1000 * k, 0]))
            rate.sleep()

    def test_a_killed_manager_sends_every_robot_zeros_within_half_a_second(self):
        launch = self.start(
            ["roslaunch", "--wait", os.path.join(self.work, "fleet.launch"), "sim:=false",
             "controllers:=false", "mocap:=false", "rviz:=false"],
            stdout=self.log, stderr=subprocess.STDOUT, env=self.bed.env(os.environ))
        self.drive_until(time.time(), "the fleet's start", timeout=120)
        for _ in range(2):  # both cores taken, by processes this test owns
            self.start([sys.executable, "-c", "while True: pass"])
        worst = []
        for kill in range(KILLS):
            managers = processes.below(launch.pid, "__name:=radio_dongle0")
            self.assertEqual(len(managers), 1, managers)
            os.kill(managers[0], signal.SIGKILL)
            died = time.time()
            # The killed manager's clients: a packet it submitted just before
            # the kill can reach the air after it (sent before the kill, as a
            # real dongle would); the respawned manager is a new client.
            killed = {p.sender for p in self.radio.packets()}

            def respawned(wire):
                return [p for p in wire if p.time > died and p.sender not in killed]
            self.assertTrue(self.radio.wait_for(
                lambda w: len({p.address for p in respawned(w)}) == ROBOTS, 30),
                "kill %d: not every robot heard from the respawned manager" % kill)
            late = [p for p in self.radio.packets(since=died) if p.sender in killed]
            first = {}
            for p in respawned(self.radio.packets(since=died)):
                first.setdefault(p.address, p)
            for a, p in first.items():
                self.assertEqual(p.data, ZEROS, "kill %d: %s's first packet %r" % (kill, a, p))
            worst.append(max(p.time for p in first.values()) - died)
            print("kill %d: every robot's first zeros %.3f s after the kill (the first robot's "
                  "%.3f s; %d packets of the killed manager after it)"
                  % (kill, worst[-1], min(p.time for p in first.values()) - died, len(late)))
            self.drive_until(time.time(), "after kill %d" % kill)
        print("over %d kills under load: worst %.3f s, median %.3f s"
              % (KILLS, max(worst), sorted(worst)[KILLS // 2]))
        self.assertLess(max(worst), DEADLINE, worst)


if __name__ == "__main__":
    rospy.init_node("zeros_first_checker")
    rostest.rosrun("prismbot", "zeros_first", ZerosFirst, sys.argv)
