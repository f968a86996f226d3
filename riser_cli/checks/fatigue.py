"""Fatigue damage per station: stresses around the wall, rainflow, S-N, Miner, scatter diagram.

Time domain (DNV-RP-F204 2010 sec. 3 practice; DNV-RP-C203 2016 sec. 2):

1. Axial stress at ``n_points`` equally spaced points around the outer wall,
   ``sigma(theta) = T_wall / A_s + (M_x sin(theta) - M_y cos(theta)) r_o / I``, where theta is
   measured from the local x axis toward y, and M_x, M_y are the bending moments about x and y
   (:func:`circumferential_stress`). A plane analysis passes its one moment as M_y (or M_x).
2. Rainflow ranges at each point (ASTM E1049, :mod:`riser_cli.numerics.rainflow`), times the
   stress concentration factor and the thickness factor ``(t/t_ref)^k``.
3. Palmgren-Miner damage of each point over the simulated duration; the station's damage is
   that of its worst point.

Over a wave scatter diagram (sea states i with probability p_i, each simulated for T_i), the
damage per year is ``sum_i p_i D_i / T_i * seconds_per_year``, the fatigue life is its
inverse, and the design check is ``DFF * design_life * damage_per_year <= 1``
(DNV-OS-F201 2010 sec. 5 D; allowable damage 1/DFF, standards.md 3.5).

Frequency domain (:func:`fatigue_from_spectra`): the response of a sea state is a sum of
harmonic components, so the axial stress at each point around the wall is too,
``sigma_k(theta) = dT_k / A_s + (M^x_k cos(theta) + M^y_k sin(theta)) r_o / I`` with the complex
amplitudes of the wall tension and of the bending moments of the x and y planes
(:func:`circumferential_stress_amplitudes`). Its spectral moments are the sums
``m_n = sum_k |sigma_k|^2 / 2 f_k^n`` (:func:`riser_cli.numerics.spectral_fatigue.component_moments`);
the damage rate of each point follows by the narrow-band closed form and by Dirlik (1985), both
in closed form for the two-slope curves (:func:`spectral_damage_rates`). The station's damage is
that of its worst point *after* the scatter diagram is summed (the same point for every sea
state), in the time domain too. :func:`spectral_damage` gives the damage of one tabulated
stress spectrum.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from riser_cli.numerics.rainflow import rainflow
from riser_cli.numerics.sn_damage import SNCurve, sn_curve, thickness_factor
from riser_cli.numerics.spectral_fatigue import (
    component_moments,
    dirlik_damage,
    dirlik_damage_rate,
    narrow_band_damage_rate,
    narrow_band_damage_two_slope,
    spectral_moments,
)

#: Spectral fatigue methods of :func:`fatigue_from_spectra`, in report order.
SPECTRAL_METHODS = ("narrow_band", "dirlik")

#: Seconds in a year of 365.25 days.
SECONDS_PER_YEAR = 365.25 * 86400.0

MPA = 1.0e6


#: Time samples x stations of stress history :func:`fatigue_from_histories` turns into stress
#: around the wall at once (times the points around the wall: about 60 MB of floats).
HISTORY_BLOCK_VALUES = 1_000_000


def circumferential_angles(n_points: int = 8) -> np.ndarray:
    """Angles of the points around the wall [rad], 0 first, equally spaced."""
    if n_points < 1:
        raise ValueError("n_points must be at least 1")
    return 2.0 * math.pi * np.arange(n_points) / n_points


def circumferential_stress(
    wall_tension,
    moment_x,
    moment_y,
    steel_area,
    second_moment,
    outer_diameter,
    n_points: int = 8,
) -> np.ndarray:
    """Axial stress at ``n_points`` around the outer wall [Pa].

    Parameters
    ----------
    wall_tension : array_like
        True wall tension [N], shape (n_t, n_s) (time by station) or (n_s,).
    moment_x, moment_y : array_like
        Bending moments about the local x and y axes [N*m], same shape (0 where absent).
    steel_area, second_moment, outer_diameter : array_like
        A_s [m^2], I [m^4], D_o [m] per station, shape (n_s,).
    n_points : int
        Points around the circumference (at least 8 for design).

    Returns
    -------
    ndarray
        Shape ``wall_tension.shape + (n_points,)``.
    """
    theta = circumferential_angles(n_points)
    t = np.asarray(wall_tension, dtype=float)[..., None]
    mx = np.asarray(moment_x, dtype=float)[..., None]
    my = np.asarray(moment_y, dtype=float)[..., None]
    a = np.asarray(steel_area, dtype=float)[..., None]
    i = np.asarray(second_moment, dtype=float)[..., None]
    r = 0.5 * np.asarray(outer_diameter, dtype=float)[..., None]
    return t / a + (mx * np.sin(theta) - my * np.cos(theta)) * r / i


def curve_groups(settings, sn_curves, n_s: int) -> list[tuple[SNCurve, np.ndarray]]:
    """The S-N curves of ``n_s`` stations, each with the indices of its stations.

    Parameters
    ----------
    settings : FatigueSettings
        Its ``sn_curve`` stands for every station without one, its ``environment`` for all.
    sn_curves : sequence of (str or None) or None
        DNV-RP-C203 curve class per station (a section's ``sn_curve``); None = the settings'.
    n_s : int
    """
    names = [settings.sn_curve] * n_s if sn_curves is None else list(sn_curves)
    if len(names) != n_s:
        raise ValueError(f"{len(names)} S-N curves for {n_s} stations")
    names = [settings.sn_curve if name is None else name for name in names]
    groups = []
    for name in dict.fromkeys(names):
        stations = np.array([j for j, other in enumerate(names) if other == name], dtype=int)
        groups.append((sn_curve(name, settings.environment), stations))
    return groups


def history_damage(
    stress: np.ndarray,
    curve: SNCurve,
    scf: float = 1.0,
    thickness: float | None = None,
) -> float:
    """Miner damage of one stress history [Pa] with rainflow counting.

    Parameters
    ----------
    stress : ndarray
        Stress history [Pa], shape (n_t,).
    curve : SNCurve
    scf : float
        Stress concentration factor [-].
    thickness : float or None
        Wall thickness for the thickness effect [m]; None = no correction.
    """
    ranges, _, counts = rainflow(stress)
    factor = scf * (thickness_factor(thickness, curve.k) if thickness is not None else 1.0)
    return curve.damage(ranges * factor / MPA, counts)


@dataclass(frozen=True)
class StationDamage:
    """Damage of one sea state (or one simulation) per station.

    Attributes
    ----------
    damage : ndarray
        Damage of the worst point around the wall over ``duration``, shape (n_s,).
    damage_points : ndarray
        Damage at every point, shape (n_s, n_points).
    worst_angle : ndarray
        Angle of the worst point [rad], shape (n_s,).
    duration : float
        Exposure the damage belongs to [s].
    """

    damage: np.ndarray
    damage_points: np.ndarray
    worst_angle: np.ndarray
    duration: float

    @property
    def rate(self) -> np.ndarray:
        """Damage per second [1/s]."""
        return self.damage / self.duration


def station_damage(
    stress: np.ndarray,
    duration: float,
    curve: SNCurve,
    scf: float = 1.0,
    thickness=None,
) -> StationDamage:
    """Damage at every station and point from stress histories.

    Parameters
    ----------
    stress : ndarray
        Stress [Pa], shape (n_t, n_s, n_points) (from :func:`circumferential_stress`).
    duration : float
        Time the histories cover [s] (the statistics window, build-up excluded).
    curve : SNCurve
    scf : float
        Stress concentration factor [-].
    thickness : array_like or None
        Wall thickness per station [m], shape (n_s,); None = no thickness effect.
    """
    stress = np.asarray(stress, dtype=float)
    if stress.ndim != 3:
        raise ValueError("stress must have shape (n_t, n_s, n_points)")
    _, n_s, n_p = stress.shape
    thick = None if thickness is None else np.broadcast_to(np.asarray(thickness, float), (n_s,))
    points = np.empty((n_s, n_p))
    for j in range(n_s):
        t_j = None if thick is None else float(thick[j])
        for k in range(n_p):
            points[j, k] = history_damage(stress[:, j, k], curve, scf, t_j)
    worst = np.argmax(points, axis=1)
    angles = circumferential_angles(n_p)
    return StationDamage(
        damage=points[np.arange(n_s), worst],
        damage_points=points,
        worst_angle=angles[worst],
        duration=float(duration),
    )


@dataclass(frozen=True)
class SeaStateDamage:
    """Damage rate of one sea state of the scatter diagram, per station.

    Attributes
    ----------
    hs, tp, probability : float
        Significant wave height [m], peak period [s], probability of occurrence [-].
    rate : ndarray
        Damage per second [1/s] at each station, shape (n_s,), or at every point around the
        wall, shape (n_s, n_points) (the long-term damage then takes the worst point of the
        sum over the sea states).
    """

    hs: float
    tp: float
    probability: float
    rate: np.ndarray


@dataclass(frozen=True)
class FatigueLife:
    """Long-term fatigue per station.

    Attributes
    ----------
    damage_per_year : ndarray
        [1/year], shape (n_s,).
    life : ndarray
        1 / damage_per_year [year] (inf where there is no damage).
    utilisation : ndarray
        ``DFF * design_life * damage_per_year`` [-]; at most 1 to pass.
    design_fatigue_factor : float
    design_life : float
        [year].
    worst_angle : ndarray or None
        Angle of the worst point around the wall [rad], shape (n_s,) (None when the sea-state
        rates were per station only).
    sea_state_damage_per_year : ndarray or None
        Part of ``damage_per_year`` from each sea state, ``p_i D_i`` at the worst point
        [1/year], shape (n_sea_states, n_s).
    """

    damage_per_year: np.ndarray
    life: np.ndarray
    utilisation: np.ndarray
    design_fatigue_factor: float
    design_life: float
    worst_angle: np.ndarray | None = None
    sea_state_damage_per_year: np.ndarray | None = None

    @property
    def governing_index(self) -> int:
        """Station of the shortest life."""
        return int(np.argmax(self.damage_per_year))

    @property
    def min_life(self) -> float:
        """Shortest fatigue life [year]."""
        return float(self.life[self.governing_index])


def long_term_damage(
    sea_states: list[SeaStateDamage] | tuple[SeaStateDamage, ...],
    design_fatigue_factor: float,
    design_life_years: float,
) -> FatigueLife:
    """Damage per year over a scatter diagram: ``sum_i p_i rate_i * seconds per year``.

    Probabilities are used as given (their sum is the fraction of the year the diagram
    covers; the case loader checks it is 1 within 0.1 %). With rates per point around the
    wall (n_s, n_points) the sum is taken point by point and the station's damage is that of
    its worst point (DNV-RP-F204: the hot spot accumulates the damage of every sea state).
    """
    rates = np.array([s.rate for s in sea_states], dtype=float)
    probability = np.array([s.probability for s in sea_states], dtype=float)
    weighted = probability.reshape((-1,) + (1,) * (rates.ndim - 1)) * rates * SECONDS_PER_YEAR
    per_point = weighted.sum(axis=0)
    worst_angle = None
    if per_point.ndim == 2:
        worst = np.argmax(per_point, axis=1)
        stations = np.arange(per_point.shape[0])
        per_year = per_point[stations, worst]
        cells = weighted[:, stations, worst]
        worst_angle = circumferential_angles(per_point.shape[1])[worst]
    else:
        per_year = per_point
        cells = weighted
    with np.errstate(divide="ignore"):
        life = np.where(per_year > 0.0, 1.0 / np.where(per_year > 0.0, per_year, 1.0), np.inf)
    return FatigueLife(
        damage_per_year=per_year,
        life=life,
        utilisation=design_fatigue_factor * design_life_years * per_year,
        design_fatigue_factor=float(design_fatigue_factor),
        design_life=float(design_life_years),
        worst_angle=worst_angle,
        sea_state_damage_per_year=cells,
    )


def spectral_damage(
    frequency,
    stress_spectrum,
    duration: float,
    curve: SNCurve,
    method: str = "dirlik",
    scf: float = 1.0,
    thickness: float | None = None,
) -> float:
    """Damage of one sea state from the one-sided stress spectrum [Pa^2/Hz] over ``duration``.

    ``method`` is ``narrow_band`` (Rayleigh closed form with the two-slope curve) or
    ``dirlik``. SCF and thickness factor scale the stress, i.e. the spectrum by their square.
    """
    factor = scf * (thickness_factor(thickness, curve.k) if thickness is not None else 1.0)
    spectrum_mpa = np.asarray(stress_spectrum, dtype=float) * (factor / MPA) ** 2
    moments = spectral_moments(frequency, spectrum_mpa)
    if moments[0] <= 0.0:
        return 0.0
    if method == "narrow_band":
        return narrow_band_damage_two_slope(
            moments[0],
            moments[2],
            duration,
            curve.log_a1,
            curve.m1,
            curve.log_a2,
            curve.m2,
            curve.s_knee,
        )
    if method == "dirlik":
        return dirlik_damage(moments, duration, curve.cycles)
    raise ValueError(f"unknown spectral fatigue method {method!r} (narrow_band, dirlik)")


@dataclass(frozen=True)
class SeaStateHistories:
    """Stress resultants of one simulated sea state (time by station), for fatigue.

    Attributes
    ----------
    hs, tp, probability : float
        The scatter-diagram cell [m], [s], [-].
    wall_tension, moment_x, moment_y : ndarray
        [N], [N*m], [N*m], shape (n_t, n_s), the statistics window only.
    duration : float
        Time the window covers [s].
    """

    hs: float
    tp: float
    probability: float
    wall_tension: np.ndarray
    moment_x: np.ndarray
    moment_y: np.ndarray
    duration: float


def fatigue_from_histories(
    settings,
    sea_states,
    steel_area,
    second_moment,
    outer_diameter,
    wall_thickness,
    sn_curves=None,
) -> FatigueLife:
    """Fatigue life per station from time-domain sea states (the time-domain hook).

    Parameters
    ----------
    settings : FatigueSettings
        The case's ``fatigue:`` block (curve, environment, SCF, thickness, DFF, life, points).
    sea_states : sequence of SeaStateHistories
        One per scatter-diagram cell (probabilities as in the diagram).
    steel_area, second_moment, outer_diameter, wall_thickness : array_like
        Per station [m^2], [m^4], [m], [m]; ``settings.thickness`` overrides the wall.
    sn_curves : sequence of (str or None), optional
        S-N curve class per station (its section's); None = ``settings.sn_curve`` everywhere.
    """

    n_s = np.asarray(sea_states[0].wall_tension).shape[-1] if sea_states else 0
    groups = curve_groups(settings, sn_curves, n_s)
    area, inertia, diameter, thickness = (
        np.broadcast_to(np.asarray(v, dtype=float), (n_s,))
        for v in (
            steel_area,
            second_moment,
            outer_diameter,
            wall_thickness if settings.thickness is None else settings.thickness,
        )
    )
    cells = []
    for state in sea_states:
        rate = np.empty((n_s, settings.circumferential_points))
        # a block of stations at a time: the stress around the wall of a 3-hour record at
        # every node would otherwise be (n_t, n_s, n_points) floats at once
        block = max(1, HISTORY_BLOCK_VALUES // max(1, np.shape(state.wall_tension)[0]))
        for j0 in range(0, n_s, block):
            j = slice(j0, min(n_s, j0 + block))
            stress = circumferential_stress(
                np.asarray(state.wall_tension)[:, j],
                np.asarray(state.moment_x)[:, j],
                np.asarray(state.moment_y)[:, j],
                area[j],
                inertia[j],
                diameter[j],
                settings.circumferential_points,
            )
            for curve, stations in groups:
                inside = stations[(stations >= j.start) & (stations < j.stop)]
                if inside.size == 0:
                    continue
                local = inside - j.start
                damage = station_damage(
                    stress[:, local], state.duration, curve, settings.scf, thickness[inside]
                )
                rate[inside] = damage.damage_points / damage.duration
        cells.append(SeaStateDamage(state.hs, state.tp, state.probability, rate))
    return long_term_damage(cells, settings.design_fatigue_factor, settings.design_life)


# --- frequency domain -------------------------------------------------------------------


def circumferential_stress_amplitudes(
    wall_tension,
    moment,
    steel_area,
    second_moment,
    outer_diameter,
    n_points: int = 8,
) -> np.ndarray:
    """Complex amplitudes of the axial stress at ``n_points`` around the outer wall [Pa].

    ``sigma(theta) = dT / A_s + (M^x cos(theta) + M^y sin(theta)) r_o / I``, where ``M^x`` and
    ``M^y`` are the bending moments of the x and y planes (``EI`` times the curvature of the x
    and y displacements; in the terms of :func:`circumferential_stress`, ``M_x = M^y`` and
    ``M_y = -M^x``, the same stresses up to the sign of the bending term, i.e. the point
    opposite).

    Parameters
    ----------
    wall_tension : array_like, complex
        Dynamic wall tension [N], shape (n_s, k).
    moment : array_like, complex
        Bending moments of the two planes [N*m], shape (n_s, k, 2).
    steel_area, second_moment, outer_diameter : array_like
        Per station, shape (n_s,).
    n_points : int

    Returns
    -------
    ndarray, complex
        Shape (n_s, k, n_points).
    """
    theta = circumferential_angles(n_points)
    t = np.asarray(wall_tension)
    m = np.asarray(moment)
    a = np.asarray(steel_area, dtype=float)[:, None, None]
    c = (0.5 * np.asarray(outer_diameter, dtype=float) / np.asarray(second_moment, float))[
        :, None, None
    ]
    bending = m[..., 0:1] * np.cos(theta) + m[..., 1:2] * np.sin(theta)
    return t[..., None] / a + bending * c


@dataclass(frozen=True)
class SeaStateSpectra:
    """The frequency-domain response of one scatter-diagram sea state, for fatigue.

    Attributes
    ----------
    hs, tp, probability : float
        The scatter-diagram cell [m], [s], [-].
    frequency : ndarray, shape (k,)
        Frequencies of the components [Hz].
    wall_tension : ndarray, complex, shape (n_s, k)
        Dynamic wall tension amplitudes [N] (equal to the dynamic effective tension: the
        pressures do not change).
    moment : ndarray, complex, shape (n_s, k, 2)
        Bending moment amplitudes of the x and y planes [N*m].
    """

    hs: float
    tp: float
    probability: float
    frequency: np.ndarray
    wall_tension: np.ndarray
    moment: np.ndarray


@dataclass(frozen=True)
class SpectralRates:
    """Damage rates of one sea state at every station and point around the wall.

    Attributes
    ----------
    rates : dict of str -> ndarray (n_s, n_points)
        Damage per second [1/s] by method (``narrow_band``, ``dirlik``).
    stress_std : ndarray (n_s, n_points)
        Standard deviation of the stress, SCF and thickness factor not applied [Pa].
    zero_crossing_period : ndarray (n_s, n_points)
        ``Tz = sqrt(m0 / m2)`` with f in Hz [s] (inf where the stress does not vary).
    irregularity : ndarray (n_s, n_points)
        ``m2 / sqrt(m0 m4)`` [-] (1 for a narrow band).
    """

    rates: dict
    stress_std: np.ndarray
    zero_crossing_period: np.ndarray
    irregularity: np.ndarray


def spectral_damage_rates(
    state: SeaStateSpectra,
    curve: SNCurve,
    steel_area,
    second_moment,
    outer_diameter,
    thickness=None,
    scf: float = 1.0,
    n_points: int = 8,
) -> SpectralRates:
    """Narrow-band and Dirlik damage rates of one sea state, per station and point.

    The stress spectrum at each point is that of the discrete components (exact moments
    ``m_n = sum_k |sigma_k|^2 / 2 f_k^n``); the SCF and the thickness factor
    ``(t / 25 mm)^k`` scale the stress, the moments by their square (m0, m1, m2, m4 alike).

    Parameters
    ----------
    state : SeaStateSpectra
    curve : SNCurve
    steel_area, second_moment, outer_diameter : array_like
        Per station [m^2], [m^4], [m].
    thickness : array_like or None
        Wall thickness per station for the thickness effect [m]; None = no correction.
    scf : float
    n_points : int
    """
    n_s = np.asarray(steel_area).size
    factor = np.full(n_s, float(scf))
    if thickness is not None:
        t = np.broadcast_to(np.asarray(thickness, dtype=float), (n_s,))
        factor *= np.array([thickness_factor(float(v), curve.k) for v in t])
    amplitudes = circumferential_stress_amplitudes(
        state.wall_tension, state.moment, steel_area, second_moment, outer_diameter, n_points
    )
    variance = 0.5 * np.abs(amplitudes) ** 2  # (n_s, k, n_p) [Pa^2]
    moments = component_moments(state.frequency, np.moveaxis(variance, 1, -1))  # (n_s, n_p)
    scale = (factor / MPA)[:, None] ** 2
    m = {n: v * scale for n, v in moments.items()}
    args = (curve.log_a1, curve.m1, curve.log_a2, curve.m2, curve.s_knee)
    rates = {
        "narrow_band": narrow_band_damage_rate(m[0], m[2], *args),
        "dirlik": dirlik_damage_rate(m[0], m[1], m[2], m[4], *args),
    }
    m0, m2, m4 = moments[0], moments[2], moments[4]
    with np.errstate(divide="ignore", invalid="ignore"):
        tz = np.where(m2 > 0.0, np.sqrt(m0 / np.where(m2 > 0.0, m2, 1.0)), np.inf)
        irregularity = np.where(
            m0 * m4 > 0.0, m2 / np.sqrt(np.where(m0 * m4 > 0, m0 * m4, 1.0)), 1.0
        )
    return SpectralRates(rates, np.sqrt(m0), tz, irregularity)


def fatigue_from_spectra(
    settings,
    sea_states,
    steel_area,
    second_moment,
    outer_diameter,
    wall_thickness,
    sn_curves=None,
) -> tuple[dict[str, FatigueLife], list[SpectralRates]]:
    """Fatigue life per station by each spectral method, over the scatter diagram.

    Parameters
    ----------
    settings : FatigueSettings
        The case's ``fatigue:`` block (curve, environment, SCF, thickness, DFF, life, points).
    sea_states : sequence of SeaStateSpectra
        One per scatter-diagram cell.
    steel_area, second_moment, outer_diameter, wall_thickness : array_like
        Per station [m^2], [m^4], [m], [m]; ``settings.thickness`` overrides the wall.
    sn_curves : sequence of (str or None), optional
        S-N curve class per station (its section's); None = ``settings.sn_curve`` everywhere.

    Returns
    -------
    lives : dict of str -> FatigueLife
        ``narrow_band`` and ``dirlik``.
    rates : list of SpectralRates
        Per sea state (stress statistics for the report).
    """

    thickness = wall_thickness if settings.thickness is None else settings.thickness
    n_s = np.asarray(steel_area).size
    groups = curve_groups(settings, sn_curves, n_s)

    def rates_of(state):
        # every curve's rates at every station, each station keeping its own curve's
        out = None
        for curve, stations in groups:
            r = spectral_damage_rates(
                state,
                curve,
                steel_area,
                second_moment,
                outer_diameter,
                thickness,
                settings.scf,
                settings.circumferential_points,
            )
            if out is None:
                out = r
            else:
                for method in SPECTRAL_METHODS:
                    out.rates[method][stations] = r.rates[method][stations]
        if out is None:
            raise ValueError("no stations")
        return out

    per_state = [rates_of(state) for state in sea_states]
    lives = {}
    for method in SPECTRAL_METHODS:
        cells = [
            SeaStateDamage(state.hs, state.tp, state.probability, rates.rates[method])
            for state, rates in zip(sea_states, per_state, strict=True)
        ]
        lives[method] = long_term_damage(
            cells, settings.design_fatigue_factor, settings.design_life
        )
    return lives, per_state
