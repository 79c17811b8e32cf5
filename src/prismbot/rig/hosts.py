"""Hosts on one machine: Linux network namespaces, each with its own address
on a private switch (a bridge in a namespace of its own), so a fleet's
machines can be rehearsed (and killed) without the lab: what one host runs
is the processes of its namespace (`ip netns pids`), and nothing outside the
namespaces can reach them or be reached. Needs root (CAP_SYS_ADMIN and
CAP_NET_ADMIN) and iproute2.

Names carry this process' id, so two runs on one machine do not meet; every
namespace (and with it its links) is deleted on close().
"""
import os
import signal
import subprocess


def _ip(*args, ns=None):
    cmd = ["ip"] + (["-n", ns] if ns else []) + list(args)
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError("%s: %s" % (" ".join(cmd), r.stderr.strip()))
    return r.stdout


def available():
    """None if namespaces can be made here, else why not."""
    if os.geteuid() != 0:
        return "network namespaces need root"
    name = "pbprobe%d" % os.getpid()
    try:
        _ip("netns", "add", name)
    except (RuntimeError, OSError) as e:
        return str(e)
    _ip("netns", "delete", name)
    return None


class Hosts:
    """hosts[name] is that host's address; exec(name, cmd) its command line."""

    def __init__(self, names, subnet="10.201.%d" % (os.getpid() % 250)):
        tag = "pb%d" % os.getpid()
        self.switch = tag + "sw"
        self.ns = {n: "%s%s" % (tag, n) for n in names}
        self.address = {n: "%s.%d" % (subnet, i + 1) for i, n in enumerate(names)}
        self.made = []
        try:
            self._add(self.switch)
            _ip("link", "add", "br0", "type", "bridge", ns=self.switch)
            _ip("link", "set", "br0", "up", ns=self.switch)
            for i, n in enumerate(names):
                ns = self.ns[n]
                self._add(ns)
                _ip("link", "set", "lo", "up", ns=ns)
                # A veth pair: eth0 in the host, its peer on the switch's bridge.
                _ip("link", "add", "eth0", "type", "veth", "peer", "name", "port%d" % i,
                    "netns", self.switch, ns=ns)
                _ip("link", "set", "port%d" % i, "master", "br0", ns=self.switch)
                _ip("link", "set", "port%d" % i, "up", ns=self.switch)
                _ip("addr", "add", self.address[n] + "/24", "dev", "eth0", ns=ns)
                _ip("link", "set", "eth0", "up", ns=ns)
                # Multicast (NatNet's frames) leaves by the host's own link.
                _ip("route", "add", "224.0.0.0/4", "dev", "eth0", ns=ns)
        except Exception:
            self.close()
            raise

    def _add(self, ns):
        _ip("netns", "add", ns)
        self.made.append(ns)

    def exec(self, name, cmd):
        """cmd run on host `name` (its namespace)."""
        return ["ip", "netns", "exec", self.ns[name]] + list(cmd)

    def pids(self, name):
        """Every process on host `name`."""
        return [int(p) for p in _ip("netns", "pids", self.ns[name]).split()]

    def kill(self, name, sig=signal.SIGKILL):
        """The host dies: every process in its namespace gets `sig`."""
        pids = self.pids(name)
        for p in pids:
            try:
                os.kill(p, sig)
            except ProcessLookupError:
                pass
        return pids

    def close(self):
        for ns in reversed(self.made):
            for p in (self.pids_of(ns) if ns != self.switch else []):
                try:
                    os.kill(p, signal.SIGKILL)
                except ProcessLookupError:
                    pass
            subprocess.run(["ip", "netns", "delete", ns], capture_output=True)
        self.made = []

    @staticmethod
    def pids_of(ns):
        r = subprocess.run(["ip", "netns", "pids", ns], capture_output=True, text=True)
        return [int(p) for p in r.stdout.split()]
