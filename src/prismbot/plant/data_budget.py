"""How much robot time each parameter fit_plant identifies needs: collects a
plant with prismbot_sim_collect at several sizes (--repeats steps per pair),
identifies each collection with fit_plant's code, and prints per parameter its
standard error (or "-" where the bag cannot tell) against the collection's
robot minutes, as a markdown table. A lab reads off what to record for the
precision it needs. Offline: no ROS master."""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np

from prismbot import built, share
from prismbot.bags.bag_steps import read_bags
from prismbot.plant.fit_plant import MOVING, identify, speed_of

# (estimate key, row label, unit, scale)
ROWS = (("jitter_position", "motion-capture jitter", "mm", 1e3),
        ("onset", "command to motion", "ms", 1e3),
        ("stop", "stop command to still", "ms", 1e3),
        ("noise_tau", "disturbance correlation time", "s", 1.0),
        ("lurch_period", "lurch period", "s", 1.0),
        ("lurch_depth", "lurch depth", "", 1.0),
        ("drift", "drift of the step length", "/min", 1.0))


def budget_column(plant, repeats, seed, folder, sim_collect):
    bag = os.path.join(folder, "collect_%d.bag" % repeats)
    subprocess.run([sim_collect, "--out", bag, "--plant", plant, "--repeats", str(repeats),
                    "--seed", str(seed), "--quiet"], check=True, stdout=subprocess.DEVNULL)
    cells, found, _, _ = identify([bag])
    minutes = read_bags([bag]).command_seconds() / 60.0
    # The table: the median standard error of a moving pair's mean step (mm).
    speed = speed_of(cells, 0.5)  # identify's step, 0.5 s
    moving = [c for c in cells if speed[(c.left, c.right)] > 2 * MOVING]
    table_se = float(np.median([c.std[0] / np.sqrt(c.n) for c in moving])) * 1e3
    column = {"table": "%.3f" % table_se}
    for key, _, _, scale in ROWS:
        e = found[key]
        column[key] = ("%.3g" % (e.se * scale)) if e.known() else "-"
    return minutes, column


def table(columns):
    head = "| standard error of | " + " | ".join("%.1f min" % m for m, _ in columns) + " |"
    lines = [head, "|---|" + "---|" * len(columns),
             "| the table's moving mean step, dx (mm, median pair) | " +
             " | ".join(c["table"] for _, c in columns) + " |"]
    for key, label, unit, _ in ROWS:
        lines.append("| %s%s | %s |" % (label, " (%s)" % unit if unit else "",
                                         " | ".join(c[key] for _, c in columns)))
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--plant", default=share.config("plant_default.yaml"),
                   help="the robot to collect [config/plant_default.yaml]")
    p.add_argument("--repeats", default="10,20,40,80",
                   help="steps per pair of each collection (fit_plant needs 5 usable of "
                   "every pair) [10,20,40,80]")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", help="folder for the bags [a temporary one]")
    args = p.parse_args(argv)
    sizes = [int(v) for v in args.repeats.split(",")]
    folder = args.out or tempfile.mkdtemp(prefix="data_budget_")
    os.makedirs(folder, exist_ok=True)
    sim_collect = built.program("prismbot_sim_collect", "data_budget")
    columns = []
    for n in sizes:
        columns.append(budget_column(args.plant, n, args.seed, folder, sim_collect))
        print("collected and identified %d steps per pair (%.1f min of robot time)"
              % (n, columns[-1][0]), file=sys.stderr)
    print(table(columns))
    return 0


if __name__ == "__main__":
    sys.exit(main())
