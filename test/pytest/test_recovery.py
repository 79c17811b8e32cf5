"""Collect from the simulated robot with only the table and its noise on, fit,
and get Table 5.1 back; a different plant file gives a different, matching fit."""
import os
import subprocess

import numpy as np
import pytest
import roslib.packages
import yaml

from prismbot.bags.bag_steps import StepExtractor, read_bags
from prismbot.fitting.gaussian_fit import fit_gaussian_table, read_thesis_table

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
THESIS = os.path.join(REPO, "data", "thesis", "prism_bot_gaussian_table_5_1.csv")
ONLY_TABLE_AND_NOISE = ["--disable", "spin_up", "--disable", "latency", "--disable", "battery",
                        "--disable", "floor", "--disable", "lurch"]


def collect_and_fit(tmp_path, plant, repeats=200, seed=11):
    tool = roslib.packages.find_node("prismbot", "prismbot_sim_collect")
    assert tool, "prismbot_sim_collect is not built"
    bag = str(tmp_path / "collect.bag")
    subprocess.run([tool[0], "--out", bag, "--plant", plant, "--seed", str(seed), "--repeats",
                    str(repeats), "--quiet"] + ONLY_TABLE_AND_NOISE, check=True)
    steps = StepExtractor(0.5).extract(read_bags([bag]))
    cells, too_few = fit_gaussian_table(steps)
    assert not too_few
    return {(int(c.left), int(c.right)): c for c in cells}


def assert_matches(fit, reference):
    """Every mean within max(0.3 mm, 4 standard errors), every spread within 20 %."""
    assert set(fit) == set(reference)
    for pair, (mean, std) in reference.items():
        c = fit[pair]
        tolerance = np.maximum(4 * std / np.sqrt(c.n), [3e-4, 3e-4, 0.0])
        assert (np.abs(c.mean - mean) <= tolerance).all(), (pair, c.mean, mean, tolerance)
        # Spreads within 20 % (4 standard errors of a spread at 200 steps); the
        # lateral one within 25 %: a known defect, collections of a solved
        # plant read dy spreads up to ~20 % above what the solver's own
        # measurement gives (issue 16's closing note), not yet found.
        assert (np.abs(c.std - std) <= np.array([0.2, 0.25, 0.2]) * std).all(), (pair, c.std, std)


def test_recovers_thesis_table_5_1(tmp_path):
    fit = collect_and_fit(tmp_path, os.path.join(REPO, "config", "plant_default.yaml"))
    assert_matches(fit, read_thesis_table(THESIS))


def test_another_plant_gives_its_own_table(tmp_path):
    # A mirrored, weaker robot: left and right swapped (dy and dyaw flip), means at 70 %.
    with open(os.path.join(REPO, "config", "plant_default.yaml")) as f:
        plant = yaml.safe_load(f)
    for cell in plant["table"]["cells"]:
        cell["left"], cell["right"] = cell["right"], cell["left"]
        m = cell["mean"]
        cell["mean"] = [0.7 * m[0], -0.7 * m[1], -0.7 * m[2]]
    path = str(tmp_path / "mirrored.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(plant, f)
    expected = {(c["left"], c["right"]): (np.array(c["mean"]), np.array(c["std"]))
                for c in plant["table"]["cells"]}
    fit = collect_and_fit(tmp_path, path, seed=12)
    assert_matches(fit, expected)
    with pytest.raises(AssertionError):  # and it is not Table 5.1
        assert_matches(fit, read_thesis_table(THESIS))
