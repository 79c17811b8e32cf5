"""The simulated robot measured as the thesis measured the real one: a
collection of the default plant, fitted, is Table 5.1 (read here from
data/thesis, with the issue's criterion written out again), on the default
collection and a long one; and fit_plant recovers robots with every effect
drawn at random (scripts/twin_recovery), closely enough that the baseline tuned
on the twin does on the hidden robot what it did on the twin."""
import csv
import json
import math
import re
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


def twin_recovery(tmp_path, draw, *options):
    """scripts/twin_recovery on one drawn hidden robot: its JSON row."""
    out = str(tmp_path / "rows.json")
    script("twin_recovery", "--draws", "1", "--first-draw", str(draw), "--json", out,
           "--folder", str(tmp_path / "plants"), *options)
    import json
    return json.load(open(out))[0]


@pytest.mark.parametrize("draw", [1, 2, 3])
def test_the_joint_fit_recovers_a_robot_with_every_effect_drawn(tmp_path, draw):
    # A hidden robot with every effect drawn at random (config/twin_recovery.yaml:
    # table per side and spreads, correlation time, lurch and battery each on
    # in half the draws, latency, spin-up, mocap latency, jitters), collected
    # the default way (3.5 min of robot time) and fitted jointly. Each
    # parameter is within 3 of its standard errors of the truth (the full run,
    # scripts/twin_recovery, counts the 2-SE coverage), or the file says it is
    # unknown and why (and a range it gives holds the truth); an effect the robot has not is not found; the table's
    # means inside their 2-SE intervals in at least 85 % of the figures (95 %
    # expected; a drain not found takes some), against the hidden robot at its
    # starting charge as a long collection measures it.
    row = twin_recovery(tmp_path, draw, "--seeds", "0")
    for name, e in row["estimates"].items():
        truth = row["truth"][name]
        if e.get("value") is None:
            # A reason, and never a confident zero ("0 +- 0").
            assert e.get("why") and not re.search(r"(?<![\d.])0(\.0*)? \+- 0(\.0*)?(?![\d.])",
                                                  e["why"]), (name, e)
            # A range it states holds the truth.
            if "range" in e and truth is not None:
                assert e["range"][0] <= truth <= e["range"][1], (name, e, truth)
            continue
        assert truth is not None, ("found an effect the robot has not", name, e)
        assert abs(e["value"] - truth) <= 3 * e["standard_error"], (name, e, truth)
    # Latency + spin-down is not in the frames (the stop steps weigh them
    # unequally, test_delay_identifiability): a range, not a value.
    assert row["estimates"]["stop"]["value"] is None and "range" in row["estimates"]["stop"]
    covered, total = row["table"]
    assert covered >= 0.85 * total, row["table"]
    # Never a confident zero: the correlation time and the jitters are always there.
    for name in ("noise_tau", "jitter_position", "jitter_yaw"):
        assert row["verdicts"][name] == "covered", (name, row["estimates"][name])


def test_the_baseline_tuned_on_the_twin_does_on_the_robot_what_it_did_on_the_twin(tmp_path):
    # What a twin is for: the baseline tuned on it (5 tuning seeds here), run
    # with the same gains on the twin and on the hidden robot, 20 evaluation
    # seeds, both regimes. The gap has two parts (twin_recovery --attribute):
    # the effects fit_plant identified, measured against the hidden robot
    # given the twin's table, within 10 %; and the table's own sampling error
    # (3.5 minutes of collection pin a pair's mean turn to a few per cent,
    # and the baseline's error follows it), which only more data narrows, so
    # the whole gap is held to 30 % here (docs/results/2026-12-23-twin-recovery.md).
    # Draw 1: a robot whose every effect the bag shows (its 0.52 s lurch is
    # found); a robot with an effect the bag cannot show (draw 4: a 1.7 s
    # lurch below the detection limit the fit states) has a twin without it,
    # and the results page counts that case too.
    row = twin_recovery(tmp_path, 1, "--seeds", "20", "--tune-seeds", "5", "--attribute")
    assert row["verdicts"]["lurch_period"] == "covered", row["verdicts"]
    for regime, rms in row["closed_loop"].items():
        assert abs(rms["twin"] / rms["hidden_twin_table"] - 1) <= 0.10, (regime, rms)
        assert abs(rms["twin"] / rms["hidden"] - 1) <= 0.30, (regime, rms)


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


def test_the_report_of_saved_draws_counts_them_all(tmp_path):
    # Two runs' --json files (a run stopped part way writes every finished
    # draw): the report counts both, by hand here. Draw 1 covers everything
    # and its closed loop is 5 % optimistic; draw 2 misses the correlation
    # time, says the onset unknown, has no lurch, and is 20 % pessimistic at every
    # pose, 5 % optimistic in steps.
    params = ("noise_tau", "onset", "stop", "drain", "lurch_period", "lurch_depth",
              "jitter_position", "jitter_yaw")
    one = {p: "covered" for p in params}
    two = dict(one, noise_tau="missed", onset="unknown", lurch_period="absent",
               lurch_depth="absent")
    rows = [{"draw": 1, "rejected": 0, "verdicts": one, "table": [40, 48],
             "closed_loop": {"every pose": {"twin": 1.05, "hidden": 1.0},
                             "0.5 s steps": {"twin": 2.0, "hidden": 2.0}}},
            {"draw": 2, "rejected": 1, "verdicts": two, "table": [47, 48],
             "closed_loop": {"every pose": {"twin": 0.8, "hidden": 1.0},
                             "0.5 s steps": {"twin": 2.1, "hidden": 2.0}}}]
    files = []
    for i, r in enumerate(rows):
        files.append(str(tmp_path / ("run%d.json" % i)))
        with open(files[-1], "w") as f:
            json.dump([r], f)
    out = script("twin_recovery", "--report", *files)
    assert "| noise_tau | 1 | 1 | 0 | 0 | - |" in out, out
    assert "| onset | 1 | 0 | 1 | 0 | - |" in out, out
    assert "| lurch_period | 1 | 0 | 0 | 1 | - |" in out, out
    assert "| the table's means | 87 of 96 | 9 | 0 | 0 | - |" in out, out
    assert "| every pose | -7.5 % | -20.0 % | 1 of 2 |" in out, out
    assert "| 0.5 s steps | +2.5 % | +5.0 % | 2 of 2 |" in out, out
    assert "2 draws; 1 robots the plant solver rejected" in out, out
