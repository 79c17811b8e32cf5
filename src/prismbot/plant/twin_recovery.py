"""Does fit_plant give back the robot it was fitted to? Draws hidden robots
with every effect fit_plant identifies at random (config/twin_recovery.yaml),
collects each the default way with prismbot_sim_collect, identifies it with
fit_plant (the joint fit), and checks each parameter against the truth: its
2-SE interval covers it, or the file says unknown. The table's truth is the
hidden robot at its starting charge as a long collection measures it. Then what a twin is for:
the differential-drive baseline tuned on the twin (prismbot_tune_diff_drive),
its RMS cross-track error on the twin against the same gains on the hidden
robot, on the evaluation seeds, in both regimes (a command at every pose and
one every 0.5 s). Prints a markdown report and writes every draw's numbers as
JSON. Offline: no ROS master."""
import argparse
import contextlib
import copy
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
import yaml

from prismbot import built, share
from prismbot.bags.bag_steps import StepExtractor, read_bags
from prismbot.fitting.gaussian_fit import fit_gaussian_table
from prismbot.plant import fit_plant, sim_collect, twin_interval

PARAMETERS = ("noise_tau", "onset", "stop", "drain", "lurch_period", "lurch_depth",
              "jitter_position", "jitter_yaw", "mocap_latency")
REGIMES = (("every pose", 0.0), ("0.5 s steps", 0.5))


def load_ranges(path):
    with open(path) as f:
        doc = yaml.safe_load(f)
    known = {"table.left_scale", "table.right_scale", "table.spread_scale", "noise.tau",
             "lurch.probability", "lurch.period", "lurch.depth", "latency.command",
             "spin_up.tau", "spin_up.tau_down", "latency.mocap", "battery.probability",
             "battery.capacity", "battery.initial_used", "mocap.position_noise",
             "mocap.yaw_noise"}
    unknown = sorted(set(doc.get("ranges", {})) - known)
    if unknown:
        raise ValueError("%s: unknown range %s (known: %s)" % (path, ", ".join(unknown),
                                                                ", ".join(sorted(known))))
    missing = sorted(known - set(doc.get("ranges", {})))
    if missing:
        raise ValueError("%s: no range for %s" % (path, ", ".join(missing)))
    base = os.path.join(os.path.dirname(path), doc.get("base", "plant_default.yaml"))
    return base, doc["ranges"]


def draw_plant(base, ranges, rng):
    """A hidden robot: the base plant with every effect drawn."""
    with open(base) as f:
        doc = yaml.safe_load(f)

    def u(key):
        lo, hi = ranges[key]
        return float(rng.uniform(lo, hi))
    left, right, spread = u("table.left_scale"), u("table.right_scale"), u("table.spread_scale")
    for c in doc["table"]["cells"]:
        # A side's motor drives its share of the step: weight the two scales by
        # the sides' PWM (equal at 0/0).
        total = c["left"] + c["right"]
        w = c["left"] / total if total else 0.5
        scale = w * left + (1 - w) * right
        c["mean"] = [v * scale for v in c["mean"]]
        c["std"] = [v * spread for v in c["std"]]
    doc["noise"].update(enabled=True, tau=u("noise.tau"))
    doc["latency"].update(enabled=True, command=u("latency.command"), mocap=u("latency.mocap"))
    doc["spin_up"].update(enabled=True, tau=u("spin_up.tau"), tau_down=u("spin_up.tau_down"))
    lurch_on = rng.uniform() < ranges["lurch.probability"]
    doc["lurch"].update(enabled=bool(lurch_on), period=u("lurch.period"), depth=u("lurch.depth"))
    battery_on = rng.uniform() < ranges["battery.probability"]
    doc["battery"].update(enabled=bool(battery_on), capacity=u("battery.capacity"),
                          initial_used=u("battery.initial_used"))
    doc["mocap"].update(position_noise=u("mocap.position_noise"), yaw_noise=u("mocap.yaw_noise"))
    doc["name"] = "hidden"
    return doc


def truth_of(doc):
    """The hidden robot's parameters in fit_plant's terms (None: the effect is off)."""
    lat, spin = doc["latency"]["command"], doc["spin_up"]
    lurch = doc["lurch"]
    return {"noise_tau": doc["noise"]["tau"], "onset": lat + spin["tau"],
            "stop": lat + spin["tau_down"], "drain": fit_plant.drain_of(doc["battery"]),
            "lurch_period": lurch["period"] if lurch["enabled"] else None,
            "lurch_depth": lurch["depth"] if lurch["enabled"] else None,
            "jitter_position": doc["mocap"]["position_noise"],
            "jitter_yaw": doc["mocap"]["yaw_noise"],
            "mocap_latency": doc["latency"]["mocap"] if doc["latency"]["enabled"] else 0.0}


def verdict(estimate, truth):
    """covered (2-SE interval holds the truth), missed, unknown (the file says
    so), or absent (neither the robot nor the file has the effect)."""
    known = estimate.get("value") is not None
    if truth is None:
        return "absent" if not known else "missed"
    if not known:
        return "unknown"
    return "covered" if abs(estimate["value"] - truth) <= 2 * estimate["standard_error"] \
        else "missed"


def range_holds(estimate, truth):
    """Whether an unknown parameter's stated range holds the truth (None: no truth)."""
    if truth is None:
        return None
    lo, hi = estimate["range"]
    return bool(lo <= truth <= hi)


def doc_table(hidden):
    """The hidden robot's table as its file states it (no uncertainty)."""
    return {(c["left"], c["right"]): (np.asarray(c["mean"], float), np.zeros(3))
            for c in hidden["table"]["cells"]}


def measured_table(hidden, folder, k, repeats):
    """The table the hidden robot gives, as a collection of `repeats` steps per
    pair measures it at its starting charge (its battery off), with the
    means' standard errors. This, not its file's table, is what a fitted
    table means: the plant solver aims the robot at its file's table only to
    within its criterion, and the standing pair's carry-over is the robot's
    delays', which no table sets."""
    doc = copy.deepcopy(hidden)
    doc["battery"]["enabled"] = False
    plant = os.path.join(folder, "hidden_start_charge_%d.yaml" % k)
    with open(plant, "w") as f:
        yaml.safe_dump(doc, f)
    bag = os.path.join(folder, "hidden_long_%d.bag" % k)
    sim_collect.collect(built.program("prismbot_sim_collect", "twin_recovery"), plant, bag,
                        100000 + k, sim_collect.options(repeats=repeats))
    try:
        cells, _ = fit_gaussian_table(StepExtractor(0.5).extract(read_bags([bag])))
    finally:
        os.remove(bag)
    return {(c.left, c.right): (np.asarray(c.mean, float),
                                np.asarray(c.std, float) / np.sqrt(max(c.n, 1))) for c in cells}


def table_coverage(truth, twin):
    """Of the table's means (16 pairs x 3 axes), how many the twin's 2-SE
    intervals cover (the truth's own standard error added), and the misses
    (pair, axis, z)."""
    se = {(c["left"], c["right"]): c["mean"] for c in twin["identified"]["table_standard_error"]}
    got = {(c["left"], c["right"]): c["mean"] for c in twin["table"]["cells"]}
    covered = total = 0
    misses = []
    for k, (mean, truth_se) in truth.items():
        for i in range(3):
            total += 1
            both = math.hypot(se[k][i], truth_se[i])
            z = (got[k][i] - mean[i]) / both if both > 0 else float("inf")
            if abs(z) <= 2:
                covered += 1
            else:
                misses.append([k[0], k[1], "xyz"[i], round(float(z), 2)])
    return covered, total, misses


def closed_loop(folder, hidden, twin, seeds, tune_seeds, attribute=False, members=0):
    """Per regime: the baseline tuned on the twin, its RMS cross-track on the
    twin and on the hidden robot (m). attribute: also on the hidden robot
    with the twin's table (all of the hidden robot's effects, the table the
    collection measured), which splits the gap into the table's sampling
    error and the effects'. members: also the twin's closed-loop interval
    over that many member twins (twin_interval), the robot inside or not."""
    tune = built.program("prismbot_tune_diff_drive", "twin_recovery")
    evaluate = built.program("prismbot_eval", "twin_recovery")
    out = {}
    mixed = None
    if attribute:
        with open(hidden) as f:
            doc = yaml.safe_load(f)
        with open(twin) as f:
            doc["table"] = yaml.safe_load(f)["table"]
        mixed = os.path.join(folder,
                             os.path.basename(hidden).replace("hidden", "hidden_twin_table"))
        with open(mixed, "w") as f:
            yaml.safe_dump(doc, f)
    for name, period in REGIMES:
        gains = os.path.join(folder, "gains_%s_%g.yaml" % (
            os.path.splitext(os.path.basename(twin))[0], period))
        subprocess.run([tune, "--plant", twin, "--command-period", "%g" % period, "--seeds",
                        str(tune_seeds), "--write", gains], check=True,
                       stdout=subprocess.DEVNULL)
        options = ["--params", gains, "--seeds", str(seeds), "--command-period", "%g" % period]
        if members:  # the interval runs the twin and the robot too
            r = twin_interval.interval(twin, options, members, folder=folder, robot=hidden)
            out[name] = {"twin": r["twin"], "hidden": r["robot"],
                         "interval": [r["low"], r["high"]]}
        else:
            out[name] = {"twin": twin_interval.rms(evaluate, twin, options),
                         "hidden": twin_interval.rms(evaluate, hidden, options)}
        if mixed:
            out[name]["hidden_twin_table"] = twin_interval.rms(evaluate, mixed, options)
    return out


def describe_closed_loop(closed):
    """A draw's closed loop in a progress line, one part per regime (mm)."""
    return ["%s twin %.2f / robot %.2f mm%s" % (
        n, c["twin"] * 1e3, c["hidden"] * 1e3,
        " (interval %.2f-%.2f)" % (c["interval"][0] * 1e3, c["interval"][1] * 1e3)
        if "interval" in c else "") for n, c in closed.items()]


def run_draw(k, base, ranges, folder, args, log):
    rng = np.random.default_rng(1000 + k)
    program = built.program("prismbot_sim_collect", "twin_recovery")
    rejected = 0
    while True:
        hidden_doc = draw_plant(base, ranges, rng)
        hidden = os.path.join(folder, "hidden_%d.yaml" % k)
        with open(hidden, "w") as f:
            yaml.safe_dump(hidden_doc, f)
        bag = os.path.join(folder, "collect_%d.bag" % k)
        r = sim_collect.collect(program, hidden, bag, k, sim_collect.options(repeats=args.repeats),
                                check=False)
        if r.returncode == 0:
            break
        rejected += 1  # the plant solver cannot make this robot give its table
        if rejected > 20:
            raise RuntimeError("draw %d: 20 robots in a row the solver rejects: %s"
                               % (k, r.stderr.strip()))
    twin = os.path.join(folder, "twin_%d.yaml" % k)
    fit_args = [bag, "--out", twin] + (["--closed-form"] if args.closed_form else [])
    with open(os.devnull, "w") as devnull, contextlib.redirect_stdout(devnull), \
            contextlib.redirect_stderr(devnull):
        fit_plant.main(fit_args)
    with open(twin) as f:
        twin_doc = yaml.safe_load(f)
    truth = truth_of(hidden_doc)
    est = twin_doc["identified"]["estimates"]
    row = {"draw": k, "rejected": rejected, "truth": truth, "estimates": {
        p: est.get(p, {"value": None}) for p in PARAMETERS}}
    row["verdicts"] = {p: verdict(row["estimates"][p], truth[p]) for p in PARAMETERS}
    row["ranges_hold"] = {p: range_holds(row["estimates"][p], truth[p]) for p in PARAMETERS
                          if "range" in row["estimates"][p]}
    truth_table = (measured_table(hidden_doc, folder, k, args.truth_repeats)
                   if args.truth_repeats > 0 else doc_table(hidden_doc))
    covered, total, misses = table_coverage(truth_table, twin_doc)
    row["table"] = [covered, total]
    row["table_misses"] = misses
    if args.seeds > 0:
        row["closed_loop"] = closed_loop(folder, hidden, twin, args.seeds, args.tune_seeds,
                                         args.attribute, args.members)
    log("draw %d: %s; table %d/%d%s" % (
        k, ", ".join("%s %s" % (p, v) for p, v in row["verdicts"].items()), row["table"][0],
        row["table"][1], "".join("; " + part
                                 for part in describe_closed_loop(row.get("closed_loop", {})))))
    os.remove(bag)
    return row


def report(rows):
    lines = []
    fitted = [r for r in rows if "verdicts" in r]
    if fitted:
        lines += parameter_report(fitted)
    if any("closed_loop" in r for r in rows):
        lines += closed_loop_report(rows)
    rejected = sum(r.get("rejected", 0) for r in rows)
    lines += ["", "%d draws; %d robots the plant solver rejected were drawn again."
              % (len(rows), rejected)]
    return "\n".join(lines)


def parameter_report(rows):
    lines = ["| parameter | covered | missed | unknown (file says so) | absent (none, none said) "
             "| unknown with a range: it holds the truth |", "|---|---|---|---|---|---|"]
    for p in PARAMETERS:
        if not any(p in r["verdicts"] for r in rows):
            continue  # draws from before the parameter was identified
        v = [r["verdicts"].get(p) for r in rows]
        held = [r.get("ranges_hold", {}).get(p) for r in rows]
        held = [h for h in held if h is not None]
        lines.append("| %s | %d | %d | %d | %d | %s |" % (
            p, v.count("covered"), v.count("missed"), v.count("unknown"), v.count("absent"),
            "%d of %d" % (sum(held), len(held)) if held else "-"))
    covered = sum(r["table"][0] for r in rows)
    total = sum(r["table"][1] for r in rows)
    lines.append("| the table's means | %d of %d | %d | 0 | 0 | - |" % (covered, total,
                                                                        total - covered))
    return lines


def closed_loop_report(rows):
    lines = ["", "| regime | twin / robot - 1, mean | worst draw | draws within 10 % |",
             "|---|---|---|---|"]
    attributed = all("hidden_twin_table" in r["closed_loop"][n] for r in rows
                     if "closed_loop" in r for n, _ in REGIMES)
    for name, _ in REGIMES:
        gaps = [r["closed_loop"][name]["twin"] / r["closed_loop"][name]["hidden"] - 1
                for r in rows if "closed_loop" in r]
        worst = max(gaps, key=abs)
        lines.append("| %s | %+.1f %% | %+.1f %% | %d of %d |" % (
            name, 100 * float(np.mean(gaps)), 100 * worst,
            sum(abs(g) <= 0.10 for g in gaps), len(gaps)))
    with_interval = [r for r in rows if "closed_loop" in r
                     and all("interval" in r["closed_loop"][n] for n, _ in REGIMES)]
    if with_interval:
        lines += ["", "The twin's closed-loop interval (member twins drawn within the "
                  "fit's uncertainty, their mean +- 2 sd): does the robot lie inside?", "",
                  "| regime | robot inside | interval's half-width over the twin, mean "
                  "(widest) |", "|---|---|---|"]
        for name, _ in REGIMES:
            c = [r["closed_loop"][name] for r in with_interval]
            inside = sum(x["interval"][0] <= x["hidden"] <= x["interval"][1] for x in c)
            half = [(x["interval"][1] - x["interval"][0]) / 2 / x["twin"] for x in c]
            lines.append("| %s | %d of %d | %.1f %% (%.1f %%) |" % (
                name, inside, len(c), 100 * float(np.mean(half)), 100 * max(half)))
    if attributed:
        lines += ["", "The gap split: the hidden robot with the twin's table (every effect "
                  "the robot's, the table the collection measured) against the twin "
                  "(the effects' share) and against the robot (the table's share).", "",
                  "| regime | effects' share, mean (worst) | table's share, mean (worst) |",
                  "|---|---|---|"]
        for name, _ in REGIMES:
            c = [r["closed_loop"][name] for r in rows if "closed_loop" in r]
            eff = [x["twin"] / x["hidden_twin_table"] - 1 for x in c]
            tab = [x["hidden_twin_table"] / x["hidden"] - 1 for x in c]
            lines.append("| %s | %+.1f %% (%+.1f %%) | %+.1f %% (%+.1f %%) |" % (
                name, 100 * float(np.mean(eff)), 100 * max(eff, key=abs),
                100 * float(np.mean(tab)), 100 * max(tab, key=abs)))
    return lines


def again(args):
    """--again: the closed loop on a kept run's draws."""
    rows = []
    for k in range(args.first_draw, args.first_draw + args.draws):
        twin, hidden = (os.path.join(args.again, "%s_%d.yaml" % (n, k)) for n in ("twin", "hidden"))
        if not (os.path.exists(twin) and os.path.exists(hidden)):
            if rows:
                break  # the run kept fewer draws
            sys.exit("twin_recovery: --again %s: no twin_%d.yaml and hidden_%d.yaml"
                     % (args.again, k, k))
        rows.append({"draw": k, "closed_loop": closed_loop(
            args.again, hidden, twin, args.seeds, args.tune_seeds, args.attribute,
            args.members)})
        print("draw %d: %s" % (k, "; ".join(describe_closed_loop(rows[-1]["closed_loop"]))),
              file=sys.stderr, flush=True)
        if args.json:
            with open(args.json, "w") as f:
                json.dump(rows, f, indent=1)
    print(report(rows))
    return 0


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--draws", type=int, default=30, help="hidden robots [30]")
    p.add_argument("--first-draw", type=int, default=1, help="the first draw's number [1]")
    p.add_argument("--ranges", default=share.config("twin_recovery.yaml"),
                   help="what is drawn [config/twin_recovery.yaml]")
    p.add_argument("--repeats", type=int, default=20,
                   help="collection steps per pair (the default collection: 20) [20]")
    p.add_argument("--seeds", type=int, default=50,
                   help="evaluation seeds of the closed loop, 0 for none [50]")
    p.add_argument("--tune-seeds", type=int, default=10,
                   help="tuning seeds of the baseline on the twin [10]")
    p.add_argument("--closed-form", action="store_true",
                   help="fit with fit_plant --closed-form (the estimators alone)")
    p.add_argument("--attribute", action="store_true",
                   help="also run the gains on the hidden robot with the twin's table: how much "
                   "of the closed-loop gap is the table's sampling error")
    p.add_argument("--members", type=int, default=0,
                   help="also the twin's closed-loop interval over this many member twins "
                   "drawn within the fit's uncertainty (scripts/twin_interval), and whether "
                   "the robot lies inside; 0: none [0]")
    p.add_argument("--truth-repeats", type=int, default=100,
                   help="the table's truth: the hidden robot at its starting charge measured "
                   "by a collection of this many steps per pair; 0: its file's table [100]")
    p.add_argument("--json", help="write every draw's numbers here")
    p.add_argument("--folder", help="keep the plants here [a temporary folder]")
    p.add_argument("--again", metavar="FOLDER",
                   help="collect and fit nothing: the closed loop again (the tuning, both "
                   "plants, the interval with --members) on the twins and hidden robots a "
                   "run kept in FOLDER (--folder), draws --first-draw on")
    p.add_argument("--report", nargs="+", metavar="JSON",
                   help="run nothing: the report of these --json files' draws (a run stopped "
                   "part way writes every finished draw)")
    args = p.parse_args(argv)
    if args.report:
        rows = []
        for name in args.report:
            try:
                with open(name) as f:
                    rows += json.load(f)
            except (OSError, ValueError) as e:
                sys.exit("twin_recovery: --report %s: %s" % (name, e))
        print(report(rows))
        return 0
    if args.again:
        return again(args)
    try:
        base, ranges = load_ranges(args.ranges)
    except (OSError, ValueError, yaml.YAMLError) as e:
        sys.exit("twin_recovery: %s" % e)
    folder = args.folder or tempfile.mkdtemp(prefix="twin_recovery_")
    os.makedirs(folder, exist_ok=True)
    rows = []
    for k in range(args.first_draw, args.first_draw + args.draws):
        rows.append(run_draw(k, base, ranges, folder, args,
                             lambda m: print(m, file=sys.stderr, flush=True)))
        if args.json:
            with open(args.json, "w") as f:
                json.dump(rows, f, indent=1)
    print(report(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
