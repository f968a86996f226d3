"""Spectral fatigue damage from a stress spectrum: narrow-band Rayleigh and Dirlik (1985).

The stress is a zero-mean stationary Gaussian process with one-sided spectrum S(f) [stress^2/Hz]
and spectral moments ``m_n = integral f^n S(f) df`` (f in Hz).

- Narrow band (Rayleigh): stress ranges S = 2 x amplitude, amplitudes Rayleigh with the
  standard deviation ``sigma = sqrt(m0)``, one cycle per mean up-crossing,
  ``nu_0 = sqrt(m2 / m0)``. For one slope ``N = a S^-m`` the damage over a duration T is the
  closed form ``D = nu_0 T / a * Gamma(1 + m/2) * (2 sqrt(2) sigma)^m`` (standards.md 3.5;
  DNV-RP-C203 2016 eq D.2). For two slopes the integral splits at the knee into incomplete
  gamma functions (:func:`narrow_band_damage_two_slope`).
- Dirlik (1985, PhD thesis, Warwick; also Bishop & Sherratt 1989): an empirical probability
  density of rainflow ranges from m0, m1, m2, m4, with cycles at the rate of peaks
  ``nu_p = sqrt(m4 / m2)``; see :func:`dirlik_range_pdf`. As the spectrum narrows
  (irregularity factor -> 1) it tends to the Rayleigh density.

Stress in any consistent unit: the S-N function receives ranges in the unit of the spectrum's
square root.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from scipy import special
from scipy.integrate import trapezoid as _trapezoid


def spectral_moments(frequency, spectrum, orders=(0, 1, 2, 4)) -> dict[int, float]:
    """Spectral moments ``m_n = integral f^n S(f) df`` by the trapezoidal rule.

    Parameters
    ----------
    frequency : array_like
        Frequencies f [Hz], increasing.
    spectrum : array_like
        One-sided spectral density S(f) [stress^2/Hz].
    orders : tuple of int
        The n wanted.

    Returns
    -------
    dict of int -> float
        m_n [stress^2 Hz^n] by order.

    Examples
    --------
    A flat spectrum of 100 MPa^2/Hz over 0-1 Hz: ``m0 = 100 MPa^2`` and ``m1 = 100 / 2 =
    50 MPa^2 Hz`` (the trapezoidal rule is exact for both):

    >>> moments = spectral_moments([0.0, 0.5, 1.0], [100.0, 100.0, 100.0], orders=(0, 1))
    >>> moments
    {0: 100.0, 1: 50.0}
    """
    f = np.asarray(frequency, dtype=float)
    s = np.asarray(spectrum, dtype=float)
    return {n: float(_trapezoid(f**n * s, f)) for n in orders}


def narrow_band_damage(m0: float, m2: float, duration: float, log_a: float, m: float) -> float:
    """Narrow-band damage for one slope: ``nu_0 T / a Gamma(1 + m/2) (2 sqrt(2 m0))^m``.

    Rayleigh-distributed amplitudes, one cycle per mean up-crossing (``nu_0 = sqrt(m2 / m0)``,
    f in Hz); DNV-RP-C203 2016 eq D.2.

    Parameters
    ----------
    m0, m2 : float
        Spectral moments [stress^2], [stress^2 Hz^2].
    duration : float
        Exposure T [s].
    log_a, m : float
        S-N curve ``N = a S^-m``: log10 a [-] with S in the stress unit, slope m [-].

    Returns
    -------
    float
        Damage D [-] over T.

    Examples
    --------
    With m = 2 the damage is the number of cycles times the mean square range over a, and the
    mean square of Rayleigh ranges is ``8 m0`` (amplitudes: ``2 m0``). m0 = 100 MPa^2 and
    m2 = 25 MPa^2 Hz^2 give 0.5 cycles per second, 500 in 1000 s, so
    ``D = 500 * 800 / 10^6 = 0.4``:

    >>> round(narrow_band_damage(100.0, 25.0, 1000.0, 6.0, 2.0), 12)
    0.4
    """
    nu0 = math.sqrt(m2 / m0)
    return (
        nu0
        * duration
        * 10.0 ** (-log_a)
        * math.gamma(1.0 + m / 2.0)
        * (2.0 * math.sqrt(2.0 * m0)) ** m
    )


def narrow_band_damage_two_slope(
    m0: float,
    m2: float,
    duration: float,
    log_a1: float,
    m1: float,
    log_a2: float,
    m2_slope: float,
    s_knee: float,
) -> float:
    """Narrow-band damage for a two-slope curve (slope m1 above the knee range, m2 below).

    With ``x = (s_knee / (2 sqrt(2 m0)))^2`` the Rayleigh integral splits into
    ``(2 sqrt(2 m0))^m1 Gamma(1 + m1/2, x) / a1 + (2 sqrt(2 m0))^m2 gamma(1 + m2/2, x) / a2``
    (upper and lower incomplete gamma functions), times ``nu_0 T`` (DNV-RP-C203 2016 app. D).

    Parameters
    ----------
    m0, m2 : float
        Spectral moments [stress^2], [stress^2 Hz^2].
    duration : float
        Exposure T [s].
    log_a1, m1 : float
        Curve for ranges above ``s_knee``: ``N = a1 S^-m1`` (log10 a1, slope) [-].
    log_a2, m2_slope : float
        Curve below ``s_knee`` [-].
    s_knee : float
        Stress range at the change of slope [stress] (``SNCurve.s_knee``).

    Returns
    -------
    float
        Damage D [-] over T.

    Examples
    --------
    A knee at 0 puts every range on the upper branch, a knee far above the ranges every range
    on the lower one: both give the one-slope damage of that branch.

    >>> args = (100.0, 25.0, 1000.0)
    >>> one = narrow_band_damage(*args, 12.0, 3.0)
    >>> round(narrow_band_damage_two_slope(*args, 12.0, 3.0, 15.0, 5.0, 0.0) / one, 12)
    1.0
    >>> five = narrow_band_damage(*args, 15.0, 5.0)
    >>> round(narrow_band_damage_two_slope(*args, 12.0, 3.0, 15.0, 5.0, 1e6) / five, 12)
    1.0
    """
    nu0 = math.sqrt(m2 / m0)
    scale = 2.0 * math.sqrt(2.0 * m0)
    x = (s_knee / scale) ** 2
    g1 = 1.0 + m1 / 2.0
    g2 = 1.0 + m2_slope / 2.0
    upper = special.gammaincc(g1, x) * special.gamma(g1) * scale**m1 * 10.0 ** (-log_a1)
    lower = special.gammainc(g2, x) * special.gamma(g2) * scale**m2_slope * 10.0 ** (-log_a2)
    return float(nu0 * duration * (upper + lower))


def rayleigh_range_pdf(ranges, m0: float) -> np.ndarray:
    """Density of stress ranges S = 2A of a narrow-band process: ``S/(4 m0) exp(-S^2/(8 m0))``.

    Parameters
    ----------
    ranges : array_like
        Stress ranges S [stress].
    m0 : float
        Variance of the stress [stress^2].

    Returns
    -------
    ndarray
        p(S) [1/stress].
    """
    s = np.asarray(ranges, dtype=float)
    return s / (4.0 * m0) * np.exp(-(s**2) / (8.0 * m0))


def dirlik_parameters(m0: float, m1: float, m2: float, m4: float) -> dict[str, float]:
    """Dirlik's constants D1, D2, D3, Q, R from the spectral moments (Dirlik 1985).

    Also the irregularity factor ``gamma = m2 / sqrt(m0 m4)`` and the mean frequency ratio
    ``xm = m1 / m0 sqrt(m2 / m4)`` [-]. D1 + D2 + D3 = 1 (the density integrates to 1).
    """
    xm = m1 / m0 * math.sqrt(m2 / m4)
    gamma = m2 / math.sqrt(m0 * m4)  # irregularity factor, 1 for a narrow band
    d1 = 2.0 * (xm - gamma**2) / (1.0 + gamma**2)
    r = (gamma - xm - d1**2) / (1.0 - gamma - d1 + d1**2)
    d2 = (1.0 - gamma - d1 + d1**2) / (1.0 - r)
    d3 = 1.0 - d1 - d2
    q = 1.25 * (gamma - d3 - d2 * r) / d1
    return {"D1": d1, "D2": d2, "D3": d3, "Q": q, "R": r, "gamma": gamma, "xm": xm}


def dirlik_range_pdf(ranges, m0: float, m1: float, m2: float, m4: float) -> np.ndarray:
    """Dirlik (1985) density of rainflow stress ranges S.

    ``p(S) = [D1/Q e^{-Z/Q} + D2 Z/R^2 e^{-Z^2/(2R^2)} + D3 Z e^{-Z^2/2}] / (2 sqrt(m0))``
    with the normalised range ``Z = S / (2 sqrt(m0))`` (Dirlik 1985, constants from
    :func:`dirlik_parameters`).

    Parameters
    ----------
    ranges : array_like
        Stress ranges S [stress].
    m0, m1, m2, m4 : float
        Spectral moments of the stress, f in Hz [stress^2 Hz^n].

    Returns
    -------
    ndarray
        p(S) [1/stress].

    Examples
    --------
    A broad band (flat 0.05-1 Hz, m0 = 100 MPa^2): the density integrates to 1:

    >>> import numpy as np
    >>> f = np.linspace(0.05, 1.0, 2001)
    >>> m = spectral_moments(f, np.full(f.size, 100.0 / 0.95))
    >>> s = np.linspace(0.0, 200.0, 200001)
    >>> p = dirlik_range_pdf(s, m[0], m[1], m[2], m[4])
    >>> round(float(np.sum(p) * (s[1] - s[0])), 4)
    1.0
    """
    p = dirlik_parameters(m0, m1, m2, m4)
    z = np.asarray(ranges, dtype=float) / (2.0 * math.sqrt(m0))
    d1, d2, d3, q, r = p["D1"], p["D2"], p["D3"], p["Q"], p["R"]
    density = (
        d1 / q * np.exp(-z / q)
        + d2 * z / r**2 * np.exp(-(z**2) / (2.0 * r**2))
        + d3 * z * np.exp(-(z**2) / 2.0)
    )
    return density / (2.0 * math.sqrt(m0))


def _range_grid(m0: float, q: float = 1.0, r: float = 1.0, points: int = 20001) -> np.ndarray:
    # up to a normalised range where every term (weighted by S^5) is negligible
    z_max = max(14.0, 14.0 * abs(r), 60.0 * abs(q))
    return np.linspace(0.0, z_max * 2.0 * math.sqrt(m0), points)


def damage_from_range_pdf(
    pdf: np.ndarray,
    ranges: np.ndarray,
    cycle_rate: float,
    duration: float,
    cycles_to_failure: Callable[[np.ndarray], np.ndarray],
) -> float:
    """``rate T integral p(S) / N(S) dS`` on the grid ``ranges`` (trapezoidal rule)."""
    inverse = np.zeros_like(ranges)
    positive = ranges > 0.0
    inverse[positive] = 1.0 / cycles_to_failure(ranges[positive])
    return float(cycle_rate * duration * _trapezoid(pdf * inverse, ranges))


def dirlik_damage(
    moments: dict[int, float],
    duration: float,
    cycles_to_failure: Callable[[np.ndarray], np.ndarray],
) -> float:
    """Dirlik damage over ``duration`` [s]: peaks at ``sqrt(m4/m2)`` per second, Dirlik ranges.

    Parameters
    ----------
    moments : dict
        m0, m1, m2, m4 (keys 0, 1, 2, 4) of the stress spectrum.
    duration : float
        Exposure [s].
    cycles_to_failure : callable
        N(S) of the S-N curve, S in the stress unit of the spectrum (e.g.
        :meth:`SNCurve.cycles <riser_cli.numerics.sn_damage.SNCurve.cycles>` with MPa).

    Returns
    -------
    float
        Damage D [-] over ``duration``.

    Notes
    -----
    Dirlik (1985), *Application of computers in fatigue analysis*, PhD thesis, University of
    Warwick; the density is :func:`dirlik_range_pdf`, integrated numerically on a grid of
    ranges (the two-slope closed form is :func:`dirlik_damage_rate`).

    Examples
    --------
    For a narrow band (flat 0.45-0.55 Hz) Dirlik tends to the narrow-band (Rayleigh) damage;
    for a broad band (flat 0.05-1 Hz) it is lower, the narrow-band result being conservative:

    >>> import numpy as np
    >>> def cycles(s):
    ...     return 1e12 / s**3
    >>> for lo, hi in [(0.45, 0.55), (0.05, 1.0)]:
    ...     f = np.linspace(lo, hi, 2001)
    ...     m = spectral_moments(f, np.full(f.size, 100.0 / (hi - lo)))
    ...     narrow = narrow_band_damage(m[0], m[2], 1000.0, 12.0, 3.0)
    ...     print(round(dirlik_damage(m, 1000.0, cycles) / narrow, 2))
    1.0
    0.83
    """
    m0, m1, m2, m4 = moments[0], moments[1], moments[2], moments[4]
    p = dirlik_parameters(m0, m1, m2, m4)
    grid = _range_grid(m0, p["Q"], p["R"])
    pdf = dirlik_range_pdf(grid, m0, m1, m2, m4)
    return damage_from_range_pdf(pdf, grid, math.sqrt(m4 / m2), duration, cycles_to_failure)


def rayleigh_damage(
    moments: dict[int, float],
    duration: float,
    cycles_to_failure: Callable[[np.ndarray], np.ndarray],
) -> float:
    """Narrow-band damage for any S-N curve by integrating the Rayleigh range density.

    ``D = nu_0 T integral p(S) / N(S) dS`` with the Rayleigh density of ranges
    (:func:`rayleigh_range_pdf`) and ``nu_0 = sqrt(m2 / m0)`` cycles per second (f in Hz).

    Parameters
    ----------
    moments : dict
        m0 and m2 (keys 0 and 2) of the stress spectrum [stress^2], [stress^2 Hz^2].
    duration : float
        Exposure [s].
    cycles_to_failure : callable
        N(S) of the S-N curve, S in the stress unit of the spectrum.

    Returns
    -------
    float
        Damage D [-] over ``duration``.

    Examples
    --------
    With ``N = 10^6 / S^2`` the damage is ``nu_0 T 8 m0 / 10^6`` (mean square Rayleigh range
    ``8 m0``): 0.4 for m0 = 100, m2 = 25 over 1000 s, as :func:`narrow_band_damage`:

    >>> round(rayleigh_damage({0: 100.0, 2: 25.0}, 1000.0, lambda s: 1e6 / s**2), 9)
    0.4
    """
    m0, m2 = moments[0], moments[2]
    grid = _range_grid(m0)
    pdf = rayleigh_range_pdf(grid, m0)
    return damage_from_range_pdf(pdf, grid, math.sqrt(m2 / m0), duration, cycles_to_failure)


# --- vectorised forms for many stations and points (discrete components, two-slope curves) ---


def component_moments(frequency, variance, orders=(0, 1, 2, 4)) -> dict[int, np.ndarray]:
    """Spectral moments of a process made of discrete components: ``m_n = sum_k var_k f_k^n``.

    A frequency-domain response is a sum of harmonics ``Re(Z_k exp(i w_k t))``; component k
    carries the variance ``var_k = |Z_k|^2 / 2`` at the frequency ``f_k = w_k / (2 pi)``, so the
    moments are sums, exact for the discretised sea (no integration of a density over unequal
    bins).

    Parameters
    ----------
    frequency : array_like, shape (k,)
        f_k [Hz].
    variance : array_like, shape (..., k)
        var_k [stress^2] per component (last axis).
    orders : tuple of int
    """
    f = np.asarray(frequency, dtype=float)
    v = np.asarray(variance, dtype=float)
    return {n: np.sum(v * f**n, axis=-1) for n in orders}


def _safe(values: np.ndarray) -> np.ndarray:
    return np.where(values > 0.0, values, 1.0)


def narrow_band_damage_rate(m0, m2, log_a1, slope1, log_a2, slope2, s_knee) -> np.ndarray:
    """Narrow-band (Rayleigh) damage per second for a two-slope S-N curve, element-wise.

    ``nu_0 [(2 sqrt(2 m0))^m1 Gamma(1 + m1/2, x) / a1 + (2 sqrt(2 m0))^m2 gamma(1 + m2/2, x) / a2]``
    with ``x = (S_knee / (2 sqrt(2 m0)))^2`` and ``nu_0 = sqrt(m2 / m0)`` (the closed form of
    :func:`narrow_band_damage_two_slope` for arrays; DNV-RP-C203 2016 app. D). Zero where m0 = 0.

    Parameters
    ----------
    m0, m2 : array_like
        Moments [stress^2], [stress^2 Hz^2].
    log_a1, slope1 : float
        Curve above the knee range (N <= N_knee): ``N = a1 S^-m1``.
    log_a2, slope2 : float
        Curve below it.
    s_knee : float
        Stress range of the knee [stress] (0: one slope).
    """
    m0 = np.asarray(m0, dtype=float)
    m2 = np.asarray(m2, dtype=float)
    live = m0 > 0.0
    nu0 = np.sqrt(np.where(live, m2, 0.0) / _safe(m0))
    scale = 2.0 * np.sqrt(2.0 * np.where(live, m0, 0.0))
    x = (s_knee / np.where(live, scale, 1.0)) ** 2
    g1, g2 = 1.0 + slope1 / 2.0, 1.0 + slope2 / 2.0
    upper = special.gammaincc(g1, x) * special.gamma(g1) * scale**slope1 * 10.0 ** (-log_a1)
    lower = special.gammainc(g2, x) * special.gamma(g2) * scale**slope2 * 10.0 ** (-log_a2)
    return np.where(live, nu0 * (upper + lower), 0.0)


def dirlik_damage_rate(m0, m1, m2, m4, log_a1, slope1, log_a2, slope2, s_knee) -> np.ndarray:
    """Dirlik (1985) damage per second for a two-slope S-N curve in closed form, element-wise.

    With the normalised range ``Z = S / (2 sqrt(m0))`` and Dirlik's density
    ``p(Z) = D1/Q e^{-Z/Q} + D2 Z/R^2 e^{-Z^2/(2R^2)} + D3 Z e^{-Z^2/2}``
    (:func:`dirlik_range_pdf`), the moment of each term over a range of Z is an incomplete
    gamma function:

    - ``int D1/Q e^{-Z/Q} Z^m dZ = D1 Q^m Gamma(1 + m) P(1 + m, Z/Q)``,
    - ``int D2 Z/R^2 e^{-Z^2/(2R^2)} Z^m dZ = D2 (sqrt(2) |R|)^m Gamma(1 + m/2) P(1 + m/2, Z^2/(2R^2))``,
    - the D3 term as the D2 term with R = 1,

    (P the regularised lower incomplete gamma function, 1 - P above the knee). The damage rate
    is ``nu_p (2 sqrt(m0))^m1 / a1 [upper terms, m1] + nu_p (2 sqrt(m0))^m2 / a2 [lower terms,
    m2]`` with the rate of peaks ``nu_p = sqrt(m4 / m2)``. Where the spectrum is a single line
    (irregularity factor within 1e-9 of 1, Dirlik's constants undefined) the narrow-band rate
    is returned, which Dirlik's density tends to. Zero where m0 = 0.

    Parameters
    ----------
    m0, m1, m2, m4 : array_like
        Spectral moments, frequencies in Hz.
    log_a1, slope1, log_a2, slope2, s_knee : float
        As :func:`narrow_band_damage_rate`.
    """
    m0, m1, m2, m4 = (np.asarray(m, dtype=float) for m in (m0, m1, m2, m4))
    live = (m0 > 0.0) & (m2 > 0.0) & (m4 > 0.0)
    s0, s1, s2, s4 = (np.where(live, m, 1.0) for m in (m0, m1, m2, m4))
    xm = s1 / s0 * np.sqrt(s2 / s4)
    gamma = s2 / np.sqrt(s0 * s4)
    single = gamma > 1.0 - 1.0e-9
    g = np.where(single, 0.5, gamma)  # placeholders where Dirlik's constants are undefined
    x = np.where(single, 0.5, xm)
    d1 = 2.0 * (x - g**2) / (1.0 + g**2)
    r = (g - x - d1**2) / (1.0 - g - d1 + d1**2)
    d2 = (1.0 - g - d1 + d1**2) / (1.0 - r)
    d3 = 1.0 - d1 - d2
    q = 1.25 * (g - d3 - d2 * r) / d1
    r = np.abs(r)
    scale = 2.0 * np.sqrt(s0)
    z_knee = s_knee / scale

    def terms(m: float, below: bool) -> np.ndarray:
        p = special.gammainc if below else special.gammaincc
        h = 1.0 + m / 2.0
        exponential = d1 * q**m * special.gamma(1.0 + m) * p(1.0 + m, z_knee / q)
        rayleigh_r = (
            d2 * (math.sqrt(2.0) * r) ** m * special.gamma(h) * p(h, z_knee**2 / (2 * r**2))
        )
        rayleigh = d3 * math.sqrt(2.0) ** m * special.gamma(h) * p(h, z_knee**2 / 2.0)
        return exponential + rayleigh_r + rayleigh

    nu_p = np.sqrt(s4 / s2)
    rate = nu_p * (
        scale**slope1 * 10.0 ** (-log_a1) * terms(slope1, below=False)
        + scale**slope2 * 10.0 ** (-log_a2) * terms(slope2, below=True)
    )
    narrow = narrow_band_damage_rate(s0, s2, log_a1, slope1, log_a2, slope2, s_knee)
    return np.where(live, np.where(single, narrow, rate), 0.0)
