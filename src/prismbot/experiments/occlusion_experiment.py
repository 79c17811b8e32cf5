"""Driving through occlusions on the robot's own senses: the figure-8 with the
markers hidden 0.25, 0.5, 1 and 2 s at random times (one in each 5 s), both
command regimes, the MDP (the main job's Gaussian table) and the tuned
baseline, each taking its pose from the motion capture (each occlusion longer
than stale_timeout a stop) and from the pose estimator (prismbot_eval
--pose-source estimator: the motion capture, the simulated gyro and the
model's step fused). Per cell: laps completed, stops, and the true pose's RMS
cross-track against the same controller's unoccluded run on motion capture.
The bar: through 1 s occlusions no stop and the RMS within 20 % of that run.
Then the latency compensation: every pose, the motion capture 16 ms late (the
plant family's upper end), each controller on motion capture and on the
estimator, no occlusion."""
import argparse
import concurrent.futures
import datetime
import os

from prismbot import built
from prismbot import share
from prismbot.provenance import made_by

MODEL = os.path.join(share.config(), "models", "main_job_gaussian_table.yaml")
CONTROLLERS = ["diff_drive", "mdp"]
SOURCES = ["mocap", "estimator"]
MARGIN = 0.20  # the occluded run's RMS at most this fraction above the unoccluded one
BAR_UP_TO = 1.0  # s: occlusions this long or shorter must not stop the robot
LATE_MOCAP = 0.016  # s, the plant family's upper end of the motion capture's latency


def cell_args(controller, period, source, occlusion, seeds, mocap_latency=None):
    """prismbot_eval's arguments for one cell."""
    args = ["--controller", controller, "--command-period", str(period), "--seeds", str(seeds),
            "--json"]
    if controller == "mdp":
        args += ["--model", MODEL]
    if source == "estimator":
        args += ["--pose-source", "estimator", "--estimator-model", MODEL]
    if occlusion > 0:
        args += ["--occlusion", str(occlusion)]
    if mocap_latency is not None:
        args += ["--mocap-latency", str(mocap_latency)]
    return args


def summary(run):
    """One batch's figures from prismbot_eval's JSON."""
    seeds = run["per_seed"]
    return {"rms_mm": run["mean"]["rms_true_cross_track_m"] * 1e3,
            "measured_rms_mm": run["mean"]["rms_cross_track_m"] * 1e3,
            "speed_mm_s": run["mean"]["mean_speed_mps"] * 1e3,
            "completed": sum(1 for s in seeds if s["completed"]), "of": len(seeds),
            "stops": run["stops"], "occlusions": run["occlusions"],
            "stopped_s": run["stopped_time_s"]}


def holds(cell, clear):
    """The bar for one occluded estimator cell against the unoccluded mocap run."""
    return (cell["stops"] == 0 and cell["completed"] == cell["of"]
            and cell["rms_mm"] <= (1 + MARGIN) * clear["rms_mm"])


def cell(s):
    return "%d/%d, %d / %d, %.2f, %.1f" % (s["completed"], s["of"], s["stops"], s["occlusions"],
                                           s["rms_mm"], s["speed_mm_s"])


def occlusion_table(results, durations, regimes):
    lines = ["| regime | controller | occlusion (s) | motion capture: laps, stops / occlusions, "
             "RMS (mm), speed (mm/s) | estimator: the same | estimator's RMS / unoccluded "
             "| bar |",
             "|---|---|---|---|---|---|---|"]
    for period in regimes:
        for c in CONTROLLERS:
            clear = results.get(("occ", c, period, "mocap", 0.0))
            for d in [0.0] + durations:
                m = results.get(("occ", c, period, "mocap", d))
                e = results.get(("occ", c, period, "estimator", d))
                if not (m and e and clear):
                    continue
                ratio = e["rms_mm"] / clear["rms_mm"] if clear["rms_mm"] > 0 else float("nan")
                bar = "" if d == 0 or d > BAR_UP_TO else (
                    "holds" if holds(e, clear) else "**fails**")
                lines.append("| %s | %s | %g | %s | %s | %.2f | %s |" % (
                    "every pose" if period == 0 else "0.5 s steps",
                    "MDP" if c == "mdp" else "baseline", d, cell(m), cell(e), ratio, bar))
    return "\n".join(lines)


def latency_table(results):
    lines = ["| controller | motion capture RMS (mm) | estimator RMS (mm) | estimator / motion "
             "capture |", "|---|---|---|---|"]
    for c in CONTROLLERS:
        m, e = results.get(("late", c, 0.0, "mocap", 0.0)), results.get(
            ("late", c, 0.0, "estimator", 0.0))
        if m and e:
            lines.append("| %s | %.3f | %.3f | %.2f |" % (
                "MDP" if c == "mdp" else "baseline", m["rms_mm"], e["rms_mm"],
                e["rms_mm"] / m["rms_mm"]))
    return "\n".join(lines)


def jobs_for(durations, regimes, seeds, latency):
    jobs = []
    for period in regimes:
        for c in CONTROLLERS:
            for source in SOURCES:
                for d in [0.0] + durations:
                    jobs.append((("occ", c, period, source, d),
                                 cell_args(c, period, source, d, seeds)))
    if latency:
        for c in CONTROLLERS:
            for source in SOURCES:
                jobs.append((("late", c, 0.0, source, 0.0),
                             cell_args(c, 0, source, 0, seeds, LATE_MOCAP)))
    return jobs


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--out", default="output/occlusion", help="folder for the JSON and the tables")
    p.add_argument("--eval", help="the prismbot_eval binary (default: the built one)")
    p.add_argument("--durations", default="0.25,0.5,1,2", help="occlusion lengths, s")
    p.add_argument("--regimes", default="0,0.5",
                   help="command periods, s (0: a new command at every pose)")
    p.add_argument("--seeds", type=int, default=10)
    p.add_argument("--no-latency", action="store_true", help="skip the 16 ms latency runs")
    p.add_argument("--jobs", type=int, default=2, help="evaluations at once")
    a = p.parse_args(argv)
    binary = a.eval or built.program("prismbot_eval", "occlusion_experiment")
    durations = [float(d) for d in a.durations.split(",") if d]
    regimes = [float(r) for r in a.regimes.split(",") if r]
    jobs = jobs_for(durations, regimes, a.seeds, not a.no_latency)
    os.makedirs(os.path.join(a.out, "json"), exist_ok=True)
    started = datetime.datetime.now()

    def run(job):
        key, args = job
        file = os.path.join(a.out, "json", "_".join(str(k) for k in key) + ".json")
        return key, summary(built.cached_json(binary, args, file)["runs"][0])

    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        for i, (key, s) in enumerate(pool.map(run, jobs)):
            results[key] = s
            print("occlusion_experiment: [%d/%d] %s: %d/%d laps, %d stops, %.2f mm"
                  % (i + 1, len(jobs), " ".join(str(k) for k in key), s["completed"], s["of"],
                     s["stops"], s["rms_mm"]), flush=True)
    header = made_by("occlusion_experiment", argv, started) + (
        ", in %.0f min. The figure-8, %d seeds a cell, the plant config/plant_default.yaml; RMS: "
        "the true pose's cross-track at every exposure (occluded or not), mm; solves "
        "charged (measured).\n\n" % (
            (datetime.datetime.now() - started).total_seconds() / 60, a.seeds))
    text = "## Occlusions\n\n" + occlusion_table(results, durations, regimes) + "\n"
    if not a.no_latency:
        text += ("\n## Latency compensation (every pose, motion capture %g ms late)\n\n"
                 % (LATE_MOCAP * 1e3) + latency_table(results) + "\n")
    with open(os.path.join(a.out, "occlusion_table.md"), "w") as f:
        f.write(header + text)
    print(header + text)
    ok = all(holds(results[("occ", c, r, "estimator", d)], results[("occ", c, r, "mocap", 0.0)])
             for r in regimes for c in CONTROLLERS for d in durations if 0 < d <= BAR_UP_TO)
    return 0 if ok else 1
