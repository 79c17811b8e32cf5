"""A design's score, by the controller it would really get: its plant
predicted from the placement (plant_from_placement) over the assumptions'
members (the nominal prediction and members drawn in the task's ranges, the
same for every design), each member driven by the MDP on that member's own
table (the model its collection would fit) on every task path in the
simulator, solves charged (prismbot_eval). A run that does not complete its
lap counts PENALTY_M. The score is the worst member's error (its mean over
the paths), plus a penalty when the design is slower than the task's
min_speed."""
import concurrent.futures
import json
import math
import os
import subprocess

import numpy as np
import yaml

from prismbot import share
from prismbot.bags.model_file import write_model
from prismbot.fitting.gaussian_fit import Cell, table_model
from prismbot.plant.plant_from_placement import (ASSUMPTIONS, PlacementModel, ThesisTable,
                                                 plant_document)

PENALTY_M = 0.02  # m: a lap not completed counts as this RMS (beyond any tracked one)
SPEED_PENALTY = 1.0  # score per m/s short of min_speed (m of error per m/s)
STEPS_PER_CELL = 20  # n of a predicted cell: a default collection's


def members(task):
    """The assumptions of each member: the nominal (every factor 1), then the
    drawn ones (uniform in the task's ranges, its seed)."""
    a = task["assumptions"]
    rng = np.random.default_rng(a["seed"])
    out = [{name: 1.0 for name in ASSUMPTIONS}]
    for _ in range(a["members"] - 1):
        out.append({name: float(rng.uniform(*a[name])) for name in ASSUMPTIONS})
    return out


def robot_doc(name, motors, pwm_max=30000):
    """A robot file (prismbot-robot/1) for motors [{position, axis, like}]:
    two motors on the Prism firmware (M4 and M1, as the thesis robot), more
    on the stock firmware (M1..Mn)."""
    outputs = ["M4", "M1"] if len(motors) == 2 else ["M%d" % (i + 1) for i in range(len(motors))]
    return {"format": "prismbot-robot/1", "name": name,
            "firmware": "prism" if len(motors) == 2 else "stock", "pwm_max": pwm_max,
            "motors": [{"name": "m%d" % i, "output": outputs[i],
                        "position": [round(float(m["position"][0]), 6),
                                     round(float(m["position"][1]), 6)],
                        "axis": [round(float(m["axis"][0]), 6), round(float(m["axis"][1]), 6)],
                        "like": m["like"]} for i, m in enumerate(motors)]}


def reference():
    """The thesis robot's plant and description: what every prediction starts from."""
    with open(share.config("plant_default.yaml")) as f:
        base = yaml.safe_load(f)
    with open(share.config(os.path.join("robots", "prism_thesis.yaml"))) as f:
        thesis = yaml.safe_load(f)
    return base, thesis


def predict(robot, assumptions, base, thesis):
    """(plant document, the PlacementModel) of a robot under assumptions."""
    model = PlacementModel(ThesisTable(base), thesis, robot, assumptions)
    return plant_document(base, model, robot, None), model


def tightest_turns(model, min_travel=0.002):
    """m: the smallest radius of the predicted steps that turn left and right
    (travel over turn, of the steps that travel at least min_travel); inf
    where none turns that way."""
    left = right = math.inf
    for _, mean, _ in model.table():
        travel = math.hypot(mean[0], mean[1])
        if travel < min_travel or abs(mean[2]) < 1e-6:
            continue
        r = travel / abs(mean[2])
        if mean[2] > 0:
            left = min(left, r)
        else:
            right = min(right, r)
    return left, right


def model_doc(model, dt, name):
    """The member's own table as a Gaussian table model (prismbot-model/1)."""
    cells = []
    for pwm, mean, std in model.table():
        cells.append(Cell(int(pwm[0]), int(pwm[1]), STEPS_PER_CELL, np.asarray(mean),
                          np.asarray(std), None if len(pwm) == 2 else tuple(int(u) for u in pwm)))
    sources = [{"bag": "predicted: %s" % name, "command_topic": "/%s/cmd" % name,
                "pose_topic": "/%s/pose" % name}]
    return table_model(cells, dt, sources)


def params_for(motors, regime):
    """The MDP's shipped parameters for a robot of this many motors and regime."""
    if regime == 0:
        return share.config("mdp_any_robot.yaml")
    return share.config("mdp_step_any_robot.yaml" if motors == 2 else "mdp_step_many_motors.yaml")


def path_args(path, task):
    """prismbot_eval's options for a task path in the task's regime and seeds."""
    args = ["--command-period", "%g" % task["regime"], "--start-facing", "travel",
            "--seeds", str(task["seeds"]), "--json"]
    if path["figure8"] is not None:
        return args + ["--figure8-size", "%g" % path["figure8"][0], "%g" % path["figure8"][1]]
    return args + ["--path", path["path"]]


def eval_args(path, plant, model, params, task, solve=True):
    return (["--controller", "mdp", "--plant", plant, "--model", model, "--params", params] +
            path_args(path, task) + ([] if solve else ["--no-solve"]))


def path_figures(batch, why, seeds):
    """One path's figures from prismbot_eval's batch (None: it could not run,
    `why`): the RMS cross-track over the seeds, a lap not completed counted as
    PENALTY_M; the mean speed; the laps completed of `seeds`."""
    if batch is None:
        return {"rms_m": PENALTY_M, "speed_mps": 0.0, "completed": 0, "of": seeds,
                "failed": why}
    per = batch["per_seed"]
    rms = [s["rms_cross_track_m"] if s["completed"] else PENALTY_M for s in per]
    return {"rms_m": float(np.mean(rms)), "speed_mps": batch["mean"]["mean_speed_mps"],
            "completed": sum(1 for s in per if s["completed"]), "of": len(per)}


def run_eval(binary, args):
    """prismbot_eval's first batch, or the reason it could not run (a plant the
    solver cannot make)."""
    env = dict(os.environ, PRISMBOT_EVAL_THREADS="1")
    r = subprocess.run([binary] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, env=env)
    if r.returncode != 0:
        return None, (r.stderr.strip().splitlines() or ["exit %d" % r.returncode])[-1]
    return json.loads(r.stdout)["runs"][0], None


def solve_plant(solver, plant):
    """Solves the plant into the solver's cache, so that every path's run
    after finds it; None when it reproduces its table, else the solver's
    last word (a plant solved short of its criterion still runs: what it
    missed is noted in the design's result)."""
    r = subprocess.run([solver, plant], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    if r.returncode == 0:
        return None
    return (r.stdout.strip().splitlines() or ["exit %d" % r.returncode])[-1].strip()


def evaluate(robot, task, folder, binary, jobs=2, refs=None, solve=True):
    """Every member on every path: the design's figures (SI units) and score.
    solve False: each member runs unsolved (prismbot_eval --no-solve: its
    predicted table with the noise's analytic correction), seconds instead of
    a solve of up to minutes for three or four motors: the search's look,
    confirmed on solved plants for the designs it ranks best."""
    base, thesis = refs or reference()
    os.makedirs(folder, exist_ok=True)
    runs = []
    turns = None
    for i, assume in enumerate(members(task)):
        doc, model = predict(robot, assume, base, thesis)
        if i == 0:
            turns = tightest_turns(model)
        plant = os.path.join(folder, "plant_member%d.yaml" % i)
        with open(plant, "w") as f:
            yaml.safe_dump(doc, f, sort_keys=False)
        mfile = os.path.join(folder, "model_member%d.yaml" % i)
        write_model(mfile, model_doc(model, base["table"]["dt"], robot["name"]))
        params = params_for(len(robot["motors"]), task["regime"])
        for path in task["paths"]:
            runs.append((i, path["name"], eval_args(path, plant, mfile, params, task, solve)))
    # Each member's plant solved once (the solver's cache serves every path's
    # run after), the members at once; one the solver cannot make fails its runs.
    solver = os.path.join(os.path.dirname(binary), "prismbot_solve_plant")
    plants = sorted({r[2][r[2].index("--plant") + 1] for r in runs})
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        notes = ([n for n in pool.map(lambda f: solve_plant(solver, f), plants) if n]
                 if solve else [])
        done = list(pool.map(lambda r: run_eval(binary, r[2]), runs))
    per = {}
    failure = None
    for (i, name, _), (batch, why) in zip(runs, done):
        if batch is None:
            failure = failure or why
        per.setdefault(i, {})[name] = path_figures(batch, why, task["seeds"])
    member_error = {i: float(np.mean([p["rms_m"] for p in paths.values()]))
                    for i, paths in per.items()}
    member_speed = {i: float(np.mean([p["speed_mps"] for p in paths.values()]))
                    for i, paths in per.items()}
    worst = max(member_error.values())
    slowest = min(member_speed.values())
    score = worst + SPEED_PENALTY * max(0.0, task["min_speed"] - slowest)
    return {"score": score, "worst_error_m": worst,
            "mean_error_m": float(np.mean(list(member_error.values()))),
            "worst_member": max(member_error, key=member_error.get),
            "nominal_error_m": member_error[0], "speed_mps": member_speed[0],
            "slowest_speed_mps": slowest,
            "completed": all(p["completed"] == p["of"] for m in per.values() for p in m.values()),
            "tightest_turn_m": list(turns), "per_member": {str(k): v for k, v in per.items()},
            "failed": failure, "solver_notes": notes}
