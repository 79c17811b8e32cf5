"""One definition of the model format (prismbot-model/1), held end to end:
fit_models (Python) writes a Gaussian table and a network from a small
simulated collection, the planner's reader (C++, through
prismbot_model_predict) loads them, and both sides predict the same steps to
float precision, at the measured pairs and between them."""
import os
import subprocess
import sys

import numpy as np
import pytest

from built_tools import tool
from prismbot.fitting.mlp_fit import evaluate_layers
from prismbot.bags.model_file import read_model

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))


def cpp_predict(model, pairs=()):
    """{(left, right): (mean[3], std[3])} as the C++ reader sees the file."""
    args = [tool("prismbot_model_predict"), model] + [str(v) for p in pairs for v in p]
    out = subprocess.run(args, check=True, stdout=subprocess.PIPE, universal_newlines=True).stdout
    rows = [line.split() for line in out.splitlines() if not line.startswith("#")]
    return {(int(r[0]), int(r[1])): (np.array(r[2:5], float), np.array(r[5:8], float))
            for r in rows}


@pytest.fixture(scope="module")
def fitted(tmp_path_factory):
    folder = tmp_path_factory.mktemp("round_trip")
    bag = str(folder / "collect.bag")
    subprocess.run([tool("prismbot_sim_collect"), "--out", bag, "--seed", "3", "--repeats", "6",
                    "--quiet"], check=True)
    subprocess.run([sys.executable, os.path.join(REPO, "scripts", "fit_models"), bag, "--out",
                    str(folder / "models"), "--epochs", "300", "--no-plots", "--min-samples", "3"],
                   check=True, stdout=subprocess.DEVNULL)
    return folder / "models"


def test_the_table_reads_back_cell_for_cell(fitted):
    path = str(fitted / "gaussian_table.yaml")
    model = read_model(path)
    cells = {(int(c["left"]), int(c["right"])): c for c in model["cells"]}
    cpp = cpp_predict(path)
    assert set(cpp) == set(cells) and len(cells) == 16
    for pair, cell in cells.items():
        mean, std = cpp[pair]
        np.testing.assert_allclose(mean, cell["mean"], rtol=1e-7, atol=1e-12, err_msg=str(pair))
        np.testing.assert_allclose(std, cell["std"], rtol=1e-7, atol=1e-12, err_msg=str(pair))


def test_the_network_predicts_the_same_on_both_sides(fitted):
    path = str(fitted / "mlp.yaml")
    model = read_model(path)
    rng = np.random.default_rng(5)
    # The grid's pairs and pairs between them, where only the network answers.
    pairs = [(l, r) for l in (0, 10000, 20000, 30000) for r in (0, 10000, 20000, 30000)]
    pairs += [tuple(int(v) for v in rng.integers(0, 30001, 2)) for _ in range(40)]
    cpp = cpp_predict(path, pairs)
    x = np.array(pairs, float) * float(model["input_scale"])
    python = evaluate_layers(model["layers"], x)
    for k, pair in enumerate(pairs):
        mean, std = cpp[pair]
        # float precision of the printed numbers and the network's sums, relative to a step's size
        np.testing.assert_allclose(mean, python[k], rtol=1e-6, atol=1e-9, err_msg=str(pair))
        np.testing.assert_allclose(std, model["residual_std"], rtol=1e-7, err_msg=str(pair))


def test_the_model_names_the_robot_it_was_fitted_on(fitted):
    for name in ("gaussian_table.yaml", "mlp.yaml"):
        path = str(fitted / name)
        assert read_model(path)["robot"] == {"name": "prismbot", "motors": 2}
        out = subprocess.run([tool("prismbot_model_predict"), path], check=True,
                             stdout=subprocess.PIPE, universal_newlines=True).stdout
        assert out.splitlines()[0].endswith("robot prismbot, 2 motors"), out.splitlines()[0]


def test_a_file_of_another_format_is_refused_naming_the_field(fitted, tmp_path):
    text = (fitted / "gaussian_table.yaml").read_text()
    assert "format: prismbot-model/1" in text
    other = tmp_path / "future.yaml"
    other.write_text(text.replace("format: prismbot-model/1", "format: prismbot-model/2"))
    out = subprocess.run([tool("prismbot_model_predict"), str(other)], stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, universal_newlines=True)
    assert out.returncode == 1
    assert str(other) in out.stdout and "format" in out.stdout, out.stdout
