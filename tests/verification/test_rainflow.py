"""Rainflow counting against ASTM E1049-85, the literal three-point procedure and the
``rainflow`` package (an independent implementation of the same section 5.4.4).

Cycles are compared as multisets of (range, mean, count) with full and half cycles apart: a
histogram summing the counts of equal ranges cannot tell one full cycle from two half cycles,
and hid a tie defect. Integer-valued histories are the ones full of ties (equal values, equal
ranges), so every comparison runs on them as well as on random floats.
"""

from __future__ import annotations

from collections import Counter

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import riser_cli.numerics.rainflow as rainflow_module
from riser_cli.numerics.rainflow import (
    cycle_histogram,
    rainflow,
    rainflow_astm_reference,
    turning_points,
)

try:
    import rainflow as rainflow_package
except ImportError:  # optional test dependency
    rainflow_package = None

needs_package = pytest.mark.skipif(rainflow_package is None, reason="rainflow not installed")

#: tie-rich histories: few integer levels; and floats (rarely tied). The floats keep away
#: from subnormal steps: the package finds reversals by the sign of the product of two
#: successive steps, which underflows to 0 for steps below about 1e-154 and loses a reversal
#: there (turning_points compares the signs themselves)
INTEGER_HISTORIES = st.lists(st.integers(-3, 3), min_size=0, max_size=60)
FLOAT_HISTORIES = st.lists(
    st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False).filter(
        lambda v: v == 0.0 or abs(v) > 1e-100
    ),
    min_size=0,
    max_size=60,
)


def cycles(ranges, means, counts) -> Counter:
    """Multiset of (range, mean, count); the operations are the same (|a - b|, (a + b) / 2 of
    the same two points) in every implementation, so the floats compare exactly."""
    return Counter(
        zip(
            np.asarray(ranges).tolist(),
            np.asarray(means).tolist(),
            np.asarray(counts).tolist(),
            strict=True,
        )
    )


def package_cycles(history) -> Counter:
    """The ``rainflow`` package's cycles; it counts a constant history as a zero-range half
    cycle (it keeps both ends as reversals), which carries no damage: those are left out."""
    out = rainflow_package.extract_cycles([float(v) for v in history])
    return Counter((r, m, c) for r, m, c, *_ in out if r != 0.0)


def test_ties_with_the_starting_point_are_half_cycles():
    """[1, 0, 3, 0, 3] by hand through ASTM E1049-85 section 5.4.4 (X = newest range,
    Y = the one before it, both absolute):
    read 1, 0, 3: X = |3 - 0| = 3 >= Y = |0 - 1| = 1 and Y holds the start: half cycle 1-0
    (range 1, mean 0.5), drop the 1; stack 0, 3.
    read 0: X = 3 >= Y = 3, Y holds the start (the 0): half cycle 0-3 (range 3, mean 1.5),
    drop the 0; stack 3, 0.
    read 3: X = 3 >= Y = 3, Y holds the start: half cycle 3-0, drop the 3; stack 0, 3.
    end: the residue 0-3 is a half cycle.
    So range 3 is three half cycles and no full cycle (the four-point method with <= on both
    sides makes the middle 3-0 a full cycle and leaves one half: the same damage, a different
    cycle table)."""
    expected = Counter({(1.0, 0.5, 0.5): 1, (3.0, 1.5, 0.5): 3})
    assert cycles(*rainflow([1, 0, 3, 0, 3])) == expected
    assert cycles(*rainflow_astm_reference([1, 0, 3, 0, 3])) == expected
    if rainflow_package is not None:
        assert package_cycles([1, 0, 3, 0, 3]) == expected


def test_constant_amplitude_alternation_is_all_half_cycles():
    """0, 1, 0, 1, ... (n points): every new point gives X = Y = 1 with the stack at three
    points, so ASTM drops the start each time: n - 1 half cycles of range 1, no full cycle."""
    n = 1001
    ranges, means, counts = rainflow(np.arange(n) % 2)
    assert cycles(ranges, means, counts) == Counter({(1.0, 0.5, 0.5): n - 1})


def test_astm_e1049_fig6_example():
    """ASTM E1049-85 Fig. 6 (section 5.4.4): [-2, 1, -3, 5, -1, 3, -4, 4, -2] gives
    (range, count) = (3, 0.5), (4, 1.5), (6, 0.5), (8, 1.0), (9, 0.5): exact (integers)."""
    ranges, means, counts = rainflow([-2, 1, -3, 5, -1, 3, -4, 4, -2])
    r, c = cycle_histogram(ranges, counts)
    assert r.tolist() == [3.0, 4.0, 6.0, 8.0, 9.0]
    assert c.tolist() == [0.5, 1.5, 0.5, 1.0, 0.5]
    assert counts.sum() == 4.0
    # by hand through section 5.4.4: the only full cycle is -1 -> 3 (range 4, mean 1); range 8
    # is two half cycles (-3 -> 5 and -4 -> 4), the rest are half cycles of the residue
    full = counts == 1.0
    assert list(zip(ranges[full].tolist(), means[full].tolist(), strict=True)) == [(4.0, 1.0)]


def test_turning_points_drop_plateaus_and_monotone_points():
    """Plateaus collapse and points on a monotone run vanish; the ends are kept."""
    tp = turning_points([0, 1, 2, 2, 3, 1, 1, 0, 4])
    assert tp.tolist() == [0.0, 3.0, 0.0, 4.0]


@pytest.mark.parametrize("levels", [2, 3, 9, 1000])
def test_vectorised_count_equals_literal_astm_procedure(levels):
    """The vectorised count equals the point-by-point ASTM section 5.4.4 procedure on 2000
    random sequences each: every cycle's range, mean and full/half count, exactly. Few levels
    give many equal values and ranges (ties), the hard case: before the fix, with 3 levels
    1651 of these 2000 sequences (14 with 1000 levels) had a full cycle where ASTM has two
    half cycles."""
    rng = np.random.default_rng(levels)
    for _ in range(2000):
        n = int(rng.integers(1, 60))
        x = rng.integers(0, levels, size=n).astype(float)
        assert cycles(*rainflow(x)) == cycles(*rainflow_astm_reference(x)), x.tolist()


@needs_package
@settings(max_examples=200, deadline=None)
@given(st.one_of(INTEGER_HISTORIES, FLOAT_HISTORIES))
def test_same_cycles_as_the_rainflow_package(history):
    """Same multiset of (range, mean, count) as ``rainflow.extract_cycles`` (and as the
    literal procedure), on tie-rich integer histories and on floats: exact."""
    expected = package_cycles(history)
    assert cycles(*rainflow(history)) == expected
    assert cycles(*rainflow_astm_reference(history)) == expected


@needs_package
@settings(max_examples=200, deadline=None)
@given(st.one_of(INTEGER_HISTORIES, FLOAT_HISTORIES))
def test_turning_points_equal_the_rainflow_package_reversals(history):
    """Plateaus and monotone runs: the same reversals as ``rainflow.reversals``, except that
    a constant history is one point here (no range) where the package keeps both ends."""
    ours = turning_points(history).tolist()
    theirs = [float(v) for _, v in rainflow_package.reversals(history)]
    if len(set(history)) <= 1:
        # constant or a single point: that point here; the package gives both ends of a
        # constant history and nothing for a single point
        assert ours == [float(v) for v in history[:1]]
        assert theirs == [float(v) for v in history[:2]][: len(theirs)]
    else:
        assert ours == theirs


@pytest.mark.parametrize("work_per_point", [0, 1, 2])
def test_count_finished_point_by_point_is_the_same(monkeypatch, work_per_point):
    """When the budget of vectorised passes runs out, the partly reduced sequence goes to
    the literal procedure: the same cycles as the reference on tie-rich sequences."""
    monkeypatch.setattr(rainflow_module, "_WORK_PER_POINT", work_per_point)
    rng = np.random.default_rng(work_per_point)
    for _ in range(500):
        x = rng.integers(0, 4, size=int(rng.integers(1, 60))).astype(float)
        assert cycles(*rainflow(x)) == cycles(*rainflow_astm_reference(x)), x.tolist()


def test_cycles_nested_one_per_pass():
    """An oscillation growing inside a large first cycle encloses one range per pass (as many
    passes as points without the budget): the same cycles as the literal procedure."""
    k = np.arange(4000)
    x = np.concatenate(([0.0, 1e5], 5e4 + (-1.0) ** k * (1 + k)))
    assert cycles(*rainflow(x)) == cycles(*rainflow_astm_reference(x))


def test_long_history_same_as_literal_procedure():
    """10^5 Gaussian points: same ranges, means and counts as the literal procedure."""
    x = np.random.default_rng(3).standard_normal(100_000)
    r1, m1, c1 = rainflow(x)
    r2, m2, c2 = rainflow_astm_reference(x)
    key1 = np.lexsort((c1, m1, r1))
    key2 = np.lexsort((c2, m2, r2))
    np.testing.assert_allclose(r1[key1], r2[key2], rtol=0, atol=1e-12)
    np.testing.assert_allclose(m1[key1], m2[key2], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(c1[key1], c2[key2])


def test_short_and_constant_histories():
    """Degenerate inputs: no cycles for a constant or single point; a ramp is one half cycle."""
    assert rainflow([1.0, 1.0, 1.0])[0].size == 0
    assert rainflow([1.0, 1.0])[0].size == 0
    assert rainflow([2.0])[0].size == 0
    r, _, c = rainflow([0.0, 1.0, 2.0, 3.0])
    assert r.tolist() == [3.0] and c.tolist() == [0.5]
