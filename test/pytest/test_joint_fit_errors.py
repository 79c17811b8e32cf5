"""The joint fit's intervals carry the binding's slopes' uncertainty
(joint_fit.propagate): with the slopes known they are the first-order
2-SE intervals; with a slope known to +-30 % they widen as the ratio of a
Gaussian scatter to a Gaussian slope does (brute force below, its own seed)."""
import numpy as np
import pytest

from prismbot.plant.joint_fit import propagate


def run(slope, slope_sd, scatter_sd, offset=0.0, draws=20000):
    A = np.array([[slope]])
    sd_a = np.array([[slope_sd]])
    b = np.array([0.0])
    cov_s = np.array([[scatter_sd ** 2]])
    target = np.array([offset])
    centre = np.array([0.0])
    x = centre + offset / slope
    return propagate(A, sd_a, b, cov_s, target, centre, x, [0], np.random.default_rng(5),
                     draws=draws)


def test_known_slopes_give_the_first_order_interval():
    half, cov = run(2.0, 0.0, 1.0)
    assert half[0] == pytest.approx(2 * 1.0 / 2.0, rel=0.03)
    assert cov[0, 0] == pytest.approx(0.25, rel=0.06)


def test_an_uncertain_slope_widens_the_interval_as_the_ratio_does():
    half, _ = run(1.0, 0.3, 1.0, offset=0.5)
    rng = np.random.default_rng(99)
    ratio = 0.5 + 0.0 * rng.standard_normal(1)  # the bag's statistic minus the intercept
    slopes = 1.0 + 0.3 * rng.standard_normal(400000)
    draws = (ratio + rng.standard_normal(400000)) / slopes
    lo, hi = np.percentile(draws, [2.275, 97.725])
    expected = max(hi - 0.5, 0.5 - lo)
    assert half[0] == pytest.approx(expected, rel=0.08)
    assert half[0] > 1.15 * 2.0  # wider than the first-order 2 SE


def test_correlations_are_kept():
    A = np.eye(2)
    sd_a = np.zeros((2, 2))
    cov_s = np.array([[1.0, 0.8], [0.8, 1.0]])
    half, cov = propagate(A, sd_a, np.zeros(2), cov_s, np.zeros(2), np.zeros(2), np.zeros(2),
                          [0, 1], np.random.default_rng(1), draws=20000)
    assert cov[0, 1] / np.sqrt(cov[0, 0] * cov[1, 1]) == pytest.approx(0.8, abs=1e-9)
    assert half == pytest.approx([2.0, 2.0], rel=0.05)
