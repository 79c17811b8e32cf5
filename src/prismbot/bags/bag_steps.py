"""Turning recorded runs into control steps: read bags offline (no ROS master),
align the asynchronous command and pose streams on the ROS clock, and measure
each step's (dx, dy, dyaw) in the robot frame at the step's start.

Times are the messages' header stamps: a command's is when it was sent, a
pose's is when motion capture exposed it. A step starts at its command's stamp
and lasts `dt`; the pose is interpolated at both ends (yaw by the shortest
angle). Steps are dropped, and counted by reason, when a pose is missing at an
end or the stream has a gap inside the step (occlusion), when the command
changes inside the step, when the clock jumps, or when the collector marked the
step as not for fitting (steering back from the edge)."""
import collections
import math

import numpy as np

from prismbot.bags.motor_command import pwm_of


class BagError(Exception):
    """A bag that cannot be used, with the reason in words."""


def wrap_angle(a):
    """Wraps angles (rad) to [-pi, pi)."""
    return (np.asarray(a) + math.pi) % (2.0 * math.pi) - math.pi


def quaternion_to_yaw(x, y, z, w):
    """Yaw (rad, counter-clockwise about z) of a quaternion; arrays or scalars."""
    return np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


Stream = collections.namedtuple("Stream", "t values")


class RecordedRun:
    """The streams of one or more bags, as arrays."""

    def __init__(self, commands, poses, excitation, sources, battery=None, pose_lag=None):
        self.commands = commands      # t, PWM per motor
        self.poses = poses            # t, (x, y, yaw)
        # s per pose: when the bag received it less when it was exposed (its
        # stamp): what a controller waits for it; NaN where the stamp is unset.
        self.pose_lag = pose_lag
        self.excitation = excitation  # t, (PWM per motor..., duration, usable, probe) or None
        self.sources = sources        # dicts: bag, topics, time_shift_s, command_span_s
        self.battery = battery        # t, (voltage V,) from sensor_msgs/BatteryState, or None

    def command_seconds(self):
        """Robot time under command: each bag's first to last command, summed (the time
        between bags, or a bag's move in time, is no robot's time)."""
        return sum(s["command_span_s"] for s in self.sources)


def resolve_topic(available, wanted, bag):
    """Exact name, or the one topic that ends with /wanted."""
    if wanted in available:
        return wanted
    matches = sorted(t for t in available if t.endswith("/" + wanted.lstrip("/")))
    if len(matches) == 1:
        return matches[0]
    if len(matches) > 1:
        raise BagError("%s: topic '%s' is ambiguous: %s; name one" % (bag, wanted, ", ".join(matches)))
    return None


def open_bag(path):
    """A bag opened for reading; BagError says why one cannot be."""
    import rosbag

    try:
        return rosbag.Bag(path, "r")
    except rosbag.ROSBagUnindexedException:
        raise BagError("%s: the bag is not indexed (recording was cut off?); "
                       "run 'rosbag reindex %s' first" % (path, path))
    except (rosbag.ROSBagException, OSError, ValueError) as e:
        raise BagError("%s: cannot read the bag (truncated or not a bag?): %s" % (path, e))


def read_bags(paths, command_topic="cmd", pose_topic="pose", excitation_topic="excitation",
              battery_topic="battery"):
    """Reads commands, poses and (if recorded) excitation steps and the
    robot's battery voltage (sensor_msgs/BatteryState) from bags.

    Bags whose clocks overlap (simulated collections all start at time 0) would
    interleave their poses into nonsense steps: each such bag is moved, whole,
    to start BAG_GAP s after the bags before it end, and its source says by how
    much (time_shift_s). Bags that do not overlap keep their stamps."""
    import rosbag

    cmd_t, cmd_v, pose_t, pose_v, ex_t, ex_v, sources = [], [], [], [], [], [], []
    bat_t, bat_v, pose_lag = [], [], []
    spans = []  # (first, last) stamp of each bag read so far, as placed
    for path in paths:
        first = (len(cmd_t), len(pose_t), len(ex_t), len(bat_t))
        with open_bag(path) as bag:
            info = bag.get_type_and_topic_info().topics
            available = sorted(info)
            cmd = resolve_topic(available, command_topic, path)
            pose = resolve_topic(available, pose_topic, path)
            if cmd is None or pose is None:
                missing = [t for t, r in ((command_topic, cmd), (pose_topic, pose)) if r is None]
                raise BagError("%s: no topic %s; the bag has: %s" % (
                    path, " or ".join("'%s'" % m for m in missing),
                    ", ".join("%s (%s)" % (t, info[t].msg_type) for t in available) or "no topics"))
            ex = resolve_topic(available, excitation_topic, path) if excitation_topic else None
            bat = resolve_topic(available, battery_topic, path) if battery_topic else None
            if bat and info[bat].msg_type != "sensor_msgs/BatteryState":
                bat = None  # another topic of that name: not the robot's voltage
            topics = [cmd, pose] + ([ex] if ex else []) + ([bat] if bat else [])
            try:
                for topic, msg, t in bag.read_messages(topics=topics):
                    stamp = msg.header.stamp.to_sec() or t.to_sec()
                    if topic == cmd:
                        cmd_t.append(stamp)
                        cmd_v.append(pwm_of(msg))
                    elif topic == pose:
                        q = msg.pose.orientation
                        pose_t.append(stamp)
                        exposed = msg.header.stamp.to_sec()
                        pose_lag.append(t.to_sec() - exposed if exposed else float("nan"))
                        pose_v.append((msg.pose.position.x, msg.pose.position.y,
                                       float(quaternion_to_yaw(q.x, q.y, q.z, q.w))))
                    elif topic == bat:
                        bat_t.append(stamp)
                        bat_v.append((float(msg.voltage),))
                    else:
                        ex_t.append(stamp)
                        # probe: a field since the delay probes; older bags have none.
                        ex_v.append(pwm_of(msg) + (msg.duration, msg.usable,
                                                   getattr(msg, "probe", False)))
            except rosbag.ROSBagException as e:
                raise BagError("%s: the bag is damaged: %s" % (path, e))
            mine = cmd_t[first[0]:] + pose_t[first[1]:] + ex_t[first[2]:]
            shift = _shift_after(spans, mine)
            for stamps, k in ((cmd_t, first[0]), (pose_t, first[1]), (ex_t, first[2]),
                              (bat_t, first[3])):
                stamps[k:] = [v + shift for v in stamps[k:]]
            if mine:
                spans.append((min(mine) + shift, max(mine) + shift))
            commands = cmd_t[first[0]:]
            sources.append({"bag": path, "command_topic": cmd, "pose_topic": pose,
                            "excitation_topic": ex, "time_shift_s": shift,
                            "command_span_s": max(commands) - min(commands) if commands else 0.0})
    if not cmd_t or not pose_t:
        raise BagError("%s: no %s messages" % (", ".join(paths), "command" if not cmd_t else "pose"))
    counts = sorted({len(v) for v in cmd_v} | {len(v) - 3 for v in ex_v})
    if len(counts) != 1:
        raise BagError("%s: commands for robots of %s motors mixed; read one robot's bags"
                       % (", ".join(paths), " and ".join(str(c) for c in counts)))
    excitation = Stream(np.array(ex_t), np.array(ex_v, dtype=float)) if ex_t else None
    battery = Stream(np.array(bat_t), np.array(bat_v, dtype=float)) if bat_t else None
    return RecordedRun(Stream(np.array(cmd_t), np.array(cmd_v, dtype=float)),
                       Stream(np.array(pose_t), np.array(pose_v, dtype=float)), excitation, sources,
                       battery, np.array(pose_lag, dtype=float))


BAG_GAP = 10.0  # s between a bag moved in time and the bags before it: no step spans it


def _shift_after(spans, stamps):
    """How far to move a bag's stamps: 0 when its span overlaps none of the spans of the
    bags before it (whichever came first in time); else so that it starts BAG_GAP after
    the last of them ends."""
    if not stamps:
        return 0.0
    lo, hi = min(stamps), max(stamps)
    if all(hi < a or lo > b for a, b in spans):
        return 0.0
    return max(b for _, b in spans) + BAG_GAP - lo


class Steps(collections.namedtuple("Steps", "t0 pwm delta world_delta yaw0")):
    """The measured steps: start time (s), PWM per motor (n x motors), the step
    in the robot frame at its start and in the world (n x 3: m, m, rad), and the
    start yaw. left and right: the first and second motor's PWM (the thesis robot's)."""

    @property
    def motors(self):
        return self.pwm.shape[1]

    @property
    def left(self):
        return self.pwm[:, 0]

    @property
    def right(self):
        return self.pwm[:, 1]


class StepExtractor:
    """Finds the control steps of a run and measures them.

    dt: s per step; max_gap: s of pose stream that may be missing inside a step
    or around its ends; jump: a pose stamp going back, or forward by more than
    this many s, is a clock jump."""

    REASONS = ("not for fitting", "command change inside the step", "missing pose at an end",
               "occluded inside the step", "time jump")

    def __init__(self, dt, max_gap=0.05, jump=1.0, tolerance=0.05):
        if not dt > 0:
            raise ValueError("dt must be positive, got %r" % (dt,))
        self.dt = dt
        self.max_gap = max_gap
        self.jump = jump
        self.tolerance = tolerance * dt  # slack on step boundaries for timer jitter
        self.dropped = collections.Counter()

    def _segments(self, run):
        """The pose stream split at clock jumps, in recording order."""
        pt, pv = run.poses.t, run.poses.values
        d = np.diff(pt)
        cuts = np.concatenate(([0], np.nonzero((d < 0) | (d > self.jump))[0] + 1, [len(pt)]))
        return [(pt[a:b], pv[a:b]) for a, b in zip(cuts[:-1], cuts[1:]) if b - a > 1]

    def candidate_steps(self, run, segments=None, probes=False):
        """(start, PWM tuple, usable) of each step the commands define; with
        probes, a delay probe's step (ExcitationStep.probe) counts as usable."""
        segments = segments if segments is not None else self._segments(run)
        if run.excitation is not None:
            ex = run.excitation
            return [(t, tuple(v[:-3]), bool(v[-2]) or (probes and bool(v[-1])))
                    for t, v in zip(ex.t, ex.values)]
        # No collector: every run of a constant command is cut into steps of dt.
        order = np.argsort(run.commands.t, kind="stable")
        t, v = run.commands.t[order], run.commands.values[order]
        steps = []

        def segment_of(time):  # the pose segment holding this time, or -1 (between segments)
            return next((k for k, (st, _) in enumerate(segments) if st[0] <= time <= st[-1]), -1)

        i = 0
        while i < len(t):
            j = i
            # A run of one command ends where the pose stream does: two bags far
            # apart that hold the same command are two runs, not one across the gap.
            here = segment_of(t[i])
            while j + 1 < len(t) and (v[j + 1] == v[i]).all() and segment_of(t[j + 1]) == here:
                j += 1
            # The last command holds until the recording ends; none holds across a clock jump.
            end = t[j + 1] if j + 1 < len(t) else max(t[j], run.poses.t.max())
            if here >= 0 and len(segments) > 1 and segments[here][0][-1] + self.max_gap < end:
                # The poses stop before the command does. Poses of a later
                # segment still under it (a clock jump inside a bag) are lost,
                # and counted; a gap between bags loses nothing.
                held_to = t[j + 1] if j + 1 < len(t) else np.inf
                lost = sum(max(0.0, min(st[-1], held_to) - st[0]) for st, _ in segments[here + 1:])
                if lost >= self.dt:
                    self.dropped["time jump"] += 1
                end = segments[here][0][-1]
            k = 0
            while t[i] + (k + 1) * self.dt <= end + self.tolerance:
                steps.append((t[i] + k * self.dt, tuple(v[i]), True))
                k += 1
            if k == 0 and j + 1 < len(t):
                self.dropped["command change inside the step"] += 1
            i = j + 1
        return steps

    def extract(self, run):
        # Clock jumps: split the poses there and never interpolate across.
        segments = self._segments(run)
        ct = np.sort(run.commands.t)
        cv = run.commands.values[np.argsort(run.commands.t, kind="stable")]
        out = {k: [] for k in Steps._fields}
        motors = run.commands.values.shape[1]
        for t0, pwm, usable in self.candidate_steps(run, segments):
            t1 = t0 + self.dt
            if not usable:
                self.dropped["not for fitting"] += 1
                continue
            # Another command inside (t0, t1) that differs from this step's.
            inside = (ct > t0 + self.tolerance) & (ct < t1 - self.tolerance)
            if inside.any() and (cv[inside] != pwm).any():
                self.dropped["command change inside the step"] += 1
                continue
            seg = next(((st, sv) for st, sv in segments if st[0] <= t0 and t1 <= st[-1]), None)
            if seg is None:
                inside_any = any(st[0] <= t0 <= st[-1] or st[0] <= t1 <= st[-1] for st, _ in segments)
                self.dropped["time jump" if inside_any and len(segments) > 1
                             else "missing pose at an end"] += 1
                continue
            st, sv = seg
            a, b = np.searchsorted(st, t0), np.searchsorted(st, t1)
            if (st[a] - t0 > self.max_gap or (a > 0 and t0 - st[a - 1] > self.max_gap) or
                    (b < len(st) and st[b] - t1 > self.max_gap) or t1 - st[b - 1] > self.max_gap):
                self.dropped["missing pose at an end"] += 1
                continue
            if b - a > 1 and np.diff(st[a:b]).max() > self.max_gap:
                self.dropped["occluded inside the step"] += 1
                continue
            p0, p1 = self._interpolate(st, sv, t0), self._interpolate(st, sv, t1)
            world = p1[:2] - p0[:2]
            c, s = math.cos(p0[2]), math.sin(p0[2])
            dyaw = float(wrap_angle(p1[2] - p0[2]))
            out["t0"].append(t0)
            out["pwm"].append(pwm)
            out["delta"].append((c * world[0] + s * world[1], -s * world[0] + c * world[1], dyaw))
            out["world_delta"].append((world[0], world[1], dyaw))
            out["yaw0"].append(p0[2])
        shape = {"pwm": (-1, motors), "delta": (-1, 3), "world_delta": (-1, 3)}
        return Steps(*(np.array(out[k], dtype=float).reshape(shape.get(k, (-1,)))
                       for k in Steps._fields))

    @staticmethod
    def _interpolate(t, v, at):
        i = int(np.clip(np.searchsorted(t, at), 1, len(t) - 1))
        f = (at - t[i - 1]) / (t[i] - t[i - 1]) if t[i] > t[i - 1] else 0.0
        x = v[i - 1, 0] + f * (v[i, 0] - v[i - 1, 0])
        y = v[i - 1, 1] + f * (v[i, 1] - v[i - 1, 1])
        yaw = float(wrap_angle(v[i - 1, 2] + f * wrap_angle(v[i, 2] - v[i - 1, 2])))
        return np.array([x, y, yaw])

    def report(self):
        return ", ".join("%d %s" % (self.dropped[r], r) for r in self.REASONS if self.dropped[r])
