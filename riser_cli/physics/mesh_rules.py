"""Automatic default meshes and the cheap estimates that say a mesh is too coarse.

The bending moment of a tensioned riser changes fastest in boundary layers of length

    l_b = sqrt(EI / T_e)

(the bending length of a tensioned beam: the homogeneous solutions of EI v'''' - T v'' = q
decay as exp(-s / l_b); Bernitsas, Kokarakis & Imron 1985; Sparks 2007, ch. 4):

- at an end that resists rotation (fixed, a stiff flex joint, a stress joint), where the
  moment peaks. A flex joint of stiffness k counts as stiff when k l_b / EI >= 0.05: a
  semi-infinite tensioned beam then carries at the joint k l_b / (EI + k l_b) of the fixed-end
  moment, 5 % at that ratio, so softer joints act as pins (no moment peak at the end);
- at a change of bending stiffness (a stress joint, a tension ring, a thicker joint), where
  the curvature jumps;
- along a tapered section (a stress or taper joint), where EI and the stresses change along
  the section: elements at most a tenth of the taper and with at most a 10 % change of EI
  each (``TAPER_FRACTION``, ``TAPER_EI_STEP``), so the element means resolve the local
  section;
- just below the mean water level, where the linear wave (and current) loads jump from zero
  to their largest value, and over the wave zone, where the wave kinematics decay as
  exp(k z) with the decay length 1 / k of the wave number k (linear Airy waves).

The automatic mesh (:func:`auto_mesh_settings`, used when a case gives neither ``elements``
nor ``element_length`` nor ``refine``) is a graded mesh (:mod:`riser_cli.physics.mesh`): over
``LAYER_DEPTH`` boundary-layer lengths each side of those places the elements are
``END_FRACTION`` l_b long (and at most ``DECAY_FRACTION`` of the decay length in the wave
zone), growing by ``GROWTH`` per element to the analysis's old uniform default length, which
stays the longest element (and, for dynamics, at most a tenth of the half-wavelength of a
tensioned beam vibrating at the wave or vessel-motion frequency). On the 1015 m
top-tensioned riser of ``tests/cases/ttr-1015m-flex-joint.yaml`` the moment at the flex joint
converges about linearly in the element length at the joint, so l_b / 4 keeps it within 1 %
of the converged answer while l_b / 2 is 1-2 % off and l_b about 5 % (docs/meshing.md).

:func:`mesh_warnings` checks any mesh, automatic or the user's, against the same places: an
element longer than ``WARN_FRACTION`` l_b at a stiff end or in the wave zone, or longer than
a quarter of the decay length in the wave zone, raises ``mesh-too-coarse``.

Derived properties (EI, masses, the effective tension) come from
:mod:`riser_cli.physics.properties` only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from riser_cli.model.analyses import MeshRefinement, MeshSettings
from riser_cli.model.case import Case
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.riser import EndConnection, Riser
from riser_cli.numerics.waves import wave_number
from riser_cli.physics.mesh import Mesh
from riser_cli.physics.properties import (
    effective_tension_at,
    mean_section_properties,
    section_at,
    section_properties,
)

#: Automatic element length at a stiff end, a stiffness change and MWL, over l_b [-].
END_FRACTION = 0.25
#: Largest element at a stiff end or in the wave zone, over l_b, before a warning [-].
WARN_FRACTION = 0.5
#: Half-width of a refined stretch in boundary-layer lengths [-] (exp(-3) = 5 %).
LAYER_DEPTH = 3.0
#: Automatic element length in the wave zone, over the decay length 1 / k [-].
DECAY_FRACTION = 0.125
#: Largest element in the wave zone, over the decay length 1 / k, before a warning [-].
DECAY_WARN_FRACTION = 0.25
#: Flex joints with k l_b / EI at least this are stiff ends [-].
STIFF_JOINT_RATIO = 0.05
#: Neighbouring sections whose EI differ by this ratio or more get a refined stretch [-].
STIFFNESS_CHANGE_RATIO = 1.25
#: Automatic element length in a taper, over the taper's length [-].
TAPER_FRACTION = 0.1
#: Largest relative change of EI over one automatic element in a taper [-].
TAPER_EI_STEP = 0.1
#: A taper's elements may be this many times the automatic length before a warning [-].
TAPER_WARN_FACTOR = 2.0
#: Growth ratio of the automatic mesh [-].
GROWTH = 1.3
#: Elements per half-wavelength of the riser's response at the excitation frequency [-].
HALF_WAVE_ELEMENTS = 10
#: Wave types whose period gives the wave number of the wave zone.
_PERIODIC_WAVES = ("regular", "jonswap", "pierson_moskowitz", "spectrum_table", "combined")


def _shortest_period(waves) -> float:
    """The wave period [s] that sets the mesh: a combined sea's shortest partition period (its
    wind sea), else the sea's own period."""
    if waves.type == "combined" and waves.partitions:
        return min(float(p.period) for p in waves.partitions)
    return float(waves.period)


@dataclass(frozen=True)
class Layer:
    """A stretch whose elements must be short, and how short.

    Attributes
    ----------
    label : str
        Where (``top flex joint``, ``wave zone``...).
    start, end : float
        Arc lengths of the stretch [m].
    element_length : float
        Length the automatic mesh gives the elements there [m].
    limit : float
        Longest element there before :func:`mesh_warnings` warns [m].
    scale : str
        The length scale the limit comes from, for the message.
    warn : bool
        Whether :func:`mesh_warnings` checks this stretch (stiffness changes are refined but
        not warned about: the moment is continuous there).
    """

    label: str
    start: float
    end: float
    element_length: float
    limit: float
    scale: str
    warn: bool = True


def bending_length(bending_stiffness: float, tension: float) -> float | None:
    """Boundary-layer length ``sqrt(EI / T)`` [m]; None where the tension is not positive."""
    if tension <= 0.0 or bending_stiffness <= 0.0:
        return None
    return math.sqrt(bending_stiffness / tension)


def _joint_stiffness(end: EndConnection) -> float:
    if end.moment_angle:
        (a0, m0), (a1, m1) = ((0.0, 0.0), end.moment_angle[0])
        if len(end.moment_angle) > 1 and a1 == 0.0:
            (a0, m0), (a1, m1) = end.moment_angle[0], end.moment_angle[1]
        return (m1 - m0) / (a1 - a0) if a1 > a0 else end.rotational_stiffness
    return end.rotational_stiffness


def _end_layer(riser: Riser, case: Case, at_top: bool) -> Layer | None:
    end = riser.top if at_top else riser.bottom
    if end.connection not in ("fixed", "flex_joint"):
        return None
    s = 0.0 if at_top else riser.length
    section = riser.sections[0] if at_top else riser.sections[-1]
    section = section_at(section, 0.0 if at_top else section.length)  # a taper's end
    ei = section_properties(section, riser.contents_density, case.environment).bending_stiffness
    l_b = bending_length(ei, effective_tension_at(riser, case.environment, s))
    if l_b is None:
        return None
    name = "top" if at_top else "bottom"
    if end.connection == "flex_joint":
        ratio = _joint_stiffness(end) * l_b / ei
        if ratio < STIFF_JOINT_RATIO:
            return None
        label = f"at the {name} flex joint (k l_b / EI = {ratio:.2g})"
    else:
        label = f"at the {name} fixed end"
    depth = LAYER_DEPTH * l_b
    start, stop = (0.0, depth) if at_top else (riser.length - depth, riser.length)
    return Layer(
        label,
        max(0.0, start),
        min(riser.length, stop),
        END_FRACTION * l_b,
        WARN_FRACTION * l_b,
        f"the boundary-layer length sqrt(EI / T) = {l_b:.3g} m there",
    )


def _stiffness_change_layers(riser: Riser, case: Case) -> list[Layer]:
    layers = []
    ends = riser.section_ends
    for i in range(len(riser.sections) - 1):
        upper, lower = riser.sections[i], riser.sections[i + 1]
        # either side of the joint (a taper's end values)
        ei = [
            section_properties(x, riser.contents_density, case.environment).bending_stiffness
            for x in (section_at(upper, upper.length), section_at(lower, 0.0))
        ]
        if max(ei) < STIFFNESS_CHANGE_RATIO * min(ei):
            continue
        s = float(ends[i + 1])
        l_b = bending_length(min(ei), effective_tension_at(riser, case.environment, s))
        if l_b is None:
            continue
        half = LAYER_DEPTH * l_b
        layers.append(
            Layer(
                f"at the stiffness change at s = {s:.4g} m",
                max(0.0, s - half),
                min(riser.length, s + half),
                END_FRACTION * l_b,
                math.inf,
                f"the boundary-layer length {l_b:.3g} m",
                warn=False,
            )
        )
    return layers


def _taper_layers(riser: Riser, case: Case) -> list[Layer]:
    """A stretch over each tapered section: elements at most ``TAPER_FRACTION`` of its length
    and short enough that EI changes by at most ``TAPER_EI_STEP`` over one (its largest
    relative gradient ``|d ln EI / ds|``, sampled along it); warned beyond
    ``TAPER_WARN_FACTOR`` times that."""
    layers = []
    ends = riser.section_ends
    env = case.environment
    for index, section in enumerate(riser.sections):
        if section.taper is None:
            continue
        x = np.linspace(0.0, section.length, 41)
        ei = np.array(
            [
                section_properties(
                    section_at(section, float(v)), riser.contents_density, env
                ).bending_stiffness
                for v in x
            ]
        )
        gradient = float(np.max(np.abs(np.diff(np.log(ei)) / np.diff(x))))
        by_length = TAPER_FRACTION * section.length
        length = by_length
        scale = f"a tenth of the taper's length {section.length:.4g} m"
        if gradient > 0.0 and TAPER_EI_STEP / gradient < by_length:
            length = TAPER_EI_STEP / gradient
            scale = f"a change of EI of {TAPER_EI_STEP:.0%} per element"
        layers.append(
            Layer(
                f"in the taper of {section.name}",
                float(ends[index]),
                float(ends[index + 1]),
                length,
                TAPER_WARN_FACTOR * length,
                f"{TAPER_WARN_FACTOR:g} x {scale}",
            )
        )
    return layers


def _wave_number(case: Case) -> float | None:
    waves = case.environment.waves
    if waves is None or waves.type not in _PERIODIC_WAVES or not waves.period:
        return None
    env = case.environment
    omega = 2.0 * math.pi / _shortest_period(waves)
    return float(np.atleast_1d(wave_number(omega, env.water_depth, env.gravity))[0])


def _wave_zone_layer(riser: Riser, case: Case) -> Layer | None:
    k = _wave_number(case)
    # a vertical riser crosses z = 0 at s = top elevation (negative: the top is submerged)
    s_mwl = riser.top.elevation
    if k is None or s_mwl >= riser.length or s_mwl + math.pi / k <= 0.0:
        return None
    s_top = max(s_mwl, 0.0)
    index = int(np.searchsorted(riser.section_ends, s_top, side="right") - 1)
    index = min(index, len(riser.sections) - 1)
    section = section_at(riser.sections[index], s_top - riser.section_ends[index])
    ei = section_properties(section, riser.contents_density, case.environment).bending_stiffness
    l_b = bending_length(ei, effective_tension_at(riser, case.environment, s_top))
    decay = 1.0 / k
    # the load jump at MWL needs l_b resolved; the kinematics down to half a wavelength
    # (exp(-pi) = 4 %) need the decay length resolved
    length = DECAY_FRACTION * decay
    limit = DECAY_WARN_FRACTION * decay
    scale = f"a quarter of the wave decay length 1 / k = {decay:.3g} m"
    above = 0.0
    if l_b is not None:
        length = min(length, END_FRACTION * l_b)
        above = LAYER_DEPTH * l_b
        if WARN_FRACTION * l_b < limit:
            limit = WARN_FRACTION * l_b
            scale = f"half the boundary-layer length sqrt(EI / T) = {l_b:.3g} m at MWL"
    return Layer(
        "in the wave zone",
        max(0.0, s_mwl - above),
        min(riser.length, s_mwl + math.pi / k),
        length,
        limit,
        scale,
    )


def resolution_layers(case: Case, waves: bool = True) -> list[Layer]:
    """The stretches of ``case``'s riser that need short elements (module docstring).

    Parameters
    ----------
    case : Case
    waves : bool
        Include the wave zone (analyses that apply wave loads).
    """
    riser = case.riser
    layers = [x for x in (_end_layer(riser, case, True), _end_layer(riser, case, False)) if x]
    layers += _stiffness_change_layers(riser, case)
    layers += _taper_layers(riser, case)
    if waves:
        zone = _wave_zone_layer(riser, case)
        if zone is not None:
            layers.append(zone)
    return layers


def _response_length(case: Case) -> float:
    """A tenth of the shortest half-wavelength of the riser's response [m] (inf: no dynamics).

    A tensioned beam vibrating at omega has the wave number k with
    EI k^4 + T k^2 = m omega^2 (the dispersion relation of a tensioned Euler-Bernoulli beam,
    from EI v'''' - T v'' + m v_tt = 0 with v = exp(i (k s - omega t))), taken with each section's smallest tension (shortest waves); omega is the regular wave's or the
    vessel motion's, or twice the spectral peak frequency of a random sea.
    """
    waves = case.environment.waves
    periods = []
    if waves is not None and waves.period:
        periods.append(_shortest_period(waves) / (1.0 if waves.type == "regular" else 2.0))
    motion_period = getattr(case.vessel.motion, "period", None)
    if motion_period:
        periods.append(float(motion_period))
    if not periods:
        return math.inf
    omega = 2.0 * math.pi / min(periods)
    riser, env = case.riser, case.environment
    shortest = math.inf
    ends = riser.section_ends
    for i, section in enumerate(riser.sections):
        props = mean_section_properties(section, riser.contents_density, env)
        tension = max(0.0, min(effective_tension_at(riser, env, float(s)) for s in ends[i : i + 2]))
        ei, m = props.bending_stiffness, props.dynamic_mass_submerged
        k2 = (-tension + math.sqrt(tension**2 + 4.0 * ei * m * omega**2)) / (2.0 * ei)
        shortest = min(shortest, math.pi / math.sqrt(k2))
    return shortest / HALF_WAVE_ELEMENTS


def is_automatic(settings: MeshSettings) -> bool:
    """True when the settings leave the mesh to the program (no count, length or refinement)."""
    return (
        settings.elements is None and settings.element_length is None and not (settings.refinements)
    )


def auto_mesh_settings(
    case: Case, default_elements: int, waves: bool = True, dynamics: bool = True
) -> MeshSettings:
    """The automatic graded mesh of ``case`` (module docstring).

    Parameters
    ----------
    case : Case
    default_elements : int
        The analysis's uniform default count: the riser length over it is the longest element.
    waves : bool
        Refine the wave zone (analyses with wave loads).
    dynamics : bool
        Keep the longest element within a tenth of the response half-wavelength.

    Returns
    -------
    MeshSettings
        ``MeshSettings(elements=default_elements)`` when nothing needs refining (the old
        uniform default), else a graded mesh.
    """
    length = case.riser.length
    base = length / max(int(default_elements), 1)
    if dynamics:
        base = min(base, _response_length(case))
    layers = resolution_layers(case, waves)
    refinements = tuple(
        MeshRefinement(x.start, x.end, x.element_length)
        for x in layers
        if x.element_length < base and x.end > x.start
    )
    if not refinements and base >= length / max(int(default_elements), 1):
        return MeshSettings(elements=int(default_elements))
    return MeshSettings(element_length=base, refinements=refinements, growth=GROWTH)


def resolve_mesh_settings(
    case: Case,
    settings: MeshSettings,
    default_elements: int,
    waves: bool = True,
    dynamics: bool = True,
) -> MeshSettings:
    """``settings`` itself, or the automatic mesh when they leave the mesh to the program."""
    if is_automatic(settings):
        return auto_mesh_settings(case, default_elements, waves, dynamics)
    return settings


def mesh_warnings(case: Case, mesh: Mesh, source: str, waves: bool = True) -> list[Diagnostic]:
    """``mesh-too-coarse`` warnings of ``mesh`` on ``case``'s riser (module docstring)."""
    warnings = []
    lengths = mesh.element_lengths
    for layer in resolution_layers(case, waves):
        if not layer.warn:
            continue
        inside = (mesh.nodes[1:] > layer.start) & (mesh.nodes[:-1] < layer.end)
        if not inside.any():
            continue
        longest = float(lengths[inside].max())
        if longest <= layer.limit * (1.0 + 1e-9):
            continue
        start, end = layer.start, layer.end
        fix = layer.element_length
        warnings.append(
            Diagnostic(
                "mesh-too-coarse",
                f"the elements {layer.label} (s = {start:.4g}-{end:.4g} m) are up to "
                f"{longest:.3g} m long, more than {layer.limit:.3g} m ({layer.scale})",
                "This warning appears because the bending moment changes over that length "
                "there and longer elements miss its peak (on a 1015 m top-tensioned riser "
                "the time domain's old 100-element mesh put the flex-joint stress 19 % and the "
                "API RP 2RD utilisation 9 % low; docs/meshing.md); leave out elements and "
                "element_length for the automatic mesh, or add to the analysis "
                f"refine: [{{from: {start:.4g}, to: {end:.4g}, element_length: {fix:.3g}}}].",
                source,
            )
        )
    return warnings


def halved_mesh_settings(settings: MeshSettings, default_elements: int) -> MeshSettings:
    """The mesh with every element halved: the count doubled, or the base and refined lengths
    halved (a graded mesh keeps its growth ratio, so each element splits in about two)."""
    refinements = tuple(
        MeshRefinement(r.start, r.end, r.element_length / 2.0) for r in settings.refinements
    )
    if settings.element_length is not None:
        return MeshSettings(
            element_length=settings.element_length / 2.0,
            refinements=refinements,
            growth=settings.growth,
        )
    elements = settings.elements if settings.elements is not None else default_elements
    return MeshSettings(elements=2 * elements, refinements=refinements, growth=settings.growth)


#: Longest lumped-mass segment at the touch-down point, over its boundary-layer length [-].
TOUCHDOWN_WARN_FRACTION = 1.0


def touchdown_warnings(
    case: Case,
    arc_length: np.ndarray,
    segment_section: np.ndarray,
    positions: np.ndarray,
    tension: np.ndarray,
    source: str,
) -> list[Diagnostic]:
    """``mesh-too-coarse`` when the lumped-mass segments at the touch-down point are longer
    than its boundary-layer length.

    At touch-down the curvature of a line with bending stiffness peaks over
    l_b = sqrt(EI / T_e) with the static effective tension there (Pesce et al. 1998, the
    boundary layer of the catenary's touch-down); segments longer than l_b miss the peak.

    Parameters
    ----------
    arc_length : ndarray (n,)
        Unstretched arc length of the nodes [m].
    segment_section : ndarray of int (n - 1,)
        Section index of each segment.
    positions : ndarray (n, 3)
        Static node positions [m].
    tension : ndarray (n - 1,)
        Static effective tension of each segment [N].
    """
    env = case.environment
    tolerance = 1e-3 * max(env.water_depth, 1.0)
    on_bed = positions[:, 2] <= -env.water_depth + tolerance
    # touch-down: the first node on the sea bed after one off it, with line on the bed after
    found = np.nonzero(on_bed[1:-1] & ~on_bed[:-2])[0]
    if found.size == 0:
        return []
    j = int(found[0]) + 1
    riser = case.riser
    section = riser.sections[int(segment_section[j - 1])]
    ei = section_properties(section, riser.contents_density, env).bending_stiffness
    l_b = bending_length(ei, float(tension[j - 1]))
    if l_b is None:
        return []
    near = np.abs(0.5 * (arc_length[1:] + arc_length[:-1]) - arc_length[j]) <= LAYER_DEPTH * l_b
    lengths = np.diff(arc_length)
    longest = float(lengths[near].max()) if near.any() else float(lengths[j - 1])
    if longest <= TOUCHDOWN_WARN_FRACTION * l_b * (1.0 + 1e-9):
        return []
    s = float(arc_length[j])
    return [
        Diagnostic(
            "mesh-too-coarse",
            f"the segments at the touch-down point (s = {s:.4g} m) are up to {longest:.3g} m "
            f"long, more than its boundary-layer length sqrt(EI / T) = {l_b:.3g} m",
            "This warning appears because the curvature and bending moment peak at touch-down "
            "over that length and longer segments miss the peak; set element_length (or "
            f"segments) for segments of at most {0.5 * l_b:.3g} m there.",
            source,
        )
    ]
