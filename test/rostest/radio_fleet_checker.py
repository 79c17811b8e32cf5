#!/usr/bin/env python3
"""rostest node: ten robots sharing one emulated Crazyradio (umockdev), made
from a fleet file by scripts/fleet_launch (sim:=false, radios only).

The dongle's script is written here from the Crazyradio's protocol and the
legacy commander setpoint's layout (struct.pack('<fffH', roll, pitch, yaw,
thrust) behind the 0x3C header), not from the driver: robot k (address
E7E7E7E7<k>) is commanded left = 1000 k, right = 0, and the emulated dongle
answers that packet with k retransmits (status k << 4 | 1), so the retries a
robot's radio_link reports are the emulator's word that its own bytes went
out. Expectations from the fleet: a dongle of 250 exchanges/s (the emulator
itself costs most of a core at 500) shared by ten robots of one packet is
25 Hz each; the 0.2 s deadman puts zeros out within 0.2 s plus one send
(40 ms) of a robot's last command when its controller is killed, while
the other nine keep their commands; a radio manager killed outright is
respawned and every robot's first packet from it is zeros, within the Prism
firmware's own 2 s watchdog; SIGINT stops every robot with acked zeros.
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
from diagnostic_msgs.msg import DiagnosticArray
from prismbot_test_tools import TopicLog, diagnostic_values

from prismbot import processes
from prismbot.msg import MotorCommand, RadioLink

PKG = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
EMU = os.path.join(PKG, "test", "umockdev")
DEVICE = "/dev/bus/usb/001/002"
ROBOTS = 10
CAPACITY = 250.0  # exchanges/s of the emulated dongle
RATE = CAPACITY / ROBOTS  # Hz each robot is given


def control(request, value, data=b""):
    """A vendor control transfer OUT: the 8-byte setup, then its data."""
    setup = struct.pack("<BBHHH", 0x40, request, value, 0, len(data))
    return "USBDEVFS_REAPURBNDELAY 0 2 0 0 0 %d %d 0 %s" % (
        8 + len(data), len(data), (setup + data).hex().upper())


def bulk(packet, status):
    return ("USBDEVFS_REAPURBNDELAY 0 3 1 0 0 {n} {n} 0 {hex}\n"
            " USBDEVFS_REAPURBNDELAY 0 3 129 0 0 64 1 0 {st:02X}").format(
                n=len(packet), hex=packet.hex().upper(), st=status)


def setpoint(left, right):
    return b"\x3c" + struct.pack("<fffH", 0.0, 0.0, float(right), left)


def address(k):
    return "E7E7E7E7%02X" % k


def write_script(path):
    lines = [control(0x03, 2), control(0x01, 80), control(0x20, 0),  # 2M, channel 80, no carrier
             control(0x04, 3), control(0x06, 3), control(0x05, 0xA0),  # 0 dBm, 3 retries, ARD
             control(0x10, 1)]  # ACK_ENABLE
    for k in range(1, ROBOTS + 1):
        lines.append(control(0x02, 0, bytes.fromhex(address(k))))
    lines.append(bulk(setpoint(0, 0), 0x01))
    for k in range(1, ROBOTS + 1):
        lines.append(bulk(setpoint(1000 * k, 0), (k << 4) | 1))
    lines += logging_conversation()
    with open(path, "w") as f:
        f.write("@DEV %s (usbdevfs)\n" % DEVICE + "\n".join(lines) + "\n")


def logging_conversation():
    """The emulated robot's answers to the radio's logging (its TOC and blocks:
    test/umockdev/README.md), as crazyradio.ioctl holds them: every packet of
    the logging port (0x5C, 0x5D) and the ping (0xFF), each with its reply."""
    with open(os.path.join(EMU, "crazyradio.ioctl")) as f:
        script = f.read().splitlines()
    out = []
    for line, reply in zip(script, script[1:]):
        if line.startswith("USBDEVFS") and line.split()[3] == "1" and \
                line.split()[-1][:2] in ("5C", "5D", "FF"):
            out += [line, reply]
    assert len(out) >= 2 * 13, out  # reset, info, 7 items, 2 creates, 2 starts
    return out


def write_fleet(path):
    robots = [{"name": "emu%d" % k, "uri": "radio://0/80/2M/" + address(k),
               "path_offset": [1.0 * k, 0.0]} for k in range(1, ROBOTS + 1)]
    with open(path, "w") as f:
        yaml.safe_dump({"format": "prismbot-fleet/1", "radio": {"dongle_capacity": CAPACITY},
                        "robots": robots}, f)


class EmulatorDied(AssertionError):
    """umockdev-run ended under a running launch: its ioctl replay asserts
    (`submit_node == NULL`) when a killed driver left a submitted URB unreaped
    and its successor submits another (a real kernel reaps a dead process's
    URBs). The emulated hardware died, not the driver: the try is repeated."""


class Session:
    """The generated fleet launch (radios only) under umockdev-run, in a process
    group of its own: stop() ends it whole, and nothing another run started."""

    def __init__(self, work, log):
        self.log = log
        self.proc = subprocess.Popen(
            ["umockdev-run", "-d", os.path.join(EMU, "crazyradio.umockdev"),
             "-i", "%s=%s" % (DEVICE, os.path.join(work, "ten.ioctl")), "--",
             "roslaunch", "--wait", os.path.join(work, "fleet.launch"), "sim:=false",
             "controllers:=false", "mocap:=false", "rviz:=false"],
            stdout=log, stderr=subprocess.STDOUT, start_new_session=True)

    def wait(self, topic_log, predicate, timeout, what):
        """Waits for predicate() over topic_log; raises EmulatorDied as soon as
        the emulator is gone (polled every 0.1 s), AssertionError on timeout."""
        deadline = time.monotonic() + timeout
        with topic_log.cond:
            while not predicate():
                if self.proc.poll() is not None:
                    raise EmulatorDied("umockdev-run exited while waiting for %s" % what)
                left = deadline - time.monotonic()
                if left <= 0:
                    self.log.flush()
                    raise AssertionError("timed out waiting for %s\n%s" %
                                         (what, open(self.log.name).read()[-4000:]))
                topic_log.cond.wait(min(left, 0.1))

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(60)
            except subprocess.TimeoutExpired:
                pass
        try:  # an emulator that died leaves its roslaunch behind
            os.killpg(self.proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.proc.wait(10)


class RadioFleet(unittest.TestCase):
    def setUp(self):
        self.work = tempfile.mkdtemp(prefix="radio_fleet_")
        write_script(os.path.join(self.work, "ten.ioctl"))
        write_fleet(os.path.join(self.work, "fleet.yaml"))
        self.links = {k: TopicLog("/emu%d/radio_link" % k, RadioLink)
                      for k in range(1, ROBOTS + 1)}
        self.diags = TopicLog("/diagnostics", DiagnosticArray)
        self.log = open(os.path.join(self.work, "launch.log"), "w")
        subprocess.run([sys.executable, os.path.join(PKG, "scripts", "fleet_launch"),
                        os.path.join(self.work, "fleet.yaml"), "--out", self.work,
                        "--write-only"], check=True, stdout=self.log, stderr=subprocess.STDOUT)
        self.pubs = {k: rospy.Publisher("/emu%d/cmd" % k, MotorCommand, queue_size=10,
                                        tcp_nodelay=True) for k in range(2, ROBOTS + 1)}
        self.rate = rospy.Rate(50)

    def tearDown(self):
        self.log.close()

    def driving(self, k, since=0.0):
        """Robot k's packets of its own command sent after `since` (the driver's stamps)."""
        return [m for m in self.links[k].msgs
                if m.header.stamp.to_sec() > since and m.pwm[0] == 1000 * k]

    def command(self, until, what, timeout=60):
        """Commands robots 2..10 at 50 Hz until until() holds."""
        t0 = time.monotonic()
        while not until():
            self.assertLess(time.monotonic() - t0, timeout, what + "\n" + "".join(
                "emu%d: %d\n" % (k, len(self.driving(k))) for k in self.links))
            for k, p in self.pubs.items():
                p.publish(MotorCommand(pwm=[1000 * k, 0]))
            self.rate.sleep()

    def start(self, session):
        since = time.time()
        for k, l in self.links.items():
            session.wait(l, lambda l=l: len([m for m in l.msgs if m.header.stamp.to_sec() > since])
                         >= 10, 90, "emu%d's radio_link" % k)
            first = [m for m in l.msgs if m.header.stamp.to_sec() > since][:5]
            for m in first:
                self.assertEqual((tuple(m.pwm), m.sent, m.status), ((0, 0), True, 0x01), m)
        return since

    def test_ten_robots_share_one_dongle(self):
        session = Session(self.work, self.log)
        controller = None  # robot 1's controller: a process of its own, to be killed
        try:
            since = self.start(session)
            controller = subprocess.Popen(
                ["rostopic", "pub", "-r", "50", "/emu1/cmd", "prismbot/MotorCommand",
                 "{pwm: [1000, 0]}"], stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
            self.command(lambda: all(len(self.driving(k, since)) >= 3 * RATE
                                     for k in self.links), "robots not all driven")
            # Every robot's own packet: the dongle answered with its k retransmits.
            for k in self.links:
                for m in self.driving(k, since):
                    self.assertEqual((m.acked, m.retries, m.pwm[1]), (True, k, 0), (k, m))
            # The rate each received over the last 4 s of driving (by the
            # driver's own stamps: what it sent, not rospy's delivery). How
            # fast the emulated dongle answers is the host's (another machine
            # gave 20-24 Hz, a busy one less); what the driver decides is the
            # sharing: every robot the same share, and none over its target.
            end = rospy.Time.now().to_sec() - 0.5
            rates = {k: len([1 for m in self.links[k].msgs
                             if end - 4.0 < m.header.stamp.to_sec() <= end]) / 4.0
                     for k in self.links}
            mean = sum(rates.values()) / len(rates)
            for k, r in rates.items():
                self.assertAlmostEqual(r, mean, delta=0.1 * mean, msg="Hz by robot: %s" % rates)
                self.assertLessEqual(r, 1.1 * RATE, "Hz by robot: %s" % rates)
            self.assertGreater(mean, 0.25 * RATE, "the dongle all but stalled: %s" % rates)
            report = {}
            self.diags.wait(lambda: len({st.name for _, d in self.diags.entries[-40:]
                                         for st in d.status if "radio link" in st.name})
                            >= ROBOTS, 10, "diagnostics")
            for _, d in self.diags.entries[-40:]:
                for st in d.status:
                    report[st.hardware_id] = diagnostic_values(st)
            for k in self.links:
                v = report["radio://0/80/2M/" + address(k)]
                self.assertEqual(float(v["target send rate Hz"]), RATE)
                self.assertEqual(v["robots on this dongle"], str(ROBOTS))
                # The dongle's own count: at most its capacity, about the robots' sum.
                self.assertLessEqual(float(v["dongle packets/s"]), 1.1 * CAPACITY)
                self.assertGreater(float(v["dongle packets/s"]), 0.25 * CAPACITY)
                self.assertEqual(v["usb errors"], "0")
            # Kill robot 1's controller: its deadman, under the full load of ten.
            killed = time.time()
            controller.kill()
            controller.wait(10)
            self.command(lambda: time.time() > killed + 1.0, "the others driven")
            after = [m for m in self.links[1].msgs if m.header.stamp.to_sec() > killed]
            first_zero = next(m.header.stamp.to_sec() for m in after
                              if m.pwm[0] == 0 and m.status == 0x01)
            # The deadman (0.2 s) from the last command the driver received
            # (before the kill), then the next of this robot's sends at the
            # rate it gets: by the driver's stamps, which the load cannot move.
            self.assertLess(first_zero - killed, 0.2 + 1 / mean + 0.05)
            late = [m for m in after if m.header.stamp.to_sec() > killed + 0.3]
            self.assertTrue(late and all(tuple(m.pwm) == (0, 0) for m in late))
            self.assertEqual(late[-1].zero_reason, "command timed out")
            for k in range(2, ROBOTS + 1):
                # Half of what 0.7 s at its measured share holds.
                self.assertGreater(len(self.driving(k, since=killed + 0.3)),
                                   0.5 * 0.7 * mean, k)
            # The way out: every robot's zeros acknowledged.
            session.proc.send_signal(signal.SIGINT)
            self.assertEqual(session.proc.wait(60), 0)
            self.log.flush()
            text = open(self.log.name).read()
            self.assertEqual(text.count("motors stopped: the robot acknowledged zeros"), ROBOTS,
                             text[-4000:])
        finally:
            if controller and controller.poll() is None:
                controller.kill()
            session.stop()

    def test_a_killed_radio_manager_is_respawned_and_sends_zeros_first(self):
        # The radio manager killed outright (kill -9) while all its robots
        # drive: roslaunch respawns it, and every robot's first packet from
        # the fresh one is zeros, well within the Prism firmware's own 2 s
        # watchdog. Each try on a fresh emulator; an emulator that dies is
        # umockdev's, not the driver's, and its try is repeated (at most 3).
        deaths = 0
        while True:
            session = Session(self.work, self.log)
            try:
                since = self.start(session)
                self.command(lambda: all(len(self.driving(k, since)) >= RATE
                                         for k in range(2, ROBOTS + 1)), "robots not all driven")
                # This launch's manager, never another run's on the same machine.
                managers = processes.below(session.proc.pid, "__name:=radio_dongle0")
                self.assertEqual(len(managers), 1, managers)
                os.kill(managers[0], signal.SIGKILL)
                died = time.time()
                restarted = {}
                for k, l in self.links.items():
                    session.wait(l, lambda l=l: any(m.header.stamp.to_sec() > died
                                                    for m in l.msgs), 30,
                                 "emu%d's radio_link after its manager was killed" % k)
                    m = next(m for m in l.msgs if m.header.stamp.to_sec() > died)
                    self.assertEqual((tuple(m.pwm), m.status), ((0, 0), 0x01), (k, m))
                    restarted[k] = m.header.stamp.to_sec() - died
                worst = max(restarted.values())
                print("radio manager respawned: first zeros after %.2f s (worst of %d robots, "
                      "%d emulator deaths)" % (worst, ROBOTS, deaths))
                self.assertLess(worst, 2.0, "first zeros after the manager's death: %s"
                                % restarted)
                t1 = rospy.Time.now().to_sec()
                self.command(lambda: all(len(self.driving(k, since=t1)) >= RATE
                                         for k in range(2, ROBOTS + 1)),
                             "not driving again after the respawn", timeout=30)
                return
            except EmulatorDied as e:
                deaths += 1
                print("try %d: %s; repeated on a fresh emulator" % (deaths, e))
                self.assertLess(deaths, 3, "the emulator died %d times" % deaths)
            finally:
                session.stop()


if __name__ == "__main__":
    rospy.init_node("radio_fleet_checker")
    rostest.rosrun("prismbot", "radio_fleet", RadioFleet, sys.argv)
