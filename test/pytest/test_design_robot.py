"""scripts/design_robot (issue 38): the task file's mistakes are named; the
Pareto front is the brute-force set of designs nothing beats on every
objective; every design is scored on the same members, the nominal one
first; a two-motor design is a Prism-firmware robot on M4 and M1, more are
stock on M1..Mn; and a short search writes its outputs and resumes its study."""
import itertools
import json
import os
import subprocess
import sys

import numpy as np
import pytest
import yaml

from prismbot.design.drawing import pareto_front
from prismbot.design.score import members, robot_doc, tightest_turns, predict, reference
from prismbot.design.task import TaskError, load_task, too_close

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
TASK = os.path.join(REPO, "config", "design", "figure8_and_tight.yaml")


def write(tmp_path, doc):
    path = str(tmp_path / "task.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(doc, f)
    return path


def shipped():
    with open(TASK) as f:
        return yaml.safe_load(f)


def test_the_shipped_task_loads_and_mistakes_are_named(tmp_path):
    t = load_task(TASK)
    assert [p["name"] for p in t["paths"]] == ["figure-8", "tight figure-8"]
    assert t["design"]["motors"] == [2, 4]
    bad = shipped()
    bad["design"]["wheels"] = 3
    with pytest.raises(TaskError, match="unknown key wheels"):
        load_task(write(tmp_path, bad))
    bad = shipped()
    bad["assumptions"]["spread"] = [1.3, 0.8]
    with pytest.raises(TaskError, match="assumptions.spread: must be \\[low, high\\]"):
        load_task(write(tmp_path, bad))
    bad = shipped()
    bad["paths"][0] = {"name": "x", "path": "nowhere.csv"}
    with pytest.raises(TaskError, match="no such file"):
        load_task(write(tmp_path, bad))
    bad = shipped()
    bad["design"]["motors"] = [2, 5]
    with pytest.raises(TaskError, match="whole counts from 2 to 4"):
        load_task(write(tmp_path, bad))
    with pytest.raises(TaskError, match="not a task file"):
        load_task(write(tmp_path, {"format": "prismbot-robot/1"}))


def test_the_pareto_front_is_the_brute_force_one():
    rng = np.random.default_rng(3)
    results = [{"worst_error_m": float(e), "speed_mps": float(s),
                "tightest_turn_m": [float(a), float(b)]}
               for e, s, a, b in rng.uniform(0.001, 0.05, size=(60, 4))]
    objectives = [(r["worst_error_m"], -r["speed_mps"], max(r["tightest_turn_m"]))
                  for r in results]
    expected = [i for i, o in enumerate(objectives)
                if not any(all(q <= p for q, p in zip(other, o)) and other != o
                           for other in objectives)]
    assert pareto_front(results) == expected and expected


def test_every_design_is_scored_on_the_same_members_the_nominal_first():
    t = load_task(TASK)
    a, b = members(t), members(t)
    assert a == b and len(a) == t["assumptions"]["members"]
    assert a[0] == {"turn_per_moment": 1.0, "pair_interaction": 1.0, "spread": 1.0}
    for m in a[1:]:
        for name, value in m.items():
            lo, hi = t["assumptions"][name]
            assert lo <= value <= hi


def test_motors_nearer_than_the_spacing_are_found(tmp_path):
    at = [{"position": p} for p in ([0.0, 0.0], [0.01, 0.0], [0.0, 0.0075])]
    assert too_close(at, 0.008) == (0, 2)  # 7.5 mm apart
    assert too_close(at, 0.007) is None
    bad = shipped()
    bad["design"]["min_spacing"] = -0.001
    with pytest.raises(TaskError, match="design.min_spacing"):
        load_task(write(tmp_path, bad))


def test_firmware_and_outputs_follow_the_motor_count():
    two = robot_doc("d", [{"position": [0, 0.01], "axis": [0, 1], "like": "left"},
                          {"position": [0, -0.01], "axis": [0, -1], "like": "right"}])
    assert two["firmware"] == "prism" and [m["output"] for m in two["motors"]] == ["M4", "M1"]
    four = robot_doc("d", [{"position": [0, 0], "axis": [1, 0], "like": "left"}] * 4)
    assert four["firmware"] == "stock"
    assert [m["output"] for m in four["motors"]] == ["M1", "M2", "M3", "M4"]


def test_the_thesis_robots_tightest_turns_are_its_tables():
    # From Table 5.1 itself (the thesis placement predicts it to the digit):
    # the smallest travel over turn among the steps that travel 2 mm or more.
    base, thesis = reference()
    _, model = predict(thesis, None, base, thesis)
    left = right = float("inf")
    for c in base["table"]["cells"]:
        travel = float(np.hypot(c["mean"][0], c["mean"][1]))
        if travel >= 0.002 and abs(c["mean"][2]) > 1e-6:
            r = travel / abs(c["mean"][2])
            if c["mean"][2] > 0:
                left = min(left, r)
            else:
                right = min(right, r)
    assert tightest_turns(model) == (pytest.approx(left), pytest.approx(right))


def test_a_short_search_writes_its_outputs_and_resumes(tmp_path):
    doc = shipped()
    doc.update(seeds=1, paths=[{"name": "figure-8", "figure8": [0.3, 0.3]}])
    doc["design"]["motors"] = [2, 2]
    doc["design"]["min_spacing"] = 0.0  # every trial scored: the count below is exact
    doc["assumptions"]["members"] = 1
    task, out = write(tmp_path, doc), str(tmp_path / "out")
    script = os.path.join(REPO, "scripts", "design_robot")
    for trials in (2, 1):
        r = subprocess.run([sys.executable, script, task, "--out", out, "--trials", str(trials),
                            "--top", "2"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=1800)
        assert r.returncode == 0, r.stderr
    assert "3 designs evaluated" in r.stdout, r.stdout  # the second run added to the first's
    assert "The search's best: trial" in r.stdout, r.stdout
    for name in ("study.db", "ranked.md", "pareto.png"):
        assert os.path.getsize(os.path.join(out, name)) > 0
    best = sorted(os.listdir(os.path.join(out, "best")))
    assert len(best) == 2
    for f in ("robot.yaml", "plant.yaml", "drawing.png"):
        assert os.path.getsize(os.path.join(out, "best", best[0], f)) > 0
    robot = yaml.safe_load(open(os.path.join(out, "best", best[0], "robot.yaml")))
    assert robot["format"] == "prismbot-robot/1" and len(robot["motors"]) == 2


def test_every_collection_plan_fits_five_minutes_with_a_spread_per_command():
    from prismbot.design.collection_plan import plan
    from prismbot.fitting.gaussian_fit import fit_gaussian_table
    import inspect
    min_samples = inspect.signature(fit_gaussian_table).parameters["min_samples"].default
    for motors in (2, 3, 4):
        levels, repeats = plan(motors)
        commands = len(levels) ** motors
        assert commands * repeats * 0.5 <= 300.0, motors  # the 5 minutes of 0.5 s steps
        assert repeats >= min_samples, motors  # else fit_models leaves the command out
    assert plan(2) == ((0, 10000, 20000, 30000), 20)  # Table 5.1's grid and n
    with pytest.raises(ValueError, match="2 to 4 motors"):
        plan(5)


def test_the_loop_on_the_thesis_placement_collects_fits_and_keeps_the_promise(tmp_path):
    base, thesis = reference()
    design = tmp_path / "design"
    design.mkdir()
    with open(str(design / "robot.yaml"), "w") as f:
        yaml.safe_dump(thesis, f)
    doc, _ = predict(thesis, None, base, thesis)
    with open(str(design / "plant.yaml"), "w") as f:
        yaml.safe_dump(doc, f)
    task = shipped()
    task.update(seeds=2, paths=[{"name": "figure-8", "figure8": [0.3, 0.3]}])
    task_file = write(tmp_path, task)
    out = str(tmp_path / "loop")
    r = subprocess.run([sys.executable, os.path.join(REPO, "scripts", "design_loop"),
                        str(design), task_file, "--out", out], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True, timeout=1800)
    assert r.returncode == 0, r.stderr[-3000:]
    loop = json.load(open(os.path.join(out, "loop.json")))
    # The thesis' own collection: 16 pairs of 20 steps (the step extractor may drop one
    # or two a pair, its report names why), under 5 minutes of robot time.
    model = yaml.safe_load(open(os.path.join(out, "models", "gaussian_table.yaml")))
    assert len(model["cells"]) == 16 and min(c["n"] for c in model["cells"]) >= 18
    assert loop["collection"]["minutes"] <= 5.0
    # (Whether the fit reproduces its plant's table is the plant solver's test, test_recovery:
    # one collection's 96 figures sit at the criterion's edge now and then.)
    row = loop["paths"][0]
    assert row["fitted"]["completed"] == row["promised"]["completed"] == 2
    assert abs(row["fitted"]["rms_m"] / row["promised"]["rms_m"] - 1.0) <= 0.25
    assert "Within 25 % of the promise" in r.stdout
    # A folder that is not a design is named.
    r = subprocess.run([sys.executable, os.path.join(REPO, "scripts", "design_loop"),
                        str(tmp_path), task_file], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True, timeout=60)
    assert r.returncode != 0 and "has no robot.yaml" in r.stderr


def test_every_motor_disc_the_search_proposes_lies_inside_the_outline(tmp_path):
    import optuna
    from prismbot.design.design_robot import suggest
    t = load_task(TASK)
    d = t["design"]
    assert d["motor_radius"] == 0.0035  # the shipped task's 7 mm coin motors
    study = optuna.create_study(sampler=optuna.samplers.RandomSampler(seed=4))
    for _ in range(200):
        for m in suggest(study.ask(), d):
            x, y = m["position"]
            assert abs(x) + d["motor_radius"] <= d["half_length"] + 1e-12, m
            assert abs(y) + d["motor_radius"] <= d["half_width"] + 1e-12, m
    bad = shipped()
    bad["design"]["motor_radius"] = 0.02  # wider than the body's half-length
    with pytest.raises(TaskError, match="design.motor_radius"):
        load_task(write(tmp_path, bad))
