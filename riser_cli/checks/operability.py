"""API RP 16Q limits over an operability grid, the allowable offsets and the iso-angle curves.

At every grid point (current speed i, offset j) the response envelope (static plus dynamic,
:mod:`riser_cli.solvers.operability`) goes through the API RP 16Q check of the case's
``criteria:`` (:func:`riser_cli.checks.api_rp_16q.check`): von Mises stress <= 0.40 sigma_y
(drilling), the mean and maximum upper and lower flex-joint angles (2 and 4 deg drilling),
positive effective tension and the minimum top tension. The first two kinds change with the
offset; their largest utilisation is the *governing* utilisation of the grid point. The
allowable offsets (the watch circle) are the ends of the interval around the best offset (the
grid point of the smallest governing utilisation) where every criterion stays at or below 1:
on each side the nearest of the criteria's own crossings, each interpolated linearly between
grid points (:func:`riser_cli.numerics.crossings.operable_interval`); an angle is linear in the
offset away from its zero, so its crossing is exact, the maximum of the criteria would not be. The tension criteria do
not depend on the offset; they are reported per current speed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from riser_cli.checks.api_rp_2rd import von_mises_envelope
from riser_cli.checks.api_rp_16q import check as api_rp_16q_check
from riser_cli.checks.envelope import response_envelope
from riser_cli.model.criteria import ApiRp16qCriteria
from riser_cli.model.environment import Environment
from riser_cli.model.riser import Riser
from riser_cli.numerics.crossings import level_crossings, operable_interval
from riser_cli.physics.properties import DiscreteRiser

#: Criteria whose utilisation changes with the offset (the watch circle is where they reach 1).
OFFSET_CRITERIA = (
    "von_mises",
    "upper_mean_angle",
    "upper_max_angle",
    "lower_mean_angle",
    "lower_max_angle",
)


@dataclass(frozen=True)
class WatchCircle:
    """Allowable offsets at one current speed (SI).

    Attributes
    ----------
    current_speed : float
        [m/s].
    up_current, down_current : float
        Ends of the operable interval [m] along the current (up-current negative); NaN when no
        offset of the grid is operable, -inf / +inf when the limit lies beyond the grid.
    up_criterion, down_criterion : str
        The criterion that sets each end ("" when none does).
    best_offset : float
        Offset of the smallest governing utilisation [m].
    best_utilisation : float
        That utilisation [-].
    """

    current_speed: float
    up_current: float
    down_current: float
    up_criterion: str
    down_criterion: str
    best_offset: float
    best_utilisation: float


@dataclass(frozen=True)
class IsoAngle:
    """Offsets where a flex-joint angle equals a level, at one current speed.

    Attributes
    ----------
    joint : str
        ``upper`` or ``lower``.
    statistic : str
        ``mean`` (static) or ``max`` (static and dynamic).
    level : float
        [rad].
    current_speed : float
        [m/s].
    offsets : ndarray
        [m], increasing.
    """

    joint: str
    statistic: str
    level: float
    current_speed: float
    offsets: np.ndarray


@dataclass(frozen=True)
class OperabilityCheck:
    """API RP 16Q over the grid: ``[i, j]`` is current ``i``, offset ``j``.

    Attributes
    ----------
    criteria : tuple of str
        The offset-dependent criteria evaluated (of :data:`OFFSET_CRITERIA`).
    utilisation : dict of str -> ndarray (n_V, n_d)
        Per criterion (von Mises: its largest over the stations).
    governing : ndarray (n_V, n_d)
        Largest of the offset-dependent utilisations.
    governing_criterion : ndarray of str (n_V, n_d)
    von_mises_max : ndarray (n_V, n_d)
        Largest von Mises stress along the riser [Pa].
    positive_tension : ndarray of bool (n_V,)
        Effective tension positive everywhere (None-free: True when not asked for).
    minimum_top_tension_utilisation : float
        T_min / tension at the slip ring [-] (offset and current independent).
    watch_circle : tuple of WatchCircle
        One per current speed.
    iso_angles : tuple of IsoAngle
    limits : dict of str -> float
        The limits of the criteria [rad] or [-].
    not_evaluated : tuple of str
        Offset-dependent criteria with no value at any grid point (von Mises without a
        ``yield_strength``): left out of ``criteria`` and of the governing utilisation.
    """

    criteria: tuple[str, ...]
    utilisation: dict
    governing: np.ndarray
    governing_criterion: np.ndarray
    von_mises_max: np.ndarray
    positive_tension: np.ndarray
    minimum_top_tension_utilisation: float
    watch_circle: tuple[WatchCircle, ...]
    iso_angles: tuple[IsoAngle, ...]
    limits: dict
    not_evaluated: tuple[str, ...] = ()


def check_grid(
    offsets: np.ndarray,
    current_speeds: np.ndarray,
    top_angle_mean: np.ndarray,
    top_angle_max: np.ndarray,
    bottom_angle_mean: np.ndarray,
    bottom_angle_max: np.ndarray,
    bending_moment_max: np.ndarray,
    effective_tension_min: np.ndarray,
    effective_tension_max: np.ndarray,
    line: DiscreteRiser,
    riser: Riser,
    environment: Environment,
    criteria: ApiRp16qCriteria,
    iso_levels=(),
    analysis: str = "operability",
) -> OperabilityCheck:
    """API RP 16Q at every grid point, the watch circle and the iso-angle curves.

    Parameters
    ----------
    offsets : ndarray (n_d,)
        Increasing offsets along the current [m].
    current_speeds : ndarray (n_V,)
        [m/s].
    top_angle_mean, top_angle_max, bottom_angle_mean, bottom_angle_max : ndarray (n_V, n_d)
        Flex-joint angles [rad].
    bending_moment_max : ndarray (n_V, n_d, n)
        [N*m].
    effective_tension_min, effective_tension_max : ndarray (n_V, n)
        [N].
    iso_levels : sequence of float
        Angles of the iso-angle curves [rad].
    """
    n_v, n_d = top_angle_mean.shape
    found: dict[str, np.ndarray] = {}
    limits: dict[str, float] = {}
    von_mises = np.empty((n_v, n_d))
    positive = np.ones(n_v, dtype=bool)
    top_tension_u = math.nan
    for i in range(n_v):
        for j in range(n_d):
            env = response_envelope(
                analysis,
                line,
                riser,
                effective_tension_min=effective_tension_min[i],
                effective_tension_max=effective_tension_max[i],
                bending_moment_max=bending_moment_max[i, j],
                top_angle_mean=float(top_angle_mean[i, j]),
                top_angle_max=float(top_angle_max[i, j]),
                bottom_angle_mean=float(bottom_angle_mean[i, j]),
                bottom_angle_max=float(bottom_angle_max[i, j]),
            )
            von_mises[i, j] = float(np.nanmax(von_mises_envelope(env)))
            result = api_rp_16q_check(env, criteria, riser, environment)
            for c in result.criteria:
                if c.name in OFFSET_CRITERIA:
                    u = c.max_utilisation
                    found.setdefault(c.name, np.full((n_v, n_d), np.nan))[i, j] = (
                        np.nan if u is None else u
                    )
                    if c.limit is not None:
                        limits[c.name] = float(c.limit)
                elif c.name == "positive_tension" and c.passed is False:
                    positive[i] = False
                elif c.name == "minimum_top_tension":
                    u = c.max_utilisation  # always a number: the criterion is a scalar ratio
                    top_tension_u = math.nan if u is None else float(u)
    # a criterion with no value anywhere (von Mises without a yield_strength) was not
    # evaluated: it must not join the governing utilisation as if it passed
    not_evaluated = tuple(
        c for c in OFFSET_CRITERIA if c in found and not np.isfinite(found[c]).any()
    )
    names = tuple(c for c in OFFSET_CRITERIA if c in found and c not in not_evaluated)
    if not names:
        names = tuple(c for c in OFFSET_CRITERIA if c in found)
    stack = np.stack([found[c] for c in names])  # (criteria, n_V, n_d)
    governing = np.nanmax(stack, axis=0)
    which = np.nanargmax(np.where(np.isfinite(stack), stack, -np.inf), axis=0)
    governing_criterion = np.array(names, dtype=object)[which]
    circles = []
    for i, speed in enumerate(current_speeds):
        _, _, best = operable_interval(offsets, governing[i])
        low = high = math.nan
        low_by = high_by = ""
        if best >= 0 and governing[i, best] <= 1.0:
            # each criterion's own crossing (interpolating each is exact where it is linear
            # in the offset, as the angles are; the maximum of them has kinks): the nearest
            low, high = -math.inf, math.inf
            for name in names:
                lo, hi, _ = operable_interval(offsets, found[name][i], start=best)
                if lo > low:
                    low, low_by = lo, name
                if hi < high:
                    high, high_by = hi, name
        circles.append(
            WatchCircle(
                current_speed=float(speed),
                up_current=low,
                down_current=high,
                up_criterion=low_by,
                down_criterion=high_by,
                best_offset=float(offsets[best]) if best >= 0 else math.nan,
                best_utilisation=float(governing[i, best]) if best >= 0 else math.nan,
            )
        )
    iso = []
    for joint, arrays in (
        ("upper", (("mean", top_angle_mean), ("max", top_angle_max))),
        ("lower", (("mean", bottom_angle_mean), ("max", bottom_angle_max))),
    ):
        for statistic, values in arrays:
            for level in iso_levels:
                for i, speed in enumerate(current_speeds):
                    iso.append(
                        IsoAngle(
                            joint,
                            statistic,
                            float(level),
                            float(speed),
                            level_crossings(offsets, values[i], float(level)),
                        )
                    )
    return OperabilityCheck(
        criteria=names,
        utilisation=found,
        governing=governing,
        governing_criterion=governing_criterion,
        von_mises_max=von_mises,
        positive_tension=positive,
        minimum_top_tension_utilisation=top_tension_u,
        watch_circle=tuple(circles),
        iso_angles=tuple(iso),
        limits=limits,
        not_evaluated=not_evaluated,
    )
