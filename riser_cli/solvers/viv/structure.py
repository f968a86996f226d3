"""The riser as the VIV methods see it: FE modes on the stations and the current on them."""

from __future__ import annotations

import numpy as np

from riser_cli.model.analyses import NaturalFrequencySettings, VivSettings
from riser_cli.model.case import Case
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.environment import Current, CurrentProfile
from riser_cli.numerics.viv import trapezoid_weights
from riser_cli.physics.current import current_speed
from riser_cli.physics.properties import section_drag_coefficient
from riser_cli.solvers.natural_frequency import solve_natural_frequency
from riser_cli.solvers.viv.results import VivStructure


def viv_structure(case: Case, settings: VivSettings) -> tuple[VivStructure, list[Diagnostic]]:
    """FE modes (the natural-frequency analysis' ``fe`` method on the VIV mesh) and the
    per-station properties every VIV method uses.

    The mode shapes are those of the still riser under its static effective tension (the
    vertical beam model of :mod:`riser_cli.solvers.natural_frequency`): cross-flow and in-line
    modes are the same for a riser of circular section.
    """
    nf = solve_natural_frequency(
        case, NaturalFrequencySettings(mesh=settings.mesh, methods=("fe",), modes=settings.modes)
    )
    warnings = list(nf.warnings)
    shapes = nf.shapes
    if shapes is None:  # pragma: no cover - fe always gives shapes unless it buckled
        raise ValueError("the finite-element modes gave no shapes")
    fe = nf.result("fe")
    if fe.skipped:
        raise ValueError(fe.skipped)
    line = nf.line
    mesh = line.mesh
    n = mesh.nodes.size
    node_element = np.minimum(np.arange(n), mesh.n_elements - 1)
    section_of = mesh.element_section[node_element]
    sections = case.riser.sections
    tables: list[tuple[tuple[float, float], ...]] = [settings.lift_table]
    index = np.zeros(n, dtype=int)
    factor = np.ones(n)
    for j, section in enumerate(sections):
        at = section_of == j
        if section.lift_table is not None:
            if section.lift_table not in tables:
                tables.append(section.lift_table)
            index[at] = tables.index(section.lift_table)
        if section.strakes is not None:
            c = section.strakes.coverage
            factor[at] = 1.0 - c + c * section.strakes.lift_factor
    wet = line.elevation < 0.0
    d_o, d_i, _, _ = line.node_tube(node_element)  # the local tube (a taper's, not its mean)
    structure = VivStructure(
        line=line,
        arc_length=mesh.nodes.copy(),
        elevation=line.elevation.copy(),
        weights=trapezoid_weights(mesh.nodes),
        wet=wet,
        diameter=line.drag_diameter[node_element],
        strength_diameter=d_o,
        wall_thickness=0.5 * (d_o - d_i),
        youngs_modulus=np.array([s.youngs_modulus for s in sections])[section_of],
        mass=line.dynamic_mass[node_element],
        lift_factor=factor,
        lift_tables=tuple(tables),
        lift_index=index,
        drag_coefficient=np.array([section_drag_coefficient(s) for s in sections])[section_of],
        frequencies=np.asarray(shapes.omega) / (2.0 * np.pi),
        shapes=np.asarray(shapes.displacement),
        curvatures=np.asarray(shapes.curvature),
        water_density=case.environment.water_density,
    )
    return structure, warnings


def _current(case: Case, profile: CurrentProfile | None) -> Current | None:
    own = case.environment.current
    if profile is None:
        return own
    return Current(heading=own.heading if own is not None else 0.0, profile=profile)


def surface_speed(case: Case, profile: CurrentProfile | None = None) -> float:
    """Speed of the case's current (or of ``profile``) at the mean water level [m/s] (0
    without a current)."""
    env = case.environment
    return float(current_speed(_current(case, profile), env.water_depth, np.array([0.0]))[0])


def station_speed(
    case: Case, structure: VivStructure, scale: float, profile: CurrentProfile | None = None
) -> np.ndarray:
    """Current speed at the stations [m/s]: the case's profile (or ``profile``) times
    ``scale``, 0 in air.

    The whole horizontal speed is taken normal to the riser (near-vertical riser, as the beam
    model of the modes assumes); a heading that turns with depth changes the plane of the
    motion, not its speed.
    """
    env = case.environment
    speed = current_speed(_current(case, profile), env.water_depth, structure.elevation) * scale
    return np.where(structure.wet, speed, 0.0)


def scale_for(case: Case, surface: float, profile: CurrentProfile | None = None) -> float:
    """Factor that brings the case's profile (or ``profile``) to surface speed ``surface``
    [m/s]."""
    own = surface_speed(case, profile)
    if own <= 0.0:
        raise ValueError(
            "the case's current has no speed at the surface, so it cannot be scaled to a "
            "surface speed: give scale factors instead"
        )
    return surface / own
