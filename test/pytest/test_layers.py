"""The parts' include graph (docs/ARCHITECTURE.md): each part includes only the
parts below it, and the ROS-free cores include no ROS header. A nodelet file
(*_nodelet.*) and common's ros_* helpers are the thin ROS layer."""
import glob
import os
import re

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
# part -> the parts it may include
ALLOWED = {
    "common": set(),
    "planner": {"common"},
    "collect": {"common"},
    "sim": {"common"},
    "radio": {"common"},
    "mocap": {"common"},
    "control": {"common", "planner"},
    "estimation": {"common", "planner"},
    "eval": {"common", "control", "estimation", "planner", "sim"},
}
ROS = re.compile(r'#include [<"](ros/|nodelet/|pluginlib/|tf2_ros/|rosbag/|prismbot/[A-Z])')


def files(part):
    return (glob.glob(os.path.join(REPO, "src", part, "**", "*.cpp"), recursive=True)
            + glob.glob(os.path.join(REPO, "include", "prismbot", part, "**", "*.h"),
                        recursive=True))


def test_every_part_includes_only_the_parts_below_it():
    wrong = []
    for part, allowed in ALLOWED.items():
        assert files(part), part
        for f in files(part):
            for other in re.findall(r'#include "prismbot/([a-z_]+)/', open(f).read()):
                if other != part and other not in allowed:
                    wrong.append("%s includes %s" % (os.path.relpath(f, REPO), other))
    assert not wrong, wrong


def test_the_cores_include_no_ros():
    wrong = []
    for part in ALLOWED:
        for f in files(part):
            name = os.path.basename(f)
            if "_nodelet." in name or name.startswith("ros_"):
                continue
            if ROS.search(open(f).read()):
                wrong.append(os.path.relpath(f, REPO))
    assert not wrong, wrong


def test_every_part_is_in_the_map():
    parts = {os.path.basename(d) for d in glob.glob(os.path.join(REPO, "src", "*"))
             if os.path.isdir(d)} - {"prismbot", "programs"}
    assert parts == set(ALLOWED)
