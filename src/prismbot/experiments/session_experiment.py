"""The learned controller against the tuned baseline on robots that are not
what the model says: plant families (config/plant_family.yaml and the harder
config/plant_family_hard.yaml), the figure-8 and the tuning-free paths, both
command regimes, solves charged, with and without the rig calibration
(prismbot_eval --calibrate). Each cell is one prismbot_eval --plant-family
run; the table gives each controller's family mean and worst member, with the
bars: without calibration the MDP (both models) at least 25 % below the
baseline in mean and worst at no less speed, and with calibration still ahead
of the calibrated baseline. The MDP runs its parameter files as shipped
(config/mdp.yaml, config/mdp_step.yaml: the session model on)."""
import argparse
import concurrent.futures
import datetime
import os

from prismbot import built
from prismbot import share
from prismbot.provenance import made_by

CONFIG = share.config()
PATHS = {
    "figure-8": None,
    "rounded_square": os.path.join(CONFIG, "paths", "rounded_square.csv"),
    "lopsided_figure8": os.path.join(CONFIG, "paths", "lopsided_figure8.csv"),
}
FAMILIES = {
    "family": os.path.join(CONFIG, "plant_family.yaml"),
    "hard": os.path.join(CONFIG, "plant_family_hard.yaml"),
}
MODELS = {
    "table": os.path.join(CONFIG, "models", "main_job_gaussian_table.yaml"),
    "network": os.path.join(CONFIG, "models", "main_job_mlp.yaml"),
}
CONTROLLERS = ["diff_drive", "mdp_table", "mdp_network"]
MARGIN = 0.25  # the MDP's error at least this fraction below the baseline's


def cell_args(family, path, period, controller, calibrate, members, seeds):
    """prismbot_eval's arguments for one cell."""
    args = ["--plant-family", FAMILIES[family], "--members", str(members), "--seeds", str(seeds),
            "--command-period", str(period), "--json"]
    if PATHS[path]:
        args += ["--path", PATHS[path]]
    if controller == "diff_drive":
        args += ["--controller", "diff_drive"]
    else:
        args += ["--controller", "mdp", "--model", MODELS[controller.split("_", 1)[1]]]
    if calibrate:
        args += ["--calibrate", MODELS["table"]]
    return args


def summary(runs):
    """(mean, worst) of a family run's JSON: each {rms_mm, speed_mm_s, completed, of}."""
    def row(r):
        done = sum(1 for s in r["per_seed"] if s["completed"])
        out = {"rms_mm": r["mean"]["rms_cross_track_m"] * 1e3,
               "speed_mm_s": r["mean"]["mean_speed_mps"] * 1e3,
               "completed": done, "of": len(r["per_seed"]), "label": r["label"]}
        if "planner" in r:
            out["overruns"] = r["planner"]["overruns"]
            out["solve_median_ms"] = r["planner"]["solve_median_s"] * 1e3
        return out
    by = {r["label"].split(" ", 1)[1]: r for r in runs}
    worst = next(r for label, r in by.items() if label.startswith("worst member"))
    return row(by["mean of members"]), row(worst)


def verdict(cells, calibrated):
    """Whether the bar holds in one row: {controller: (mean, worst)}."""
    base_mean, base_worst = cells["diff_drive"]
    ok = True
    for c in ("mdp_table", "mdp_network"):
        mean, worst = cells[c]
        if mean["completed"] < mean["of"]:
            ok = False
        if calibrated:
            ok &= mean["rms_mm"] < base_mean["rms_mm"] and worst["rms_mm"] < base_worst["rms_mm"]
        else:
            ok &= mean["rms_mm"] <= (1 - MARGIN) * base_mean["rms_mm"]
            ok &= worst["rms_mm"] <= (1 - MARGIN) * base_worst["rms_mm"]
            ok &= mean["speed_mm_s"] >= base_mean["speed_mm_s"]
    return ok


def table(results, regimes):
    """The markdown table: a row per family, path, regime and calibration."""
    lines = ["| family | path | regime | calibrated | diff drive mean / worst | "
             "MDP table mean / worst | MDP network mean / worst | speed (mm/s) dd / table / "
             "network | bar |",
             "|---|---|---|---|---|---|---|---|---|"]
    for key in sorted(results):
        family, path, period, calibrate = key
        cells = results[key]
        if any(c not in cells for c in CONTROLLERS):
            continue
        regime = "every pose" if float(period) == 0 else "one per 0.5 s step"
        text = []
        for c in CONTROLLERS:
            mean, worst = cells[c]
            laps = "" if mean["completed"] == mean["of"] else " (%d/%d laps)" % (
                mean["completed"], mean["of"])
            text.append("%.2f / %.2f%s" % (mean["rms_mm"], worst["rms_mm"], laps))
        speeds = " / ".join("%.1f" % cells[c][0]["speed_mm_s"] for c in CONTROLLERS)
        bar = "holds" if verdict(cells, calibrate) else "**fails**"
        lines.append("| %s | %s | %s | %s | %s | %s |" % (
            family, path, regime, "yes" if calibrate else "no", " | ".join(text), speeds + " | " +
            bar))
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--out", default="output/session", help="folder for the JSON and the table")
    p.add_argument("--eval", help="the prismbot_eval binary (default: the built one)")
    p.add_argument("--families", default="family,hard", help="of: " + ", ".join(FAMILIES))
    p.add_argument("--paths", default=",".join(PATHS), help="of: " + ", ".join(PATHS))
    p.add_argument("--regimes", default="0,0.5",
                   help="command periods, s (0: a new command at every pose)")
    p.add_argument("--members", type=int, default=8)
    p.add_argument("--seeds-step", type=int, default=3, help="seeds per member, step regime")
    p.add_argument("--seeds-pose", type=int, default=1, help="seeds per member, every pose")
    p.add_argument("--calibration", default="off,on", help="off, on or both")
    p.add_argument("--jobs", type=int, default=2, help="evaluations at once")
    a = p.parse_args(argv)
    binary = a.eval or built.program("prismbot_eval", "session_experiment")
    families = [f for f in a.families.split(",") if f]
    paths = [x for x in a.paths.split(",") if x]
    for name, known in (("--families", FAMILIES), ("--paths", PATHS)):
        for x in (families if name == "--families" else paths):
            if x not in known:
                p.error("%s: unknown %r (known: %s)" % (name, x, ", ".join(known)))
    regimes = [float(r) for r in a.regimes.split(",")]
    calibrations = [c == "on" for c in a.calibration.split(",")]
    os.makedirs(os.path.join(a.out, "json"), exist_ok=True)
    jobs = []
    for family in families:
        for path in paths:
            for period in regimes:
                for calibrate in calibrations:
                    for c in CONTROLLERS:
                        seeds = a.seeds_pose if period == 0 else a.seeds_step
                        jobs.append(((family, path, period, calibrate), c, cell_args(
                            family, path, period, c, calibrate, a.members, seeds)))
    started = datetime.datetime.now()

    def run(job):
        key, c, args = job
        name = "%s_%s_%s_%s_%s.json" % (key[0], key[1], key[2], "cal" if key[3] else "raw", c)
        file = os.path.join(a.out, "json", name)
        return key, c, summary(built.cached_json(binary, args, file, quiet=True)["runs"])

    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        for i, (key, c, s) in enumerate(pool.map(run, jobs)):
            results.setdefault(key, {})[c] = s
            print("session_experiment: [%d/%d] %s %s %s s %s %s: mean %.2f mm, worst %.2f mm, "
                  "%.1f mm/s" % (i + 1, len(jobs), key[0], key[1], key[2],
                                 "calibrated" if key[3] else "raw", c, s[0]["rms_mm"],
                                 s[1]["rms_mm"], s[0]["speed_mm_s"]), flush=True)
    text = table(results, regimes)
    header = made_by("session_experiment", argv, started) + (
        ", in %d min. Errors: RMS cross-track, mm; each family's mean of members and its worst "
        "member; %d members, %d seeds each in the step regime and %d at every pose; solves "
        "charged (measured).\n\n" % (
            (datetime.datetime.now() - started).total_seconds() / 60, a.members,
            a.seeds_step, a.seeds_pose))
    with open(os.path.join(a.out, "session_table.md"), "w") as f:
        f.write(header + text + "\n")
    print(header + text)
    return 0 if all(verdict(cells, key[3]) for key, cells in results.items()
                    if all(c in cells for c in CONTROLLERS)) else 1
