"""What the stop steps can tell: the distance a robot still covers after a
stop command, over its speed before (fit_plant's stop statistic), weighs the
command latency about 0.8 and the motors' spin-down about 0.35
(joint_fit.STOP_WEIGHTS), because the step length is convex in the PWM and
the robot stands still before its motors do. So two robots with the same
weighted carry-over and latency + spin-down 3.5 and 6.1 ms read alike, and a
robot with the first one's sum but another split reads apart: the sum is
not identifiable from the frames, and the joint fit must say so (a range,
not a value). Expectations: the plants' own delays through the stated
weights, each collection with 100 delay probes."""
import os
import subprocess
import sys

import yaml
from built_tools import tool
from prismbot.plant.joint_fit import STOP_WEIGHTS

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))

DEFAULT = os.path.join(REPO, "config", "plant_default.yaml")

# (latency, spin-up, spin-down) in ms
SAME_CARRY_SHORT_SUM = (3.0, 0.5, 0.5)  # sum 3.5, carry-over 2.6
SAME_CARRY_LONG_SUM = (0.1, 0.5, 6.0)  # sum 6.1, carry-over 2.2
SAME_SUM_OTHER_SPLIT = (0.1, 3.0, 3.0)  # sum 3.1, carry-over 1.1


def stop_statistic(tmp_path, delays, seed):
    lat, up, down = (v / 1e3 for v in delays)
    doc = yaml.safe_load(open(DEFAULT))
    doc["latency"].update(enabled=True, command=lat)
    doc["spin_up"].update(enabled=True, tau=up, tau_down=down)
    tag = "d%d" % seed
    plant = str(tmp_path / (tag + ".yaml"))
    yaml.safe_dump(doc, open(plant, "w"))
    bag = str(tmp_path / (tag + ".bag"))
    subprocess.run([tool("prismbot_sim_collect"), "--out", bag, "--plant", plant, "--seed",
                    str(seed), "--repeats", "10", "--delay-probes", "100", "--quiet"],
                   check=True, stdout=subprocess.PIPE)
    out = str(tmp_path / (tag + "_twin.yaml"))
    subprocess.run([sys.executable, os.path.join(REPO, "scripts", "fit_plant"), bag, "--out", out,
                    "--closed-form"], check=True, stdout=subprocess.PIPE)
    stop = yaml.safe_load(open(out))["identified"]["estimates"]["stop"]
    return stop["value"], stop["standard_error"]


def carry_over(delays):
    lat, _, down = delays
    return (STOP_WEIGHTS[0] * lat + STOP_WEIGHTS[1] * down) / 1e3


def test_the_stop_steps_pin_the_carry_over_not_the_sum(tmp_path):
    a, se_a = stop_statistic(tmp_path, SAME_CARRY_SHORT_SUM, 1)
    b, se_b = stop_statistic(tmp_path, SAME_CARRY_LONG_SUM, 2)
    c, se_c = stop_statistic(tmp_path, SAME_SUM_OTHER_SPLIT, 3)
    # Sums 3.5 and 6.1 ms, read within 0.6 ms of each other ...
    assert abs(a - b) < 0.0006, (a, se_a, b, se_b)
    # ... and sums 3.5 and 3.1 ms read more than 0.8 ms apart, beyond 4
    # combined standard errors.
    assert a - c > max(0.0008, 4 * (se_a ** 2 + se_c ** 2) ** 0.5), (a, se_a, c, se_c)
    # The weights the joint fit states its range with: each reading within
    # 0.5 ms of its robot's weighted carry-over.
    for got, delays in ((a, SAME_CARRY_SHORT_SUM), (b, SAME_CARRY_LONG_SUM),
                        (c, SAME_SUM_OTHER_SPLIT)):
        assert abs(got - carry_over(delays)) < 0.0005, (got, delays)
