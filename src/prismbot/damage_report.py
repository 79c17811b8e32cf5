"""The re-learning-after-damage report: the tuned baseline with its old gains
on the intact and on the damaged robot, the MDP on the model of the intact
robot, and the MDP after a fresh collection and fit on the damaged robot, with
the robot time the fresh data took. Rows come from prismbot_eval --json files."""
import argparse
import json
import sys


def load(path):
    with open(path) as f:
        m = json.load(f)["runs"][0]["mean"]
    return 1e3 * m["rms_cross_track_m"], m["rms_heading_rad"], 1e3 * m["mean_speed_mps"]


def robot_minutes(bag_path):
    """Minutes from the first to the last message of a collection bag."""
    import rosbag
    with rosbag.Bag(bag_path, "r") as bag:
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
        rows = [(label, robot, load(path)) for label, robot, path in args.row]
        minutes = robot_minutes(args.collection)
    except (OSError, ValueError, KeyError) as e:
        sys.exit("damage_report: %s" % e)
    except Exception as e:  # rosbag's own errors
        sys.exit("damage_report: %s: %s" % (args.collection, e))
    print(render(rows, minutes, args.regime))


if __name__ == "__main__":
    main()
