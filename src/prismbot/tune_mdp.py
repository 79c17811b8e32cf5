"""Tuning the MDP controller's weights and discretisation against the tuned
differential drive, on a tuning path and tuning seeds (never the figure-8 or
the evaluation seeds): every candidate of a small grid runs in prismbot_eval,
and the one with the largest margin over the baseline wins. The margin is the
issue's own test: 1 - error / baseline error when at least as fast, or speed /
baseline speed - 1 when at most as wrong; 0.25 beats the baseline by 25 %."""
import itertools
import json
import os
import subprocess
import tempfile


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


def evaluate(binary, controller, params_file, model, path, seeds, first_seed, command_period):
    cmd = [binary, "--controller", controller, "--seeds", str(seeds), "--first-seed",
           str(first_seed), "--command-period", str(command_period), "--json"]
    if params_file:
        cmd += ["--params", params_file]
    if model:
        cmd += ["--model", model]
    if path:
        cmd += ["--path", path]
    out = subprocess.run(cmd, check=True, stdout=subprocess.PIPE, universal_newlines=True).stdout
    mean = json.loads(out)["runs"][0]["mean"]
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
                ", ".join("%s=%s" % kv for kv in sorted(values.items())), result[0] * 1e3,
                result[1] * 1e3, m))
    best = max(rows, key=lambda r: r[2])
    return best[0], best[1], baseline, rows
