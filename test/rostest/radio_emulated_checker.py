#!/usr/bin/env python3
"""rostest node: the radio nodelet against an emulated Crazyradio (umockdev).

Each case starts radio_node under umockdev-run with the hand-written device
(test/umockdev/crazyradio.umockdev) and a scripted conversation
(test/umockdev/*.ioctl). The emulated dongle only accepts the exact bytes the
script holds, so any wrong vendor request or packet fails as a USB error, and
it answers each packet with its own status byte: zeros are acked at once
(0x01), the motor packet for left 20000 / right 30000 after 3 retries (0x31),
the second robot's left 10000 / right 15000 after 2 (0x21). What the driver
reports as the reply is therefore the emulator's word on which bytes it sent.
"""
import os
import signal
import subprocess
import tempfile
import threading
import time
import unittest

import rospy
import rostest
from prismbot_test_tools import built_tool, diagnostic_values
from diagnostic_msgs.msg import DiagnosticArray

from sensor_msgs.msg import Imu

from prismbot.msg import MotorCommand, RadioLink

PKG = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
EMU = os.path.join(PKG, "test", "umockdev")
DEVICE = "/dev/bus/usb/001/002"



def radio_node():
    return built_tool("radio_node")


class Radio:
    """radio_node under umockdev-run, its output in a file."""

    def __init__(self, ns, ioctl="crazyradio.ioctl", device=True, params=(), prelude=""):
        self.ns = ns
        self.log = tempfile.NamedTemporaryFile(prefix="radio_", suffix=".log", delete=False)
        cmd = ["umockdev-run"]
        if device:
            cmd += ["-d", os.path.join(EMU, "crazyradio.umockdev"),
                    "-i", "%s=%s" % (DEVICE, os.path.join(EMU, ioctl))]
        node = [radio_node(), "__name:=radio", "__ns:=" + ns] + list(params)
        # The shell gives the node's own pid (exec), so SIGINT reaches it
        # rather than umockdev-run.
        script = prelude + 'exec "$@"'
        cmd += ["--", "sh", "-c", script, "radio"] + node
        self.proc = subprocess.Popen(cmd, stdout=self.log, stderr=subprocess.STDOUT)

    def output(self):
        with open(self.log.name) as f:
            return f.read()

    def stop(self, sig=signal.SIGINT, timeout=20):
        if self.proc.poll() is None:
            self._signal_node(sig)
        return self.proc.wait(timeout)

    def _signal_node(self, sig):
        # umockdev-run's child is sh, exec'd into radio_node.
        children = subprocess.run(["pgrep", "-P", str(self.proc.pid)], capture_output=True,
                                  text=True).stdout.split()
        for pid in children:
            os.kill(int(pid), sig)


class Recorder:
    """Collects radio_link and the radio's diagnostics, with waits on conditions."""

    def __init__(self, ns):
        self.cond = threading.Condition()
        self.links = []
        self.diags = []
        self.subs = [
            rospy.Subscriber(ns + "/radio_link", RadioLink, self._on_link, tcp_nodelay=True),
            rospy.Subscriber("/diagnostics", DiagnosticArray, self._on_diag),
        ]
        self.ns = ns

    def _on_link(self, msg):
        with self.cond:
            self.links.append((time.time(), msg))
            self.cond.notify_all()

    def _on_diag(self, msg):
        with self.cond:
            for st in msg.status:
                if st.name.startswith((self.ns + "/radio").lstrip("/")):
                    self.diags.append(st)
            self.cond.notify_all()

    def wait(self, predicate, timeout, what):
        with self.cond:
            ok = self.cond.wait_for(predicate, timeout)
        if not ok:
            raise AssertionError("timed out waiting for " + what)

    def close(self):
        for s in self.subs:
            s.unregister()


class RadioEmulated(unittest.TestCase):
    def test_init_motor_packets_timeout_and_sigint(self):
        rec = Recorder("/emu")
        radio = Radio("/emu")
        try:
            # Zeros from the start, acked: the whole init sequence matched.
            rec.wait(lambda: len(rec.links) >= 20, 30, "radio_link from the emulated dongle\n" +
                     radio.output())
            for _, m in rec.links[:20]:
                self.assertEqual((*m.pwm, m.sent, m.status), (0, 0, True, 0x01), m)
                self.assertEqual(m.zero_reason, "no command yet")
            pub = rospy.Publisher("/emu/cmd", MotorCommand, queue_size=10, tcp_nodelay=True)
            n0 = len(rec.links)
            stop_at = time.time() + 1.5
            last_cmd = None
            rate = rospy.Rate(50)
            while time.time() < stop_at:
                pub.publish(MotorCommand(pwm=[20000, 30000]))
                last_cmd = time.time()
                rate.sleep()
            # The motor packet went out byte for byte: the dongle answered 0x31.
            driving = [m for _, m in rec.links[n0:] if m.pwm[0] == 20000]
            self.assertGreater(len(driving), 100, "too few motor packets")
            for m in driving:
                self.assertEqual((m.pwm[1], m.status, m.acked, m.retries), (30000, 0x31, True, 3))
            # cmd stopped: zeros within 0.3 s, then nothing but zeros.
            rec.wait(lambda: rec.links[-1][0] > last_cmd + 0.5, 10, "radio_link after cmd")
            after = [(t, m) for t, m in rec.links if t > last_cmd]
            first_zero = next(t for t, m in after if m.pwm[0] == 0 and m.status == 0x01)
            self.assertLess(first_zero - last_cmd, 0.3)
            late = [m for t, m in after if t > last_cmd + 0.3]
            self.assertTrue(late and all(tuple(m.pwm) == (0, 0) and m.status == 0x01
                                         for m in late))
            self.assertEqual(late[-1].zero_reason, "command timed out")
            # Diagnostics: steady 100 Hz, no USB errors, firmware from bcdDevice.
            rec.wait(lambda: len(rec.diags) >= 3, 10, "radio diagnostics")
            d = diagnostic_values(rec.diags[-1])
            self.assertEqual(d["usb errors"], "0")
            self.assertEqual(d["reconnects"], "0")
            self.assertEqual(d["dongle firmware"], "99.55")
            self.assertAlmostEqual(float(d["send rate Hz"]), 100, delta=5)
            # Drive again, then SIGINT: the node's last packets are zeros, acked.
            n1 = len(rec.links)
            while len(rec.links) < n1 + 30:
                pub.publish(MotorCommand(pwm=[20000, 30000]))
                rate.sleep()
            self.assertEqual(rec.links[-1][1].status, 0x31)
            pub.publish(MotorCommand(pwm=[20000, 30000]))
            self.assertEqual(radio.stop(signal.SIGINT), 0, radio.output())
            self.assertIn("motors stopped: the robot acknowledged zeros", radio.output())
        finally:
            radio.stop(signal.SIGKILL)
            rec.close()

    def test_the_robots_senses_arrive_as_imu_with_the_toc_cached(self):
        # The script's robot answers the logging conversation (reset, the TOC
        # of 7 variables with CRC 0x50524953, the imu and battery blocks
        # created and started) and its zero setpoint's ack carries the imu
        # block's packet: gyro.z 90 deg/s, acc.z 1 g (test/umockdev/README.md).
        cache = tempfile.mkdtemp(prefix="toc_cache_")
        for attempt in ("read", "cached"):
            got = []
            cond = threading.Condition()

            def on_imu(msg):
                with cond:
                    got.append(msg)
                    cond.notify_all()
            sub = rospy.Subscriber("/senses/imu", Imu, on_imu)
            rec = Recorder("/senses")
            radio = Radio("/senses", params=["_toc_cache:=" + cache])
            try:
                with cond:
                    self.assertTrue(cond.wait_for(lambda: len(got) >= 10, 60),
                                    "no imu from the emulated robot\n" + radio.output())
                m = got[-1]
                self.assertEqual(m.header.frame_id, "senses/base_link")
                self.assertAlmostEqual(m.angular_velocity.z, 90 * 3.141592653589793 / 180, 6)
                self.assertAlmostEqual(m.linear_acceleration.z, 9.80665, 5)
                self.assertEqual(m.orientation_covariance[0], -1)
                rec.wait(lambda: any(diagnostic_values(d).get("logging") == "streaming"
                                     for d in rec.diags), 10, "logging: streaming")
                self.assertTrue(os.path.exists(os.path.join(cache, "50524953.toc")))
                # Logging rides on the motor ticks: still 100 Hz (over a
                # report's interval: not the first report's).
                n = len(rec.diags)
                rec.wait(lambda: len(rec.diags) >= n + 2, 10, "two more radio diagnostics")
                d = diagnostic_values(rec.diags[-1])
                self.assertAlmostEqual(float(d["send rate Hz"]), 100, delta=5)
                self.assertEqual(radio.stop(signal.SIGINT), 0, radio.output())
                # (its output is complete once it has exited)
                self.assertEqual("(cached)" in radio.output(), attempt == "cached",
                                 radio.output())
            finally:
                radio.stop(signal.SIGKILL)
                rec.close()
                sub.unregister()

    def test_three_and_four_motors_through_the_stock_path(self):
        # test/umockdev/stock_motors.ioctl holds motorPowerSet packets spelled from
        # cflib's set-by-name layout: enable, every output at 0, the three-motor
        # robot's M1 11000, M2 22000, M4 33000 (M4 acked after 3 retries, 0x31) and
        # the four-motor robot's M3 1000, M1 2000, M4 3000, M2 4000 (M2 after 2, 0x21).
        for robot, command, last_status in (("prism_three", [11000, 22000, 33000], 0x31),
                                             ("prism_four", [1000, 2000, 3000, 4000], 0x21)):
            ns = "/emu_" + robot
            rec = Recorder(ns)
            radio = Radio(ns, ioctl="stock_motors.ioctl",
                          params=["_robot_file:=" + os.path.join(PKG, "config", "robots", robot + ".yaml")])
            zeros = tuple([0] * len(command))
            try:
                rec.wait(lambda: len(rec.links) >= 10, 30, robot + " on radio_link\n" + radio.output())
                for _, m in rec.links[:10]:
                    self.assertEqual((tuple(m.pwm), m.sent, m.status), (zeros, True, 0x01), m)
                self.assertIn("NO motor watchdog", radio.output())
                pub = rospy.Publisher(ns + "/cmd", MotorCommand, queue_size=10, tcp_nodelay=True)
                n0 = len(rec.links)
                rate = rospy.Rate(50)
                while len([m for _, m in rec.links[n0:] if list(m.pwm) == command]) < 50:
                    pub.publish(MotorCommand(pwm=command))
                    rate.sleep()
                driving = [m for _, m in rec.links[n0:] if list(m.pwm) == command]
                # Every motor's packet matched the script, in the robot file's order.
                self.assertTrue(all(m.status == last_status and m.acked for m in driving))
                # A two-motor command is not this robot's: dropped, counted; zeros follow.
                n1 = len(rec.links)
                t_bad = time.time()
                while time.time() < t_bad + 1.0:
                    pub.publish(MotorCommand(pwm=[20000, 30000]))
                    rate.sleep()
                late = [m for t, m in rec.links[n1:] if t > t_bad + 0.3]
                self.assertTrue(late and all(tuple(m.pwm) == zeros and m.status == 0x01
                                             for m in late))
                rec.wait(lambda: rec.diags and int(diagnostic_values(rec.diags[-1])[
                    "dropped commands (wrong motor count)"]) > 10, 10, "dropped commands counted")
                d = diagnostic_values(rec.diags[-1])
                self.assertEqual(d["usb errors"], "0", radio.output())
                self.assertIn("stock", d["firmware mode"])
                # SIGINT while driving: every output zeroed and the motors disabled, acked.
                n2 = len(rec.links)
                while len(rec.links) < n2 + 20:
                    pub.publish(MotorCommand(pwm=command))
                    rate.sleep()
                self.assertEqual(radio.stop(signal.SIGINT), 0, radio.output())
                self.assertIn("motors stopped: the robot acknowledged zeros", radio.output())
            finally:
                radio.stop(signal.SIGKILL)
                rec.close()

    def test_two_robots_share_one_dongle(self):
        rec1, rec2 = Recorder("/emu1"), Recorder("/emu2")
        log = tempfile.NamedTemporaryFile(prefix="radios_", suffix=".log", delete=False)
        launch = os.path.join(PKG, "test", "rostest", "two_radios.launch")
        proc = subprocess.Popen(
            ["umockdev-run", "-d", os.path.join(EMU, "crazyradio.umockdev"),
             "-i", "%s=%s" % (DEVICE, os.path.join(EMU, "crazyradio.ioctl")),
             "--", "roslaunch", "--wait", launch], stdout=log, stderr=subprocess.STDOUT)
        try:
            p1 = rospy.Publisher("/emu1/cmd", MotorCommand, queue_size=10, tcp_nodelay=True)
            p2 = rospy.Publisher("/emu2/cmd", MotorCommand, queue_size=10, tcp_nodelay=True)
            rec1.wait(lambda: rec1.links and rec2.links, 60,
                      "both robots on radio_link\n" + open(log.name).read())
            n1, n2 = len(rec1.links), len(rec2.links)
            rate = rospy.Rate(50)
            while len(rec1.links) < n1 + 100 or len(rec2.links) < n2 + 100:
                p1.publish(MotorCommand(pwm=[20000, 30000]))
                p2.publish(MotorCommand(pwm=[10000, 15000]))
                rate.sleep()
            m1 = [m for _, m in rec1.links[n1:] if m.pwm[0] == 20000]
            m2 = [m for _, m in rec2.links[n2:] if m.pwm[0] == 10000]
            self.assertGreater(len(m1), 50)
            self.assertGreater(len(m2), 50)
            self.assertTrue(all(m.status == 0x31 for m in m1))
            self.assertTrue(all(m.status == 0x21 for m in m2))
            # Two reports of each made while both drive (the first report of a
            # nodelet has no rate yet, and diagnostic_updater's "Node starting up"
            # placeholder has no values at all).
            d1, d2 = len(rec1.diags), len(rec2.diags)
            rec1.wait(lambda: len(rec1.diags) >= d1 + 2 and len(rec2.diags) >= d2 + 2, 10,
                      "two diagnostics reports from each")
            for d in (diagnostic_values(rec1.diags[-1]), diagnostic_values(rec2.diags[-1])):
                self.assertEqual(d["usb errors"], "0")
                self.assertAlmostEqual(float(d["send rate Hz"]), 100, delta=10)
        finally:
            proc.send_signal(signal.SIGINT)
            proc.wait(30)
            rec1.close()
            rec2.close()

    def test_no_dongle_is_a_clear_error(self):
        radio = Radio("/emu_none", device=False, params=["_wait_for_dongle:=false"])
        code = radio.proc.wait(60)
        self.assertNotEqual(code, 0)
        out = radio.output()
        self.assertIn("radio not started", out)
        self.assertIn("no Crazyradio #0", out)
        self.assertIn("is the dongle plugged in?", out)

    def test_missing_dongle_waits_with_diagnostics_error(self):
        rec = Recorder("/emu_wait")
        radio = Radio("/emu_wait", device=False)
        try:
            rec.wait(lambda: len(rec.links) >= 10 and rec.diags, 30, "radio_link without dongle")
            self.assertTrue(all(not m.sent and m.pwm[0] == 0 for _, m in rec.links))
            self.assertEqual(rec.diags[-1].level, 2)
            self.assertIn("no Crazyradio #0", rec.diags[-1].message)
            self.assertEqual(radio.stop(signal.SIGINT), 0)
        finally:
            radio.stop(signal.SIGKILL)
            rec.close()

    def test_permission_denied_names_the_udev_rule(self):
        # The node cannot open the device file: read-only, and (as root) without
        # the capability that overrides file permissions.
        prelude = 'chmod 0444 "$UMOCKDEV_DIR%s"; ' % DEVICE
        if os.geteuid() == 0:
            prelude += 'set -- setpriv --bounding-set=-dac_override,-dac_read_search "$@"; '
        radio = Radio("/emu_denied", prelude=prelude)
        code = radio.proc.wait(60)
        out = radio.output()
        self.assertNotEqual(code, 0, out)
        self.assertIn("permission denied opening the Crazyradio at %s" % DEVICE, out)
        self.assertIn("udev/99-crazyradio.rules", out)

    def test_out_of_range_robot_is_a_diagnostics_error(self):
        rec = Recorder("/emu_far")
        radio = Radio("/emu_far", ioctl="out_of_range.ioctl")
        try:
            rec.wait(lambda: any(d.level == 2 for d in rec.diags), 30,
                     "ERROR diagnostics\n" + radio.output())
            bad = next(d for d in rec.diags if d.level == 2)
            self.assertIn("robot not answering", bad.message)
            self.assertTrue(all(m.sent and not m.acked for _, m in rec.links))
            self.assertEqual(diagnostic_values(bad)["usb errors"], "0")
        finally:
            radio.stop(signal.SIGINT)
            radio.stop(signal.SIGKILL)
            rec.close()


if __name__ == "__main__":
    rospy.init_node("radio_emulated_checker")
    rostest.rosrun("prismbot", "radio_emulated", RadioEmulated)
