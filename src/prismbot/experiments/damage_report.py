"""The re-learning-after-damage report: the tuned baseline with its old gains
on the intact and on the damaged robot, the MDP on the model of the intact
robot, and the MDP after a fresh collection and fit on the damaged robot, with
the robot time the fresh data took. Rows come from prismbot_eval --json files."""
import argparse
import sys

from prismbot.bags.bag_steps import BagError, open_bag
from prismbot.experiments.thesis_table import ours_from_eval


def robot_minutes(bag_path):
    """Minutes from the first to the last message of a collection bag."""
    with open_bag(bag_path) as bag:
        return (bag.get_end_time() - bag.get_start_time()) / 60.0


def render(rows, minutes, regime):
    lines = ["Figure-8, %s, mean over the seeds of prismbot_eval; damaged robot: "
             "config/plant_damaged_leg.yaml (right side at 75 %%, 1.5 x the spread)." % regime, "",
             "| controller | robot | RMS cross-track (mm) | RMS heading (rad) | mean speed (mm/s) |",
             "|---|---|---|---|---|"]
    for label, robot, (cte, hdg, speed) in rows:
        lines.append("| %s | %s | %.2f | %.3f | %.1f |" % (label, robot, cte, hdg, speed))
    lines += ["", "The fresh data: %.1f minutes of robot time (one collection run)." % minutes]
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--row", nargs=3, action="append", metavar=("LABEL", "ROBOT", "JSON"),
                   required=True, help="one row: controller label, robot, prismbot_eval --json")
    p.add_argument("--collection", required=True, help="the fresh collection bag")
    p.add_argument("--regime", default="one command per 0.5 s model step")
    args = p.parse_args(argv)
    try:
        rows = [(label, robot, ours_from_eval(path)[:3]) for label, robot, path in args.row]
        minutes = robot_minutes(args.collection)
    except (OSError, ValueError, KeyError, BagError) as e:
        sys.exit("damage_report: %s" % e)
    print(render(rows, minutes, args.regime))


if __name__ == "__main__":
    sys.exit(main())
