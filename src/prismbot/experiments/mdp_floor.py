"""Is a robot's path error its planner's or its own? The MDP runs on the
figure-8, started facing its travel, with the plant's noise and every effect
off (prismbot_eval --disable all: the robot moves by its table's means and
nothing else) and the solves not charged, over a grid of the cost's weights
and once on a planning grid far finer and a horizon longer than the
controller's. What every candidate still misses is the robot's geometry with
one command a step, not noise, a weight or the grid. Prints each candidate
and the lowest; with --bar, whether any candidate meets it."""
import argparse
import os
import subprocess
import sys
import tempfile

import roslib.packages
import rospy
import yaml

from prismbot.experiments.tune_mdp import candidates, first_batch, named, numbers
from prismbot import share

CONFIG = share.config()
# The finest planning the evaluator can afford when its solves are not charged
# (--planner-time 0): 1.5 mm cells over the same 120 mm, 2.5-degree headings,
# 24 steps, every step on the fine grid.
FINEST = {"cell": 0.0015, "nx": 81, "ny": 81, "nh": 144, "horizon": 24, "coarse_from": 0}


def run(binary, plant, model, params, seeds, command_period):
    """(rms cross-track m, mean speed m/s, runs completed, runs) of the MDP with these params."""
    batch = first_batch(binary, [
        "--plant", plant, "--model", model, "--params", params, "--controller", "mdp", "--seeds",
        str(seeds), "--command-period", str(command_period), "--start-facing", "travel",
        "--disable", "all", "--planner-time", "0"])
    mean = batch["mean"]
    done = sum(1 for r in batch["per_seed"] if r["completed"])
    return mean["rms_cross_track_m"], mean["mean_speed_mps"], done, len(batch["per_seed"])


def finished(result):
    """Whether a run's result completed every lap."""
    return result[2] == result[3]


def floor(binary, plant, model, base, grid, seeds, command_period, log=print):
    """Every candidate's (values, result), the base file's fields changed by each of the grid's
    combinations and then by FINEST; the lowest error of those that complete every run."""
    with open(base) as f:
        params = yaml.safe_load(f)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        file = os.path.join(tmp, "mdp.yaml")
        for values in list(candidates(grid)) + [FINEST]:
            unknown = sorted(set(values) - set(params["mdp"]))
            if unknown:
                raise KeyError("%s has no mdp field %s" % (base, ", ".join(unknown)))
            with open(file, "w") as f:
                yaml.safe_dump({"mdp": dict(params["mdp"], **values)}, f)
            result = run(binary, plant, model, file, seeds, command_period)
            rows.append((values, result))
            log("%s: %.2f mm at %.2f mm/s, %d/%d laps" % (
                named(values), result[0] * 1e3, result[1] * 1e3, result[2], result[3]))
    complete = [r for r in rows if finished(r[1])]
    return rows, min(complete, key=lambda r: r[1][0]) if complete else None


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--plant", required=True, help="the robot's plant file (config/plant_*.yaml)")
    p.add_argument("--model", required=True, help="the model file the MDP plans on")
    p.add_argument("--params", default=os.path.join(CONFIG, "mdp_step_any_robot.yaml"),
                   help="the controller's parameter file whose fields the candidates change")
    p.add_argument("--eval",
                   help="the prismbot_eval binary (default: the built one, as rosrun finds it)")
    p.add_argument("--seeds", type=int, default=3)
    p.add_argument("--command-period", type=float, default=0.5,
                   help="s a command is held (0.5: one command a model step)")
    p.add_argument("--w1", type=numbers, default=[0, 300, 1000])
    p.add_argument("--w1-squared", type=numbers, default=[0, 100000, 1000000])
    p.add_argument("--w-progress", type=numbers, default=[0, 150, 600])
    p.add_argument("--discount", type=numbers, default=[0.95, 0.99])
    p.add_argument("--min-travel", type=numbers, help="m (default: the file's)")
    p.add_argument("--bar", type=float, help="mm: say whether any candidate is at or under it")
    args = p.parse_args(rospy.myargv(sys.argv if argv is None else argv)[1:])
    grid = {"w1": args.w1, "w1_squared": args.w1_squared, "w_progress": args.w_progress,
            "discount": args.discount}
    if args.min_travel:
        grid["min_travel"] = args.min_travel
    built = roslib.packages.find_node("prismbot", "prismbot_eval")
    binary = args.eval or (built[0] if built else "prismbot_eval")
    try:
        rows, best = floor(binary, args.plant, args.model, args.params, grid, args.seeds,
                           args.command_period)
    except (KeyError, subprocess.CalledProcessError) as e:
        sys.exit("mdp_floor: %s" % e)
    if best is None:
        print("lowest: no candidate completes every run")
        return 1
    values, (error, speed, _, _) = best
    print("lowest of %d candidates, noise and every effect off: %.2f mm at %.2f mm/s (%s)" % (
        len(rows), error * 1e3, speed * 1e3, named(values)))
    if args.bar is not None:
        under = sum(1 for _, r in rows if finished(r) and r[0] * 1e3 <= args.bar)
        print("bar %.2f mm: %s" % (args.bar, "%d candidates meet it" % under if under else
                                  "no candidate meets it, even without noise"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
