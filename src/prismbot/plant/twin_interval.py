"""A twin's closed-loop interval: how far a controller's error on the robot
may lie from its error on the twin, given what the collection left
uncertain. Draws member twins within the fit's own uncertainty (each table
mean and spread moved by a draw of its standard error, the joint fit's posterior over
the correlation time, delays, drain and lurch drawn as the file gives it),
runs the controller on the twin and on every member (prismbot_eval, the same
seeds), and writes the interval: the members' mean +- 2 sd. With --robot (a
simulated robot: the hidden plant of a recovery test) it also runs the
controller there and says whether the robot lies inside. Offline: no ROS
master."""
import argparse
import json
import math
import os
import sys
import tempfile

import numpy as np
import yaml

from prismbot import built
from prismbot.plant.joint_fit import apply

MEMBERS = 20  # member twins: the interval's sd to about a sixth of itself
SEEDS = 50  # evaluation seeds, the same on every plant


def draw_member(doc, rng):
    """One member twin: the twin's document with its table's means and
    spreads and its posterior's parameters drawn within their uncertainty. A
    mean's standard error is std / sqrt(n); a Gaussian spread's is std /
    sqrt(2 n), so the mean's over sqrt(2), read from the same file. A file
    without the fit's uncertainty is refused by name."""
    ident = doc.get("identified") or {}
    if "table_standard_error" not in ident:
        raise ValueError("the plant file has no identified.table_standard_error: not a twin "
                         "fit_plant wrote")
    se = {(c["left"], c["right"]): np.asarray(c["mean"], float)
          for c in ident["table_standard_error"]}
    member = dict(doc)
    member["table"] = dict(doc["table"])
    cells = []
    for c in doc["table"]["cells"]:
        c = dict(c)
        e = se[(c["left"], c["right"])]
        c["mean"] = [float(v) for v in np.asarray(c["mean"], float) + rng.normal(0.0, e)]
        c["std"] = [float(v) for v in np.maximum(
            np.asarray(c["std"], float) + rng.normal(0.0, e / math.sqrt(2.0)), 0.0)]
        cells.append(c)
    member["table"]["cells"] = cells
    post = ident.get("posterior")
    if post:
        x = rng.multivariate_normal(post["mean"], post["covariance"])
        values = {name: (math.exp(v) if space == "log" else float(v))
                  for name, space, v in zip(post["parameters"], post["space"], x)}
        # A draw outside what a plant can be (a negative delay or drain)
        # is the posterior's Gaussian tail: held at the edge.
        for name in ("onset", "stop", "drain", "lurch_depth"):
            if name in values:
                values[name] = max(values[name], 0.0)
        if ("onset" in values) != ("stop" in values):
            raise ValueError("the posterior has one of onset and stop: both or neither")
        if "lurch_period" in values and "lurch_depth" not in values:
            values["lurch_depth"] = doc["lurch"]["depth"]
        member = apply(member, values)
    return member


def evaluate_args(args):
    """prismbot_eval's options for the controller under test."""
    out = ["--controller", args.controller, "--seeds", str(args.seeds), "--first-seed",
           str(args.first_seed), "--command-period", "%g" % args.command_period]
    if args.params:
        out += ["--params", args.params]
    if args.model:
        out += ["--model", args.model]
    return out


def rms(evaluate, plant, options):
    """The controller's mean RMS cross-track error on a plant (m)."""
    return built.first_batch(evaluate, ["--plant", plant] + options)["mean"]["rms_cross_track_m"]


def interval(twin, options, members=MEMBERS, seed=1, folder=None, robot=None, log=None):
    """The controller (prismbot_eval `options`) on the twin file and on
    `members` member twins: {"twin", "members", "mean", "sd", "low", "high"}
    (m), and with a robot plant file also "robot" and "inside"."""
    with open(twin) as f:
        doc = yaml.safe_load(f)
    evaluate = built.program("prismbot_eval", "twin_interval")
    folder = folder or tempfile.mkdtemp(prefix="twin_interval_")
    rng = np.random.default_rng(seed)
    out = {"twin": rms(evaluate, twin, options), "members": []}
    stem = os.path.splitext(os.path.basename(twin))[0]
    for k in range(members):
        path = os.path.join(folder, "%s_member_%d.yaml" % (stem, k + 1))
        with open(path, "w") as f:
            yaml.safe_dump(draw_member(doc, rng), f)
        out["members"].append(rms(evaluate, path, options))
        os.remove(path)
        if log:
            log("member %d of %d: %.3f mm" % (k + 1, members, out["members"][-1] * 1e3))
    m = np.asarray(out["members"])
    out["mean"] = float(m.mean())
    out["sd"] = float(m.std(ddof=1)) if len(m) > 1 else 0.0
    out["low"], out["high"] = out["mean"] - 2 * out["sd"], out["mean"] + 2 * out["sd"]
    if robot:
        out["robot"] = rms(evaluate, robot, options)
        out["inside"] = bool(out["low"] <= out["robot"] <= out["high"])
    return out


def describe(r):
    line = ("twin %.3f mm; members %.3f +- %.3f mm (interval %.3f-%.3f, %+.1f %% of the twin)"
            % (r["twin"] * 1e3, r["mean"] * 1e3, r["sd"] * 1e3, r["low"] * 1e3,
               r["high"] * 1e3, 100 * 2 * r["sd"] / r["twin"]))
    if "robot" in r:
        line += "; robot %.3f mm, %s" % (r["robot"] * 1e3,
                                         "inside" if r["inside"] else "OUTSIDE")
    return line


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("twin", help="the twin: a plant file fit_plant wrote")
    p.add_argument("--controller", default="diff_drive", help="diff_drive or mdp [diff_drive]")
    p.add_argument("--params", help="the controller's parameters (YAML), e.g. gains "
                   "prismbot_tune_diff_drive wrote on the twin [the controller's default]")
    p.add_argument("--model", help="the MDP's learned model")
    p.add_argument("--command-period", type=float, default=0.0,
                   help="s; 0: a command at every pose [0]")
    p.add_argument("--seeds", type=int, default=SEEDS, help="evaluation seeds [%d]" % SEEDS)
    p.add_argument("--first-seed", type=int, default=1, help="the first seed [1]")
    p.add_argument("--members", type=int, default=MEMBERS,
                   help="member twins drawn [%d]" % MEMBERS)
    p.add_argument("--draw-seed", type=int, default=1, help="the members' draw [1]")
    p.add_argument("--robot", help="a simulated robot (plant file) to check against")
    p.add_argument("--json", help="write the numbers here")
    args = p.parse_args(argv)
    if args.members < 2:
        p.error("--members: at least 2 (an interval needs a spread)")
    try:
        r = interval(args.twin, evaluate_args(args), args.members, args.draw_seed,
                     robot=args.robot, log=lambda m: print(m, file=sys.stderr, flush=True))
    except (OSError, ValueError, KeyError, yaml.YAMLError) as e:
        sys.exit("twin_interval: %s: %s" % (args.twin, e))
    print(describe(r))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(r, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
