"""Which commands to collect when a grid is too many (a robot of four motors
has 256 commands on four levels; at 20 repeats 43 minutes of robot time).

The active design: a space-filling start (a scrambled Halton sequence over the
PWM box, rounded to 500 PWM), then rounds in which the Gaussian process fitted
to what was collected so far says where it is least sure: each round draws its
commands in proportion to the step's spread the process predicts there
(least_sure). The random design of the same size (uniform over the box) is
the baseline.

On the simulated robot (--plant) it runs the rounds itself: each a
prismbot_sim_collect run of the round's commands, the steps of all rounds
fitted together. With --compare it also runs the random design and prints
both models' held-out error against the plant's own table (its multilinear
interpolation at random commands: the generator's truth, not a model's).
On a real robot the same rounds go through collect.launch with
collector/commands_file (each round's design file); that loop is not
automated here yet."""
import argparse
import itertools
import os
import sys
import tempfile

import numpy as np
import yaml

from prismbot.bags.bag_steps import StepExtractor, read_bags
from prismbot.fitting.gp_fit import GpSettings, fit_gp, rbf
from prismbot.plant.sim_collect import collect as run_collection
from prismbot.plant.sim_collect import options

PRIMES = (2, 3, 5, 7)
QUANTUM = 500  # PWM: commands are rounded to this


def halton(n, dims, seed):
    """n points of the Halton sequence in [0, 1)^dims, each axis shifted by a random
    offset mod 1 (Cranley-Patterson rotation), skipping the first 20."""
    rng = np.random.default_rng(seed)
    shift = rng.random(dims)
    out = np.zeros((n, dims))
    for d in range(dims):
        for i in range(n):
            k, f, x = i + 20, 1.0, 0.0
            while k > 0:
                f /= PRIMES[d]
                x += f * (k % PRIMES[d])
                k //= PRIMES[d]
            out[i, d] = x
    return (out + shift) % 1.0


def to_pwm(u, pwm_max):
    return np.round(u * pwm_max / QUANTUM) * QUANTUM


def space_filling(n, motors, pwm_max, seed):
    return to_pwm(halton(n, motors, seed), pwm_max)


def random_design(n, motors, pwm_max, seed):
    return to_pwm(np.random.default_rng(seed + 1000).random((n, motors)), pwm_max)


def least_sure(fit, k, pwm_max, seed, candidates=4000):
    """k commands drawn where the fitted process says the steps spread most: with
    probability proportional to the step's own spread there (each axis over its
    spread over the box, summed), from a low-discrepancy set of candidates. For
    an error averaged uniformly over the box, a local average's variance
    sigma^2(x) / (n p(x)) integrates lowest with a design density p(x) in
    proportion to sigma(x) (Neyman's allocation): more steps where one step
    says least about the mean."""
    cand = space_filling(candidates, fit.motors, pwm_max, seed + 7)
    spread = fit.aleatoric_std(cand)
    weight = (spread / spread.mean(axis=0)).sum(axis=1)
    rng = np.random.default_rng(seed + 11)
    return cand[rng.choice(len(cand), size=k, replace=False, p=weight / weight.sum())]


def most_uncertain(fit, k, pwm_max, seed, candidates=2000):
    """k commands where the fitted processes know the mean step least, chosen one at a
    time (greedy): each the candidate whose mean's posterior variance, over its prior
    variance and summed over the three axes, is largest given what was collected and
    the commands chosen before it. A process's posterior variance depends on where the
    steps are, not on what they were, so each pick's effect on every candidate is exact
    before anything is measured (a rank-one update per axis). This is the model's own
    uncertainty about its mean, the error a held-out test measures; least_sure's
    spread is the steps' noise, which more steps average but no placement removes."""
    cand = space_filling(candidates, fit.motors, pwm_max, seed + 7)
    x = cand * fit.input_scale
    axes = []
    for m, _ in fit.axes:
        L = np.linalg.cholesky(rbf(m, fit.inputs, fit.inputs) + m["noise"] * np.eye(len(fit.inputs)))
        a = np.linalg.solve(L, rbf(m, fit.inputs, x))  # n x candidates
        axes.append({"p": m, "a": a, "var": m["constant"] - (a ** 2).sum(axis=0), "u": []})
    picks = []
    for _ in range(k):
        j = int(np.argmax(sum(ax["var"] / ax["p"]["constant"] for ax in axes)))
        picks.append(j)
        for ax in axes:
            m = ax["p"]
            cov = rbf(m, x, x[j:j + 1])[:, 0] - ax["a"].T @ ax["a"][:, j]
            for u in ax["u"]:
                cov -= u * u[j]
            u = cov / np.sqrt(max(cov[j], 0.0) + m["noise"])
            ax["u"].append(u)
            ax["var"] = ax["var"] - u ** 2
    return cand[picks]


CRITERIA = {"spread": least_sure, "variance": most_uncertain}


class PlantTruth:
    """A plant file's table as the generator states it (its means, or with field="std"
    its spreads), interpolated multilinearly."""

    def __init__(self, plant_file, field="mean"):
        with open(plant_file) as f:
            t = yaml.safe_load(f)["table"]
        self.levels = np.array(t["pwm_levels"], dtype=float)
        self.motors = int(t.get("motors", 2))
        n = len(self.levels)
        self.mean = np.zeros((n,) * self.motors + (3,))
        for c in t["cells"]:
            pwm = c["pwm"] if "pwm" in c else [c["left"], c["right"]]
            idx = tuple(int(np.where(self.levels == v)[0][0]) for v in pwm)
            self.mean[idx] = c[field]

    def __call__(self, pwm):
        out = np.zeros((len(pwm), 3))
        lv = self.levels
        for r, u in enumerate(np.clip(pwm, lv[0], lv[-1])):
            i = np.clip(np.searchsorted(lv, u, side="right") - 1, 0, len(lv) - 2)
            f = (u - lv[i]) / (lv[i + 1] - lv[i])
            for corner in itertools.product((0, 1), repeat=self.motors):
                w = np.prod([f[m] if c else 1 - f[m] for m, c in enumerate(corner)])
                if w:
                    out[r] += w * self.mean[tuple(i[m] + c for m, c in enumerate(corner))]
        return out


def collect(sim_collect, plant, commands, seed, folder, name):
    """Steps of one simulated collection of the commands, each held once."""
    design = os.path.join(folder, name + ".txt")
    np.savetxt(design, commands, fmt="%d", header="a PWM per motor", delimiter=" ")
    bag = os.path.join(folder, name + ".bag")
    run_collection(sim_collect, plant, bag, seed,
                   options(repeats=1, commands=design, return_to="seen"))
    return StepExtractor(0.5).extract(read_bags([bag])), bag


def merge(a, b):
    return type(a)(*(np.concatenate([x, y]) for x, y in zip(a, b)))


def run_active(sim_collect, plant, budget, seed, folder, settings, pwm_max=30000, rounds=3,
               start=0.5, log=print, criterion="spread"):
    """(fit, steps) of the active design of `budget` commands on the simulated plant."""
    motors = PlantTruth(plant).motors
    first = int(round(start * budget))
    steps, _ = collect(sim_collect, plant, space_filling(first, motors, pwm_max, seed), seed,
                       folder, "active_0")
    per_round = (budget - first) // rounds
    for r in range(1, rounds + 1):
        fit = fit_gp(steps, settings)
        k = per_round if r < rounds else budget - first - per_round * (rounds - 1)
        more, _ = collect(sim_collect, plant, CRITERIA[criterion](fit, k, pwm_max, seed + r),
                          seed + r, folder, "active_%d" % r)
        steps = merge(steps, more)
        log("active design, round %d: %d steps" % (r, len(steps.t0)))
    return fit_gp(steps, settings), steps


def run_random(sim_collect, plant, budget, seed, folder, settings, pwm_max=30000):
    motors = PlantTruth(plant).motors
    steps, _ = collect(sim_collect, plant, random_design(budget, motors, pwm_max, seed), seed,
                       folder, "random")
    return fit_gp(steps, settings), steps


def held_out_error(fit, truth, seed, n=400, pwm_max=30000):
    """(RMS per axis, relative) over random commands of the model's mean less the plant's
    table: the RMS in dx, dy m and dyaw rad, and one figure, the mean over the three axes
    of that RMS over the spread of the truth itself over the box (0: exact; 1: no better
    than the box's average step)."""
    pwm = np.random.default_rng(seed + 99).random((n, truth.motors)) * pwm_max
    mean, _ = fit.predict(pwm)
    exact = truth(pwm)
    rms = np.sqrt(((mean - exact) ** 2).mean(axis=0))
    return rms, float(np.mean(rms / exact.std(axis=0)))


def allocation_bound(plant_file, n=20000, seed=0, pwm_max=30000):
    """Per axis, the least a design can leave of a random design's noise variance in a
    local average's error over the box: (mean spread)^2 / mean square spread, the plant's
    own spreads at random commands (Neyman's allocation, density in proportion to the
    spread, reaches it; 1: nothing to gain)."""
    table = PlantTruth(plant_file, "std")
    spread = table(np.random.default_rng(seed).random((n, table.motors)) * pwm_max)
    return spread.mean(axis=0) ** 2 / (spread ** 2).mean(axis=0)


def describe(fit, truth, seed):
    rms, relative = held_out_error(fit, truth, seed)
    return "%s (relative %.4f)" % (np.round(rms * [1e3, 1e3, 1], 3).tolist(), relative)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--plant", required=True, help="the simulated robot (config/plant_*.yaml)")
    p.add_argument("--sim-collect", required=True, help="the prismbot_sim_collect program")
    p.add_argument("--budget", type=int, default=600,
                   help="commands, each held one 0.5 s step [600: 5 minutes of robot time]")
    p.add_argument("--seeds", default="1", help="comma-separated seeds [1]")
    p.add_argument("--gp-points", type=int, default=1000,
                   help="steps each fit uses, at most [1000: every step of a 5-minute design; a "
                   "random subset would throw the design away]")
    p.add_argument("--restarts", type=int, default=0,
                   help="restarts of each process's hyperparameter fit [0]")
    p.add_argument("--criterion", choices=sorted(CRITERIA), default="spread",
                   help="where the rounds draw: spread (in proportion to the steps' predicted "
                   "spread) or variance (greedily where the mean is least known) [spread]")
    p.add_argument("--start", type=float, default=0.5,
                   help="share of the budget in the space-filling start [0.5]")
    p.add_argument("--compare", action="store_true", help="also the random design, and both errors")
    p.add_argument("--out", help="folder for the bags and designs [a temporary one]")
    args = p.parse_args(argv)
    folder = args.out or tempfile.mkdtemp(prefix="active_design_")
    os.makedirs(folder, exist_ok=True)
    truth = PlantTruth(args.plant)
    settings = GpSettings(max_points=args.gp_points, restarts=args.restarts)
    try:
        print("the most any design can take off a random design's noise variance, per axis "
              "(dx, dy, dyaw): it keeps %s of it" % np.round(allocation_bound(args.plant), 3).tolist())
        for seed in (int(s) for s in args.seeds.split(",")):
            fit, _ = run_active(args.sim_collect, args.plant, args.budget, seed, folder, settings,
                                start=args.start, criterion=args.criterion)
            line = "seed %d: held-out RMS (dx mm, dy mm, dyaw rad): active %s" % (
                seed, describe(fit, truth, seed))
            if args.compare:
                rfit, _ = run_random(args.sim_collect, args.plant, args.budget, seed, folder,
                                     settings)
                line += ", random %s" % describe(rfit, truth, seed)
            print(line)
    except (RuntimeError, ValueError, OSError) as e:
        sys.exit("active_design: %s" % e)
    return 0


if __name__ == "__main__":
    sys.exit(main())
