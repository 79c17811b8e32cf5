"""A Crazyradio PA and the robots in its range, answered live: the dongle's
vendor requests set its channel, data rate and address; each bulk OUT is a
radio packet delivered to the robot at that address (if one listens there),
and the bulk IN that follows is the dongle's reply: a status byte (bit 0: the
robot acknowledged, bits 4-7: retransmits) and the robot's ack payload.

Written from the Crazyradio's protocol (Bitcraze's "Crazyradio dongle"
documentation: SET_RADIO_CHANNEL 0x01 ... ACK_ENABLE 0x10), not from the
driver. Every packet that reaches the air is kept in `wire` with the wall
time it arrived, so a test sees what the robots were sent, and when.
"""
import struct
import threading
import time

# Vendor requests (bRequest of a vendor OUT control transfer).
SET_RADIO_CHANNEL, SET_RADIO_ADDRESS, SET_DATA_RATE = 0x01, 0x02, 0x03
SET_RADIO_POWER, SET_RADIO_ARD, SET_RADIO_ARC = 0x04, 0x05, 0x06
ACK_ENABLE, SET_CONT_CARRIER = 0x10, 0x20
RATES = {0: "250K", 1: "1M", 2: "2M"}
DEFAULT_ADDRESS = "E7E7E7E7E7"


class Packet:
    """One radio packet as it left the dongle."""

    __slots__ = ("time", "channel", "rate", "address", "data", "acked", "sender")

    def __init__(self, time_s, channel, rate, address, data, acked, sender=None):
        self.time, self.channel, self.rate = time_s, channel, rate
        self.address, self.data, self.acked = address, data, acked
        self.sender = sender  # which client of the dongle sent it (prismbot.rig.usbfs)

    def __repr__(self):
        return "Packet(%.3f, %d/%s/%s, %s, acked=%s, sender=%s)" % (
            self.time, self.channel, self.rate, self.address, self.data.hex(), self.acked,
            self.sender)


def setpoint(data):
    """(left, right) PWM of the Prism firmware's motor packet: the legacy
    commander setpoint (port 3, channel 0: header 0x3C) struct.pack('<fffH',
    roll, pitch, yaw, thrust), thrust the left PWM and yaw the right; None if
    the packet is something else."""
    if len(data) != 15 or data[0] != 0x3C:
        return None
    _roll, _pitch, yaw, thrust = struct.unpack("<fffH", data[1:])
    return thrust, int(round(yaw))


class Crazyradio:
    """The dongle; `robots` maps an address (10 hex digits) to a robot with
    `receive(time_s, data) -> ack payload (bytes) or None (no ack)`. With
    `everyone` set, an address nobody listens on still acks (empty payload).
    The device answers umockdev's usbfs handler (prismbot.rig.usbfs)."""

    def __init__(self, robots=None, everyone=True):
        self.robots = dict(robots or {})
        self.everyone = everyone
        self.channel, self.rate, self.address = 2, "2M", DEFAULT_ADDRESS
        self.ack_enabled = True
        self.wire = []
        self.lock = threading.Condition()
        self._reply = b"\x00"

    # usbfs handler's side ----------------------------------------------------
    def control_out(self, request, value, _index, data):
        if request == SET_RADIO_CHANNEL:
            self.channel = value
        elif request == SET_RADIO_ADDRESS:
            self.address = bytes(data).hex().upper()
        elif request == SET_DATA_RATE:
            self.rate = RATES.get(value, str(value))
        elif request == ACK_ENABLE:
            self.ack_enabled = bool(value)

    def control_in(self, _request, _value, _index, length):
        return bytes(length)

    def bulk_out(self, _endpoint, data, sender=None):
        now = time.time()
        robot = self.robots.get(self.address)
        payload = robot.receive(now, bytes(data)) if robot is not None else (
            b"" if self.everyone else None)
        acked = payload is not None
        self._reply = (b"\x01" + payload) if acked else b"\x00"
        with self.lock:
            self.wire.append(Packet(now, self.channel, self.rate, self.address, bytes(data),
                                    acked, sender))
            self.lock.notify_all()

    def bulk_in(self, _endpoint, length):
        return self._reply[:length]

    # a test's side -------------------------------------------------------------
    def packets(self, address=None, since=0.0):
        with self.lock:
            return [p for p in self.wire
                    if p.time >= since and (address is None or p.address == address)]

    def wait_for(self, predicate, timeout):
        """Blocks until predicate(wire) holds (True) or timeout s pass (False)."""
        deadline = time.monotonic() + timeout
        with self.lock:
            while not predicate(self.wire):
                left = deadline - time.monotonic()
                if left <= 0:
                    return False
                self.lock.wait(min(left, 0.1))
            return True
