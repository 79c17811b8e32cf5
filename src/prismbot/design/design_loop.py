"""The loop a lab runs once a searched design is folded, rehearsed in
simulation on the design's predicted plant: the design's collection plan
(prismbot.design.collection_plan: at most about 5 minutes of robot time),
collected (prismbot_sim_collect), fitted (scripts/fit_models: the Gaussian
table a real collection would give), and the MDP on the fitted table driven
on every task path, beside what the search promised: the MDP on the
predicted table on the same plant (design_robot's nominal member, solved).
On the folded robot the same plan goes through collect.launch and the
fitted model replaces the prediction. Prints a markdown table and writes
loop.json. Offline: no ROS master."""
import argparse
import json
import os
import subprocess
import sys

import numpy as np
import yaml

from prismbot import built
from prismbot.bags.bag_steps import read_bags
from prismbot.bags.model_file import write_model
from prismbot.design.collection_plan import plan, sim_options
from prismbot.design.score import (eval_args, model_doc, params_for, path_args, path_figures,
                                   predict, reference, run_eval, solve_plant)
from prismbot.design.task import TaskError, load_task
from prismbot.fitting.fit_models import fit_models
from prismbot.plant.sim_collect import collect

BAR = 0.25  # the fitted MDP's error within this fraction of the promised one (issue 38)


def tune_baseline(binary, plant, task, out, tune_seeds):
    """The differential drive tuned on the plant over every assignment of its
    motors to the two sides (prismbot_tune_diff_drive --assignments, on the
    figure-8), its gains file; None when no assignment completes."""
    tune = os.path.join(os.path.dirname(binary), "prismbot_tune_diff_drive")
    gains = os.path.join(out, "baseline_gains.yaml")
    # From the shipped gains of the regime (the tool's default --params).
    r = subprocess.run([tune, "--plant", plant, "--command-period", "%g" % task["regime"],
                        "--assignments", "--start-facing", "travel", "--seeds", str(tune_seeds),
                        "--write", gains], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
    return gains if r.returncode == 0 and os.path.exists(gains) else None


def run_loop(design, task, out, binary, sim_collect, seed=1, log=print, baseline_seeds=0):
    """The loop on design (a folder design_robot wrote: robot.yaml, plant.yaml)
    for the task; returns its figures (SI units). baseline_seeds > 0: also
    the differential drive tuned on the plant over every motor assignment
    on that many tuning seeds (minutes for three or four motors)."""
    with open(os.path.join(design, "robot.yaml")) as f:
        robot = yaml.safe_load(f)
    plant = os.path.join(design, "plant.yaml")
    motors = len(robot["motors"])
    os.makedirs(out, exist_ok=True)
    base, thesis = reference()
    # The promise: the nominal prediction's own table (what design_robot scored).
    _, model = predict(robot, None, base, thesis)
    promised_model = os.path.join(out, "predicted_table.yaml")
    write_model(promised_model, model_doc(model, base["table"]["dt"], robot["name"]))
    note = solve_plant(os.path.join(os.path.dirname(binary), "prismbot_solve_plant"), plant)
    if note:
        log("design_loop: the plant solver: %s" % note)
    levels, repeats = plan(motors)
    bag = os.path.join(out, "collect.bag")
    log("design_loop: collecting %s: %d motors, levels %s, %d steps a command"
        % (plant, motors, ",".join(str(v) for v in levels), repeats))
    collect(sim_collect, plant, bag, seed, sim_options(motors))
    report = []  # fit_models logs its report (models/fit_report.txt) whole
    run = read_bags([bag])  # read once: for the fit and for its robot time
    fit_models([bag], os.path.join(out, "models"), plots=False, reference=plant,
               log=report.append, run=run)
    fit_text = "\n".join(report)
    minutes = run.command_seconds() / 60.0
    fitted_model = os.path.join(out, "models", "gaussian_table.yaml")
    params = params_for(motors, task["regime"])
    gains = None
    if baseline_seeds > 0:
        log("design_loop: tuning the differential drive on every motor assignment")
        gains = tune_baseline(binary, plant, task, out, baseline_seeds)
        if gains is None:
            log("design_loop: no assignment of motors to sides completes the tuning path")
    rows = []
    for path in task["paths"]:
        row = {"path": path["name"]}
        runs = [("promised", eval_args(path, plant, promised_model, params, task)),
                ("fitted", eval_args(path, plant, fitted_model, params, task))]
        if gains is not None:
            runs.append(("baseline", ["--plant", plant, "--params", gains] +
                         path_args(path, task)))
        for key, args in runs:
            row[key] = path_figures(*run_eval(binary, args), task["seeds"])
        rows.append(row)
        log("design_loop: %s: promised %.2f mm, fitted %.2f mm"
            % (path["name"], 1e3 * row["promised"]["rms_m"], 1e3 * row["fitted"]["rms_m"]))
    promised = float(np.mean([r["promised"]["rms_m"] for r in rows]))
    fitted = float(np.mean([r["fitted"]["rms_m"] for r in rows]))
    result = {"design": design, "robot": robot["name"], "motors": motors,
              "collection": {"levels": list(levels), "repeats": repeats, "minutes": minutes,
                             "seed": seed},
              "fit_reproduces": any(line.startswith("REPRODUCES")
                                    for line in fit_text.splitlines()), "paths": rows,
              "promised_m": promised, "fitted_m": fitted, "ratio": fitted / promised - 1.0,
              "within_bar": abs(fitted / promised - 1.0) <= BAR, "solver_note": note,
              "baseline": None if gains is None else float(np.mean(
                  [r["baseline"]["rms_m"] for r in rows])),
              "baseline_tuned": baseline_seeds > 0}
    with open(os.path.join(out, "loop.json"), "w") as f:
        json.dump(result, f, indent=1)
    return result


def render(r):
    lines = ["Design %s (%d motors): collected %.1f min of robot time (levels %s, %d steps a "
             "command), fitted: the table %s its plant's." % (
                 r["robot"], r["motors"], r["collection"]["minutes"],
                 ",".join(str(v) for v in r["collection"]["levels"]),
                 r["collection"]["repeats"],
                 "reproduces" if r["fit_reproduces"] else "does not reproduce"), "",
             "| path | promised: MDP on the predicted table (mm) | fitted: MDP on the collected "
             "table (mm) | fitted / promised - 1 | speed, promised / fitted (mm/s) | laps, "
             "promised / fitted |", "|---|---|---|---|---|---|"]
    for row in r["paths"]:
        p, q = row["promised"], row["fitted"]
        lines.append("| %s | %.2f | %.2f | %+.0f %% | %.1f / %.1f | %d / %d of %d |" % (
            row["path"], 1e3 * p["rms_m"], 1e3 * q["rms_m"],
            100 * (q["rms_m"] / p["rms_m"] - 1), 1e3 * p["speed_mps"], 1e3 * q["speed_mps"],
            p["completed"], q["completed"], p["of"]))
    lines.append("| mean over the paths | %.2f | %.2f | %+.0f %% | | |" % (
        1e3 * r["promised_m"], 1e3 * r["fitted_m"], 100 * r["ratio"]))
    lines += ["", "Within %d %% of the promise: %s." % (100 * BAR,
                                                        "yes" if r["within_bar"] else "**no**")]
    if r["baseline_tuned"]:
        if r["baseline"] is None:
            lines += ["", "The differential drive: no assignment of the motors to the two "
                      "sides completes the tuning path."]
        else:
            lines += ["", "The differential drive tuned on the plant over every motor "
                      "assignment: " + ", ".join(
                          "%s %.2f mm at %.1f mm/s (%d of %d laps)" % (
                              row["path"], 1e3 * row["baseline"]["rms_m"],
                              1e3 * row["baseline"]["speed_mps"], row["baseline"]["completed"],
                              row["baseline"]["of"]) for row in r["paths"])
                      + "; mean %.2f mm." % (1e3 * r["baseline"])]
    return "\n".join(lines) + "\n"


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("design", help="a design's folder (design_robot's best/<rank>_trial<N>)")
    p.add_argument("task", help="the task file the design was searched for")
    p.add_argument("--out", help="folder for the collection, the models and loop.json "
                   "[DESIGN/loop]")
    p.add_argument("--seed", type=int, default=1, help="the collection's seed [1]")
    p.add_argument("--baseline", type=int, default=0, metavar="TUNE_SEEDS",
                   help="also tune the differential drive on the plant over every motor "
                   "assignment on this many tuning seeds, and run it on every path (minutes "
                   "for three or four motors) [0: not]")
    p.add_argument("--eval", help="the prismbot_eval binary [the built one]")
    p.add_argument("--sim-collect", help="the prismbot_sim_collect binary [the built one]")
    a = p.parse_args(argv)
    for name in ("robot.yaml", "plant.yaml"):
        if not os.path.exists(os.path.join(a.design, name)):
            p.error("%s has no %s: give a folder design_robot wrote (best/<rank>_trial<N>)"
                    % (a.design, name))
    try:
        task = load_task(a.task)
    except TaskError as e:
        sys.exit("design_loop: %s" % e)
    binary = a.eval or built.program("prismbot_eval", "design_loop")
    sim = a.sim_collect or built.program("prismbot_sim_collect", "design_loop")

    def log(m):
        print(m, file=sys.stderr, flush=True)
    try:
        r = run_loop(a.design, task, a.out or os.path.join(a.design, "loop"), binary, sim,
                     a.seed, log, a.baseline)
    except (RuntimeError, ValueError) as e:
        sys.exit("design_loop: %s" % e)
    sys.stdout.write(render(r))
    return 0


if __name__ == "__main__":
    sys.exit(main())
