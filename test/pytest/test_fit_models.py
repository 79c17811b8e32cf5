"""fit_models end to end on a small bag the test writes: known motion per pair
in, model files, report and plots out."""
import math
import os

import numpy as np
import pytest

from bag_fixtures import write_bag
from prismbot.fitting.fit_models import fit_models
from prismbot.fitting.mlp_fit import MlpSettings
from prismbot.bags.model_file import read_model

# Each pair drives a known arc: forward speed and turn rate per (left, right).
SPEED = {(0, 0): (0.0, 0.0), (0, 30000): (0.02, 0.4), (30000, 0): (0.02, -0.4),
         (30000, 30000): (0.04, 0.0)}
ORDER = [(0, 0), (0, 30000), (30000, 0), (30000, 30000)] * 6


def motion_factory():
    """Poses of a robot that holds each pair of ORDER for 0.5 s from t = 1 s."""
    poses = [(0.0, 0.0, 0.0)]
    for pair in ORDER:
        v, w = SPEED[pair]
        x, y, yaw = poses[-1]
        poses.append((x + v * 0.5 * math.cos(yaw + w * 0.25) if w == 0 else
                      x + v / w * (math.sin(yaw + 0.5 * w) - math.sin(yaw)),
                      y + v * 0.5 * math.sin(yaw) if w == 0 else
                      y - v / w * (math.cos(yaw + 0.5 * w) - math.cos(yaw)), yaw + 0.5 * w))

    def motion(t):
        k = min(int((t - 1.0) / 0.5), len(ORDER) - 1)
        s = min(t - 1.0 - 0.5 * k, 0.5)
        v, w = SPEED[ORDER[k]]
        x, y, yaw = poses[k]
        if w == 0:
            return (x + v * s * math.cos(yaw), y + v * s * math.sin(yaw), yaw)
        return (x + v / w * (math.sin(yaw + w * s) - math.sin(yaw)),
                y - v / w * (math.cos(yaw + w * s) - math.cos(yaw)), yaw + w * s)
    return motion


def test_fit_models_writes_models_report_and_plots(tmp_path):
    bag = str(tmp_path / "grid.bag")
    excitation = [(1.0 + 0.5 * k, l, r, True) for k, (l, r) in enumerate(ORDER)]
    write_bag(bag, [(t, l, r) for t, l, r, _ in excitation], motion_factory(), 0.5 * len(ORDER),
              excitation=excitation)
    out = str(tmp_path / "models")
    cells, fit, written = fit_models([bag], out, mlp_settings=MlpSettings(epochs=50), log=lambda m: None)
    table = read_model(os.path.join(out, "gaussian_table.yaml"))
    by_pair = {(c["left"], c["right"]): c for c in table["cells"]}
    for (l, r), (v, w) in SPEED.items():
        d = (v * 0.5, 0.0, w * 0.5) if w == 0 else (v / w * math.sin(0.5 * w),
                                                    v / w * (1 - math.cos(0.5 * w)), 0.5 * w)
        np.testing.assert_allclose(by_pair[(l, r)]["mean"], d, atol=1e-6)
        assert by_pair[(l, r)]["n"] == 6
    assert read_model(os.path.join(out, "mlp.yaml"))["kind"] == "mlp"
    for name in ("histograms_world_frame.png", "histograms_robot_frame.png",
                 "model_gaussian_table.png", "model_network.png", "network_loss.png",
                 "fit_report.txt"):
        assert os.path.getsize(os.path.join(out, name)) > 1000, name
    assert "Table 5.1" in open(os.path.join(out, "fit_report.txt")).read()


def grid_bag(tmp_path, order=ORDER):
    bag = str(tmp_path / "grid.bag")
    excitation = [(1.0 + 0.5 * k, l, r, True) for k, (l, r) in enumerate(order)]
    write_bag(bag, [(t, l, r) for t, l, r, _ in excitation], motion_factory(), 0.5 * len(order),
              excitation=excitation)
    return bag


def test_a_reference_of_other_columns_is_named_and_nothing_is_written(tmp_path):
    bad = tmp_path / "other.csv"
    bad.write_text("pwm,speed\n0,0.0\n")
    out = tmp_path / "models"
    with pytest.raises(ValueError) as e:
        fit_models([grid_bag(tmp_path)], str(out), mlp_settings=MlpSettings(epochs=5),
                   plots=False, reference=str(bad), log=lambda m: None)
    assert str(bad) in str(e.value) and "dx_mean_mm" in str(e.value)
    assert not out.exists()  # checked before anything was written


def test_the_report_names_the_reference_it_was_given(tmp_path):
    ref = tmp_path / "my_robot.csv"
    ref.write_text("left_pwm,right_pwm,dx_mean_mm,dx_std_mm,dy_mean_mm,dy_std_mm,dyaw_mean_rad,"
                   "dyaw_std_rad\n30000,30000,20.0,1.0,0.0,1.0,0.0,0.01\n")
    out = tmp_path / "models"
    fit_models([grid_bag(tmp_path)], str(out), mlp_settings=MlpSettings(epochs=5), plots=False,
               reference=str(ref), log=lambda m: None)
    report = (out / "fit_report.txt").read_text()
    assert "beside my_robot.csv" in report and "Table 5.1" not in report


def test_a_table_with_missing_pairs_says_so(tmp_path):
    # Three of the four pairs of levels {0, 30000}: (30000, 0) is never commanded.
    order = [(0, 0), (0, 30000), (30000, 30000)] * 6
    said = []
    out = tmp_path / "models"
    fit_models([grid_bag(tmp_path, order)], str(out), mlp_settings=MlpSettings(epochs=5),
               plots=False, log=said.append)
    assert any("3 of the 4 pairs" in m and "30000/0" in m for m in said), said
    assert "WARNING: the table has 3 of the 4 pairs" in (out / "fit_report.txt").read_text()
