"""Which Prism bot to build: searches motor placements for a task file
(config/design/*.yaml: the paths the robot must follow, the regime, the
design space of 2 to 4 motors, their positions within the body's outline,
spin axes and motor kinds, and the ranges of plant_from_placement's
assumptions). Each proposed placement is scored by the controller it would
really get (prismbot.design.score: the MDP on each predicted member's table,
in the simulator, solves charged; the worst member's error, penalised below
the task's speed). The optimiser is Optuna's TPE (Debian's python3-optuna):
the space is conditional (a third motor's position exists only for three
motors), mixed (counts and kinds with positions and angles), and each
evaluation costs seconds, which TPE spends where good designs were; its study
lives in an SQLite file, so a run that stops resumes where it was, and
--budget bounds the minutes of each run. --sampler random draws the same
space uniformly (the comparison the search must beat). Writes to --out: the
study, a ranked table (ranked.md), and per best design its robot file,
predicted plant and a drawing of the body with its motors and spin axes,
and the Pareto plot over error, speed and tightest turn (pareto.png).
Offline: no ROS master."""
import argparse
import math
import os
import shutil
import sys
import time

import yaml

from prismbot import built
from prismbot.design.drawing import draw_robot, pareto_front, plot_pareto
from prismbot.design.score import PENALTY_M, evaluate, predict, reference, robot_doc
from prismbot.design.task import TaskError, axis_of, load_task, too_close


def suggest(trial, design):
    """A placement from the trial: motor count, then per motor position, axis, kind."""
    lo, hi = design["motors"]
    n = trial.suggest_int("motors", lo, hi)
    motors = []
    # Each motor's disc inside the outline: its centre motor_radius in from the edge.
    hx = design["half_length"] - design["motor_radius"]
    hy = design["half_width"] - design["motor_radius"]
    for i in range(n):
        x = trial.suggest_float("x%d" % i, -hx, hx)
        y = trial.suggest_float("y%d" % i, -hy, hy)
        angle = trial.suggest_float("axis%d" % i, -math.pi, math.pi)
        like = trial.suggest_categorical("like%d" % i, list(design["kinds"]))
        motors.append({"position": [x, y], "axis": axis_of(angle), "like": like})
    return motors


def study_for(out, task, sampler, seed):
    import warnings

    import optuna
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    # TPE's multivariate and group options are marked experimental (Optuna 3.1).
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)
    samplers = {"tpe": lambda: optuna.samplers.TPESampler(seed=seed, multivariate=True,
                                                          group=True, n_startup_trials=8),
                "random": lambda: optuna.samplers.RandomSampler(seed=seed)}
    storage = "sqlite:///" + os.path.abspath(os.path.join(out, "study.db"))
    return optuna.create_study(study_name="%s-%s-%d" % (task["name"], sampler, seed),
                               storage=storage, direction="minimize", load_if_exists=True,
                               sampler=samplers[sampler]())


def search(task, out, budget_min, sampler, seed, jobs, binary, trials=None, log=print):
    """Runs the study for budget_min minutes (or `trials` trials); returns it."""
    import optuna
    study = study_for(out, task, sampler, seed)
    refs = reference()
    started = time.time()

    def objective(trial):
        motors = suggest(trial, task["design"])
        close = too_close(motors, task["design"]["min_spacing"])
        if close is not None:
            # Not a robot one can build: pruned, not scored (TPE learns the region).
            raise optuna.TrialPruned("motors %d and %d closer than min_spacing" % close)
        robot = robot_doc("design_%d" % trial.number, motors)
        r = evaluate(robot, task, os.path.join(out, "trials", str(trial.number)), binary, jobs,
                     refs, solve=False)
        trial.set_user_attr("robot", robot)
        trial.set_user_attr("result", r)
        return r["score"]

    def progress(study, trial):
        if "result" not in trial.user_attrs:
            log("design_robot: trial %d pruned: motors closer than min_spacing" % trial.number)
            return
        r = trial.user_attrs["result"]
        best = study.best_trial
        log("design_robot: trial %d (%d motors): worst member %.2f mm, %.1f mm/s%s; best so far "
            "trial %d, %.2f mm; %.1f of %s min" % (
                trial.number, trial.params.get("motors", 0), 1e3 * r.get("worst_error_m", 0),
                1e3 * r.get("speed_mps", 0), "" if r.get("completed") else " (laps not completed)",
                best.number, 1e3 * best.value, (time.time() - started) / 60.0,
                "%g" % budget_min if budget_min else "-"))

    study.optimize(objective, n_trials=trials, timeout=60.0 * budget_min if budget_min else None,
                   callbacks=[progress], catch=(RuntimeError, ValueError))
    return study


def ranked_rows(study, top):
    done = [t for t in study.trials if t.value is not None and "result" in t.user_attrs]
    return sorted(done, key=lambda t: t.value)[:top], done


def fmt_turn(r):
    return "/".join("%.0f" % (1e3 * v) if math.isfinite(v) else "-" for v in r["tightest_turn_m"])


def row_text(label, r, paths, searched=None):
    per = r["per_member"][str(r["worst_member"])]
    if r.get("solver_notes"):
        label += " (a member solved short of its criterion)"
    return "| %s | %s | %.2f | %.2f | %.2f | %.1f | %s | %s | %s |" % (
        label, "%.2f" % (1e3 * searched) if searched is not None else "-",
        1e3 * r["worst_error_m"], 1e3 * r["mean_error_m"], 1e3 * r["nominal_error_m"],
        1e3 * r["speed_mps"], fmt_turn(r), "yes" if r["completed"] else "**no**",
        " | ".join("%.2f" % (1e3 * per[p["name"]]["rms_m"]) for p in paths))


def search_best(done):
    """The study's best trial as the search saw it (unsolved members), a line."""
    if not done:
        return ""
    b = min(done, key=lambda t: t.value)
    r = b.user_attrs["result"]
    return ("The search's best: trial %d (%d motors), score %.2f mm, worst member %.2f mm, "
            "speed %.1f mm/s nominal, %.1f slowest member.\n\n" % (
                b.number, len(b.user_attrs["robot"]["motors"]), 1e3 * b.value,
                1e3 * r["worst_error_m"], 1e3 * r["speed_mps"], 1e3 * r["slowest_speed_mps"]))


def write_outputs(study, task, out, top, references, binary, jobs, log=print):
    """The search's best `top` designs confirmed on solved plants, ranked by
    that, with their files; the references scored the same way; the Pareto
    plot of every design (the search's figures); ranked.md."""
    best, done = ranked_rows(study, top)
    paths = task["paths"]
    head = ("| design | search: worst member, unsolved (mm) | worst member (mm) | mean of members "
            "(mm) | nominal (mm) | speed (mm/s) | tightest turn left/right (mm) | every lap | " +
            " | ".join("worst member on %s (mm)" % p["name"] for p in paths) + " |")
    lines = [head, "|" + "---|" * (8 + len(paths))]
    base, thesis = reference()
    confirmed = []
    for t in best:
        r = evaluate(t.user_attrs["robot"], task, os.path.join(out, "confirm", str(t.number)),
                     binary, jobs, (base, thesis), solve=True)
        log("design_robot: trial %d confirmed on solved plants: worst member %.2f mm (search "
            "%.2f mm)" % (t.number, 1e3 * r["worst_error_m"],
                         1e3 * t.user_attrs["result"]["worst_error_m"]))
        confirmed.append((t, r))
    confirmed.sort(key=lambda tr: tr[1]["score"])
    # The study's best now (a resumed study's ranking replaces the last run's).
    shutil.rmtree(os.path.join(out, "best"), ignore_errors=True)
    for rank, (t, r) in enumerate(confirmed, 1):
        folder = os.path.join(out, "best", "%d_trial%d" % (rank, t.number))
        os.makedirs(folder, exist_ok=True)
        robot = t.user_attrs["robot"]
        with open(os.path.join(folder, "robot.yaml"), "w") as f:
            yaml.safe_dump(robot, f, sort_keys=False, default_flow_style=None)
        doc, _ = predict(robot, None, base, thesis)
        with open(os.path.join(folder, "plant.yaml"), "w") as f:
            yaml.safe_dump(doc, f, sort_keys=False, default_flow_style=None, width=100)
        draw_robot(robot, os.path.join(folder, "drawing.png"), task["design"],
                   "rank %d (trial %d): worst member %.2f mm" % (rank, t.number,
                                                                1e3 * r["worst_error_m"]))
        lines.append(row_text("%d. trial %d (%d motors)" % (rank, t.number, len(robot["motors"])),
                              r, paths, t.user_attrs["result"]["worst_error_m"]))
    for name, path in references:
        with open(path) as f:
            robot = yaml.safe_load(f)
        r = evaluate(robot, task, os.path.join(out, "references", name), binary, jobs,
                     (base, thesis), solve=True)
        lines.append(row_text("%s (%d motors)" % (name, len(robot["motors"])), r, paths))
        log("design_robot: reference %s: worst member %.2f mm" % (name, 1e3 * r["worst_error_m"]))
    front = pareto_front([t.user_attrs["result"] for t in done])
    plot_pareto([t.user_attrs["result"] for t in done], front, os.path.join(out, "pareto.png"),
                task["name"])
    pruned = sum(1 for t in study.trials if t.state.name == "PRUNED")
    text = ("Task %s: %d designs evaluated and %d pruned (%s), searched on unsolved predicted "
            "plants, the best %d confirmed on solved ones; errors: RMS cross-track, each "
            "member's mean over the paths, a lap not completed counted as %g mm; speed: the "
            "nominal member's mean over the paths.\n\n" % (
                task["name"], len(done), pruned, study.study_name, len(best), 1e3 * PENALTY_M)
            + search_best(done) + "\n".join(lines) + "\n")
    with open(os.path.join(out, "ranked.md"), "w") as f:
        f.write(text)
    return text


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("task", help="the task file (config/design/*.yaml)")
    p.add_argument("--out", default="output/design", help="folder for the study and results")
    p.add_argument("--budget", type=float, default=20.0, help="minutes of this run [20]")
    p.add_argument("--trials", type=int,
                   help="stop after this many trials of this run instead (0: none, the study's "
                   "results written again, e.g. with --reference)")
    p.add_argument("--sampler", choices=("tpe", "random"), default="tpe")
    p.add_argument("--seed", type=int, default=1, help="the sampler's seed [1]")
    p.add_argument("--jobs", type=int, default=2, help="evaluations at once [2]")
    p.add_argument("--top", type=int, default=5, help="designs written out [5]")
    p.add_argument("--reference", action="append", default=[], metavar="ROBOT_FILE",
                   help="also score this robot file in the table (repeatable)")
    p.add_argument("--eval", help="the prismbot_eval binary [the built one]")
    a = p.parse_args(argv)
    try:
        task = load_task(a.task)
    except TaskError as e:
        sys.exit("design_robot: %s" % e)
    if not (a.budget > 0 or a.trials is not None):
        p.error("--budget must be positive (or give --trials)")
    if a.trials is not None and a.trials < 0:
        p.error("--trials must be >= 0")
    for r in a.reference:
        if not os.path.exists(r):
            p.error("--reference: no such file %s" % r)
    binary = a.eval or built.program("prismbot_eval", "design_robot")
    os.makedirs(a.out, exist_ok=True)
    def log(m):
        print(m, file=sys.stderr, flush=True)
    if a.trials == 0:  # no new trials: the study's results written again
        study = study_for(a.out, task, a.sampler, a.seed)
        if not study.trials:
            sys.exit("design_robot: --trials 0: no study in %s to write out" % a.out)
    else:
        study = search(task, a.out, None if a.trials else a.budget, a.sampler, a.seed, a.jobs,
                       binary, a.trials, log)
    refs = [(os.path.splitext(os.path.basename(r))[0], r) for r in a.reference]
    print(write_outputs(study, task, a.out, a.top, refs, binary, a.jobs, log))
    return 0


if __name__ == "__main__":
    sys.exit(main())
