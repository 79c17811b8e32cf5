"""The morphology experiment's table (tools/morphology_experiment.sh): per
robot, the minutes of robot time its collection took, the differential drive
with the thesis' assignment of motors to sides and with the best assignment
(each tuned on the robot), and the MDP on the Gaussian table and the network
fitted to its collection. Rows come from prismbot_eval --json files."""
import argparse
import json
import sys

from prismbot.bag_steps import BagError
from prismbot.damage_report import robot_minutes


def result(path):
    """(RMS cross-track mm, speed mm/s, runs completed, runs) of a prismbot_eval --json file."""
    with open(path) as f:
        run = json.load(f)["runs"][0]
    done = sum(1 for r in run["per_seed"] if r["completed"])
    return (1e3 * run["mean"]["rms_cross_track_m"], 1e3 * run["mean"]["mean_speed_mps"], done,
            len(run["per_seed"]))


def cell(r):
    cte, speed, done, runs = r
    if done < runs:
        return "fails (%d/%d laps; %.1f mm)" % (done, runs, cte)
    return "%.2f at %.1f" % (cte, speed)


def render(rows, regime):
    lines = ["Figure-8, %s, 10 evaluation seeds, RMS cross-track mm at mean speed mm/s "
             "(prismbot_eval); each controller tuned or fitted on the robot itself." % regime, "",
             "| robot | collection (min of robot time) | diff drive, thesis sides | diff drive, "
             "best sides | MDP, Gaussian table | MDP, network |", "|---|---|---|---|---|---|"]
    for robot, minutes, default, best, best_sign, table, net in rows:
        lines.append("| %s | %.1f | %s | %s (steer_sign %s) | %s | %s |" % (
            robot, minutes, cell(default), cell(best), best_sign, cell(table), cell(net)))
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--row", nargs=6, action="append", required=True,
                   metavar=("ROBOT", "BAG", "DD_THESIS_SIDES", "DD_SWAPPED", "MDP_TABLE", "MDP_NET"),
                   help="one robot: its name, collection bag and four prismbot_eval --json files")
    p.add_argument("--regime", default="one command per 0.5 s model step")
    args = p.parse_args(argv)
    rows = []
    try:
        for robot, bag, dd, swapped, table, net in args.row:
            default, flipped = result(dd), result(swapped)
            # The better assignment: more laps completed, then the smaller error.
            key = lambda r: (-r[2], r[0])
            best, sign = (default, "1") if key(default) <= key(flipped) else (flipped, "-1")
            rows.append((robot, robot_minutes(bag), default, best, sign, result(table),
                         result(net)))
    except (OSError, ValueError, KeyError, BagError) as e:
        sys.exit("morphology_report: %s" % e)
    print(render(rows, args.regime))
    return 0


if __name__ == "__main__":
    sys.exit(main())
