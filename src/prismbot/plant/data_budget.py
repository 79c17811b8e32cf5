"""How much robot time each parameter fit_plant identifies needs: collects a
plant with prismbot_sim_collect at several sizes (--repeats steps per pair),
identifies each collection with fit_plant's code, and prints per parameter its
standard error (or "-" where the bag cannot tell) against the collection's
robot minutes, as a markdown table. With --joint the effects' rows are the
joint fit's (fit_plant's default: simulate-and-match, its standard errors
over the binding's slopes; minutes a column, not seconds), and the drain is
a row. A lab reads off what to record for the precision it needs. Offline:
no ROS master."""
import argparse
import os
import sys
import tempfile

import numpy as np
import yaml

from prismbot import built, share
from prismbot.plant.sim_collect import collect, options
from prismbot.plant.fit_plant import MOVING, identify, plant_document, speed_of

# (estimate key, row label, unit, scale)
ROWS = (("jitter_position", "motion-capture jitter", "mm", 1e3),
        ("onset", "command to motion", "ms", 1e3),
        ("stop", "stop command to still", "ms", 1e3),
        ("noise_tau", "disturbance correlation time", "s", 1.0),
        ("lurch_period", "lurch period", "s", 1.0),
        ("lurch_depth", "lurch depth", "", 1.0),
        ("drift", "drift of the step length", "/min", 1.0))
# The joint fit's own rows: the battery's drain (charge per min) is its own parameter.
JOINT_ROWS = ROWS + (("drain", "battery drain (joint fit)", "/min", 1.0),)


def joint_text(e, scale):
    """A joint estimate's standard error, or the range an unknown one leaves, or -."""
    if e.known():
        return "%.3g" % (e.se * scale)
    if e.bounds is not None:
        return "range %.3g-%.3g" % (e.bounds[0] * scale, e.bounds[1] * scale)
    return "-"


def budget_column(plant, repeats, seed, folder, sim_collect, joint=False):
    bag = os.path.join(folder, "collect_%d.bag" % repeats)
    collect(sim_collect, plant, bag, seed, options(repeats=repeats))
    cells, found, steps, run = identify([bag])
    minutes = run.command_seconds() / 60.0
    # The table: the median standard error of a moving pair's mean step (mm).
    speed = speed_of(cells, 0.5)  # identify's step, 0.5 s
    moving = [c for c in cells if speed[(c.left, c.right)] > 2 * MOVING]
    table_se = float(np.median([c.std[0] / np.sqrt(c.n) for c in moving])) * 1e3
    column = {"table": "%.3f" % table_se}
    for key, _, _, scale in ROWS:
        e = found[key]
        column[key] = ("%.3g" % (e.se * scale)) if e.known() else "-"
    if joint:
        from prismbot.plant import joint_fit
        with open(plant) as f:
            base = yaml.safe_load(f)
        doc = plant_document(cells, found, base, "budget", 0.5, [bag])
        _, estimates, _, _, _ = joint_fit.run_match(doc, found, cells, steps, 0.5, sim_collect,
                                                     log=lambda m: None, run=run)
        for key, _, _, scale in JOINT_ROWS:
            if key in estimates:
                column[key] = joint_text(estimates[key], scale)
        column.setdefault("drain", "-")
    return minutes, column


def table(columns, rows=ROWS):
    head = "| standard error of | " + " | ".join("%.1f min" % m for m, _ in columns) + " |"
    lines = [head, "|---|" + "---|" * len(columns),
             "| the table's moving mean step, dx (mm, median pair) | " +
             " | ".join(c["table"] for _, c in columns) + " |"]
    for key, label, unit, _ in rows:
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
    p.add_argument("--joint", action="store_true",
                   help="the effects' standard errors from the joint fit, as fit_plant gives "
                   "them (minutes a column)")
    args = p.parse_args(argv)
    sizes = [int(v) for v in args.repeats.split(",")]
    folder = args.out or tempfile.mkdtemp(prefix="data_budget_")
    os.makedirs(folder, exist_ok=True)
    sim_collect = built.program("prismbot_sim_collect", "data_budget")
    columns = []
    for n in sizes:
        columns.append(budget_column(args.plant, n, args.seed, folder, sim_collect, args.joint))
        print("collected and identified %d steps per pair (%.1f min of robot time)"
              % (n, columns[-1][0]), file=sys.stderr)
    print(table(columns, JOINT_ROWS if args.joint else ROWS))
    return 0


if __name__ == "__main__":
    sys.exit(main())
