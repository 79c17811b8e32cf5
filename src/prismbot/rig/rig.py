"""The simulated rig: the robot and the room as the hardware path sees them,
for rehearsing a session before the robot is charged. Runs COMMAND (a
hardware launch, e.g. `roslaunch prismbot experiment.launch sim:=false ...`)
with:
  - a Crazyradio PA on the USB bus, answered live (umockdev's ioctl handler:
    the driver's own libusb path), with a robot at each address whose
    firmware (prismbot.rig.robot) decodes every packet;
  - each robot's body, a simulated Prism bot (prismbot_rig_plant) whose
    motors are what its firmware applies, in real time;
  - a Motive that streams the bodies' poses as NatNet frames
    (natnet_test_server --poses-port: version and up axis as asked).
One robot by the options, or a fleet's robots by its fleet file (--fleet:
each robot's rigid body, address, start, plant and robot file).
Each body's true pose and motors go to its log (t x y yaw pwm...), so what
the robot did is known apart from anything the driver or the controller says.
"""
import argparse
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time

from prismbot import built, share
from prismbot.rig import robot as firmware
from prismbot.rig.crazyradio import Crazyradio
from prismbot.rig.usbfs import Testbed

DEVICE = "/dev/bus/usb/001/002"


def description():
    """The Crazyradio's sysfs description (test/umockdev/README.md), in the
    source tree or the install's share."""
    return os.path.join(share.share_dir(), "test", "umockdev", "crazyradio.umockdev")


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class RigRobot:
    """One robot of the rig: its rigid body's name in Motive, its radio address,
    firmware (prism or stock) and wiring as built (None: the firmware's
    default), its body's start (x, y, yaw: m, m, rad) and plant file (None:
    the rig's)."""

    def __init__(self, body="prismbot", address="E7E7E7E7E7", kind="prism", wiring=None,
                 start=(0.0, 0.0, 0.0), plant=None):
        if kind not in ("prism", "stock"):
            raise ValueError("firmware: prism or stock, not %r" % kind)
        self.body, self.address, self.kind = body, address.upper(), kind
        self.wiring, self.start, self.plant = wiring, tuple(start), plant


def fleet_robots(path):
    """The rig's robots for a fleet file: each robot's rigid body, address,
    firmware and wiring (its robot file's, as built), start and plant."""
    from prismbot.bags import robot_description
    from prismbot.fleet.fleet_file import load_fleet
    fleet = load_fleet(path)
    dongles = sorted({r["dongle"] for r in fleet["robots"]})
    if dongles != [0]:
        raise ValueError("%s: the rig has one Crazyradio (radio://0/...); the fleet uses "
                         "dongles %s" % (path, ", ".join(map(str, dongles))))
    out = []
    for r in fleet["robots"]:
        robot = robot_description.load_robot(r["robot_file"] or robot_description.THESIS_ROBOT)
        wiring = tuple(int(m["output"][1]) for m in robot["motors"])
        out.append(RigRobot(r["rigid_body"], r["address"], robot.get("firmware", "prism"), wiring,
                            r["start"], r["plant_file"] or None))
    return out


class Rig:
    """The rig's three parts, started on construction; env() for COMMAND; stop().
    One robot by the keywords, or `robots` (RigRobot each); robot k's true
    poses by poses(k)."""

    def __init__(self, plant, body="prismbot", address="E7E7E7E7E7", kind="prism",
                 wiring=None, start=(0.0, 0.0, 0.0), seed=1, version="3.0", up="y",
                 command_port=1510, data_port=1511, log=None, quiet=True, robots=None,
                 stream="natnet", vrpn_port=3883, body_offset=(0.0, 0.0, 0.0),
                 ready_timeout=900.0):
        robots = robots or [RigRobot(body, address, kind, wiring, start)]
        kinds = {r.kind for r in robots}
        if len(kinds) > 1:
            raise ValueError("the rig's watchdog is one for all robots: prism or stock, not both")
        self.logs = [log] if log and len(robots) == 1 else [
            tempfile.NamedTemporaryFile(prefix="rig_%s_" % r.body, suffix=".txt",
                                        delete=False).name for r in robots]
        self.log = self.logs[0]
        motors_ports, poses_port = [free_port() for _ in robots], free_port()
        self.poses_port = poses_port
        out = subprocess.DEVNULL if quiet else None
        # The plant's own words, for the error when it cannot start.
        self.plant_output = tempfile.NamedTemporaryFile(prefix="rig_plant_", suffix=".log",
                                                        delete=False).name
        self.procs = []
        try:
            bodies = ",".join(r.body for r in robots)
            if stream == "natnet":
                motive = [built.program("natnet_test_server", "rig"), "--bodies", bodies,
                          "--poses-port", str(poses_port), "--up", up, "--version", version,
                          "--bind", "127.0.0.1", "--command-port", str(command_port),
                          "--data-port", str(data_port)]
            elif stream == "vrpn":  # Motive's VRPN streams Y-up
                motive = [built.program("vrpn_test_server", "rig"), "--trackers", bodies,
                          "--poses-port", str(poses_port), "--bind", "127.0.0.1", "--port",
                          str(vrpn_port)]
            else:
                raise ValueError("stream: natnet or vrpn, not %r" % (stream,))
            self.procs.append(subprocess.Popen(motive, stdout=out, stderr=out))
            self.procs.append(subprocess.Popen(
                [built.program("prismbot_rig_plant", "rig"), "--plant",
                 ",".join(r.plant or plant for r in robots), "--seed", str(seed), "--start",
                 ";".join(",".join("%g" % v for v in r.start) for r in robots),
                 "--motors-port", ",".join(map(str, motors_ports)), "--poses-port",
                 str(poses_port), "--watchdog", "2" if kinds == {"prism"} else "0",
                 "--log", ",".join(self.logs)] +
                (["--body-offset", ",".join("%g" % v for v in body_offset)]
                 if any(body_offset) else []), stdout=out,
                stderr=open(self.plant_output, "w") if quiet else None))
            self.robots = []
            for r, port in zip(robots, motors_ports):
                link = firmware.PlantLink(port)
                if r.kind == "prism":
                    self.robots.append(firmware.PrismFirmware(link, r.wiring or (4, 1)))
                else:
                    self.robots.append(firmware.StockFirmware(link, r.wiring or (1, 2, 3, 4)))
            self.robot = self.robots[0]
            self.radio = Crazyradio({r.address: f for r, f in zip(robots, self.robots)},
                                    everyone=False)
            self.bed = Testbed(description(), DEVICE, self.radio)
            self._wait_for_the_bodies(ready_timeout)
        except Exception:
            self.stop()
            raise

    def _wait_for_the_bodies(self, timeout):
        """Until every body steps (its first true pose logged): a plant file
        solved for the first time on this machine takes a minute or more
        (prismbot_solve_plant), and Motive is silent until then."""
        plant = self.procs[-1]
        deadline = time.monotonic() + timeout
        while not all(os.path.getsize(log) > 0 for log in self.logs):
            if plant.poll() is not None:
                with open(self.plant_output) as f:
                    raise RuntimeError("prismbot_rig_plant ended (%d): %s"
                                       % (plant.returncode, f.read()[-2000:]))
            if time.monotonic() > deadline:
                raise RuntimeError("the rig's bodies did not start within %g s" % timeout)
            time.sleep(0.1)  # polling the plant's log: it has no other signal

    def env(self, base=None):
        return self.bed.env(os.environ if base is None else base)

    def unplug(self):
        """The dongle pulled out: every USB call of the driver fails from now on."""
        self.bed.handler.gone = True

    def occlude(self, occluded=True, robot=0):
        """Motive loses (or finds again) a body's markers: its frames go on,
        with the body untracked."""
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            s.sendto(b"occlude %d %d" % (robot, int(bool(occluded))),
                     ("127.0.0.1", self.poses_port))

    def poses(self, robot=0):
        """A body's true poses so far: [(wall time s, x, y, yaw, pwm...)]."""
        with open(self.logs[robot]) as f:
            return [tuple(float(v) for v in line.split()) for line in f if line.strip()]

    def stop(self):
        for p in self.procs:
            if p.poll() is None:
                p.send_signal(signal.SIGINT)
        for p in self.procs:
            try:
                p.wait(10)
            except subprocess.TimeoutExpired:
                p.kill()
        self.procs = []


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--plant", default=os.path.join(share.config(), "plant_default.yaml"),
                    help="the robot's plant [config/plant_default.yaml]")
    ap.add_argument("--body", default="prismbot", help="Motive's rigid body name [prismbot]")
    ap.add_argument("--address", default="E7E7E7E7E7", help="the robot's radio address")
    ap.add_argument("--firmware", default="prism", choices=("prism", "stock"))
    ap.add_argument("--wiring", help="the output (1-4) of each plant motor, e.g. 4,1 [prism: "
                                     "4,1; stock: 1,2,3,4]")
    ap.add_argument("--start", default="0,0,0", help="x,y,yaw of the body (m, m, rad) [0,0,0]")
    ap.add_argument("--stream", default="natnet", choices=("natnet", "vrpn"),
                    help="what Motive streams [natnet]; VRPN is Y-up")
    ap.add_argument("--vrpn-port", type=int, default=3883)
    ap.add_argument("--version", default="3.0", help="NatNet version streamed [3.0]")
    ap.add_argument("--up", default="y", choices=("y", "z"), help="Motive's up axis [y]")
    ap.add_argument("--command-port", type=int, default=1510)
    ap.add_argument("--data-port", type=int, default=1511)
    ap.add_argument("--log", help="the body's true pose and motors [a temporary file]")
    ap.add_argument("--body-offset", default="0,0,0",
                    help="Motive's rigid body against the robot: its pivot DX,DY (m, the "
                         "robot's frame) and its x axis DYAW (rad) left of the robot's forward "
                         "[0,0,0]")
    ap.add_argument("--fleet", help="a fleet file (config/fleet*.yaml): its robots, each at its "
                                    "address, start and rigid body, in place of --body, "
                                    "--address, --firmware, --wiring and --start")
    ap.add_argument("command", nargs=argparse.REMAINDER, help="-- COMMAND ARGS...")
    args = ap.parse_args(argv)
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        ap.error("no COMMAND: rig [options] -- roslaunch prismbot experiment.launch sim:=false")
    wiring = tuple(int(w) for w in args.wiring.split(",")) if args.wiring else None
    try:
        robots = fleet_robots(args.fleet) if args.fleet else None
    except ValueError as e:  # a fleet file's FleetError too
        ap.error(str(e))
    rig = Rig(args.plant, args.body, args.address, args.firmware, wiring,
              tuple(float(v) for v in args.start.split(",")), version=args.version, up=args.up,
              command_port=args.command_port, data_port=args.data_port, log=args.log,
              quiet=False, robots=robots, stream=args.stream, vrpn_port=args.vrpn_port,
              body_offset=tuple(float(v) for v in args.body_offset.split(",")))
    for r, log in zip(robots or [RigRobot(args.body, args.address, args.firmware)], rig.logs):
        print("rig: %s %s at %s on the emulated Crazyradio; its body's poses in %s"
              % (r.body, r.kind, r.address, log), flush=True)
    if args.stream == "vrpn":
        print("rig: Motive VRPN on 127.0.0.1:%d" % args.vrpn_port, flush=True)
    else:
        print("rig: Motive NatNet %s %s-up on 127.0.0.1:%d" % (args.version, args.up,
                                                               args.command_port), flush=True)
    proc = subprocess.Popen(command, env=rig.env())
    try:
        return proc.wait()
    except KeyboardInterrupt:
        proc.send_signal(signal.SIGINT)
        return proc.wait()
    finally:
        rig.stop()
        print("rig: %s packets reached the robots" % ", ".join(
            str(r.packets) for r in rig.robots))


if __name__ == "__main__":
    sys.exit(main())
