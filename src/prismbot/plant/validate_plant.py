"""Puts a plant (an identified one, or any plant file) beside the collection
bags it should describe: collects the same design (the bags' PWM levels and
steps per pair) from the plant with prismbot_sim_collect, and compares the two
the way fit_plant reads them: per-pair step distributions (mean, spread and
the Wasserstein distance per axis), the velocity autocorrelation inside steps,
the command-to-motion and stop delays, the lurch, the speed's autocorrelation
out to 2 s and its spectrum over the whole run, and open-loop prediction (the
spread of where the robot is after 1 to 10 steps about where the table's means
put it). Every statistic gets a verdict: inside or OUTSIDE the uncertainty of
the two samples (the bags' and the plant's collection): a mean within 2
combined standard errors, a spread within 2 of its own, a distribution by the
two-sample Kolmogorov-Smirnov test at 1 %, an estimate within 2 combined
standard errors (or both not identifiable; where 5 collections of the plant
scatter wider, within 2 of that scatter), an autocorrelation within 2
standard deviations (Bartlett's, the two records' together) at every lag.
With --replay RUN.bag, the closed loop too: the experiment's controller re-run
on the plant, its RMS errors beside the recorded ones (closed_loop_replay).
Writes validate_report.md and plots to one folder. Offline: no ROS master."""
import argparse
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
import scipy.stats

from prismbot import built
from prismbot.bags.bag_steps import BagError
from prismbot.plant import closed_loop_replay
from prismbot.plant.fit_plant import (LURCH_PERIODS, identify, onset_and_stop, speed_ratio_series,
                                step_sequence, velocity_residuals)

HORIZON = 10


def wasserstein(a, b):
    """1-D Wasserstein-1 distance between two samples (the area between their CDFs)."""
    return float(scipy.stats.wasserstein_distance(a, b))


def autocorrelation(series, lags=30):
    n = min(len(s) for s in series)
    lags = min(lags, n - 1)
    ac = np.mean([[np.dot(s[:n - k], s[k:n]) / n for k in range(lags + 1)] for s in series], axis=0)
    return ac / ac[0]


def compose(a, d):
    """Pose a (x, y, yaw) moved by robot-frame step d."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return np.array([a[0] + c * d[0] - s * d[1], a[1] + s * d[0] + c * d[1], a[2] + d[2]])


def open_loop_spread(steps, cells, dt):
    """RMS distance (m) between where the robot is after k consecutive usable
    steps and where the table's means put it from the same start, k = 1..10."""
    mean = {(c.left, c.right): c.mean for c in cells}
    t0 = steps.t0
    out = []
    for k in range(1, HORIZON + 1):
        err = []
        for i in range(len(t0) - k):
            # k steps back to back: each starts where the previous one ended.
            if not np.allclose(np.diff(t0[i:i + k + 1]), dt, atol=1e-3 * dt):
                continue
            actual = np.zeros(3)
            predicted = np.zeros(3)
            for j in range(i, i + k):
                actual = compose(actual, steps.delta[j])
                predicted = compose(predicted, mean[(steps.left[j], steps.right[j])])
            err.append(np.hypot(*(actual[:2] - predicted[:2])))
        out.append((k, float(np.sqrt(np.mean(np.square(err)))) if err else float("nan"), len(err)))
    return out


def gridded(t, y, rate):
    """y on a uniform grid at the frame rate over its span, NaN where no frame is."""
    k = np.round((t - t[0]) * rate).astype(int)
    out = np.full(k[-1] + 1, np.nan)
    out[k] = y
    return out


def long_autocorrelation(t, y, rate, seconds=2.0, points=40):
    """The speed ratio's autocorrelation at lags up to `seconds`, across the
    gaps between moving steps (pairs of frames both inside some moving step):
    (lags s, correlation, pairs per lag)."""
    g = gridded(t, y, rate)
    g = g - np.nanmean(g)
    var = np.nanmean(g * g)
    lags = np.unique(np.round(np.linspace(1, seconds * rate, points)).astype(int))
    ac, n = [], []
    for k in lags:
        a, b = g[:-k], g[k:]
        ok = ~np.isnan(a) & ~np.isnan(b)
        n.append(int(ok.sum()))
        ac.append(float(np.mean(a[ok] * b[ok]) / var) if ok.sum() > 10 else float("nan"))
    return lags / rate, np.array(ac), np.array(n)


def bartlett(lags, ac, pairs, rate):
    """Bartlett's variance of each lag's autocorrelation, (1 + 2 sum of the
    squared correlations at the shorter frame lags) / pairs: a correlated
    record holds fewer independent pairs than it has."""
    frames = np.round(np.asarray(lags) * rate)
    spacing = np.diff(np.concatenate([[0.0], frames]))
    rho2 = np.nan_to_num(np.asarray(ac)) ** 2 * spacing
    shorter = np.concatenate([[0.0], np.cumsum(rho2)[:-1]])
    return (1 + 2 * shorter) / np.maximum(pairs, 1)


def spectrum(t, y):
    """The speed ratio's Lomb-Scargle periodogram over the lurch search's band."""
    import scipy.signal
    f = np.linspace(1.0 / LURCH_PERIODS[1], 1.0 / LURCH_PERIODS[0], 2000)
    return f, scipy.signal.lombscargle(t - t[0], y, 2 * np.pi * f, precenter=True)


def verdict(ok):
    return "inside" if ok else "OUTSIDE"


def same_estimate(a, b, scatter=None):
    """Both estimates identified and within 2 combined standard errors, or
    both not. scatter: the plant's statistic over several collections (the
    spread the bag would have, had it come from the plant): then within 2 of
    that spread of their mean, where it is the wider."""
    if a.known() != b.known():
        return False
    if not a.known():
        return True
    if scatter is not None and len(scatter) >= 3:
        sd = float(np.std(scatter, ddof=1)) * math.sqrt(1 + 1.0 / len(scatter))
        if sd > math.hypot(a.se, b.se):
            return abs(a.value - float(np.mean(scatter))) <= 2 * sd
    return abs(a.value - b.value) <= 2 * math.hypot(a.se, b.se)


def collect_like(bag_cells, plant, sim_collect, folder, repeats, dt, seed,
                 name="plant_collection.bag"):
    levels = sorted({int(c.left) for c in bag_cells} | {int(c.right) for c in bag_cells})
    out = os.path.join(folder, name)
    subprocess.run([sim_collect, "--out", out, "--plant", plant, "--repeats", str(repeats),
                    "--levels", ",".join(str(v) for v in levels), "--step", str(dt),
                    "--seed", str(seed), "--quiet"], check=True, stdout=subprocess.DEVNULL)
    return out


def describe(found):
    def ms(e):
        return "%.1f +- %.1f ms" % (1e3 * e.value, 1e3 * e.se) if e.known() else "n/a"
    return ms(found["onset"]), ms(found["stop"])


def validate(bags, plant, sim_collect, out, dt=0.5, seed=2, plots=True, replays=(),
             effect_collections=5):
    """replays: (run bag, controller, parameters file or None, seeds, prismbot_eval) to
    re-run on the plant (closed_loop_replay); effect_collections: collections of the
    plant whose scatter judges the effects (1: the first alone, its own standard errors)."""
    os.makedirs(out, exist_ok=True)
    cells, found, steps, run = identify(bags, dt)
    repeats = int(np.median([c.n for c in cells]))
    sim_bag = collect_like(cells, plant, sim_collect, out, repeats, dt, seed)
    s_cells, s_found, s_steps, s_run = identify([sim_bag], dt)
    s_by = {(c.left, c.right): c for c in s_cells}
    # The effects' statistics scatter between collections more than one
    # collection's own standard error says (the stop delay's by about 3): more
    # collections of the plant measure that scatter.
    scatter = {}
    for k in range(1, effect_collections):
        extra = collect_like(cells, plant, sim_collect, out, repeats, dt, seed + k,
                             "plant_collection_%d.bag" % k)
        e_found = identify([extra], dt)[1]
        os.remove(extra)
        for key, e in e_found.items():
            if hasattr(e, "known") and e.known():
                scatter.setdefault(key, []).append(e.value)
    for key, e in s_found.items():
        if hasattr(e, "known") and e.known() and key in scatter:
            scatter[key].append(e.value)
    lines = ["# %s beside %s" % (plant, ", ".join(bags)), "",
             "The plant collected the bags' design (%d steps per pair, seed %d) with "
             "prismbot_sim_collect; both read by fit_plant's code." % (repeats, seed), "",
             "## Steps per pair (robot frame): mean and spread, bags vs plant, and the "
             "Wasserstein distance in units of the bags' spread", "",
             "| left | right | n | dx mm | dy mm | dyaw rad | W1/spread dx, dy, dyaw | "
             "means, spreads, distributions |",
             "|---|---|---|---|---|---|---|---|"]
    worst = 0.0
    outside = []  # every statistic with an OUTSIDE verdict
    checked = 0
    for c in cells:
        s = s_by.get((c.left, c.right))
        if s is None:
            lines.append("| %d | %d | %d | plant has no steps |||" % (c.left, c.right, c.n))
            continue
        a = steps.delta[(steps.left == c.left) & (steps.right == c.right)]
        b = s_steps.delta[(s_steps.left == c.left) & (s_steps.right == c.right)]
        w = [wasserstein(a[:, i], b[:, i]) / max(c.std[i], 1e-12) for i in range(3)]
        worst = max(worst, max(w))
        marks = []
        for i, axis in enumerate(("dx", "dy", "dyaw")):
            mean_ok = abs(c.mean[i] - s.mean[i]) <= 2 * math.hypot(c.std[i] / math.sqrt(c.n),
                                                                   s.std[i] / math.sqrt(s.n))
            spread_ok = abs(c.std[i] - s.std[i]) <= 2 * math.hypot(
                c.std[i] / math.sqrt(2 * max(c.n - 1, 1)), s.std[i] / math.sqrt(2 * max(s.n - 1, 1)))
            dist_ok = scipy.stats.ks_2samp(a[:, i], b[:, i]).pvalue >= 0.01
            checked += 3
            for ok, what in ((mean_ok, "mean"), (spread_ok, "spread"), (dist_ok, "distribution")):
                if not ok:
                    outside.append("%d/%d %s %s" % (c.left, c.right, axis, what))
            marks.append("".join("+" if ok else "X" for ok in (mean_ok, spread_ok, dist_ok)))
        lines.append("| %d | %d | %d | %.3f+-%.3f vs %.3f+-%.3f | %.3f+-%.3f vs %.3f+-%.3f | "
                     "%.3f+-%.3f vs %.3f+-%.3f | %.2f, %.2f, %.2f | %s |" % (
                         c.left, c.right, c.n, 1e3 * c.mean[0], 1e3 * c.std[0], 1e3 * s.mean[0],
                         1e3 * s.std[0], 1e3 * c.mean[1], 1e3 * c.std[1], 1e3 * s.mean[1],
                         1e3 * s.std[1], c.mean[2], c.std[2], s.mean[2], s.std[2], *w,
                         " ".join(marks)))
    lines += ["", "Per axis dx, dy, dyaw: mean, spread, distribution; + inside, X OUTSIDE. "
              "Largest Wasserstein distance: %.2f of the bags' spread." % worst, ""]
    lines += ["## Effects, as fit_plant reads them", "",
              "| | bags | plant | verdict |", "|---|---|---|---|"]
    for key, label, unit, scale in (("onset", "command to motion", "ms", 1e3),
                                    ("stop", "stop command to still", "ms", 1e3),
                                    ("noise_tau", "disturbance correlation time", "s", 1.0),
                                    ("lurch_period", "lurch period", "s", 1.0),
                                    ("lurch_depth", "lurch depth", "", 1.0),
                                    ("jitter_position", "motion-capture jitter", "mm", 1e3)):
        ok = same_estimate(found[key], s_found[key], scatter.get(key))
        checked += 1
        if not ok:
            outside.append(label)
        over = scatter.get(key, [])
        spread = (" (over %d collections: %.4g +- %.2g)" % (
            len(over), float(np.mean(over)) * scale, float(np.std(over, ddof=1)) * scale)
            if len(over) >= 3 else "")
        lines.append("| %s | %s | %s%s | %s |" % (label, found[key].text(unit, scale),
                                                  s_found[key].text(unit, scale), spread,
                                                  verdict(ok)))
    lines.append("")
    bt, by = speed_ratio_series(run, step_sequence(run, dt), cells, dt)
    st, sy = speed_ratio_series(s_run, step_sequence(s_run, dt), s_cells, dt)
    lags, lac, ln = long_autocorrelation(bt, by, found["rate"])
    _, sac, sn = long_autocorrelation(st, sy, s_found["rate"])
    band = 2 * np.sqrt(bartlett(lags, lac, ln, found["rate"]) +
                       bartlett(lags, sac, sn, s_found["rate"]))
    off = [float(l) for l, a, b, w in zip(lags, lac, sac, band) if abs(a - b) > w]
    checked += 1
    if off:
        outside.append("speed autocorrelation at %d of %d lags (first at %.2f s)"
                       % (len(off), len(lags), off[0]))
    picks = [i for i, l in enumerate(lags) if i % 8 == 0]
    lines += ["## Speed autocorrelation across the run, lags to 2 s (%s)" % verdict(not off), "",
              "| lag s | " + " | ".join("%.2f" % lags[i] for i in picks) + " |",
              "|---|" + "---|" * len(picks),
              "| bags | " + " | ".join("%.2f" % lac[i] for i in picks) + " |",
              "| plant | " + " | ".join("%.2f" % sac[i] for i in picks) + " |", ""]
    spec = (spectrum(bt, by), spectrum(st, sy))
    ac = autocorrelation(velocity_residuals(run, step_sequence(run, dt), cells, dt, found["rate"]))
    s_ac = autocorrelation(velocity_residuals(s_run, step_sequence(s_run, dt), s_cells, dt,
                                              s_found["rate"]))
    lines += ["## Forward-velocity autocorrelation inside steps (frame lags 1-6)", "",
              "bags:  " + ", ".join("%.2f" % v for v in ac[1:7]),
              "plant: " + ", ".join("%.2f" % v for v in s_ac[1:7]), ""]
    ol, s_ol = open_loop_spread(steps, cells, dt), open_loop_spread(s_steps, s_cells, dt)
    lines += ["## Open loop: RMS distance from the table's prediction after k steps (mm)", "",
              "| k | bags | plant | windows (bags, plant) |", "|---|---|---|---|"]
    for (k, e, n), (_, se, sn) in zip(ol, s_ol):
        lines.append("| %d | %.2f | %.2f | %d, %d |" % (k, 1e3 * e, 1e3 * se, n, sn))
    for run_bag, controller, params, seeds, evaluate in replays:
        result = closed_loop_replay.replay(run_bag, plant, controller, params, seeds, evaluate,
                                           out)
        lines += ["## Closed loop: %s re-run on the plant (%s)" % (run_bag, controller), "",
                  closed_loop_replay.report(result), ""]
        checked += 1
        if not result["inside"]:
            outside.append("the closed-loop replay of %s" % run_bag)
    head = ["## Verdict", "",
            ("the plant describes the bags on all %d statistics" % checked) if not outside else
            "the plant is OUTSIDE the bags' uncertainty on %d of %d statistics (at 2 standard "
            "errors about 1 in 20 falls outside by chance: %.0f here): %s"
            % (len(outside), checked, 0.05 * checked, "; ".join(outside)), ""]
    lines[4:4] = head
    report = os.path.join(out, "validate_report.md")
    with open(report, "w") as f:
        f.write("\n".join(lines) + "\n")
    if plots:
        draw(out, cells, steps, s_steps, ac, s_ac, ol, s_ol)
        draw_run(out, lags, lac, sac, band, spec)
    return report, lines


def draw(out, cells, steps, s_steps, ac, s_ac, ol, s_ol):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    levels = sorted({c.left for c in cells})
    n = len(levels)
    fig, axes = plt.subplots(n, n, figsize=(3 * n, 2.4 * n), squeeze=False)
    for c in cells:
        ax = axes[n - 1 - levels.index(c.left)][levels.index(c.right)]
        a = steps.delta[(steps.left == c.left) & (steps.right == c.right)][:, 0] * 1e3
        b = s_steps.delta[(s_steps.left == c.left) & (s_steps.right == c.right)][:, 0] * 1e3
        bins = np.linspace(min(a.min(), b.min()), max(a.max(), b.max()) + 1e-9, 15)
        ax.hist(a, bins=bins, alpha=0.5, density=True, label="bags")
        ax.hist(b, bins=bins, alpha=0.5, density=True, label="plant")
        ax.set_title("L %d, R %d: dx (mm)" % (c.left, c.right), fontsize=8)
        ax.tick_params(labelsize=7)
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "steps_dx.png"), dpi=80)
    plt.close(fig)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.6))
    a1.plot(ac, "o-", label="bags")
    a1.plot(s_ac, "s--", label="plant")
    a1.set_xlabel("lag (frames)")
    a1.set_ylabel("forward-velocity autocorrelation")
    a1.legend()
    a2.plot([k for k, _, _ in ol], [1e3 * e for _, e, _ in ol], "o-", label="bags")
    a2.plot([k for k, _, _ in s_ol], [1e3 * e for _, e, _ in s_ol], "s--", label="plant")
    a2.set_xlabel("steps ahead")
    a2.set_ylabel("RMS distance from the table's prediction (mm)")
    a2.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "dynamics.png"), dpi=80)
    plt.close(fig)


def draw_run(out, lags, lac, sac, band, spec):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.6))
    a1.fill_between(lags, lac - band, lac + band, alpha=0.2, label="bags +- 2 sd (Bartlett)")
    a1.plot(lags, lac, "o-", ms=3, label="bags")
    a1.plot(lags, sac, "s--", ms=3, label="plant")
    a1.set_xlabel("lag (s)")
    a1.set_ylabel("speed-ratio autocorrelation")
    a1.legend(fontsize=8)
    (f, p), (sf, sp) = spec
    a2.semilogy(1 / f, p, label="bags")
    a2.semilogy(1 / sf, sp, "--", label="plant")
    a2.set_xlabel("period (s)")
    a2.set_ylabel("Lomb-Scargle power of the speed ratio")
    a2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "run_spectrum.png"), dpi=80)
    plt.close(fig)


def default_sim_collect():
    """PRISMBOT_LIB's prismbot_sim_collect, else the sourced workspace's (rosrun's way)."""
    d = os.environ.get("PRISMBOT_LIB", "")
    if d and os.access(os.path.join(d, "prismbot_sim_collect"), os.X_OK):
        return os.path.join(d, "prismbot_sim_collect")
    import roslib.packages
    found = roslib.packages.find_node("prismbot", "prismbot_sim_collect")
    return found[0] if found else "prismbot_sim_collect"


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("bags", nargs="+", help="collection bags the plant should describe")
    p.add_argument("--plant", required=True, help="plant file (e.g. from fit_plant)")
    p.add_argument("--out", required=True, help="folder for the report and plots")
    p.add_argument("--sim-collect", default=default_sim_collect(), help="prismbot_sim_collect binary")
    p.add_argument("--seed", type=int, default=2, help="seed of the plant's collection [2]")
    p.add_argument("--dt", type=float, default=0.5)
    p.add_argument("--no-plots", action="store_true")
    p.add_argument("--collections", type=int, default=5,
                   help="collections of the plant whose scatter judges the effects [5]")
    p.add_argument("--replay", action="append", default=[], metavar="RUN.bag",
                   help="an experiment bag (tracking, reference_path, cmd) whose controller is "
                   "re-run on the plant, its RMS errors beside the recorded ones; repeatable")
    p.add_argument("--controller", default="diff_drive",
                   help="the replayed runs' controller (prismbot_eval --controller) [diff_drive]")
    p.add_argument("--params", help="its parameters (prismbot_eval --params) [its default]")
    p.add_argument("--replay-seeds", type=int, default=20, help="seeds of each replay [20]")
    args = p.parse_args(argv)
    try:
        replays = []
        if args.replay:
            evaluate = built.program("prismbot_eval", "validate_plant --replay")
            replays = [(b, args.controller, args.params, args.replay_seeds, evaluate)
                       for b in args.replay]
        report, lines = validate(args.bags, args.plant, args.sim_collect, args.out, args.dt,
                                 args.seed, not args.no_plots, replays, max(1, args.collections))
    except (BagError, ValueError, OSError, subprocess.CalledProcessError) as e:
        sys.exit("validate_plant: %s" % e)
    print("\n".join(lines))
    print("wrote %s" % report)
    return 0


if __name__ == "__main__":
    sys.exit(main())
