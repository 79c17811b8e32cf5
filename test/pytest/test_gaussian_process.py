"""The Gaussian-process model: the C++ reader (prismbot_model_predict) predicts
what Python fitted, and its spread, which depends on the command, matches the
simulated robot's own spread at commands it was never trained on, measured by
a second, long collection there (the generator's truth, not the model's)."""
import os
import subprocess

import numpy as np
import pytest

from built_tools import tool
from prismbot.bags.bag_steps import StepExtractor, read_bags
from prismbot.fitting.gp_fit import GpSettings, fit_gp, gp_model
from prismbot.bags.model_file import write_model


def collect(bag, *args):
    subprocess.run([tool("prismbot_sim_collect"), "--out", bag, "--quiet"] + list(args),
                   check=True)
    return StepExtractor(0.5).extract(read_bags([bag]))


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("gp")
    # Trained on the thesis grid (0, 10000, 20000, 30000 on each motor), 12 steps a command.
    train = collect(str(folder / "train.bag"), "--repeats", "12", "--seed", "4")
    # The truth at commands between the grid's levels: 60 steps each.
    truth = collect(str(folder / "truth.bag"), "--repeats", "60", "--seed", "5",
                    "--levels", "15000,25000")
    fit = fit_gp(train, GpSettings(max_points=200, restarts=1))
    return folder, train, truth, fit


def test_the_cpp_reader_predicts_what_python_fitted(runs):
    folder, train, _, fit = runs
    path = str(folder / "gaussian_process.yaml")
    write_model(path, gp_model(fit, 0.5, [{"bag": "train.bag", "command_topic": "/prismbot/cmd",
                                          "pose_topic": "/prismbot/pose"}], len(train.t0)))
    commands = [(0, 0), (15000, 25000), (30000, 12345), (22000, 22000)]
    out = subprocess.run([tool("prismbot_model_predict"), path] +
                         [str(v) for c in commands for v in c],
                         check=True, stdout=subprocess.PIPE, universal_newlines=True).stdout
    rows = np.array([line.split() for line in out.splitlines() if not line.startswith("#")],
                    dtype=float)
    mean, std = fit.predict(np.array(commands, dtype=float))
    np.testing.assert_array_equal(rows[:, :2], commands)
    np.testing.assert_allclose(rows[:, 2:5], mean, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(rows[:, 5:8], std, rtol=1e-6, atol=1e-9)


def test_its_spread_matches_the_robots_at_commands_it_was_not_trained_on(runs):
    _, train, truth, fit = runs
    commands = sorted(set(map(tuple, truth.pwm.tolist())))
    assert not set(commands) & set(map(tuple, train.pwm.tolist()))  # never trained on
    # A constant spread, as the network's residual_std: the pooled spread of the training steps
    # about their command's mean.
    pooled = np.sqrt(np.mean([train.delta[(train.pwm == c).all(axis=1)].var(axis=0)
                              for c in set(map(tuple, train.pwm.tolist()))], axis=0))
    gp_log, constant_log = [], []
    for c in commands:
        measured = truth.delta[(truth.pwm == c).all(axis=1)].std(axis=0)
        spread = fit.aleatoric_std(np.array([c], dtype=float))[0]
        ratio = spread / measured
        # Within a factor of two of the robot's own spread, every command and axis
        # (Table 5.1's spreads differ tenfold across commands).
        assert np.all((ratio > 0.5) & (ratio < 2.0)), (c, spread, measured)
        gp_log.append(np.log(ratio))
        constant_log.append(np.log(pooled / measured))
    # And closer to it than a constant spread is.
    gp_rms, constant_rms = np.sqrt(np.mean(np.square(gp_log))), np.sqrt(np.mean(np.square(constant_log)))
    assert gp_rms < constant_rms, (gp_rms, constant_rms)
