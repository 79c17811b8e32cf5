"""Tuning the MDP controller's weights and discretisation against the tuned
differential drive, on a tuning path and tuning seeds (never the figure-8 or
the evaluation seeds): every candidate of a small grid runs in prismbot_eval,
and the one with the largest margin over the baseline wins. The margin is the
issue's own test: 1 - error / baseline error when at least as fast, or speed /
baseline speed - 1 when at most as wrong; 0.25 beats the baseline by 25 %."""
import argparse
import itertools
import os
import sys
import tempfile

import rospy
from prismbot import share
from prismbot.built import first_batch  # noqa: F401 (mdp_floor takes it from here too)


def margin(candidate, baseline):
    """How far a candidate (rms_cross_track_m, mean_speed_mps) beats the baseline: the larger
    of its error reduction at no lower speed and its speed gain at no higher error; negative
    when it does neither."""
    e, v = candidate
    eb, vb = baseline
    options = []
    if v >= vb:
        options.append(1.0 - e / eb)
    if e <= eb:
        options.append(v / vb - 1.0)
    return max(options) if options else -max(e / eb - 1.0, 1.0 - v / vb)


def named(values):
    """A candidate's fields as `key=value, ...`, sorted."""
    return ", ".join("%s=%s" % kv for kv in sorted(values.items()))


def evaluate(binary, controller, params_file, model, path, seeds, first_seed, command_period):
    args = ["--controller", controller, "--seeds", str(seeds), "--first-seed", str(first_seed),
            "--command-period", str(command_period)]
    if params_file:
        args += ["--params", params_file]
    if model:
        args += ["--model", model]
    if path:
        args += ["--path", path]
    mean = first_batch(binary, args)["mean"]
    return mean["rms_cross_track_m"], mean["mean_speed_mps"]


def candidates(grid):
    """Every combination of a dict of lists, as dicts."""
    keys = sorted(grid)
    for values in itertools.product(*(grid[k] for k in keys)):
        yield dict(zip(keys, values))


def write_params(values, file):
    values = dict(values)
    if "nx" in values:
        values.setdefault("ny", values["nx"])  # a square grid unless told
    with open(file, "w") as f:
        f.write("mdp:\n")
        for k, v in sorted(values.items()):
            f.write("  %s: %s\n" % (k, v))


def tune(binary, model, grid, path, seeds, first_seed, command_period, log=print):
    """Returns (best values, its (error, speed), the baseline's, every row)."""
    baseline = evaluate(binary, "diff_drive", None, None, path, seeds, first_seed, command_period)
    log("baseline diff_drive: %.2f mm at %.2f mm/s" % (baseline[0] * 1e3, baseline[1] * 1e3))
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for values in candidates(grid):
            file = os.path.join(tmp, "mdp.yaml")
            write_params(values, file)
            result = evaluate(binary, "mdp", file, model, path, seeds, first_seed, command_period)
            m = margin(result, baseline)
            rows.append((values, result, m))
            log("%s: %.2f mm at %.2f mm/s, margin %+.2f" % (
                named(values), result[0] * 1e3, result[1] * 1e3, m))
    best = max(rows, key=lambda r: r[2])
    return best[0], best[1], baseline, rows

CONFIG = share.config()


def numbers(text):
    return [float(x) if "." in x or "e" in x else int(x) for x in text.split(",")]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("model", help="the learned model file to plan on")
    p.add_argument("--eval", default="prismbot_eval", help="the prismbot_eval binary")
    p.add_argument("--path", default=os.path.join(CONFIG, "paths",
                                                  "tuning_ellipse.csv"))
    p.add_argument("--seeds", type=int, default=3)
    p.add_argument("--first-seed", type=int, default=101)
    p.add_argument("--command-period", type=float, default=0.0)
    p.add_argument("--w1", type=numbers, default=[300, 600, 1000])
    p.add_argument("--w2", type=numbers, default=[20000, 30000])
    p.add_argument("--cell", type=numbers, default=[0.004])
    p.add_argument("--n", type=numbers, default=[45], help="grid cells per side")
    p.add_argument("--nh", type=numbers, default=[36])
    p.add_argument("--bias-tau", type=numbers, default=[0], help="integral action, s (0: off)")
    args = p.parse_args(rospy.myargv(sys.argv if argv is None else argv)[1:])
    if args.first_seed <= 10:
        sys.exit("tune_mdp: seeds 1-10 are the evaluation's; tune on others (--first-seed 101)")
    grid = {"w1": args.w1, "w2": args.w2, "cell": args.cell, "nx": args.n, "nh": args.nh,
            "bias_tau": args.bias_tau}
    best, result, baseline, _ = tune(args.eval, args.model, grid, args.path, args.seeds,
                                     args.first_seed, args.command_period)
    best["ny"] = best["nx"]
    print("best: %s: %.2f mm at %.2f mm/s (baseline %.2f mm at %.2f mm/s)" % (
        ", ".join("%s: %s" % kv for kv in sorted(best.items())), result[0] * 1e3,
        result[1] * 1e3, baseline[0] * 1e3, baseline[1] * 1e3))


if __name__ == "__main__":
    sys.exit(main())
