"""The simulated rig: the robot and the room as the hardware path sees them,
for rehearsing a session before the robot is charged. Runs COMMAND (a
hardware launch, e.g. `roslaunch prismbot experiment.launch sim:=false ...`)
with:
  - a Crazyradio PA on the USB bus, answered live (umockdev's ioctl handler:
    the driver's own libusb path), with one robot at its address whose
    firmware (prismbot.rig.robot) decodes every packet;
  - that robot's body, a simulated Prism bot (prismbot_rig_plant) whose
    motors are what the firmware applies, in real time;
  - a Motive that streams the body's pose as NatNet frames
    (natnet_test_server --poses-port: version and up axis as asked).
The body's true pose and motors go to --log (t x y yaw pwm...), so what the
robot did is known apart from anything the driver or the controller says.
"""
import argparse
import os
import signal
import socket
import subprocess
import sys
import tempfile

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


class Rig:
    """The rig's three parts, started on construction; env() for COMMAND; stop()."""

    def __init__(self, plant, body="prismbot", address="E7E7E7E7E7", kind="prism",
                 wiring=None, start=(0.0, 0.0, 0.0), seed=1, version="3.0", up="y",
                 command_port=1510, data_port=1511, log=None, quiet=True):
        self.log = log or tempfile.NamedTemporaryFile(prefix="rig_", suffix=".txt",
                                                      delete=False).name
        motors_port, poses_port = free_port(), free_port()
        self.poses_port = poses_port
        out = subprocess.DEVNULL if quiet else None
        self.procs = []
        try:
            self.procs.append(subprocess.Popen(
                [built.program("natnet_test_server", "rig"), "--bodies", body, "--poses-port",
                 str(poses_port), "--up", up, "--version", version, "--bind", "127.0.0.1",
                 "--command-port", str(command_port), "--data-port", str(data_port)],
                stdout=out, stderr=out))
            self.procs.append(subprocess.Popen(
                [built.program("prismbot_rig_plant", "rig"), "--plant", plant, "--seed",
                 str(seed), "--start", ",".join("%g" % v for v in start), "--motors-port",
                 str(motors_port), "--poses-port", str(poses_port), "--watchdog",
                 "2" if kind == "prism" else "0", "--log", self.log], stdout=out, stderr=out))
            link = firmware.PlantLink(motors_port)
            if kind == "prism":
                self.robot = firmware.PrismFirmware(link, wiring or (4, 1))
            elif kind == "stock":
                self.robot = firmware.StockFirmware(link, wiring or (1, 2, 3, 4))
            else:
                raise ValueError("firmware: prism or stock, not %r" % kind)
            self.radio = Crazyradio({address.upper(): self.robot}, everyone=False)
            self.bed = Testbed(description(), DEVICE, self.radio)
        except Exception:
            self.stop()
            raise

    def env(self, base=None):
        return self.bed.env(os.environ if base is None else base)

    def unplug(self):
        """The dongle pulled out: every USB call of the driver fails from now on."""
        self.bed.handler.gone = True

    def occlude(self, occluded=True):
        """Motive loses (or finds again) the body's markers: its frames go on,
        with the body untracked."""
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            s.sendto(b"occlude %d" % int(bool(occluded)), ("127.0.0.1", self.poses_port))

    def poses(self):
        """The body's true poses so far: [(wall time s, x, y, yaw, pwm...)]."""
        with open(self.log) as f:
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
    ap.add_argument("--version", default="3.0", help="NatNet version streamed [3.0]")
    ap.add_argument("--up", default="y", choices=("y", "z"), help="Motive's up axis [y]")
    ap.add_argument("--command-port", type=int, default=1510)
    ap.add_argument("--data-port", type=int, default=1511)
    ap.add_argument("--log", help="the body's true pose and motors [a temporary file]")
    ap.add_argument("command", nargs=argparse.REMAINDER, help="-- COMMAND ARGS...")
    args = ap.parse_args(argv)
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        ap.error("no COMMAND: rig [options] -- roslaunch prismbot experiment.launch sim:=false")
    wiring = tuple(int(w) for w in args.wiring.split(",")) if args.wiring else None
    rig = Rig(args.plant, args.body, args.address, args.firmware, wiring,
              tuple(float(v) for v in args.start.split(",")), version=args.version, up=args.up,
              command_port=args.command_port, data_port=args.data_port, log=args.log,
              quiet=False)
    print("rig: %s at %s on the emulated Crazyradio, Motive NatNet %s %s-up on 127.0.0.1:%d; "
          "the body's poses in %s" % (args.firmware, args.address, args.version, args.up,
                                      args.command_port, rig.log), flush=True)
    proc = subprocess.Popen(command, env=rig.env())
    try:
        return proc.wait()
    except KeyboardInterrupt:
        proc.send_signal(signal.SIGINT)
        return proc.wait()
    finally:
        rig.stop()
        print("rig: %d packets reached the robot" % rig.robot.packets)


if __name__ == "__main__":
    sys.exit(main())
