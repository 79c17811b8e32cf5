"""The slider simulator's open-loop playback integrates the model's mean steps."""
import math

import numpy as np
import pytest

from prismbot.fitting.gaussian_fit import Cell, table_model
from prismbot.bags.model_file import write_model
from prismbot.plant.slider_sim import ModelStep, play, read_commands


@pytest.fixture
def table_file(tmp_path):
    cells = [Cell(l, r, 10, np.array([0.01 * (l + r) / 30000, 0.0, 0.1 * (r - l) / 30000]),
                  np.array([1e-4, 1e-4, 1e-3])) for l in (0, 30000) for r in (0, 30000)]
    path = str(tmp_path / "table.yaml")
    write_model(path, table_model(cells, 0.5, [{"bag": "x", "command_topic": "c", "pose_topic": "p"}]))
    return path


def test_playback_composes_steps_by_hand(table_file, tmp_path):
    model = ModelStep(table_file)
    np.testing.assert_allclose(model.mean(15000, 15000), [0.01, 0.0, 0.0])  # bilinear centre
    commands = tmp_path / "cmds.csv"
    commands.write_text("left,right\n30000,30000\n0,30000\n30000,30000\n")
    poses = play(model, read_commands(str(commands)))
    # 20 mm ahead; then 10 mm ahead turning 0.1 rad; then 20 mm along the new heading.
    x2, y2, yaw2 = 0.02 + 0.01, 0.0, 0.1
    expected = (x2 + 0.02 * math.cos(yaw2), y2 + 0.02 * math.sin(yaw2), yaw2)
    np.testing.assert_allclose(poses[-1], expected, atol=1e-12)


def test_bad_command_file_names_the_line(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("1000,2000\n3000\n")
    with pytest.raises(ValueError, match="bad.csv:2"):
        read_commands(str(bad))
