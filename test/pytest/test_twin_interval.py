"""The twin's closed-loop interval draws its members within the fit's own
uncertainty and nothing else. Expectations: the standard errors and the
posterior covariance written in the file (the members' spread must be
them), and determinism (a twin known exactly has an interval of one point,
its own error)."""
import json
import math
import os

import numpy as np
import pytest
import yaml

from prismbot.plant import twin_interval

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
DEFAULT = os.path.join(REPO, "config", "plant_default.yaml")


def twin_doc(se_scale=1.0, posterior=True):
    """The default plant as fit_plant writes a twin: each table mean's
    standard error a tenth of its spread (times se_scale), and a posterior
    over the correlation time (log) and the delays."""
    doc = yaml.safe_load(open(DEFAULT))
    doc["identified"] = {"table_standard_error": [
        {"left": c["left"], "right": c["right"],
         "mean": [se_scale * 0.1 * s for s in c["std"]]} for c in doc["table"]["cells"]]}
    if posterior:
        doc["identified"]["posterior"] = {
            "parameters": ["noise_tau", "onset", "stop"], "space": ["log", "value", "value"],
            "mean": [math.log(0.3), 0.006, 0.004],
            "covariance": [[0.01, 2e-5, 0.0], [2e-5, 1e-6, 0.0], [0.0, 0.0, 4e-7]]}
    return doc


def test_the_members_tables_spread_as_the_standard_errors_say():
    # The standard errors are a tenth of the spreads: no drawn spread nears zero.
    doc = twin_doc(posterior=False)
    rng = np.random.default_rng(3)
    n = 400
    z, zs = [], []
    for _ in range(n):
        m = twin_interval.draw_member(doc, rng)
        for c, c0, se in zip(m["table"]["cells"], doc["table"]["cells"],
                             doc["identified"]["table_standard_error"]):
            assert (c["left"], c["right"]) == (c0["left"], c0["right"])
            z.append((np.asarray(c["mean"]) - c0["mean"]) / np.asarray(se["mean"]))
            # A Gaussian spread's standard error: the mean's over sqrt(2).
            zs.append((np.asarray(c["std"]) - c0["std"]) / (np.asarray(se["mean"]) / math.sqrt(2)))
    # 400 draws x 16 cells per axis: the standardised errors' mean 0 and sd 1
    # to within a few of their own sampling errors.
    for x in (np.asarray(z), np.asarray(zs)):
        assert np.all(np.abs(x.mean(axis=0)) < 4 / math.sqrt(len(x)))
        assert np.all(np.abs(x.std(axis=0) - 1) < 4 / math.sqrt(2 * len(x)))


def test_the_members_posterior_is_the_files():
    doc = twin_doc(se_scale=0.0)
    post = doc["identified"]["posterior"]
    rng = np.random.default_rng(5)
    x = []
    for _ in range(2000):
        m = twin_interval.draw_member(doc, rng)
        assert m["noise"]["tau"] > 0
        lat = m["latency"]["command"]
        # set_delays: onset = latency + spin-up, stop = latency + spin-down
        x.append([math.log(m["noise"]["tau"]), lat + m["spin_up"]["tau"],
                  lat + m["spin_up"]["tau_down"]])
    x = np.asarray(x)
    cov = np.asarray(post["covariance"])
    se = np.sqrt(np.diag(cov) / len(x))
    assert np.all(np.abs(x.mean(axis=0) - post["mean"]) < 4 * se)
    assert np.allclose(np.std(x, axis=0), np.sqrt(np.diag(cov)), rtol=0.1)
    r = np.corrcoef(x[:, 0], x[:, 1])[0, 1]
    assert abs(r - 2e-5 / math.sqrt(0.01 * 1e-6)) < 0.1


def test_a_file_without_the_fits_uncertainty_is_refused_by_name():
    doc = yaml.safe_load(open(DEFAULT))
    with pytest.raises(ValueError, match="table_standard_error"):
        twin_interval.draw_member(doc, np.random.default_rng(1))


def test_a_twin_known_exactly_has_its_own_error_as_its_interval(tmp_path):
    twin = str(tmp_path / "twin.yaml")
    yaml.safe_dump(twin_doc(se_scale=0.0, posterior=False), open(twin, "w"))
    options = ["--seeds", "2", "--command-period", "0.5"]
    r = twin_interval.interval(twin, options, members=2, folder=str(tmp_path), robot=twin)
    assert r["members"] == [r["twin"], r["twin"]]
    assert r["sd"] == 0.0 and r["low"] == r["high"] == r["twin"] == r["robot"]
    assert r["inside"]
    assert 0 < r["twin"] < 0.02  # a lap's RMS error: millimetres


def test_again_reruns_the_closed_loop_of_a_kept_run(tmp_path, capsys):
    """twin_recovery --again on a kept folder whose hidden robot is its twin:
    the gap is none, and the robot lies inside the interval (a member is the
    twin itself within its standard errors)."""
    from prismbot.plant import twin_recovery
    doc = twin_doc(se_scale=0.5, posterior=False)
    yaml.safe_dump(doc, open(str(tmp_path / "twin_1.yaml"), "w"))
    yaml.safe_dump(doc, open(str(tmp_path / "hidden_1.yaml"), "w"))
    out = tmp_path / "again.json"
    assert twin_recovery.main(["--again", str(tmp_path), "--draws", "1", "--seeds", "2",
                               "--tune-seeds", "1", "--members", "3", "--json", str(out)]) == 0
    text = capsys.readouterr().out
    row = json.load(open(str(out)))[0]
    for name in ("every pose", "0.5 s steps"):
        c = row["closed_loop"][name]
        assert c["twin"] == c["hidden"]
        assert c["interval"][0] <= c["hidden"] <= c["interval"][1]
    assert "| every pose | 1 of 1 |" in text


def test_again_on_a_folder_without_draws_says_so(tmp_path):
    from prismbot.plant import twin_recovery
    with pytest.raises(SystemExit, match="no twin_1.yaml"):
        twin_recovery.main(["--again", str(tmp_path), "--draws", "1"])
