"""Evaluates recorded runs (real or simulated) from their bags: RMS cross-track
and heading error, mean speed along the path and laps, from the controller's
`tracking` messages (the one definition of the errors, the C++ tracking core),
and plots of each run over its reference path and of its errors over time,
with the robot's own senses beside them when the bag has them (the gyro's yaw
rate from `imu`, sensor_msgs/Imu, and the battery's voltage from `battery`,
sensor_msgs/BatteryState: what the radio logs, or the simulated robot's).
Several runs give mean and spread. Reads bags offline: no ROS master."""
import argparse
import os
import sys

import numpy as np
import rospy

from prismbot.bags.bag_steps import BagError, resolve_topic, open_bag, quaternion_to_yaw
from prismbot.bags.tracking_monitor import TrackingSummary


class Run:
    """One bag's tracking, trajectory and reference path (SI units)."""

    def __init__(self, bag, label):
        self.bag = bag
        self.label = label
        self.summary = TrackingSummary()
        self.t, self.cross_track, self.heading = [], [], []
        self.x, self.y, self.yaw = [], [], []
        self.path_x, self.path_y = [], []
        self.imu_t, self.yaw_rate = [], []  # s, rad/s (the gyro's z)
        self.battery_t, self.voltage = [], []  # s, V


def senses_line(run):
    """What the robot's own senses say about the run (None without them)."""
    parts = []
    if run.yaw_rate:
        parts.append("gyro: %d samples, yaw rate RMS %.3f rad/s" % (
            len(run.yaw_rate), float(np.sqrt(np.mean(np.square(run.yaw_rate))))))
    if run.voltage:
        parts.append("battery: %.3f V to %.3f V" % (run.voltage[0], run.voltage[-1]))
    return "%s: %s" % (run.label, "; ".join(parts)) if parts else None


def read_run(path, label=None, tracking_topic="tracking", pose_topic="pose",
             path_topic="reference_path", imu_topic="imu", battery_topic="battery"):
    """Reads one bag; BagError names what is missing or damaged."""
    import rosbag

    run = Run(path, label or os.path.splitext(os.path.basename(path))[0])
    with open_bag(path) as bag:
        info = bag.get_type_and_topic_info().topics
        available = sorted(info)
        tracking = resolve_topic(available, tracking_topic, path)
        if tracking is None:
            raise BagError("%s: no '%s' topic (record the controller's tracking); the bag has: %s"
                           % (path, tracking_topic, ", ".join(available) or "no topics"))
        pose = resolve_topic(available, pose_topic, path)
        ref = resolve_topic(available, path_topic, path)
        imu = resolve_topic(available, imu_topic, path)
        battery = resolve_topic(available, battery_topic, path)
        topics = [t for t in (tracking, pose, ref, imu, battery) if t]
        try:
            for topic, msg, _ in bag.read_messages(topics=topics):
                if topic == tracking:
                    run.summary.add_message(msg)
                    run.t.append(msg.header.stamp.to_sec())
                    run.cross_track.append(msg.cross_track_error)
                    run.heading.append(msg.heading_error)
                elif topic == pose:
                    q = msg.pose.orientation
                    run.x.append(msg.pose.position.x)
                    run.y.append(msg.pose.position.y)
                    run.yaw.append(float(quaternion_to_yaw(q.x, q.y, q.z, q.w)))
                elif topic == imu:
                    # A sample without the gyro says so by a covariance of -1 (REP 145).
                    if msg.angular_velocity_covariance[0] >= 0:
                        run.imu_t.append(msg.header.stamp.to_sec())
                        run.yaw_rate.append(msg.angular_velocity.z)
                elif topic == battery:
                    run.battery_t.append(msg.header.stamp.to_sec())
                    run.voltage.append(msg.voltage)
                elif not run.path_x:
                    run.path_x = [p.pose.position.x for p in msg.poses]
                    run.path_y = [p.pose.position.y for p in msg.poses]
        except rosbag.ROSBagException as e:
            raise BagError("%s: the bag is damaged: %s" % (path, e))
        except ValueError as e:
            raise BagError("%s: %s" % (path, e))
    if run.summary.count == 0:
        raise BagError("%s: '%s' has no messages" % (path, tracking))
    return run


def spread(values):
    """Mean and sample standard deviation (0 for one value)."""
    mean = float(np.mean(values))
    return mean, float(np.std(values, ddof=1)) if len(values) > 1 else 0.0


def table(runs):
    """Text table of the runs; runs sharing a label also get their mean and spread."""
    lines = ["%-28s %10s %10s %12s %6s" % ("run", "RMS cte mm", "RMS hdg rad", "speed mm/s",
                                           "laps")]
    for r in runs:
        s = r.summary
        lines.append("%-28s %10.2f %10.3f %12.2f %6d" % (r.label[:28], 1e3 * s.rms_cross_track,
                                                         s.rms_heading, 1e3 * s.mean_speed,
                                                         s.lap))
    labels = []
    for r in runs:
        if r.label not in labels:
            labels.append(r.label)
    for label in labels:
        group = [r for r in runs if r.label == label]
        if len(group) < 2:
            continue
        cte = spread([1e3 * r.summary.rms_cross_track for r in group])
        hdg = spread([r.summary.rms_heading for r in group])
        spd = spread([1e3 * r.summary.mean_speed for r in group])
        lines.append("%-28s %5.2f+-%-4.2f %5.3f+-%-4.3f %6.2f+-%-5.2f" %
                     (("%s: %d runs" % (label, len(group)))[:28], cte[0], cte[1], hdg[0],
                      hdg[1], spd[0], spd[1]))
    return "\n".join(lines)


def plot_runs(runs, out_dir, title=None):
    """<out>/trajectories.png (every run over its path), and per run
    <label>_trajectory.png and <label>_errors.png."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(out_dir, exist_ok=True)
    written = []
    fig, ax = plt.subplots(figsize=(7, 5))
    drawn_path = False
    for r in runs:
        if r.path_x and not drawn_path:
            ax.plot(r.path_x, r.path_y, "k--", lw=1, label="reference path")
            drawn_path = True
        ax.plot(r.x, r.y, lw=1, label=r.label)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title or "trajectories")
    ax.legend(loc="best", fontsize=8)
    path = os.path.join(out_dir, "trajectories.png")
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    written.append(path)
    for i, r in enumerate(runs):
        same = [q for q in runs if q.label == r.label]
        name = r.label if len(same) == 1 else "%s_%d" % (r.label, same.index(r) + 1)
        # The run alone over its path (the thesis' figures 5.9 to 5.11).
        fig, ax = plt.subplots(figsize=(7, 4.5))
        if r.path_x:
            ax.plot(r.path_x, r.path_y, "k--", lw=1, label="reference path")
        ax.plot(r.x, r.y, lw=1, color="C%d" % (i % 10), label=r.label)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title("%s: RMS cross-track %.2f mm" % (r.label, 1e3 * r.summary.rms_cross_track))
        ax.legend(loc="best", fontsize=8)
        path = os.path.join(out_dir, "%s_trajectory.png" % name)
        fig.savefig(path, dpi=120, bbox_inches="tight")
        plt.close(fig)
        written.append(path)
        # The errors, and under them what the robot itself sensed meanwhile.
        rows = 2 + bool(r.yaw_rate) + bool(r.voltage)
        fig, axes = plt.subplots(rows, 1, figsize=(7, 2.25 * rows), sharex=True)
        a1, a2 = axes[0], axes[1]
        t0 = r.t[0]
        a1.plot([t - t0 for t in r.t], [1e3 * c for c in r.cross_track], lw=0.8)
        a1.set_ylabel("cross-track (mm)")
        a1.axhline(0, color="k", lw=0.5)
        a1.set_title("%s: RMS %.2f mm, %.3f rad" % (r.label, 1e3 * r.summary.rms_cross_track,
                                                     r.summary.rms_heading))
        a2.plot([t - t0 for t in r.t], r.heading, lw=0.8, color="C1")
        a2.set_ylabel("heading error (rad)")
        row = 2
        if r.yaw_rate:
            axes[row].plot([t - t0 for t in r.imu_t], r.yaw_rate, lw=0.5, color="C2")
            axes[row].set_ylabel("gyro yaw rate (rad/s)")
            row += 1
        if r.voltage:
            axes[row].plot([t - t0 for t in r.battery_t], r.voltage, lw=0.8, color="C3")
            axes[row].set_ylabel("battery (V)")
        axes[-1].set_xlabel("time (s)")
        path = os.path.join(out_dir, "%s_errors.png" % name)
        fig.savefig(path, dpi=120, bbox_inches="tight")
        plt.close(fig)
        written.append(path)
    return written

def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("bags", nargs="+", help="bags with */tracking (experiment.launch, sim.launch record:=true)")
    p.add_argument("--labels", help="comma-separated names of the runs [the bag names]")
    p.add_argument("--out", help="folder for the plots [none: no plots]")
    p.add_argument("--tracking-topic", default="tracking", help="[tracking: any */tracking]")
    p.add_argument("--pose-topic", default="pose", help="[pose: any */pose]")
    p.add_argument("--imu-topic", default="imu", help="[imu: any */imu]")
    p.add_argument("--battery-topic", default="battery", help="[battery: any */battery]")
    args = p.parse_args(rospy.myargv(sys.argv if argv is None else argv)[1:])
    labels = args.labels.split(",") if args.labels else [None] * len(args.bags)
    if len(labels) != len(args.bags):
        sys.exit("evaluate_run: %d labels for %d bags" % (len(labels), len(args.bags)))
    try:
        runs = [read_run(b, l, args.tracking_topic, args.pose_topic, imu_topic=args.imu_topic,
                         battery_topic=args.battery_topic) for b, l in zip(args.bags, labels)]
    except BagError as e:
        sys.exit("evaluate_run: %s" % e)
    print(table(runs))
    for r in runs:
        line = senses_line(r)
        if line:
            print(line)
    if args.out:
        for path in plot_runs(runs, args.out):
            print("wrote " + path)


if __name__ == "__main__":
    sys.exit(main())
