"""validate_plant's closed-loop replay: a run recorded as a bag (the
baseline on the nominal plant, from prismbot_eval's trajectory, its tracking
errors computed here by brute force against the path polyline), re-run on
the plant it came from is inside the plant's seeds; on a twin with its sides
swapped (config/plant_mirrored.yaml, where the same gains steer the wrong
way) it is OUTSIDE. One run's RMS scatters widely from seed to seed (0.96 to
3.01 mm over 12 seeds of the nominal plant, prismbot_eval --seeds 12), so one
run tells only a gross error. A bag without a reference path is named."""
import math
import os
import subprocess

import pytest
import rosbag
import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path

from built_tools import tool
from prismbot.bags.bag_steps import BagError
from prismbot.msg import Tracking
from prismbot.plant import closed_loop_replay

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))


def brute_force_errors(px, py, x, y, yaw):
    """Signed distance to the nearest point of the polyline (left positive)
    and yaw less the tangent there, by trying every segment."""
    best = (math.inf, 0.0, 0.0)
    for i in range(len(px) - 1):
        ax, ay, bx, by = px[i], py[i], px[i + 1], py[i + 1]
        dx, dy = bx - ax, by - ay
        u = max(0.0, min(1.0, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)))
        cx, cy = ax + u * dx, ay + u * dy
        d = math.hypot(x - cx, y - cy)
        if d < best[0]:
            side = 1.0 if dx * (y - ay) - dy * (x - ax) > 0 else -1.0
            best = (d, side * d, math.atan2(dy, dx))
    heading = math.atan2(math.sin(yaw - best[2]), math.cos(yaw - best[2]))
    return best[1], heading


def recorded_run(tmp_path, with_path=True):
    csv = str(tmp_path / "traj.csv")
    subprocess.run([tool("prismbot_eval"), "--seeds", "1", "--first-seed", "77", "--trajectory",
                    csv], check=True, stdout=subprocess.DEVNULL)
    px, py, poses = [], [], []
    for line in open(csv).read().splitlines()[1:]:
        f = line.split(",")
        if f[0] == "path":
            px.append(float(f[4]))
            py.append(float(f[5]))
        elif f[0] == "pose":
            poses.append((float(f[3]), float(f[4]), float(f[5]), float(f[6]), float(f[8])))
    bag_path = str(tmp_path / "run.bag")
    with rosbag.Bag(bag_path, "w") as bag:
        path = Path()
        path.header.frame_id = "world"
        for x, y in zip(px + px[:1], py + py[:1]):  # the figure-8 is closed
            p = PoseStamped()
            p.pose.position.x, p.pose.position.y = x, y
            path.poses.append(p)
        if with_path:
            bag.write("/prismbot/reference_path", path, rospy.Time(1))
        length = sum(math.hypot(px[i + 1] - px[i], py[i + 1] - py[i])
                     for i in range(len(px) - 1)) + math.hypot(px[0] - px[-1], py[0] - py[-1])
        for t, x, y, yaw, progress in poses:
            stamp = rospy.Time(1 + t)
            cross, heading = brute_force_errors(px + px[:1], py + py[:1], x, y, yaw)
            m = Tracking()
            m.header.stamp = stamp
            m.cross_track_error, m.heading_error, m.progress = cross, heading, progress
            m.path_length = length
            m.lap = int(progress // length)
            bag.write("/prismbot/tracking", m, stamp)
            pose = PoseStamped()
            pose.header.stamp = stamp
            pose.pose.position.x, pose.pose.position.y = x, y
            pose.pose.orientation.z, pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            bag.write("/prismbot/pose", pose, stamp)
    return bag_path


def test_a_run_is_inside_its_own_plant_and_outside_a_mirrored_one(tmp_path):
    bag = recorded_run(tmp_path)
    evaluate = tool("prismbot_eval")
    own = closed_loop_replay.replay(bag, os.path.join(REPO, "config", "plant_default.yaml"),
                                    "diff_drive", None, 12, evaluate, str(tmp_path))
    assert own["inside"], own
    assert own["recorded"]["laps"] == 1 and own["recorded"]["command_period_s"] == 0.0
    mirrored = closed_loop_replay.replay(
        bag, os.path.join(REPO, "config", "plant_mirrored.yaml"), "diff_drive", None, 12,
        evaluate, str(tmp_path))
    assert not mirrored["inside"], mirrored
    assert "OUTSIDE" in closed_loop_replay.report(mirrored)


def test_a_bag_without_a_reference_path_is_named(tmp_path):
    bag = recorded_run(tmp_path, with_path=False)
    with pytest.raises(BagError, match="no reference_path"):
        closed_loop_replay.replay(bag, os.path.join(REPO, "config", "plant_default.yaml"),
                                  "diff_drive", None, 3, tool("prismbot_eval"), str(tmp_path))
