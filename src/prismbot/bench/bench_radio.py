"""Benchmark of the radio driver against the emulated Crazyradio (umockdev).

Starts a private ROS master, runs radio_node under umockdev-run with the test
dongle (test/umockdev), commands it at 50 Hz for a while, and prints the send
rate (from the packets' stamps on radio_link), its jitter, and the CPU the
driver process used (from /proc, user + system), against the 100 Hz target.
"""
import argparse
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
EMU = os.path.join(REPO, "test", "umockdev")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def cpu_seconds(pid):
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    ticks = os.sysconf("SC_CLK_TCK")
    return (int(fields[11]) + int(fields[12])) / ticks  # utime + stime


def wait_for_master(uri, timeout):
    import rosgraph
    deadline = time.monotonic() + timeout
    while not rosgraph.Master("/bench_radio", master_uri=uri).is_online():
        if time.monotonic() > deadline:
            raise RuntimeError("ROS master did not start")
        time.sleep(0.05)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--seconds", type=float, default=20.0, help="measured interval, s")
    ap.add_argument("--rate", type=float, default=100.0, help="the driver's send_rate, Hz")
    ap.add_argument("--node", default=None, help="radio_node executable")
    args = ap.parse_args(argv)
    node = args.node or os.path.join(os.environ.get("PRISMBOT_WS", os.path.join(REPO, ".ws")),
                                     "devel", "lib", "prismbot", "radio_node")
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port)
    os.environ.update(env)
    master = subprocess.Popen(["rosmaster", "--core", "-p", str(port)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    log = tempfile.NamedTemporaryFile(prefix="bench_radio_", suffix=".log", delete=False)
    radio = None
    try:
        wait_for_master(env["ROS_MASTER_URI"], 30)
        radio = subprocess.Popen(
            ["umockdev-run", "-d", os.path.join(EMU, "crazyradio.umockdev"),
             "-i", "/dev/bus/usb/001/002=" + os.path.join(EMU, "crazyradio.ioctl"), "--",
             "sh", "-c", 'exec "$@"', "radio", node, "__name:=radio", "__ns:=/bench",
             "_send_rate:=%g" % args.rate], stdout=log, stderr=subprocess.STDOUT, env=env)
        import rospy
        from prismbot.msg import MotorCommand, RadioLink
        rospy.init_node("bench_radio", anonymous=True, disable_signals=True)
        stamps, statuses = [], []
        lock = threading.Lock()
        measuring = threading.Event()

        def on_link(m):
            if measuring.is_set():
                with lock:
                    stamps.append(m.header.stamp.to_sec())
                    statuses.append(m.status)

        rospy.Subscriber("/bench/radio_link", RadioLink, on_link, tcp_nodelay=True)
        pub = rospy.Publisher("/bench/cmd", MotorCommand, queue_size=10, tcp_nodelay=True)
        rospy.wait_for_message("/bench/radio_link", RadioLink, timeout=30)
        pid = int(subprocess.run(["pgrep", "-P", str(radio.pid)], capture_output=True,
                                 text=True).stdout.split()[0])
        rate = rospy.Rate(50)
        for _ in range(50):  # warm up: driving
            pub.publish(MotorCommand(pwm=[20000, 30000]))
            rate.sleep()
        cpu0, cpu_emu0, t0 = cpu_seconds(pid), cpu_seconds(radio.pid), time.monotonic()
        measuring.set()
        while time.monotonic() - t0 < args.seconds:
            pub.publish(MotorCommand(pwm=[20000, 30000]))
            rate.sleep()
        measuring.clear()
        elapsed = time.monotonic() - t0
        cpu = cpu_seconds(pid) - cpu0
        cpu_emu = cpu_seconds(radio.pid) - cpu_emu0
    finally:
        if radio is not None:
            subprocess.run(["pkill", "-INT", "-P", str(radio.pid)])
            radio.wait(30)
        master.send_signal(signal.SIGINT)
        master.wait(30)
    with lock:
        s = sorted(stamps)
        periods = [b - a for a, b in zip(s, s[1:])]
        acked_3 = sum(1 for x in statuses if x == 0x31)
    n = len(periods)
    if n < 10:
        print("too few packets measured (%d); see %s" % (len(s), log.name))
        return 1
    mean = sum(periods) / n
    std = (sum((p - mean) ** 2 for p in periods) / n) ** 0.5
    p99 = sorted(periods)[int(0.99 * (n - 1))]
    send_rate = (len(s) - 1) / (s[-1] - s[0])
    print("radio_node against the emulated Crazyradio, %.0f s, send_rate %g Hz" %
          (elapsed, args.rate))
    print("  packets: %d (%d answered 0x31, the motor packet's reply)" % (len(s), acked_3))
    print("  send rate: %.2f Hz (%.4f of the %g Hz target)" % (send_rate, send_rate / args.rate,
                                                              args.rate))
    print("  period: mean %.3f ms, std %.3f ms, 99th percentile %.3f ms, max %.3f ms" %
          (1e3 * mean, 1e3 * std, 1e3 * p99, 1e3 * max(periods)))
    print("  driver CPU: %.2f %% of one core (user + system); the emulator (umockdev-run) "
          "%.2f %%" % (100 * cpu / elapsed, 100 * cpu_emu / elapsed))
    return 0


if __name__ == "__main__":
    sys.exit(main())
