"""Trajectory plots from prismbot_eval --trajectory files: per file, the
reference path and each run's positions (x, y in metres, world frame), one
panel per file, one colour per controller label, and a second row of panels
with each run's cross-track error (mm) against the distance along the path.

  plot_trajectories A.csv B.csv --titles "diff drive" "MDP" --out robot.png
"""
import argparse
import csv
import sys
from collections import defaultdict


def read_trajectories(path):
    """(path points [(x, y)], {(label, seed): [(t, x, y, cross_track, progress)]}) of one
    file; raises ValueError naming the file and line on a malformed row."""
    ref, runs = [], defaultdict(list)
    with open(path) as f:
        reader = csv.DictReader(f)
        need = {"kind", "label", "seed", "t", "x", "y", "cross_track", "progress"}
        if not need <= set(reader.fieldnames or []):
            raise ValueError("%s: not a prismbot_eval --trajectory file (columns %s)"
                             % (path, ", ".join(reader.fieldnames or [])))
        for line, row in enumerate(reader, start=2):
            try:
                if row["kind"] == "path":
                    ref.append((float(row["x"]), float(row["y"])))
                elif row["kind"] == "pose":
                    runs[(row["label"], int(row["seed"]))].append(
                        tuple(float(row[k]) for k in ("t", "x", "y", "cross_track", "progress")))
                else:
                    raise ValueError("kind %r is neither path nor pose" % row["kind"])
            except (TypeError, ValueError) as e:
                raise ValueError("%s line %d: %s" % (path, line, e))
    if not ref:
        raise ValueError("%s: no path rows" % path)
    return ref, runs


def plot(files, titles, out, seeds=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, len(files), figsize=(4.6 * len(files), 6.2), squeeze=False,
                             gridspec_kw={"height_ratios": [1.7, 1]})
    for col, (name, title) in enumerate(zip(files, titles)):
        ref, runs = read_trajectories(name)
        top, bottom = axes[0][col], axes[1][col]
        top.plot([p[0] for p in ref], [p[1] for p in ref], color="0.6", lw=3, label="path")
        for i, ((label, seed), pts) in enumerate(sorted(runs.items())):
            if seeds and seed not in seeds:
                continue
            top.plot([p[1] for p in pts], [p[2] for p in pts], lw=0.8, color="C%d" % (i % 10),
                     label="seed %d" % seed)
            bottom.plot([p[4] for p in pts], [1e3 * p[3] for p in pts], lw=0.6,
                        color="C%d" % (i % 10))
        top.set_title(title, fontsize=9)
        top.set_aspect("equal")
        top.set_xlabel("x (m)")
        top.set_ylabel("y (m)")
        bottom.set_xlabel("along the path (m)")
        bottom.set_ylabel("cross-track (mm)")
        bottom.axhline(0, color="0.6", lw=0.5)
    axes[0][0].legend(fontsize=6, loc="best")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("files", nargs="+", help="prismbot_eval --trajectory CSV files")
    p.add_argument("--titles", nargs="+", help="a panel title per file [the file names]")
    p.add_argument("--seeds", help="comma-separated seeds to draw [all]")
    p.add_argument("--out", required=True, help="the PNG to write")
    args = p.parse_args(argv)
    titles = args.titles or args.files
    if len(titles) != len(args.files):
        p.error("--titles: %d titles for %d files" % (len(titles), len(args.files)))
    seeds = {int(s) for s in args.seeds.split(",")} if args.seeds else None
    try:
        plot(args.files, titles, args.out, seeds)
    except (OSError, ValueError) as e:
        sys.exit("plot_trajectories: %s" % e)
    return 0


if __name__ == "__main__":
    sys.exit(main())
