"""S-N curves of DNV-RP-C203 (April 2016 edition) and Palmgren-Miner damage (kernel).

``log10 N = log10 a1 - m1 log10 S`` for N <= N_knee and ``log10 a2 - m2 log10 S`` beyond, with S
the stress range in MPa (DNV-RP-C203 2016 sec. 2.4). The thickness effect multiplies the stress
range by ``(t / t_ref)^k`` for ``t > t_ref = 25 mm`` (DNV-RP-C203 2016 eq 2.4.3), and a stress
concentration factor multiplies it as well (hot-spot stress). The damage of a histogram of
ranges is the Palmgren-Miner sum ``D = sum n_i / N(S_i)`` (DNV-RP-C203 2016 eq 2.2.1).

Sources of the numbers (pin the edition: the October 2024 edition changed the in-air B-C curves):

- ``seawater_cp``, Table 2-2, seawater with cathodic protection, knee at N = 10^6: [S] the table
  of ``docs/standards.md`` section 3.5, itself from the fatpack DNVGL-RP-C203
  example (Gunnstein/fatpack); the same numbers appear in several public repositories.
- ``air``, Table 2-1, knee at N = 10^7: [S] third-party copies of the same fatpack example
  ("DNVGL-RP-C203 Ed.: Apr 2016, Tab. 2-1 S-N curves in air") found in public
  repositories; standards.md confirms the D (12.164) and F1 (11.699) intercepts.
- ``free_corrosion``, Table 2-4, one slope m = 3 (no fatigue limit): [S] third-party copy
  ("DNVGL-RP-C203 - Edition April 2016, Table 2-4 S-N curves in seawater for free corrosion");
  standards.md confirms D (11.687) and F1 (11.222).

None of these was read in the licensed standard; ``tests/unit/test_sn_curves.py`` checks that
each two-slope curve is continuous at its knee and reaches the tabulated fatigue limit at
10^7 cycles, which catches a mistyped intercept but not a wrong table. Confirm against the
standard before design use.

The design checks use these curves through :mod:`riser_cli.checks.fatigue` (stresses around
the wall, rainflow, scatter diagram); ``riser_cli.checks.sn_curves`` re-exports them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: Reference thickness of DNV-RP-C203 for welded connections other than tubular joints [m].
REFERENCE_THICKNESS = 0.025

ENVIRONMENTS = ("air", "seawater_cp", "free_corrosion")
CURVE_NAMES = ("B1", "B2", "C", "C1", "C2", "D", "E", "F", "F1", "F3", "G", "W1", "W2", "W3")

# name: (m1, log a1, log a2, fatigue limit at 1e7 [MPa], k); m2 = 5 everywhere
_SEAWATER_CP = {
    "B1": (4.0, 14.917, 17.146, 106.97, 0.00),
    "B2": (4.0, 14.685, 16.856, 93.59, 0.00),
    "C": (3.0, 12.192, 16.320, 73.10, 0.05),
    "C1": (3.0, 12.049, 16.081, 65.50, 0.10),
    "C2": (3.0, 11.901, 15.835, 58.48, 0.15),
    "D": (3.0, 11.764, 15.606, 52.63, 0.20),
    "E": (3.0, 11.610, 15.350, 46.78, 0.20),
    "F": (3.0, 11.455, 15.091, 41.52, 0.25),
    "F1": (3.0, 11.299, 14.832, 36.84, 0.25),
    "F3": (3.0, 11.146, 14.576, 32.75, 0.25),
    "G": (3.0, 10.998, 14.330, 29.24, 0.25),
    "W1": (3.0, 10.861, 14.101, 26.32, 0.25),
    "W2": (3.0, 10.707, 13.845, 23.39, 0.25),
    "W3": (3.0, 10.570, 13.617, 21.05, 0.25),
}
_AIR = {
    "B1": (4.0, 15.117, 17.146, 106.97, 0.00),
    "B2": (4.0, 14.885, 16.856, 93.59, 0.00),
    "C": (3.0, 12.592, 16.320, 73.10, 0.05),
    "C1": (3.0, 12.449, 16.081, 65.50, 0.10),
    "C2": (3.0, 12.301, 15.835, 58.48, 0.15),
    "D": (3.0, 12.164, 15.606, 52.63, 0.20),
    "E": (3.0, 12.010, 15.350, 46.78, 0.20),
    "F": (3.0, 11.855, 15.091, 41.52, 0.25),
    "F1": (3.0, 11.699, 14.832, 36.84, 0.25),
    "F3": (3.0, 11.546, 14.576, 32.75, 0.25),
    "G": (3.0, 11.398, 14.330, 29.24, 0.25),
    "W1": (3.0, 11.261, 14.101, 26.32, 0.25),
    "W2": (3.0, 11.107, 13.845, 23.39, 0.25),
    "W3": (3.0, 10.970, 13.617, 21.05, 0.25),
}
# name: (log a, k); m = 3, one slope
_FREE_CORROSION = {
    "B1": (12.436, 0.00),
    "B2": (12.262, 0.00),
    "C": (12.115, 0.15),
    "C1": (11.972, 0.15),
    "C2": (11.824, 0.15),
    "D": (11.687, 0.20),
    "E": (11.533, 0.20),
    "F": (11.378, 0.25),
    "F1": (11.222, 0.25),
    "F3": (11.068, 0.25),
    "G": (10.921, 0.25),
    "W1": (10.784, 0.25),
    "W2": (10.630, 0.25),
    "W3": (10.493, 0.25),
}


@dataclass(frozen=True)
class SNCurve:
    """A two-slope S-N curve ``N = a S^-m`` (S in MPa), DNV-RP-C203 2016 sec. 2.4 form.

    Build the tabulated curves with :func:`sn_curve`; any other curve (a project's own, a
    one-slope curve) can be given directly.

    Attributes
    ----------
    name : str
        Curve class (``D``, ``F1``...) and environment, e.g. ``F1 seawater_cp``.
    m1, log_a1 : float
        Slope and log10 intercept for N <= ``n_knee``.
    m2, log_a2 : float
        Slope and log10 intercept beyond the knee; ``m2 = m1`` and ``log_a2 = log_a1`` for a
        one-slope curve.
    n_knee : float
        Cycles at the change of slope (inf for one slope).
    k : float
        Thickness exponent [-].
    fatigue_limit : float or None
        Stress range at 10^7 cycles as tabulated [MPa].

    Examples
    --------
    A one-slope curve with ``a = 10^12`` and ``m = 3``: 10^6 cycles at 100 MPa, since
    ``10^12 / 100^3 = 10^6``.

    >>> import math
    >>> curve = SNCurve("mine", 3.0, 12.0, 3.0, 12.0, math.inf, 0.0)
    >>> float(curve.cycles(100.0))
    1000000.0
    >>> curve.s_knee
    0.0
    """

    name: str
    m1: float
    log_a1: float
    m2: float
    log_a2: float
    n_knee: float
    k: float
    fatigue_limit: float | None = None

    @property
    def s_knee(self) -> float:
        """Stress range at the knee [MPa] (0 for one slope)."""
        if math.isinf(self.n_knee):
            return 0.0
        return 10.0 ** ((self.log_a1 - math.log10(self.n_knee)) / self.m1)

    def cycles(self, stress_range_mpa) -> np.ndarray:
        """Cycles to failure N at stress ranges S [MPa] (inf for S = 0).

        ``N = a1 S^-m1`` for S at or above :attr:`s_knee`, ``a2 S^-m2`` below it
        (DNV-RP-C203 2016 sec. 2.4).

        Parameters
        ----------
        stress_range_mpa : array_like
            Stress ranges S [MPa], any shape.

        Returns
        -------
        ndarray
            N [-], the shape of ``stress_range_mpa``.
        """
        s = np.asarray(stress_range_mpa, dtype=float)
        with np.errstate(divide="ignore"):
            log_s = np.log10(s)
            upper = self.log_a1 - self.m1 * log_s
            lower = self.log_a2 - self.m2 * log_s
        log_n = np.where(s >= self.s_knee, upper, lower)
        return np.power(10.0, log_n)

    def damage(self, stress_range_mpa, counts) -> float:
        """Palmgren-Miner damage sum ``sum n_i / N_i`` [-] (DNV-RP-C203 2016 eq 2.2.1).

        The same as :func:`miner_damage` with this curve.
        """
        n = self.cycles(stress_range_mpa)
        return float(np.sum(np.asarray(counts, dtype=float) / n))


def miner_damage(stress_range_mpa, counts, curve: SNCurve) -> float:
    """Palmgren-Miner damage of a histogram of stress ranges on an S-N curve [-].

    ``D = sum_i n_i / N(S_i)`` (DNV-RP-C203 2016 eq 2.2.1), N from the curve
    (:meth:`SNCurve.cycles`). Failure is predicted at D = 1; a design check allows 1 / DFF.

    Parameters
    ----------
    stress_range_mpa : array_like
        Stress ranges S_i [MPa], shape (k,) (e.g. the ranges of :func:`rainflow_cycles
        <riser_cli.numerics.rainflow.rainflow>`, times SCF and thickness factor, in MPa).
    counts : array_like
        Cycles n_i at each range [-], shape (k,) (0.5 for a half cycle).
    curve : SNCurve
        The S-N curve (:func:`sn_curve`).

    Returns
    -------
    float
        Damage D [-].

    Examples
    --------
    Two blocks on the DNV-RP-C203 D curve in seawater with cathodic protection, both above its
    knee (83.4 MPa), so on the slope m = 3 with log10 a = 11.764: 100 cycles of 200 MPa and
    1000 of 100 MPa. By hand ``D = (100 * 200^3 + 1000 * 100^3) / 10^11.764 = 1.8e9 /
    10^11.764``:

    >>> curve = sn_curve("D", "seawater_cp")
    >>> round(1.8e9 / 10**11.764, 7)
    0.0030994
    >>> round(miner_damage([200.0, 100.0], [100, 1000], curve), 7)
    0.0030994
    """
    return curve.damage(stress_range_mpa, counts)


def thickness_factor(thickness: float, k: float, reference: float = REFERENCE_THICKNESS) -> float:
    """Thickness correction ``(t / t_ref)^k`` for ``t > t_ref``, else 1 (DNV-RP-C203 eq 2.4.3).

    Parameters
    ----------
    thickness : float
        Wall thickness [m] (for risers, the nominal wall thickness; standards.md 3.5).
    k : float
        Thickness exponent of the curve [-].
    reference : float
        Reference thickness [m], 25 mm.

    Returns
    -------
    float
        The factor on the stress range [-].

    Examples
    --------
    A 40 mm wall on a curve with k = 0.25: ``(40 / 25)^0.25 = 1.6^0.25``; 20 mm is below the
    reference thickness and has no correction.

    >>> round(thickness_factor(0.040, 0.25), 6), round(1.6**0.25, 6)
    (1.124683, 1.124683)
    >>> thickness_factor(0.020, 0.25)
    1.0
    """
    if thickness <= reference:
        return 1.0
    return (thickness / reference) ** k


def sn_curve(name: str, environment: str = "seawater_cp") -> SNCurve:
    """The DNV-RP-C203 (2016) curve ``name`` (B1..W3) in ``environment``.

    Parameters
    ----------
    name : str
        Curve class, one of :data:`CURVE_NAMES`.
    environment : {"air", "seawater_cp", "free_corrosion"}
        In air (Table 2-1, knee at 10^7 cycles), seawater with cathodic protection (Table 2-2,
        knee at 10^6 cycles), or free corrosion (Table 2-4, one slope).

    Returns
    -------
    SNCurve
        The curve, stress ranges in [MPa].

    Raises
    ------
    KeyError
        For an unknown curve or environment (the message lists the choices).

    Examples
    --------
    The D curve in seawater with cathodic protection: log10 a1 = 11.764, m1 = 3 above the knee
    at 10^6 cycles, log10 a2 = 15.606, m2 = 5 below. By hand ``N(150 MPa) = 10^11.764 / 150^3``
    and ``N(40 MPa) = 10^15.606 / 40^5``:

    >>> curve = sn_curve("D", "seawater_cp")
    >>> round(10**11.764 / 150**3), round(float(curve.cycles(150.0)))
    (172078, 172078)
    >>> round(10**15.606 / 40**5), round(float(curve.cycles(40.0)))
    (39418495, 39418495)
    >>> round(curve.s_knee, 2)
    83.43
    """
    if name not in CURVE_NAMES:
        raise KeyError(f"unknown S-N curve {name!r}; available: {', '.join(CURVE_NAMES)}")
    if environment == "free_corrosion":
        log_a, k = _FREE_CORROSION[name]
        return SNCurve(f"{name} {environment}", 3.0, log_a, 3.0, log_a, math.inf, k, None)
    if environment == "air":
        table, knee = _AIR, 1.0e7
    elif environment == "seawater_cp":
        table, knee = _SEAWATER_CP, 1.0e6
    else:
        raise KeyError(f"unknown environment {environment!r}; available: {', '.join(ENVIRONMENTS)}")
    m1, log_a1, log_a2, limit, k = table[name]
    return SNCurve(f"{name} {environment}", m1, log_a1, 5.0, log_a2, knee, k, limit)
