"""The tuner's margin is the issue's test of beating the baseline."""
import pytest

from prismbot.experiments.tune_mdp import candidates, margin

BASE = (0.002, 0.020)  # 2 mm at 20 mm/s


def test_lower_error_at_the_same_speed():
    assert margin((0.0015, 0.020), BASE) == pytest.approx(0.25)


def test_higher_speed_at_the_same_error():
    assert margin((0.002, 0.025), BASE) == pytest.approx(0.25)


def test_the_better_of_both_counts():
    assert margin((0.0018, 0.030), BASE) == pytest.approx(0.5)


def test_slower_and_more_precise_is_not_a_win():
    assert margin((0.0010, 0.010), BASE) < 0


def test_faster_but_worse_is_not_a_win():
    assert margin((0.0030, 0.040), BASE) < 0


def test_candidates_are_every_combination():
    got = list(candidates({"w1": [1, 2], "w2": [3, 4, 5]}))
    assert len(got) == 6
    assert {"w1": 2, "w2": 5} in got
