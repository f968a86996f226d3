"""Station envelopes of the analyses, for the design checks.

:func:`properties_envelope` turns the tension profile of the ``properties`` analysis (no
bending, no angles) into a :class:`~riser_cli.model.checks.StationEnvelope`; an analysis with a
response (static, frequency domain, time domain) builds its own with
:func:`response_envelope` from its per-station extremes.
"""

from __future__ import annotations

import numpy as np

from riser_cli.model.checks import StationEnvelope
from riser_cli.model.riser import Riser
from riser_cli.physics.properties import (
    DiscreteRiser,
    circle_area,
    tube_second_moment,
    wall_tension,
)
from riser_cli.physics.stress import pipe_stresses


def governing_elements(line: DiscreteRiser) -> np.ndarray:
    """Per node, the adjacent element with the larger outer-fibre factor ``D_o / (2 I)``.

    At a change of section the thinner wall carries the larger bending stress; the
    frequency-domain bending stress uses the same element (the larger factor of the two).
    """
    n_nodes = line.mesh.nodes.size
    n_el = line.mesh.n_elements
    below = np.minimum(np.arange(n_nodes), n_el - 1)
    above = np.maximum(np.arange(n_nodes) - 1, 0)
    d_below, _, _, i_below = line.node_tube(below)
    d_above, _, _, i_above = line.node_tube(above)
    # the local tubes at the node (a taper's, not its element mean)
    return np.where(d_above / (2.0 * i_above) > d_below / (2.0 * i_below), above, below)


def von_mises_from_extremes(
    line: DiscreteRiser, effective_tension_min, effective_tension_max, bending_moment_max
) -> np.ndarray:
    """Largest outer-fibre von Mises stress at the nodes from tension and moment extremes [Pa].

    Each node is evaluated with the sections on both sides (the larger value, as the static
    analysis reports), and with the minimum and the maximum effective tension, each combined
    with the largest bending moment (conservative where the extremes do not occur together).
    Wall tension ``T_wall = T_eff + p_i A_i - p_o A_o`` with the areas of the section
    (:func:`riser_cli.physics.stress.pipe_stresses`).
    """
    n_nodes = line.mesh.nodes.size
    n_el = line.mesh.n_elements
    p_i, p_o = line.internal_pressure, line.external_pressure
    moment = np.abs(np.asarray(bending_moment_max, dtype=float))
    worst = np.zeros(n_nodes)
    for element in (
        np.minimum(np.arange(n_nodes), n_el - 1),
        np.maximum(np.arange(n_nodes) - 1, 0),
    ):
        d_o, d_i, area, inertia = line.node_tube(element)
        a_i, a_o = circle_area(d_i), circle_area(d_o)
        for tension in (effective_tension_min, effective_tension_max):
            vm = pipe_stresses(
                wall_tension(np.asarray(tension, dtype=float), p_i, p_o, a_i, a_o),
                moment,
                p_i,
                p_o,
                d_o,
                d_i,
                area,
                inertia,
            ).von_mises
            worst = np.maximum(worst, vm)
    return worst


def bending_stress_of(env: StationEnvelope) -> np.ndarray:
    """Largest bending stress of an envelope [Pa]: its own, or ``M D_o / (2 I)`` per station."""
    if env.bending_stress_max is not None:
        return np.asarray(env.bending_stress_max, dtype=float)
    d_o, d_i = np.asarray(env.outer_diameter, float), np.asarray(env.inner_diameter, float)
    inertia = tube_second_moment(d_o, d_i)
    return np.abs(np.asarray(env.bending_moment_max, float)) * d_o / (2.0 * inertia)


def properties_envelope(line: DiscreteRiser, riser: Riser, analysis: str = "properties"):
    """Envelope of the still-water tension profile (all loads functional, no bending).

    At a node that joins two sections the envelope takes the section of
    :func:`governing_elements` (the larger ``D_o / (2 I)``, the thinner wall): its diameters,
    yield strength and modulus, and the wall tension ``T_eff + p_i A_i - p_o A_o`` with its
    areas, so that the checks and their key figures (T_lim, M_lim) describe the weaker side.
    """
    zero = np.zeros(line.mesh.nodes.size)
    el = governing_elements(line)
    e_by_section = np.array([s.youngs_modulus for s in riser.sections])
    d_o, d_i, _, _ = line.node_tube(el)
    wall = wall_tension(
        line.effective_tension,
        line.internal_pressure,
        line.external_pressure,
        circle_area(d_i),
        circle_area(d_o),
    )
    return StationEnvelope(
        analysis=analysis,
        arc_length=np.asarray(line.mesh.nodes, float),
        outer_diameter=d_o,
        inner_diameter=d_i,
        yield_strength=line.yield_strength[el],
        effective_tension_min=line.effective_tension,
        effective_tension_max=line.effective_tension,
        wall_tension_min=wall,
        wall_tension_max=wall,
        bending_moment_max=zero,
        internal_pressure=line.internal_pressure,
        external_pressure=line.external_pressure,
        functional_effective_tension=line.effective_tension,
        functional_bending_moment=zero,
        youngs_modulus=e_by_section[line.mesh.element_section][el],
        **pressure_fields(line, riser, el),
    )


def pressure_fields(line: DiscreteRiser, riser: Riser, element: np.ndarray) -> dict:
    """The load-case pressures and wall allowances of an envelope at the nodes of ``line``,
    with the sections of ``element`` per node (keyword arguments of
    :class:`~riser_cli.model.checks.StationEnvelope`)."""

    def at_nodes(values: np.ndarray | None) -> np.ndarray | None:
        return None if values is None else np.asarray(values, dtype=float)[element]

    return {
        "contents_column": line.contents_column,
        "reference_column": line.reference_column,
        "operating_pressure": riser.internal_pressure,
        "design_pressure": riser.design_pressure,
        "incidental_pressure": riser.incidental_pressure,
        "corrosion_allowance": at_nodes(line.corrosion_allowance),
        "fabrication_tolerance": line.fabrication_allowance(element),
    }


def response_envelope(
    analysis: str,
    line: DiscreteRiser,
    riser: Riser,
    *,
    effective_tension_min,
    effective_tension_max,
    bending_moment_max,
    wall_tension_min=None,
    wall_tension_max=None,
    von_mises_max=None,
    top_angle_mean=None,
    top_angle_max=None,
    bottom_angle_mean=None,
    bottom_angle_max=None,
    bending_stress_max=None,
) -> StationEnvelope:
    """Envelope of an analysis with a response, on the nodes of ``line`` (SI); sections at
    the nodes as :func:`properties_envelope`.

    The hook for the static and dynamic analyses: pass their per-node extremes (effective
    tension min and max [N], bending moment magnitude max [N*m], von Mises max [Pa] and
    bending stress max [Pa] when the analysis has them, end (flex-joint) angle mean and max
    [rad]). Wall tension defaults to the effective tension shifted by the pressure terms of
    ``line`` (``T_wall - T_eff`` is fixed by the pressures); the functional part of the
    loads is the still-water profile of ``line`` (DNV load factors), the rest environmental.
    """
    base = properties_envelope(line, riser, analysis)
    shift = base.wall_tension_min - line.effective_tension
    t_min = np.asarray(effective_tension_min, float)
    t_max = np.asarray(effective_tension_max, float)
    return StationEnvelope(
        analysis=analysis,
        arc_length=base.arc_length,
        outer_diameter=base.outer_diameter,
        inner_diameter=base.inner_diameter,
        yield_strength=base.yield_strength,
        effective_tension_min=t_min,
        effective_tension_max=t_max,
        wall_tension_min=t_min + shift if wall_tension_min is None else wall_tension_min,
        wall_tension_max=t_max + shift if wall_tension_max is None else wall_tension_max,
        bending_moment_max=np.abs(np.asarray(bending_moment_max, float)),
        internal_pressure=base.internal_pressure,
        external_pressure=base.external_pressure,
        von_mises_max=von_mises_max,
        functional_effective_tension=line.effective_tension,
        functional_bending_moment=np.zeros_like(base.arc_length),
        top_angle_mean=top_angle_mean,
        top_angle_max=top_angle_max,
        bottom_angle_mean=bottom_angle_mean,
        bottom_angle_max=bottom_angle_max,
        youngs_modulus=base.youngs_modulus,
        bending_stress_max=bending_stress_max,
        contents_column=base.contents_column,
        reference_column=base.reference_column,
        operating_pressure=base.operating_pressure,
        design_pressure=base.design_pressure,
        incidental_pressure=base.incidental_pressure,
        corrosion_allowance=base.corrosion_allowance,
        fabrication_tolerance=base.fabrication_tolerance,
    )
