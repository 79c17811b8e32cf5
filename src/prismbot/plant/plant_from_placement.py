"""A simulated Prism bot for any placement of its motors, predicted from the
thesis robot's Table 5.1 (the only measurement of a real robot there is).

The model, and what it assumes:

1. Each motor on its own moves the robot as the thesis motor it is built
   like (`like: left` or `like: right`, the same motor, mass and legs) moves the
   thesis robot, less the robot's step at rest, with its push turned by the
   angle between its spin axis and that motor's (axis_i vs the thesis motor's
   axis). Its turn is the moment of its push about the robot's centre times
   one constant of the body, k (p x f), plus a torque of its own that moves
   with the motor. k comes from the thesis motors' difference in turn against
   their difference in moment, least squares over the levels (their own
   torques taken to cancel on average); each motor's own torque at each level
   is what k leaves of its row. Placing a motor elsewhere changes its moment
   and keeps its torque. (The thesis gives no dimensions: the thesis robot's
   file states the motors' positions it assumes.)
2. Two motors running together add a pair term: the thesis' interaction
   (its two-motor row less its two single-motor rows, plus the rest row),
   turned by the angle between the pair's baseline and the thesis pair's
   (left motor to right motor). The turn's part does not depend on the
   distance. Pairs interact only two at a time (three or four motors: the sum
   over pairs). Two motors built alike use the interaction averaged over both
   orders.
3. Spreads: the rest variance plus each motor's extra variance (its thesis
   motor's single-motor row less the rest row, turned with its push), scaled
   per axis by how running with the others changes it. For a pair that is
   the thesis pair's ratio at those levels: its two-motor row's extra over
   the sum of its two single-motor rows' extras (two motors built alike: the
   ratio averaged over both orders). With more than one other motor running,
   a motor's scale is the others' ratios averaged, each weighted by that
   other motor's own extra (translation by the extra's trace, the turn by
   its own), so an idle motor changes nothing. A ratio is never negative, so
   no combination is steadier than the robot at rest. (Adding each pair's
   extra variance instead, as the means add, made most four-motor
   combinations, and the staggered robot's fast ones, steadier in the turn
   than the robot at rest: six pairs' negative interactions summed.)

For the thesis placement every term is the table's own, so it gives Table 5.1
back to the digit; any other placement is this model's prediction. The robot
file (config/robots/*.yaml, format prismbot-robot/1) gives the placement;
the thesis robot's file gives the reference. Writes a plant file (the format
of config/plant_default.yaml) for two motors, or prints the table for any
count (--print)."""
import argparse
import itertools
import math
import os
import sys

import numpy as np
import yaml

from prismbot.bags.robot_description import RobotError, load_robot
from prismbot import share

HERE = share.share_dir()
CONFIG = share.config()
class ThesisTable:
    """The observed table of a plant file (the thesis robot's): per (left, right)
    PWM level pair, the mean and variance of one step (dx, dy m; dyaw rad)."""

    def __init__(self, plant):
        t = plant["table"]
        self.levels = [int(v) for v in t["pwm_levels"]]
        self.dt = t["dt"]
        self.mean, self.var = {}, {}
        for c in t["cells"]:
            key = (int(c["left"]), int(c["right"]))
            self.mean[key] = np.array(c["mean"], float)
            self.var[key] = np.array(c["std"], float) ** 2

    def rest(self):
        return self.mean[(0, 0)], self.var[(0, 0)]


def rotation(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s], [s, c]])


def turned(v, angle):
    """A step (dx, dy, dyaw) with its translation turned by angle."""
    out = v.copy()
    out[:2] = rotation(angle) @ v[:2]
    return out


def turned_var(var, angle):
    """The diagonal of a (dx, dy) covariance diag(var) turned by angle; dyaw's as is."""
    r = rotation(angle)
    cov = r @ np.diag(var[:2]) @ r.T
    return np.array([cov[0, 0], cov[1, 1], var[2]])


def alone(like, u):
    """The thesis table's cell of the motor `like` (left or right) alone at level u."""
    return (u, 0) if like == "left" else (0, u)


def cross(p, f):
    return p[0] * f[1] - p[1] * f[0]


# The model's assumptions as factors on its terms (1: as the docstring says).
# A design search (scripts/design_robot) scores a placement over plants drawn
# with them in ranges, so it cannot exploit one guess.
ASSUMPTIONS = ("turn_per_moment", "pair_interaction", "spread")


class PlacementModel:
    """Steps of a robot from its motors' placement (module docstring).
    assumptions: factors on the model's terms, each 1 unless given:
    turn_per_moment on k (how much a push's moment turns the body: 1, and the
    thesis motors' torques are what k leaves of their rows), pair_interaction
    on every pair's term in the mean (assumption 2), spread on every motor's
    extra variance (assumption 3)."""

    def __init__(self, thesis_table, thesis_robot, robot, assumptions=None):
        unknown = sorted(set(assumptions or {}) - set(ASSUMPTIONS))
        if unknown:
            raise ValueError("unknown assumption %s (known: %s)" % (", ".join(unknown),
                                                                  ", ".join(ASSUMPTIONS)))
        self.assume = dict({a: 1.0 for a in ASSUMPTIONS}, **(assumptions or {}))
        self.t = thesis_table
        ref = {m["like"]: m for m in thesis_robot["motors"]}
        if set(ref) != {"left", "right"}:
            raise RobotError("the thesis robot needs one motor like left and one like right")
        self.ref = ref
        self.motors = robot["motors"]
        self.levels = self.t.levels
        # k (turn per unit moment, 1/m^2): the two thesis motors' difference in
        # turn against their difference in moment, least squares over the levels
        # (their own torques taken to cancel on average; their sum is too close
        # to zero to tell k by). Each motor's own torque per level is the rest.
        pl, pr = np.array(ref["left"]["position"], float), np.array(ref["right"]["position"], float)
        rest = self.t.mean[(0, 0)]
        single = {u: (self.t.mean[(u, 0)] - rest, self.t.mean[(0, u)] - rest) for u in self.levels}
        moments = {u: (cross(pl, fl[:2]), cross(pr, fr[:2])) for u, (fl, fr) in single.items()}
        num = sum((fr[2] - fl[2]) * (moments[u][1] - moments[u][0])
                  for u, (fl, fr) in single.items())
        den = sum((moments[u][1] - moments[u][0]) ** 2 for u in self.levels)
        if den <= 0:
            raise RobotError("the thesis motors' placement gives them no moment (positions?)")
        self.k = num / den
        self.torque = {u: {"left": fl[2] - self.k * moments[u][0],
                           "right": fr[2] - self.k * moments[u][1]}
                       for u, (fl, fr) in single.items()}
        self.baseline = pr - pl  # the thesis pair's, left motor to right motor

    def _axis_angle(self, m):
        ref = self.ref[m["like"]]["axis"]
        return math.atan2(m["axis"][1], m["axis"][0]) - math.atan2(ref[1], ref[0])

    def _single(self, m, u):
        """Motor m alone at level u: its step beyond the rest's, in the robot's frame."""
        step = turned(self.t.mean[alone(m["like"], u)] - self.t.rest()[0], self._axis_angle(m))
        k = self.k * self.assume["turn_per_moment"]
        step[2] = k * cross(np.array(m["position"], float), step[:2]) + self.torque[u][m["like"]]
        return step

    def _extra_var(self, like, u):
        """The thesis motor `like` alone at level u: its variance beyond the rest's, in its
        own frame (dx, dy along and across its push; dyaw)."""
        return self.assume["spread"] * self._thesis_extra(like, u)

    def _thesis_extra(self, like, u):
        """The same, as the thesis table has it (no assumption's factor)."""
        return np.maximum(self.t.var[alone(like, u)] - self.t.rest()[1], 0.0)

    def _thesis_ratio(self, ul, ur):
        """Per axis, the thesis pair's extra variance at (left ul, right ur) over the sum of
        its motors' extras alone (1 where neither adds any)."""
        singles = self._thesis_extra("left", ul) + self._thesis_extra("right", ur)
        both = self.t.var[(ul, ur)] - self.t.rest()[1]
        return np.where(singles > 0, np.maximum(both, 0.0) / np.where(singles > 0, singles, 1.0),
                        1.0)

    def _ratio(self, a, ua, b, ub):
        if a["like"] == b["like"]:
            return 0.5 * (self._thesis_ratio(ua, ub) + self._thesis_ratio(ub, ua))
        return self._thesis_ratio(ua, ub) if a["like"] == "left" else self._thesis_ratio(ub, ua)

    def _interaction(self, ul, ur):
        """The thesis pair's interaction in the mean at (left ul, right ur)."""
        t = self.t
        return t.mean[(ul, ur)] - t.mean[(ul, 0)] - t.mean[(0, ur)] + t.mean[(0, 0)]

    def _pair(self, a, ua, b, ub):
        """The pair's interaction in the mean, turned with the pair's baseline."""
        pa, pb = np.array(a["position"], float), np.array(b["position"], float)
        if a["like"] == b["like"]:
            mean = 0.5 * (self._interaction(ua, ub) + self._interaction(ub, ua))
            base = pb - pa
        else:
            (l, ul), (r, ur) = ((a, ua), (b, ub)) if a["like"] == "left" else ((b, ub), (a, ua))
            mean = self._interaction(ul, ur)
            base = np.array(r["position"], float) - np.array(l["position"], float)
        angle = math.atan2(base[1], base[0]) - math.atan2(self.baseline[1], self.baseline[0])
        return self.assume["pair_interaction"] * turned(mean, angle)

    def _variance(self, pwm):
        """The step's variance (module docstring, 3)."""
        var = self.t.rest()[1].copy()
        extras = [self._extra_var(m["like"], u) for m, u in zip(self.motors, pwm)]
        for i, (m, u) in enumerate(zip(self.motors, pwm)):
            ratios, weights = [], []
            for j, (o, v) in enumerate(zip(self.motors, pwm)):
                if j != i:
                    e = extras[j]
                    ratios.append(self._ratio(m, u, o, v))
                    weights.append([e[0] + e[1], e[0] + e[1], e[2]])
            ratios, weights = np.array(ratios), np.array(weights)
            den = weights.sum(axis=0)
            # Where no other motor adds any spread, their plain mean (an idle one's is 1).
            scale = np.where(den > 0, (weights * ratios).sum(axis=0) / np.where(den > 0, den, 1.0),
                             ratios.mean(axis=0))
            var += turned_var(scale * extras[i], self._axis_angle(m))
        return var

    def step(self, pwm):
        """(mean, std) of one step for the motors' PWM levels (each one of the table's levels)."""
        if len(pwm) != len(self.motors):
            raise ValueError("%d PWM values for %d motors" % (len(pwm), len(self.motors)))
        for u in pwm:
            if u not in self.levels:
                raise ValueError("PWM %s is not one of the table's levels %s" % (u, self.levels))
        mean = self.t.rest()[0].copy()
        for m, u in zip(self.motors, pwm):
            mean += self._single(m, u)
        for (i, a), (j, b) in itertools.combinations(enumerate(self.motors), 2):
            mean += self._pair(a, pwm[i], b, pwm[j])
        return mean, np.sqrt(self._variance(pwm))

    def table(self):
        """Every combination of the levels: [(pwm tuple, mean, std)]."""
        return [(pwm,) + self.step(list(pwm))
                for pwm in itertools.product(self.levels, repeat=len(self.motors))]


def plant_document(base, model, robot, robot_file):
    """A plant file: the base plant's effects with this robot's predicted table."""
    motors = len(model.motors)
    doc = dict(base)
    doc["name"] = robot["name"]
    cells = []
    for pwm, mean, std in model.table():
        # Two motors keep the thesis table's left:/right: cells; more name every PWM.
        key = ({"left": int(pwm[0]), "right": int(pwm[1])} if motors == 2
               else {"pwm": [int(u) for u in pwm]})
        cells.append(dict(key, mean=[round(float(x), 7) for x in mean],
                          std=[round(float(x), 7) for x in std]))
    doc["table"] = dict({"dt": base["table"]["dt"]}, **({"motors": motors} if motors != 2 else {}),
                        pwm_levels=list(model.levels), cells=cells)
    if motors != 2 and "legs" in doc:
        # The base's left_gain/right_gain are a two-motor robot's: every motor at full strength.
        doc["legs"] = {"gains": [1.0] * motors}
    doc.pop("identified", None)
    return doc


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("robot", help="the robot description (config/robots/*.yaml)")
    p.add_argument("--out", help="plant file to write")
    p.add_argument("--base", default=os.path.join(CONFIG, "plant_default.yaml"),
                   help="the thesis robot's plant: its observed table and the effects to keep "
                   "[config/plant_default.yaml]")
    p.add_argument("--reference", default=os.path.join(CONFIG, "robots", "prism_thesis.yaml"),
                   help="the thesis robot's description [config/robots/prism_thesis.yaml]")
    p.add_argument("--print", action="store_true", help="print the predicted table")
    args = p.parse_args(argv)
    try:
        robot, reference = load_robot(args.robot), load_robot(args.reference)
        with open(args.base) as f:
            base = yaml.safe_load(f)
        model = PlacementModel(ThesisTable(base), reference, robot)
        if args.print or not args.out:
            names = [m["name"] for m in robot["motors"]]
            print(" ".join("%8s" % n for n in names) + "   dx_mm  dy_mm dyaw_rad  sd: dx  dy  dyaw")
            for pwm, mean, std in model.table():
                print(" ".join("%8d" % u for u in pwm) + "  %6.2f %6.2f %8.3f  %5.2f %5.2f %6.3f"
                      % (mean[0] * 1e3, mean[1] * 1e3, mean[2], std[0] * 1e3, std[1] * 1e3, std[2]))
        if args.out:
            doc = plant_document(base, model, robot, args.robot)
            with open(args.out, "w") as f:
                f.write("# A Prism bot predicted from its motors' placement: scripts/plant_from_placement\n"
                        "# %s (the model and its assumptions: src/prismbot/plant_from_placement.py),\n"
                        "# from %s's observed table (the thesis robot,\n"
                        "# Table 5.1) and %s.\n"
                        "# Every effect other than the table is the base plant's; field meanings:\n"
                        "# config/plant_default.yaml.\n"
                        % tuple(os.path.relpath(os.path.realpath(f), HERE)
                                for f in (args.robot, args.base, args.reference)))
                yaml.safe_dump(doc, f, sort_keys=False, default_flow_style=None, width=100)
            print("wrote %s (%s, %d motors)" % (args.out, robot["name"], len(robot["motors"])))
    except (RobotError, ValueError, OSError, yaml.YAMLError) as e:
        sys.exit("plant_from_placement: %s" % e)
    return 0


if __name__ == "__main__":
    sys.exit(main())
