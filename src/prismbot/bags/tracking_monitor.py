"""Summarises a run from the controller's `tracking` messages: RMS cross-track
and heading error, mean speed along the path, laps. The errors themselves are
the controller's (one definition, in the C++ tracking core); this only adds up."""
import argparse
import math
import sys


class TrackingSummary:
    """Running RMS of the tracking errors and progress along the path."""

    def __init__(self):
        self.count = 0
        self._cte_sq = 0.0
        self._heading_sq = 0.0
        self.first_stamp = None
        self.last_stamp = None
        self.first_progress = None
        self.progress = 0.0
        self.lap = 0

    def add(self, stamp, cross_track, heading, progress, lap):
        """stamp: s; cross_track: m; heading: rad; progress: m along the path."""
        if not all(math.isfinite(v) for v in (stamp, cross_track, heading, progress)):
            raise ValueError("non-finite tracking sample at t=%r" % (stamp,))
        if self.first_stamp is None:
            self.first_stamp = stamp
            self.first_progress = progress
        self.last_stamp = stamp
        self.count += 1
        self._cte_sq += cross_track * cross_track
        self._heading_sq += heading * heading
        self.progress = progress
        self.lap = lap

    def add_message(self, msg):
        self.add(msg.header.stamp.to_sec(), msg.cross_track_error, msg.heading_error,
                 msg.progress, msg.lap)

    @property
    def rms_cross_track(self):
        return math.sqrt(self._cte_sq / self.count) if self.count else float("nan")

    @property
    def rms_heading(self):
        return math.sqrt(self._heading_sq / self.count) if self.count else float("nan")

    @property
    def duration(self):
        return (self.last_stamp - self.first_stamp) if self.count > 1 else 0.0

    @property
    def mean_speed(self):
        d = self.duration
        return (self.progress - self.first_progress) / d if d > 0 else float("nan")

    def report(self):
        return ("%d poses over %.1f s: RMS cross-track %.2f mm, RMS heading %.3f rad, "
                "mean speed %.2f mm/s, %d laps"
                % (self.count, self.duration, self.rms_cross_track * 1e3, self.rms_heading,
                   self.mean_speed * 1e3, self.lap))


class PlannerReport:
    """The planner's figures from /diagnostics: the controller's solves and
    overruns (wall time), and the simulated robot's lockstep (sim time)."""

    def __init__(self):
        self.controller = {}
        self.lockstep = {}

    def add_status(self, status):
        values = {kv.key: kv.value for kv in status.values}
        if status.name.endswith(": controller") and "planner solves" in values:
            self.controller = values
        elif status.name.endswith(": sim bot lockstep"):
            self.lockstep = values

    def report(self):
        """One line, or None without a planner."""
        if not self.controller:
            return None
        c = self.controller
        text = ("%s solves, max %s ms; %s overruns (poses during a solve, wall time)"
                % (c.get("planner solves"), c.get("planner max solve ms"),
                   c.get("planner overruns")))
        if self.lockstep:
            s = self.lockstep
            text += ("; sim lockstep %s: %s overruns in sim time, %s answer timeouts"
                     % (s.get("lockstep"), s.get("planner overruns"), s.get("answer timeouts")))
        return text


def run_node(laps, timeout):
    """Listens on `tracking` until `laps` laps are done (0: until shutdown), then reports.

    Returns 0 when the laps were completed, 1 on timeout (wall-clock seconds)."""
    import threading
    import time

    import rospy
    from diagnostic_msgs.msg import DiagnosticArray
    from prismbot.msg import Tracking

    summary = TrackingSummary()
    planner = PlannerReport()
    done = threading.Event()
    lock = threading.Lock()

    def on_tracking(msg):
        with lock:
            summary.add_message(msg)
            if laps and msg.lap >= laps:
                done.set()

    def on_diagnostics(msg):
        with lock:
            for status in msg.status:
                planner.add_status(status)

    rospy.Subscriber("tracking", Tracking, on_tracking, queue_size=100)
    rospy.Subscriber("/diagnostics", DiagnosticArray, on_diagnostics, queue_size=20)
    rospy.loginfo("tracking monitor on %s, waiting for %s", rospy.resolve_name("tracking"),
                  "%d laps" % laps if laps else "shutdown")
    deadline = time.monotonic() + timeout if timeout else None
    while not rospy.is_shutdown() and not done.is_set():
        if deadline and time.monotonic() > deadline:
            break
        done.wait(0.2)
    with lock:
        text = summary.report()
        planned = planner.report()
    print("prismbot run: " + text, flush=True)
    if planned:
        print("prismbot planner: " + planned, flush=True)
    return 0 if (not laps or done.is_set()) else 1

def main(argv=None):
    import rospy  # here, so the summary above needs no ROS

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--laps", type=int, default=0, help="exit after this many laps (0: never)")
    parser.add_argument("--timeout", type=float, default=0.0,
                        help="give up after this many wall-clock seconds (0: never)")
    args = parser.parse_args(rospy.myargv(sys.argv if argv is None else argv)[1:])
    rospy.init_node("tracking_monitor")
    sys.exit(run_node(args.laps, args.timeout))


if __name__ == "__main__":
    sys.exit(main())
