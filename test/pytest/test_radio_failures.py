"""The motors stop within a second when the radio driver is killed outright
(roslaunch respawns it; a fresh driver sends zeros the moment the dongle
opens) and when the ROS master dies while the controller keeps commanding (the
driver stops taking commands): scripts/radio_failures on the emulated
Crazyradio, whose stamps are the driver's own packet times."""
import os
import re
import shutil
import subprocess
import sys

import pytest

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.mark.skipif(shutil.which("umockdev-run") is None, reason="umockdev not installed")
def test_a_killed_driver_or_master_stops_the_motors_within_a_second():
    out = subprocess.run([sys.executable, os.path.join(REPO, "scripts", "radio_failures"),
                          "--tries", "2"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         universal_newlines=True, timeout=600)
    assert out.returncode == 0, out.stdout[-3000:]
    driver = [float(t) for t in re.findall(r"successor, zeros, after ([\d.]+) s", out.stdout)]
    master = [float(t) for t in re.findall(r"master, .* first zero packet after ([\d.]+) s",
                                           out.stdout)]
    assert len(driver) == 2 and len(master) == 1, out.stdout
    assert all(0 < t < 1.0 for t in driver + master), out.stdout
    assert "(command timed out)" in out.stdout  # zeros because commands stopped being taken
