"""A fleet over three hosts (network namespaces on this machine, each its own
address and processes): the master, the radio manager and the motion capture
on the radio host, two robots' controllers on each of two controller hosts,
every host running the one generated fleet.launch (`roslaunch --local`: the
nodes of its own <machine>). The radio host's dongle is a Crazyradio answered
live (prismbot.rig), so what the robots are sent is read off the air.

Expectations (the issue's, and config/radio.yaml's deadman): every robot is
driven (motor packets with a PWM other than 0 reach it); one controller host
killed outright (every process in its namespace, kill -9) stops exactly its
two robots, each with zeros within the 0.2 s deadman plus two of its sends
and 0.1 s for a loaded machine, and only zeros after that, while the other
two are still driven.
"""
import os
import signal
import struct
import subprocess
import sys
import tempfile
import time

import pytest
import yaml

from built_tools import tool

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(REPO, "src"))
from prismbot.rig import hosts as rig_hosts  # noqa: E402

WHY_NOT = rig_hosts.available()
pytestmark = pytest.mark.skipif(WHY_NOT is not None, reason=str(WHY_NOT))

EMU = os.path.join(REPO, "test", "umockdev")
DEVICE = "/dev/bus/usb/001/002"
ZEROS = b"\x3c" + struct.pack("<fffH", 0.0, 0.0, 0.0, 0)
ROBOTS = {"emu1": "ctl1", "emu2": "ctl1", "emu3": "ctl2", "emu4": "ctl2"}
CAPACITY = 200.0  # exchanges/s given to the live dongle: 50 Hz a robot
DEADMAN = 0.2


def address(k):
    return "E7E7E7E7%02X" % k


def write_fleet(path, hosts):
    robots = [{"name": n, "uri": "radio://0/80/2M/" + address(k + 1), "machine": m,
               "controller": "diff_drive", "path_offset": [1.0 * k, 0.0]}
              for k, (n, m) in enumerate(sorted(ROBOTS.items()))]
    with open(path, "w") as f:
        yaml.safe_dump({"format": "prismbot-fleet/1",
                        "radio": {"dongle_capacity": CAPACITY, "machine": "radios"},
                        "machines": {h: {"address": hosts.address[h]} for h in hosts.ns},
                        "robots": robots}, f)


def test_a_killed_controller_host_stops_exactly_its_robots():
    from prismbot.rig.crazyradio import Crazyradio, setpoint
    from prismbot.rig.usbfs import Testbed
    work = tempfile.mkdtemp(prefix="three_hosts_")
    hosts = rig_hosts.Hosts(["radios", "ctl1", "ctl2"])
    radio = Crazyradio()
    bed = Testbed(os.path.join(EMU, "crazyradio.umockdev"), DEVICE, radio)
    procs, logs = [], {}
    try:
        write_fleet(os.path.join(work, "fleet.yaml"), hosts)
        subprocess.run([sys.executable, os.path.join(REPO, "scripts", "fleet_launch"),
                        os.path.join(work, "fleet.yaml"), "--out", work, "--write-only"],
                       check=True, capture_output=True)
        master = "http://%s:11311" % hosts.address["radios"]

        def on(host, name, cmd, env=None):
            logs[name] = open(os.path.join(work, name + ".log"), "w")
            e = dict(env or os.environ, ROS_MASTER_URI=master, ROS_IP=hosts.address[host],
                     ROS_HOME=os.path.join(work, host))
            e.pop("ROS_HOSTNAME", None)
            procs.append(subprocess.Popen(hosts.exec(host, cmd), env=e, stdout=logs[name],
                                          stderr=subprocess.STDOUT, start_new_session=True))

        radios = hosts.address["radios"]
        on("radios", "natnet", [tool("natnet_test_server"), "--bodies", ",".join(sorted(ROBOTS)),
                                "--radius", "0.1", "--bind", radios])
        args = ["sim:=false", "rviz:=false", "mocap_stream:=natnet", "mocap_server:=" + radios,
                "local_address:=" + radios]
        # The radio host launches first and starts the master (as roslaunch
        # does on the machine ROS_MASTER_URI names); the others wait for it.
        launch = ["roslaunch", "--local", os.path.join(work, "fleet.launch")] + args
        on("radios", "radios", launch, env=bed.env(os.environ))
        launch.insert(2, "--wait")
        on("ctl1", "ctl1", launch)
        on("ctl2", "ctl2", launch)

        addr = {n: address(k + 1) for k, n in enumerate(sorted(ROBOTS))}

        def motors_on(p):
            """A motor packet with a PWM other than 0 (not zeros, a log request or a ping)."""
            return setpoint(p.data) not in (None, (0, 0))

        def driven(name, since):
            return [p for p in radio.packets(addr[name], since) if motors_on(p)]

        def report():
            for f in logs.values():
                f.flush()
            return "\n".join("--- %s\n%s" % (n, open(f.name).read()[-1500:])
                             for n, f in logs.items())

        t0 = time.time()
        assert radio.wait_for(lambda w: all(driven(n, t0) for n in ROBOTS), 180), report()
        # Driven for a while: every robot's commands keep coming.
        t1 = time.time()
        assert radio.wait_for(lambda w: all(len(driven(n, t1)) >= 10 for n in ROBOTS), 60), \
            report()
        rates = {n: len(radio.packets(addr[n], t1)) / (time.time() - t1) for n in ROBOTS}

        killed_pids = hosts.kill("ctl1")
        killed = time.time()
        assert killed_pids
        # Wait 1.5 s on the air (never a sleep: the wire's own clock).
        assert radio.wait_for(lambda w: w and w[-1].time > killed + 1.5, 30), report()
        for name, host in ROBOTS.items():
            after = radio.packets(addr[name], killed)
            if host == "ctl1":
                # Stopped: the first of the zeros that nothing else follows
                # (a controller may itself command zeros now and then).
                last_driven = max([p.time for p in after if motors_on(p)], default=killed)
                stopped = next(p.time for p in after if p.time > last_driven and p.data == ZEROS)
                bound = DEADMAN + 2.0 / rates[name] + 0.1
                print("%s: stopped %.3f s after its controller host died (bound %.3f s)"
                      % (name, stopped - killed, bound))
                assert stopped - killed < bound, (name, stopped - killed, bound)
            else:
                assert driven(name, killed + 1.0), (name, report())
        assert bed.handler.errors == []
    finally:
        for p in reversed(procs):
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGINT)
        for p in reversed(procs):
            try:
                p.wait(30)
            except subprocess.TimeoutExpired:
                pass
        hosts.close()
        for f in logs.values():
            f.close()
