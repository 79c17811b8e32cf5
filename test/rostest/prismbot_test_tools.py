"""Helpers the rostest checkers share."""
import os
import threading
import time

import rospy


def port(offset):
    """A loopback port of this test run: PRISMBOT_TEST_PORT_BASE (tools/run_tests.sh
    picks a free block for each run, so two runs on one machine do not meet) plus
    offset (0..99); 15000 + offset when run by hand."""
    return int(os.environ.get("PRISMBOT_TEST_PORT_BASE", "15000")) + offset


def built_tool(name):
    """The path of a prismbot executable in the workspace (devel or install)."""
    for root in os.environ.get("CMAKE_PREFIX_PATH", "").split(":"):
        path = os.path.join(root, "lib", "prismbot", name)
        if os.path.exists(path):
            return path
    raise RuntimeError(name + " not built")


def diagnostic_values(status):
    """A DiagnosticStatus's key/value lines as a dict."""
    return {kv.key: kv.value for kv in status.values}


class TopicLog:
    """Every message on a topic with its (wall-clock) receive time, and waits
    on conditions over them."""

    def __init__(self, topic, kind):
        self.cond = threading.Condition()
        self.entries = []  # (receive time, msg)
        self.sub = rospy.Subscriber(topic, kind, self._on, queue_size=1000, tcp_nodelay=True)

    @property
    def msgs(self):
        return [m for _, m in self.entries]

    def _on(self, msg):
        with self.cond:
            self.entries.append((time.time(), msg))
            self.cond.notify_all()

    def wait(self, predicate, timeout, what, log=None):
        """Waits until predicate() holds; on timeout fails naming `what` (and
        the tail of `log`, a file)."""
        with self.cond:
            if not self.cond.wait_for(predicate, timeout):
                raise AssertionError("timed out waiting for %s\n%s" %
                                     (what, open(log).read()[-4000:] if log else ""))

    def wait_connected(self, timeout=30):
        """Waits for a publisher (polling the connection count, which has no event)."""
        deadline = time.monotonic() + timeout
        while self.sub.get_num_connections() == 0:
            if time.monotonic() > deadline:
                raise AssertionError("no publisher on " + self.sub.name)
            time.sleep(0.01)


class Diagnostics:
    """The latest /diagnostics status whose name starts with `name` (a nodelet's
    resolved name, with or without its leading /), with waits on its values."""

    def __init__(self, name):
        from diagnostic_msgs.msg import DiagnosticArray
        self.cond = threading.Condition()
        self.latest = None
        self.name = name
        self.sub = rospy.Subscriber("/diagnostics", DiagnosticArray, self._on)

    def _on(self, msg):
        for st in msg.status:
            # diagnostic_updater names a status "<node name without its leading />: <task>"
            if st.name.startswith(self.name.lstrip("/")):
                with self.cond:
                    self.latest = st
                    self.cond.notify_all()

    def wait_for(self, predicate, timeout, what):
        """The values once predicate(values) holds; on timeout fails naming `what`."""
        def ok():
            return self.latest is not None and predicate(self.values())
        with self.cond:
            if not self.cond.wait_for(ok, timeout):
                raise AssertionError("timed out waiting for %s; last: %s" %
                                     (what, self.values() if self.latest else None))
        return self.values()

    def values(self):
        return diagnostic_values(self.latest)
