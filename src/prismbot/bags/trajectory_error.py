"""Where a run's cross-track error comes from, from prismbot_eval --trajectory
files: per file and controller label, the RMS cross-track error (mm) over the
whole run, over its first SECONDS (the start: the robot settling onto the
path from the start pose) and over the rest, and the signed mean of the rest
(its bias, left +). Each is over every seed's poses together: the RMS of
them all, which is never below the mean of the seeds' RMS that prismbot_eval
prints (a bad seed weighs more). The trace's poses are evenly spaced in time
(--trajectory keeps one each 0.1 s), so for one seed it is prismbot_eval's
figure to within the sampling.

  trajectory_error runs/step_figure8_mdp_gaussian_table.csv --start 10
"""
import argparse
import math
import sys
from collections import defaultdict

from prismbot.experiments.plot_trajectories import read_trajectories


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else float("nan")


def split_errors(runs, start):
    """{label: (start, rest)} cross-track errors in metres, pooled over seeds;
    start: the poses before `start` seconds of each run."""
    out = defaultdict(lambda: ([], []))
    for (label, _seed), poses in sorted(runs.items()):
        first, rest = out[label]
        for t, _x, _y, cross_track, _progress in poses:
            (first if t < start else rest).append(cross_track)
    return dict(out)


def rows(files, start):
    """One (file, label, rms all, rms start, rms rest, mean rest, poses) per label, mm."""
    table = []
    for name in files:
        _ref, runs = read_trajectories(name)
        for label, (first, rest) in split_errors(runs, start).items():
            mean = 1e3 * sum(rest) / len(rest) if rest else float("nan")
            table.append((name, label, 1e3 * rms(first + rest), 1e3 * rms(first),
                          1e3 * rms(rest), mean, len(first) + len(rest)))
    return table


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("files", nargs="+", help="prismbot_eval --trajectory CSV files")
    p.add_argument("--start", type=float, default=10.0,
                   help="seconds of each run counted as its start [10]")
    args = p.parse_args(argv)
    if not args.start >= 0:
        p.error("--start: %r is not a number of seconds >= 0" % args.start)
    try:
        table = rows(args.files, args.start)
    except (OSError, ValueError) as e:
        sys.exit("trajectory_error: %s" % e)
    print("RMS cross-track mm: the whole run, its first %g s, the rest; the rest's mean "
          "(left +)" % args.start)
    print("%-48s %-16s %7s %7s %7s %7s %7s" % ("file", "label", "all", "start", "rest",
                                              "mean", "poses"))
    for name, label, every, first, rest, mean, poses in table:
        print("%-48s %-16s %7.2f %7.2f %7.2f %7.2f %7d" % (name[-48:], label, every, first, rest,
                                                        mean, poses))
    return 0


if __name__ == "__main__":
    sys.exit(main())
