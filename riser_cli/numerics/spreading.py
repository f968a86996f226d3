"""Directional spreading functions and their discretisation into directions (kernel).

A short-crested sea has the directional spectrum ``S(w, theta) = S(w) D(theta - theta0)``
with a spreading function D of unit integral over the spread (DNV-RP-C205 (2010) 3.5.8;
Mitsuyasu et al. 1975 for cos-2s):

- ``cos2s``: ``D(t) = C(s) cos^{2s}(t / 2)`` on ``|t| <= pi``,
  ``C(s) = Gamma(s + 1) / (2 sqrt(pi) Gamma(s + 1/2))``;
- ``cosn``: ``D(t) = C(n) cos^n(t)`` on ``|t| <= pi / 2``,
  ``C(n) = Gamma(1 + n/2) / (sqrt(pi) Gamma(1/2 + n/2))`` (DNV-RP-C205 eq 3.5.8.5).

A narrower ``max_angle`` (half-width of the spread) truncates D and renormalises it to unit
integral over ``|t| <= max_angle``, numerically.

Discretisation into M directions, each carrying ``1/M`` of the energy:

- ``equal_energy``: the spread is cut at the quantiles ``j / M`` of D's distribution
  function; each direction sits at its bin's centroid ``integral t D dt / (1/M)``, so the
  directions have D's mean exactly and a variance below D's by the mean variance within the
  bins (which vanishes as M grows);
- ``random``: directions drawn from D by inverse transform of uniform variates of the seeded
  PCG64 stream (the same bits as :func:`riser_cli.numerics.spectra.random_phases`).
"""

from __future__ import annotations

import math

import numpy as np

#: Points of the grid on which D is integrated for quantiles and centroids.
GRID_POINTS = 20001


def spreading_constant(kind: str, exponent: float) -> float:
    """Normalising constant C of an untruncated spreading function (module docstring) [1/rad].

    Parameters
    ----------
    kind : {"cos2s", "cosn"}
    exponent : float
        s of cos-2s or n of cos^n [-], positive.

    Examples
    --------
    cos^2 spreading has ``C = 2 / pi``, cos-2s with s = 1 ``C = 1 / pi``:

    >>> round(spreading_constant("cosn", 2.0), 12) == round(2 / math.pi, 12)
    True
    >>> round(spreading_constant("cos2s", 1.0), 12) == round(1 / math.pi, 12)
    True
    """
    if kind == "cos2s":
        s = float(exponent)
        return math.exp(math.lgamma(s + 1.0) - math.lgamma(s + 0.5)) / (2.0 * math.sqrt(math.pi))
    if kind == "cosn":
        n = float(exponent)
        return math.exp(math.lgamma(1.0 + n / 2.0) - math.lgamma(0.5 + n / 2.0)) / math.sqrt(
            math.pi
        )
    raise ValueError(f"unknown spreading function {kind!r}")


def natural_half_width(kind: str) -> float:
    """Half-width [rad] over which a spreading function is defined: pi (cos-2s), pi/2 (cos^n)."""
    return math.pi if kind == "cos2s" else 0.5 * math.pi


def spreading_function(kind: str, exponent: float, angle, max_angle: float | None = None):
    """D(t) [1/rad] of the untruncated function at ``angle`` [rad] from the mean direction,
    zero beyond the spread (``max_angle``, default the natural half-width; no renormalisation
    here: see :func:`direction_grid`).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(-np.pi, np.pi, 20001)
    >>> round(float(np.trapezoid(spreading_function("cos2s", 10.0, t), t)), 8)
    1.0
    """
    t = np.asarray(angle, dtype=float)
    width = natural_half_width(kind) if max_angle is None else float(max_angle)
    c = spreading_constant(kind, exponent)
    if kind == "cos2s":
        d = c * np.abs(np.cos(0.5 * t)) ** (2.0 * exponent)
    else:
        d = c * np.abs(np.cos(t)) ** exponent
    inside = np.abs(t) <= min(width, natural_half_width(kind)) + 1e-15
    return np.where(inside, d, 0.0)


def direction_grid(
    kind: str, exponent: float, max_angle: float | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Fine grid of angles [rad] over the spread, D on it renormalised to unit integral, and
    its distribution function (0 to 1), for quantiles and centroids."""
    width = min(
        natural_half_width(kind) if max_angle is None else float(max_angle),
        natural_half_width(kind),
    )
    t = np.linspace(-width, width, GRID_POINTS)
    d = spreading_function(kind, exponent, t, width)
    steps = 0.5 * (d[1:] + d[:-1]) * np.diff(t)
    cdf = np.concatenate(([0.0], np.cumsum(steps)))
    total = float(cdf[-1])
    if not total > 0.0:
        raise ValueError("the spreading function holds no energy over the spread")
    return t, d / total, cdf / total


#: Third word of the direction draws' seed: keeps them off the streams of the wave phases
#: (``SeedSequence(seed)`` and ``SeedSequence([seed, partition])``), so that directions and
#: phases are independent (a sea whose phases followed its directions would not be
#: homogeneous in space).
DIRECTION_STREAM = 0x5D1


def _uniform(n: int, seed: int, stream: int = 0) -> np.ndarray:
    """``n`` doubles on [0, 1) from the PCG64 stream of ``SeedSequence([seed, stream,
    DIRECTION_STREAM])`` (top 53 bits)."""
    entropy = [seed, stream, DIRECTION_STREAM]
    raw = np.random.PCG64(np.random.SeedSequence(entropy)).random_raw(n)
    return (np.asarray(raw, dtype=np.uint64) >> np.uint64(11)).astype(float) * 2.0**-53


def discretise_directions(
    kind: str,
    exponent: float,
    count: int,
    method: str = "equal_energy",
    max_angle: float | None = None,
    seed: int = 1,
    draws: int = 1,
    stream: int = 0,
) -> np.ndarray:
    """Direction offsets [rad] from the mean direction, each carrying ``1 / count`` of the energy.

    Parameters
    ----------
    kind : {"cos2s", "cosn"}
    exponent : float
        s or n [-].
    count : int
        Directions M per frequency component.
    method : {"equal_energy", "random"}
        See the module docstring.
    max_angle : float, optional
        Half-width of the spread [rad]; default the function's own (pi or pi/2).
    seed : int
        ``random``: seed of the draws.
    draws : int
        ``random``: independent sets of ``count`` directions (one per frequency component).
    stream : int
        ``random``: the partition of a combined sea (partitions of one seed draw
        independent directions).

    Returns
    -------
    ndarray
        ``equal_energy``: shape (count,), the same for every frequency; ``random``: shape
        (draws, count).

    Examples
    --------
    Equal-energy directions are symmetric about the mean direction:

    >>> import numpy as np
    >>> t = discretise_directions("cos2s", 4.0, 5)
    >>> bool(abs(t.mean()) < 1e-12 and t[2] == 0.0)
    True
    """
    if count < 1:
        raise ValueError("at least one direction")
    t, d, cdf = direction_grid(kind, exponent, max_angle)
    if method == "equal_energy":
        if count == 1:
            return np.zeros(1)
        # integral of t D over [t0, t]: the centroid of a bin is its difference over 1/M
        first = np.concatenate(
            ([0.0], np.cumsum(0.5 * (t[1:] * d[1:] + t[:-1] * d[:-1]) * np.diff(t)))
        )
        edges = np.linspace(0.0, 1.0, count + 1)
        at = np.interp(edges, cdf, first)
        centroids = np.diff(at) * count
        # exact symmetry about the mean (the grid is symmetric; remove round-off)
        centroids = 0.5 * (centroids - centroids[::-1])
        return centroids
    if method == "random":
        u = _uniform(draws * count, seed, stream).reshape(draws, count)
        return np.interp(u, cdf, t)
    raise ValueError(f"unknown direction discretisation {method!r}")


def direction_moments(
    kind: str, exponent: float, max_angle: float | None = None
) -> tuple[float, float]:
    """Mean [rad] and standard deviation [rad] of the angle under D (grid quadrature)."""
    t, d, _ = direction_grid(kind, exponent, max_angle)
    mean = float(np.trapezoid(t * d, t))
    var = float(np.trapezoid((t - mean) ** 2 * d, t))
    return mean, math.sqrt(max(var, 0.0))
