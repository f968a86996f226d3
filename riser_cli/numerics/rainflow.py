"""Rainflow cycle counting, ASTM E1049-85 (reapproved 2017) section 5.4.4, vectorised.

The three-point method of ASTM E1049 section 5.4.4 reads the peaks and valleys one by one and
compares the newest range X with the previous range Y: when X >= Y, Y is counted as one cycle
and its two points are dropped, unless Y contains the starting point, in which case Y is a
half cycle and only its first point is dropped; the ranges left at the end are half cycles.

Reading point by point is a Python loop, too slow for 10^6-point stress histories at every
station and circumferential point. :func:`rainflow` obtains the same counts with array
operations from an equivalent rule on the turning points p_0, p_1, ... and their ranges
r_i = |p_{i+1} - p_i|:

    the range r_j (points j, j+1) is a full cycle when r_j < r_{j-1} and r_j <= r_{j+1};
    remove its two points and repeat; every range left is a half cycle.

Why this is the standard's count, ties included: the ASTM stack (the points read and not yet
dropped) always has strictly decreasing ranges, and the ranges dropped as half cycles from the
start form a non-decreasing chain that ends no higher than the stack's first range. Keep the
dropped starting points in front of the stack: a new point then removes the pair below it as
a full cycle exactly when X >= Y and the range before Y is strictly larger than Y (inside the
stack it always is; at the join with the chain it never is, and ASTM drops the starting point
instead, which removes nothing from this extended stack). So ASTM is the four-point method
(Amzallag et al. 1994, Int. J. Fatigue 16, 287-293) with a strict inequality on the left and a
non-strict one on the right, and its residue, the extended stack, is all half cycles. With the
strict left inequality two candidates never share a point, removing one keeps the others
candidates and leaves the standard's count of the rest unchanged, so all are removed at once in
each pass. (The four-point method with <= on both sides counts [1, 0, 3, 0, 3] as a full cycle
and a half of range 3; ASTM gives three half cycles.)

A history whose cycles nest one per pass (an oscillation growing inside a large first cycle)
would need as many passes as points; after a budget of passes the rest is counted by the
literal procedure, which is exact on any partly reduced sequence.

``tests/verification/test_rainflow.py`` checks the count, full and half cycles apart, against
the literal procedure (:func:`rainflow_astm_reference`) and the ``rainflow`` package on
tie-rich integer histories and on random floats, and against the worked example of ASTM E1049
Fig. 6.
"""

from __future__ import annotations

import numpy as np


def turning_points(series) -> np.ndarray:
    """Peaks and valleys of a history (ASTM E1049 section 3.2), first and last points kept.

    Plateaus (repeated values) collapse to one point; a point where the slope does not change
    sign is dropped.

    Parameters
    ----------
    series : array_like
        Load or stress history [any unit], shape (n,).

    Returns
    -------
    ndarray
        The reversals, shape (m,), m <= n; alternately up and down.

    Examples
    --------
    The plateau 2, 2 lies on the rise from 0 to 3 and the plateau 1, 1 on the fall to 0: the
    reversals are 0, 3, 0 and the last point.

    >>> turning_points([0, 1, 2, 2, 3, 1, 1, 0, 4]).tolist()
    [0.0, 3.0, 0.0, 4.0]
    """
    x = np.asarray(series, dtype=float).ravel()
    if x.size < 2:
        return x.copy()
    # drop repeated values so that plateaus become single points (also for two points: a
    # constant history has no reversal, whatever its length)
    keep = np.concatenate(([True], np.diff(x) != 0.0))
    x = x[keep]
    if x.size < 3:
        return x.copy()
    d = np.diff(x)
    reversal = np.sign(d[1:]) != np.sign(d[:-1])
    mask = np.concatenate(([True], reversal, [True]))
    return x[mask]


# passes of the vectorised extraction allowed, in total points handled per turning point,
# before the rest goes to the point-by-point procedure (stationary histories need 2 to 3)
_WORK_PER_POINT = 10


def _extract_full_cycles(tp: np.ndarray):
    """Remove every range r_j with r_{j-1} > r_j <= r_{j+1}, repeatedly (vectorised).

    Returns the full cycles' ranges and means, the remaining points and whether the removal
    is complete (False when the work budget ran out first).
    """
    ranges, means = [], []
    x = tp
    budget = _WORK_PER_POINT * max(tp.size, 1)
    complete = True
    while x.size >= 4:
        if budget < x.size:
            complete = False
            break
        budget -= x.size
        r = np.abs(np.diff(x))
        # interior range j (points j, j+1) for j = 1 .. size-3 and its two neighbours; strict
        # on the left: a tie with the range before is a half cycle when that range reaches
        # back to the starting point (ASTM step for Y containing the starting point)
        inner = r[1:-1]
        j = np.flatnonzero((inner < r[:-2]) & (inner <= r[2:])) + 1
        if j.size == 0:
            break
        ranges.append(r[j])
        means.append(0.5 * (x[j] + x[j + 1]))
        keep = np.ones(x.size, dtype=bool)
        keep[j] = False
        keep[j + 1] = False
        x = x[keep]
    if ranges:
        return np.concatenate(ranges), np.concatenate(means), x, complete
    return np.empty(0), np.empty(0), x, complete


def _astm_three_point(points) -> tuple[list, list, list]:
    """The literal ASTM E1049 section 5.4.4 procedure: (ranges, means, counts) lists."""
    ranges: list[float] = []
    means: list[float] = []
    counts: list[float] = []
    stack: list[float] = []
    for point in points:
        stack.append(float(point))
        while len(stack) >= 3:
            x_range = abs(stack[-1] - stack[-2])
            y_range = abs(stack[-2] - stack[-3])
            if x_range < y_range:
                break
            if len(stack) == 3:
                # Y contains the starting point: half a cycle, drop the first point of Y
                ranges.append(y_range)
                means.append(0.5 * (stack[0] + stack[1]))
                counts.append(0.5)
                stack.pop(0)
            else:
                ranges.append(y_range)
                means.append(0.5 * (stack[-2] + stack[-3]))
                counts.append(1.0)
                del stack[-3:-1]
    for a, b in zip(stack[:-1], stack[1:], strict=True):
        ranges.append(abs(b - a))
        means.append(0.5 * (a + b))
        counts.append(0.5)
    return ranges, means, counts


def rainflow(series) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rainflow count of a history, ASTM E1049-85 section 5.4.4 (residue as half cycles).

    Public as ``riser_cli.numerics.rainflow_cycles``. The history is first reduced to its
    peaks and valleys (:func:`turning_points`); the ranges left when no more full cycles can
    be extracted (the residue) count as half cycles.

    Parameters
    ----------
    series : array_like
        Load or stress history, shape (n,). Any unit [stress]; ranges come out in the same
        unit.

    Returns
    -------
    ranges : ndarray
        Cycle ranges (peak to valley) [stress], shape (k,).
    means : ndarray
        Cycle means [stress], shape (k,).
    counts : ndarray
        1.0 for a full cycle, 0.5 for a half cycle [-], shape (k,).

    Notes
    -----
    The cycles are in no particular order; :func:`cycle_histogram` sums equal ranges.

    Examples
    --------
    The worked example of ASTM E1049-85 (section 5.4.4, Fig. 6), counted by hand with the
    standard's three-point rule: the only full cycle is -1 -> 3 (range 4, mean 1); the residue
    -2, 1, -3, 5, -4, 4, -2 gives the half cycles 3, 4, 8, 9, 8, 6. So range 4 occurs 1.5
    times, range 8 once (two halves) and 3, 6, 9 half a time each, four cycles in all.

    >>> ranges, means, counts = rainflow([-2, 1, -3, 5, -1, 3, -4, 4, -2])
    >>> [(float(r), float(c)) for r, c in zip(*cycle_histogram(ranges, counts))]
    [(3.0, 0.5), (4.0, 1.5), (6.0, 0.5), (8.0, 1.0), (9.0, 0.5)]
    >>> float(counts.sum())
    4.0
    >>> [(float(r), float(m)) for r, m, c in zip(ranges, means, counts) if c == 1.0]
    [(4.0, 1.0)]
    """
    tp = turning_points(series)
    if tp.size < 2:
        return np.empty(0), np.empty(0), np.empty(0)
    full_ranges, full_means, residue, complete = _extract_full_cycles(tp)
    if complete:
        # no range is enclosed any more: every one left is a half cycle
        r_ranges = np.abs(np.diff(residue))
        r_means = 0.5 * (residue[:-1] + residue[1:])
        r_counts = np.full(r_ranges.size, 0.5)
    else:
        lists = _astm_three_point(residue)
        r_ranges, r_means, r_counts = (np.asarray(v, dtype=float) for v in lists)
    ranges = np.concatenate((full_ranges, r_ranges))
    means = np.concatenate((full_means, r_means))
    counts = np.concatenate((np.ones(full_ranges.size), r_counts))
    return ranges, means, counts


def rainflow_astm_reference(series) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The literal, point-by-point ASTM E1049 section 5.4.4 count (slow; for verification)."""
    ranges, means, counts = _astm_three_point(turning_points(series))
    return np.asarray(ranges, float), np.asarray(means, float), np.asarray(counts, float)


def cycle_histogram(ranges, counts, decimals: int = 12) -> tuple[np.ndarray, np.ndarray]:
    """Sum the counts of equal ranges (rounded to ``decimals``): sorted (range, count) pairs.

    Parameters
    ----------
    ranges, counts : array_like
        Cycle ranges [stress] and their counts [-], shape (k,) (as :func:`rainflow` gives).
    decimals : int
        Ranges equal after rounding to this many decimals are one bin.

    Returns
    -------
    ranges : ndarray
        The distinct ranges, increasing [stress].
    counts : ndarray
        Total count of each [-].

    Examples
    --------
    Two half cycles of range 2 make one cycle:

    >>> r, c = cycle_histogram([2.0, 1.0, 2.0], [0.5, 1.0, 0.5])
    >>> r.tolist(), c.tolist()
    ([1.0, 2.0], [1.0, 1.0])
    """
    rounded = np.round(np.asarray(ranges, dtype=float), decimals)
    unique, inverse = np.unique(rounded, return_inverse=True)
    total = np.zeros(unique.size)
    np.add.at(total, inverse, np.asarray(counts, dtype=float))
    return unique, total
