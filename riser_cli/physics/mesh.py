"""Stations along the riser: a 1-D mesh in arc length shared by every solver.

Nodes always fall on section boundaries, on the mean water level and at the lateral supports
(a spring acts at a node), so that every element has
one set of section properties and is either wholly submerged or wholly in air; the effective
tension is then exactly piecewise linear between nodes.

Graded meshes (``MeshSettings.refinements``): the element length follows the size field

    h(s) = min(h_0, min_z [h_z + ln(g) d_z(s)]),

with h_0 the base length, h_z the length inside refinement z, d_z(s) the distance from it and
g the ``growth`` ratio. Each interval between breakpoints gets ``ceil(integral ds / h)``
elements, placed at equal steps of that integral, so neighbouring elements differ by the ratio
g away from a refinement (h_z g^i). h is piecewise linear: the integral and its inverse are
exact (logarithms on each linear piece).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from riser_cli.model.analyses import MeshSettings
from riser_cli.model.riser import Riser

#: Largest mesh any analysis accepts; the case loader refuses larger ones before allocating.
MAX_ELEMENTS = 100_000


class MeshTooLargeError(ValueError):
    """The requested mesh exceeds :data:`MAX_ELEMENTS`."""


@dataclass(frozen=True)
class Mesh:
    """Nodes along arc length and the section each element belongs to.

    Attributes
    ----------
    nodes : ndarray, shape (n_nodes,)
        Arc length of each node [m], 0 at the top, increasing.
    element_section : ndarray of int, shape (n_elements,)
        Index into ``riser.sections`` of each element.
    """

    nodes: np.ndarray
    element_section: np.ndarray

    @property
    def n_elements(self) -> int:
        """Number of elements."""
        return int(self.nodes.size - 1)

    @property
    def element_lengths(self) -> np.ndarray:
        """Element lengths [m]."""
        return np.diff(self.nodes)

    @property
    def midpoints(self) -> np.ndarray:
        """Arc length of element midpoints [m]."""
        return 0.5 * (self.nodes[:-1] + self.nodes[1:])


#: Shortest interval the mesh splits off at MWL [m].
_MIN_SPLIT = 1e-6


def breakpoints(riser: Riser) -> list[tuple[float, float, int]]:
    """Intervals ``(s_start, s_end, section_index)`` split at section ends, at MWL and at the
    lateral supports (``riser.supports``: each gets a node, where its spring acts)."""
    ends = riser.section_ends
    # a vertical riser crosses z = 0 at s = top elevation
    splits = sorted({riser.top.elevation, *(x.arc_length for x in riser.supports)})
    intervals: list[tuple[float, float, int]] = []
    for index in range(len(riser.sections)):
        a, b = ends[index], ends[index + 1]
        cuts = [a]
        for s in splits:
            # no split within a micrometre of a node already there: a sliver element is singular
            if a < s < b and s - cuts[-1] > _MIN_SPLIT and b - s > _MIN_SPLIT:
                cuts.append(s)
        cuts.append(b)
        intervals += [(x, y, index) for x, y in zip(cuts[:-1], cuts[1:], strict=True)]
    return intervals


def element_count(riser: Riser, settings: MeshSettings, default_elements: int) -> list[int]:
    """Elements per interval of :func:`breakpoints`, without allocating the mesh.

    Raises
    ------
    MeshTooLargeError
        When the total exceeds :data:`MAX_ELEMENTS`.
    """
    intervals = breakpoints(riser)
    lengths = np.array([b - a for a, b, _ in intervals])
    total_length = float(lengths.sum())
    if settings.refinements:
        field = SizeField.of(riser, settings, default_elements)
        ca, cb = field.integral([0.0, total_length])
        if not float(cb - ca) <= MAX_ELEMENTS:  # NaN included (vanishing element lengths)
            raise MeshTooLargeError(
                f"the refined mesh would have more elements than the limit of {MAX_ELEMENTS:,}"
            )
        counts = [field.count(a, b) for a, b, _ in intervals]
    elif settings.element_length is not None:
        if total_length / settings.element_length > MAX_ELEMENTS:
            # refused before ceil() meets an infinity
            raise MeshTooLargeError(
                f"the mesh would have about {total_length / settings.element_length:,.0f} "
                f"elements, more than the limit of {MAX_ELEMENTS:,}"
            )
        else:
            counts = [
                max(1, math.ceil(length / settings.element_length - 1e-9)) for length in lengths
            ]
    else:
        target = settings.elements if settings.elements is not None else default_elements
        target = max(target, len(intervals))
        if target > MAX_ELEMENTS:
            counts = [target]
        else:
            # largest-remainder allocation in proportion to length, at least one element each
            exact = lengths / total_length * target
            counts_arr = np.maximum(1, np.floor(exact).astype(int))
            while counts_arr.sum() < target:
                counts_arr[np.argmax(exact - counts_arr)] += 1
            while counts_arr.sum() > target:
                candidates = np.where(counts_arr > 1)[0]
                counts_arr[candidates[np.argmin((exact - counts_arr)[candidates])]] -= 1
            counts = [int(c) for c in counts_arr]
    total = int(sum(counts))
    if total > MAX_ELEMENTS:
        raise MeshTooLargeError(
            f"the mesh would have {total:,} elements, more than the limit of {MAX_ELEMENTS:,}"
        )
    return counts


def build_mesh(riser: Riser, settings: MeshSettings, default_elements: int = 100) -> Mesh:
    """Mesh of the riser honouring section boundaries and the mean water level.

    Parameters
    ----------
    riser : Riser
        The riser (section lengths, top elevation).
    settings : MeshSettings
        ``elements`` (total count, shared out in proportion to length) or ``element_length``
        (target length [m]); neither = ``default_elements``. With ``refinements`` the mesh is
        graded (module docstring): ``element_length`` (or the riser length over ``elements``)
        is the base length h_0.
    default_elements : int
        Element count when the settings give none.
    """
    intervals = breakpoints(riser)
    counts = element_count(riser, settings, default_elements)
    field = SizeField.of(riser, settings, default_elements) if settings.refinements else None
    pieces = [np.array([0.0])]
    sections: list[np.ndarray] = []
    for (a, b, index), count in zip(intervals, counts, strict=True):
        if field is None:
            pieces.append(np.linspace(a, b, count + 1)[1:])
        else:
            pieces.append(field.nodes(a, b, count)[1:])
        sections.append(np.full(count, index, dtype=int))
    nodes = np.concatenate(pieces)
    nodes[-1] = riser.length  # exact end despite rounding in the sums
    return Mesh(nodes=nodes, element_section=np.concatenate(sections))


@dataclass(frozen=True)
class SizeField:
    """The piecewise-linear element-length field of a graded mesh (module docstring).

    Attributes
    ----------
    knots : ndarray
        Arc lengths [m] between which h is linear, increasing, from 0 to L.
    sizes : ndarray
        h at the knots [m].
    cumulative : ndarray
        ``integral_0^s ds / h`` at the knots [-].
    """

    knots: np.ndarray
    sizes: np.ndarray
    cumulative: np.ndarray

    @classmethod
    def of(cls, riser: Riser, settings: MeshSettings, default_elements: int) -> SizeField:
        """The size field of ``settings`` on ``riser``."""
        length = riser.length
        if settings.element_length is not None:
            base = float(settings.element_length)
        else:
            count = settings.elements if settings.elements is not None else default_elements
            base = length / max(int(count), 1)
        # h = h_z + ln(g) d: equal steps of the integral make neighbours differ by the ratio g
        slope = math.log(float(settings.growth))
        zones = [
            (
                max(0.0, min(r.start, r.end)),
                min(length, max(r.start, r.end)),
                float(r.element_length),
            )
            for r in settings.refinements
        ]
        # the lines whose lower envelope h is: the base, each zone's level and its two ramps
        lines = [(base, 0.0)]
        for a, b, h in zones:
            lines += [(h, 0.0), (h + slope * a, -slope), (h - slope * b, slope)]
        knots = [0.0, length] + [x for a, b, _ in zones for x in (a, b)]
        knots += [x for a, b, _ in breakpoints(riser) for x in (a, b)]
        for i, (a1, b1) in enumerate(lines):
            for a2, b2 in lines[i + 1 :]:
                if b1 != b2:
                    knots.append((a2 - a1) / (b1 - b2))
        knots_arr = np.unique(np.clip(np.array(knots, dtype=float), 0.0, length))

        def size(x: np.ndarray) -> np.ndarray:
            h = np.full_like(x, base)
            for a, b, hz in zones:
                d = np.maximum(np.maximum(a - x, x - b), 0.0)
                h = np.minimum(h, hz + slope * d)
            return h

        sizes = size(knots_arr)
        dx = np.diff(knots_arr)
        h0, h1 = sizes[:-1], sizes[1:]
        ratio = h1 / h0
        with np.errstate(divide="ignore", invalid="ignore"):
            # integral of ds / (h0 + beta (s - s0)) over a linear piece
            pieces = np.where(np.abs(ratio - 1.0) < 1e-12, dx / h0, dx * np.log(ratio) / (h1 - h0))
        cumulative = np.concatenate(([0.0], np.cumsum(pieces)))
        return cls(knots_arr, sizes, cumulative)

    def integral(self, s) -> np.ndarray:
        """``integral_0^s ds / h`` [-] at arc lengths ``s``."""
        s = np.atleast_1d(np.asarray(s, dtype=float))
        i = np.clip(np.searchsorted(self.knots, s, side="right") - 1, 0, self.knots.size - 2)
        x0, h0 = self.knots[i], self.sizes[i]
        beta = (self.sizes[i + 1] - h0) / (self.knots[i + 1] - x0)
        h = h0 + beta * (s - x0)
        with np.errstate(divide="ignore", invalid="ignore"):
            part = np.where(
                np.abs(beta) * (s - x0) < 1e-12 * h0, (s - x0) / h0, np.log(h / h0) / beta
            )
        return self.cumulative[i] + part

    def inverse(self, c) -> np.ndarray:
        """Arc lengths [m] where the integral equals ``c``."""
        c = np.atleast_1d(np.asarray(c, dtype=float))
        i = np.clip(np.searchsorted(self.cumulative, c, side="right") - 1, 0, self.knots.size - 2)
        x0, h0 = self.knots[i], self.sizes[i]
        beta = (self.sizes[i + 1] - h0) / (self.knots[i + 1] - x0)
        step = c - self.cumulative[i]
        with np.errstate(over="ignore", invalid="ignore"):
            curved = x0 + h0 * np.expm1(beta * step) / np.where(beta == 0.0, 1.0, beta)
        return np.where(beta == 0.0, x0 + h0 * step, curved)

    def count(self, a: float, b: float) -> int:
        """Elements of the interval [a, b]: ``ceil(integral ds / h)``, at least one."""
        ca, cb = self.integral([a, b])
        return max(1, math.ceil(float(cb - ca) - 1e-9))

    def nodes(self, a: float, b: float, count: int) -> np.ndarray:
        """``count + 1`` nodes from a to b at equal steps of the integral [m]."""
        ca, cb = self.integral([a, b])
        out = self.inverse(np.linspace(ca, cb, count + 1))
        out[0], out[-1] = a, b
        return out
