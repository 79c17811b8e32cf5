"""fit_models end to end on a small bag the test writes: known motion per pair
in, model files, report and plots out."""
import math
import os

import numpy as np

from bag_fixtures import write_bag
from prismbot.fit_models import fit_models
from prismbot.mlp_fit import MlpSettings
from prismbot.model_file import read_model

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
