"""The riser for transverse dynamics in two horizontal directions: matrices, tension, loads.

Moghiseh, Rahi & Riahi write the in-line and cross-flow motion of a drilling riser as two
tensioned-beam equations (their eqs 1-2; Kirk et al. 1979 eq 1)::

    (EI w'')'' - (T_e(s, t) w')' + m w_tt = F_IL(s, t)
    (EI y'')'' - (T_e(s, t) y')' + m y_tt = F_CF(s, t)

coupled only through the Morison drag on the relative velocity, whose magnitude involves both
components. This module turns a riser into the matrices of that pair of equations, discretised
along the riser by

- ``finite_element``: the shared Hermite beam-column elements (:mod:`riser_cli.physics.beam_model`;
  DOFs v and dv/ds at each node, consistent mass), or
- ``finite_difference``: the paper's finite differences (:mod:`riser_cli.numerics.finite_difference`;
  one DOF per node, lumped mass),

and provides the other physics of the time-domain analysis:

- the effective tension ``T_e(s, t) = T_static(s) + alpha(t) g(s)``
  (:func:`tension_variation`): a heave compensator or the inertia of a hanging string;
- the prescribed motion of the top (:class:`HarmonicTopMotion`, :class:`TopMotion`);
- the Morison drag, inertia and lift loads per element end (:class:`MorisonLoads`);
- Rayleigh structural damping (:func:`rayleigh_coefficients`);
- the stable step of the explicit Runge-Kutta scheme (:func:`rk4_stable_time_step`).

The same matrices serve both directions; the two directions are the two columns of every
state array (x, y).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol, TypeGuard

import numpy as np
import scipy.sparse as sp

from riser_cli.model.environment import Environment
from riser_cli.model.riser import Riser
from riser_cli.model.vessel import HarmonicMotion, RaoMotion, Vessel
from riser_cli.numerics import beam
from riser_cli.numerics import finite_difference as fd
from riser_cli.numerics.harmonic_series import HarmonicSeries
from riser_cli.numerics.morison import drag_force, inertia_force
from riser_cli.numerics.time_integration import highest_angular_frequency, rk4_stable_step
from riser_cli.numerics.waves import airy_kinematics
from riser_cli.physics.beam_model import BeamSystem, build_beam_system, support_nodes
from riser_cli.physics.current import current_velocity
from riser_cli.physics.properties import DiscreteRiser, bottom_mass_dynamic, element_properties
from riser_cli.physics.sea_state import WaveComponents
from riser_cli.physics.vessel_motion import TopMotion as ComplexTopMotion

SPATIAL_METHODS = ("finite_element", "finite_difference")


@dataclass(frozen=True)
class SpatialModel:
    """The riser discretised along its length for transverse dynamics (one plane's matrices).

    Attributes
    ----------
    method : {"finite_element", "finite_difference"}
    line : DiscreteRiser
        Mesh, per-element properties and the static tension.
    mass : scipy.sparse.csc_matrix
        Mass (consistent or lumped), bottom mass included [kg].
    stiffness : scipy.sparse.csc_matrix
        Bending + geometric stiffness of the static tension + end springs.
    bandwidth : int
        Half-bandwidth of the matrices (3 elements, 2 finite differences).
    translation_dofs : ndarray of int, shape (n_nodes,)
        DOF of the horizontal displacement of each node.
    slope_map, moment_map : scipy.sparse.csr_matrix, shape (n_nodes, n_dofs)
        Node slope dv/ds [-] and bending moment EI v'' [N*m] from the DOF vector.
    load_map : scipy.sparse.csr_matrix, shape (n_dofs, 2 n_elements)
        DOF forces from a load per length given at the start (column 2e) and end (2e + 1) of
        every element, linear between (consistent for elements, work-equivalent for FD).
    constrained, free : ndarray of int
        Prescribed DOFs (end displacements, fixed-end rotations) and the others.
    top_dof, bottom_dof : int
        Translation DOFs of the two ends.
    rotation_dofs : ndarray of int or None
        DOF of the slope of each node (finite elements; None for finite differences, whose
        slopes come from ``slope_map``).
    beam_system : BeamSystem or None
        The shared beam model the finite-element matrices come from.
    """

    method: str
    line: DiscreteRiser
    mass: sp.csc_matrix
    stiffness: sp.csc_matrix
    bandwidth: int
    translation_dofs: np.ndarray
    slope_map: sp.csr_matrix
    moment_map: sp.csr_matrix
    load_map: sp.csr_matrix
    constrained: np.ndarray
    free: np.ndarray
    top_dof: int
    bottom_dof: int
    rotation_dofs: np.ndarray | None = None
    beam_system: BeamSystem | None = None

    @property
    def n_dofs(self) -> int:
        """Number of DOFs."""
        return self.mass.shape[0]

    @property
    def n_nodes(self) -> int:
        """Number of nodes."""
        return self.line.mesh.nodes.size

    def geometric_stiffness(self, node_tension: np.ndarray) -> sp.csc_matrix:
        """Geometric stiffness of a tension [N] given at the nodes (linear between)."""
        mesh = self.line.mesh
        if self.method == "finite_difference":
            return fd.geometric_stiffness(mesh.nodes, node_tension)
        t = np.asarray(node_tension, dtype=float)
        _, kg, _ = beam.element_matrices(
            mesh.element_lengths, self.line.bending_stiffness, self.line.dynamic_mass, t[:-1], t[1:]
        )
        return beam.assemble_sparse(kg)


def _end_kind(connection: str) -> str:
    return {"pinned": "pinned", "fixed": "fixed", "flex_joint": "spring", "free": "free"}[
        connection
    ]


def build_spatial_model(
    riser: Riser, environment: Environment, line: DiscreteRiser, method: str = "finite_element"
) -> SpatialModel:
    """Matrices and output maps of the riser for ``method`` (see :class:`SpatialModel`)."""
    if method not in SPATIAL_METHODS:
        raise ValueError(f"unknown spatial method {method!r}; use one of {SPATIAL_METHODS}")
    mesh = line.mesh
    n_nodes, n_el = mesh.nodes.size, mesh.n_elements
    if method == "finite_element":
        system = build_beam_system(riser, environment, line)
        lengths = mesh.element_lengths
        dofs = beam.element_dofs(n_el)
        # moment at the nodes: EI v'' at both ends of every element, interior nodes averaged
        moment_map = beam.nodal_curvature_map(lengths, system.n_dofs, line.bending_stiffness)
        slope_map = sp.csr_matrix(
            (np.ones(n_nodes), (np.arange(n_nodes), 2 * np.arange(n_nodes) + 1)),
            shape=(n_nodes, system.n_dofs),
        )
        f_start = beam.element_load(lengths, np.ones(n_el), np.zeros(n_el))
        f_end = beam.element_load(lengths, np.zeros(n_el), np.ones(n_el))
        e = np.arange(n_el)
        load_rows = np.concatenate([dofs.ravel(), dofs.ravel()])
        load_cols = np.concatenate([np.repeat(2 * e, 4), np.repeat(2 * e + 1, 4)])
        load_vals = np.concatenate([f_start.ravel(), f_end.ravel()])
        load_map = sp.csr_matrix(
            (load_vals, (load_rows, load_cols)), shape=(system.n_dofs, 2 * n_el)
        )
        return SpatialModel(
            method=method,
            line=line,
            mass=system.mass,
            stiffness=system.stiffness,
            bandwidth=3,
            translation_dofs=2 * np.arange(n_nodes),
            slope_map=slope_map,
            moment_map=moment_map,
            load_map=load_map,
            constrained=system.constrained,
            free=system.free,
            top_dof=system.top_displacement_dof,
            bottom_dof=system.bottom_displacement_dof,
            rotation_dofs=2 * np.arange(n_nodes) + 1,
            beam_system=system,
        )
    chain = fd.build_chain(
        mesh.nodes,
        line.bending_stiffness,
        line.dynamic_mass,
        start=_end_kind(riser.top.connection),
        end=_end_kind(riser.bottom.connection),
        start_spring=riser.top.rotational_stiffness,
        end_spring=riser.bottom.rotational_stiffness,
    )
    lumped = chain.mass.copy()
    lumped[-1] += bottom_mass_dynamic(riser, environment)
    springs = np.zeros(n_nodes)
    for support, node in zip(riser.supports, support_nodes(riser, line), strict=True):
        springs[node] += support.lateral_stiffness  # rotational: no DOF here (warned)
    stiffness = (
        chain.bending_stiffness
        + fd.geometric_stiffness(mesh.nodes, line.effective_tension)
        + sp.diags(springs)
    ).tocsc()
    constrained = [
        i for i, end in ((0, riser.top), (n_nodes - 1, riser.bottom)) if end.connection != "free"
    ]
    constrained_arr = np.array(constrained, dtype=int)
    return SpatialModel(
        method=method,
        line=line,
        mass=sp.diags(lumped).tocsc(),
        stiffness=stiffness,
        bandwidth=2,
        translation_dofs=np.arange(n_nodes),
        slope_map=chain.slope,
        moment_map=chain.moment,
        load_map=fd.load_operator(mesh.nodes),
        constrained=constrained_arr,
        free=np.setdiff1d(np.arange(n_nodes), constrained_arr),
        top_dof=0,
        bottom_dof=n_nodes - 1,
    )


# --------------------------------------------------------------------------------------------
# effective tension in time


@dataclass(frozen=True)
class TensionVariation:
    """``T_e(s, t) = T_static(s) + alpha(t) g(s)``: how the effective tension changes in time.

    Attributes
    ----------
    kind : {"none", "compensator", "hanging_inertia"}
        ``compensator``: a tensioner spring at the top of a riser held at the bottom; the change
        at the top is carried down the riser unchanged (quasi-static, axially rigid riser:
        axial dynamics neglected), g = 1 and ``alpha = f k z(t)`` [N]. ``hanging_inertia``: a
        riser hanging from the vessel (free bottom) heaves with it as a rigid string; the
        tension at s carries the inertia of everything below, g(s) = mass below s [kg] and
        ``alpha = z''(t)`` [m/s^2] (axial drag and elasticity neglected).
    profile : ndarray, shape (n_nodes,)
        g(s).
    gain : float
        ``f k`` [N/m] for the compensator, 1 for the hanging string.
    """

    kind: str
    profile: np.ndarray
    gain: float = 0.0

    def factor(self, heave: float, heave_acceleration: float) -> float:
        """``alpha(t)`` from the top heave z [m] and its acceleration [m/s^2]."""
        if self.kind == "compensator":
            return self.gain * heave
        if self.kind == "hanging_inertia":
            return heave_acceleration
        return 0.0

    def factor_bound(self, heave_amplitude: float, heave_acceleration_amplitude: float) -> float:
        """Largest |alpha(t)| for a top heave of the given amplitudes."""
        return (
            abs(self.factor(heave_amplitude, heave_acceleration_amplitude))
            if self.kind != "none"
            else 0.0
        )


def mass_below(riser: Riser, environment: Environment, line: DiscreteRiser) -> np.ndarray:
    """Mass hanging below each node for vertical motion [kg]: pipe, contents, bottom mass.

    The pipe takes its tangential added mass (``tangential_added_mass_coefficient``, zero by
    default: a pipe moving along its axis drags little water with it); the bottom mass takes
    its added mass, as for transverse motion.
    """
    mesh = line.mesh
    props = element_properties(riser, environment, mesh)
    ca_t = np.array([x.tangential_added_mass_coefficient for x in riser.sections])
    tangential = ca_t[mesh.element_section] * environment.water_density * props["displaced_area"]
    per_length = (
        props["structural_mass"]
        + props["contents_mass"]
        + np.where(line.submerged, tangential, 0.0)
    )
    element_mass = per_length * mesh.element_lengths
    below = np.concatenate([np.cumsum(element_mass[::-1])[::-1], [0.0]])
    return below + bottom_mass_dynamic(riser, environment)


def tension_variation(
    riser: Riser, environment: Environment, vessel: Vessel, line: DiscreteRiser
) -> TensionVariation:
    """The time-varying part of the effective tension for the riser's ends and tensioner.

    Sign convention (case format: ``T(t) = top_tension - stiffness * heave(t)``): there
    ``heave(t)`` is the stroke of the tensioner, the vertical motion of the riser's top relative
    to the vessel, positive when the riser rises relative to the vessel. A riser held at the
    sea bed keeps its top elevation while the vessel heaves by z(t), so the stroke is -z(t) and
    ``T(t) = T_top + f k z(t)``: the tension rises when the vessel heaves up, as it does for a
    pull-type (direct-acting or wire-line) tensioner whose cylinders are drawn out.
    ``f`` is Moghiseh et al.'s compensator factor (the fraction of the stroke that reaches the
    tensioner spring; 1 by default, 0 = a perfect compensator).
    """
    n = line.mesh.nodes.size
    if riser.bottom.connection == "free":
        return TensionVariation("hanging_inertia", mass_below(riser, environment, line), 1.0)
    tensioner = vessel.tensioner
    if tensioner.type == "linear" and tensioner.stiffness > 0.0:
        gain = tensioner.compensator_factor * tensioner.stiffness
        return TensionVariation("compensator", np.ones(n), gain)
    return TensionVariation("none", np.zeros(n), 0.0)


# --------------------------------------------------------------------------------------------
# top motion


class TopMotion(Protocol):
    """Prescribed motion of the top connection about its mean position (offset excluded).

    ``motion(t)`` returns three arrays of shape (3,): displacement [m], velocity [m/s] and
    acceleration [m/s^2] along (x, y, z). An implementation may also turn the top: with an
    attribute ``turns`` true, ``rotation(t)`` gives the slope of the vessel's vertical (x, y),
    its rate and acceleration (:class:`WaveTopMotion` from RAOs with roll or pitch).
    """

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]: ...

    @property
    def amplitudes(self) -> np.ndarray:
        """Bounds of |displacement|, |velocity| and |acceleration| along x, y, z, shape (3, 3)."""
        ...

    @property
    def periods(self) -> tuple[float, ...]:
        """Periods [s] present in the motion (for default steps and ramps)."""
        ...


class TurningTopMotion(TopMotion, Protocol):
    """A :class:`TopMotion` that also turns the top (``turns`` true; see there)."""

    turns: bool

    def rotation(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]: ...


def turns_top(top: TopMotion) -> TypeGuard[TurningTopMotion]:
    """True when ``top`` turns the top connection (an attribute ``turns`` that is true)."""
    return bool(getattr(top, "turns", False))


class HarmonicTopMotion:
    """``x_j(t) = a_j cos(w t - phase_j)`` for surge, sway and heave (case ``vessel.motion``)."""

    def __init__(self, motion: HarmonicMotion, period: float):
        self.omega = 2.0 * math.pi / period
        self.period = period
        comps = (motion.surge, motion.sway, motion.heave)
        self.amplitude = np.array([c.amplitude for c in comps])
        self.phase = np.array([c.phase for c in comps])

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        arg = self.omega * t - self.phase
        cos, sin = np.cos(arg), np.sin(arg)
        w = self.omega
        return self.amplitude * cos, -w * self.amplitude * sin, -(w * w) * self.amplitude * cos

    @property
    def amplitudes(self) -> np.ndarray:
        w = self.omega
        return np.stack([self.amplitude, w * self.amplitude, w * w * self.amplitude])

    @property
    def periods(self) -> tuple[float, ...]:
        return (self.period,) if self.amplitude.any() else ()


class StillTop:
    """No motion of the top connection."""

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        z = np.zeros(3)
        return z, z, z

    @property
    def amplitudes(self) -> np.ndarray:
        return np.zeros((3, 3))

    @property
    def periods(self) -> tuple[float, ...]:
        return ()


def harmonic_top_motion(vessel: Vessel, wave_period: float | None) -> HarmonicTopMotion | StillTop:
    """The case's harmonic top motion, or :class:`StillTop` when it has none.

    Raises
    ------
    ValueError
        When the motion has no period and there is no regular wave to take it from, or when
        it is an RAO motion (not harmonic: see :class:`WaveTopMotion`).
    """
    motion = vessel.motion
    if motion is None:
        return StillTop()
    if isinstance(motion, RaoMotion):
        raise ValueError("vessel.motion from RAOs is not a harmonic top motion")
    period = motion.period if motion.period is not None else wave_period
    if period is None:
        raise ValueError("vessel.motion has no period and there is no regular wave to take it from")
    return HarmonicTopMotion(motion, period)


class WaveTopMotion:
    """Top motion in a sea of many components: ``x(t) = Re[sum_j X_j exp(i w_j t)]`` (x, y, z).

    The complex amplitudes come from the vessel's RAOs at the hang-off point in the same
    components the waves are made of (:func:`riser_cli.physics.vessel_motion.top_motion`), so
    the motion and the wave kinematics along the riser belong to one sea. Evaluated by the
    block recurrence of :class:`riser_cli.numerics.harmonic_series.HarmonicSeries` on the time
    grid (no trigonometric call per step).

    Parameters
    ----------
    motion : riser_cli.physics.vessel_motion.TopMotion
        Complex translation amplitudes (k, 3) [m] (and slopes, not used here).
    omega : ndarray, shape (k,)
        [rad/s].
    time_step : float or None
        The grid the integrator asks on [s] (None: direct evaluation).
    periods : tuple of float
        Periods to report for default ramps and steps [s].
    """

    def __init__(
        self,
        motion: ComplexTopMotion,
        omega,
        time_step: float | None = None,
        periods: tuple[float, ...] = (),
    ):
        x = np.asarray(motion.translation, dtype=complex)  # (k, 3)
        w = np.asarray(omega, dtype=float)
        slope = np.asarray(motion.slope, dtype=complex)  # (k, 2)
        rows = np.concatenate(
            [x.T, (1j * w) * x.T, -(w * w) * x.T, slope.T, (1j * w) * slope.T, -(w * w) * slope.T]
        )  # (15, k)
        self._series = HarmonicSeries(rows, w, time_step)
        #: True when the vessel's vertical turns (roll or pitch): see :meth:`rotation`.
        self.turns = bool(np.any(slope != 0.0))
        self._bounds = np.stack(
            [
                np.abs(x).sum(axis=0),
                (w[:, None] * np.abs(x)).sum(axis=0),
                (w[:, None] ** 2 * np.abs(x)).sum(axis=0),
            ]
        )
        self._periods = tuple(periods)

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        v = self._series(t)
        return v[0:3], v[3:6], v[6:9]

    def rotation(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Slope dv/ds of the vessel's vertical in x and y (``-pitch``, ``+roll``) [-], its rate
        [1/s] and acceleration [1/s^2], each of shape (2,): what a fixed top follows and a flex
        joint's spring acts against."""
        v = self._series(t)
        return v[9:11], v[11:13], v[13:15]

    @property
    def amplitudes(self) -> np.ndarray:
        """Bounds sum_j |X_j| w_j^p (p = 0, 1, 2) per axis, shape (3, 3)."""
        return self._bounds

    @property
    def periods(self) -> tuple[float, ...]:
        return self._periods if self._bounds.any() else ()


# --------------------------------------------------------------------------------------------
# hydrodynamic loads


class FluidKinematics(Protocol):
    """Unsteady fluid velocity and acceleration (waves) at some of the nodes.

    Attributes
    ----------
    nodes : ndarray of int
        Nodes the kinematics cover (others see the current only). Waves decay with depth, so
        an implementation covers the upper nodes only and stays cheap.

    ``kinematics(t)`` returns velocity and acceleration [m/s, m/s^2] at ``nodes``, each of
    shape (len(nodes), 2) along (x, y).
    """

    nodes: np.ndarray

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray]: ...


class PrecomputedKinematics:
    """:class:`FluidKinematics` from arrays sampled in time, linearly interpolated.

    Parameters
    ----------
    times : ndarray, shape (n_t,)
        Increasing sample times [s].
    nodes : ndarray of int, shape (k,)
    velocity, acceleration : ndarray, shape (n_t, k, 2)
        [m/s], [m/s^2].
    """

    def __init__(self, times, nodes, velocity, acceleration):
        self.times = np.asarray(times, dtype=float)
        self.nodes = np.asarray(nodes, dtype=int)
        self.velocity = np.asarray(velocity, dtype=float)
        self.acceleration = np.asarray(acceleration, dtype=float)
        expected = (self.times.size, self.nodes.size, 2)
        if self.velocity.shape != expected or self.acceleration.shape != expected:
            raise ValueError(f"kinematics arrays must have shape {expected}")

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        i = int(np.clip(np.searchsorted(self.times, t) - 1, 0, self.times.size - 2))
        w = (t - self.times[i]) / (self.times[i + 1] - self.times[i])
        w = min(max(w, 0.0), 1.0)
        vel = (1.0 - w) * self.velocity[i] + w * self.velocity[i + 1]
        acc = (1.0 - w) * self.acceleration[i] + w * self.acceleration[i + 1]
        return vel, acc


class WaveKinematics:
    """:class:`FluidKinematics` of Airy wave components at the upper nodes of the riser.

    The complex amplitudes of the horizontal particle velocity and acceleration at every node
    (:func:`riser_cli.numerics.waves.airy_kinematics`, linear waves, zero above MWL, evaluated
    on the vertical through ``position``: the undisplaced riser, as the frequency domain does)
    are summed in time by the block recurrence of
    :class:`riser_cli.numerics.harmonic_series.HarmonicSeries`. Only the nodes from the top
    down to the deepest node where a bound of the kinematics, ``sum_j |V_j|`` (or ``sum_j
    |A_j|``), exceeds ``tolerance`` times its largest value are covered: the waves decay as
    ``exp(k z)``, so a 3-hour run does not pay for the kinematics of the deep riser.

    Parameters
    ----------
    components : WaveComponents
        The sea (regular or random), from :func:`riser_cli.physics.sea_state.wave_components`.
    depth : float
        Water depth [m].
    elevation : ndarray, shape (n_nodes,)
        z of the nodes [m] (z up from MWL).
    position : (float, float)
        Horizontal position of the riser relative to the wave reference point [m].
    time_step : float or None
        The time grid the integrator asks on [s] (None: direct evaluation at every call).
    tolerance : float
        Relative bound below which the deeper nodes are left out [-].
    """

    def __init__(
        self,
        components: WaveComponents,
        depth: float,
        elevation,
        position=(0.0, 0.0),
        time_step: float | None = None,
        tolerance: float = 1.0e-4,
    ):
        z = np.asarray(elevation, dtype=float)
        n = z.size
        vel, acc = airy_kinematics(
            components.amplitude,
            components.omega,
            components.k,
            components.phase,
            components.heading,
            depth,
            np.full(n, position[0]),
            np.full(n, position[1]),
            z,
        )
        vel, acc = vel[..., :2], acc[..., :2]  # (n, k, 2)
        bound_v = np.abs(vel).sum(axis=(1, 2))
        bound_a = np.abs(acc).sum(axis=(1, 2))
        keep = (bound_v > tolerance * max(bound_v.max(), 0.0)) | (
            bound_a > tolerance * max(bound_a.max(), 0.0)
        )
        deepest = int(np.flatnonzero(keep).max()) if keep.any() else -1
        self.nodes = np.arange(deepest + 1)
        m = self.nodes.size
        # rows: velocity (node, direction) then acceleration (node, direction)
        rows = np.concatenate(
            [
                vel[:m].transpose(0, 2, 1).reshape(2 * m, -1),
                acc[:m].transpose(0, 2, 1).reshape(2 * m, -1),
            ]
        )
        self._omega, self._step = components.omega, time_step
        self._rows = rows
        self._series = HarmonicSeries(rows, components.omega, time_step)
        self._m = m
        self._n_force = 0
        self.force_rows: slice | None = None

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        v = self._series(t)
        m = self._m
        return v[: 2 * m].reshape(m, 2), v[2 * m : 4 * m].reshape(m, 2)

    def use_inertia_operator(self, operator) -> None:
        """Also sum the fluid-inertia forces ``operator @ acceleration`` in the recurrence.

        ``operator`` (sparse, (n_out, len(nodes))) maps the acceleration at the covered nodes
        to forces (the Morison inertia on the DOFs); being linear, the force has complex
        amplitudes of its own, so a step reads it from the block sums like the kinematics
        (:meth:`inertia_force`) instead of multiplying by the operator. Only the rows it
        reaches are kept (:attr:`force_rows`, a slice).
        """
        op = sp.csr_matrix(operator)
        m = self._m
        reached = np.flatnonzero(np.diff(op.indptr) > 0)
        if reached.size == 0:
            return
        lo, hi = int(reached.min()), int(reached.max()) + 1
        acc = self._rows[2 * m :].reshape(m, 2, -1)  # (node, direction, component)
        k = acc.shape[2]
        force = op[lo:hi] @ acc.transpose(0, 2, 1).reshape(m, 2 * k)  # (rows, k * 2)
        force = force.reshape(hi - lo, k, 2).transpose(0, 2, 1).reshape(2 * (hi - lo), k)
        self._series = HarmonicSeries(
            np.concatenate([self._rows[: 4 * m], force]), self._omega, self._step
        )
        self._n_force = hi - lo
        self.force_rows = slice(lo, hi)

    def inertia_force(self, t: float) -> np.ndarray:
        """The forces of :meth:`use_inertia_operator` at time ``t``, shape (n_rows, 2)."""
        return self._series(t)[4 * self._m :].reshape(self._n_force, 2)


@dataclass(frozen=True)
class LiftModel:
    """Vortex-shedding lift across the current: ``1/2 rho C_L D U^2 sin(2 pi f_s t)``.

    ``f_s = St U / D`` (Strouhal) at each element end unless a fixed ``frequency`` is given.
    """

    coefficient: float
    strouhal_number: float = 0.2
    frequency: float | None = None


class MorisonLoads:
    """Morison loads per length on the riser (Morison et al. 1950; DNV-RP-C205 6.2).

    ``f = 1/2 rho Cd D |u_r| u_r + rho (1 + Ca) A_b u_dot (+ lift)`` with the relative
    velocity ``u_r = U_current + u_wave - x_dot`` in the horizontal plane, both components
    together (the magnitude couples in-line and cross-flow, Moghiseh et al.), on submerged
    elements only; the structure's own added mass is in the mass matrix. The relative velocity
    is evaluated at the nodes; each element takes its own Cd, D, Ca and A_b at its two ends
    (so a node on a section boundary or at MWL loads its two elements differently), and the
    load varies linearly between the ends. The per-end coefficients are folded into sparse
    operators from node values to DOF forces (:meth:`drag_operator`, :meth:`inertia_operator`),
    so that a step evaluates ``1/2 rho |u_r| u_r`` once per node
    (:func:`riser_cli.numerics.morison.drag_force`) and applies one sparse product.

    Parameters
    ----------
    riser, environment, line
        The riser, its environment and mesh.
    """

    def __init__(self, riser: Riser, environment: Environment, line: DiscreteRiser):
        mesh = line.mesh
        n_el = mesh.n_elements
        self.density = environment.water_density
        wet = line.submerged.astype(float)
        #: node of each element end: (start of e, end of e) for e = 0, 1, ...
        self.end_nodes = np.stack([np.arange(n_el), np.arange(1, n_el + 1)], axis=1).ravel()
        ends = np.repeat(np.arange(n_el), 2)
        self.drag_coefficient = (line.drag_coefficient * wet)[ends]
        self.drag_diameter = line.drag_diameter[ends]
        displaced = element_properties(riser, environment, mesh)["displaced_area"]
        self.buoyancy_diameter = np.sqrt(4.0 * displaced / math.pi)[ends]
        self.added_mass_coefficient = line.added_mass_coefficient[ends]
        self.wet = wet[ends]
        self.current_nodes = current_velocity(environment, line.elevation)
        self.current_ends = self.current_nodes[self.end_nodes]
        self.n_nodes = mesh.nodes.size
        self._gather = sp.csr_matrix(
            (np.ones(2 * n_el), (np.arange(2 * n_el), self.end_nodes)),
            shape=(2 * n_el, self.n_nodes),
        )

    def unit_drag(
        self, relative_velocity_nodes: np.ndarray, out: np.ndarray | None = None
    ) -> np.ndarray:
        """``1/2 rho |u_r| u_r`` at the nodes [kg/m^3 m^2/s^2], shape (n_nodes, 2).

        With ``out`` (shape (n_nodes, 2)) the result is written there with no temporaries but
        one (the time domain calls this once or twice per step): the same arithmetic as
        :func:`riser_cli.numerics.morison.drag_force` (the magnitude by ``hypot``). ``out``
        must be C-ordered.
        """
        if out is None:
            return drag_force(self.density, 1.0, 1.0, relative_velocity_nodes)
        # the (n, 2) rows as complex numbers u_x + i u_y: |u| and the product by a real
        # factor without broadcasting (several times faster than the (n, 1) broadcast here)
        u = np.ascontiguousarray(relative_velocity_nodes, dtype=float).view(complex)[:, 0]
        speed = np.abs(u)
        speed *= 0.5 * self.density
        np.multiply(u, speed, out=out.view(complex)[:, 0])
        return out

    def drag_operator(self, load_map: sp.spmatrix) -> sp.csr_matrix:
        """DOF forces from :meth:`unit_drag` at the nodes: ``load_map diag(Cd D) gather``."""
        return (
            load_map @ sp.diags(self.drag_coefficient * self.drag_diameter) @ self._gather
        ).tocsr()

    def inertia_operator(self, load_map: sp.spmatrix) -> sp.csr_matrix:
        """DOF forces from the fluid acceleration at the nodes [m/s^2]: ``rho (1 + Ca) A_b``."""
        unit = inertia_force(
            self.density,
            self.added_mass_coefficient,
            self.buoyancy_diameter,
            np.ones(self.end_nodes.size),
        )
        return (load_map @ sp.diags(unit * self.wet) @ self._gather).tocsr()

    def linear_drag_coefficient(self) -> np.ndarray:
        """``1/2 rho Cd D |U|`` at each element end [N*s/m^2]: the drag's secant at rest."""
        speed = np.hypot(self.current_ends[:, 0], self.current_ends[:, 1])
        return 0.5 * self.density * self.drag_coefficient * self.drag_diameter * speed

    def lift_terms(self, lift: LiftModel) -> tuple[np.ndarray, np.ndarray]:
        """Lift amplitude vectors [N/m] (2 n_el, 2) across the current and angular frequencies [rad/s]."""
        u = self.current_ends
        speed = np.hypot(u[:, 0], u[:, 1])
        amplitude = 0.5 * self.density * lift.coefficient * self.drag_diameter * speed**2 * self.wet
        with np.errstate(invalid="ignore", divide="ignore"):
            normal = np.where(
                speed[:, None] > 0.0, np.stack([-u[:, 1], u[:, 0]], axis=1) / speed[:, None], 0.0
            )
        if lift.frequency is not None:
            omega = np.full(speed.shape, 2.0 * math.pi * lift.frequency)
        else:
            omega = 2.0 * math.pi * lift.strouhal_number * speed / self.drag_diameter
        return amplitude[:, None] * normal, omega


# --------------------------------------------------------------------------------------------
# damping and the explicit stable step


def rayleigh_coefficients(ratio: float, periods: tuple[float, ...]) -> tuple[float, float]:
    """Rayleigh ``C = a M + b K`` with ``ratio`` of critical at the given periods [s].

    Two periods: ``zeta(w) = a / (2 w) + b w / 2`` equals ``ratio`` at both (Clough & Penzien,
    Dynamics of Structures, eq 12-35). One period: stiffness-proportional only, ``b = 2 zeta / w``.
    """
    if ratio == 0.0 or not periods:
        return 0.0, 0.0
    omegas = sorted(2.0 * math.pi / p for p in periods)
    if len(omegas) == 1 or math.isclose(omegas[0], omegas[-1]):
        return 0.0, 2.0 * ratio / omegas[0]
    w1, w2 = omegas[0], omegas[-1]
    a = 2.0 * ratio * w1 * w2 / (w1 + w2)
    b = 2.0 * ratio / (w1 + w2)
    return a, b


def rk4_stable_time_step(
    model: SpatialModel,
    tension: TensionVariation,
    factor_bound: float,
    rayleigh: tuple[float, float],
) -> tuple[float, float]:
    """Largest stable RK4 step [s] and the highest angular frequency [rad/s] it comes from.

    The highest frequency is that of the free DOFs with the highest tension the run can see
    (static plus the largest variation). Rayleigh damping moves that mode's eigenvalues into
    the left half plane and so changes the RK4 limit (strong stiffness-proportional damping
    makes the real axis, not the imaginary one, set the limit); the drag's damping of that
    mode, of order ``c / (m w_max)``, is negligible and left out.
    """
    f = model.free
    k = model.stiffness
    if tension.kind != "none" and factor_bound > 0.0:
        k = k + model.geometric_stiffness(factor_bound * np.abs(tension.profile))
    kf = k[f][:, f]
    mf = model.mass[f][:, f]
    w_max = highest_angular_frequency(kf, mf, model.bandwidth)
    a, b = rayleigh
    zeta = 0.5 * (a / w_max + b * w_max) if w_max > 0 else 0.0
    return rk4_stable_step(w_max, zeta), w_max
