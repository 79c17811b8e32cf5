"""The simulated robot measured as the thesis measured the real one: a
collection of the default plant, fitted, is Table 5.1 (read here from
data/thesis, with the issue's criterion written out again), on the default
collection and a long one; and fit_plant recovers plants whose hidden
parameters are drawn at random, closely enough that the tuned baseline does as
well on the identified plant as on the hidden one."""
import csv
import math
import os
import subprocess
import sys

import numpy as np
import pytest
import yaml

from built_tools import tool

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
TABLE = os.path.join(REPO, "data", "thesis", "prism_bot_gaussian_table_5_1.csv")
DEFAULT = os.path.join(REPO, "config", "plant_default.yaml")


def script(name, *args):
    return subprocess.run([sys.executable, os.path.join(REPO, "scripts", name)] + list(args),
                          check=True, stdout=subprocess.PIPE, universal_newlines=True).stdout


def thesis_table():
    rows = {}
    with open(TABLE) as f:
        for r in csv.DictReader(f):
            mm = [float(r[k]) * 1e-3 for k in ("dx_mean_mm", "dy_mean_mm")]
            sd = [float(r[k]) * 1e-3 for k in ("dx_std_mm", "dy_std_mm")]
            rows[(int(r["left_pwm"]), int(r["right_pwm"]))] = (
                np.array(mm + [float(r["dyaw_mean_rad"])]),
                np.array(sd + [float(r["dyaw_std_rad"])]))
    return rows


def off_figures(model_file, reference):
    """The issue's criterion: mean within max(4 sigma/sqrt(n), 0.1 mm / 0.003 rad),
    spread within 4 sigma/sqrt(2(n-1)) (plus half the table's last printed digit)."""
    cells = yaml.safe_load(open(model_file))["cells"]
    off = []
    floor, digit = np.array([1e-4, 1e-4, 3e-3]), np.array([5e-7, 5e-7, 5e-4])
    for c in cells:
        mean, std = reference[(int(round(c["left"])), int(round(c["right"])))]
        n = int(c["n"])
        m, s = np.array(c["mean"]), np.array(c["std"])
        for i in range(3):
            if abs(m[i] - mean[i]) > max(4 * std[i] / math.sqrt(n), floor[i]):
                off.append("%s/%s axis %d mean %.5f vs %.5f" % (c["left"], c["right"], i, m[i],
                                                                 mean[i]))
            if abs(s[i] - std[i]) > 4 * std[i] / math.sqrt(2 * (n - 1)) + digit[i]:
                off.append("%s/%s axis %d spread %.5f vs %.5f" % (c["left"], c["right"], i, s[i],
                                                                   std[i]))
    return off


@pytest.mark.parametrize("repeats", [20, 100])
def test_collection_and_fit_of_the_default_plant_is_table_5_1(tmp_path, repeats):
    bag = str(tmp_path / "c.bag")
    subprocess.run([tool("prismbot_sim_collect"), "--out", bag, "--repeats", str(repeats),
                    "--seed", str(11 + repeats), "--quiet"], check=True)
    script("fit_models", bag, "--out", str(tmp_path / "m"), "--no-plots", "--epochs", "20")
    off = off_figures(str(tmp_path / "m" / "gaussian_table.yaml"), thesis_table())
    assert off == [], off
    report = open(str(tmp_path / "m" / "fit_report.txt")).read()
    assert "REPRODUCES thesis Table 5.1" in report and "DOES NOT" not in report


def hidden_plant(path, rng):
    """The default plant with its table scaled and its noise, jitter and
    correlation time drawn within the documented ranges."""
    doc = yaml.safe_load(open(DEFAULT))
    scale = rng.uniform(0.8, 1.2)
    for c in doc["table"]["cells"]:
        c["mean"] = [v * scale for v in c["mean"]]
    doc["noise"]["tau"] = float(rng.uniform(0.1, 0.5))
    doc["mocap"]["position_noise"] = float(rng.uniform(1e-5, 4e-5))
    doc["mocap"]["yaw_noise"] = float(rng.uniform(5e-4, 2e-3))
    with open(path, "w") as f:
        yaml.safe_dump(doc, f)
    return doc


def baseline_rms(plant):
    out = subprocess.run([tool("prismbot_eval"), "--plant", plant, "--seeds", "10",
                          "--command-period", "0.5", "--json"], check=True,
                         stdout=subprocess.PIPE, universal_newlines=True).stdout
    import json
    return json.loads(out)["runs"][0]["mean"]["rms_cross_track_m"]


@pytest.mark.parametrize("draw", [1, 2])
def test_fit_plant_recovers_a_hidden_plant(tmp_path, draw):
    rng = np.random.default_rng(100 + draw)
    hidden = str(tmp_path / "hidden.yaml")
    truth = hidden_plant(hidden, rng)
    bag = str(tmp_path / "c.bag")
    subprocess.run([tool("prismbot_sim_collect"), "--out", bag, "--plant", hidden, "--repeats",
                    "60", "--seed", str(draw), "--quiet"], check=True)
    identified = str(tmp_path / "identified.yaml")
    script("fit_plant", bag, "--out", identified)
    got = yaml.safe_load(open(identified))
    est = got["identified"]["estimates"]
    # Motion-capture jitter: within 4 standard errors and 10 %.
    for key, field in (("jitter_position", "position_noise"), ("jitter_yaw", "yaw_noise")):
        e, true = est[key], truth["mocap"][field]
        assert abs(e["value"] - true) <= 4 * e["standard_error"] + 0.1 * true, (key, e, true)
    # The table: every mean within 4 standard errors of the hidden table's (or 0.1 mm).
    hidden_cells = {(c["left"], c["right"]): c for c in truth["table"]["cells"]}
    for c in got["table"]["cells"]:
        h = hidden_cells[(c["left"], c["right"])]
        for i, floor in enumerate((1e-4, 1e-4, 3e-3)):
            se = h["std"][i] / math.sqrt(55)
            assert abs(c["mean"][i] - h["mean"][i]) <= max(4 * se, floor), (c, h)
    # The correlation time: within 40 % (its estimate reads low by about a fifth).
    tau = est["noise_tau"]["value"]
    assert abs(tau - truth["noise"]["tau"]) <= 0.4 * truth["noise"]["tau"], (tau, truth["noise"])
    # What it is for: the tuned baseline does as well on the twin as on the robot.
    on_hidden, on_twin = baseline_rms(hidden), baseline_rms(identified)
    assert abs(on_twin - on_hidden) <= 0.15 * on_hidden, (on_twin, on_hidden)


def test_validate_plant_reports_every_comparison_with_its_plots(tmp_path):
    bag = str(tmp_path / "c.bag")
    subprocess.run([tool("prismbot_sim_collect"), "--out", bag, "--repeats", "12", "--quiet"],
                   check=True)
    out = script("validate_plant", bag, "--plant", DEFAULT, "--out", str(tmp_path / "v"),
                 "--sim-collect", tool("prismbot_sim_collect"))
    for section in ("Verdict", "Steps per pair", "Effects", "autocorrelation", "Open loop"):
        assert section in out
    # The bag's own plant is inside the bags' uncertainty on all but a few of
    # the statistics (at 2 standard errors about 1 in 20 falls outside by
    # chance), and on the effects and the autocorrelation to 2 s.
    verdict = out.split("## Verdict")[1].split("##")[0]
    if "OUTSIDE" in verdict:
        n, of = [int(v) for v in verdict.split("uncertainty on ")[1].split(" statistics")[0]
                 .split(" of ")]
        assert n <= 0.1 * of, verdict
        assert "autocorrelation" not in verdict and "lurch" not in verdict, verdict
    for plot in ("steps_dx.png", "dynamics.png", "run_spectrum.png"):
        assert os.path.getsize(str(tmp_path / "v" / plot)) > 10000
    # The plant the bag came from predicts one step ahead as well as the bag shows.
    rows = [l for l in out.splitlines() if l.startswith("| 1 |")]
    bags, plant = float(rows[0].split("|")[2]), float(rows[0].split("|")[3])
    assert abs(plant - bags) <= 0.25 * bags
