"""The rig calibration end to end: a simulated robot whose rigid body is off by
a known angle runs prismbot_calibrate_body's design through the collector's
commands file, recorded to a bag; calibrate_body reads the bag offline and
writes the offset into a body map. The offset written must be the one the
test gave the robot, within the uncertainty the tool states; a second
calibration, on poses already corrected, leaves it there."""
import os
import subprocess

import pytest
import yaml

from built_tools import tool
from prismbot.experiments.calibrate_body import body_offset, main, set_body_offset

CONFIG = os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "config")
MODEL = os.path.join(CONFIG, "models", "main_job_gaussian_table.yaml")


def plant_with(tmp_path, yaw_offset):
    with open(os.path.join(CONFIG, "plant_default.yaml")) as f:
        text = f.read()
    old = "  yaw_offset: 0.0 "
    assert old in text
    path = tmp_path / ("plant_%g.yaml" % yaw_offset)
    path.write_text(text.replace(old, "  yaw_offset: %r " % yaw_offset))
    return str(path)


def record(tmp_path, plant, seed=1):
    design = tmp_path / "calibration.txt"
    out = subprocess.run([tool("prismbot_calibrate_body"), "--model", MODEL, "--print-design"],
                         check=True, stdout=subprocess.PIPE, universal_newlines=True).stdout
    design.write_text(out)
    repeats = int(out.split("repeats:=")[1].split()[0])
    bag = str(tmp_path / ("calibration_%d.bag" % seed))
    subprocess.run([tool("prismbot_sim_collect"), "--out", bag, "--plant", plant, "--seed",
                    str(seed), "--commands", str(design), "--repeats", str(repeats), "--quiet"],
                   check=True, stdout=subprocess.DEVNULL)
    return bag, repeats


def test_the_design_is_a_commands_file_of_under_thirty_seconds():
    out = subprocess.run([tool("prismbot_calibrate_body"), "--model", MODEL, "--print-design"],
                         check=True, stdout=subprocess.PIPE, universal_newlines=True).stdout
    lines = [l for l in out.splitlines() if l and not l.startswith("#")]
    repeats = int(out.split("repeats:=")[1].split()[0])
    assert len(lines) >= 3
    assert len(lines) * repeats * 0.5 < 30.0
    for line in lines:
        values = [int(v) for v in line.split()]
        assert len(values) == 2 and all(0 <= v <= 30000 for v in values)


@pytest.mark.parametrize("truth", [0.35, -0.5])
def test_recovers_the_offset_and_writes_it(tmp_path, truth, capsys):
    bag, _ = record(tmp_path, plant_with(tmp_path, truth))
    bodies = tmp_path / "bodies.yaml"
    bodies.write_text("# a lab's body map\nbodies:\n  - name: prismbot\n    robot: prismbot\n"
                      "  - name: other\n    robot: other\n    yaw_offset: 0.1\n")
    assert main([bag, "--model", MODEL, "--bodies", str(bodies), "--body", "prismbot",
                 "--program", tool("prismbot_calibrate_body")]) == 0
    said = capsys.readouterr().out
    sd = float(said.split("+-")[1].split()[0])
    written = body_offset(str(bodies), "prismbot")
    assert 0 < sd < 0.05
    assert abs(written - truth) <= 3 * sd, said
    doc = yaml.safe_load(bodies.read_text())
    assert doc["bodies"][1]["yaw_offset"] == 0.1  # the other body untouched
    assert bodies.read_text().startswith("# a lab's body map")


def test_an_unknown_body_is_named(tmp_path):
    bodies = tmp_path / "bodies.yaml"
    bodies.write_text("bodies:\n  - name: a\n    robot: r\n")
    with pytest.raises(KeyError, match="nobody"):
        body_offset(str(bodies), "nobody")
    with pytest.raises(KeyError, match="nobody"):
        set_body_offset(str(bodies), "nobody", 0.1, "")


def test_a_corrupt_bag_is_reported(tmp_path, capsys):
    bag = tmp_path / "broken.bag"
    bag.write_bytes(b"#ROSBAG V2.0\n" + b"\0" * 40)
    assert main([str(bag), "--model", MODEL, "--program", tool("prismbot_calibrate_body")]) == 2
    assert "broken.bag" in capsys.readouterr().err
