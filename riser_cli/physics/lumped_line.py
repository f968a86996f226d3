"""The riser or mooring line as a 3-D lumped-mass model (van den Boom et al., OTC 5531, 1987).

Turns a :class:`~riser_cli.model.case.Case` into the arrays of
:class:`riser_cli.numerics.lumped_mass.LineArrays`, plus what the solver needs around them: the
arc length of the nodes, the end positions and how the top is held, the initial shape and the
per-node pipe data for stresses. It also defines the two inputs through which the environment
drives the line:

- :class:`FluidKinematics`: water velocity and acceleration at node positions and a time:
  :class:`CurrentKinematics` (statics) and :class:`WaveKinematics` (current plus the Airy
  kinematics of the sea state's components, a regular wave, a spectrum or the Fourier
  components of a wave record, built up over the ramp; :func:`wave_kinematics`);
- :class:`TopMotion`: position, velocity and acceleration of the hang-off point and the
  vessel's rotation in time: :class:`VesselTop`, the harmonic motion or the 6-DOF RAO motion at
  the hang-off lever arm (:mod:`riser_cli.physics.vessel_motion`), mean offset included.

Wave reference point: the wave phases are measured from the vessel's RAO origin at its mean
position, ``top - hang_off`` in the horizontal (the top itself for a harmonic motion or no
motion). That is the convention of the frequency-domain analysis (kinematics at the hang-off
point's horizontal position relative to the RAO origin), so that the same seed gives the same
sea, in phase with the same vessel motion, in both analyses.

Section properties come from :func:`riser_cli.physics.properties.section_properties` (the one
place they are computed); the lumped model adds only what is specific to it.

Conventions: node 0 is the top (s = 0), node n-1 the bottom (s = L); z is up, z = 0 at MWL.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Literal, Protocol, runtime_checkable

import numpy as np

from riser_cli.model.analyses import LumpedMassSettings, MeshSettings
from riser_cli.model.case import Case
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.environment import Environment
from riser_cli.model.riser import EndConnection, Riser
from riser_cli.model.vessel import HarmonicMotion, RaoMotion, Vessel
from riser_cli.numerics.catenary import HangOff, solve_catenary, solve_hang_off
from riser_cli.numerics.waves import AiryField
from riser_cli.physics.current import current_velocity
from riser_cli.physics.mesh import MAX_ELEMENTS, Mesh, MeshTooLargeError, SizeField
from riser_cli.physics.properties import (
    Fluid,
    circle_area,
    drag_amplification_at,
    element_properties,
    free_axial_strain,
    section_at,
    section_drag_coefficient,
    section_properties,
    series_axial_stiffness,
    submerged_line_weight,
    submerged_weight,
    temperature_change,
    tube_area,
    tube_second_moment,
)
from riser_cli.physics.sea_state import WaveComponents, wave_components
from riser_cli.physics.stroke import vessel_set_down
from riser_cli.physics.vessel_motion import component_raos, top_motion

if TYPE_CHECKING:
    # the kernel imports scipy; this module is also loaded to validate a case (the top-tension
    # estimate), so the kernel is imported where the line is built
    from riser_cli.numerics.lumped_mass import LineArrays

#: Segments when the case gives no mesh.
DEFAULT_SEGMENTS = 100


# ----------------------------------------------------------------------------- inputs


class FluidKinematics(Protocol):
    """Water particle kinematics at given points and time.

    ``kinematics(x, t)`` with x of shape (n, 3) [m] and t [s] returns the velocity and the
    acceleration, each (n, 3) [m/s], [m/s^2]; zero above the water surface.
    """

    def __call__(self, x: np.ndarray, t: float) -> tuple[np.ndarray, np.ndarray]: ...


@runtime_checkable
class WaveFieldKinematics(FluidKinematics, Protocol):
    """Fluid kinematics with waves from an :class:`AiryField` (:class:`WaveKinematics`, or a
    wrapper of it that passes its ``field`` and ``cutoff`` on).

    ``field`` is None without waves; ``cutoff`` is the z below which the nodes skip the waves
    [m]; ``evaluate(x, t)`` also returns the wave elevation over the nodes (or None).
    """

    field: AiryField | None
    cutoff: float

    def evaluate(
        self, x: np.ndarray, t: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]: ...


@dataclass(frozen=True)
class CurrentKinematics:
    """Steady current with heading and profile (:func:`riser_cli.physics.current.current_velocity`)."""

    environment: Environment

    def __call__(self, x: np.ndarray, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Current velocity at the points (no vertical component, no acceleration)."""
        out = np.zeros((x.shape[0], 3))
        if self.environment.current is not None:
            out[:, :2] = current_velocity(self.environment, x[:, 2])
        return out, np.zeros_like(out)


class TopMotion(Protocol):
    """Motion of the hang-off point in time (mean position included).

    ``rotation(t)`` is the 3x3 rotation of the vessel from its mean attitude; a clamped top
    turns its fictitious end element with it (OTC 5531, clamped ends).
    """

    def position(self, t: float) -> np.ndarray: ...

    def velocity(self, t: float) -> np.ndarray: ...

    def acceleration(self, t: float) -> np.ndarray: ...

    def rotation(self, t: float) -> np.ndarray: ...


@dataclass(frozen=True)
class FixedTop:
    """A top held at its mean position."""

    mean: np.ndarray

    def position(self, t: float) -> np.ndarray:
        """[m]."""
        return np.array(self.mean, dtype=float)

    def velocity(self, t: float) -> np.ndarray:
        """[m/s]."""
        return np.zeros(3)

    def acceleration(self, t: float) -> np.ndarray:
        """[m/s^2]."""
        return np.zeros(3)

    def rotation(self, t: float) -> np.ndarray:
        """Identity."""
        return np.eye(3)


@dataclass(frozen=True)
class HarmonicTop:
    """Harmonic translation ``mean + A cos(w t - phase)`` per axis (model.vessel.HarmonicMotion).

    Attributes
    ----------
    mean : ndarray (3,)
        Mean position [m].
    amplitude, phase : ndarray (3,)
        Single amplitudes [m] and phase lags [rad] of x, y, z.
    omega : float
        Angular frequency [rad/s].
    """

    mean: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray
    omega: float

    def position(self, t: float) -> np.ndarray:
        """[m]."""
        return self.mean + self.amplitude * np.cos(self.omega * t - self.phase)

    def velocity(self, t: float) -> np.ndarray:
        """[m/s]."""
        return -self.omega * self.amplitude * np.sin(self.omega * t - self.phase)

    def acceleration(self, t: float) -> np.ndarray:
        """[m/s^2]."""
        return -(self.omega**2) * self.amplitude * np.cos(self.omega * t - self.phase)

    def rotation(self, t: float) -> np.ndarray:
        """Identity (translations only)."""
        return np.eye(3)


def smooth_ramp(t: float, duration: float) -> tuple[float, float, float]:
    """Quintic smooth step r(t) and its first two derivatives over [0, duration].

    ``r = 10 tau^3 - 15 tau^4 + 6 tau^5`` with tau = t / duration: r, r' and r'' vanish at both
    ends, so a ramped motion starts from rest without a jump in acceleration.
    """
    if duration <= 0.0 or t >= duration:
        return 1.0, 0.0, 0.0
    if t <= 0.0:
        return 0.0, 0.0, 0.0
    tau = t / duration
    r = tau**3 * (10.0 - 15.0 * tau + 6.0 * tau**2)
    r1 = 30.0 * tau**2 * (1.0 - tau) ** 2 / duration
    r2 = 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) / duration**2
    return r, r1, r2


@dataclass(frozen=True)
class RampedTop:
    """``mean + r(t) (base(t) - mean)``: a motion that builds up smoothly over ``ramp`` [s]."""

    base: TopMotion
    mean: np.ndarray
    ramp: float

    def position(self, t: float) -> np.ndarray:
        """[m]."""
        r, _, _ = smooth_ramp(t, self.ramp)
        return self.mean + r * (self.base.position(t) - self.mean)

    def velocity(self, t: float) -> np.ndarray:
        """[m/s]."""
        r, r1, _ = smooth_ramp(t, self.ramp)
        return r1 * (self.base.position(t) - self.mean) + r * self.base.velocity(t)

    def acceleration(self, t: float) -> np.ndarray:
        """[m/s^2]."""
        r, r1, r2 = smooth_ramp(t, self.ramp)
        dyn = self.base.position(t) - self.mean
        return r2 * dyn + 2.0 * r1 * self.base.velocity(t) + r * self.base.acceleration(t)

    def rotation(self, t: float) -> np.ndarray:
        """Rotation of the base motion, its rotation vector ramped when the base has one."""
        vector = getattr(self.base, "rotation_vector", None)
        if vector is None:
            return self.base.rotation(t)
        r, _, _ = smooth_ramp(t, self.ramp)
        return rotation_matrix(r * vector(t))


def rotation_matrix(vector: np.ndarray) -> np.ndarray:
    """Rotation matrix of a rotation vector theta [rad] (Rodrigues' formula).

    For small angles it is ``I + [theta]x``, the linear rigid-body rotation of the RAO lever
    arm (:func:`riser_cli.physics.vessel_motion.point_motion`); unlike that it stays orthogonal,
    so a clamped end direction keeps unit length.
    """
    theta = np.asarray(vector, dtype=float)
    angle = float(np.linalg.norm(theta))
    if angle < 1e-12:
        return np.eye(3)
    k = theta / angle
    cross = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(angle) * cross + (1.0 - math.cos(angle)) * (cross @ cross)


@dataclass(frozen=True)
class VesselTop:
    """Harmonic motion of the hang-off point: a sum of components ``Re[X exp(i w t)]``.

    Built by :func:`vessel_top` from the vessel's harmonic motion or its 6-DOF RAOs at the
    hang-off lever arm (:func:`riser_cli.physics.vessel_motion.top_motion`, the function the
    frequency-domain analysis uses).

    Attributes
    ----------
    mean : ndarray (3,)
        Mean position of the hang-off point [m] (offset included).
    omega : ndarray (m,)
        [rad/s].
    translation : ndarray, complex (m, 3)
        Complex amplitudes of the hang-off point's displacement [m].
    rotation_amplitude : ndarray, complex (m, 3)
        Complex amplitudes of roll, pitch and yaw [rad] (zero for a harmonic motion).
    """

    mean: np.ndarray
    omega: np.ndarray
    translation: np.ndarray
    rotation_amplitude: np.ndarray

    def _phasor(self, t: float) -> np.ndarray:
        return np.exp(1j * self.omega * t)

    def position(self, t: float) -> np.ndarray:
        """[m]."""
        return self.mean + np.real(self._phasor(t) @ self.translation)

    def velocity(self, t: float) -> np.ndarray:
        """[m/s]."""
        return np.real((1j * self.omega * self._phasor(t)) @ self.translation)

    def acceleration(self, t: float) -> np.ndarray:
        """[m/s^2]."""
        return np.real((-(self.omega**2) * self._phasor(t)) @ self.translation)

    def rotation_vector(self, t: float) -> np.ndarray:
        """(roll, pitch, yaw) [rad] at t."""
        return np.real(self._phasor(t) @ self.rotation_amplitude)

    def rotation(self, t: float) -> np.ndarray:
        """3x3 rotation of the vessel from its mean attitude."""
        return rotation_matrix(self.rotation_vector(t))


@dataclass(frozen=True)
class WaveKinematics:
    """Current plus linear-wave kinematics at the nodes, the waves built up over a ramp.

    The waves are those of :func:`riser_cli.physics.sea_state.wave_components` (the same
    components, phases and seed as the frequency-domain analysis), evaluated by
    :class:`riser_cli.numerics.waves.AiryField` with its kinematic stretching. Points below
    ``cutoff`` (where every component has decayed below 1e-3 of its bound at MWL) get the
    current alone, so that only the nodes near the surface cost anything. During the ramp the
    wave amplitudes are multiplied by r(t) (:func:`smooth_ramp`) and the acceleration gains
    ``r'(t) u``, the time derivative of the ramped velocity.

    ``evaluate(x, t)`` also returns the wave elevation over the nodes (zero below the cut-off
    and with ``stretching: none``), for wetting the line to the instantaneous surface.
    """

    environment: Environment
    field: AiryField | None
    ramp: float
    cutoff: float = 0.0

    def evaluate(self, x: np.ndarray, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """Velocity (n, 3) [m/s], acceleration (n, 3) [m/s^2], elevation (n,) [m] or None."""
        velocity, acceleration = CurrentKinematics(self.environment)(x, t)
        if self.field is None:
            return velocity, acceleration, None
        r, r1, _ = smooth_ramp(t, self.ramp)
        eta = np.zeros(x.shape[0]) if self.field.stretching != "none" else None
        if r <= 0.0:
            return velocity, acceleration, eta
        near = x[:, 2] > self.cutoff
        # the neighbours of the near-surface nodes too: a segment's surface is its nodes' mean
        near[:-1] |= near[1:]
        near[1:] |= near[:-1]
        if not near.any():
            return velocity, acceleration, eta
        u, a, elevation = self.field.evaluate(x[near], t, r)
        velocity[near] += u
        acceleration[near] += a + (r1 / r) * u
        if eta is not None:
            eta[near] = elevation
        return velocity, acceleration, eta

    def __call__(self, x: np.ndarray, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Velocity and acceleration (the :class:`FluidKinematics` protocol)."""
        u, a, _ = self.evaluate(x, t)
        return u, a


# ----------------------------------------------------------------------------- the line


@dataclass(frozen=True)
class LumpedLine:
    """The line ready for the lumped-mass solver.

    Attributes
    ----------
    arrays : LineArrays
        Numerical model (kernel input).
    arc_length : ndarray (n,)
        Unstretched arc length of the nodes from the top [m].
    segment_section : ndarray of int (n - 1,)
        Section index of each segment.
    node_section : ndarray of int (n,)
        Section index of each node (the segment below it; the bottom node the one above).
    top_position, bottom_position : ndarray (3,)
        Mean end positions [m] (vessel offset included at the top).
    top_mode : {"position", "tensioner"}
        ``position``: the top node follows the hang-off point; ``tensioner``: it follows it
        horizontally and carries the tensioner force vertically.
    bottom_fixed : bool
        The bottom node is held (every connection but ``free``).
    top_connection, bottom_connection : str
        End connection types.
    initial_shape : ndarray (n, 3)
        Starting guess of the static shape [m].
    outer_diameter, inner_diameter, steel_area, second_moment, inner_area, outer_area : ndarray
        Pipe wall data per node for stresses [m], [m^2], [m^4].
    yield_strength : ndarray (n,)
        [Pa], NaN where the section has none.
    notes : tuple of str
        Modelling choices worth a warning (text, reason).
    top_angle : float or None
        The hang-off angle the case gave (``riser.top.angle``) [rad], for which the case layer
        placed the anchor.
    """

    arrays: LineArrays
    arc_length: np.ndarray
    segment_section: np.ndarray
    node_section: np.ndarray
    top_position: np.ndarray
    bottom_position: np.ndarray
    top_mode: Literal["position", "tensioner"]
    bottom_fixed: bool
    top_connection: str
    bottom_connection: str
    initial_shape: np.ndarray
    outer_diameter: np.ndarray
    inner_diameter: np.ndarray
    steel_area: np.ndarray
    second_moment: np.ndarray
    inner_area: np.ndarray
    outer_area: np.ndarray
    yield_strength: np.ndarray
    notes: tuple[tuple[str, str, str], ...] = field(default_factory=tuple)
    top_angle: float | None = None

    @property
    def n_nodes(self) -> int:
        """Number of nodes."""
        return int(self.arc_length.size)

    @property
    def length(self) -> float:
        """Unstretched length [m]."""
        return float(self.arc_length[-1])

    def prescribed(self) -> np.ndarray:
        """(n, 3) mask of held DOFs."""
        mask = np.zeros((self.n_nodes, 3), dtype=bool)
        mask[0, :2] = True
        mask[0, 2] = self.top_mode == "position"
        if self.bottom_fixed:
            mask[-1] = True
        return mask


def lumped_nodes(
    riser: Riser,
    settings: MeshSettings,
    breaks: list[float],
    default_segments: int = DEFAULT_SEGMENTS,
) -> np.ndarray:
    """Node arc lengths: section ends and ``breaks`` are nodes; segments shared by length.

    ``settings.elements`` is the total segment count (at least one per interval, the rest in
    proportion to length, largest remainder); ``settings.element_length`` a target length.
    With ``settings.refinements`` the segments are graded as the beam meshes are
    (:class:`riser_cli.physics.mesh.SizeField`: the refinement's length inside each stretch,
    growing by ``growth`` per segment away from it up to the base length, which is
    ``element_length`` or the line length over ``elements``), so that a touch-down zone can be
    fine and the rest coarse.

    Raises
    ------
    MeshTooLargeError
        When more than :data:`riser_cli.physics.mesh.MAX_ELEMENTS` segments would be made.
    """
    total = riser.length
    points = sorted({0.0, total, *riser.section_ends, *(b for b in breaks if 0.0 < b < total)})
    cuts = [points[0]]
    for p in points[1:]:
        if p - cuts[-1] > 1e-9 * max(total, 1.0):
            cuts.append(p)
    cuts[-1] = total
    lengths = np.diff(cuts)
    field = SizeField.of(riser, settings, default_segments) if settings.refinements else None
    if field is not None:
        ca, cb = field.integral([0.0, total])
        if not float(cb - ca) <= MAX_ELEMENTS:  # NaN included
            raise MeshTooLargeError(
                f"the refined line would have more segments than the limit of {MAX_ELEMENTS:,}"
            )
        counts = np.array([field.count(a, b) for a, b in zip(cuts[:-1], cuts[1:], strict=True)])
    elif settings.element_length is not None:
        counts = np.maximum(1, np.ceil(lengths / settings.element_length - 1e-9)).astype(int)
    else:
        target = max(settings.elements or default_segments, lengths.size)
        exact = lengths / total * target
        counts = np.maximum(1, np.floor(exact).astype(int))
        while counts.sum() < target:
            counts[np.argmax(exact - counts)] += 1
        while counts.sum() > target:
            candidates = np.nonzero(counts > 1)[0]
            counts[candidates[np.argmin((exact - counts)[candidates])]] -= 1
    if counts.sum() > MAX_ELEMENTS:
        raise MeshTooLargeError(
            f"the line would have {int(counts.sum()):,} segments, more than the limit of "
            f"{MAX_ELEMENTS:,}"
        )
    pieces = [np.array([0.0])]
    for a, b, c in zip(cuts[:-1], cuts[1:], counts, strict=True):
        if field is None:
            pieces.append(np.linspace(a, b, int(c) + 1)[1:])
        else:
            pieces.append(field.nodes(a, b, int(c))[1:])
    nodes = np.concatenate(pieces)
    nodes[-1] = total
    return nodes


def end_positions(case: Case) -> tuple[np.ndarray, np.ndarray]:
    """Mean top and bottom positions [m]: given positions, else the near-vertical layout.

    The vessel's mean offset moves the top along ``offset_heading``; a TLP's set-down at that
    offset (:func:`riser_cli.physics.stroke.tlp_set_down`) lowers it.
    """
    return _end_positions(case.riser, case.vessel)


def _end_positions(riser: Riser, vessel: Vessel) -> tuple[np.ndarray, np.ndarray]:
    offset = vessel.offset * np.array(
        [math.cos(vessel.offset_heading), math.sin(vessel.offset_heading), 0.0]
    )
    top = (
        np.array(riser.top.position, dtype=float)
        if riser.top.position is not None
        else np.array([0.0, 0.0, riser.top.elevation])
    )
    bottom = (
        np.array(riser.bottom.position, dtype=float)
        if riser.bottom.position is not None
        else np.array([0.0, 0.0, riser.bottom.elevation])
    )
    # a TLP moves on its tendons: the hang-off point sinks as it moves off
    offset[2] = -vessel_set_down(vessel)
    return top + offset, bottom


def _end_hinge(end: EndConnection, ei: float, l0: float) -> tuple[float, str | None]:
    """Hinge stiffness of an end [N*m/rad] and a note when a table is linearised.

    Clamped: the fictitious element of zero length held in the end's direction gives
    k = 2 EI / L0 (OTC 5531 eq 18 with l_{j-1} = 0); a flex joint of stiffness k_f acts in
    series with that half segment: k = 1 / (1/k_f + L0/(2 EI)).
    """
    if ei <= 0.0:
        return 0.0, None
    half = l0 / (2.0 * ei)
    if end.connection == "fixed":
        return 1.0 / half, None
    if end.connection == "flex_joint":
        note = None
        k_f = end.rotational_stiffness
        if end.moment_angle:
            rows = [(a, m) for a, m in end.moment_angle if a > 0.0]
            if rows:
                k_f = rows[0][1] / rows[0][0]
                note = "flex-joint moment_angle table linearised to its first secant"
        if k_f <= 0.0:
            return 0.0, note
        return 1.0 / (1.0 / k_f + half), note
    return 0.0, None


def build_lumped_line(case: Case, mesh: MeshSettings) -> LumpedLine:
    """The lumped-mass model of the case's riser (module docstring)."""
    from riser_cli.numerics.lumped_mass import LineArrays

    riser, env = case.riser, case.environment
    rho, g = env.water_density, env.gravity
    breaks: list[float] = []
    for a in riser.attachments:
        for value in (a.arc_length, a.start, a.end):
            if value is not None:
                breaks.append(value)
    breaks += [x.arc_length for x in riser.supports]  # a node at each lateral support
    top, bottom = end_positions(case)
    if riser.top.position is None and riser.bottom.position is None:
        # a near-vertical riser crosses MWL at s = top elevation: put a node there
        if 0.0 < riser.top.elevation < riser.length:
            breaks.append(riser.top.elevation)
    s = lumped_nodes(riser, mesh, breaks)
    n = s.size
    L0 = np.diff(s)
    mid = 0.5 * (s[:-1] + s[1:])
    ends = np.asarray(riser.section_ends)
    seg_sec = np.clip(np.searchsorted(ends, mid, side="right") - 1, 0, len(riser.sections) - 1)
    # per segment: a taper's exact segment means (physics.properties.element_properties)
    props = element_properties(riser, env, Mesh(nodes=s, element_section=seg_sec))

    def per_seg(values) -> np.ndarray:
        return np.asarray(values, dtype=float)[seg_sec]

    # a line whose top is a position (not a tensioner force): the wall's free thermal growth
    # lengthens the segments, and the statics between the fixed ends find the tension it
    # makes (a tensioner's top gets the change in its force instead, properties.py)
    growth = np.ones(L0.size)
    d_temp = temperature_change(riser, env)
    if d_temp != 0.0 and (riser.top.position is not None or riser.bottom.connection == "free"):
        growth = 1.0 + per_seg([free_axial_strain(sec, env, d_temp) for sec in riser.sections])

    secs = riser.sections
    ei = props["bending_stiffness"]
    ea = props["axial_stiffness"]
    area = props["displaced_area"]
    mass = props["structural_mass"].copy()
    contents = props["contents_mass"]
    drag_d = props["drag_diameter"]
    cdn = (
        per_seg([section_drag_coefficient(sec) for sec in secs])
        * drag_amplification_at(riser, mid)
        * drag_d
    )
    cdt = per_seg([sec.tangential_drag_coefficient for sec in secs]) * drag_d
    can = per_seg([sec.added_mass_coefficient for sec in secs]) * area
    cat = per_seg([sec.tangential_added_mass_coefficient for sec in secs]) * area
    ba = per_seg([sec.axial_damping for sec in secs])
    no_compression = ei <= 0.0

    point_mass = np.zeros(n)
    point_volume = np.zeros(n)
    point_ca = np.zeros(n)
    point_cda = np.zeros(n)
    t_node, t_anchor, t_k, t_len = [], [], [], []
    for a in riser.attachments:
        if a.type == "tether":
            j = int(np.argmin(np.abs(s - a.arc_length)))
            t_node.append(j)
            t_anchor.append(np.asarray(a.anchor, dtype=float))
            t_k.append(a.stiffness)
            t_len.append(a.length)
        elif a.start is not None and a.end is not None:  # a.distributed
            inside = (mid > a.start) & (mid < a.end)
            span = a.end - a.start
            mass = mass + inside * a.mass / span
            area = area + inside * a.volume / span
            can = can + inside * a.added_mass_coefficient * a.volume / span
            cdn = cdn + inside * a.drag_area / span
        else:
            j = int(np.argmin(np.abs(s - a.arc_length)))
            point_mass[j] += a.mass
            point_volume[j] += a.volume
            # volume-weighted added-mass coefficient where several share a node
            total = point_volume[j]
            if total > 0.0:
                point_ca[j] = (
                    point_ca[j] * (total - a.volume) + a.added_mass_coefficient * a.volume
                ) / total
            point_cda[j] += a.drag_area
    bm = riser.bottom_mass
    if bm.mass > 0.0 or bm.volume > 0.0:
        total = point_volume[-1] + bm.volume
        if total > 0.0:
            point_ca[-1] = (
                point_ca[-1] * point_volume[-1] + bm.added_mass_coefficient * bm.volume
            ) / total
        point_mass[-1] += bm.mass
        point_volume[-1] += bm.volume

    # hinges between segments (OTC 5531 eq 18)
    hinge = np.zeros(n)
    both = (ei[:-1] > 0.0) & (ei[1:] > 0.0)
    with np.errstate(divide="ignore"):
        compliance = L0[:-1] / (2.0 * ei[:-1]) + L0[1:] / (2.0 * ei[1:])
    hinge[1:-1] = np.where(both, 1.0 / np.where(both, compliance, 1.0), 0.0)
    notes = []
    k_top, note_top = _end_hinge(riser.top, ei[0], L0[0])
    k_bot, note_bot = _end_hinge(riser.bottom, ei[-1], L0[-1])
    for where, note in (("top", note_top), ("bottom", note_bot)):
        if note:
            notes.append(
                (
                    "flex-joint-table-linearised",
                    f"the {where} {note} by the lumped-mass analysis",
                    "This warning appears because the lumped-mass hinge is linear; give "
                    "rotational_stiffness for the stiffness you mean.",
                )
            )
    rotational = [x.name for x in riser.supports if x.rotational_stiffness > 0.0]
    if rotational:
        notes.append(
            (
                "support-rotation-left-out",
                f"the lumped-mass line leaves out the rotational stiffness of "
                f"{', '.join(rotational)}; their lateral springs are in",
                "This warning appears because the lumped-mass supports act on the nodes' "
                "positions only; the beam analyses (static fe, dynamics) take the rotational "
                "spring.",
            )
        )
    vertical = riser.top.position is None and riser.bottom.position is None
    down = np.array([0.0, 0.0, -1.0])
    directions = (down if vertical else None, down if vertical else None)

    if np.any(growth != 1.0):
        # the grown segments carry the same mass, contents and displaced volume as before
        L0 = L0 * growth
        mass, contents, area = mass / growth, contents / growth, area / growth
        can, cat = can / growth, cat / growth
    sb = env.seabed
    arrays = LineArrays(
        unstretched_length=L0,
        axial_stiffness=ea,
        axial_damping=ba,
        no_compression=no_compression,
        hinge_stiffness=hinge,
        mass_per_length=mass,
        contents_mass_per_length=contents,
        displaced_area=area,
        normal_drag=cdn,
        tangential_drag=cdt,
        normal_added_area=can,
        tangential_added_area=cat,
        point_mass=point_mass,
        point_volume=point_volume,
        point_added_mass_coefficient=point_ca,
        point_drag_area=point_cda,
        water_density=rho,
        gravity=g,
        seabed_level=-env.water_depth,
        seabed_stiffness=sb.stiffness,
        seabed_damping=sb.damping,
        lateral_friction=sb.friction,
        axial_friction=sb.friction if sb.axial_friction is None else sb.axial_friction,
        friction_velocity=sb.friction_velocity,
        surface_level=0.0,
        contents_level=riser.contents_surface_elevation,
        end_stiffness=(k_top, k_bot),
        end_direction=directions,
        tether_node=np.asarray(t_node, dtype=int),
        tether_anchor=np.asarray(t_anchor, dtype=float).reshape(-1, 3),
        tether_stiffness=np.asarray(t_k, dtype=float),
        tether_length=np.asarray(t_len, dtype=float),
        support_node=np.array(
            [int(np.argmin(np.abs(s - x.arc_length))) for x in riser.supports], dtype=int
        ),
        # the support's axis: the vertical x = y = 0 of the undisplaced riser, fixed to the
        # earth as in the beam model (the beam's v is measured from it)
        support_axis=np.zeros((len(riser.supports), 2)),
        support_stiffness=np.array([x.lateral_stiffness for x in riser.supports], dtype=float),
        support_gap=np.array([x.gap for x in riser.supports], dtype=float),
    )
    node_sec = np.concatenate([seg_sec, seg_sec[-1:]])
    section_top = np.asarray(riser.section_ends)[node_sec]
    local = [section_at(secs[k], float(x)) for k, x in zip(node_sec, s - section_top, strict=True)]

    def per_node(values) -> np.ndarray:
        return np.asarray(values, dtype=float)[node_sec]

    def node_tube(name: str) -> np.ndarray:
        # the local tube at each node (a taper's varies along it)
        return np.array([getattr(x, name) for x in local], dtype=float)

    shape = initial_shape(arrays, s, top, bottom, env)
    top_mode: Literal["position", "tensioner"] = (
        "tensioner"
        if riser.top.position is None and riser.bottom.connection != "free"
        else "position"
    )
    return LumpedLine(
        arrays=arrays,
        arc_length=s,
        segment_section=seg_sec,
        node_section=node_sec,
        top_position=top,
        bottom_position=bottom,
        top_mode=top_mode,
        bottom_fixed=riser.bottom.connection != "free",
        top_connection=riser.top.connection,
        bottom_connection=riser.bottom.connection,
        initial_shape=shape,
        outer_diameter=node_tube("outer_diameter"),
        inner_diameter=node_tube("inner_diameter"),
        steel_area=np.asarray(tube_area(node_tube("outer_diameter"), node_tube("inner_diameter"))),
        second_moment=np.asarray(
            tube_second_moment(node_tube("outer_diameter"), node_tube("inner_diameter"))
        ),
        inner_area=np.asarray(circle_area(node_tube("inner_diameter"))),
        outer_area=np.asarray(circle_area(node_tube("outer_diameter"))),
        yield_strength=per_node(
            [sec.yield_strength if sec.yield_strength is not None else np.nan for sec in secs]
        ),
        notes=tuple(notes),
        top_angle=riser.top.angle,
    )


def estimated_top_tension(riser: Riser, environment: Environment, vessel: Vessel) -> float:
    """Top tension of a line between two end positions by the elastic catenary of its mean
    submerged weight and harmonic-mean EA [N] (a first estimate; the lumped-mass statics
    find the true value). Falls back to the line's weight when no catenary fits."""
    top, bottom = _end_positions(riser, vessel)
    props = [section_properties(sec, riser.contents_density, environment) for sec in riser.sections]
    lengths = np.array([sec.length for sec in riser.sections])
    weight = submerged_line_weight(riser, environment)
    total = float(lengths.sum())
    ea = series_axial_stiffness(lengths, np.array([p.axial_stiffness for p in props]))
    upper, lower = (top, bottom) if top[2] >= bottom[2] else (bottom, top)
    span = float(np.hypot(*(upper[:2] - lower[:2])))
    height = float(upper[2] - lower[2])
    w = weight / total
    if w > 0.0 and span > 1e-6 * total:
        on_bed = lower[2] <= -environment.water_depth + 1e-3 * environment.water_depth
        for seabed in (on_bed, False):
            try:
                return solve_catenary(span, height, total, w, ea, seabed=seabed).fairlead_tension
            except ValueError:
                continue
    return max(abs(weight), 1.0)


def hang_off_catenary(riser: Riser, environment: Environment, angle: float) -> HangOff:
    """The catenary of the riser hanging at ``angle`` from the vertical from its top
    (``riser.top.elevation``) onto the sea bed: horizontal tension, top tension, layback and
    touch-down point (:func:`riser_cli.numerics.catenary.solve_hang_off`, each section a
    uniform elastic segment of its effective weight and EA, the length above MWL, taken as
    ``z_top / cos(angle)``, at its weight in air).

    Raises
    ------
    ValueError
        When no catenary fits (a section lighter than water, a line too short to reach the
        sea bed at that angle).
    """
    props = [section_properties(sec, riser.contents_density, environment) for sec in riser.sections]
    in_air = max(riser.top.elevation, 0.0) / math.cos(angle)
    lengths, weights, stiffnesses = [], [], []
    start = 0.0
    for sec, p in zip(riser.sections, props, strict=True):
        end = start + sec.length
        dry = min(max(in_air - start, 0.0), sec.length)
        for piece, w in (
            (dry, p.effective_weight_in_air),
            (sec.length - dry, p.effective_weight_submerged),
        ):
            if piece > 0.0:
                lengths.append(piece)
                weights.append(w)
                stiffnesses.append(p.axial_stiffness)
        start = end
    height = riser.top.elevation + environment.water_depth
    return solve_hang_off(angle, height, lengths, weights, stiffnesses)


def mass_in_air(line: LineArrays) -> np.ndarray:
    """Mass per length of each segment in air [kg/m]: pipe, contents and distributed
    attachments (``m_s + rho_c A_i`` of :func:`riser_cli.physics.properties.section_properties`
    plus the attachments; no added mass)."""
    return line.mass_per_length + line.contents_mass_per_length


def weight_per_length(line: LineArrays, environment: Fluid | None = None) -> np.ndarray:
    """Effective weight per length of each segment, as if submerged [N/m]: pipe, contents and
    distributed attachments (:func:`riser_cli.physics.properties.submerged_weight`).

    ``environment`` gives the water density and gravity; default the line's own (the arrays
    keep those they were built with)."""
    fluid = line if environment is None else environment
    return np.asarray(submerged_weight(mass_in_air(line), line.displaced_area, fluid))


def weight_in_air_per_length(line: LineArrays, environment: Fluid | None = None) -> np.ndarray:
    """Weight per length of each segment in air [N/m] (no buoyancy): the reference load of the
    solver's force tolerances (:func:`riser_cli.physics.properties.submerged_weight` with
    nothing displaced)."""
    fluid = line if environment is None else environment
    return np.asarray(submerged_weight(mass_in_air(line), 0.0, fluid))


def line_weight(line: LineArrays, environment: Fluid | None = None) -> float:
    """Effective weight of the whole line as if submerged [N]: the segments
    (:func:`weight_per_length`) and the point masses (attachments and bottom mass); the
    lumped model's :func:`riser_cli.physics.properties.submerged_line_weight`.

    ``environment`` gives the water density and gravity; default the line's own."""
    fluid = line if environment is None else environment
    segments = np.sum(weight_per_length(line, fluid) * line.unstretched_length)
    points = np.sum(submerged_weight(line.point_mass, line.point_volume, fluid))
    return float(segments + points)


def initial_shape(
    line: LineArrays, s: np.ndarray, top: np.ndarray, bottom: np.ndarray, env: Environment
) -> np.ndarray:
    """Starting guess of the static shape (n, 3) [m].

    A straight line between the ends when the line is not longer than their distance (a
    near-vertical riser); otherwise the elastic catenary (:mod:`riser_cli.numerics.catenary`)
    of the line's mean submerged weight in the vertical plane through the ends, resting on the
    sea bed when the lower end lies on it. The statics start from it and find the true shape.
    """
    length = float(s[-1])
    frac = s / length
    chord = float(np.linalg.norm(top - bottom))
    straight = top[None, :] + frac[:, None] * (bottom - top)[None, :]
    if length <= chord * (1.0 + 1e-6):
        return straight
    L0 = line.unstretched_length
    w_mean = line_weight(line, env) / length
    ea = series_axial_stiffness(L0, line.axial_stiffness)
    upper_is_top = top[2] >= bottom[2]
    upper, lower = (top, bottom) if upper_is_top else (bottom, top)
    horizontal = upper[:2] - lower[:2]
    span = float(np.linalg.norm(horizontal))
    height = float(upper[2] - lower[2])
    on_bed = lower[2] <= line.seabed_level + 1e-3 * max(env.water_depth, 1.0)
    if span < 1e-6 * length:
        return straight
    h_dir = np.r_[horizontal / span, 0.0]
    w_use = w_mean if w_mean > 0.0 else max(abs(w_mean), 1.0)
    try:
        sol = solve_catenary(span, height, length, w_use, ea, seabed=on_bed)
    except ValueError:
        try:
            sol = solve_catenary(span, height, length, w_use, ea, seabed=False)
        except ValueError:
            return straight
    s_from_lower = length - s if upper_is_top else s
    xs, zs, _ = sol.profile(s_from_lower)
    # the elastic profile ends within round-off of the upper end: scale it onto the ends
    xs = xs * span / max(float(sol.profile(np.array([length]))[0][0]), 1e-12)
    shape = lower[None, :] + xs[:, None] * h_dir[None, :]
    shape[:, 2] = lower[2] + zs
    return shape


# ----------------------------------------------------------------------------- environment inputs

_SOURCE = "lumped_mass"


def wave_origin(case: Case, line: LumpedLine) -> np.ndarray:
    """Horizontal position [m] of the wave reference point: the vessel's RAO origin at its
    mean position (``top - hang_off``), or the mean top without RAOs (module docstring)."""
    origin = np.array(line.top_position[:2], dtype=float)
    motion = case.vessel.motion
    if isinstance(motion, RaoMotion):
        origin -= np.asarray(motion.hang_off[:2], dtype=float)
    return origin


def sea_components(case: Case) -> WaveComponents | None:
    """The case's wave components (:func:`riser_cli.physics.sea_state.wave_components`)."""
    waves = case.environment.waves
    return None if waves is None else wave_components(waves, case.environment)


def wave_kinematics(
    case: Case,
    line: LumpedLine,
    settings: LumpedMassSettings,
    ramp: float,
    components: WaveComponents | None,
) -> WaveKinematics:
    """Current plus the waves' kinematics for the dynamics (:class:`WaveKinematics`)."""
    env = case.environment
    if components is None or components.omega.size == 0:
        return WaveKinematics(env, None, ramp)
    field = AiryField(
        components.amplitude,
        components.omega,
        components.k,
        components.phase,
        components.heading,
        env.water_depth,
        origin=wave_origin(case, line),
        stretching=settings.stretching,
    )
    return WaveKinematics(env, field, ramp, field.cutoff_depth())


def vessel_top(
    case: Case, line: LumpedLine, components: WaveComponents | None
) -> tuple[TopMotion, float | None, list[Diagnostic]]:
    """The motion of the hang-off point, its period [s] (None without one) and warnings.

    Harmonic motion: at ``vessel.motion.period`` (default the waves' period). RAO motion: the
    6-DOF RAOs at the wave components and the hang-off lever arm
    (:func:`riser_cli.physics.vessel_motion.top_motion` for the translation,
    :func:`~riser_cli.physics.vessel_motion.component_raos` for the rotations). The mean top
    position (offset included) is the mean.
    """
    notes: list[Diagnostic] = []
    motion = case.vessel.motion
    waves = case.environment.waves
    mean = np.array(line.top_position, dtype=float)
    wave_period = waves.period if waves is not None else None
    if motion is None:
        return FixedTop(mean), wave_period, notes
    if isinstance(motion, HarmonicMotion):
        period = motion.period if motion.period is not None else wave_period
        if period is None or not math.isfinite(period):
            notes.append(
                Diagnostic(
                    "motion-without-period",
                    "vessel.motion has no period and the case has no waves; the top is held fixed",
                    "This warning appears because a harmonic motion needs a period: give "
                    "vessel.motion.period.",
                    source=_SOURCE,
                )
            )
            return FixedTop(mean), wave_period, notes
        omega = np.array([2.0 * math.pi / period])
        top = top_motion(case.vessel, None, omega)
        return VesselTop(mean, omega, top.translation, np.zeros((1, 3), complex)), period, notes
    assert isinstance(motion, RaoMotion)
    if components is None or components.omega.size == 0:
        notes.append(
            Diagnostic(
                "rao-without-waves",
                "the vessel motion is given by RAOs but there are no waves, so the top does not move",
                "This warning appears because RAOs scale with the wave amplitude; add waves.",
                source=_SOURCE,
            )
        )
        return FixedTop(mean), wave_period, notes
    omega = components.omega
    top = top_motion(case.vessel, components, omega)
    rigid = component_raos(motion.raos, omega, components.heading)
    rotation = rigid[:, 3:6] * components.elevation[:, None]
    return VesselTop(mean, omega, top.translation, rotation), wave_period, notes
