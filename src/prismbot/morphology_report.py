"""The morphology experiment's table (tools/morphology_experiment.sh): per
robot, its motor count, the minutes of robot time its collection took, the
differential drive with the thesis' assignment of motors to sides and with the
best of every assignment (each tuned on the robot), and the MDP on the Gaussian table and the network
fitted to its collection. Rows come from prismbot_eval --json files."""
import argparse
import json
import sys

import yaml

from prismbot.bag_steps import BagError
from prismbot.damage_report import robot_minutes


def result(path):
    """(RMS cross-track mm, speed mm/s, runs completed, runs, median solve ms or None) of a
    prismbot_eval --json file."""
    with open(path) as f:
        run = json.load(f)["runs"][0]
    done = sum(1 for r in run["per_seed"] if r["completed"])
    planner = run.get("planner")
    solve = 1e3 * planner["solve_median_s"] if planner else None
    return (1e3 * run["mean"]["rms_cross_track_m"], 1e3 * run["mean"]["mean_speed_mps"], done,
            len(run["per_seed"]), solve)


def sides(params):
    """'left_motor/right_motor' of a tuned diff-drive parameter file."""
    with open(params) as f:
        d = yaml.safe_load(f)["diff_drive"]
    return "%d/%d" % (d.get("left_motor", 0), d.get("right_motor", 1))


def cell(r):
    cte, speed, done, runs, solve = r
    text = ("fails (%d/%d laps; %.1f mm)" % (done, runs, cte) if done < runs
            else "%.2f at %.1f" % (cte, speed))
    return text + ("; solve %.1f ms" % solve if solve is not None else "")


def render(rows, regime):
    lines = ["Figure-8, %s, 10 evaluation seeds, RMS cross-track mm at mean speed mm/s "
             "(prismbot_eval; the MDP's median solve from the robot's state, charged); each "
             "controller tuned or fitted on the robot itself." % regime, "",
             "| robot | motors | collection (min of robot time) | diff drive, thesis sides (motors "
             "0/1) | diff drive, best sides (left/right motor) | MDP, Gaussian table | MDP, "
             "network |", "|---|---|---|---|---|---|---|"]
    for robot, motors, minutes, default, best, best_sides, table, net in rows:
        # The tuner writes no gains when no assignment completes: the thesis robot's are run.
        sides_note = best_sides if best[2] == best[3] else "no assignment completes"
        lines.append("| %s | %d | %.1f | %s | %s (%s) | %s | %s |" % (
            robot, motors, minutes, cell(default), cell(best), sides_note, cell(table), cell(net)))
    return "\n".join(lines)


def motors_of(bag):
    from prismbot.bag_steps import read_bags
    return read_bags([bag]).commands.values.shape[1]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--row", nargs=7, action="append", required=True,
                   metavar=("ROBOT", "BAG", "DD_THESIS_SIDES", "DD_BEST", "DD_BEST_PARAMS",
                            "MDP_TABLE", "MDP_NET"),
                   help="one robot: its name, collection bag, the diff drive's prismbot_eval "
                   "--json files (thesis sides, best sides), the best's parameter file, and the "
                   "MDP's two --json files")
    p.add_argument("--regime", default="one command per 0.5 s model step")
    args = p.parse_args(argv)
    rows = []
    try:
        for robot, bag, dd, best, best_params, table, net in args.row:
            rows.append((robot, motors_of(bag), robot_minutes(bag), result(dd), result(best),
                         sides(best_params), result(table), result(net)))
    except (OSError, ValueError, KeyError, BagError, yaml.YAMLError) as e:
        sys.exit("morphology_report: %s" % e)
    print(render(rows, args.regime))
    return 0


if __name__ == "__main__":
    sys.exit(main())
