"""The morphology experiment's tables (tools/morphology_experiment.sh): per
robot, its motor count, the minutes of robot time its collection took,
whether the fit gives the plant's own table back, the differential drive with
the thesis' assignment of motors to sides and with the best of every
assignment (each tuned on the robot), and the MDP on the Gaussian table and
the network fitted to its collection; on the figure-8 and the tuning-free
paths, in both command regimes; and the issue's bar checked on the figure-8
with one command per step. Reads each robot's folder as the experiment
writes it: collect.bag, models/fit_report.txt, dd.yaml, runs/REGIME_PATH_CONTROLLER.json."""
import argparse
import json
import os
import sys

import yaml

from prismbot.bags.bag_steps import BagError
from prismbot.experiments.damage_report import robot_minutes

CONTROLLERS = ("dd_thesis_sides", "dd_best", "mdp_gaussian_table", "mdp_mlp")
PATHS = (("figure8", "figure-8"), ("rounded_square", "rounded square"),
         ("lopsided_figure8", "lopsided figure-8"))
REGIMES = (("step", "one command per 0.5 s model step"), ("pose", "a new command at every pose"))


class Result:
    """One prismbot_eval --json file: RMS cross-track mm, speed mm/s, runs completed, runs,
    median solve ms (None without a planner)."""

    def __init__(self, path):
        with open(path) as f:
            run = json.load(f)["runs"][0]
        self.cte = 1e3 * run["mean"]["rms_cross_track_m"]
        self.speed = 1e3 * run["mean"]["mean_speed_mps"]
        self.done = sum(1 for r in run["per_seed"] if r["completed"])
        self.runs = len(run["per_seed"])
        planner = run.get("planner")
        self.solve = 1e3 * planner["solve_median_s"] if planner else None

    @property
    def completes(self):
        return self.done == self.runs

    def cell(self, solve=True):
        text = ("fails (%d/%d laps; %.1f mm)" % (self.done, self.runs, self.cte)
                if not self.completes else "%.2f at %.1f" % (self.cte, self.speed))
        return text + ("; solve %.1f ms" % self.solve if solve and self.solve is not None else "")


def sides(params):
    """'left_motor/right_motor' of a tuned diff-drive parameter file."""
    with open(params) as f:
        d = yaml.safe_load(f)["diff_drive"]
    return "%d/%d" % (d.get("left_motor", 0), d.get("right_motor", 1))


def fit_verdict(report):
    """'yes' or 'no (worst figure at N times its limit)' from a fit report, or '-' without one."""
    if not os.path.exists(report):
        return "-"
    with open(report) as f:
        for line in f:
            if line.startswith("REPRODUCES"):
                return "yes"
            if line.startswith("DOES NOT REPRODUCE"):
                return "no (%s)" % line.split(":", 1)[1].split("(")[0].strip()
    return "-"


class Robot:
    def __init__(self, name, folder):
        self.name = name
        bag = os.path.join(folder, "collect.bag")
        from prismbot.bags.bag_steps import read_bags
        self.motors = read_bags([bag]).commands.values.shape[1]
        self.minutes = robot_minutes(bag)
        self.fit = fit_verdict(os.path.join(folder, "models", "fit_report.txt"))
        self.sides = sides(os.path.join(folder, "dd.yaml"))
        self.results = {}
        for regime, _ in REGIMES:
            for path, _ in PATHS:
                for c in CONTROLLERS:
                    f = os.path.join(folder, "runs", "%s_%s_%s.json" % (regime, path, c))
                    if os.path.exists(f):
                        self.results[(regime, path, c)] = Result(f)

    def get(self, regime, path, c):
        return self.results.get((regime, path, c))


def main_table(robots):
    lines = ["Figure-8, one command per 0.5 s model step, evaluation seeds from 1, RMS cross-track "
             "mm at mean speed mm/s (prismbot_eval --start-facing travel; the MDP's median "
             "solve from the robot's state, charged); each controller tuned or fitted on the "
             "robot itself.", "",
             "| robot | motors | collection (min of robot time) | fit gives the plant's table | "
             "diff drive, thesis sides (motors 0/1) | diff drive, best sides (left/right motor) | "
             "MDP, Gaussian table | MDP, network |", "|---|---|---|---|---|---|---|---|"]
    for r in robots:
        got = [r.get("step", "figure8", c) for c in CONTROLLERS]
        if None in got:
            continue
        default, best, table, net = got
        note = r.sides if best.completes else "no assignment completes"
        lines.append("| %s | %d | %.1f | %s | %s | %s (%s) | %s | %s |" % (
            r.name, r.motors, r.minutes, r.fit, default.cell(), best.cell(), note, table.cell(),
            net.cell()))
    return lines


def paths_table(robots, regime, title):
    lines = [(title[0].upper() + title[1:]) + ": RMS cross-track mm at mean speed mm/s on each "
             "path (`prismbot_eval --start-facing travel`; diff drive, best sides: the step "
             "regime's best assignment, tuned again for this regime; thesis sides: motors 0/1 "
             "with the thesis robot's gains for it).", "",
             "| robot | path | diff drive, thesis sides | diff drive, best sides | MDP, Gaussian "
             "table | MDP, network |", "|---|---|---|---|---|---|"]
    for r in robots:
        for path, label in PATHS:
            got = [r.get(regime, path, c) for c in CONTROLLERS]
            if None in got:
                continue
            runs = got[0].runs
            lines.append("| %s | %s (%d seeds) | %s |" % (
                r.name, label, runs, " | ".join(g.cell(solve=False) for g in got)))
    return lines


def bar(robots):
    """The issue's bar on the figure-8, step regime: the MDP completes every seed, within
    twice the thesis robot's MDP figure, and at least as good as the best baseline."""
    thesis = next((r for r in robots if r.name == "prism_thesis"), None)
    ref = thesis.get("step", "figure8", "mdp_gaussian_table") if thesis else None
    if ref is None:
        return ["(no thesis robot row: the bar cannot be checked)"]
    lines = ["The bar (figure-8, one command per step): the MDP completes all seeds with an RMS "
             "cross-track error at most twice the thesis robot's MDP figure (2 x %.2f = %.2f mm) "
             "and at least as good as the best baseline assignment:" % (ref.cte, 2 * ref.cte), ""]
    for r in robots:
        best = r.get("step", "figure8", "dd_best")
        for c, label in (("mdp_gaussian_table", "table"), ("mdp_mlp", "network")):
            m = r.get("step", "figure8", c)
            if m is None or best is None:
                continue
            ok = (m.completes and m.cte <= 2 * ref.cte and
                  (not best.completes or m.cte <= best.cte))
            lines.append("- %s, %s: %s (%s; best baseline %s)" % (
                r.name, label, "holds" if ok else "DOES NOT HOLD", m.cell(solve=False),
                best.cell(solve=False)))
    return lines


def render(robots):
    out = main_table(robots) + [""] + bar(robots)
    for regime, title in REGIMES:
        out += [""] + paths_table(robots, regime, title)
    return "\n".join(out)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--robot", nargs=2, action="append", required=True, metavar=("NAME", "DIR"),
                   help="one robot: its name and the experiment's folder of it")
    args = p.parse_args(argv)
    try:
        robots = [Robot(name, folder) for name, folder in args.robot]
    except (OSError, ValueError, KeyError, BagError, yaml.YAMLError) as e:
        sys.exit("morphology_report: %s" % e)
    print(render(robots))
    return 0


if __name__ == "__main__":
    sys.exit(main())
