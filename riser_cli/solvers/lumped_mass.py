"""3-D lumped-mass statics and dynamics of a riser or mooring line (van den Boom, Dekker &
van Elsacker, "Dynamic aspects of offshore riser and mooring concepts", OTC 5531, 1987).

Statics first: Newton's method on the full 3-D nodal force balance (the analytic block-banded
Jacobian of :mod:`riser_cli.numerics.lumped_mass`), with a Levenberg-Marquardt shift and a
backtracking line search so that it converges from a straight-line or catenary start; the
touch-down point follows. Then dynamics: the top follows the vessel (mean offset plus the
harmonic motion or the 6-DOF RAO motion at the hang-off point, a clamped top turning with the
vessel), the water moves with the current and the waves (a regular wave, a spectrum's
components with the frequency-domain analysis's seeded phases, or a wave elevation record by
linear filtering, OTC 5531 eqs 12-13), both built up over a ramp; the equations of motion are
integrated by the
generalized-alpha scheme (Chung & Hulbert 1993; Arnold & Bruls 2007) or by Houbolt's scheme
(OTC 5531 eqs 4-5), each step solved by Newton iterations on the banded matrix
``c_a M - dF/dx - c_v dF/dv`` (the paper's tension iteration with the Thomas algorithm, done
here on the whole nodal system). Envelopes and histories are accumulated while stepping and the
statistics leave out the ramp.

The dynamic tension amplification follows the paper's definition (section 3, "Mooring systems
and floaters"): the maximum dynamic tension over the maximum quasi-static tension, the static
tension with the top held at its extreme excursions.

The environment reaches the solver through two inputs, which a caller may replace: the fluid
kinematics (:class:`riser_cli.physics.lumped_line.FluidKinematics`, default
:func:`riser_cli.physics.lumped_line.wave_kinematics`: current plus waves, evaluated once per
time step at the predicted node positions) and the top motion
(:class:`riser_cli.physics.lumped_line.TopMotion`, default
:func:`riser_cli.physics.lumped_line.vessel_top`).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from riser_cli.model.analyses import LumpedMassSettings
from riser_cli.model.case import Case
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.errors import AnalysisError
from riser_cli.numerics.lumped_mass import (
    BandedMatrix,
    Evaluation,
    GeneralizedAlpha,
    Houbolt,
    LineArrays,
    evaluate,
    limit_friction_step,
)
from riser_cli.physics.lumped_line import (
    CurrentKinematics,
    FluidKinematics,
    LumpedLine,
    RampedTop,
    TopMotion,
    WaveFieldKinematics,
    build_lumped_line,
    line_weight,
    mass_in_air,
    sea_components,
    vessel_top,
    wave_kinematics,
    weight_in_air_per_length,
    weight_per_length,
)
from riser_cli.physics.mesh_rules import touchdown_warnings
from riser_cli.physics.properties import (
    displaced_for_weight,
    operating_tension_change,
    pipe_pressures,
    wall_tension,
)
from riser_cli.physics.sea_state import record_repeat_warning
from riser_cli.physics.stress import pipe_stresses

#: Called now and then while stepping: (fraction done 0..1, message).
Progress = Callable[[float, str], None]

SOURCE = "lumped_mass"


class LumpedMassError(AnalysisError):
    """The statics or a time step did not converge."""


# ----------------------------------------------------------------------------- results


@dataclass(frozen=True)
class LineState:
    """Results along the line at one instant (per node unless noted).

    Attributes
    ----------
    position : ndarray (n, 3)
        [m].
    effective_tension : ndarray (n,)
        Mean of the adjacent segment tensions [N] (the end nodes take their segment's).
    segment_tension : ndarray (n - 1,)
        [N].
    bending_moment, curvature : ndarray (n,)
        [N*m], [1/m].
    wall_tension, bending_stress, von_mises_stress : ndarray (n,)
        [N], [Pa], [Pa].
    angle : ndarray (n,)
        Inclination of the line from the vertical [rad] (mean of the adjacent segments).
    top_force, bottom_force : ndarray (3,)
        Force of the line on its top and bottom supports [N].
    touchdown_arc_length : float
        Arc length of the first sea-bed contact from the top [m] (NaN without contact).
    """

    position: np.ndarray
    effective_tension: np.ndarray
    segment_tension: np.ndarray
    bending_moment: np.ndarray
    curvature: np.ndarray
    wall_tension: np.ndarray
    bending_stress: np.ndarray
    von_mises_stress: np.ndarray
    angle: np.ndarray
    top_force: np.ndarray
    bottom_force: np.ndarray
    touchdown_arc_length: float

    @property
    def top_tension(self) -> float:
        """Magnitude of the line's pull on the top support [N]."""
        return float(np.linalg.norm(self.top_force))

    @property
    def horizontal_tension(self) -> float:
        """Horizontal part of the top force [N]."""
        return float(np.hypot(self.top_force[0], self.top_force[1]))


@dataclass(frozen=True)
class Envelope:
    """Minima and maxima over the statistics window (per node).

    Attributes
    ----------
    tension_min, tension_max, moment_max, curvature_max, von_mises_max : ndarray (n,)
        [N], [N], [N*m], [1/m], [Pa].
    position_min, position_max : ndarray (n, 3)
        [m].
    """

    tension_min: np.ndarray
    tension_max: np.ndarray
    moment_max: np.ndarray
    curvature_max: np.ndarray
    von_mises_max: np.ndarray
    bending_stress_max: np.ndarray
    position_min: np.ndarray
    position_max: np.ndarray


@dataclass(frozen=True)
class History:
    """Time histories sampled every output interval (the ramp included).

    Attributes
    ----------
    time : ndarray (k,)
        [s].
    top_tension : ndarray (k,)
        Magnitude of the top force [N].
    top_position : ndarray (k, 3)
        [m].
    touchdown_arc_length : ndarray (k,)
        [m], NaN without contact.
    touchdown_x : ndarray (k,)
        x of the touch-down point [m].
    nodes : ndarray of int (h,)
        Nodes sampled.
    position : ndarray (k, h, 3)
        [m].
    effective_tension, bending_moment : ndarray (k, h)
        [N], [N*m].
    """

    time: np.ndarray
    top_tension: np.ndarray
    top_position: np.ndarray
    touchdown_arc_length: np.ndarray
    touchdown_x: np.ndarray
    nodes: np.ndarray
    position: np.ndarray
    effective_tension: np.ndarray
    bending_moment: np.ndarray


@dataclass(frozen=True)
class StressHistory:
    """Stress resultants at every node over the statistics window, for fatigue.

    The bending moment vector of each hinge, ``k phi`` about ``t_{j-1} x t_j`` (OTC 5531 eq
    18; at a held end, against the end's direction), is split on two axes normal to the
    static line at the node, ``e1`` and ``e2`` with ``e1 x e2 = t`` (t the static tangent,
    top to bottom; e2 horizontal where the line is not vertical). With these the stress at
    the angle theta from e1 toward e2 is ``T_wall / A + (M_1 sin(theta) - M_2 cos(theta)) r /
    I``, the convention of :func:`riser_cli.checks.fatigue.circumferential_stress`.

    Attributes
    ----------
    time : ndarray (k,)
        [s].
    wall_tension : ndarray (k, n)
        [N].
    moment_x, moment_y : ndarray (k, n)
        Moments about e1 and e2 [N*m].
    interval : float
        Sampling interval [s].
    """

    time: np.ndarray
    wall_tension: np.ndarray
    moment_x: np.ndarray
    moment_y: np.ndarray
    interval: float

    @property
    def duration(self) -> float:
        """Time the samples cover [s] (samples times the interval)."""
        return float(self.time.size * self.interval)


def node_frames(x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Tangent t and two normals e1, e2 (``e1 x e2 = t``) at every node of the shape ``x``.

    t is the mean of the adjacent segments' directions (top to bottom); e2 = z x t normalised
    (horizontal, normal to the vertical plane of the tangent), y where the line is vertical.
    """
    seg = np.diff(x, axis=0)
    seg /= np.linalg.norm(seg, axis=1)[:, None]
    t = np.empty_like(x)
    t[1:-1] = seg[:-1] + seg[1:]
    t[0], t[-1] = seg[0], seg[-1]
    t /= np.linalg.norm(t, axis=1)[:, None]
    e2 = np.cross(np.array([0.0, 0.0, 1.0]), t)
    norm = np.linalg.norm(e2, axis=1)
    vertical = norm < 1e-9
    e2[vertical] = np.array([0.0, 1.0, 0.0])
    e2 -= np.sum(e2 * t, axis=1)[:, None] * t
    e2 /= np.linalg.norm(e2, axis=1)[:, None]
    e1 = np.cross(e2, t)
    return t, e1, e2


def moment_vectors(ev: Evaluation, end_direction) -> np.ndarray:
    """Bending moment vector at every node [N*m], shape (n, 3): ``ev.moment`` about the hinge
    axis ``t_{j-1} x t_j`` (at an end held in a direction d: ``d x t_0`` at the top,
    ``t_{n-2} x d`` at the bottom); zero where the hinge is straight."""
    tan = ev.tangent
    n = tan.shape[0] + 1
    before = np.empty((n, 3))
    after = np.empty((n, 3))
    before[1:-1], after[1:-1] = tan[:-1], tan[1:]
    top_dir, bottom_dir = end_direction
    before[0] = top_dir if top_dir is not None else tan[0]
    after[0] = tan[0]
    before[-1] = tan[-1]
    after[-1] = bottom_dir if bottom_dir is not None else tan[-1]
    axis = np.cross(before, after)
    norm = np.linalg.norm(axis, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        unit = np.where(norm[:, None] > 1e-14, axis / norm[:, None], 0.0)
    return ev.moment[:, None] * unit


@dataclass(frozen=True)
class DynamicSummary:
    """Extremes over the statistics window [window_start, window_end].

    Attributes
    ----------
    window_start, window_end : float
        [s].
    top_tension_max, top_tension_min : float
        [N].
    max_effective_tension, min_effective_tension : float
        Over nodes and time [N].
    max_bending_moment, max_bending_stress, max_von_mises_stress : float
        [N*m], [Pa], [Pa].
    max_top_angle, max_bottom_angle : float
        Inclination of the end segments from the vertical [rad].
    quasi_static_max_tension : float
        Largest effective tension of the statics at the extreme top excursions [N].
    dynamic_tension_amplification : float
        max_effective_tension / quasi_static_max_tension [-] (OTC 5531, DTA).
    steps, newton_iterations : int
        Time steps taken and Newton iterations in all.
    """

    window_start: float
    window_end: float
    top_tension_max: float
    top_tension_min: float
    max_effective_tension: float
    min_effective_tension: float
    max_bending_moment: float
    max_bending_stress: float
    max_von_mises_stress: float
    max_top_angle: float
    max_bottom_angle: float
    quasi_static_max_tension: float
    dynamic_tension_amplification: float
    steps: int
    newton_iterations: int


@dataclass(frozen=True)
class LumpedMassResult:
    """Statics and dynamics of the line.

    Attributes
    ----------
    line : LumpedLine
        The model solved.
    static : LineState
        Static equilibrium.
    static_iterations : int
        Newton iterations of the statics.
    envelope : Envelope or None
        None when ``duration`` is 0.
    history : History or None
    dynamic : DynamicSummary or None
    settings : LumpedMassSettings
    wall_time_s : float
        [s].
    warnings : tuple of Diagnostic
    wave_components : int
        Wave components of the dynamics (0 without waves or for statics alone).
    wave_cutoff_depth : float or None
        z below which the nodes skip the wave kinematics [m] (None without waves).
    stress : StressHistory or None
        Stress resultants at every node over the statistics window, when asked for
        (``stress_histories=True``: the fatigue runs).
    """

    line: LumpedLine
    static: LineState
    static_iterations: int
    envelope: Envelope | None
    history: History | None
    dynamic: DynamicSummary | None
    settings: LumpedMassSettings
    wall_time_s: float
    warnings: tuple[Diagnostic, ...] = ()
    wave_components: int = 0
    wave_cutoff_depth: float | None = None
    stress: StressHistory | None = None


# ----------------------------------------------------------------------------- helpers


def _inclination(tangent: np.ndarray) -> np.ndarray:
    """Angle of segment directions from the vertical [rad], in [0, pi/2]."""
    return np.arccos(np.clip(np.abs(tangent[..., 2]), 0.0, 1.0))


def touchdown(line: LumpedLine, x: np.ndarray) -> tuple[float, float]:
    """Arc length and x of the first sea-bed contact from the top (NaN, NaN without).

    Near the touch-down point a tensioned line lifts off the bed as ``h ~ (s_td - s)^2``, so
    the arc length comes from a linear extrapolation of sqrt(h) over the two lifted nodes above
    the first node in contact (h measured from the bed level of the resting nodes).
    """
    arrays = line.arrays
    if arrays.seabed_stiffness <= 0.0:
        return math.nan, math.nan
    z = x[:, 2]
    contact = np.nonzero(z < arrays.seabed_level)[0]
    if contact.size == 0:
        return math.nan, math.nan
    i0 = int(contact[0])
    s = line.arc_length
    if i0 < 2:
        return float(s[i0]), float(x[i0, 0])
    ref_node = min(i0 + 2, z.size - 1)
    z_ref = min(float(z[ref_node]), arrays.seabed_level)
    h1, h2 = z[i0 - 1] - z_ref, z[i0 - 2] - z_ref
    s1, s2 = s[i0 - 1], s[i0 - 2]
    if h1 > 0.0 and h2 > h1:
        r1, r2 = math.sqrt(h1), math.sqrt(h2)
        s_td = s1 + r1 * (s1 - s2) / (r2 - r1)
        s_td = min(max(s_td, s1), s[min(i0 + 1, s.size - 1)])
    else:
        s_td = float(s[i0])
    x_td = float(np.interp(s_td, s, x[:, 0]))
    return float(s_td), x_td


def _node_average(segment_values: np.ndarray) -> np.ndarray:
    out = np.empty(segment_values.shape[0] + 1)
    out[1:-1] = 0.5 * (segment_values[:-1] + segment_values[1:])
    out[0], out[-1] = segment_values[0], segment_values[-1]
    return out


def _hinge_lengths(line: LumpedLine) -> np.ndarray:
    L0 = line.arrays.unstretched_length
    out = np.empty(L0.size + 1)
    out[1:-1] = 0.5 * (L0[:-1] + L0[1:])
    out[0], out[-1] = 0.5 * L0[0], 0.5 * L0[-1]
    return out


class _StressData:
    """Per-node constants for wall tension and stresses."""

    def __init__(self, line: LumpedLine, case: Case):
        self.riser = case.riser
        self.environment = case.environment
        self.line = line
        self.hinge_length = _hinge_lengths(line)

    def state(self, x: np.ndarray, ev: Evaluation, top_force, bottom_force) -> LineState:
        line = self.line
        z = x[:, 2]
        tension = _node_average(ev.tension)
        p_in, p_out = pipe_pressures(z, self.riser, self.environment)
        wall = wall_tension(tension, p_in, p_out, line.inner_area, line.outer_area)
        st = pipe_stresses(
            wall,
            ev.moment,
            p_in,
            p_out,
            line.outer_diameter,
            line.inner_diameter,
            line.steel_area,
            line.second_moment,
        )
        incl = _inclination(ev.tangent)
        s_td, _ = touchdown(line, x)
        return LineState(
            position=x.copy(),
            effective_tension=tension,
            segment_tension=ev.tension.copy(),
            bending_moment=ev.moment.copy(),
            curvature=ev.angle / self.hinge_length,
            wall_tension=wall,
            bending_stress=st.bending,
            von_mises_stress=st.von_mises,
            angle=_node_average(incl),
            top_force=np.asarray(top_force, dtype=float),
            bottom_force=np.asarray(bottom_force, dtype=float),
            touchdown_arc_length=s_td,
        )


# ----------------------------------------------------------------------------- statics


def _line_forces(ev: Evaluation) -> tuple[np.ndarray, np.ndarray]:
    """Force of the line on its top and bottom supports in statics (minus the node balance)."""
    return ev.force[0].copy(), ev.force[-1].copy()


def solve_equilibrium(
    arrays: LineArrays,
    x0: np.ndarray,
    prescribed: np.ndarray,
    fluid_velocity: Callable[[np.ndarray], np.ndarray] | None,
    top_force: float = 0.0,
    tolerance: float = 1e-8,
    max_iterations: int = 500,
    max_step: float | None = None,
) -> tuple[np.ndarray, Evaluation, int]:
    """Static equilibrium by Newton iterations with mass-scaled damping (pseudo-transient).

    Solves F(x) = 0 on the free DOFs (the prescribed DOFs keep their values in ``x0``) with
    the analytic Jacobian. Each iteration solves ``(c M - dF/dx) dx = F`` with the nodal mass
    matrix M: c = 0 is Newton's method (with a backtracking line search on |F|); when a Newton
    step does not reduce the out-of-balance force, c grows, which turns the step into one of a
    heavily damped implicit pseudo-time integration (dynamic relaxation; step size
    ``1 / sqrt(c)``), robust through slack segments and large shape changes; c shrinks again
    after every successful step. The largest nodal move per iteration is capped at
    ``max_step``. Slack segments keep a small stiffness in the matrix only.

    Parameters
    ----------
    top_force : float
        Vertical force applied to the top node (the tensioner) [N].
    tolerance : float
        Converged when every free nodal out-of-balance force is below ``tolerance`` times the
        reference nodal load (largest segment weight) and the last move is tiny.

    Returns
    -------
    x, evaluation, iterations

    Raises
    ------
    LumpedMassError
        When it does not converge.
    """
    n = x0.shape[0]
    x = x0.copy()
    free = ~prescribed
    bm = BandedMatrix(n, arrays.reach, prescribed)
    L0 = arrays.unstretched_length
    length = float(np.sum(L0))
    max_step = max_step or 0.05 * length
    reach = arrays.reach

    def residual(xx, matrix=False):
        uf = fluid_velocity(xx) if fluid_velocity is not None else None
        ev = evaluate(
            arrays,
            xx,
            np.zeros_like(xx),
            uf,
            jacobian=False,
            friction=False,
            slack_stiffness=1e-3,
            newton=(0.0, 0.0) if matrix else None,
        )
        r = ev.force.copy()
        r[0, 2] += top_force
        r[~free] = 0.0
        return ev, r

    ev, r = residual(x, matrix=True)
    g = arrays.gravity
    seg_w = np.abs(weight_in_air_per_length(arrays) * L0)
    f_ref = max(float(np.max(seg_w)), abs(top_force) / n, 1.0)
    # the out-of-balance force cannot fall below the round-off of the stiffest spring
    extent = float(np.max(np.abs(x0))) + length
    floor = 100.0 * np.finfo(float).eps * float(np.max(arrays.axial_stiffness / L0)) * extent
    f_tol = max(tolerance * f_ref, floor)
    # pseudo-time step of a free fall over a tenth of a segment
    c_start = g / (0.1 * float(np.mean(L0)))
    c = 0.0
    for it in range(1, max_iterations + 1):
        if float(np.max(np.abs(r))) < f_tol:
            return x, ev, it - 1
        if ev.matrix is None:
            ev, r = residual(x, matrix=True)
        blocks = ev.matrix.copy()
        if c > 0.0:
            blocks[reach] += c * ev.mass
        if not bm.factor(blocks):
            c = max(10.0 * c, c_start)
            continue
        dx = bm.solve(r)
        big = float(np.max(np.linalg.norm(dx, axis=1)))
        if not np.isfinite(big):
            c = max(10.0 * c, c_start)
            continue
        if big > max_step:
            dx *= max_step / big
        size = float(np.linalg.norm(dx))
        # natural monotonicity test (Deuflhard 2004): accept a step when the simplified
        # Newton correction at the new point, with the same matrix, is smaller than the step
        # was; unlike the force residual this measure is not swamped by the axial stiffness
        accepted = False
        for alpha in (1.0, 0.5, 0.25, 0.125, 0.0625) if c == 0.0 else (1.0,):
            ev_try, r_try = residual(x + alpha * dx)
            if not np.all(np.isfinite(r_try)):
                continue
            if float(np.max(np.abs(r_try))) < f_tol:
                accepted = True
                break
            bar = float(np.linalg.norm(bm.solve(r_try)))
            limit = (1.0 - 0.25 * alpha) * alpha * size if c == 0.0 else 1.2 * size
            if bar <= limit:
                accepted = True
                break
        if accepted:
            x = x + alpha * dx
            ev, r = ev_try, r_try
            if c > 0.0:
                # lengthen the pseudo-time step after every accepted one: back to Newton
                c *= 0.5
                if c < 1e-6 * c_start:
                    c = 0.0
        else:
            # damped pseudo-transient steps (backward Euler of a mass-weighted descent flow)
            c = c_start if c == 0.0 else 4.0 * c
            if c > 1e12 * c_start:
                break
    raise LumpedMassError(
        f"the statics did not converge: largest out-of-balance force {float(np.max(np.abs(r))):.3g} N "
        f"after {max_iterations} iterations",
        hint="check that the line can hang in equilibrium (lengths, end positions, weights and "
        "sea-bed data); fewer segments or a looser static_tolerance can also help",
    )


def _blended(arrays: LineArrays, lam: float, w_mean: float) -> LineArrays:
    """The line with its weight blended from the uniform ``w_mean`` (lam 0) to the true one.

    The displaced area carries the blend (net weight ``(1 - lam) w_mean + lam w``) and point
    attachments scale with lam; masses, stiffnesses and drag are untouched, and the line's
    whole weight stays ``w_mean`` times its length at every lam when ``w_mean`` is the mean
    (:func:`~riser_cli.physics.lumped_line.line_weight` over the length).
    """
    w_lam = (1.0 - lam) * w_mean + lam * weight_per_length(arrays)
    area = displaced_for_weight(mass_in_air(arrays), w_lam, arrays)
    return replace(
        arrays,
        displaced_area=np.asarray(area),
        point_mass=lam * arrays.point_mass,
        point_volume=lam * arrays.point_volume,
    )


def solve_statics(
    arrays: LineArrays,
    x0: np.ndarray,
    prescribed: np.ndarray,
    fluid_velocity: Callable[[np.ndarray], np.ndarray] | None,
    top_force: float = 0.0,
    tolerance: float = 1e-8,
) -> tuple[np.ndarray, Evaluation, int]:
    """Static equilibrium, directly or by continuation in the weight distribution.

    First :func:`solve_equilibrium` from ``x0``. If that fails (a lazy wave far from its
    catenary start), the weight is blended from the line's mean submerged weight (for which
    the catenary start is nearly the answer; the current scaled alike) to the true weight in
    adaptive steps, each solved from the last (load continuation, as lazy-wave statics are
    usually found).
    """
    try:
        return solve_equilibrium(
            arrays, x0, prescribed, fluid_velocity, top_force, tolerance, max_iterations=60
        )
    except LumpedMassError:
        pass
    w_mean = line_weight(arrays) / float(np.sum(arrays.unstretched_length))
    lam, step, x, iterations = 0.0, 0.25, x0.copy(), 0
    first = True
    while True:
        target = 0.0 if first else min(1.0, lam + step)
        line_l = _blended(arrays, target, w_mean)

        def fluid_l(xx, scale=target):
            return None if fluid_velocity is None else scale * fluid_velocity(xx)

        try:
            x_new, ev, it = solve_equilibrium(
                line_l,
                x,
                prescribed,
                fluid_l if fluid_velocity else None,
                top_force,
                tolerance if target == 1.0 else 1e3 * tolerance,
                max_iterations=80,
            )
        except LumpedMassError:
            if first or step < 1e-3:
                raise
            step *= 0.5
            continue
        iterations += it
        x = x_new
        if target >= 1.0:
            return x, ev, iterations
        first = False
        lam = target
        step = min(2.0 * step, 1.0 - lam) if it < 20 else step


# ----------------------------------------------------------------------------- the solver


def solve_lumped_mass(
    case: Case,
    settings: LumpedMassSettings,
    kinematics: FluidKinematics | None = None,
    top_motion: TopMotion | None = None,
    progress: Progress | None = None,
    stress_histories: bool = False,
) -> LumpedMassResult:
    """Statics and dynamics of the case's line by the lumped-mass method (module docstring).

    Parameters
    ----------
    case : Case
    settings : LumpedMassSettings
    kinematics : FluidKinematics, optional
        Water velocity and acceleration at points and time for the dynamics (ramped by the
        caller); default the current and the case's waves, ramped like the top motion. With
        an ``evaluate(x, t) -> (velocity, acceleration, elevation)`` method the line is wetted
        to the returned surface elevation.
    top_motion : TopMotion, optional
        Hang-off motion (mean included, not ramped: the solver ramps it); default the case's
        harmonic or RAO vessel motion.
    progress : callable, optional
        ``progress(fraction, message)`` while stepping.
    stress_histories : bool
        Record the wall tension and the two bending moments at every node over the
        statistics window, every ``output_interval`` (:class:`StressHistory`, for fatigue).
    """
    start = time.perf_counter()
    warnings: list[Diagnostic] = []
    line = build_lumped_line(case, settings.mesh)
    for code, message, reason in line.notes:
        warnings.append(Diagnostic(code, message, reason, source=SOURCE))
    components = sea_components(case)
    base_motion, period, notes = vessel_top(case, line, components)
    warnings.extend(notes)
    if top_motion is not None:
        base_motion = top_motion
    stress = _StressData(line, case)
    prescribed = line.prescribed()
    tensioner = case.vessel.tensioner
    # a tensioner holds the operating tension, with the change of a restrained riser
    top_tension = (
        case.riser.top_tension + operating_tension_change(case.riser, case.environment)
        if line.top_mode == "tensioner"
        else 0.0
    )
    # the statics see the current (the mean of the waves' kinematics is zero)
    current = CurrentKinematics(case.environment)

    def fluid_static(x):
        return current(x, 0.0)[0]

    # --- statics (pinned ends first where the end direction is to be found)
    arrays = line.arrays
    x0 = line.initial_shape.copy()
    x0[0] = (
        line.top_position if line.top_mode == "position" else np.r_[line.top_position[:2], x0[0, 2]]
    )
    if line.bottom_fixed:
        x0[-1] = line.bottom_position
    needs_direction = any(
        k > 0.0 and d is None
        for k, d in zip(arrays.end_stiffness, arrays.end_direction, strict=True)
    )
    iterations = 0
    if needs_direction:
        pinned = replace(arrays, end_stiffness=(0.0, 0.0))
        x0, _, it0 = solve_statics(
            pinned, x0, prescribed, fluid_static, top_tension, settings.static_tolerance
        )
        iterations += it0
        t_top = (x0[1] - x0[0]) / np.linalg.norm(x0[1] - x0[0])
        t_bot = (x0[-1] - x0[-2]) / np.linalg.norm(x0[-1] - x0[-2])
        given_top, given_bot = arrays.end_direction
        dirs = (
            given_top if given_top is not None else t_top,
            given_bot if given_bot is not None else t_bot,
        )
        arrays = replace(arrays, end_direction=dirs)
        line = replace(line, arrays=arrays)
        stress.line = line
    x_static, ev_static, it1 = solve_statics(
        arrays, x0, prescribed, fluid_static, top_tension, settings.static_tolerance
    )
    iterations += it1
    top_f, bot_f = _line_forces(ev_static)
    static = stress.state(x_static, ev_static, top_f, bot_f)
    warnings += touchdown_warnings(
        case, line.arc_length, line.segment_section, x_static, ev_static.tension, SOURCE
    )
    if np.any(ev_static.tension < 0.0) and np.any(~arrays.no_compression):
        low = np.nonzero(ev_static.tension < 0.0)[0]
        warnings.append(
            Diagnostic(
                "line-compression",
                f"the static effective tension is negative on {low.size} segment(s), from "
                f"s = {line.arc_length[low.min()]:.1f} m to s = {line.arc_length[low.max() + 1]:.1f} m "
                f"(minimum {ev_static.tension.min() / 1e3:.1f} kN)",
                "This warning appears because a pipe in effective compression may buckle; check "
                "the top tension, buoyancy and layout.",
                source=SOURCE,
            )
        )

    if settings.duration <= 0.0:
        return LumpedMassResult(
            line=line,
            static=static,
            static_iterations=iterations,
            envelope=None,
            history=None,
            dynamic=None,
            settings=settings,
            wall_time_s=time.perf_counter() - start,
            warnings=tuple(warnings),
        )

    ramp = settings.ramp_duration
    if ramp is None:
        ramp = 2.0 * period if period and math.isfinite(period) else 10.0
        ramp = min(ramp, 0.5 * settings.duration)
    if ramp >= settings.duration:
        warnings.append(
            Diagnostic(
                "ramp-outlasts-run",
                f"the ramp ({ramp:g} s) is not shorter than the duration ({settings.duration:g} s): "
                "the statistics hold the last time step only",
                "This warning appears because statistics leave the build-up out; make the "
                "duration longer than ramp_duration.",
                source=SOURCE,
            )
        )
    motion = RampedTop(base_motion, line.top_position, ramp)
    kin = (
        kinematics
        if kinematics is not None
        else wave_kinematics(case, line, settings, ramp, components)
    )
    repeats = record_repeat_warning(case.environment.waves, settings.duration, SOURCE)
    if repeats is not None:
        warnings.append(repeats)
    waves = kin if isinstance(kin, WaveFieldKinematics) else None
    field = None if waves is None else waves.field
    env, hist, dyn, stress_history = _integrate(
        case,
        line,
        x_static,
        settings,
        kin,
        motion,
        ramp,
        top_tension,
        tensioner,
        stress,
        progress,
        stress_histories,
    )
    # quasi-static tension at the extreme top excursions (OTC 5531, DTA)
    qs_max = _quasi_static_max(
        line, x_static, hist, ramp, prescribed, fluid_static, top_tension, tensioner, settings
    )
    dyn = replace(
        dyn,
        quasi_static_max_tension=qs_max,
        dynamic_tension_amplification=dyn.max_effective_tension / qs_max
        if qs_max > 0
        else math.nan,
    )
    return LumpedMassResult(
        line=line,
        static=static,
        static_iterations=iterations,
        envelope=env,
        history=hist,
        dynamic=dyn,
        settings=settings,
        wall_time_s=time.perf_counter() - start,
        warnings=tuple(warnings),
        wave_components=0 if field is None else field.n_components,
        wave_cutoff_depth=None if waves is None or field is None else float(waves.cutoff),
        stress=stress_history,
    )


def _tensioner_force(top_tension: float, tensioner, stroke: float) -> float:
    """Tensioner force ``T_top - f k stroke`` (case format; ``stroke`` = the riser top's rise
    relative to the vessel, so a vessel heaving up over a still riser raises the tension, as
    in the time-domain analysis: :func:`riser_cli.physics.dynamic_model.tension_variation`)."""
    if tensioner.type == "linear":
        return top_tension - tensioner.compensator_factor * tensioner.stiffness * stroke
    return top_tension


def _quasi_static_max(
    line, x_static, hist, ramp, prescribed, fluid_static, top_tension, tensioner, settings
) -> float:
    """Largest static effective tension with the top held at its extreme excursions."""
    window = hist.time >= ramp - 1e-9
    tops = hist.top_position[window]
    if tops.shape[0] == 0:
        return float(np.max(_node_average(evaluate(line.arrays, x_static, 0 * x_static).tension)))
    candidates = []
    for axis in range(3):
        if line.top_mode == "tensioner" and axis == 2:
            continue
        values = tops[:, axis]
        if float(values.max() - values.min()) > 1e-9 * max(line.length, 1.0):
            candidates.append(tops[int(np.argmax(values))])
            candidates.append(tops[int(np.argmin(values))])
    best = 0.0
    if not candidates:
        candidates = [x_static[0]]
    force = _tensioner_force(top_tension, tensioner, 0.0) if line.top_mode == "tensioner" else 0.0
    for pos in candidates:
        # move the top from the static shape, in halved increments where a jump fails
        shift = pos - x_static[0]
        if line.top_mode == "tensioner":
            shift[2] = 0.0
        x, done, step = x_static.copy(), 0.0, 1.0
        while done < 1.0:
            trial = x.copy()
            target = min(1.0, done + step)
            trial[0] = x_static[0] + shift * target
            try:
                x_new, ev, _ = solve_equilibrium(
                    line.arrays,
                    trial,
                    prescribed,
                    fluid_static,
                    force,
                    settings.static_tolerance,
                    max_iterations=60,
                )
            except LumpedMassError:
                step *= 0.5
                if step < 1e-3:
                    raise
                continue
            x, done = x_new, target
        best = max(best, float(np.max(_node_average(ev.tension))))
    return best


def _integrate(
    case,
    line,
    x_static,
    settings,
    kin,
    motion,
    ramp,
    top_tension,
    tensioner,
    stress: _StressData,
    progress,
    stress_histories: bool = False,
):
    arrays = line.arrays
    n = line.n_nodes
    h = settings.time_step
    n_steps = max(1, int(math.ceil(settings.duration / h - 1e-9)))
    prescribed = line.prescribed()
    bm = BandedMatrix(n, arrays.reach, prescribed)
    q0 = x_static.copy()
    zeros = np.zeros_like(q0)
    stepper: Houbolt | GeneralizedAlpha
    if settings.scheme == "houbolt":
        stepper = Houbolt(h, q0)
    else:
        stepper = GeneralizedAlpha(h, settings.spectral_radius, q0, zeros, zeros)
    c_a, c_v = stepper.c_a, stepper.c_v
    top_dir0 = arrays.end_direction[0]
    clamp_top = arrays.end_stiffness[0] > 0.0 and top_dir0 is not None
    work = replace(arrays)
    mean_top = line.top_position
    L0 = arrays.unstretched_length
    t_scale = max(float(np.max(np.abs(_node_average(evaluate(arrays, q0, zeros).tension)))), 1.0)
    # converged when the last correction changes no tension by more than 1e-5 of the tension
    # scale, or the largest out-of-balance force is below 1e-5 of the largest segment weight
    # (a tension-based force tolerance would be too coarse for the lateral loads that bend
    # a riser)
    tol_x = min(1e-6 * line.length, 1e-5 * t_scale * float(np.min(L0 / arrays.axial_stiffness)))
    seg_w = weight_in_air_per_length(arrays) * L0
    r_tol = 1e-5 * max(float(np.max(seg_w)), 1.0)

    # statistics accumulators
    big = np.inf
    t_min = np.full(n, big)
    t_max = np.full(n, -big)
    m_max = np.zeros(n)
    k_max = np.zeros(n)
    vm_max = np.zeros(n)
    sb_max = np.zeros(n)
    p_min = np.full((n, 3), big)
    p_max = np.full((n, 3), -big)
    top_t = [big, -big]
    ang = [0.0, 0.0]

    out_dt = settings.output_interval or h
    every = max(1, int(round(out_dt / h)))
    hist_nodes = _history_nodes(line, settings.history_arc_lengths)
    rec_t, rec_tt, rec_tp, rec_td, rec_tx, rec_p, rec_te, rec_bm = ([] for _ in range(8))

    def record(t, state: LineState):
        rec_t.append(t)
        rec_tt.append(state.top_tension)
        rec_tp.append(state.position[0].copy())
        s_td, x_td = touchdown(line, state.position)
        rec_td.append(s_td)
        rec_tx.append(x_td)
        rec_p.append(state.position[hist_nodes].copy())
        rec_te.append(state.effective_tension[hist_nodes].copy())
        rec_bm.append(state.bending_moment[hist_nodes].copy())

    # stress histories for fatigue: the moments on fixed axes normal to the static line
    _, frame_1, frame_2 = node_frames(q0)
    fat_t: list[float] = []
    fat_wall: list[np.ndarray] = []
    fat_m1: list[np.ndarray] = []
    fat_m2: list[np.ndarray] = []

    top_f, bot_f = evaluate(arrays, q0, zeros).force[[0, -1]]
    record(0.0, stress.state(q0, evaluate(arrays, q0, zeros), top_f, bot_f))
    total_iterations = 0
    last_report = -1.0
    for step in range(1, n_steps + 1):
        t = step * h
        xp, vp, ap = motion.position(t), motion.velocity(t), motion.acceleration(t)
        q = stepper.predict()
        q[prescribed] = q0[prescribed]
        q[0, :2] = xp[:2]
        if line.top_mode == "position":
            q[0, 2] = xp[2]
        if clamp_top:
            work.end_direction = (motion.rotation(t) @ top_dir0, arrays.end_direction[1])
        if hasattr(kin, "evaluate"):
            uf, af, eta = kin.evaluate(q, t)
        else:
            uf, af = kin(q, t)
            eta = None
        if not np.any(af):
            af = None
        converged = False
        q_prev, dx_prev, norm_prev, halvings = q, None, math.inf, 0
        factored_at = -10
        for it in range(settings.max_iterations):
            v, qdd = stepper.rates(q)
            v[0, :2], qdd[0, :2] = vp[:2], ap[:2]
            if line.top_mode == "position":
                v[0, 2], qdd[0, 2] = vp[2], ap[2]
            if line.bottom_fixed:
                v[-1], qdd[-1] = 0.0, 0.0
            ev = evaluate(
                work,
                q,
                v,
                uf,
                af,
                jacobian=False,
                newton=(c_a, c_v) if it == 0 else None,
                acceleration=qdd,
                surface_elevation=eta,
            )
            total_iterations += 1
            r = ev.force - ev.inertia
            if line.top_mode == "tensioner":
                # the spring of a linear tensioner acts on the stroke between riser and vessel
                # (its stiffness is tiny beside the line's: the Newton matrix leaves it out)
                stroke = (q[0, 2] - q0[0, 2]) - (xp[2] - mean_top[2])
                r[0, 2] += _tensioner_force(top_tension, tensioner, stroke)
            r[prescribed] = 0.0
            norm = float(np.max(np.abs(r)))
            if it > 0 and norm < r_tol:
                converged = True
                break
            if dx_prev is not None and it >= 2 and norm > norm_prev and halvings < 6:
                # a contact or slack switch made the iteration cycle: halve the last step
                dx_prev = 0.5 * dx_prev
                q = q_prev + dx_prev
                halvings += 1
                factored_at = -10
                continue
            # modified Newton: the matrix of the first iteration is reused while the
            # out-of-balance force falls fast; refreshed when it stalls (a contact or slack
            # change) or after three iterations on it
            if it == 0 or norm > 0.25 * norm_prev or it - factored_at >= 3:
                if ev.matrix is None:
                    ev = evaluate(
                        work,
                        q,
                        v,
                        uf,
                        af,
                        jacobian=False,
                        newton=(c_a, c_v),
                        acceleration=qdd,
                        surface_elevation=eta,
                    )
                if ev.matrix is None:
                    raise AssertionError("evaluate(newton=...) returns the Newton matrix")
                if not bm.factor(ev.matrix):
                    raise LumpedMassError(
                        f"singular Newton matrix at t = {t:.3f} s",
                        hint="check the line's axial stiffness and masses; use fewer segments",
                    )
                factored_at = it
            # sea-bed friction: no sliding velocity carried across zero from beyond the
            # regularisation band, where Newton would cycle (limit_friction_step); a node so
            # cut lands where the friction's slope is orders of magnitude steeper, so the
            # next iteration gets a fresh matrix
            raw = bm.solve(r)
            dx = limit_friction_step(work, q, v, raw, c_v)
            if dx is not raw:
                factored_at = -10
            q_prev, dx_prev, norm_prev = q, dx, norm
            q = q + dx
            if float(np.max(np.abs(dx))) < tol_x:
                converged = True
                break
        if not converged:
            raise LumpedMassError(
                f"time step at t = {t:.3f} s did not converge in {settings.max_iterations} "
                "Newton iterations",
                hint="reduce time_step (short segments of a stiff line need small steps) or use "
                "fewer segments",
            )
        v, qdd = stepper.rates(q)
        v[0, :2], qdd[0, :2] = vp[:2], ap[:2]
        if line.top_mode == "position":
            v[0, 2], qdd[0, 2] = vp[2], ap[2]
        if line.bottom_fixed:
            v[-1], qdd[-1] = 0.0, 0.0
        stepper.commit(q, v, qdd)
        if ev.inertia is None:
            raise AssertionError("evaluate(acceleration=...) returns the inertia forces")
        # reaction of the supports: line force minus the inertia of the held node
        top_force_line = ev.force[0] - ev.inertia[0]
        bot_force_line = ev.force[-1] - ev.inertia[-1]
        state = stress.state(q, ev, top_force_line, bot_force_line)
        # statistics after the ramp (the last step at least, when the ramp outlasts the run)
        if t >= ramp - 1e-9 or step == n_steps:
            np.minimum(t_min, state.effective_tension, out=t_min)
            np.maximum(t_max, state.effective_tension, out=t_max)
            np.maximum(m_max, state.bending_moment, out=m_max)
            np.maximum(k_max, state.curvature, out=k_max)
            np.maximum(vm_max, state.von_mises_stress, out=vm_max)
            np.maximum(sb_max, state.bending_stress, out=sb_max)
            np.minimum(p_min, q, out=p_min)
            np.maximum(p_max, q, out=p_max)
            tt = state.top_tension
            top_t[0], top_t[1] = min(top_t[0], tt), max(top_t[1], tt)
            incl = _inclination(ev.tangent[[0, -1]])
            ang[0], ang[1] = max(ang[0], float(incl[0])), max(ang[1], float(incl[1]))
        if step % every == 0:
            record(t, state)
            if stress_histories and t >= ramp - 1e-9:
                moments = moment_vectors(ev, work.end_direction)
                fat_t.append(t)
                fat_wall.append(state.wall_tension.copy())
                fat_m1.append(np.sum(moments * frame_1, axis=1))
                fat_m2.append(np.sum(moments * frame_2, axis=1))
        if progress is not None:
            frac = step / n_steps
            if frac - last_report >= 0.01 or step == n_steps:
                progress(frac, f"t = {t:.1f} s")
                last_report = frac
    envelope = Envelope(
        tension_min=t_min,
        tension_max=t_max,
        moment_max=m_max,
        curvature_max=k_max,
        von_mises_max=vm_max,
        bending_stress_max=sb_max,
        position_min=p_min,
        position_max=p_max,
    )
    history = History(
        time=np.asarray(rec_t),
        top_tension=np.asarray(rec_tt),
        top_position=np.asarray(rec_tp),
        touchdown_arc_length=np.asarray(rec_td),
        touchdown_x=np.asarray(rec_tx),
        nodes=hist_nodes,
        position=np.asarray(rec_p),
        effective_tension=np.asarray(rec_te),
        bending_moment=np.asarray(rec_bm),
    )
    dyn = DynamicSummary(
        window_start=float(min(ramp, n_steps * h)),
        window_end=float(n_steps * h),
        top_tension_max=top_t[1],
        top_tension_min=top_t[0],
        max_effective_tension=float(t_max.max()),
        min_effective_tension=float(t_min.min()),
        max_bending_moment=float(m_max.max()),
        max_bending_stress=float(sb_max.max()),
        max_von_mises_stress=float(vm_max.max()),
        max_top_angle=ang[0],
        max_bottom_angle=ang[1],
        quasi_static_max_tension=math.nan,
        dynamic_tension_amplification=math.nan,
        steps=n_steps,
        newton_iterations=total_iterations,
    )
    stress_history = None
    if stress_histories:
        stress_history = StressHistory(
            time=np.asarray(fat_t),
            wall_tension=np.asarray(fat_wall).reshape(-1, n),
            moment_x=np.asarray(fat_m1).reshape(-1, n),
            moment_y=np.asarray(fat_m2).reshape(-1, n),
            interval=every * h,
        )
    return envelope, history, dyn, stress_history


def _history_nodes(line: LumpedLine, arc_lengths) -> np.ndarray:
    s = line.arc_length
    wanted = arc_lengths if arc_lengths else (0.0, 0.25 * s[-1], 0.5 * s[-1], 0.75 * s[-1], s[-1])
    nodes = sorted({int(np.argmin(np.abs(s - a))) for a in wanted})
    return np.asarray(nodes, dtype=int)
