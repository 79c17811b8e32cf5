"""The Gaussian table and the network on steps of known distribution, and the
model file (atomic, no NaN, pairs with too few samples left out)."""
import collections
import os

import numpy as np
import pytest
import yaml

from prismbot.bags import model_file
from prismbot.bags.bag_steps import Steps
from prismbot.fitting.gaussian_fit import fit_gaussian_table, table_model
from prismbot.fitting.mlp_fit import MlpSettings, evaluate_layers, fit_mlp, mlp_model

SOURCES = [{"bag": "test.bag", "command_topic": "/prismbot/cmd", "pose_topic": "/prismbot/pose"}]


def synthetic_steps(truth, n, seed=1, noise=(3e-4, 2e-4, 0.01)):
    """truth(left, right) -> mean (dx, dy, dyaw); n steps per pair of the 4 x 4 grid."""
    rng = np.random.default_rng(seed)
    rows = []
    for left in (0, 10000, 20000, 30000):
        for right in (0, 10000, 20000, 30000):
            for _ in range(n):
                rows.append((left, right, *(np.array(truth(left, right)) + rng.normal(0, noise))))
    a = np.array(rows, dtype=float)
    return Steps(np.arange(len(a)) * 0.5, a[:, 0:2], a[:, 2:5], a[:, 2:5], np.zeros(len(a)))


def smooth_truth(l, r):
    l, r = l * 1e-4, r * 1e-4
    return (0.004 * (l + r) + 0.0005 * l * r, 0.0008 * (r - l), 0.08 * (r - l))


def test_gaussian_table_is_the_method_of_moments():
    steps = synthetic_steps(smooth_truth, 40)
    cells, too_few = fit_gaussian_table(steps)
    assert too_few == [] and len(cells) == 16
    for c in cells:
        d = steps.delta[(steps.left == c.left) & (steps.right == c.right)]
        np.testing.assert_allclose(c.mean, [np.mean(d[:, k]) for k in range(3)], rtol=1e-12)
        np.testing.assert_allclose(c.std, [np.sqrt(np.mean((d[:, k] - d[:, k].mean()) ** 2))
                                           for k in range(3)], rtol=1e-12)
        assert c.n == 40


def test_pairs_with_too_few_samples_are_left_out_not_nan(tmp_path):
    steps = synthetic_steps(smooth_truth, 6)
    keep = ~((steps.left == 30000) & (steps.right == 0) & (np.arange(len(steps.left)) % 6 > 1))
    steps = Steps(*(f[keep] for f in steps))
    cells, too_few = fit_gaussian_table(steps, min_samples=5)
    assert too_few == [(30000, 0, 2)]
    path = str(tmp_path / "table.yaml")
    model_file.write_model(path, table_model(cells, 0.5, SOURCES))
    text = open(path).read()
    assert "nan" not in text.lower()
    model = model_file.read_model(path)
    assert len(model["cells"]) == 15
    assert model["format"] == "prismbot-model/1" and model["kind"] == "gaussian_table"
    assert model["pwm_levels"] == [0, 10000, 20000, 30000]


def test_non_finite_values_are_refused(tmp_path):
    model = table_model(fit_gaussian_table(synthetic_steps(smooth_truth, 5))[0], 0.5, SOURCES)
    model["cells"][3]["std"][1] = float("nan")
    with pytest.raises(ValueError, match=r"cells\[3\]\.std\[1\]"):
        model_file.write_model(str(tmp_path / "bad.yaml"), model)


def test_model_file_is_written_atomically(tmp_path, monkeypatch):
    path = str(tmp_path / "model.yaml")
    model = table_model(fit_gaussian_table(synthetic_steps(smooth_truth, 5))[0], 0.5, SOURCES)
    old = os.umask(0o022)
    try:
        model_file.write_model(path, model)
    finally:
        os.umask(old)
    assert os.stat(path).st_mode & 0o777 == 0o644  # as any file the user writes, not 0600
    before = open(path).read()

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt  # Ctrl-C in the middle of writing
    monkeypatch.setattr(os, "fsync", interrupted)
    with pytest.raises(KeyboardInterrupt):
        model_file.write_model(path, dict(model, dt=0.25))
    assert open(path).read() == before
    assert os.listdir(str(tmp_path)) == ["model.yaml"]


def test_network_learns_the_function_and_its_file_evaluates(tmp_path):
    steps = synthetic_steps(smooth_truth, 30)
    settings = MlpSettings(hidden=(32, 32), epochs=5000, seed=3)
    fit = fit_mlp(steps, settings, progress=False)
    # As good as the table at the measured pairs (the table is the best per-pair mean).
    assert (fit.validation_rms <= 1.05 * fit.table_validation_rms).all(), (
        fit.validation_rms, fit.table_validation_rms)
    path = str(tmp_path / "mlp.yaml")
    model_file.write_model(path, mlp_model(fit, 0.5, SOURCES, len(steps.t0), settings))
    model = model_file.read_model(path)
    assert [l["activation"] for l in model["layers"]] == ["tanh", "tanh", "linear"]
    assert np.array(model["layers"][0]["weights"]).shape == (32, 2)   # rows: output units
    assert np.array(model["layers"][-1]["weights"]).shape == (3, 32)
    # The file alone, evaluated by hand, reproduces the true function between the grid too.
    x = np.array([[15000, 15000], [5000, 25000]], dtype=float)
    pred = evaluate_layers(model["layers"], x * model["input_scale"])
    truth = np.array([smooth_truth(*p) for p in x])
    np.testing.assert_allclose(pred[:, :2], truth[:, :2], atol=1e-3)
    np.testing.assert_allclose(pred[:, 2], truth[:, 2], atol=0.03)
    assert len(model["residual_std"]) == 3 and min(model["residual_std"]) > 0


def _cells(table, n, shift=None):
    from prismbot.fitting.gaussian_fit import Cell
    out = []
    for (l, r), (mean, std) in table.items():
        m = mean.copy()
        if shift and (l, r) == shift[0]:
            m = m + shift[1]
        out.append(Cell(l, r, n, m, std.copy()))
    return out


def test_the_reproduction_verdict_follows_the_issues_definition():
    from prismbot.fitting.gaussian_fit import reproduction, reproduction_summary
    # A two-pair reference, by hand: 1 mm spread on x, 100 steps a pair -> SE 0.1 mm.
    ref = {(0, 0): (np.zeros(3), np.array([1e-3, 1e-3, 0.01])),
           (10000, 10000): (np.array([0.01, 0.0, 0.0]), np.array([1e-3, 1e-3, 0.01]))}
    assert reproduction(_cells(ref, 100), ref)[0] == []
    assert reproduction_summary(_cells(ref, 100), ref, "T").startswith("REPRODUCES T")
    # 0.39 mm off (3.9 SE): still in; 0.41 mm (4.1 SE): off, and named.
    assert reproduction(_cells(ref, 100, ((0, 0), np.array([3.9e-4, 0, 0]))), ref)[0] == []
    off, checked, worst = reproduction(_cells(ref, 100, ((0, 0), np.array([4.1e-4, 0, 0]))), ref)
    assert checked == 12 and len(off) == 1 and off[0].startswith("0/0 dx mean 0.410 vs 0.000 mm")
    # 0.41 mm against a 0.4 mm limit: 1.025 of it, at the pair and axis named.
    assert abs(worst[0] - 1.025) < 1e-9 and worst[1] == "0/0 dx mean"
    # Below the 0.1 mm floor a mean passes however small its standard error.
    tight = {(0, 0): (np.zeros(3), np.array([1e-5, 1e-5, 1e-4]))}
    assert reproduction(_cells(tight, 100, ((0, 0), np.array([9e-5, 0, 0]))), tight)[0] == []
    # Spreads 50 % too large on all three axes with 100 steps (a spread's SE is 7 %): 3 off.
    wide = _cells(ref, 100)
    wide[0] = wide[0]._replace(std=wide[0].std * 1.5)
    assert any("spread" in o for o in reproduction(wide, ref)[0])
    assert "DOES NOT REPRODUCE T: 3 of 12" in reproduction_summary(wide, ref, "T")


def test_a_fit_on_fewer_levels_is_checked_on_its_own_levels():
    from prismbot.fitting.gaussian_fit import reproduction, reproduction_summary
    # A 4-level reference (16 pairs); a fit on 0, 20000 and 30000 only (the
    # four-motor collection's grid) holds 9 of them: the 7 with a 10000 are
    # not checked, the 9 are (9 x 6 figures).
    spread = np.array([1e-3, 1e-3, 0.01])
    ref = {(l, r): (np.array([l * 1e-7, r * 1e-7, 0.0]), spread)
           for l in (0, 10000, 20000, 30000) for r in (0, 10000, 20000, 30000)}
    on_three = {k: v for k, v in ref.items() if 10000 not in k}
    off, checked, _ = reproduction(_cells(on_three, 100), ref)
    assert off == [] and checked == 54
    assert reproduction_summary(_cells(on_three, 100), ref, "T").startswith(
        "REPRODUCES T on its 9 commands")
    # A pair on the fit's levels that it lacks is still missing.
    eight = _cells({k: v for k, v in on_three.items() if k != (20000, 30000)}, 100)
    off, checked, _ = reproduction(eight, ref)
    assert off == ["20000/30000 missing"] and checked == 54
