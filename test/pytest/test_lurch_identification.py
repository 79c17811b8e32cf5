"""fit_plant's lurch: a robot whose speed pulses with a period anywhere from
0.2 to 2 s (beyond the plant family's 0.2-0.4 s, the thesis gives no bound)
and a depth drawn at random, the correlation time of its disturbance and its
battery's drain drawn with it, is found by the closed-form estimator
(fit_plant --closed-form, the joint fit's statistic) with its period and depth, each
within 3 of its own standard errors of the truth (plus 1 % of the period
and 0.01 of depth, for what the estimator's model leaves); a robot without
one is said not identifiable, with the depth it would have shown, never
0 +- 0. Expectations are the hidden plant's own numbers, drawn here."""
import os
import subprocess
import sys

import numpy as np
import pytest
import yaml

from built_tools import tool

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
DEFAULT = os.path.join(REPO, "config", "plant_default.yaml")


def hidden(path, rng, lurch):
    doc = yaml.safe_load(open(DEFAULT))
    doc["noise"]["tau"] = float(rng.uniform(0.1, 0.6))
    doc["battery"] = dict(doc.get("battery", {}), enabled=bool(rng.integers(0, 2)))
    if lurch:
        period = float(np.exp(rng.uniform(np.log(0.2), np.log(2.0))))
        doc["lurch"].update(enabled=True, period=period, depth=float(rng.uniform(0.06, 0.2)))
    else:
        doc["lurch"]["enabled"] = False
    yaml.safe_dump(doc, open(path, "w"))
    return doc


def identify(tmp_path, rng, lurch, seed):
    plant = str(tmp_path / "hidden.yaml")
    truth = hidden(plant, rng, lurch)
    bag = str(tmp_path / "c.bag")
    subprocess.run([tool("prismbot_sim_collect"), "--out", bag, "--plant", plant, "--seed",
                    str(seed), "--quiet"], check=True)
    out = str(tmp_path / "twin.yaml")
    subprocess.run([sys.executable, os.path.join(REPO, "scripts", "fit_plant"), bag, "--out", out,
                    "--closed-form"], check=True, stdout=subprocess.PIPE)
    return truth, yaml.safe_load(open(out))


@pytest.mark.parametrize("draw", [1, 2, 3, 4])
def test_a_lurch_of_any_period_is_found_with_its_depth(tmp_path, draw):
    truth, twin = identify(tmp_path, np.random.default_rng(700 + draw), True, draw)
    est = twin["identified"]["estimates"]
    p, d = est["lurch_period"], est["lurch_depth"]
    true_p, true_d = truth["lurch"]["period"], truth["lurch"]["depth"]
    assert p["value"] is not None, (p, truth["lurch"])
    assert abs(p["value"] - true_p) <= 3 * p["standard_error"] + 0.01 * true_p, (p, true_p)
    assert abs(d["value"] - true_d) <= 3 * d["standard_error"] + 0.01, (d, true_d)
    assert twin["lurch"]["enabled"] and abs(twin["lurch"]["period"] - true_p) < 0.02 * true_p


def test_a_found_lurch_no_longer_drags_the_correlation_time_down(tmp_path):
    # Issue 34: a 0.7 s lurch read the correlation time at a fraction of the
    # truth. With the identified lurch's own speed taken off, the
    # estimate is the one the same robot gives without its lurch (the same
    # seed, so the same disturbance), to within its standard error.
    results = {}
    for name, on in (("with", True), ("without", False)):
        doc = yaml.safe_load(open(DEFAULT))
        doc["lurch"].update(enabled=on, period=0.7, depth=0.15)
        plant = str(tmp_path / ("%s.yaml" % name))
        yaml.safe_dump(doc, open(plant, "w"))
        bag = str(tmp_path / ("%s.bag" % name))
        subprocess.run([tool("prismbot_sim_collect"), "--out", bag, "--plant", plant, "--seed",
                        "3", "--quiet"], check=True)
        out = str(tmp_path / ("%s_twin.yaml" % name))
        subprocess.run([sys.executable, os.path.join(REPO, "scripts", "fit_plant"), bag, "--out",
                        out, "--closed-form"], check=True, stdout=subprocess.PIPE)
        results[name] = yaml.safe_load(open(out))["identified"]["estimates"]["noise_tau"]
    w, wo = results["with"], results["without"]
    assert "the identified lurch taken off" in w["how"], w
    assert abs(w["value"] - wo["value"]) <= 2 * max(w["standard_error"], wo["standard_error"]), \
        (w, wo)


def test_no_lurch_is_said_not_identifiable_with_the_depth_it_would_have_shown(tmp_path):
    truth, twin = identify(tmp_path, np.random.default_rng(800), False, 5)
    est = twin["identified"]["estimates"]
    for key in ("lurch_period", "lurch_depth"):
        assert est[key]["value"] is None, est[key]
        assert "would have shown" in est[key]["why"], est[key]
    assert not twin["lurch"]["enabled"]
