"""Wave spectra, their discretisation into components and seeded random phases (kernel).

Spectra are one-sided densities in angular frequency, S(w) [m^2 s/rad], with the variance of
the surface elevation ``m0 = integral S dw`` and ``Hs = 4 sqrt(m0)``.

- Pierson-Moskowitz (DNV-RP-C205 (2010) eq 3.5.5.1):
  ``S_PM(w) = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (w / wp)^-4)``, ``wp = 2 pi / Tp``;
- JONSWAP (Hasselmann et al. 1973, Dtsch. Hydrogr. Z. A8(12); in the form of DNV-RP-C205
  eq 3.5.5.4): ``S_J = A_gamma S_PM gamma^exp(-1/2 ((w - wp) / (sigma wp))^2)``
  with ``A_gamma = 1 - 0.287 ln(gamma)``, sigma = 0.07 (w <= wp) or 0.09 (w > wp);
- default gamma from Tp / sqrt(Hs) (DNV-RP-C205 3.5.5.5): 5 below 3.6, 1 above 5,
  ``exp(5.75 - 1.15 Tp / sqrt(Hs))`` between.

Discretisation: the spectrum on [w_lo, w_hi] is cut into bins, one component per bin at the bin's
frequency with amplitude ``a = sqrt(2 E_bin)`` (E_bin the spectral energy of the bin), so the
components carry the variance of the range exactly. ``equal_frequency`` bins have one width
(component at the bin centre; the sea repeats after 2 pi / dw); ``equal_energy`` bins hold the
same energy (component at the frequency that halves the bin's energy; no repeat period).

Random phases: uniform on [0, 2 pi) from the 64-bit output of the PCG64 bit generator seeded
with ``numpy.random.SeedSequence(seed)``, turned into doubles by taking the top 53 bits. NumPy
guarantees that stream for a given seed on every platform and version (NEP 19: bit generators
and SeedSequence are stable; distribution methods may change, so none is used).
"""

from __future__ import annotations

import math

import numpy as np


def dnv_gamma(hs: float, tp: float) -> float:
    """JONSWAP peak enhancement gamma from Tp / sqrt(Hs) (DNV-RP-C205 (2010) 3.5.5.5) [-].

    ``gamma = 5`` for ``Tp / sqrt(Hs) <= 3.6``, ``exp(5.75 - 1.15 Tp / sqrt(Hs))`` up to 5, and
    1 (Pierson-Moskowitz) beyond, with Tp in s and Hs in m.

    Parameters
    ----------
    hs : float
        Significant wave height [m].
    tp : float
        Peak period [s].

    Returns
    -------
    float
        gamma [-].

    Examples
    --------
    Hs = 4 m: Tp = 6 s gives Tp / sqrt(Hs) = 3 (steep sea, gamma = 5), Tp = 10 s gives 5
    (gamma = 1) and Tp = 8 s gives 4, so ``gamma = exp(5.75 - 4.6) = exp(1.15)``:

    >>> dnv_gamma(4.0, 6.0), dnv_gamma(4.0, 10.0)
    (5.0, 1.0)
    >>> round(dnv_gamma(4.0, 8.0), 4), round(math.exp(1.15), 4)
    (3.1582, 3.1582)
    """
    ratio = tp / math.sqrt(hs)
    if ratio <= 3.6:
        return 5.0
    if ratio >= 5.0:
        return 1.0
    return math.exp(5.75 - 1.15 * ratio)


def pierson_moskowitz(omega, hs: float, tp: float) -> np.ndarray:
    """Pierson-Moskowitz spectrum S(w) [m^2 s/rad] (DNV-RP-C205 eq 3.5.5.1).

    ``S_PM(w) = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (w / wp)^-4)`` with ``wp = 2 pi / Tp``: a fully
    developed sea; its variance is exactly ``Hs^2 / 16``.

    Parameters
    ----------
    omega : array_like
        Angular frequencies [rad/s]; 0 where omega <= 0.
    hs : float
        Significant wave height [m].
    tp : float
        Peak period [s].

    Returns
    -------
    ndarray
        S(w) [m^2 s/rad], the shape of ``omega``.

    Examples
    --------
    The variance m0 of a sea of Hs = 4 m is ``Hs^2 / 16 = 1 m^2``, whatever Tp:

    >>> import numpy as np
    >>> w = np.linspace(0.01, 10.0, 20000)
    >>> round(spectral_moment(w, pierson_moskowitz(w, 4.0, 10.0), 0), 3)
    1.0
    """
    w = np.asarray(omega, dtype=float)
    wp = 2.0 * math.pi / tp
    out = np.zeros_like(w)
    pos = w > 0
    # products instead of powers (the spectrum is evaluated on grids of ~10^4 points per sea)
    inv = 1.0 / w[pos]
    wr2 = wp * inv
    wr2 *= wr2
    inv5 = inv * inv
    inv5 *= inv5
    inv5 *= inv
    out[pos] = (5.0 / 16.0 * hs**2 * wp**4) * inv5 * np.exp(-1.25 * wr2 * wr2)
    return out


def jonswap(omega, hs: float, tp: float, gamma: float | None = None) -> np.ndarray:
    """JONSWAP spectrum S(w) [m^2 s/rad] in the DNV-RP-C205 form (eq 3.5.5.4).

    The spectrum of a fetch-limited sea (Hasselmann et al. 1973): the Pierson-Moskowitz
    spectrum times the peak enhancement ``gamma^exp(-1/2 ((w - wp) / (sigma wp))^2)``, scaled
    by ``1 - 0.287 ln(gamma)`` so that its variance stays close to ``Hs^2 / 16``.

    Parameters
    ----------
    omega : array_like
        Angular frequencies [rad/s].
    hs, tp : float
        Significant wave height [m] and peak period [s].
    gamma : float, optional
        Peak enhancement [-]; default :func:`dnv_gamma`. 1 gives Pierson-Moskowitz.

    Returns
    -------
    ndarray
        S(w) [m^2 s/rad], the shape of ``omega``.

    Examples
    --------
    Hs = 4 m, Tp = 10 s, gamma = 3.3: the variance is ``Hs^2 / 16 = 1 m^2`` within the
    0.3 % of DNV's normalising factor, and the peak is at ``wp = 2 pi / Tp``:

    >>> import numpy as np
    >>> w = np.linspace(0.01, 10.0, 20000)
    >>> s = jonswap(w, 4.0, 10.0, gamma=3.3)
    >>> round(spectral_moment(w, s, 0) / (4.0**2 / 16.0), 2)
    1.0
    >>> round(float(w[np.argmax(s)]), 3), round(2 * math.pi / 10.0, 3)
    (0.628, 0.628)
    >>> bool(np.allclose(jonswap(w, 4.0, 10.0, gamma=1.0), pierson_moskowitz(w, 4.0, 10.0)))
    True
    """
    g = dnv_gamma(hs, tp) if gamma is None else gamma
    w = np.asarray(omega, dtype=float)
    wp = 2.0 * math.pi / tp
    sigma = np.where(w <= wp, 0.07, 0.09)
    x = (w - wp) / (sigma * wp)
    peak = np.exp(math.log(g) * np.exp(-0.5 * x * x))  # gamma ** exp(...)
    return (1.0 - 0.287 * math.log(g)) * pierson_moskowitz(w, hs, tp) * peak


def table_spectrum(omega, frequencies, densities) -> np.ndarray:
    """A tabulated spectrum, linear between the rows and zero outside them [m^2 s/rad]."""
    f = np.asarray(frequencies, dtype=float)
    s = np.asarray(densities, dtype=float)
    return np.interp(np.asarray(omega, dtype=float), f, s, left=0.0, right=0.0)


def spectral_moment(omega, density, order: int) -> float:
    """``m_n = integral w^n S(w) dw`` by the trapezoidal rule on the given grid.

    Parameters
    ----------
    omega : array_like
        Angular frequencies [rad/s], increasing, shape (m,).
    density : array_like
        S(w) on them [m^2 s/rad] (or any one-sided density per rad/s), shape (m,).
    order : int
        n.

    Returns
    -------
    float
        m_n [m^2 (rad/s)^n] (m0 is the variance; ``Hs = 4 sqrt(m0)``, the mean zero
        up-crossing period ``Tz = 2 pi sqrt(m0 / m2)``).

    Examples
    --------
    A flat density of 1 m^2 s/rad over 0-2 rad/s: ``m0 = 2`` and ``m1 = 2^2 / 2 = 2`` (the
    trapezoidal rule is exact for both):

    >>> spectral_moment([0.0, 1.0, 2.0], [1.0, 1.0, 1.0], 0)
    2.0
    >>> spectral_moment([0.0, 1.0, 2.0], [1.0, 1.0, 1.0], 1)
    2.0
    """
    w = np.asarray(omega, dtype=float)
    return float(cumulative_energy(w, w**order * np.asarray(density, dtype=float))[-1])


def cumulative_energy(omega, density) -> np.ndarray:
    """Running integral of S from the first grid point (trapezoidal), same shape as omega."""
    w = np.asarray(omega, dtype=float)
    s = np.asarray(density, dtype=float)
    return np.concatenate(([0.0], np.cumsum(0.5 * (s[1:] + s[:-1]) * np.diff(w))))


def energy_quantile_range(omega, density, low: float, high: float) -> tuple[float, float]:
    """Frequencies [rad/s] below which the fractions ``low`` and ``high`` of the energy lie."""
    w = np.asarray(omega, dtype=float)
    c = cumulative_energy(w, density)
    if c[-1] <= 0.0:
        return float(w[0]), float(w[-1])
    c = c / c[-1]
    return float(np.interp(low, c, w)), float(np.interp(high, c, w))


def discretise(omega, density, n: int, method: str = "equal_energy"):
    """Cut a spectrum given on a fine grid into ``n`` components of the same total variance.

    Parameters
    ----------
    omega, density : array_like, shape (m,)
        Fine grid [rad/s], increasing, covering the range to discretise, and S on it
        [m^2 s/rad].
    n : int
        Number of components.
    method : {"equal_energy", "equal_frequency"}

    Returns
    -------
    frequencies : ndarray, shape (n,)
        Component angular frequencies [rad/s].
    amplitudes : ndarray, shape (n,)
        Component amplitudes [m], ``sum a^2 / 2`` = energy of the range.
    edges : ndarray, shape (n + 1,)
        Bin edges [rad/s] (``numpy.diff(edges)`` are the bin widths, for response spectra).

    Examples
    --------
    The components of a JONSWAP sea carry its variance, ``sum a^2 / 2 = m0``; with equal
    energy bins every amplitude is ``sqrt(2 m0 / n)``:

    >>> import numpy as np
    >>> w = np.linspace(0.01, 10.0, 20000)
    >>> s = jonswap(w, 4.0, 10.0)
    >>> f, a, edges = discretise(w, s, 50)
    >>> m0 = spectral_moment(w, s, 0)
    >>> round(float(np.sum(a**2 / 2)), 6) == round(m0, 6)
    True
    >>> bool(np.allclose(a, math.sqrt(2.0 * m0 / 50)))
    True
    >>> bool(np.all((f > edges[:-1]) & (f < edges[1:])))
    True
    """
    w = np.asarray(omega, dtype=float)
    c = cumulative_energy(w, density)
    total = c[-1]
    if method == "equal_frequency":
        edges = np.linspace(w[0], w[-1], n + 1)
        energy = np.diff(np.interp(edges, w, c))
        freqs = 0.5 * (edges[1:] + edges[:-1])
    elif method == "equal_energy":
        levels = total * np.arange(n + 1) / n
        edges = _inverse_cumulative(levels, w, c)
        freqs = _inverse_cumulative(total * (np.arange(n) + 0.5) / n, w, c)
        energy = np.full(n, total / n)
    else:
        raise ValueError(f"unknown discretisation {method!r}")
    return freqs, np.sqrt(2.0 * np.maximum(energy, 0.0)), edges


def _inverse_cumulative(levels, w, c):
    # c is non-decreasing; flat stretches (zero density) must not confuse np.interp
    keep = np.concatenate(([True], np.diff(c) > 0.0))
    return np.interp(levels, c[keep], w[keep])


def random_phases(n: int, seed: int) -> np.ndarray:
    """``n`` phases uniform on [0, 2 pi) [rad], the same for a given seed on every machine.

    The top 53 bits of the raw 64-bit PCG64 stream (seeded through ``SeedSequence(seed)``) give
    doubles on [0, 1) exactly as ``numpy.random.Generator.random`` does, without depending on a
    distribution method (see the module docstring).

    Parameters
    ----------
    n : int
        Number of phases.
    seed : int
        Seed (the case's ``seed``).

    Returns
    -------
    ndarray
        Phases [rad], shape (n,).

    Examples
    --------
    The same as ``numpy.random.default_rng(seed).random(n)`` scaled by 2 pi:

    >>> import numpy as np
    >>> phases = random_phases(1000, seed=7)
    >>> bool(np.all((phases >= 0.0) & (phases < 2 * math.pi)))
    True
    >>> bool(np.allclose(phases, 2 * math.pi * np.random.default_rng(7).random(1000)))
    True
    """
    raw = np.random.PCG64(np.random.SeedSequence(seed)).random_raw(n)
    unit = (np.asarray(raw, dtype=np.uint64) >> np.uint64(11)).astype(float) * 2.0**-53
    return 2.0 * math.pi * unit
