"""Wave scatter diagrams: occurrences to probabilities, and lumping cells into blocks.

A scatter diagram is a set of cells (Hs, Tp, heading sector) with their occurrences. A fatigue
assessment runs one sea state per cell, so a fine diagram of a few hundred cells is often
lumped into blocks first. The rule here (a common practice of riser fatigue, e.g. the block
method of DNV-RP-F204 2010 sec. 3.3 in spirit; the exact weights are stated, not taken from the
standard) keeps two things per block:

- its total probability, ``p_B = sum p_i``;
- the damage-equivalent wave height: the damage rate of a linear response grows as ``Hs^m``
  (the stress range scales with Hs, the S-N damage with its m-th power, Miner 1945), so
  ``Hs_B = (sum p_i Hs_i^m / p_B)^(1/m)`` keeps ``sum p_i Hs_i^m`` of the block;

and takes the probability-weighted mean period ``Tp_B = sum p_i Tp_i / p_B``. Cells of
different heading sectors are never lumped together. A block of one cell is that cell.
"""

from __future__ import annotations

import math

import numpy as np


def normalise(occurrences) -> np.ndarray:
    """Probabilities of the cells, ``occurrences / total`` [-].

    Parameters
    ----------
    occurrences : array_like
        Counts (or probabilities, or percentages) per cell, non-negative, not all zero.

    Returns
    -------
    ndarray
        Summing to 1.

    Examples
    --------
    >>> normalise([1, 3]).tolist()
    [0.25, 0.75]
    """
    n = np.asarray(occurrences, dtype=float)
    total = float(n.sum())
    if not total > 0.0:
        raise ValueError("the scatter diagram has no occurrences")
    return n / total


def lump(hs, tp, probability, hs_step, tp_step, exponent=3.0, group=None, origin=(0.0, 0.0)):
    """Lump cells into blocks of ``hs_step`` x ``tp_step`` (see the module docstring).

    A cell falls in block ``(floor((Hs - Hs_0) / hs_step), floor((Tp - Tp_0) / tp_step))`` of
    its group (heading sector), ``origin = (Hs_0, Tp_0)``.

    Parameters
    ----------
    hs, tp, probability : array_like
        Per cell: Hs [m], Tp [s], probability [-].
    hs_step, tp_step : float
        Block sizes [m], [s] (``inf`` = one block along that axis).
    exponent : float
        m of the damage-equivalent height [-] (the S-N slope).
    group : array_like of int or None
        Heading sector of each cell; None = one sector.
    origin : (float, float)
        Lower edge of the first block [m], [s].

    Returns
    -------
    hs, tp, probability : ndarray
        Per block, in the order of the first cell of each block.
    group : ndarray of int
        Sector of each block.
    members : list of ndarray
        Indices of the cells of each block.

    Examples
    --------
    Two cells of equal probability, Hs 1 and 3 m, in one block with m = 3: Hs_B = (14)^(1/3).

    >>> h, t, p, g, members = lump([1.0, 3.0], [6.0, 8.0], [0.5, 0.5], 10.0, 10.0)
    >>> round(float(h[0]), 6), float(t[0]), float(p[0])
    (2.410142, 7.0, 1.0)
    """
    hs = np.asarray(hs, dtype=float)
    tp = np.asarray(tp, dtype=float)
    p = np.asarray(probability, dtype=float)
    g = np.zeros(hs.size, dtype=int) if group is None else np.asarray(group, dtype=int)
    i = np.floor((hs - origin[0]) / hs_step) if math.isfinite(hs_step) else np.zeros(hs.size)
    j = np.floor((tp - origin[1]) / tp_step) if math.isfinite(tp_step) else np.zeros(tp.size)
    blocks: dict[tuple[int, int, int], list[int]] = {}
    for cell, key in enumerate(
        zip(g.tolist(), i.astype(int).tolist(), j.astype(int).tolist(), strict=False)
    ):
        blocks.setdefault(key, []).append(cell)
    out_hs, out_tp, out_p, out_g, members = [], [], [], [], []
    for (sector, _, _), cells in blocks.items():
        c = np.asarray(cells)
        pb = float(p[c].sum())
        if len(cells) == 1:  # a single cell stays exactly as it is
            h, t = float(hs[c[0]]), float(tp[c[0]])
        elif pb > 0.0:
            h = float((np.sum(p[c] * hs[c] ** exponent) / pb) ** (1.0 / exponent))
            t = float(np.sum(p[c] * tp[c]) / pb)
        else:
            h, t = float(hs[c].mean()), float(tp[c].mean())
        out_hs.append(h)
        out_tp.append(t)
        out_p.append(pb)
        out_g.append(sector)
        members.append(c)
    return np.array(out_hs), np.array(out_tp), np.array(out_p), np.array(out_g, dtype=int), members


def block_steps(hs, tp, blocks: int, group=None) -> tuple[float, float, tuple[float, float]]:
    """Block sizes that lump a diagram into at most ``blocks`` blocks.

    The Hs and Tp ranges of the cells are each cut into k equal intervals, k the largest whole
    number for which :func:`lump` gives at most ``blocks`` non-empty blocks (cells on the
    upper edge go in the last interval). A diagram of at most ``blocks`` cells is not lumped
    (steps 0 are returned: each cell its own block).

    Returns
    -------
    hs_step, tp_step : float
        [m], [s]; ``inf`` for an axis of one value.
    origin : (float, float)
        The smallest Hs and Tp [m], [s].
    """
    hs = np.asarray(hs, dtype=float)
    tp = np.asarray(tp, dtype=float)
    g = np.zeros(hs.size, dtype=int) if group is None else np.asarray(group, dtype=int)
    origin = (float(hs.min()), float(tp.min()))
    if hs.size <= blocks:
        return 0.0, 0.0, origin
    k_max = max(np.unique(hs).size, np.unique(tp).size)
    for k in range(k_max, 0, -1):
        steps = []
        for values, low in ((hs, origin[0]), (tp, origin[1])):
            width = float(values.max()) - low
            # a hair wider than range / k, so that the largest value falls in interval k - 1
            steps.append(width / k * (1.0 + 1e-9) if width > 0.0 else math.inf)
        i = np.floor((hs - origin[0]) / steps[0]) if math.isfinite(steps[0]) else 0 * hs
        j = np.floor((tp - origin[1]) / steps[1]) if math.isfinite(steps[1]) else 0 * tp
        if len(set(zip(g.tolist(), i.tolist(), j.tolist(), strict=False))) <= blocks:
            return steps[0], steps[1], origin
    return math.inf, math.inf, origin
