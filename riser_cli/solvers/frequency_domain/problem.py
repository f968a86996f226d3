"""What the frequency-domain methods share: frequencies, top motion, wave kinematics, Morison data.

A :class:`DynamicProblem` holds the discretised riser, the beam matrices at the mean tension,
and per node and per wave component the complex amplitudes of the fluid velocity and
acceleration and of the top connection's motion. The methods (``fe``, ``kirk``) turn a
linearised drag into a response; :mod:`.linearisation` iterates the drag.
"""

from __future__ import annotations

import math
import threading
from collections import OrderedDict
from dataclasses import dataclass, fields, replace

import numpy as np

from riser_cli.model.analyses import FrequencyDomainSettings
from riser_cli.model.case import Case
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.vessel import HarmonicMotion, RaoMotion
from riser_cli.numerics.waves import airy_kinematics
from riser_cli.physics.beam_model import BeamSystem, build_beam_system, support_warnings
from riser_cli.physics.current import current_velocity
from riser_cli.physics.mesh import Mesh, build_mesh
from riser_cli.physics.mesh_rules import mesh_warnings, resolve_mesh_settings
from riser_cli.physics.properties import (
    DiscreteRiser,
    bottom_mass_dynamic,
    discretise,
    element_properties,
)
from riser_cli.physics.sea_state import (
    WaveComponents,
    record_spectrum,
    record_spectrum_warning,
    wave_components,
)
from riser_cli.physics.vessel_motion import TopMotion, top_motion

#: Elements when the case gives no mesh.
DEFAULT_ELEMENTS = 200


class FrequencyDomainError(ValueError):
    """The frequency-domain analysis cannot run on this case (with a hint for the user)."""

    def __init__(self, message: str, hint: str = ""):
        super().__init__(message)
        self.hint = hint


@dataclass(frozen=True)
class DynamicProblem:
    """Inputs of a frequency-domain solve (SI; n nodes, k wave components).

    Attributes
    ----------
    line : DiscreteRiser
    system : BeamSystem
        Plane beam matrices at the mean effective tension (the same in x and y).
    omega : ndarray, shape (k,)
        Angular frequencies [rad/s].
    components : WaveComponents or None
        The waves (None: still water, harmonic top motion only).
    regular : bool
        One harmonic (regular wave or harmonic motion) rather than a random sea.
    top : TopMotion
        Top connection motion per component.
    fluid_velocity, fluid_acceleration : ndarray, complex, shape (n, k, 2)
        Horizontal wave particle kinematics at the nodes [m/s], [m/s^2] (zero above MWL).
    current : ndarray, shape (n, 2)
        Current velocity at the nodes [m/s].
    drag_coefficient : ndarray, shape (n_elements,)
        ``c0 = 1/2 rho Cd D`` [kg/m^2] (0 above MWL or with drag off).
    inertia_coefficient : ndarray, shape (n_elements,)
        ``rho (1 + Ca) pi/4 D_b^2`` [kg/m] (0 above MWL): Froude-Krylov plus added mass.
    axial_mass_below : ndarray, shape (n,)
        Mass moving axially with the top below each node [kg] (hanging risers).
    in_line : ndarray, shape (2,)
        Unit vector of the main direction of excitation (for per-mode damping ratios).
    tension : ndarray, shape (n,)
        Mean effective tension at the nodes the matrices are built with [N].
    top_rotational_stiffness, bottom_rotational_stiffness : float
        Flex-joint springs at the ends [N*m/rad] (0 unless the end is a flex joint).
    """

    line: DiscreteRiser
    system: BeamSystem
    omega: np.ndarray
    components: WaveComponents | None
    regular: bool
    top: TopMotion
    fluid_velocity: np.ndarray
    fluid_acceleration: np.ndarray
    current: np.ndarray
    drag_coefficient: np.ndarray
    inertia_coefficient: np.ndarray
    axial_mass_below: np.ndarray
    in_line: np.ndarray
    tension: np.ndarray
    top_rotational_stiffness: float = 0.0
    bottom_rotational_stiffness: float = 0.0

    @property
    def nodes(self) -> np.ndarray:
        """Arc length of the nodes [m]."""
        return self.line.mesh.nodes

    @property
    def has_drag(self) -> bool:
        """True when any element carries drag."""
        return bool(np.any(self.drag_coefficient > 0.0))

    def rigid_body_estimate(self) -> np.ndarray:
        """Displacement (n, k, 2) of a rigid riser pivoting about its bottom, for a first guess."""
        s = self.nodes
        if self.system.bottom_displacement_dof in self.system.constrained:
            shape = 1.0 - s / s[-1]
        else:
            shape = np.ones_like(s)
        return shape[:, None, None] * self.top.translation[None, :, :2]


def _frequencies(case: Case) -> tuple[np.ndarray, WaveComponents | None]:
    waves = case.environment.waves
    motion = case.vessel.motion
    if waves is None:
        if isinstance(motion, HarmonicMotion):
            if motion.period is None:
                raise FrequencyDomainError(
                    "vessel.motion has no period and there is no regular wave to take it from",
                    "set vessel.motion.period",
                )
            return np.array([2.0 * math.pi / motion.period]), None
        raise FrequencyDomainError(
            "nothing excites the riser: there are no waves and no harmonic vessel motion",
            "add environment.waves or a vessel.motion of type harmonic",
        )
    if waves.type == "record":
        # one realisation of a sea: the frequency domain takes its spectrum estimate (Welch)
        waves = record_spectrum(waves)
    components = wave_components(waves, case.environment)
    if isinstance(motion, HarmonicMotion):
        if not waves.is_regular:
            raise FrequencyDomainError(
                "a harmonic vessel motion cannot go with an irregular sea",
                "give the vessel motion as RAOs (vessel.motion.type: rao)",
            )
        if motion.period is not None and not math.isclose(
            motion.period, waves.period, rel_tol=1e-9
        ):
            raise FrequencyDomainError(
                f"the harmonic vessel motion period {motion.period:g} s differs from the regular "
                f"wave period {waves.period:g} s; a frequency-domain analysis has one frequency",
                "make the periods equal, or remove vessel.motion.period",
            )
    return components.omega, components


def _spring(end) -> float:
    return end.rotational_stiffness if end.connection == "flex_joint" else 0.0


def _in_line(top: TopMotion, case: Case) -> np.ndarray:
    cov = np.real(np.einsum("ka,kb->ab", top.translation[:, :2], top.translation[:, :2].conj()))
    lam, vec = np.linalg.eigh(cov)
    if lam[-1] > 0.0:
        e = vec[:, -1]
    elif case.environment.waves is not None:
        e = np.array(
            [math.cos(case.environment.waves.heading), math.sin(case.environment.waves.heading)]
        )
    elif case.environment.current is not None:
        e = np.array(
            [math.cos(case.environment.current.heading), math.sin(case.environment.current.heading)]
        )
    else:
        e = np.array([1.0, 0.0])
    # a sign convention that does not depend on round-off: largest component positive
    return e if e[np.argmax(np.abs(e))] >= 0 else -e


#: Discretised risers kept for reuse (a Monte Carlo batch runs one riser many times).
CACHE_SIZE = 4
_DISCRETISED: OrderedDict = OrderedDict()
_LOCK = threading.Lock()


def discretised_riser(
    case: Case, settings: FrequencyDomainSettings, node_tension: np.ndarray | None = None
) -> tuple[Mesh, DiscreteRiser, BeamSystem]:
    """Mesh, discretised riser and beam matrices of a case, memoised.

    They depend on the riser, the water (density, depth, gravity) and the mesh settings only,
    not on the waves, the current or the vessel, so the samples of a Monte Carlo batch share
    them: the last :data:`CACHE_SIZE` are kept (keyed on those frozen inputs; the same inputs
    give the same arrays, so the answers are those of a fresh build). A given ``node_tension``
    bypasses the cache.
    """
    riser = case.riser
    # the automatic mesh depends on the waves (wave zone), so the key holds the resolved one
    mesh_settings = resolve_mesh_settings(case, settings.mesh, DEFAULT_ELEMENTS)
    env = replace(case.environment, waves=None, current=None)
    if node_tension is None:
        key = (riser, env, mesh_settings)
        with _LOCK:
            hit = _DISCRETISED.get(key)
            if hit is not None:
                _DISCRETISED.move_to_end(key)
                return hit
    mesh = build_mesh(riser, mesh_settings)
    line = discretise(riser, case.environment, mesh)
    system = build_beam_system(riser, case.environment, line, node_tension=node_tension)
    if node_tension is None:
        # shared between calls: read-only, so no caller can change another's arrays
        for holder in (mesh, line, system):
            for f in fields(holder):
                value = getattr(holder, f.name)
                if isinstance(value, np.ndarray):
                    value.setflags(write=False)
        with _LOCK:
            _DISCRETISED[key] = (mesh, line, system)
            while len(_DISCRETISED) > CACHE_SIZE:
                _DISCRETISED.popitem(last=False)
    return mesh, line, system


def build_problem(
    case: Case, settings: FrequencyDomainSettings, node_tension: np.ndarray | None = None
) -> tuple[DynamicProblem, list[Diagnostic]]:
    """Discretise the riser and evaluate the excitation of a frequency-domain analysis.

    Parameters
    ----------
    node_tension : ndarray, optional
        Mean effective tension at the nodes [N] (from a static analysis); default the
        tension profile of the straight riser.
    """
    riser, env = case.riser, case.environment
    warnings: list[Diagnostic] = []
    mesh, line, system = discretised_riser(case, settings, node_tension)
    warnings += mesh_warnings(case, mesh, "frequency_domain")
    warnings += support_warnings(riser, "frequency_domain")
    omega, components = _frequencies(case)
    if env.waves is not None and env.waves.type == "record":
        warnings.append(record_spectrum_warning(env.waves, "frequency_domain"))
    motion = top_motion(case.vessel, components, omega)
    z = line.elevation
    n = z.size
    if components is not None:
        x = np.full(n, motion.position[0])
        y = np.full(n, motion.position[1])
        vel, acc = airy_kinematics(
            components.amplitude,
            components.omega,
            components.k,
            components.phase,
            components.heading,
            env.water_depth,
            x,
            y,
            z,
        )
        fluid_velocity, fluid_acceleration = vel[..., :2], acc[..., :2]
    else:
        fluid_velocity = np.zeros((n, omega.size, 2), complex)
        fluid_acceleration = np.zeros_like(fluid_velocity)
    wet = line.submerged
    rho = env.water_density
    sections = riser.sections
    sec = mesh.element_section
    props = element_properties(riser, env, mesh)
    displaced = props["displaced_area"]  # pi/4 D_b^2
    c0 = 0.5 * rho * line.drag_coefficient * line.drag_diameter
    c0 = np.where(wet & settings.drag, c0, 0.0)
    ci = np.where(wet, rho * (1.0 + line.added_mass_coefficient) * displaced, 0.0)
    # axial mass (pipe, contents, tangential added mass; bottom mass with its added mass)
    axial = props["dynamic_mass_in_air"] + np.where(
        wet,
        np.array([s.tangential_added_mass_coefficient for s in sections])[sec] * rho * displaced,
        0.0,
    )
    tip = bottom_mass_dynamic(riser, case.environment)
    segment = axial * mesh.element_lengths
    below = tip + np.concatenate((np.cumsum(segment[::-1])[::-1], [0.0]))
    if isinstance(case.vessel.motion, RaoMotion) and components is None:
        warnings.append(
            Diagnostic(
                "rao-without-waves",
                "the vessel motion is given by RAOs but there are no waves, so the top does not move",
                "This warning appears because RAOs scale with the wave amplitude; add waves.",
                source="frequency_domain",
            )
        )
    if riser.top.moment_angle or riser.bottom.moment_angle:
        warnings.append(
            Diagnostic(
                "flex-joint-linearised",
                "a flex joint has a nonlinear moment_angle law; the frequency-domain analysis uses "
                "its linear rotational_stiffness",
                "This warning appears because a frequency-domain analysis is linear; check the "
                "angles against the nonlinear law, or use the time domain.",
                source="frequency_domain",
            )
        )
    problem = DynamicProblem(
        line=line,
        system=system,
        omega=omega,
        components=components,
        regular=components is None or components.regular,
        top=motion,
        fluid_velocity=fluid_velocity,
        fluid_acceleration=fluid_acceleration,
        current=current_velocity(env, z),
        drag_coefficient=c0,
        inertia_coefficient=ci,
        axial_mass_below=below,
        in_line=_in_line(motion, case),
        tension=line.effective_tension if node_tension is None else np.asarray(node_tension, float),
        top_rotational_stiffness=_spring(riser.top),
        bottom_rotational_stiffness=_spring(riser.bottom),
    )
    return problem, warnings


def dynamic_tension(case: Case, problem: DynamicProblem) -> tuple[np.ndarray, str]:
    """Dynamic effective tension (n, k) [N] from heave, with the model used (quasi-static axial).

    The beam-column model has no axial dynamics, so the riser is taken axially rigid:

    - bottom end held (pinned, fixed, flex joint): the riser does not move axially; a constant
      tensioner keeps the tension constant, a linear one changes it by ``+f k_t Z`` all along
      the riser (case format ``T(t) = top_tension - k_t heave(t)`` with ``heave`` the stroke,
      the riser's rise relative to the vessel, ``-Z`` here; Moghiseh et al.'s compensator
      factor f; the time-domain analysis uses the same law);
    - free bottom end (hanging riser): the riser moves up and down with the top, and the tension
      at s changes by the inertia of what hangs below, ``-w^2 Z M_below(s)``.
    """
    heave = problem.top.translation[:, 2]  # (k,)
    n = problem.nodes.size
    if case.riser.bottom.connection == "free":
        return (
            -(problem.omega**2 * heave)[None, :] * problem.axial_mass_below[:, None],
            "hanging riser moving axially as a rigid body with the top (inertia of the mass below)",
        )
    tensioner = case.vessel.tensioner
    if tensioner.type == "linear":
        return (
            np.broadcast_to(
                tensioner.compensator_factor * tensioner.stiffness * heave[None, :],
                (n, heave.size),
            ).copy(),
            f"linear tensioner, +f k_t Z (vessel heave Z) with k_t = "
            f"{tensioner.stiffness / 1e3:.4g} kN/m, f = {tensioner.compensator_factor:g}",
        )
    return np.zeros((n, heave.size), complex), "constant-tension tensioner: no dynamic tension"
