"""What the robot's motors do when a part of the PC side dies, measured on the
emulated Crazyradio (umockdev): the radio driver killed outright (kill -9),
and the ROS master killed while the controller keeps commanding the driver.

Starts a private ROS master, runs launch/include/radio.launch (the driver,
respawned by roslaunch) under umockdev-run in namespace /failures, drives it
with a steady command at 50 Hz, and times, from the driver's own radio_link
stamps (when each packet went out):
  kill -9 of the driver -> the first packet of its respawned successor (zeros),
  kill -9 of the master  -> the first zero packet (the driver stops taking
                            commands when the master does not answer).
"""
import argparse
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time

from prismbot import processes
from prismbot.bench.bench_radio import EMU, free_port, wait_for_master

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
LAUNCH = os.path.join(REPO, "test", "launch", "radio_failures.launch")
DRIVE = (20000, 30000)  # the command the emulated dongle acks after 3 retries


class EmulatorDied(RuntimeError):
    """umockdev-run ended: its ioctl replay asserts when a killed driver left a
    submitted URB unreaped and the successor submits another (a real kernel
    reaps a dead process's URBs). The emulated hardware died, not the driver."""


class Links:
    """The radio_link messages received, with a condition to wait on."""

    def __init__(self):
        self.cond = threading.Condition()
        self.msgs = []

    def on_link(self, m):
        with self.cond:
            self.msgs.append(m)
            self.cond.notify_all()

    def wait_for(self, predicate, timeout, what, session=None):
        """The first message that satisfies predicate; raises EmulatorDied as soon as
        the session's emulator is gone (it is polled every 0.1 s), else on timeout."""
        deadline = time.monotonic() + timeout
        with self.cond:
            while True:
                found = next((m for m in self.msgs if predicate(m)), None)
                if found is not None:
                    return found
                if session is not None and session.proc.poll() is not None:
                    raise EmulatorDied("the emulated dongle's umockdev-run exited while waiting "
                                       "for %s" % what)
                left = deadline - time.monotonic()
                if left <= 0:
                    raise RuntimeError("timed out after %g s waiting for %s" % (timeout, what))
                self.cond.wait(min(left, 0.1))


def driver_pids(session):
    """The radio drivers of this session's launch (never another run's)."""
    return processes.below(session.proc.pid, "radio_node", "__name:=radio")


def driving(m, after):
    return m.header.stamp.to_sec() > after and tuple(m.pwm) == DRIVE


def zeros(m, after):
    return m.header.stamp.to_sec() > after and tuple(m.pwm) == (0, 0)


class Session:
    """roslaunch of the radio leaf under umockdev-run with the emulated dongle.
    Each kill gets a fresh one: umockdev's emulator keeps a URB the killed
    driver submitted and never reaped, which can upset a second successor."""

    def __init__(self, log):
        # A process group of its own: stop() ends it whole, and nothing else.
        self.proc = subprocess.Popen(
            ["umockdev-run", "-d", os.path.join(EMU, "crazyradio.umockdev"),
             "-i", "/dev/bus/usb/001/002=" + os.path.join(EMU, "crazyradio.ioctl"), "--",
             "roslaunch", LAUNCH], stdout=log, stderr=subprocess.STDOUT, start_new_session=True)

    def stop(self):
        self.proc.send_signal(signal.SIGINT)
        try:
            self.proc.wait(30)
        except subprocess.TimeoutExpired:
            self.proc.kill()
        # An emulator that died leaves its roslaunch behind, respawning
        # drivers: the session's whole process group goes.
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--tries", type=int, default=3, help="kill -9 of the driver this often [3]")
    ap.add_argument("--timeout", type=float, default=30.0, help="s to wait for each event [30]")
    args = ap.parse_args(argv)
    port = free_port()
    uri = "http://127.0.0.1:%d" % port
    os.environ["ROS_MASTER_URI"] = uri
    master = subprocess.Popen(["rosmaster", "--core", "-p", str(port)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    log = tempfile.NamedTemporaryFile(prefix="radio_failures_", suffix=".log", delete=False)
    session = None
    stop_publishing = threading.Event()
    try:
        wait_for_master(uri, 30)
        import rospy
        from prismbot.msg import MotorCommand, RadioLink
        rospy.init_node("radio_failures", anonymous=True, disable_signals=True)
        links = Links()
        rospy.Subscriber("/failures/radio_link", RadioLink, links.on_link, tcp_nodelay=True)
        pub = rospy.Publisher("/failures/cmd", MotorCommand, queue_size=10, tcp_nodelay=True)

        def publish():  # the controller, at 50 Hz, until told to stop
            while not stop_publishing.is_set():
                pub.publish(MotorCommand(pwm=list(DRIVE)))
                time.sleep(0.02)
        threading.Thread(target=publish, daemon=True).start()

        print("radio driver (launch/include/radio.launch, respawned) on the emulated Crazyradio:")
        respawn = []
        emulator_deaths = 0
        k = 0
        while k < args.tries:
            session = Session(log)
            started = time.time()
            links.wait_for(lambda m: driving(m, started), args.timeout, "the driver to drive",
                           session)
            pids = driver_pids(session)
            if len(pids) != 1:
                raise RuntimeError("expected one radio_node, found %s (log %s)" % (pids, log.name))
            killed = time.time()
            os.kill(pids[0], signal.SIGKILL)
            try:
                first = links.wait_for(lambda m: m.header.stamp.to_sec() > killed, args.timeout,
                                       "a packet of the respawned driver", session)
            except EmulatorDied as e:
                # Not the driver's failure: the try is repeated on a fresh
                # emulator, a bounded number of times.
                emulator_deaths += 1
                print("  kill -9 of the driver, try %d: %s (umockdev's replay of the killed "
                      "driver's unreaped URB; log %s); repeated" % (k + 1, e, log.name))
                session.stop()
                session = None
                if emulator_deaths > args.tries:
                    raise RuntimeError("the emulator died %d times" % emulator_deaths)
                continue
            if tuple(first.pwm) != (0, 0):
                raise RuntimeError("the respawned driver's first packet was %d/%d, not zeros" %
                                   tuple(first.pwm))
            respawn.append(first.header.stamp.to_sec() - killed)
            print("  kill -9 of the driver, try %d: first packet of its successor, zeros, after "
                  "%.3f s" % (k + 1, respawn[-1]))
            session.stop()
            session = None
            k += 1
        session = Session(log)
        started = time.time()
        links.wait_for(lambda m: driving(m, started), args.timeout, "the driver to drive", session)
        killed = time.time()
        master.send_signal(signal.SIGKILL)
        master.wait(10)
        first = links.wait_for(lambda m: zeros(m, killed), args.timeout,
                               "zeros after the master died")
        print("  kill -9 of the ROS master, the controller still commanding: first zero packet "
              "after %.3f s (%s)" % (first.header.stamp.to_sec() - killed,
                                     first.zero_reason or "?"))
        if respawn:
            print("  worst of %d driver kills: %.3f s" % (len(respawn), max(respawn)))
        return 0
    finally:
        stop_publishing.set()
        if session is not None:
            session.stop()
        if master.poll() is None:
            master.kill()


if __name__ == "__main__":
    sys.exit(main())
