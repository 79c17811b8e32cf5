"""The active design (scripts/active_design) against a random design of the
same size, on the simulated four-motor robot (config/plant_four.yaml) with 5
minutes of robot time: 600 commands, each held one 0.5 s step. The Gaussian
process fitted to the active design's steps has a lower held-out error than
the one fitted to the random design's, on average over the seeds and on most
of them. The error is the
model's mean against the plant's own table (what the generator states,
interpolated between its levels at random commands), not against a model."""
import os

import numpy as np
import pytest

from built_tools import tool
from prismbot.fitting.active_design import PlantTruth, held_out_error, run_active, run_random
from prismbot.fitting.gp_fit import GpSettings

CONFIG = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.realpath(__file__)))), "config")
PLANT = os.path.join(CONFIG, "plant_four.yaml")
BUDGET = 600  # commands: 5 minutes of robot time
SEEDS = (1, 2, 3, 4)


@pytest.fixture(scope="module")
def errors(tmp_path_factory):
    folder = str(tmp_path_factory.mktemp("active_design"))
    collect = tool("prismbot_sim_collect")
    truth = PlantTruth(PLANT)
    settings = GpSettings(max_points=1000, restarts=0)
    out = {}
    for seed in SEEDS:
        active, steps = run_active(collect, PLANT, BUDGET, seed, folder, settings, log=lambda _: None)
        random, random_steps = run_random(collect, PLANT, BUDGET, seed, folder, settings)
        out[seed] = (held_out_error(active, truth, seed)[1], held_out_error(random, truth, seed)[1],
                     len(steps.t0), len(random_steps.t0))
    return out


def test_both_designs_spend_the_same_five_minutes(errors):
    for seed, (_, _, n_active, n_random) in errors.items():
        # A step or two may be lost to a round's start: never more than 1 %.
        assert BUDGET * 0.99 <= n_active <= BUDGET, seed
        assert BUDGET * 0.99 <= n_random <= BUDGET, seed


def test_the_active_design_has_the_lower_held_out_error_over_the_seeds(errors):
    active = {seed: e[0] for seed, e in errors.items()}
    random = {seed: e[1] for seed, e in errors.items()}
    report = ", ".join("seed %d: active %.4f, random %.4f" % (s, active[s], random[s])
                       for s in SEEDS)
    # Lower on average, and on most seeds: the gain (Neyman's allocation: more steps where
    # one step says least) is a few per cent, against a spread of about as much between draws.
    assert np.mean(list(active.values())) < np.mean(list(random.values())), report
    assert sum(active[s] < random[s] for s in SEEDS) > len(SEEDS) / 2, report
