"""Operability envelope of a riser: its response over vessel offsets and current speeds.

The grid: offsets ``delta`` along the current (positive down-current, negative up-current,
from ``-max_offset`` to ``+max_offset`` times the water depth) and surface current speeds V
(the case's current profile scaled by ``V / V_case``). At each grid point the response is the
static state (:mod:`riser_cli.solvers.static`, ``fe``) plus, with waves or vessel motion, the
frequency-domain dynamics (:mod:`riser_cli.solvers.frequency_domain`, ``fe``), combined as that
analysis combines them (regular: over the cycle; random: ``|mean| + most probable maximum``).

Two facts make the grid cheap (both hold for the models used here, which are tested):

- the static model is linear in the offset: with linear flex joints the state at offset delta
  and current V is ``S(0, V) + delta S_1``, S_1 the state of a unit offset in still water
  (method ``superposition``; with a nonlinear ``moment_angle`` law each grid point is solved,
  method ``direct``);
- the dynamic response does not depend on the offset: the beam matrices use the effective
  tension of the vertical riser and the drag linearisation uses the current, not the static
  shape (docs/frequency-domain.md), so one frequency-domain solve per current speed serves
  every offset.

So a grid of n_V currents and n_d offsets costs n_V frequency-domain and n_V + 1 static solves.
The checks of the API RP 16Q limits on the grid are in :mod:`riser_cli.checks.operability`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from riser_cli.model.analyses import FrequencyDomainSettings, OperabilitySettings, StaticSettings
from riser_cli.model.case import Case
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.physics.current import current_speed
from riser_cli.physics.properties import DiscreteRiser
from riser_cli.solvers.frequency_domain import solve_frequency_domain
from riser_cli.solvers.frequency_domain.mean_state import MeanState
from riser_cli.solvers.frequency_domain.problem import discretised_riser
from riser_cli.solvers.frequency_domain.response import joint_angles, max_over_cycle
from riser_cli.solvers.static import solve_static_on

#: Current speeds of the default grid, as multiples of the case's surface speed.
DEFAULT_CURRENT_FACTORS = (0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5)


class OperabilityError(ValueError):
    """The envelope cannot be computed for this case (with a hint)."""

    def __init__(self, message: str, hint: str = ""):
        super().__init__(message)
        self.hint = hint


@dataclass(frozen=True)
class PointResponse:
    """The response at one grid point (SI; n stations).

    Attributes
    ----------
    top_angle_mean, top_angle_max, bottom_angle_mean, bottom_angle_max : float
        Angles across the end connections (flex joints) [rad]: the static angle and the
        static combined with the dynamic extreme.
    bending_moment_max : ndarray (n,)
        Resultant bending moment, static combined with the dynamic extreme [N*m].
    effective_tension_min, effective_tension_max : ndarray (n,)
        [N].
    """

    top_angle_mean: float
    top_angle_max: float
    bottom_angle_mean: float
    bottom_angle_max: float
    bending_moment_max: np.ndarray
    effective_tension_min: np.ndarray
    effective_tension_max: np.ndarray


@dataclass(frozen=True)
class OperabilityGrid:
    """The response over the grid (SI): ``[i, j]`` is current ``i``, offset ``j``.

    Attributes
    ----------
    offsets : ndarray (n_d,)
        Vessel offsets along the current [m], increasing (negative: up-current).
    current_speeds : ndarray (n_V,)
        Surface current speeds [m/s].
    current_heading : float
        Direction of the current, and of the positive offsets [rad].
    water_depth : float
        [m].
    line : DiscreteRiser
        The riser on the mesh of the solves.
    top_angle_mean, top_angle_max, bottom_angle_mean, bottom_angle_max : ndarray (n_V, n_d)
        Flex-joint angles [rad].
    bending_moment_max : ndarray (n_V, n_d, n)
        [N*m].
    effective_tension_min, effective_tension_max : ndarray (n_V, n)
        [N] (independent of the offset).
    method : str
        ``superposition`` or ``direct``.
    dynamics : bool
        True when the frequency-domain response is included.
    wave_components : int
        Components of the sea (0 without dynamics).
    warnings : tuple of Diagnostic
    """

    offsets: np.ndarray
    current_speeds: np.ndarray
    current_heading: float
    water_depth: float
    line: DiscreteRiser
    top_angle_mean: np.ndarray
    top_angle_max: np.ndarray
    bottom_angle_mean: np.ndarray
    bottom_angle_max: np.ndarray
    bending_moment_max: np.ndarray
    effective_tension_min: np.ndarray
    effective_tension_max: np.ndarray
    method: str
    dynamics: bool
    wave_components: int = 0
    warnings: tuple[Diagnostic, ...] = ()

    @property
    def offset_fraction(self) -> np.ndarray:
        """Offsets as fractions of the water depth [-]."""
        return self.offsets / self.water_depth

    def point(self, i: int, j: int) -> PointResponse:
        """The response at current ``i``, offset ``j``."""
        return PointResponse(
            float(self.top_angle_mean[i, j]),
            float(self.top_angle_max[i, j]),
            float(self.bottom_angle_mean[i, j]),
            float(self.bottom_angle_max[i, j]),
            self.bending_moment_max[i, j],
            self.effective_tension_min[i],
            self.effective_tension_max[i],
        )


def surface_speed(case: Case) -> float:
    """Speed of the case's current at MWL [m/s] (0 without a current)."""
    return float(current_speed(case.environment.current, case.environment.water_depth, [0.0])[0])


def scaled_current(case: Case, speed: float) -> Case:
    """The case with its current profile scaled to the surface speed ``speed`` [m/s]."""
    current = case.environment.current
    reference = surface_speed(case)
    if current is None or reference <= 0.0:
        raise OperabilityError(
            "the operability envelope scales the case's current profile, but the case has no "
            "current at the surface",
            "give environment.current a profile with a surface speed",
        )
    f = speed / reference
    p = current.profile
    profile = replace(
        p,
        surface_speed=p.surface_speed * f,
        seabed_speed=p.seabed_speed * f,
        speeds=tuple(v * f for v in p.speeds),
    )
    env = replace(case.environment, current=replace(current, profile=profile))
    return replace(case, environment=env)


def offset_case(case: Case, offset: float) -> Case:
    """The case with the vessel at ``offset`` [m] along the current (negative: up-current)."""
    heading = case.environment.current.heading if case.environment.current else 0.0
    vessel = replace(
        case.vessel,
        offset=abs(offset),
        offset_heading=heading if offset >= 0.0 else heading + math.pi,
    )
    return replace(case, vessel=vessel)


def _frequency_settings(case: Case, settings: OperabilitySettings) -> FrequencyDomainSettings:
    base = (
        case.analyses.settings("frequency_domain", FrequencyDomainSettings)
        or FrequencyDomainSettings()
    )
    return replace(base, mesh=settings.mesh, methods=("fe",))


def _has_dynamics(case: Case) -> bool:
    return case.environment.waves is not None or case.vessel.motion is not None


def _nonlinear_joints(case: Case) -> bool:
    r = case.riser
    return bool(
        (r.top.connection == "flex_joint" and r.top.moment_angle)
        or (r.bottom.connection == "flex_joint" and r.bottom.moment_angle)
    )


def _static_state(case: Case, line: DiscreteRiser, settings: StaticSettings, system=None):
    result = solve_static_on(case, line, settings, "fe", system=system)
    return result.slope, result.bending_moment, result.warnings


@dataclass(frozen=True)
class _Dynamics:
    """What one current speed contributes, independent of the offset."""

    regular: bool
    slope: np.ndarray | None  # (n, k, 2) complex
    vessel_slope: np.ndarray | None  # (k, 2)
    moment: np.ndarray | None  # (n, k, 2) complex
    moment_extreme: np.ndarray | None  # (n,) random: MPM of the resultant moment
    omega: np.ndarray | None
    duration: float
    tension_min: np.ndarray
    tension_max: np.ndarray


def _combine(dyn: _Dynamics, slope: np.ndarray, moment: np.ndarray, nodes: np.ndarray):
    """Angles and moment envelope of a static state (slope, moment (n, 2)) with the dynamics."""
    top_mean = float(np.hypot(*slope[0]))
    bottom_mean = float(np.hypot(*slope[-1]))
    static_moment = np.hypot(moment[:, 0], moment[:, 1])
    if dyn.slope is None or dyn.vessel_slope is None or dyn.moment is None:  # (all or none)
        return top_mean, top_mean, bottom_mean, bottom_mean, static_moment
    mean = MeanState(
        arc_length=nodes,
        displacement=np.zeros_like(slope),
        slope=slope,
        bending_moment=moment,
        effective_tension=np.zeros(nodes.size),
        source="operability grid point",
    )
    angles = joint_angles(dyn.slope, dyn.vessel_slope, mean, dyn.omega, dyn.regular, dyn.duration)
    if dyn.regular:
        moment_max = max_over_cycle(moment, dyn.moment[:, 0])
    else:
        moment_max = static_moment + dyn.moment_extreme
    return (
        angles["top_mean"],
        angles["top_max"],
        angles["bottom_mean"],
        angles["bottom_max"],
        moment_max,
    )


def solve_operability(case: Case, settings: OperabilitySettings) -> OperabilityGrid:
    """The response over the offset x current grid of ``settings`` (module docstring).

    Raises
    ------
    OperabilityError
        No current to scale, or a grid that cannot be built.
    FrequencyDomainError
        When a frequency-domain solve fails (drag linearisation not converging).
    """
    env = case.environment
    reference = surface_speed(case)
    if env.current is None or reference <= 0.0:
        raise OperabilityError(
            "the operability envelope scales the case's current profile, but the case has no "
            "current at the surface",
            "give environment.current a profile with a surface speed",
        )
    if settings.offset_points < 2:
        raise OperabilityError("offset_points must be at least 2", "use an odd number, e.g. 25")
    speeds = (
        np.array(settings.current_speeds, dtype=float)
        if settings.current_speeds
        else reference * np.array(DEFAULT_CURRENT_FACTORS)
    )
    speeds = np.unique(speeds)
    offsets = np.linspace(-1.0, 1.0, settings.offset_points) * settings.max_offset * env.water_depth
    fd_settings = _frequency_settings(case, settings)
    static_settings = case.analyses.settings("static", StaticSettings) or StaticSettings()
    still = offset_case(scaled_current(case, 0.0), 0.0)
    _, line, system = discretised_riser(still, fd_settings)
    nodes = line.mesh.nodes
    nonlinear = _nonlinear_joints(case)
    if settings.method == "superposition" and nonlinear:
        raise OperabilityError(
            "method superposition needs linear flex joints, but a moment_angle law is given",
            "use method: direct (or auto)",
        )
    method = "direct" if (settings.method == "direct" or nonlinear) else "superposition"
    system_arg = None if nonlinear else system
    dynamics = bool(settings.dynamics and _has_dynamics(case))
    warnings: list[Diagnostic] = []
    n_v, n_d, n = speeds.size, offsets.size, nodes.size
    shape = (n_v, n_d)
    top_mean, top_max = np.empty(shape), np.empty(shape)
    bottom_mean, bottom_max = np.empty(shape), np.empty(shape)
    moment_max = np.empty(shape + (n,))
    t_min, t_max = np.empty((n_v, n)), np.empty((n_v, n))
    unit_slope = unit_moment = None
    if method == "superposition":
        # the state of a unit offset along the current in still water
        unit_case = offset_case(still, 1.0)
        unit_slope, unit_moment, w = _static_state(unit_case, line, static_settings, system_arg)
        warnings += w
    components = 0
    for i, speed in enumerate(speeds):
        current_case = offset_case(scaled_current(case, float(speed)), 0.0)
        if dynamics:
            result = solve_frequency_domain(current_case, fd_settings)
            m = result.methods[0]
            problem = result.problem
            components = int(problem.omega.size)
            warnings += [w for w in result.warnings if w not in warnings]
            # random seas: the most probable maximum of the moment (regular: over the cycle)
            extreme = None if problem.regular else m.envelope.extreme["bending_moment"]
            dyn = _Dynamics(
                problem.regular,
                m.slope,
                problem.top.slope,
                m.moment,
                extreme,
                problem.omega,
                fd_settings.storm_duration,
                m.envelope.total["effective_tension_min"],
                m.envelope.total["effective_tension_max"],
            )
            base_slope = result.mean_state.slope
            base_moment = result.mean_state.bending_moment
        else:
            base_slope, base_moment, w = _static_state(
                current_case, line, static_settings, system_arg
            )
            warnings += [x for x in w if x not in warnings]
            dyn = _Dynamics(
                True,
                None,
                None,
                None,
                None,
                None,
                0.0,
                line.effective_tension,
                line.effective_tension,
            )
        t_min[i], t_max[i] = dyn.tension_min, dyn.tension_max
        for j, delta in enumerate(offsets):
            if method == "superposition":
                slope = base_slope + delta * unit_slope
                moment = base_moment + delta * unit_moment
            else:
                point_case = offset_case(scaled_current(case, float(speed)), float(delta))
                slope, moment, w = _static_state(point_case, line, static_settings)
                warnings += [x for x in w if x not in warnings]
            a, b, c, d, mm = _combine(dyn, slope, moment, nodes)
            top_mean[i, j], top_max[i, j], bottom_mean[i, j], bottom_max[i, j] = a, b, c, d
            moment_max[i, j] = mm
    return OperabilityGrid(
        offsets=offsets,
        current_speeds=speeds,
        current_heading=env.current.heading,
        water_depth=env.water_depth,
        line=line,
        top_angle_mean=top_mean,
        top_angle_max=top_max,
        bottom_angle_mean=bottom_mean,
        bottom_angle_max=bottom_max,
        bending_moment_max=moment_max,
        effective_tension_min=t_min,
        effective_tension_max=t_max,
        method=method,
        dynamics=dynamics,
        wave_components=components,
        warnings=tuple(warnings),
    )
