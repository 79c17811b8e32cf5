"""The closed-loop replay: an experiment bag's controller re-run on a plant
(a twin), its RMS errors beside the recorded ones. The bag gives the
reference path (`reference_path`), the recorded errors (the controller's
`tracking`, the one definition of them), how long the run lasted and how
often it commanded (one command per pose, or a command period); the caller
names the controller and its parameters (a bag does not hold them).
prismbot_eval runs them on the plant over several seeds, starting on the
path as the evaluator does, for as many laps as the recording covered. The
verdict: the recorded RMS cross-track error inside the seeds' spread (between
their lowest and highest, widened by one seed standard deviation), or
OUTSIDE. Offline: no ROS master."""
import os

import numpy as np

from prismbot import built
from prismbot.bags.bag_steps import BagError, open_bag, resolve_topic
from prismbot.bags.evaluate_run import read_run


def command_period(path, command_topic="cmd"):
    """The recorded run's command period (s): 0 when the controller commanded
    at about every pose (faster than 20 Hz), else the median interval."""
    with open_bag(path) as bag:
        topic = resolve_topic(sorted(bag.get_type_and_topic_info().topics), command_topic, path)
        if topic is None:
            return 0.0
        stamps = [m.header.stamp.to_sec() or t.to_sec()
                  for _, m, t in bag.read_messages(topics=[topic])]
    if len(stamps) < 3:
        return 0.0
    period = float(np.median(np.diff(sorted(stamps))))
    return 0.0 if period < 0.05 else round(period, 3)


def replay(run_bag, plant, controller, params, seeds, evaluate, folder):
    """Returns a dict: recorded (rms cross-track m, rms heading rad, laps),
    the plant's per-seed RMS cross-track and heading, and the verdict."""
    run = read_run(run_bag)
    if len(run.path_x) < 2:
        raise BagError("%s: no reference_path to replay on (record it: experiment.launch or "
                       "sim.launch record:=true)" % run_bag)
    path_csv = os.path.join(folder, "replay_path.csv")
    with open(path_csv, "w") as f:
        f.write("x,y\n")
        for x, y in zip(run.path_x, run.path_y):
            f.write("%.6f,%.6f\n" % (x, y))
    closed = np.hypot(run.path_x[0] - run.path_x[-1], run.path_y[0] - run.path_y[-1]) < 1e-6
    laps = max(1, int(run.summary.lap)) if closed else 1
    period = command_period(run_bag)
    args = ["--plant", plant, "--path", path_csv, "--closed" if closed else "--open",
            "--controller", controller, "--seeds", str(seeds), "--laps", str(laps),
            "--command-period", "%g" % period]
    if params:
        args += ["--params", params]
    per_seed = built.first_batch(evaluate, args)["per_seed"]
    cross = np.array([s["rms_cross_track_m"] for s in per_seed])
    heading = np.array([s["rms_heading_rad"] for s in per_seed])
    recorded = run.summary.rms_cross_track
    sd = float(np.std(cross, ddof=1)) if len(cross) > 1 else 0.0
    inside = cross.min() - sd <= recorded <= cross.max() + sd
    return {"recorded": {"rms_cross_track_m": recorded,
                         "rms_heading_rad": run.summary.rms_heading, "laps": laps,
                         "command_period_s": period},
            "plant": {"rms_cross_track_m": cross.tolist(), "rms_heading_rad": heading.tolist()},
            "inside": bool(inside)}


def report(result):
    r, p = result["recorded"], result["plant"]
    cross = np.array(p["rms_cross_track_m"]) * 1e3
    heading = np.array(p["rms_heading_rad"])
    return "\n".join([
        "| | RMS cross-track (mm) | RMS heading (rad) |",
        "|---|---|---|",
        "| recorded | %.2f | %.3f |" % (r["rms_cross_track_m"] * 1e3, r["rms_heading_rad"]),
        "| the plant, %d seeds: mean (lowest-highest) | %.2f (%.2f-%.2f) | %.3f (%.3f-%.3f) |" % (
            len(cross), cross.mean(), cross.min(), cross.max(), heading.mean(), heading.min(),
            heading.max()),
        "",
        "Verdict: the recorded run is %s the plant's seeds (%d lap%s, %s)." % (
            "inside" if result["inside"] else "OUTSIDE", r["laps"], "s" if r["laps"] != 1 else "",
            "a command per pose" if r["command_period_s"] == 0 else
            "a command every %g s" % r["command_period_s"])])
