"""The collection a new robot gets before its first fit: a grid of PWM
levels on every motor, each command held one 0.5 s step `repeats` times, at
most about 5 minutes of robot time (the morphology issue's budget: the
thesis' 3.5 minutes for two motors). Two motors: the thesis' 4 levels, 16
pairs x 20 steps. Three: 64 x 6. Four would get 256 x 2, too few for a
table's spread: their grid leaves out 10000, the level at which Table 5.1's
motors do not move the robot (its (0, 10000) and (10000, 10000) rows are the
robot at rest), for 81 x 7. One source for tools/morphology_experiment.sh and
scripts/design_loop: `python3 -m prismbot.design.collection_plan MOTORS`
prints the levels and the repeats."""
import argparse
import sys

from prismbot.plant.sim_collect import options

THESIS_LEVELS = (0, 10000, 20000, 30000)  # PWM: Table 5.1's


def plan(motors):
    """(levels, repeats) of a robot of 2-4 motors."""
    if motors == 2:
        return THESIS_LEVELS, 20
    if motors == 3:
        return THESIS_LEVELS, 6
    if motors == 4:
        return (0, 20000, 30000), 7
    raise ValueError("a collection plan is for 2 to 4 motors, not %r" % (motors,))


def sim_options(motors):
    """prismbot_sim_collect's options for the plan (brought back from the edge by the steps
    seen, which any placement allows)."""
    levels, repeats = plan(motors)
    return options(repeats=repeats, levels=levels, return_to="seen")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("motors", type=int, help="the robot's motors (2 to 4)")
    a = p.parse_args(argv)
    try:
        levels, repeats = plan(a.motors)
    except ValueError as e:
        p.error(str(e))
    print("%s %d" % (",".join(str(v) for v in levels), repeats))
    return 0


if __name__ == "__main__":
    sys.exit(main())
