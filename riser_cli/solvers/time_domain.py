"""Time-domain dynamics of the riser in two horizontal directions (Moghiseh, Rahi & Riahi).

The in-line and cross-flow transverse motion (Moghiseh et al. eqs 1-2) with the effective
tension varying in time, discretised along the riser by the shared beam elements (default) or
the paper's finite differences (:mod:`riser_cli.physics.dynamic_model`), stepped in time by the
implicit generalized-alpha scheme (default), classical RK4 or adaptive RK45
(:mod:`riser_cli.numerics.time_integration`)::

    M a + (C_s + C_d) v + (K + alpha(t) G) u = F(t, u, v)

- K: bending, geometric stiffness of the static tension and flex-joint springs; ``alpha(t) G``
  the geometric stiffness of the tension change (parametric excitation, kept in the model);
- C_s: Rayleigh structural damping (optional); C_d (implicit scheme only): the drag's secant
  ``1/2 rho Cd D |U|`` at rest, put in the effective matrix (and added back to F, so the
  equations are unchanged), which keeps the drag evaluated at the predicted state accurate;
- F: Morison drag on the relative velocity of both directions together (current and waves),
  Morison inertia of the fluid acceleration, lift across the current, the inertia, damping and
  stiffness forces of the prescribed top motion (and rotation, for a fixed top turned by the
  vessel), and a flex joint's spring against the vessel's rotation.

Waves and vessel motion come from the shared environment layer: the components of
:func:`riser_cli.physics.sea_state.wave_components` (the same seed gives the frequency
domain's sea), the Airy kinematics of :mod:`riser_cli.numerics.waves` at the upper nodes
(:class:`riser_cli.physics.dynamic_model.WaveKinematics`), the vessel's motion at the hang-off
point from :func:`riser_cli.physics.vessel_motion.top_motion` (harmonic, or RAOs in the same
sea: :class:`riser_cli.physics.dynamic_model.WaveTopMotion`), its heave driving the tension.

Initial state: the static analysis's equilibrium under current and offset on the same mesh
(:func:`riser_cli.solvers.static.solve_static_on`, default), or rest (Moghiseh et al. eqs
6-7). The loading starts smoothly over a ramp (quintic smoothstep: its first and second
derivatives vanish at both ends, so the prescribed top acceleration has no jump); statistics
and envelopes start after it, as OrcaFlex excludes its build-up stage, because a sudden start
excites the highest modes, whose curvature stays in the bending-moment maxima long after the
motion looks steady. Even a smooth ramp leaves a free vibration of the lowest modes, damped by
the drag alone: by default the statistics start only once it has decayed to 1 %
(:func:`riser_cli.solvers.time_domain_window.decay_estimate`, from the modal damping of the
frequency domain's drag linearisation), and the first and last thirds of every window are
compared afterwards (:func:`riser_cli.solvers.time_domain_window.transient_check`, a warning
when they differ).

:class:`TimeDomainInputs` replaces the case's waves and top motion (fluid kinematics at some
nodes, :class:`riser_cli.physics.dynamic_model.FluidKinematics`, and a top motion,
:class:`riser_cli.physics.dynamic_model.TopMotion`).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np
import scipy.sparse as sp

from riser_cli.model.analyses import MeshSettings, TimeDomainSettings
from riser_cli.model.case import Case
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.vessel import RaoMotion
from riser_cli.numerics.running_statistics import RunningStatistics
from riser_cli.numerics.time_integration import (
    IntegrationStats,
    PairOperator,
    SecondOrderSystem,
    generalized_alpha,
    runge_kutta4,
    runge_kutta45,
)
from riser_cli.physics.beam_model import support_warnings
from riser_cli.physics.dynamic_model import (
    FluidKinematics,
    LiftModel,
    MorisonLoads,
    SpatialModel,
    StillTop,
    TensionVariation,
    TopMotion,
    WaveKinematics,
    WaveTopMotion,
    build_spatial_model,
    harmonic_top_motion,
    rayleigh_coefficients,
    rk4_stable_time_step,
    tension_variation,
    turns_top,
)
from riser_cli.physics.mesh import build_mesh
from riser_cli.physics.mesh_rules import (
    halved_mesh_settings,
    mesh_warnings,
    resolve_mesh_settings,
)
from riser_cli.physics.properties import DiscreteRiser, discretise
from riser_cli.physics.sea_state import WaveComponents, record_repeat_warning, wave_components
from riser_cli.physics.stress import lame_stresses, von_mises_bending
from riser_cli.physics.vessel_motion import top_motion as vessel_top_motion
from riser_cli.solvers.static import solve_static_on
from riser_cli.solvers.time_domain_window import (
    DecayEstimate,
    TransientCheck,
    decay_estimate,
    transient_check,
)

#: Elements when the case gives no mesh.
DEFAULT_ELEMENTS = 100
#: Largest default implicit step [s] and the steps per shortest load period.
DEFAULT_MAX_STEP, STEPS_PER_PERIOD = 0.1, 50
#: Default simulated time after the ramp in a random sea [s]: a 3-hour storm.
RANDOM_SEA_DURATION = 10800.0
#: The default rk4 step as a fraction of the stable one.
RK4_SAFETY = 0.9
#: Histories are sampled at most this far apart by default [s].
DEFAULT_HISTORY_INTERVAL = 0.1
#: Largest number of values the time histories may hold (8 bytes each: 2 GB).
MAX_HISTORY_VALUES = 250_000_000
#: Steps the recorder keeps and evaluates together.
RECORD_BLOCK = 64
#: Quantities with envelopes, in table order.
ENVELOPE_QUANTITIES = (
    "displacement_x",
    "displacement_y",
    "angle",
    "bending_moment",
    "bending_stress",
    "effective_tension",
    "von_mises_stress",
)
#: Quantities recorded in the time histories and snapshots.
HISTORY_QUANTITIES = (
    "displacement_x",
    "displacement_y",
    "angle",
    "bending_moment",
    "bending_stress",
    "effective_tension",
)
#: Signed resultants recorded with the histories and snapshots (for fatigue and comparisons):
#: bending moment EI v'' in x and y [N*m] and the wall tension [N].
SIGNED_QUANTITIES = ("bending_moment_x", "bending_moment_y", "wall_tension")
SPECTRUM_QUANTITIES = ("displacement_x", "displacement_y", "bending_stress")
#: Quantities whose statistics are accumulated while stepping (the others derive from them).
_TRACKED = ("displacement_x", "displacement_y", "angle", "bending_moment", "von_mises_stress")
#: Rows of the recorder's block: the tracked quantities, then slopes and moments per direction.
_DX, _DY, _SX, _SY, _MX, _MY, _ANGLE, _MOMENT, _VM = range(9)

#: Progress callback: ``progress(t, t_end)`` [s].
Progress = Callable[[float, float], None]


class UnstableTimeStepError(ValueError):
    """The rk4 time step asked for is above the stable step of the mesh."""

    def __init__(self, time_step: float, stable_step: float, omega_max: float):
        self.time_step, self.stable_step, self.omega_max = time_step, stable_step, omega_max
        super().__init__(
            f"time_step {time_step:.6g} s is above the largest stable step of the rk4 scheme on "
            f"this mesh, {stable_step:.4g} s (highest natural frequency {omega_max:.4g} rad/s)"
        )


class HistoryTooLargeError(ValueError):
    """The time histories asked for would not fit in memory."""

    def __init__(self, values: int, stations: int, samples: int):
        self.values, self.stations, self.samples = values, stations, samples
        super().__init__(
            f"the time histories would hold {values:.3g} numbers ({stations} stations x {samples} "
            f"samples x 9 quantities, {8 * values / 1e9:.1f} GB), above the limit of "
            f"{MAX_HISTORY_VALUES:.0e}"
        )


@dataclass(frozen=True)
class TimeDomainInputs:
    """Loads from outside the case for the time domain (waves, vessel motion in waves).

    Attributes
    ----------
    kinematics : callable or None
        ``kinematics(line) -> FluidKinematics``: given the discretised riser (node arc lengths
        and elevations), the wave velocity and acceleration at the nodes it covers.
    top_motion : TopMotion or None
        Motion of the top connection about its mean offset; None = the case's harmonic motion.
    periods : tuple of float
        Load periods of these inputs [s] (default ramp, duration and step).
    """

    kinematics: Callable[[DiscreteRiser], FluidKinematics] | None = None
    top_motion: TopMotion | None = None
    periods: tuple[float, ...] = ()


@dataclass(frozen=True)
class Envelope:
    """Statistics of one quantity at every node over the statistics window (SI)."""

    minimum: np.ndarray
    maximum: np.ndarray
    mean: np.ndarray
    std: np.ndarray


@dataclass(frozen=True)
class TimeDomainResult:
    """Envelopes, histories, snapshots and spectra of a time-domain run.

    Attributes
    ----------
    line : DiscreteRiser
    spatial : str
        ``finite_element`` or ``finite_difference``.
    scheme : str
    time_step : float
        Integration step (rk4, implicit) or output interval (rk45) [s].
    duration, ramp_duration : float
        [s].
    statistics_start, statistics_end : float
        The window of the envelopes and statistics [s].
    envelopes : dict of str -> Envelope
        Keyed by quantity (:data:`ENVELOPE_QUANTITIES`); angle, moment and stresses are
        magnitudes over both directions.
    history_times : ndarray, shape (n_h,)
    history_nodes : ndarray of int, shape (n_st,)
        Node of each history station (the top first, the bottom last).
    histories : dict of str -> ndarray (n_h, n_st)
        :data:`HISTORY_QUANTITIES` and the signed :data:`SIGNED_QUANTITIES` (moments in x and
        y, wall tension), the ramp included.
    snapshot_times : ndarray, shape (n_s,)
    snapshots : dict of str -> ndarray (n_s, n_nodes)
        The same quantities along the whole riser.
    spectrum_frequencies : ndarray, shape (n_f,)
        [Hz].
    spectra : dict of str -> ndarray (n_f, n_st)
        One-sided power spectral densities (Welch) over the statistics window [unit^2/Hz].
    integration : IntegrationStats
    wall_time : float
        Time the stepping took [s].
    stable_time_step : float or None
        RK4 stable step of the mesh [s] (rk4 only).
    highest_angular_frequency : float or None
        [rad/s] (rk4 only).
    mean_end_angles : (float, float)
        Top and bottom: the magnitude of the mean slope vector over the statistics window
        [rad], the mean flex-joint angle of API RP 16Q (the mean of the angle's magnitude,
        ``envelopes["angle"].mean``, is larger when the motion swings through the vertical).
    top_joint_angle : (float, float) or None
        A flex-joint top turned by the vessel (roll, pitch): the mean (of the vector) and the
        largest angle across the joint, riser slope minus the vessel's [rad]; None otherwise
        (the vessel vertical: the joint angle is the riser's inclination).
    vessel_vertical : (float, float, float) or None
        Lowest, highest and mean vertical motion of the vessel at the hang-off point over the
        statistics window [m]: the ramped heave, minus a TLP's set-down at the top's offset
        (the tensioner stroke, physics/stroke.py); None without a window.
    warnings : tuple of Diagnostic
    decay : DecayEstimate or None
        The estimated decay of the start-up transient (the default window, or a window
        warned about); None otherwise.
    transient : TransientCheck or None
        The first and last thirds of the statistics window compared.
    """

    line: DiscreteRiser
    spatial: str
    scheme: str
    time_step: float
    duration: float
    ramp_duration: float
    statistics_start: float
    statistics_end: float
    envelopes: dict[str, Envelope]
    history_times: np.ndarray
    history_nodes: np.ndarray
    histories: dict[str, np.ndarray]
    snapshot_times: np.ndarray
    snapshots: dict[str, np.ndarray]
    spectrum_frequencies: np.ndarray
    spectra: dict[str, np.ndarray]
    integration: IntegrationStats
    wall_time: float
    stable_time_step: float | None = None
    highest_angular_frequency: float | None = None
    mean_end_angles: tuple[float, float] = (math.nan, math.nan)
    top_joint_angle: tuple[float, float] | None = None
    vessel_vertical: tuple[float, float, float] | None = None
    warnings: tuple[Diagnostic, ...] = ()
    decay: DecayEstimate | None = None
    transient: TransientCheck | None = None

    def key_maxima(self) -> dict[str, float]:
        """The summary's maxima in SI: stress [Pa], its arc length [m], angles [rad], tension [N]."""
        stress = self.envelopes["bending_stress"].maximum
        i = int(np.nanargmax(stress))
        angle = self.envelopes["angle"].maximum
        tension = self.envelopes["effective_tension"]
        disp = np.hypot(
            np.maximum(
                np.abs(self.envelopes["displacement_x"].minimum),
                np.abs(self.envelopes["displacement_x"].maximum),
            ),
            np.maximum(
                np.abs(self.envelopes["displacement_y"].minimum),
                np.abs(self.envelopes["displacement_y"].maximum),
            ),
        )
        return {
            "max_bending_stress": float(stress[i]),
            "max_bending_stress_arc_length": float(self.line.mesh.nodes[i]),
            "max_top_angle": float(angle[0]),
            "max_bottom_angle": float(angle[-1]),
            "max_effective_tension": float(np.max(tension.maximum)),
            "min_effective_tension": float(np.min(tension.minimum)),
            "max_von_mises_stress": float(np.max(self.envelopes["von_mises_stress"].maximum)),
            "max_displacement": float(np.max(disp)),
        }


# --------------------------------------------------------------------------------------------
# the ramp


def smooth_ramp(t: float, duration: float) -> tuple[float, float, float]:
    """Quintic smoothstep ``r = x^3 (10 - 15 x + 6 x^2)``, x = t / duration, and its derivatives.

    r rises from 0 to 1 with r' = r'' = 0 at both ends, so a ramped harmonic motion starts with
    zero displacement, velocity and acceleration and joins the steady motion without a jump.
    """
    if duration <= 0.0 or t >= duration:
        return 1.0, 0.0, 0.0
    if t <= 0.0:
        return 0.0, 0.0, 0.0
    x = t / duration
    r = x**3 * (10.0 - 15.0 * x + 6.0 * x * x)
    dr = 30.0 * x * x * (1.0 - x) ** 2 / duration
    ddr = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / duration**2
    return r, dr, ddr


# --------------------------------------------------------------------------------------------
# set-up


@dataclass(frozen=True)
class _Timing:
    duration: float
    time_step: float
    ramp: float
    statistics_start: float
    n_steps: int


def _load_periods(
    top: TopMotion, inputs: TimeDomainInputs, loads: MorisonLoads, settings
) -> list[float]:
    periods = list(top.periods) + list(inputs.periods)
    lift = settings.lift
    if lift.coefficient > 0.0:
        if lift.frequency:
            periods.append(1.0 / lift.frequency)
        else:
            speed = np.hypot(loads.current_ends[:, 0], loads.current_ends[:, 1])
            with np.errstate(divide="ignore"):
                f = lift.strouhal_number * speed / loads.drag_diameter
            f = f[(loads.wet > 0) & (f > 0)]
            if f.size:
                periods.extend([1.0 / f.max(), 1.0 / f.min()])
    return [p for p in periods if p > 0 and math.isfinite(p)]


def _default_window(components: WaveComponents | None, longest: float | None) -> float:
    """Default length of the statistics window [s]: a 3-hour storm in a random sea (as the
    frequency domain's maxima), else 10 periods of the longest load (100 s without one)."""
    if components is not None and not components.regular:
        return RANDOM_SEA_DURATION
    return 10.0 * longest if longest else 100.0


def _timing(
    settings: TimeDomainSettings,
    periods: list[float],
    rk4_step: float | None,
    components: WaveComponents | None = None,
    decay: float = 0.0,
) -> _Timing:
    """Duration, step, ramp and statistics start; ``decay`` [s] is the estimated decay time of
    the start-up transient, added to the ramp for the default statistics start (used only
    when neither ``duration`` nor ``statistics_start`` is given)."""
    longest = max(periods) if periods else None
    shortest = min(periods) if periods else None
    ramp = settings.ramp_duration
    if ramp is None:
        ramp = 2.0 * longest if longest else 20.0
    start = settings.statistics_start
    if start is None:
        # the user's duration keeps its window from the end of the ramp (a transient left in
        # it is warned about); the default window starts once the transient has decayed
        start = ramp + (decay if settings.duration is None else 0.0)
    duration = settings.duration
    if duration is None:
        duration = max(start, ramp) + _default_window(components, longest)
    if settings.time_step is not None:
        dt = settings.time_step
    elif settings.scheme == "rk4":
        if rk4_step is None:
            raise ValueError("rk4 without a time_step needs its stable step")
        dt = RK4_SAFETY * rk4_step
    else:
        dt = min(DEFAULT_MAX_STEP, shortest / STEPS_PER_PERIOD) if shortest else DEFAULT_MAX_STEP
    n_steps = max(1, int(math.ceil(duration / dt - 1e-9)))
    duration = n_steps * dt
    start = min(max(start, 0.0), duration)
    return _Timing(
        duration=duration,
        time_step=dt,
        ramp=min(ramp, duration),
        statistics_start=start,
        n_steps=n_steps,
    )


def _wave_periods(waves) -> list[float]:
    """Load periods of the sea for default ramps and steps [s].

    A regular wave: its period. A spectrum: the peak period (ramp and duration) and half of
    it (the step: 50 steps per Tp / 2 resolve the components that carry the energy; the
    highest components of the discretisation are shorter still, but their loads are small).
    """
    if waves is None:
        return []
    if waves.type == "regular":
        return [waves.period]
    return [waves.period, 0.5 * waves.period]


def _wave_position(vessel) -> tuple[float, float]:
    """Horizontal position of the riser relative to the wave reference point [m]."""
    motion = vessel.motion
    if isinstance(motion, RaoMotion):
        return float(motion.hang_off[0]), float(motion.hang_off[1])
    return 0.0, 0.0


def _case_top_motion(case: Case, components: WaveComponents | None, grid: float | None):
    """The top motion of the case: harmonic, or the vessel's RAOs in the same sea."""
    vessel = case.vessel
    waves = case.environment.waves
    motion = vessel.motion
    if isinstance(motion, RaoMotion):
        if components is None:
            return StillTop()
        complex_motion = vessel_top_motion(vessel, components, components.omega)
        return WaveTopMotion(complex_motion, components.omega, grid, tuple(_wave_periods(waves)))
    wave_period = waves.period if waves is not None and waves.type == "regular" else None
    return harmonic_top_motion(vessel, wave_period)


def _ramped_heave_bounds(heave: np.ndarray, ramp: float) -> tuple[float, float]:
    """Bounds of |r z| and |(r z)''| for a top heave of amplitudes (z, z', z'') under the ramp.

    ``(r z)'' = r'' z + 2 r' z' + r z''`` with max |r'| = 15 / (8 T_r) and max |r''| =
    10 / (sqrt(3) T_r^2) for the quintic smoothstep over T_r.
    """
    z, dz, ddz = (float(x) for x in heave)
    if ramp <= 0.0:
        return z, ddz
    return z, 10.0 / math.sqrt(3.0) / ramp**2 * z + 2.0 * 15.0 / 8.0 / ramp * dz + ddz


def mesh_settings(case: Case, mesh: MeshSettings) -> MeshSettings:
    """The mesh of the analysis: the case's, or the automatic graded mesh when it gives none
    (:func:`riser_cli.physics.mesh_rules.auto_mesh_settings`, at most DEFAULT_ELEMENTS long)."""
    return resolve_mesh_settings(case, mesh, DEFAULT_ELEMENTS)


def _mesh_line(case: Case, mesh: MeshSettings) -> DiscreteRiser:
    riser, env = case.riser, case.environment
    return discretise(riser, env, build_mesh(riser, mesh_settings(case, mesh)))


def _top_offset(case: Case) -> np.ndarray:
    v = case.vessel
    return v.offset * np.array([math.cos(v.offset_heading), math.sin(v.offset_heading)])


def _static_state(case: Case, model: SpatialModel) -> np.ndarray:
    """The static analysis's equilibrium (:func:`riser_cli.solvers.static.solve_static_on`,
    ``fe``) on this riser and mesh, as the DOFs of ``model`` (both directions).

    The beam elements take its DOF vector as it is; the finite differences its nodal
    displacements (their one DOF per node).
    """
    static = solve_static_on(case, model.line)
    if model.beam_system is not None:
        return np.array(static.dofs, dtype=float)
    u = np.zeros((model.n_dofs, 2))
    u[model.translation_dofs] = static.displacement
    return u


def _rayleigh(settings: TimeDomainSettings) -> tuple[float, float]:
    d = settings.damping
    if d.ratio > 0.0:
        return rayleigh_coefficients(d.ratio, d.periods)
    return d.mass_coefficient, d.stiffness_coefficient


# --------------------------------------------------------------------------------------------
# the run


def solve_time_domain(
    case: Case,
    settings: TimeDomainSettings,
    inputs: TimeDomainInputs | None = None,
    progress: Progress | None = None,
    initial: tuple[np.ndarray, np.ndarray] | None = None,
) -> TimeDomainResult:
    """Run the time-domain analysis of ``case`` (see the module docstring).

    Parameters
    ----------
    case : Case
    settings : TimeDomainSettings
    inputs : TimeDomainInputs, optional
        Wave kinematics and top motion from outside the case.
    progress : callable, optional
        ``progress(t, t_end)`` now and then while stepping [s].
    initial : (u, v), optional
        Initial displacement and velocity of every DOF, shape (n_dofs, 2), replacing
        ``settings.initial_state`` (verification: free vibration from a mode shape).

    Raises
    ------
    UnstableTimeStepError
        rk4 with a ``time_step`` above the stable step of the mesh.
    """
    inputs = inputs or TimeDomainInputs()
    riser, env, vessel = case.riser, case.environment, case.vessel
    warnings: list[Diagnostic] = []
    line = _mesh_line(case, settings.mesh)
    warnings += mesh_warnings(case, line.mesh, "time_domain")
    warnings += support_warnings(riser, "time_domain", settings.spatial)
    model = build_spatial_model(riser, env, line, settings.spatial)
    components = wave_components(env.waves, env) if env.waves is not None else None
    top = inputs.top_motion or _case_top_motion(case, components, None)
    tension = tension_variation(riser, env, vessel, line)
    loads = MorisonLoads(riser, env, line)
    warnings += _input_warnings(case, inputs, components)
    rayleigh = _rayleigh(settings)
    amplitudes = top.amplitudes
    periods = _load_periods(top, inputs, loads, settings) + _wave_periods(env.waves)
    ramp_guess = _timing(settings, periods, 1.0, components).ramp
    factor_bound = tension.factor_bound(*_ramped_heave_bounds(amplitudes[:, 2], ramp_guess))

    stable, omega_max = None, None
    if settings.scheme == "rk4":
        stable, omega_max = rk4_stable_time_step(model, tension, factor_bound, rayleigh)
        if settings.time_step is not None and settings.time_step > stable:
            raise UnstableTimeStepError(settings.time_step, stable, omega_max)
    # the default window starts once the start-up transient has decayed (time_domain_window)
    own_loads = inputs.kinematics is None and inputs.top_motion is None
    from_rest_start = settings.initial_state == "rest"
    decay = None
    # nothing to decay without dynamic loads from the static state (a start from rest has
    # the ramped current and offset to settle)
    excited = bool(periods) or from_rest_start
    if (
        settings.duration is None
        and settings.statistics_start is None
        and initial is None
        and excited
    ):
        decay = decay_estimate(case, settings, rayleigh, periods, use_frequency_domain=own_loads)
        if decay.capped:
            warnings.append(_decay_cap_warning(decay))
    timing = _timing(settings, periods, stable, components, decay.capped_time if decay else 0.0)
    dt = timing.time_step
    if inputs.kinematics is None:  # the case's own record makes the sea (shared warning)
        repeats = record_repeat_warning(env.waves, timing.duration, "time_domain")
        if repeats is not None:
            warnings.append(repeats)
    # the times the integrator asks for the loads at: every step (implicit), every half step
    # (rk4), anywhere (rk45: evaluated directly)
    grid = {"implicit": dt, "rk4": dt / 2.0}.get(settings.scheme)
    if inputs.top_motion is None:
        top = _case_top_motion(case, components, grid)
    if inputs.kinematics is not None:
        kinematics = inputs.kinematics(line)
    elif components is not None:
        kinematics = WaveKinematics(
            components, env.water_depth, line.elevation, _wave_position(vessel), grid
        )
    else:
        kinematics = None

    # the vessel turning the top (roll, pitch): followed by a fixed top, resisted by a flex
    # joint's spring; the beam elements only (their rotation DOFs)
    turning = None
    top_rotation = None
    if turns_top(top) and riser.top.connection in ("fixed", "flex_joint"):
        if model.rotation_dofs is not None:
            turning = riser.top.connection
            top_rotation = top.rotation
        else:
            warnings.append(_rotation_warning(riser.top.connection, "with finite differences"))
    top_rotation_dof = int(model.rotation_dofs[0]) if model.rotation_dofs is not None else -1
    f = model.free
    n_dofs = model.n_dofs
    offset = _top_offset(case)
    from_rest = settings.initial_state == "rest"
    drag_all = loads.drag_operator(model.load_map)
    current = loads.current_nodes

    # initial state: the static analysis on this riser and mesh (its mean state)
    u0 = np.zeros((n_dofs, 2))
    v0 = np.zeros((n_dofs, 2))
    if initial is not None:
        u0, v0 = np.array(initial[0], dtype=float), np.array(initial[1], dtype=float)
    elif not from_rest:
        u0 = _static_state(case, model)

    # matrices of the free DOFs
    mass = model.mass.tocsr()
    stiffness = model.stiffness.tocsr()
    a_r, b_r = rayleigh
    damping = (a_r * mass + b_r * stiffness).tocsr()
    implicit = settings.scheme == "implicit"
    trans = model.translation_dofs
    # the drag's secant at rest on the translation DOFs (implicit only): the element-end
    # coefficients weighted like the loads (row sums of the load map)
    secant = np.zeros(n_dofs)
    if implicit:
        secant[trans] = np.asarray(model.load_map[trans] @ loads.linear_drag_coefficient()).ravel()
    # (n, 2), not (n, 1): a broadcast product costs several times an elementwise one here
    secant_f = np.repeat(secant[f][:, None], 2, axis=1)
    secant_force = np.zeros((f.size, 2))
    m_ff = mass[f][:, f]
    c_ff = (damping + sp.diags(secant)).tocsr()[f][:, f]
    k_ff = stiffness[f][:, f]
    # the tension varies only when the top heaves (without heave alpha(t) = 0: no refactorising)
    varies = tension.kind != "none" and bool(np.any(top.amplitudes[:, 2] != 0.0))
    g_full = model.geometric_stiffness(tension.profile).tocsr() if varies else None
    g_ff = g_full[f][:, f] if g_full is not None else None
    drag_ff = PairOperator(drag_all[f])
    kin_nodes = _compact(kinematics.nodes) if kinematics is not None else None
    # the fluid inertia only reaches the DOFs of the covered nodes: its operator's columns there
    inertia_ff = (
        loads.inertia_operator(model.load_map)[f].tocsc()[:, kin_nodes].tocsr()
        if kinematics is not None
        else None
    )
    inertia_rows = None
    wave_kinematics = None
    if isinstance(kinematics, WaveKinematics):
        # the inertia forces summed with the kinematics (linear in the wave components)
        kinematics.use_inertia_operator(inertia_ff)
        inertia_rows = kinematics.force_rows
        wave_kinematics = kinematics
    load_ff = model.load_map[f].tocsr()
    # of the constrained DOFs only the top translation moves, and the top rotation of a fixed
    # top when the vessel turns (the bottom and other rotations stay zero): their coupling
    # columns of M, C, K and G, on the few free DOFs next to the top
    moving = [model.top_dof] + ([top_rotation_dof] if turning == "fixed" else [])
    columns = []
    for dof in moving:
        columns += [
            mat.tocsc()[f][:, [dof]].toarray().ravel() for mat in (mass, damping, stiffness)
        ]
        columns.append(
            g_full.tocsc()[f][:, [dof]].toarray().ravel()
            if g_full is not None
            else np.zeros(f.size)
        )
    near_top = np.flatnonzero(np.abs(np.stack(columns)).sum(axis=0) > 0.0)
    coupling = np.stack([col[near_top] for col in columns], axis=1)  # (rows, 4 per moving DOF)
    # a flex joint's spring acts on the riser's rotation relative to the vessel's: k theta_v
    # is a load on the top rotation DOF
    joint_row = int(np.flatnonzero(f == top_rotation_dof)[0]) if turning == "flex_joint" else None
    lift_amplitude, lift_omega = (None, None)
    if settings.lift.coefficient > 0.0:
        lift = settings.lift
        lift_amplitude, lift_omega = loads.lift_terms(
            LiftModel(lift.coefficient, lift.strouhal_number, lift.frequency)
        )
    # node velocities from the free DOFs: the node's translation DOF among the free ones
    position = -np.ones(n_dofs, dtype=int)
    position[f] = np.arange(f.size)
    moving_node, node_index = _gather_plan(position[trans])
    constrained_nodes = np.flatnonzero(position[trans] < 0)
    top_node = 0
    ramp = timing.ramp
    cache: dict = {"t": None}
    no_rotation = (np.zeros(2), np.zeros(2), np.zeros(2))
    # a TLP sets down as it moves off (physics/stroke.py): the vessel's vertical motion at the
    # hang-off point is its heave minus the set-down at the top's horizontal position
    tendon = case.vessel.tlp.tendon_length if case.vessel.tlp is not None else None

    def prescribed(t: float):
        """Top position, velocity and acceleration (2,) each, alpha(t), the ramp r(t), the
        vessel's rotation (three) and its vertical motion at the hang-off point [m]."""
        if cache["t"] == t:
            return cache["value"]
        r, dr, ddr = smooth_ramp(t, ramp)
        d, vel, acc = top(t)
        mean = r * offset if from_rest else offset
        mean_v = dr * offset if from_rest else 0.0
        mean_a = ddr * offset if from_rest else 0.0
        u_top = mean + r * d[:2]
        v_top = mean_v + dr * d[:2] + r * vel[:2]
        a_top = mean_a + ddr * d[:2] + 2.0 * dr * vel[:2] + r * acc[:2]
        heave = r * d[2]
        heave_acc = ddr * d[2] + 2.0 * dr * vel[2] + r * acc[2]
        if top_rotation is not None:  # that is, turning is not None
            th, th_v, th_a = top_rotation(t)
            rotation = (r * th, dr * th + r * th_v, ddr * th + 2.0 * dr * th_v + r * th_a)
        else:
            rotation = no_rotation
        vertical = heave
        if tendon is not None:
            vertical -= tendon - math.sqrt(max(tendon**2 - float(u_top @ u_top), 0.0))
        value = (u_top, v_top, a_top, tension.factor(heave, heave_acc), r, *rotation, vertical)
        cache["t"], cache["value"] = t, value
        return value

    relative = np.zeros((model.n_nodes, 2))
    drag_nodes = np.zeros((model.n_nodes, 2))
    fluid = np.zeros((model.n_nodes, 2))  # current + ramped wave velocity at the nodes
    # per moving DOF: acceleration, velocity, displacement, alpha * displacement
    top_state = np.zeros((4 * len(moving), 2))
    loads_at: dict = {"t": None}
    time_force = np.zeros((f.size, 2))
    # a top that does not move (and a static start): its coupling force is constant
    still_top = isinstance(top, StillTop) and not from_rest and g_full is None and turning is None
    still_top_force = np.zeros((f.size, 2))
    if still_top:
        top_state[2] = offset
        still_top_force[near_top] -= coupling @ top_state

    def time_loads(t: float):
        """The loads that depend on time only, once per time: fluid velocity at the nodes and the
        forces of the fluid acceleration, the lift and the prescribed top motion."""
        if loads_at["t"] == t:
            return loads_at["fluid"], loads_at["force"]
        u_top, v_top, a_top, alpha, r, th, th_v, th_a, _ = prescribed(t)
        if from_rest:
            np.multiply(current, r, out=fluid)
        else:
            fluid[...] = current
        out = time_force
        if still_top:
            out[...] = still_top_force
        else:
            out[...] = 0.0
            # inertia, damping and stiffness forces of the prescribed top motion
            top_state[0], top_state[1], top_state[2] = a_top, v_top, u_top
            np.multiply(u_top, alpha, out=top_state[3])
            if turning == "fixed":
                top_state[4], top_state[5], top_state[6] = th_a, th_v, th
                np.multiply(th, alpha, out=top_state[7])
            out[near_top] -= coupling @ top_state
            if joint_row is not None:
                out[joint_row] += riser.top.rotational_stiffness * th
        if kinematics is not None:
            wv, wa = kinematics(t)
            if r == 1.0:
                fluid[kin_nodes] += wv
            else:
                fluid[kin_nodes] += r * wv
            if inertia_rows is not None and wave_kinematics is not None:  # (one implies the other)
                if inertia_rows.start < inertia_rows.stop:
                    inertia = wave_kinematics.inertia_force(t)
                    out[inertia_rows] += inertia if r == 1.0 else r * inertia
            else:
                out += inertia_ff @ (r * wa)
        if lift_amplitude is not None and lift_omega is not None:  # (set together)
            out += load_ff @ ((r * np.sin(lift_omega * t))[:, None] * lift_amplitude)
        if not still_top:
            fluid[top_node] -= v_top
        loads_at.update(t=t, fluid=fluid, force=out)
        return fluid, out

    def force(t: float, u_f: np.ndarray, v_f: np.ndarray) -> np.ndarray:
        fluid_now, base = time_loads(t)
        # relative velocity at the nodes: current and waves minus the node velocity
        np.subtract(fluid_now[moving_node], v_f[node_index], out=relative[moving_node])
        relative[constrained_nodes] = fluid_now[constrained_nodes]
        out = drag_ff @ loads.unit_drag(relative, out=drag_nodes)
        out += base
        if implicit:
            np.multiply(secant_f, v_f, out=secant_force)
            out += secant_force
        return out

    def parametric_factor(t: float) -> float:
        return prescribed(t)[3]

    system = SecondOrderSystem(
        mass=m_ff,
        damping=c_ff,
        stiffness=k_ff,
        force=force,
        bandwidth=model.bandwidth,
        parametric_stiffness=g_ff,
        parametric_factor=parametric_factor if g_ff is not None else None,
    )

    recorder = _Recorder(
        case, settings, model, tension, timing, prescribed, top, g_full is not None, turning
    )
    start = time.perf_counter()
    if settings.scheme == "implicit":
        stats = generalized_alpha(
            system,
            u0[f],
            v0[f],
            0.0,
            dt,
            timing.n_steps,
            observer=recorder,
            rho_inf=settings.spectral_radius,
            tolerance=settings.iteration_tolerance,
            max_iterations=settings.max_iterations,
            progress=progress,
        )
    elif settings.scheme == "rk4":
        stats = runge_kutta4(
            system, u0[f], v0[f], 0.0, dt, timing.n_steps, observer=recorder, progress=progress
        )
    else:
        stats = runge_kutta45(
            system,
            u0[f],
            v0[f],
            0.0,
            timing.duration,
            dt,
            observer=recorder,
            rtol=settings.relative_tolerance,
            atol=settings.relative_tolerance * 1e-3,
            progress=progress,
        )
    wall = time.perf_counter() - start
    if stats.max_iterations_reached:
        warnings.append(
            Diagnostic(
                "time-domain-iterations",
                f"{stats.max_iterations_reached} of {stats.steps} implicit steps stopped at "
                f"max_iterations = {settings.max_iterations} before the drag iteration converged",
                "This warning appears because the fixed-point iteration on the drag did not reach "
                "iteration_tolerance; shorten time_step or raise max_iterations.",
                source="time_domain",
            )
        )
    result = recorder.result(stats, wall, stable, omega_max)
    low = result.envelopes["effective_tension"].minimum
    check = low.copy()
    if riser.bottom.connection == "free":
        check[-1] = np.inf
    if np.any(check <= 0.0):
        s = line.mesh.nodes[check <= 0.0]
        warnings.append(
            Diagnostic(
                "dynamic-compression",
                f"the effective tension falls to {low.min() / 1e3:.1f} kN, at or below zero from "
                f"s = {s.min():.1f} m to s = {s.max():.1f} m during the run",
                "This warning appears because a riser whose effective tension goes negative can "
                "buckle; the linear model does not follow it there. Raise the top tension or "
                "soften the tensioner.",
                source="time_domain",
            )
        )
    random_sea = components is not None and not components.regular
    transient = transient_check(
        result.history_times,
        result.histories,
        line.mesh.nodes[result.history_nodes],
        result.statistics_start,
        result.statistics_end,
        random_sea,
    )
    if transient is not None and transient.transient and initial is None:
        if decay is None:
            # a window the user chose: the estimate only to say where the default would start
            decay = decay_estimate(
                case, settings, rayleigh, periods, use_frequency_domain=own_loads
            )
        warnings.append(_transient_warning(transient, result, decay))
    return replace(result, warnings=tuple(warnings), decay=decay, transient=transient)


def _decay_cap_warning(decay: DecayEstimate) -> Diagnostic:
    i = int(np.argmax(decay.decay_times))
    return Diagnostic(
        "time-domain-decay-cap",
        f"the start-up transient is estimated to decay to 1 % in {decay.time:.4g} s (mode of "
        f"period {decay.natural_periods[i]:.4g} s, damping ratio {decay.damping_ratios[i]:.3g}); "
        f"the default statistics start waits {decay.cap:.4g} s at most",
        "This warning appears because the riser is lightly damped at its lowest modes, so the "
        "default window may still hold the start-up vibration; give duration and "
        "statistics_start, or structural damping, and see the transient check.",
        source="time_domain",
    )


def _transient_warning(
    check: TransientCheck, result: TimeDomainResult, decay: DecayEstimate
) -> Diagnostic:
    first = result.statistics_start
    return Diagnostic(
        "time-domain-transient",
        f"the {check.measure} of {check.quantity.replace('_', ' ')} at s = "
        f"{check.arc_length:.4g} m "
        f"differs by {100 * check.difference:.3g} % between the first and the last third of the "
        f"statistics window ({first:g} s to {result.statistics_end:g} s; tolerance "
        f"{100 * check.tolerance:.3g} %); the start-up transient is estimated to decay to 1 % "
        + (
            f"in more than {decay.cap:.4g} s (the cap)"
            if decay.capped
            else f"in {decay.time:.4g} s after the ramp"
        ),
        "This warning appears because the window still holds the free vibration excited at the "
        "start, so its maxima measure the start rather than the response; start the statistics "
        f"later (statistics_start >= {result.ramp_duration + decay.capped_time:.4g} s) with a "
        "longer duration, or leave both to their defaults.",
        source="time_domain",
    )


def _rotation_warning(connection: str, reason: str) -> Diagnostic:
    return Diagnostic(
        "time-domain-vessel-rotation",
        "the vessel's roll and pitch move the hang-off point but do not turn the "
        f"{connection.replace('_', ' ')} top {reason}",
        "This warning appears because the finite differences have no rotation DOF to prescribe "
        "or to spring against the vessel's; use spatial: finite_element.",
        source="time_domain",
    )


def _input_warnings(case: Case, inputs: TimeDomainInputs, components) -> list[Diagnostic]:
    out = []
    riser = case.riser
    motion = case.vessel.motion
    if isinstance(motion, RaoMotion) and inputs.top_motion is None:
        if components is None:
            out.append(
                Diagnostic(
                    "rao-without-waves",
                    "the vessel motion is given by RAOs but there are no waves, so the top does not move",
                    "This warning appears because RAOs scale with the wave amplitude; add waves.",
                    source="time_domain",
                )
            )
    for name, end in (("top", riser.top), ("bottom", riser.bottom)):
        if end.moment_angle:
            out.append(
                Diagnostic(
                    "flex-joint-linear",
                    f"riser.{name}.moment_angle is not used by the time domain; the flex joint "
                    f"takes rotational_stiffness = {end.rotational_stiffness:.4g} N*m/rad",
                    "This warning appears because the time-domain model keeps the flex joints "
                    "linear.",
                    source="time_domain",
                )
            )
    if riser.bottom.connection == "free" and case.vessel.tensioner.type == "linear":
        out.append(
            Diagnostic(
                "tensioner-ignored",
                "vessel.tensioner is ignored: a riser with a free bottom hangs from the vessel "
                "and its tension follows the heave acceleration of the string",
                "This warning appears because a tensioner acts on a riser held at the sea bed.",
                source="time_domain",
            )
        )
    return out


def _compact(index: np.ndarray):
    """``index`` as a slice when it is an arithmetic progression (cheaper than fancy indexing)."""
    index = np.asarray(index, dtype=int)
    if index.size >= 2:
        step = int(index[1] - index[0])
        if step > 0 and np.array_equal(index, index[0] + step * np.arange(index.size)):
            return slice(int(index[0]), int(index[-1]) + 1, step)
    if index.size == 1:
        return slice(int(index[0]), int(index[0]) + 1)
    return index


def _gather_plan(positions: np.ndarray):
    """(target, source) such that ``out[target] = u_free[source]`` fills the free rows."""
    rows = np.flatnonzero(positions >= 0)
    return _compact(rows), _compact(positions[rows])


class _Recorder:
    """Observer of the stepping: envelopes, histories and snapshots, nothing else kept."""

    def __init__(
        self,
        case: Case,
        settings: TimeDomainSettings,
        model: SpatialModel,
        tension: TensionVariation,
        timing: _Timing,
        prescribed,
        top: TopMotion,
        parametric: bool = True,
        turning: str | None = None,
    ):
        line = model.line
        mesh = line.mesh
        n_nodes = mesh.nodes.size
        self.model, self.timing, self.prescribed = model, timing, prescribed
        self.settings = settings
        self.line = line
        position = -np.ones(model.n_dofs, dtype=int)
        position[model.free] = np.arange(model.free.size)
        # node moments (and, for finite differences, slopes) from the free DOFs in one sparse
        # product, plus the few rows the prescribed top displacement reaches
        # node displacements, slopes and moments from the free DOFs in one sparse product
        # (selection rows for the DOFs that are nodal values), plus the few rows the prescribed
        # top displacement reaches
        n_dofs = model.n_dofs
        nodes_all = np.arange(n_nodes)
        select = sp.csr_matrix(
            (np.ones(n_nodes), (nodes_all, model.translation_dofs)), shape=(n_nodes, n_dofs)
        )
        if model.rotation_dofs is not None:
            slopes = sp.csr_matrix(
                (np.ones(n_nodes), (nodes_all, model.rotation_dofs)), shape=(n_nodes, n_dofs)
            )
        else:
            slopes = model.slope_map
        stacked = sp.vstack([select, slopes, model.moment_map]).tocsc()
        self.maps_free = PairOperator(stacked[:, model.free])
        self.turning = turning
        rotation = model.rotation_dofs  # not None when turning
        moving = [model.top_dof] + (
            [int(rotation[0])] if turning == "fixed" and rotation is not None else []
        )
        top_columns = stacked[:, moving].toarray()  # (rows, moving DOFs)
        self.maps_top_rows = np.flatnonzero(np.abs(top_columns).sum(axis=1))
        self.maps_top = top_columns[self.maps_top_rows]
        self.top_values = np.zeros((len(moving), 2))
        # a flex joint turned by the vessel: the angle across it (riser slope minus vessel's)
        self.joint_mean = RunningStatistics((2,))
        self.joint_magnitude = RunningStatistics(())
        self.mapped = np.zeros((3 * n_nodes, 2))
        node_elem = np.minimum(np.arange(n_nodes), mesh.n_elements - 1)
        # the local tube at each node (a taper's, not its element mean)
        d_o, d_i, area, inertia = line.node_tube(node_elem)
        self.stress_factor = d_o / (2.0 * inertia)
        self.steel_area = area
        hoop, radial = lame_stresses(line.internal_pressure, line.external_pressure, d_o, d_i)
        self.hoop, self.radial = hoop, radial
        # the inner fibre (less bending, more hoop stress under an internal overpressure):
        # its largest von Mises stress follows from the moment's and the axial stress's
        # extremes after the run (physics.stress.pipe_stresses), nothing per step
        self._node_elem = node_elem
        d_in = line.inner_diameter[node_elem]
        self.stress_factor_inner = d_in / (2.0 * line.second_moment[node_elem])
        self.hoop_inner, self.radial_inner = lame_stresses(
            line.internal_pressure,
            line.external_pressure,
            line.outer_diameter[node_elem],
            d_in,
            radius=np.where(d_in > 0.0, d_in, line.outer_diameter[node_elem]) / 2.0,
        )
        self.profile = tension.profile
        self.static_tension = line.effective_tension
        self.static_axial = line.wall_tension / self.steel_area
        self.static_wall = line.wall_tension
        self.axial_profile = tension.profile / self.steel_area
        self.constant_axial = not parametric
        a, h, r = self.static_axial, self.hoop, self.radial
        self.vm_c0 = von_mises_bending(a, 0.0, h, r) ** 2
        self.vm_c1 = np.abs(2.0 * a - h - r)
        # one accumulator for the five tracked quantities (one update per step, not five)
        # statistics of the rows dx, dy and of the magnitudes angle, moment, von Mises
        self.stats_displacement = RunningStatistics((2, n_nodes))
        self.stats_magnitude = RunningStatistics((3, n_nodes))
        # signed slopes (x, y) of the two end nodes: the mean angle vector of the flex joints
        self.stats_end_slopes = RunningStatistics((2, 2))
        self.alpha_stats = RunningStatistics(())
        self.vertical_stats = RunningStatistics(())
        dt = timing.time_step
        interval = settings.history_interval
        if interval is None:
            interval = dt * max(1, math.floor(DEFAULT_HISTORY_INTERVAL / dt + 1e-9))
        self.history_every = max(1, int(round(interval / dt)))
        if settings.history_every_station:
            self.history_nodes = np.arange(n_nodes)
        else:
            nodes = (
                [0]
                + [int(np.argmin(np.abs(mesh.nodes - s))) for s in settings.history_stations]
                + [n_nodes - 1]
            )
            self.history_nodes = np.array(list(dict.fromkeys(nodes)), dtype=int)
        samples = timing.n_steps // self.history_every + 1
        values = (
            samples * self.history_nodes.size * (len(HISTORY_QUANTITIES) + len(SIGNED_QUANTITIES))
        )
        if values > MAX_HISTORY_VALUES:
            raise HistoryTooLargeError(values, self.history_nodes.size, samples)
        self.history_times: list[float] = []
        self.history_rows: list[np.ndarray] = []
        snaps = settings.snapshot_times
        if not snaps:
            period = max(top.periods) if top.periods else min(10.0, timing.duration)
            snaps = tuple(timing.duration - period * k / 4.0 for k in (3, 2, 1, 0))
        self.snapshot_targets = sorted(t for t in snaps if 0.0 <= t <= timing.duration + 1e-9)
        self.snapshot_times: list[float] = []
        self.snapshot_rows: list[np.ndarray] = []
        self.count = 0
        self.t_stats = timing.statistics_start - 1e-9 * max(1.0, timing.duration)
        block = RECORD_BLOCK
        # rows: the tracked quantities first (statistics of block[:, :5]), then slopes, moments
        self.block = np.zeros((block, 9, n_nodes))
        self.block_alpha = np.zeros(block)
        self.block_vertical = np.zeros(block)
        self.block_time = np.zeros(block)
        self.block_flags = np.zeros((block, 3), dtype=bool)
        self.filled = 0

    def __call__(self, t: float, u_f: np.ndarray, v_f: np.ndarray) -> None:
        index = self.count
        self.count += 1
        in_window = t >= self.t_stats
        want_history = index % self.history_every == 0
        want_snapshot = bool(self.snapshot_targets) and t >= self.snapshot_targets[0] - 1e-9
        if not (in_window or want_history or want_snapshot):
            return
        # per step: the nodal displacements, slopes and moments, written as rows of a block
        # (contiguous per quantity); the magnitudes, von Mises and the statistics are evaluated
        # for the whole block at once (reductions over the block instead of per-step updates)
        j = self.filled
        value = self.prescribed(t)
        u_top, alpha = value[0], value[3]
        mapped = self.maps_free @ u_f  # (3 n, 2): displacements, slopes, moments
        top = self.top_values
        top[0] = u_top
        if self.turning == "fixed":
            top[1] = value[5]
        mapped[self.maps_top_rows] += self.maps_top @ top
        n_nodes = self.block.shape[2]
        # rows dx, dy, sx, sy, mx, my of the block in one transposing copy; the magnitudes of
        # the slope and the moment from the (x, y) pairs read as complex numbers
        row = self.block[j]
        row[:6].reshape(3, 2, n_nodes)[...] = mapped.reshape(3, n_nodes, 2).transpose(0, 2, 1)
        pairs = mapped.view(complex)[:, 0]
        np.abs(pairs[n_nodes : 2 * n_nodes], out=row[_ANGLE])
        np.abs(pairs[2 * n_nodes :], out=row[_MOMENT])
        self.block_alpha[j] = alpha
        self.block_vertical[j] = value[8]
        self.block_time[j] = t
        if self.turning == "flex_joint" and in_window:
            across = mapped[n_nodes] - value[5]  # the top node's slope minus the vessel's
            self.joint_mean.update(across)
            self.joint_magnitude.update(np.asarray(math.hypot(across[0], across[1])))
        self.block_flags[j] = (in_window, want_history, want_snapshot)
        if want_snapshot:
            while self.snapshot_targets and t >= self.snapshot_targets[0] - 1e-9:
                self.snapshot_targets.pop(0)
        self.filled += 1
        if self.filled == self.block.shape[0]:
            self.flush()

    def flush(self) -> None:
        """Evaluate the steps kept in the block: statistics, histories, snapshots."""
        b = self.filled
        if b == 0:
            return
        self.filled = 0
        blk = self.block[:b]
        alpha = self.block_alpha[:b]
        flags = self.block_flags[:b]
        window = np.flatnonzero(flags[:, 0])
        if window.size:
            w = (
                slice(window[0], window[-1] + 1)
                if window.size == window[-1] - window[0] + 1
                else window
            )
            bending = blk[w, _MOMENT] * self.stress_factor[None, :]
            if self.constant_axial:
                # vm^2 = vm(axial)^2 + b (b + |2 axial - h - r|) (physics.stress.von_mises_bending)
                # with the axial stress fixed in time: two constants per node
                bending += self.vm_c1
                bending *= blk[w, _MOMENT]
                bending *= self.stress_factor[None, :]
                bending += self.vm_c0
                np.sqrt(np.maximum(bending, 0.0, out=bending), out=blk[w, _VM])
            else:
                axial = self.static_axial[None, :] + alpha[w, None] * self.axial_profile[None, :]
                blk[w, _VM] = von_mises_bending(axial, bending, self.hoop, self.radial)
            self.stats_displacement.update_many(blk[w, _DX : _DY + 1])
            self.stats_end_slopes.update_many(blk[w, _SX : _SY + 1][:, :, [0, -1]])
            self.stats_magnitude.update_many(blk[w, _ANGLE : _VM + 1])
            self.alpha_stats.update_many(alpha[w])
            self.vertical_stats.update_many(self.block_vertical[:b][w])
        for column, times, rows, nodes in (
            (1, self.history_times, self.history_rows, self.history_nodes),
            (2, self.snapshot_times, self.snapshot_rows, slice(None)),
        ):
            steps = np.flatnonzero(flags[:, column])
            if steps.size:
                times.extend(float(x) for x in self.block_time[steps])
                rows.append(self._rows(blk[:, :, nodes][steps], alpha[steps], nodes))

    def _rows(self, values, alpha, nodes) -> np.ndarray:
        """:data:`HISTORY_QUANTITIES` then :data:`SIGNED_QUANTITIES`, (steps, 9, n), from the
        block rows ``values`` (steps, rows, n) at ``nodes``."""
        change = alpha[:, None] * self.profile[nodes][None, :]
        out = np.empty((values.shape[0], 9, values.shape[2]))
        out[:, 0] = values[:, _DX]
        out[:, 1] = values[:, _DY]
        out[:, 2] = values[:, _ANGLE]
        out[:, 3] = values[:, _MOMENT]
        out[:, 4] = values[:, _MOMENT] * self.stress_factor[nodes][None, :]
        out[:, 5] = self.static_tension[nodes][None, :] + change
        out[:, 6] = values[:, _MX]
        out[:, 7] = values[:, _MY]
        out[:, 8] = self.static_wall[nodes][None, :] + change
        return out

    def _with_inner_fibre(self, outer: Envelope, env: dict) -> Envelope:
        """The von Mises envelope with its maximum raised to the inner fibre's where that
        governs: ``vm^2`` grows with ``|M|`` and is convex in the axial stress, so the inner
        fibre's largest value over the run is at the largest moment and an extreme of the axial
        stress (exact for a constant axial stress; conservative otherwise, where the extremes
        need not coincide). Mean and standard deviation stay the outer fibre's."""
        bending = env["bending_moment"].maximum * self.stress_factor_inner
        a = self.alpha_stats
        axial = [self.static_axial]
        if not self.constant_axial and a.count:
            axial = [self.static_axial + x * self.axial_profile for x in (a.minimum, a.maximum)]
        inner = np.max(
            [von_mises_bending(x, bending, self.hoop_inner, self.radial_inner) for x in axial],
            axis=0,
        )
        inner = np.where(self.line.inner_diameter[self._node_elem] > 0.0, inner, 0.0)
        if not np.any(inner > outer.maximum):
            return outer
        return Envelope(outer.minimum, np.maximum(outer.maximum, inner), outer.mean, outer.std)

    def result(self, stats: IntegrationStats, wall: float, stable, omega_max) -> TimeDomainResult:
        self.flush()
        env = {}
        for r, names in (
            (self.stats_displacement, _TRACKED[:2]),
            (self.stats_magnitude, _TRACKED[2:]),
        ):
            mean, std = r.mean, r.std
            env.update(
                {
                    q: Envelope(r.minimum[i], r.maximum[i], mean[i], std[i])
                    for i, q in enumerate(names)
                }
            )
        env["von_mises_stress"] = self._with_inner_fibre(env["von_mises_stress"], env)
        m = env["bending_moment"]
        k = self.stress_factor
        env["bending_stress"] = Envelope(m.minimum * k, m.maximum * k, m.mean * k, m.std * k)
        a = self.alpha_stats
        g = self.profile
        lo = self.static_tension + np.minimum(a.minimum * g, a.maximum * g)
        hi = self.static_tension + np.maximum(a.minimum * g, a.maximum * g)
        env["effective_tension"] = Envelope(
            lo, hi, self.static_tension + a.mean * g, np.abs(g) * a.std
        )
        env = {q: env[q] for q in ENVELOPE_QUANTITIES}
        times = np.array(self.history_times)
        recorded = HISTORY_QUANTITIES + SIGNED_QUANTITIES
        rows = (
            np.concatenate(self.history_rows)
            if self.history_rows
            else np.zeros((0, len(recorded), self.history_nodes.size))
        )
        histories = {q: rows[:, i, :] for i, q in enumerate(recorded)}
        snap_rows = (
            np.concatenate(self.snapshot_rows)
            if self.snapshot_rows
            else np.zeros((0, len(recorded), self.line.mesh.nodes.size))
        )
        snapshots = {q: snap_rows[:, i, :] for i, q in enumerate(recorded)}
        freqs, spectra = _spectra(times, histories, self.timing.statistics_start)
        end_angles = np.hypot(*self.stats_end_slopes.mean)  # at the two end nodes
        return TimeDomainResult(
            line=self.line,
            spatial=self.model.method,
            scheme=self.settings.scheme,
            time_step=self.timing.time_step,
            duration=self.timing.duration,
            ramp_duration=self.timing.ramp,
            statistics_start=self.timing.statistics_start,
            statistics_end=self.timing.duration,
            envelopes=env,
            history_times=times,
            history_nodes=self.history_nodes,
            histories=histories,
            snapshot_times=np.array(self.snapshot_times),
            snapshots=snapshots,
            spectrum_frequencies=freqs,
            spectra=spectra,
            integration=stats,
            wall_time=wall,
            stable_time_step=stable,
            highest_angular_frequency=omega_max,
            mean_end_angles=(float(end_angles[0]), float(end_angles[-1])),
            top_joint_angle=(
                (float(np.hypot(*self.joint_mean.mean)), float(self.joint_magnitude.maximum))
                if self.turning == "flex_joint" and self.joint_magnitude.count
                else None
            ),
            vessel_vertical=(
                (
                    float(self.vertical_stats.minimum),
                    float(self.vertical_stats.maximum),
                    float(self.vertical_stats.mean),
                )
                if self.vertical_stats.count
                else None
            ),
        )


def _spectra(times: np.ndarray, histories: dict[str, np.ndarray], start: float):
    """Welch power spectral densities of the histories over the statistics window."""
    window = times >= start - 1e-9
    n = int(window.sum())
    n_st = next(iter(histories.values())).shape[1] if histories else 0
    if n < 16 or times.size < 2:
        return np.zeros(0), {q: np.zeros((0, n_st)) for q in SPECTRUM_QUANTITIES}
    # imported here: scipy.signal takes a few tenths of a second, paid by every CLI start-up
    from scipy.signal import welch

    fs = 1.0 / float(np.median(np.diff(times)))
    nperseg = min(n, max(16, n // 4))
    out = {}
    freqs = None
    for q in SPECTRUM_QUANTITIES:
        freqs, psd = welch(histories[q][window], fs=fs, nperseg=nperseg, axis=0, detrend="constant")
        out[q] = psd
    return freqs, out


# --------------------------------------------------------------------------------------------
# convergence study


@dataclass(frozen=True)
class ConvergenceRun:
    """One run of the convergence study: what changed and the key maxima (SI)."""

    label: str
    time_step: float
    element_length: float
    maxima: dict[str, float]
    wall_time: float


@dataclass(frozen=True)
class ConvergenceStudy:
    """The base run and the runs with the step halved and the elements halved (Wang et al. 2025)."""

    runs: tuple[ConvergenceRun, ...] = field(default_factory=tuple)

    def changes(self) -> list[dict[str, float]]:
        """Relative change of each maximum against the base run, per run [-]."""
        base = self.runs[0].maxima
        out = []
        for run in self.runs:
            row = {}
            for key, value in run.maxima.items():
                if key.endswith("arc_length"):
                    continue
                ref = base[key]
                row[key] = (
                    abs(value - ref) / abs(ref) if ref else (0.0 if value == ref else math.inf)
                )
            out.append(row)
        return out


def refined_mesh(case: Case, mesh: MeshSettings) -> MeshSettings:
    """The mesh with every element halved (a graded mesh: its base and refined lengths; the
    automatic mesh is resolved first, so its refinements halve too)."""
    return halved_mesh_settings(mesh_settings(case, mesh), DEFAULT_ELEMENTS)


def convergence_study(
    case: Case,
    settings: TimeDomainSettings,
    base: TimeDomainResult,
    inputs: TimeDomainInputs | None = None,
    progress: Progress | None = None,
) -> ConvergenceStudy:
    """Rerun with the time step halved, then with the element length halved (one at a time).

    The change of each key maximum against ``base`` says whether the base step and mesh
    converged (Wang, Zhou & Hu 2025, Tables 5-6, halve the step and the segment length in turn).
    For rk4 the step is halved from the one the base run used.
    """
    base_settings = replace(
        settings,
        convergence_study=False,
        duration=base.duration,
        ramp_duration=base.ramp_duration,
        statistics_start=base.statistics_start,
    )
    half_step = replace(base_settings, time_step=base.time_step / 2.0)
    fine_mesh = replace(
        base_settings, mesh=refined_mesh(case, settings.mesh), time_step=base.time_step
    )
    if settings.scheme == "rk4":
        # a finer mesh lowers the stable step: keep rk4 on its own automatic step there
        fine_mesh = replace(fine_mesh, time_step=None)
    runs = [
        ConvergenceRun(
            "base",
            base.time_step,
            float(base.line.mesh.element_lengths.max()),
            base.key_maxima(),
            base.wall_time,
        )
    ]
    for label, s in (("time step halved", half_step), ("element length halved", fine_mesh)):
        r = solve_time_domain(case, s, inputs, progress)
        runs.append(
            ConvergenceRun(
                label,
                r.time_step,
                float(r.line.mesh.element_lengths.max()),
                r.key_maxima(),
                r.wall_time,
            )
        )
    return ConvergenceStudy(tuple(runs))
