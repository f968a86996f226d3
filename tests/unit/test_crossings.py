"""Level crossings and the operable interval (riser_cli.numerics.crossings)."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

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


# Tie-rich curves: integer values put grid points exactly on the level, flat segments on it and
# equal minima, where crossing logic goes wrong; the properties below do not depend on how
# the crossings are computed, only on the piecewise-linear curve itself.
TIED = st.lists(st.integers(-2, 2), min_size=1, max_size=12)


@settings(max_examples=200, deadline=None)
@given(TIED, st.integers(-2, 2))
def test_crossings_of_integer_curves(values, level):
    """Every crossing lies on the level (linear interpolation, 1e-12), they increase, every
    grid point on the level is one, and every change of side has one between the two points."""
    x = np.arange(len(values), dtype=float)
    y = np.asarray(values, dtype=float)
    out = level_crossings(x, y, float(level))
    assert np.all(np.diff(out) > 0)
    assert all(abs(np.interp(v, x, y) - level) < 1e-12 for v in out)
    assert set(x[y == level].tolist()) <= set(out.tolist())
    side = np.sign(y - level)
    off = np.flatnonzero(side != 0)
    for a, b in zip(off[:-1], off[1:], strict=True):
        if side[a] != side[b]:
            assert np.any((out >= x[a]) & (out <= x[b]))


@settings(max_examples=200, deadline=None)
@given(st.lists(st.integers(0, 4), min_size=2, max_size=12))
def test_operable_interval_of_tied_utilisations(halves):
    """u in steps of 0.5 (so u = 1 exactly at grid points, flat and tied minima): u <= 1 on
    the whole interval (sampled, 1e-12), u > 1 just outside a finite end, NaN only when every
    u exceeds 1."""
    x = np.arange(len(halves), dtype=float)
    u = 0.5 * np.asarray(halves, dtype=float)
    low, high, _ = operable_interval(x, u)
    if math.isnan(low):
        assert u.min() > 1.0
        return
    inside = np.linspace(max(low, x[0]), min(high, x[-1]), 101)
    assert np.all(np.interp(inside, x, u) <= 1.0 + 1e-12)
    if math.isfinite(high):
        assert np.interp(high + 1e-6, x, u) > 1.0
    if math.isfinite(low):
        assert np.interp(low - 1e-6, x, u) > 1.0
