"""Writes the reference vectors of CRTP's logging port from cflib's own code
(test/data/crtp_log_vectors.json), the bytes the driver's logging client is
tested against (test/gtest/test_crtp_log.cpp). cflib is never a dependency of
the package: run this in a scratch virtual environment,

    python3 -m venv /tmp/cflib-venv && /tmp/cflib-venv/bin/pip install cflib
    /tmp/cflib-venv/bin/python tools/crtp_log_vectors.py --out test/data/crtp_log_vectors.json

Requests (reset, TOC info and items, block create/append, start, stop,
delete) are what cflib's Log, LogConfig and TocFetcher hand to the radio (the
packet's header byte, then its data, as cflib's radio driver writes them).
Answers are built here the way the Crazyflie firmware's log.c builds them
(src/modules/src/log.c: TOC info and items, data packets with the 24-bit
millisecond timestamp) and decoded by cflib: the expected group, name and
type of each TOC item, the timestamp and values of each data packet."""
import argparse
import importlib.metadata
import json
import struct

from cflib.crazyflie import log as cflog
from cflib.crazyflie import toc as cftoc
from cflib.crtp.crtpstack import CRTPPacket

# The subset of a Crazyflie 2.0 TOC the driver reads (type ids: log.py's
# LogTocElement.types; 7 float, 2 uint16, 4 int8), with made-up ids.
TOC = [(0, "acc", "x", 7), (1, "acc", "y", 7), (2, "acc", "z", 7), (3, "gyro", "x", 7),
       (4, "gyro", "y", 7), (5, "gyro", "z", 7), (6, "pm", "vbat", 7), (7, "pm", "state", 4),
       (8, "pm", "vbatMV", 2), (300, "motor", "m1", 3)]


def wire(pk):
    """The bytes cflib's radio driver puts on the air for a packet, as hex."""
    return hexed([pk.header] + [x if isinstance(x, int) else ord(x) for x in pk.data])


def hexed(values):
    return bytes(values).hex()


class FakeCrazyflie:
    """What cflib's logging classes need of a Crazyflie: sent packets are kept."""

    class Platform:
        def get_protocol_version(self):
            return 4  # V2 TOC and blocks (16-bit ids)

    def __init__(self):
        self.sent = []
        self.link = object()
        self.platform = self.Platform()
        self.log = None

    def send_packet(self, pk, expected_reply=(), resend=False, timeout=0.2):
        self.sent.append(wire(pk))

    def add_port_callback(self, port, cb):
        pass

    def remove_port_callback(self, port, cb):
        pass


def toc_item_answer(ident, group, name, ctype):
    """log.c's CMD_GET_ITEM_V2 answer: header, cmd, id (LE), type, group\\0 name\\0."""
    data = bytes([2]) + struct.pack("<HB", ident, ctype) + group.encode() + b"\0" + \
        name.encode() + b"\0"
    return [0x50 | 0], list(data)


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", required=True)
    args = p.parse_args()
    out = {"generator": "tools/crtp_log_vectors.py",
           "cflib": importlib.metadata.version("cflib"), "requests": {}, "toc_items": [],
           "toc_info": None, "blocks": [], "data": []}

    cf = FakeCrazyflie()
    log = cflog.Log(cf)
    cf.log = log
    log._useV2 = True
    log._send_reset_packet()
    out["requests"]["reset"] = cf.sent.pop()
    fetcher = cftoc.TocFetcher(cf, cflog.LogTocElement, 5, cftoc.Toc(), lambda: None, None)
    fetcher.start()
    out["requests"]["toc_info"] = cf.sent.pop()
    for index in (0, 5, 300):
        fetcher._request_toc_element(index)
        out["requests"]["toc_item_%d" % index] = cf.sent.pop()

    # TOC info as log.c answers it: cmd, count (LE16), CRC (LE32), max blocks, max ops.
    crc = 0x8C5D2A1F
    info = [0x50, 3] + list(struct.pack("<HIBB", len(TOC), crc, 16, 128))
    pk = CRTPPacket(info[0], info[1:])
    count, got_crc = struct.unpack("<HI", bytes(pk.data[1:7]))
    out["toc_info"] = {"packet": hexed(info), "count": count, "crc": got_crc}

    toc = cftoc.Toc()
    for ident, group, name, ctype in TOC:
        header, data = toc_item_answer(ident, group, name, ctype)
        payload = bytes(data[1:])
        got_id = struct.unpack("<H", payload[:2])[0]
        el = cflog.LogTocElement(got_id, payload[2:])
        toc.add_element(el)
        out["toc_items"].append({"packet": hexed(header + data), "id": el.ident, "group": el.group,
                                 "name": el.name, "type": el.ctype})
    log.toc = toc

    def block(name, period_ms, variables):
        conf = cflog.LogConfig(name, period_ms)
        for v in variables:
            conf.add_variable(v)
        log.add_config(conf)
        conf.create()
        created = [cf.sent.pop(0) for _ in range(len(cf.sent))]
        conf._added = True
        conf.start()
        start = cf.sent.pop()
        conf.stop()
        stop = cf.sent.pop()
        conf.delete()
        delete = cf.sent.pop()
        return conf, {"name": name, "id": conf.id, "period_ms": period_ms,
                      "variables": variables, "create": created, "start": start,
                      "stop": stop, "delete": delete}

    imu, imu_doc = block("imu", 10, ["gyro.z", "acc.x", "acc.y", "acc.z"])
    bat, bat_doc = block("battery", 100, ["pm.vbat", "pm.state"])
    # Ten uint16 variables: more than one create packet holds (9 of 3 bytes),
    # so cflib appends (and leaves a type byte at the first packet's end).
    many, many_doc = block("many", 20, ["pm.vbatMV"] * 10)
    out["blocks"] = [imu_doc, bat_doc, many_doc]

    # Data packets as log.c sends them: header (port 5, channel 2), block id,
    # the tick count in ms (24 bits, LE), the values packed by type.
    fmt = {"float": "<f", "int8_t": "<b", "uint16_t": "<H"}
    samples = [(imu, [0.25, -0.5, 9.81, 0.015625], 123456),
               (imu, [-3.75, 1.5, -0.125, 1000.5], 0xFFFFFE),
               (bat, [3.9140625, 1], 77)]
    for conf, values, ts in samples:
        body = b"".join(struct.pack(fmt[cflog.LogTocElement.get_cstring_from_id(v.fetch_as)], x)
                        for v, x in zip(conf.variables, values))
        raw = [0x52, conf.id] + list(struct.pack("<I", ts)[:3]) + list(body)
        got = {}

        def cb(timestamp, data, logconf, got=got):
            got.update(timestamp=timestamp, values=data)
        conf.data_received_cb.add_callback(cb)
        pk = CRTPPacket(raw[0], raw[1:])
        log._new_packet_cb(pk)
        conf.data_received_cb.remove_callback(cb)
        out["data"].append({"packet": hexed(raw), "block": conf.id, "timestamp": got["timestamp"],
                            "values": [got["values"][v.name] for v in conf.variables]})
    with open(args.out, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
