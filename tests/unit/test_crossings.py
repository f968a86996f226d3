"""Level crossings and the operable interval (riser_cli.numerics.crossings)."""

from __future__ import annotations

import math

import numpy as np

from riser_cli.numerics.crossings import level_crossings, operable_interval


def test_linear_crossings_are_exact():
    """|x - 0.3| sampled on a coarse grid crosses 0.5 at -0.2 and 0.8; linear between grid
    points away from the kink, so the interpolation is exact (1e-12)."""
    x = np.linspace(-1.0, 1.0, 9)
    out = level_crossings(x, np.abs(x - 0.3), 0.5)
    assert np.allclose(out, [-0.2, 0.8], atol=1e-12)


def test_grid_point_at_the_level_counts_once():
    x = np.array([0.0, 1.0, 2.0, 3.0])
    assert np.allclose(level_crossings(x, [0.0, 1.0, 2.0, 3.0], 1.0), [1.0])
    assert level_crossings(x, [0.0, 0.1, 0.2, 0.3], 1.0).size == 0


def test_operable_interval_around_the_minimum():
    """u = 0.5 + |x - 1| / 4 on [-6, 6]: u <= 1 exactly for x in [-1, 3] (exact crossings:
    linear between grid points)."""
    x = np.linspace(-6.0, 6.0, 25)
    u = 0.5 + np.abs(x - 1.0) / 4.0
    low, high, best = operable_interval(x, u)
    assert math.isclose(low, -1.0, abs_tol=1e-12)
    assert math.isclose(high, 3.0, abs_tol=1e-12)
    assert x[best] == 1.0


def test_operable_interval_from_a_start():
    """A deeper dip elsewhere (u = 0.2 beyond x = 4.5, not connected) would own the interval;
    starting from x = 1 gives the interval around it, ending at the first crossing."""
    x = np.linspace(-6.0, 6.0, 25)
    u = 0.5 + np.abs(x - 1.0) / 4.0
    u[x > 4.5] = 0.2
    low, high, _ = operable_interval(x, u, start=14)
    assert math.isclose(low, -1.0, abs_tol=1e-12) and math.isclose(high, 3.0, abs_tol=1e-12)
    low, high, best = operable_interval(x, u)
    assert x[best] > 4.5 and high == math.inf


def test_operable_interval_edges():
    x = np.linspace(-1.0, 1.0, 5)
    assert all(math.isnan(v) for v in operable_interval(x, np.full(5, 2.0))[:2])
    low, high, _ = operable_interval(x, np.full(5, 0.5))
    assert low == -math.inf and high == math.inf
