"""A USB device answered live, under umockdev: the usbdevfs ioctls a libusb
client makes on a device node, served by a Python object instead of a
recorded script.

umockdev's ioctl handler API (Debian's gir1.2-umockdev-1.0) forwards every
ioctl of a preloaded process (libumockdev-preload) on the node to a handler
in this process. The driver's own libusb path runs unchanged: it submits URBs
and reaps them; here each URB completes at once, answered by `device`:

  device.control_out(request, value, index, data)  -> None      (vendor OUT)
  device.control_in(request, value, index, length) -> bytes     (vendor IN)
  device.bulk_out(endpoint, data, sender)          -> None
  device.bulk_in(endpoint, length)                 -> bytes

`sender` numbers the client (1, 2, ... in the order they first submitted):
a packet a driver submitted just before it was killed is answered after
the kill, and only its sender tells it from the next driver's.

The layouts below are linux/usbdevice_fs.h's on a 64-bit host.
"""
import errno
import struct
import threading

import gi

gi.require_version("UMockdev", "1.0")
from gi.repository import Gio, GLib, UMockdev  # noqa: E402


def _ioc(direction, number, size):
    """The kernel's _IOC for type 'U' (usbdevfs): direction 1 write, 2 read."""
    return (direction << 30) | (size << 16) | (ord("U") << 8) | number


URB_SIZE = 56  # struct usbdevfs_urb without iso frames
SUBMITURB = _ioc(2, 10, URB_SIZE)
DISCARDURB = _ioc(0, 11, 0)
REAPURB = _ioc(1, 12, 8)
REAPURBNDELAY = _ioc(1, 13, 8)
CLAIMINTERFACE = _ioc(2, 15, 4)
RELEASEINTERFACE = _ioc(2, 16, 4)
SETINTERFACE = _ioc(2, 4, 8)
SETCONFIGURATION = _ioc(2, 5, 4)
CLEAR_HALT = _ioc(2, 21, 4)
RESET = _ioc(0, 20, 0)
GETDRIVER = _ioc(1, 8, 4 + 256)
GET_CAPABILITIES = _ioc(2, 26, 4)

URB_CONTROL, URB_BULK = 2, 3
# struct usbdevfs_urb: type, endpoint, status, flags, buffer, buffer_length, actual_length
URB_HEAD = struct.Struct("<BBxxiIxxxxQii")
STATUS_AT, ACTUAL_AT, BUFFER_AT = 4, 28, 16
SETUP = struct.Struct("<BBHHH")  # bmRequestType, bRequest, wValue, wIndex, wLength


class UsbfsHandler(UMockdev.IoctlBase):
    """The usbdevfs side of one device node; `device` answers the transfers.
    A client that vanishes (a driver killed outright) takes its URBs with it,
    as the kernel reaps a dead process's URBs."""

    def __init__(self, device):
        super().__init__()
        self.device = device
        self.lock = threading.Lock()
        self.done = {}  # client -> URBs completed, not yet reaped: [(urb, buffer)]
        self.senders = {}  # client -> its number, for the device (see bulk_out)
        self.errors = []  # what the handler could not answer, for the owner to report
        self.vanished = 0  # ioctls whose client died before they were answered
        self.gone = False  # unplugged: every ioctl fails as on a device removed from the bus
        self.connect("handle-ioctl", self._on_ioctl)
        self.connect("client-vanished", self._on_vanished)

    def _on_vanished(self, _handler, client):
        with self.lock:
            self.done.pop(client, None)

    def _on_ioctl(self, _handler, client):
        request = client.get_request()
        try:
            if self.gone:
                client.complete(-1, errno.ENODEV)  # libusb: LIBUSB_ERROR_NO_DEVICE
            elif request == SUBMITURB:
                self._submit(client)
            elif request in (REAPURBNDELAY, REAPURB):
                self._reap(client)
            elif request == DISCARDURB:
                client.complete(-1, errno.EINVAL)  # every URB completes at submit
            elif request == GETDRIVER:
                client.complete(-1, errno.ENODATA)  # no kernel driver bound
            elif request == GET_CAPABILITIES:
                caps = client.get_arg().resolve(0, 4)
                caps.update(0, struct.pack("<I", 0))
                client.complete(0, 0)
            elif request in (CLAIMINTERFACE, RELEASEINTERFACE, SETINTERFACE, SETCONFIGURATION,
                             CLEAR_HALT, RESET):
                client.complete(0, 0)
            else:
                client.complete(-1, errno.ENOTTY)
        except GLib.Error as e:
            if e.matches(Gio.io_error_quark(), Gio.IOErrorEnum.BROKEN_PIPE) or e.matches(
                    Gio.io_error_quark(), Gio.IOErrorEnum.CONNECTION_CLOSED):
                self.vanished += 1  # the client died inside its ioctl (kill -9)
            else:
                self._fail(client, request, e)
        except Exception as e:
            self._fail(client, request, e)
        return True

    def _fail(self, client, request, e):
        """Reported to the owner; answered, since a handler that does not answer
        hangs its client."""
        self.errors.append("ioctl 0x%08X: %s" % (request, e))
        if client.get_connected():
            client.complete(-1, errno.EIO)

    def _submit(self, client):
        urb = client.get_arg().resolve(0, URB_SIZE)
        kind, endpoint, _status, _flags, _buf, length, _actual = URB_HEAD.unpack_from(
            bytes(urb.retrieve()))
        buffer = urb.resolve(BUFFER_AT, length) if length > 0 else None
        data = bytes(buffer.retrieve()) if buffer is not None else b""
        if kind == URB_CONTROL:
            req_type, request, value, index, w_length = SETUP.unpack_from(data)
            if req_type & 0x80:
                reply = bytes(self.device.control_in(request, value, index, w_length))[:w_length]
                buffer.update(SETUP.size, reply)
                actual = len(reply)
            else:
                self.device.control_out(request, value, index, data[SETUP.size:])
                actual = w_length
        elif kind == URB_BULK:
            if endpoint & 0x80:
                reply = bytes(self.device.bulk_in(endpoint, length))[:length]
                buffer.update(0, reply)
                actual = len(reply)
            else:
                with self.lock:
                    sender = self.senders.setdefault(client, len(self.senders) + 1)
                self.device.bulk_out(endpoint, data, sender)
                actual = length
        else:
            client.complete(-1, errno.EINVAL)
            return
        urb.update(STATUS_AT, struct.pack("<i", 0))
        urb.update(ACTUAL_AT, struct.pack("<i", actual))
        with self.lock:
            self.done.setdefault(client, []).append(urb)
        client.complete(0, 0)

    def _reap(self, client):
        with self.lock:
            queue = self.done.get(client)
            urb = queue.pop(0) if queue else None
        if urb is None:
            client.complete(-1, errno.EAGAIN)
            return
        client.get_arg().resolve(0, 8).set_ptr(0, urb)
        client.complete(0, 0)


class Testbed:
    """A umockdev testbed holding one device: its sysfs description (a
    .umockdev file) and its node answered by `device`. `env()` is what a
    child process needs to see it (LD_PRELOAD and UMOCKDEV_DIR)."""

    def __init__(self, description, node, device):
        self.bed = UMockdev.Testbed.new()
        self.bed.add_from_file(description)
        self.handler = UsbfsHandler(device)
        self.bed.attach_ioctl(node, self.handler)
        self.root = self.bed.get_root_dir()

    def env(self, base):
        env = dict(base)
        preload = env.get("LD_PRELOAD", "")
        env["LD_PRELOAD"] = (preload + ":" if preload else "") + "libumockdev-preload.so.0"
        env["UMOCKDEV_DIR"] = self.root
        return env
