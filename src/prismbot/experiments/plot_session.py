"""The MDP's session estimate over a run, from a prismbot_eval --session-trace
file: the rotation (the rigid body's heading offset as the steps show it),
the speed scale and the turn bias, each with its 2-sd band, over the first
--seconds of each run; a dashed line at the truth where it is given.

  prismbot_eval --plant P --controller mdp --model M --command-period 0.5 \\
      --seeds 3 --session-trace session.csv
  plot_session session.csv --truth-rotation -0.4 --out session.png
"""
import argparse
import csv
import sys
from collections import defaultdict

FIELDS = ("t", "rotation", "rotation_sd", "scale", "scale_sd", "curvature", "curvature_sd")


def read_session(path):
    """{(label, seed): {field: [values]}} of a --session-trace file; ValueError names the line."""
    runs = defaultdict(lambda: defaultdict(list))
    with open(path) as f:
        reader = csv.DictReader(f)
        missing = set(FIELDS + ("label", "seed")) - set(reader.fieldnames or [])
        if missing:
            raise ValueError("%s: not a --session-trace file (no %s)" % (
                path, ", ".join(sorted(missing))))
        for line, row in enumerate(reader, start=2):
            try:
                key = (row["label"], int(row["seed"]))
                for k in FIELDS:
                    runs[key][k].append(float(row[k]))
            except (TypeError, ValueError) as e:
                raise ValueError("%s line %d: %s" % (path, line, e))
    if not runs:
        raise ValueError("%s: no estimates (was the session model on?)" % path)
    return runs


def plot(runs, out, seconds=60.0, truth=None, title=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    truth = truth or {}
    panels = [("rotation", "rotation (rad)"), ("scale", "speed scale"),
              ("curvature", "turn bias (rad/m)")]
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 8), sharex=True)
    for (label, seed), r in sorted(runs.items()):
        t = [x for x in r["t"] if x <= seconds]
        n = len(t)
        for ax, (k, name) in zip(axes, panels):
            v, sd = r[k][:n], r[k + "_sd"][:n]
            line, = ax.plot(t, v, label="%s seed %d" % (label, seed))
            ax.fill_between(t, [a - 2 * b for a, b in zip(v, sd)],
                            [a + 2 * b for a, b in zip(v, sd)], color=line.get_color(), alpha=0.2)
            ax.set_ylabel(name)
    for ax, (k, _) in zip(axes, panels):
        if k in truth:
            ax.axhline(truth[k], color="k", linestyle="--", linewidth=1, label="truth")
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8, loc="best")
    axes[-1].set_xlabel("time (s)")
    axes[0].set_title(title or "session estimate and its 2-sd band")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("trace", help="a prismbot_eval --session-trace CSV")
    p.add_argument("--out", default="session.png")
    p.add_argument("--seconds", type=float, default=60.0, help="how much of each run")
    p.add_argument("--truth-rotation", type=float, help="rad: the robot's rotation, if known")
    p.add_argument("--truth-scale", type=float)
    p.add_argument("--truth-curvature", type=float, help="rad/m")
    p.add_argument("--title")
    a = p.parse_args(argv)
    try:
        runs = read_session(a.trace)
    except (OSError, ValueError) as e:
        print("plot_session: %s" % e, file=sys.stderr)
        return 2
    truth = {k: v for k, v in (("rotation", a.truth_rotation), ("scale", a.truth_scale),
                               ("curvature", a.truth_curvature)) if v is not None}
    plot(runs, a.out, a.seconds, truth, a.title)
    print("plot_session: %s" % a.out)
    return 0
