"""The rig's robot as its radio sees it: the firmware's side of the link.

A Crazyradio robot (prismbot.rig.crazyradio) at one address: every packet the
dongle delivers is decoded as the robot's firmware would, and what the motors
are told goes to the rig's plant (prismbot_rig_plant) over UDP on loopback.

  PrismFirmware  the Prism bot's firmware: the legacy commander setpoint
                 (header 0x3C) carries the M4 PWM as thrust and the M1 PWM as
                 yaw (a float); any packet feeds its watchdog (the plant stops
                 the motors 2 s after the last, --watchdog).
  StockFirmware  stock Crazyflie firmware: the motorPowerSet parameters,
                 written by name (CRTP port 2, channel 3, the misc channel's
                 SET_BY_NAME), m1..m4 PWMs applied while `enable` is 1; no
                 watchdog.

`wiring` is the robot as built: output (1-4) of each of the plant's motors,
in the plant's order. It is the rig's truth, given apart from the driver's
robot file, so a robot file with the motors swapped shows on the floor.
Every packet is acknowledged with an empty payload (the ack's own bytes are
the dongle's: crazyradio.py).
"""
import socket

from prismbot.rig.crazyradio import setpoint


class PlantLink:
    """The UDP messages to prismbot_rig_plant: "motors P..." and "alive"."""

    def __init__(self, port):
        self.port = port
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)

    def send(self, text):
        self.sock.sendto(text.encode(), ("127.0.0.1", self.port))


class PrismFirmware:
    def __init__(self, plant, wiring=(4, 1)):
        if sorted(wiring) != [1, 4]:
            raise ValueError("a Prism bot's two motors are on M1 and M4, not %r" % (wiring,))
        self.plant, self.wiring = plant, tuple(wiring)
        self.outputs = {1: 0, 2: 0, 3: 0, 4: 0}
        self.packets = 0

    def receive(self, _time_s, data):
        self.packets += 1
        pwm = setpoint(data)  # (M4, M1): thrust and yaw
        if pwm is not None:
            self.outputs[4] = pwm[0]
            self.outputs[1] = max(0, min(65535, pwm[1]))
            self.plant.send("motors " + " ".join(str(self.outputs[o]) for o in self.wiring))
        else:
            self.plant.send("alive")
        return b""


class StockFirmware:
    PORT_PARAM_MISC = (2 << 4) | 0x0C | 3  # CRTP header: port 2, channel 3

    def __init__(self, plant, wiring=(1, 2, 3, 4)):
        if len(set(wiring)) != len(wiring) or not set(wiring) <= {1, 2, 3, 4}:
            raise ValueError("stock wiring: distinct outputs of 1..4, not %r" % (wiring,))
        self.plant, self.wiring = plant, tuple(wiring)
        self.power = {1: 0, 2: 0, 3: 0, 4: 0}
        self.enabled = False
        self.packets = 0

    def receive(self, _time_s, data):
        self.packets += 1
        # SET_BY_NAME: 0x00, group\0, name\0, type byte, value (little-endian).
        if len(data) > 2 and data[0] == self.PORT_PARAM_MISC and data[1] == 0x00:
            parts = data[2:].split(b"\0", 2)
            if len(parts) == 3 and parts[0] == b"motorPowerSet" and parts[2]:
                name, value = parts[1].decode(errors="replace"), parts[2][1:]
                number = int.from_bytes(value, "little") if value else 0
                if name == "enable":
                    self.enabled = number != 0
                elif len(name) == 2 and name[0] == "m" and name[1] in "1234":
                    self.power[int(name[1])] = number
                pwm = [self.power[o] if self.enabled else 0 for o in self.wiring]
                self.plant.send("motors " + " ".join(str(p) for p in pwm))
        return b""
