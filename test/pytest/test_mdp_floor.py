"""mdp_floor runs every candidate on the plant with everything but its table off,
each as the base file with the candidate's fields changed, and reports the
lowest error of those that finish every lap. The evaluator here is a stand-in
whose error is a known function of the fields it is given."""
import json
import os
import stat
import sys

import pytest
import yaml

from prismbot.experiments.mdp_floor import FINEST, floor

FAKE = '''#!%s
import json, sys, yaml
args = sys.argv[1:]
assert args[args.index("--disable") + 1] == "all", args
assert args[args.index("--planner-time") + 1] == "0", args
mdp = yaml.safe_load(open(args[args.index("--params") + 1]))["mdp"]
with open(%r, "a") as log:
    log.write(json.dumps(mdp) + "\\n")
# mm: w1 / 100 + 1, but a run with w1 = 0 does not finish its lap.
rms = (mdp["w1"] / 100.0 + 1.0) * 1e-3
seeds = [{"completed": mdp["w1"] != 0}, {"completed": True}]
print(json.dumps({"runs": [{"per_seed": seeds,
                            "mean": {"rms_cross_track_m": rms, "mean_speed_mps": 0.02}}]}))
'''


@pytest.fixture
def setup(tmp_path):
    log = str(tmp_path / "calls.jsonl")
    fake = tmp_path / "fake_eval"
    fake.write_text(FAKE % (sys.executable, log))
    fake.chmod(fake.stat().st_mode | stat.S_IXUSR)
    base = tmp_path / "base.yaml"
    base.write_text("mdp:\n  w1: 300\n  discount: 0.95\n  model_file: ''\n"
                    "  levels: [0, 30000]\n  cell: 0.003\n  nx: 41\n  ny: 41\n  nh: 72\n"
                    "  horizon: 16\n  coarse_from: 3\n")
    return str(fake), str(base), log


def test_the_lowest_of_the_candidates_that_finish_every_lap(setup):
    fake, base, log = setup
    rows, best = floor(fake, "plant.yaml", "model.yaml", base,
                       {"w1": [0, 50, 200], "discount": [0.9, 0.99]}, 2, 0.5, log=lambda *_: None)
    assert len(rows) == 3 * 2 + 1  # every combination, then the finest grid
    # w1 = 0 (1.00 mm) never finishes; of the rest w1 = 50 (1.50 mm) is lowest; the finest
    # grid keeps the base file's w1 = 300 (4.00 mm).
    assert best[0]["w1"] == 50 and best[1][0] == pytest.approx(1.5e-3)
    calls = [json.loads(line) for line in open(log)]
    # Each run's file is the base file with only the candidate's fields changed.
    assert calls[0] == dict(yaml.safe_load(open(base))["mdp"], w1=0, discount=0.9)
    assert calls[-1] == dict(yaml.safe_load(open(base))["mdp"], **FINEST)
    assert calls[-1]["model_file"] == "" and calls[-1]["levels"] == [0, 30000]


def test_a_field_the_base_file_lacks_is_named(setup):
    fake, base, _ = setup
    with pytest.raises(KeyError, match="w_made_up"):
        floor(fake, "plant.yaml", "model.yaml", base, {"w_made_up": [1]}, 2, 0.5,
              log=lambda *_: None)
