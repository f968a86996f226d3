"""Where a sampled curve crosses a level: linear interpolation between grid points (kernel).

Used for the operability envelope of a riser: the allowable offsets (watch circle) are where the
utilisation of the design limits, sampled on a grid of offsets, reaches 1 on either side of its
smallest value, and the iso-angle curves are where a flex-joint angle reaches a given value.
"""

from __future__ import annotations

import math

import numpy as np


def _between(x0: float, y0: float, x1: float, y1: float, level: float) -> float:
    """x where the straight line through (x0, y0) and (x1, y1) takes the value ``level``."""
    if y1 == y0:
        return 0.5 * (x0 + x1)
    return x0 + (level - y0) * (x1 - x0) / (y1 - y0)


def level_crossings(x, y, level: float) -> np.ndarray:
    """Every x where the piecewise-linear curve through (x, y) crosses ``level``, increasing.

    A grid point exactly at the level counts once; NaN values break the curve.

    Parameters
    ----------
    x : array_like, shape (n,)
        Increasing abscissae.
    y : array_like, shape (n,)
        Values.
    """
    x = np.asarray(x, dtype=float)
    d = np.asarray(y, dtype=float) - level
    out: list[float] = []
    for i in range(x.size - 1):
        a, b = d[i], d[i + 1]
        if not (math.isfinite(a) and math.isfinite(b)):
            continue
        if a == 0.0:
            out.append(float(x[i]))
        elif a * b < 0.0:
            out.append(_between(x[i], a, x[i + 1], b, 0.0))
    if x.size and d[-1] == 0.0:
        out.append(float(x[-1]))
    return np.array(sorted(set(out)))


def operable_interval(
    x, u, limit: float = 1.0, start: int | None = None
) -> tuple[float, float, int]:
    """The interval around the smallest value of ``u`` (or around ``start``) where ``u <= limit``.

    From the grid point of the smallest ``u`` the curve is followed both ways to the first
    grid point beyond ``limit``; the ends are the linearly interpolated crossings.

    Parameters
    ----------
    x : array_like, shape (n,)
        Increasing abscissae (offsets).
    u : array_like, shape (n,)
        Utilisation at the abscissae [-].
    limit : float
        Level of the limit (1 for a utilisation).
    start : int, optional
        Grid index to start from instead of the smallest ``u``.

    Returns
    -------
    low, high : float
        Ends of the interval; NaN when even the smallest ``u`` exceeds the limit; -inf / +inf
        when the limit is not reached on that side within the grid.
    best : int
        Index of the smallest ``u`` (-1 when ``u`` has no finite value).
    """
    x = np.asarray(x, dtype=float)
    u = np.asarray(u, dtype=float)
    finite = np.isfinite(u)
    if not finite.any():
        return math.nan, math.nan, -1
    best = int(np.nanargmin(np.where(finite, u, np.nan))) if start is None else int(start)
    if not finite[best] or u[best] > limit:
        return math.nan, math.nan, best
    high = math.inf
    for j in range(best + 1, x.size):
        if not finite[j] or u[j] > limit:
            high = _between(x[j - 1], u[j - 1], x[j], u[j], limit) if finite[j] else x[j - 1]
            break
    low = -math.inf
    for j in range(best - 1, -1, -1):
        if not finite[j] or u[j] > limit:
            low = _between(x[j], u[j], x[j + 1], u[j + 1], limit) if finite[j] else x[j + 1]
            break
    return float(low), float(high), best
