"""Every launch file parses, resolves its args and passes roslaunch's checks."""
import glob
import os
import subprocess

import pytest
import roslaunch.rlutil

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
LAUNCH_FILES = sorted(glob.glob(os.path.join(REPO, "launch", "**", "*.launch"), recursive=True))


def test_there_are_launch_files():
    assert any(f.endswith("sim.launch") for f in LAUNCH_FILES)


@pytest.mark.parametrize("launch_file", LAUNCH_FILES, ids=os.path.basename)
def test_launch_file_resolves(launch_file):
    out = subprocess.run(["roslaunch", "--nodes", launch_file], stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, universal_newlines=True, timeout=60)
    assert out.returncode == 0, out.stdout
    error = roslaunch.rlutil.check_roslaunch(launch_file)
    assert not error, error


def test_sim_launch_args_are_documented():
    out = subprocess.run(["roslaunch", "--ros-args", os.path.join(REPO, "launch", "sim.launch")],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         universal_newlines=True, timeout=60)
    assert out.returncode == 0, out.stdout
    for arg in ("controller", "path_file", "seed", "speedup", "rviz", "laps"):
        assert arg in out.stdout
