"""Derived section properties and the effective tension: the one place they are computed.

Formulas (``docs/case-format.md``, "Derived quantities"; Kirk et al. 1979 eqs 2-3):

- steel area ``A_s = pi/4 (OD^2 - ID^2)``, bore area ``A_i = pi/4 ID^2``,
  second moment ``I = pi/64 (OD^4 - ID^4)``, ``EI = E I``, ``EA = E A_s`` (unless overridden);
- mass per length for dynamics ``m = m_s + rho_c A_i + Ca rho_w pi/4 D_b^2``;
- effective weight per length ``w = g (m_s + rho_c A_i - rho_w pi/4 D_b^2)``, and of a lumped
  item (bottom mass, clump, buoy) ``W = g (m - rho_w V)`` (:func:`submerged_weight`);
- effective tension ``T(s) = T_top + dT_op - integral_0^s w ds``, with ``dT_op`` the change
  from the installed to the operating state of a riser whose ends restrain its axial growth
  (:func:`operating_tension_change`; zero without a contents temperature or a restraint).

Tapered sections (``Section.taper``: stress and taper joints): OD, ID and the buoyancy and drag
diameters vary linearly along the section, the mass in air per length with the steel area
(``m_s(x) = m_s(0) A_s(x) / A_s(0)``: the density times the local steel area when the mass
defaults to that, and a given mass per length read as the value at the section's top).
A_s, A_i, the masses and the weights are then quadratic in x and I (so EI) quartic: every
per-element value on a mesh is the exact mean over the element (three-point Gauss-Legendre,
exact to degree 5, :func:`mean_section_properties`), so the effective tension, the weights
and the consistent masses integrate exactly, and EI is the element's mean bending stiffness.
The diameters per element are their midpoint (mean) values.

The section geometry (:func:`circle_area`, :func:`tube_area`, :func:`tube_second_moment`), the
pressures (:func:`pipe_pressures`) and the wall tension (:func:`wall_tension`) are functions of
their own, for the stations of any analysis; the solvers and the design checks call them.

Above the mean water level the displaced water and the added mass are zero (a riser top in
air carries its full weight). The true wall tension follows from the effective tension and the
pressures (Sparks 1984; API RP 2RD):
``T_wall = T_eff + p_i A_i - p_o A_o`` with ``A_o = pi/4 OD^2``, internal pressure of the
contents column ``p_i = rho_c g (z_c - z)`` above its free surface ``z_c`` and external
hydrostatic pressure ``p_o = rho_w g (-z)`` below MWL.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Protocol

import numpy as np

from riser_cli.model.environment import Environment
from riser_cli.model.riser import Riser, Section
from riser_cli.physics.mesh import Mesh, breakpoints


class Fluid(Protocol):
    """What a weight needs: the water density [kg/m^3] and gravity [m/s^2]; an
    :class:`~riser_cli.model.environment.Environment`, or the arrays of a lumped line (which
    keep those they were built with)."""

    @property
    def water_density(self) -> float: ...

    @property
    def gravity(self) -> float: ...


def circle_area(diameter: float | np.ndarray) -> float | np.ndarray:
    """Area enclosed by a circle ``pi/4 D^2`` [m^2] (bore, outer wall, buoyancy diameter)."""
    return math.pi / 4.0 * diameter**2


def tube_area(
    outer_diameter: float | np.ndarray, inner_diameter: float | np.ndarray
) -> float | np.ndarray:
    """Wall (steel) area of a tube ``A_s = pi/4 (OD^2 - ID^2)`` [m^2]."""
    return math.pi / 4.0 * (outer_diameter**2 - inner_diameter**2)


def tube_second_moment(
    outer_diameter: float | np.ndarray, inner_diameter: float | np.ndarray
) -> float | np.ndarray:
    """Second moment of area of a tube ``I = pi/64 (OD^4 - ID^4)`` [m^4]."""
    return math.pi / 64.0 * (outer_diameter**4 - inner_diameter**4)


@dataclass(frozen=True)
class SectionProperties:
    """Derived properties of one section.

    Attributes
    ----------
    steel_area : float
        Wall area A_s [m^2].
    inner_area : float
        Bore area A_i [m^2].
    outer_area : float
        Area enclosed by the outer wall pi/4 OD^2 [m^2].
    displaced_area : float
        Area enclosed by the buoyancy diameter pi/4 D_b^2 [m^2].
    second_moment : float
        I [m^4].
    bending_stiffness : float
        EI [N*m^2].
    axial_stiffness : float
        EA [N].
    structural_mass : float
        Mass in air per length [kg/m].
    contents_mass : float
        Bore contents per length [kg/m].
    added_mass : float
        Added mass per length when submerged [kg/m].
    dynamic_mass_submerged, dynamic_mass_in_air : float
        Mass per length for dynamics, below and above MWL [kg/m].
    effective_weight_submerged, effective_weight_in_air : float
        Effective weight per length, below and above MWL [N/m].
    """

    steel_area: float
    inner_area: float
    outer_area: float
    displaced_area: float
    second_moment: float
    bending_stiffness: float
    axial_stiffness: float
    structural_mass: float
    contents_mass: float
    added_mass: float
    dynamic_mass_submerged: float
    dynamic_mass_in_air: float
    effective_weight_submerged: float
    effective_weight_in_air: float


def submerged_weight(
    mass: float | np.ndarray, displaced: float | np.ndarray, environment: Fluid
) -> float | np.ndarray:
    """Effective (submerged) weight ``g (m - rho_w V)``: weight less buoyancy (Archimedes).

    Parameters
    ----------
    mass : float or ndarray
        Mass in air [kg], or per length [kg/m] (contents included).
    displaced : float or ndarray
        Displaced volume [m^3], or displaced area per length [m^2] (zero in air).
    environment : Fluid
        Water density [kg/m^3] and gravity [m/s^2] (an Environment).

    Returns
    -------
    float or ndarray
        [N], or [N/m] per length.
    """
    return environment.gravity * (mass - environment.water_density * displaced)


def displaced_for_weight(
    mass: float | np.ndarray, weight: float | np.ndarray, environment: Fluid
) -> float | np.ndarray:
    """The displaced volume (or area per length) that gives ``mass`` the effective weight
    ``weight``: ``V = (m - W / g) / rho_w``, the inverse of :func:`submerged_weight`.

    Parameters
    ----------
    mass : float or ndarray
        Mass in air [kg], or per length [kg/m].
    weight : float or ndarray
        Effective weight [N], or per length [N/m].
    environment : Fluid
        Water density [kg/m^3] and gravity [m/s^2].

    Returns
    -------
    float or ndarray
        [m^3], or [m^2] per length.
    """
    return (mass - weight / environment.gravity) / environment.water_density


def contents_column(elevation: np.ndarray, riser: Riser, environment: Environment) -> np.ndarray:
    """Hydrostatic pressure of the contents column ``rho_c g max(0, z_c - z)`` [Pa] below its
    free surface ``z_c`` (zero above it: a gas cap weighs nothing)."""
    z = np.asarray(elevation, dtype=float)
    return (
        riser.contents_density
        * environment.gravity
        * np.maximum(0.0, riser.contents_surface_elevation - z)
    )


def reference_column(riser: Riser, environment: Environment) -> float:
    """The contents column's pressure at the reference elevation of the riser's pressures
    [Pa]; 0 when they are given at the top (``pressure_elevation`` None)."""
    if riser.pressure_elevation is None:
        return 0.0
    return float(contents_column(np.array([riser.pressure_elevation]), riser, environment)[0])


def contents_head(elevation: np.ndarray, riser: Riser, environment: Environment) -> np.ndarray:
    """Contents pressure at ``z`` relative to the reference elevation of the given pressures
    [Pa]: ``p_col(z) - p_col(z_ref)`` (negative above the reference), or ``p_col(z)`` when the
    pressures are given at the top (``pressure_elevation`` None).

    Every load case's bore pressure is ``max(0, p_ref + head)`` (:func:`pipe_pressures`).
    """
    column = contents_column(elevation, riser, environment)
    if riser.pressure_elevation is None:
        return column
    return column - reference_column(riser, environment)


#: The bore pressure's load cases (DNV-ST-F201 sec. 3 B: local operating, design, incidental
#: pressure; shut-in), and ``minimum``: no pressure at the reference (the column alone).
PRESSURE_CASES = ("operating", "design", "incidental", "shut_in", "minimum")


def reference_pressure(riser: Riser, load_case: str = "operating", incidental_factor=1.1) -> float:
    """Contents pressure of a load case at the reference elevation [Pa].

    ``design`` falls back on the operating pressure, ``incidental`` on ``incidental_factor``
    times the design pressure (DNV-ST-F201 sec. 3 B 300: 1.1 unless given), ``shut_in`` on
    the design pressure, ``minimum`` is zero (a depressurised riser, the contents column left).
    """
    design = riser.internal_pressure if riser.design_pressure is None else riser.design_pressure
    if load_case == "operating":
        return riser.internal_pressure
    if load_case == "design":
        return design
    if load_case == "incidental":
        if riser.incidental_pressure is not None:
            return riser.incidental_pressure
        return incidental_factor * design
    if load_case == "shut_in":
        return design if riser.shut_in_pressure is None else riser.shut_in_pressure
    if load_case == "minimum":
        return 0.0
    raise ValueError(f"unknown pressure load case {load_case!r}; one of {PRESSURE_CASES}")


def pipe_pressures(
    elevation: np.ndarray,
    riser: Riser,
    environment: Environment,
    load_case: str = "operating",
) -> tuple[np.ndarray, np.ndarray]:
    """Internal and external pressure at elevations ``z`` [Pa] (hydrostatics; API RP 2RD).

    Internal: the load case's pressure ``p_ref`` at the reference elevation
    (:func:`reference_pressure`) plus the contents' head below it, less above it, never below
    zero, ``p_i = max(0, p_ref + p_col(z) - p_col(z_ref))`` with the column
    ``p_col = rho_c g max(0, z_c - z)`` below the free surface ``z_c``
    (:func:`contents_head`); without a surface pressure this is the column alone. External:
    the sea, ``p_o = rho_w g max(0, -z)`` below MWL.

    Parameters
    ----------
    elevation : ndarray
        z of the points, up from MWL [m].
    riser : Riser
        Contents density [kg/m^3], its free surface [m], the pressures [Pa] and their
        reference elevation [m].
    environment : Environment
        Water density [kg/m^3] and gravity [m/s^2].
    load_case : str
        One of :data:`PRESSURE_CASES` (``operating``: the pressure every analysis runs with).

    Returns
    -------
    internal, external : ndarray
    """
    z = np.asarray(elevation, dtype=float)
    g = environment.gravity
    p_out = environment.water_density * g * np.maximum(0.0, -z)
    p_ref = reference_pressure(riser, load_case)
    if p_ref == 0.0 and riser.pressure_elevation is None:
        return contents_column(z, riser, environment), p_out  # the column alone, as given
    p_in = np.maximum(0.0, p_ref + contents_head(z, riser, environment))
    return p_in, p_out


def effective_from_wall_tension(
    wall: float, riser: Riser, environment: Environment, section: Section | None = None
) -> float:
    """Effective top tension of a given top wall tension [N]:
    ``T_eff = T_wall - p_i A_i + p_o A_o`` at the top with the operating pressures
    (Sparks 1984), the inverse of :func:`wall_tension`.

    Parameters
    ----------
    wall : float
        True wall tension at s = 0 [N].
    riser : Riser
        The riser (its first section's areas, the pressures at the top elevation).
    environment : Environment
        Water density [kg/m^3] and gravity [m/s^2].
    section : Section or None
        The section at the top; None = the riser's first.
    """
    top = riser.sections[0] if section is None else section
    p_in, p_out = pipe_pressures(np.array([riser.top.elevation]), riser, environment)
    return float(
        wall
        - p_in[0] * circle_area(top.inner_diameter)
        + p_out[0] * circle_area(top.outer_diameter)
    )


def wall_tension(
    effective_tension: float | np.ndarray,
    internal_pressure: float | np.ndarray,
    external_pressure: float | np.ndarray,
    inner_area: float | np.ndarray,
    outer_area: float | np.ndarray,
) -> np.ndarray:
    """True wall tension ``T_wall = T_eff + p_i A_i - p_o A_o`` [N] (Sparks 1984).

    Parameters
    ----------
    effective_tension : array_like
        [N].
    internal_pressure, external_pressure : array_like
        [Pa].
    inner_area, outer_area : array_like
        Bore area and the area enclosed by the outer wall [m^2] (:func:`circle_area`).
    """
    return np.asarray(
        effective_tension + internal_pressure * inner_area - external_pressure * outer_area,
        dtype=float,
    )


def section_properties(
    section: Section, contents_density: float, environment: Environment
) -> SectionProperties:
    """Derived properties of ``section`` (formulas in the module docstring).

    Parameters
    ----------
    section : Section
        Pipe data.
    contents_density : float
        Density of the bore contents [kg/m^3].
    environment : Environment
        Water density [kg/m^3] and gravity [m/s^2].
    """
    od, id_ = section.outer_diameter, section.inner_diameter
    steel_area = float(tube_area(od, id_))
    inner_area = float(circle_area(id_))
    outer_area = float(circle_area(od))
    displaced_area = float(circle_area(section.buoyancy_diameter))
    second_moment = float(tube_second_moment(od, id_))
    bending_stiffness = (
        section.bending_stiffness
        if section.bending_stiffness is not None
        else section.youngs_modulus * second_moment
    )
    axial_stiffness = (
        section.axial_stiffness
        if section.axial_stiffness is not None
        else section.youngs_modulus * steel_area
    )
    rho_w = environment.water_density
    contents_mass = contents_density * inner_area
    added_mass = section.added_mass_coefficient * rho_w * displaced_area
    in_air = section.mass_per_length + contents_mass
    return SectionProperties(
        steel_area=steel_area,
        inner_area=inner_area,
        outer_area=outer_area,
        displaced_area=displaced_area,
        second_moment=second_moment,
        bending_stiffness=bending_stiffness,
        axial_stiffness=axial_stiffness,
        structural_mass=section.mass_per_length,
        contents_mass=contents_mass,
        added_mass=added_mass,
        dynamic_mass_submerged=in_air + added_mass,
        dynamic_mass_in_air=in_air,
        effective_weight_submerged=float(submerged_weight(in_air, displaced_area, environment)),
        effective_weight_in_air=float(submerged_weight(in_air, 0.0, environment)),
    )


#: Three-point Gauss-Legendre nodes on [0, 1] and weights (exact for degree 5 polynomials).
_GAUSS_X = np.array([0.5 - 0.5 * math.sqrt(0.6), 0.5, 0.5 + 0.5 * math.sqrt(0.6)])
_GAUSS_W = np.array([5.0, 8.0, 5.0]) / 18.0


def section_at(section: Section, x: float) -> Section:
    """The uniform section with ``section``'s values at distance ``x`` [m] below its top.

    A uniform section is returned as it is; a tapered one (class docstring of
    :class:`~riser_cli.model.riser.Taper`) gets OD, ID, the buoyancy and drag diameters
    interpolated linearly and the mass per length scaled with the steel area.
    """
    taper = section.taper
    if taper is None:
        return section
    f = min(max(x / section.length, 0.0), 1.0)

    def lerp(top: float, bottom: float) -> float:
        return top + f * (bottom - top)

    od = lerp(section.outer_diameter, taper.outer_diameter)
    id_ = lerp(section.inner_diameter, taper.inner_diameter)
    area_top = float(tube_area(section.outer_diameter, section.inner_diameter))
    return replace(
        section,
        outer_diameter=od,
        inner_diameter=id_,
        buoyancy_diameter=lerp(section.buoyancy_diameter, taper.buoyancy_diameter),
        drag_diameter=lerp(section.drag_diameter, taper.drag_diameter),
        mass_per_length=section.mass_per_length * float(tube_area(od, id_)) / area_top,
        taper=None,
    )


def mean_section_properties(
    section: Section,
    contents_density: float,
    environment: Environment,
    start: float = 0.0,
    end: float | None = None,
) -> SectionProperties:
    """Mean derived properties of ``section`` over ``[start, end]`` [m] below its top.

    The exact mean of a tapered section's properties (module docstring: polynomials of
    degree 4 at most, integrated by three-point Gauss-Legendre); for a uniform section its
    :func:`section_properties`. ``end`` defaults to the section's length.
    """
    if section.taper is None:
        return section_properties(section, contents_density, environment)
    b = section.length if end is None else end
    points = [
        section_properties(
            section_at(section, start + g * (b - start)), contents_density, environment
        )
        for g in _GAUSS_X
    ]
    values = {
        name: float(sum(w * getattr(p, name) for w, p in zip(_GAUSS_W, points, strict=True)))
        for name in SectionProperties.__dataclass_fields__
    }
    return SectionProperties(**values)


def section_piece_weight(
    section: Section,
    contents_density: float,
    environment: Environment,
    start: float,
    end: float,
    submerged: bool,
) -> float:
    """Effective weight of ``section`` between ``start`` and ``end`` [m] below its top [N]
    (exact for a taper: the mean weight per length times the length)."""
    props = mean_section_properties(section, contents_density, environment, start, end)
    w = props.effective_weight_submerged if submerged else props.effective_weight_in_air
    return w * (end - start)


def bottom_mass_weight(riser: Riser, environment: Environment) -> float:
    """Effective (submerged) weight of the bottom lumped mass [N]."""
    bm = riser.bottom_mass
    submerged = riser.bottom.elevation < 0.0
    return float(submerged_weight(bm.mass, bm.volume if submerged else 0.0, environment))


def bottom_mass_dynamic(riser: Riser, environment: Environment) -> float:
    """Bottom lumped mass plus its added mass ``Ca rho_w V`` when submerged [kg]."""
    bm = riser.bottom_mass
    submerged = riser.bottom.elevation < 0.0
    added = bm.added_mass_coefficient * environment.water_density * bm.volume if submerged else 0.0
    return bm.mass + added


def total_effective_weight(riser: Riser, environment: Environment) -> float:
    """Effective weight of the riser pipe, bottom mass excluded [N] (exact over sections)."""
    total = 0.0
    ends = riser.section_ends
    for index, section in enumerate(riser.sections):
        # the part in air is the section's upper part (a vertical riser)
        dry = length_in_air(riser.top.elevation, ends[index], ends[index + 1])
        rho_c = riser.contents_density
        if dry > 0.0:
            total += section_piece_weight(section, rho_c, environment, 0.0, dry, False)
        if dry < section.length:
            total += section_piece_weight(section, rho_c, environment, dry, section.length, True)
    return total


def submerged_line_weight(riser: Riser, environment: Environment) -> float:
    """Effective weight of the whole line as if every part were submerged [N]: the sections,
    the attachments (clumps, buoys, buoyancy modules; tethers weigh nothing) and the bottom
    mass (:func:`submerged_weight`). The weight of a line between two end positions (a
    catenary, a lazy wave), which lies below MWL but for a short top length."""
    density = riser.contents_density
    per_length = [
        mean_section_properties(section, density, environment).effective_weight_submerged
        for section in riser.sections
    ]
    lengths = [section.length for section in riser.sections]
    weight = float(np.sum([w * L for w, L in zip(per_length, lengths, strict=True)]))
    for attachment in riser.attachments:
        if attachment.type != "tether":
            weight += float(submerged_weight(attachment.mass, attachment.volume, environment))
    bm = riser.bottom_mass
    return weight + float(submerged_weight(bm.mass, bm.volume, environment))


def temperature_change(riser: Riser, environment: Environment) -> float:
    """Rise of the wall temperature from the installed state to operation ``dT`` [K].

    The wall takes the contents temperature (steady state, no insulation) and was installed
    at the sea temperature; no contents temperature = no change.
    """
    if riser.contents_temperature is None:
        return 0.0
    return riser.contents_temperature - environment.sea_temperature


def free_axial_strain(
    section: Section,
    environment: Environment,
    delta_temperature: float,
    delta_internal_pressure: float | np.ndarray = 0.0,
    delta_external_pressure: float | np.ndarray = 0.0,
) -> float | np.ndarray:
    """Axial strain change of a pipe free to grow at constant effective tension [-].

    ``d_eps = alpha dT + (1 - 2 nu) (dp_i A_i - dp_o A_o) / (E A_s)`` (Fyrileiv & Collberg
    2005; Sparks 2007, the restrained pipe). Hooke's law for the wall with the Lame stresses,
    ``eps_a = (sigma_a - nu (sigma_h + sigma_r)) / E + alpha dT`` where
    ``sigma_h + sigma_r = 2 (p_i A_i - p_o A_o) / A_s`` at every radius; at constant
    effective tension the wall tension ``A_s sigma_a`` changes by ``dp_i A_i - dp_o A_o``
    (the end-cap load), so ``d_eps`` follows. A section that overrides the axial stiffness
    has its EA in place of E A_s.

    Parameters
    ----------
    section : Section
        Pipe data (alpha [1/K], nu [-], the diameters and E or EA).
    environment : Environment
        For the section properties (water density, gravity).
    delta_temperature : float
        Wall temperature change dT [K].
    delta_internal_pressure, delta_external_pressure : float or ndarray
        Pressure changes dp_i, dp_o [Pa].

    Returns
    -------
    float or ndarray
        d_eps [-].
    """
    props = section_properties(section, 0.0, environment)
    pressure = (
        delta_internal_pressure * props.inner_area - delta_external_pressure * props.outer_area
    )
    return (
        section.thermal_expansion * delta_temperature
        + (1.0 - 2.0 * section.poisson_ratio) * pressure / props.axial_stiffness
    )


def restraint_stiffness(riser: Riser, environment: Environment) -> float:
    """Axial stiffness that resists the riser's growth ``k_s`` [N/m]: the pipe and the top
    restraint in series, ``k_s = 1 / (integral ds / EA + 1 / k_t)`` (springs in series carry
    the same force, their extensions add up).

    ``k_t = riser.axial_restraint_stiffness`` (inf: fixed ends, ``k_s = 1 / integral ds /
    EA``; 0: constant tension, ``k_s = 0``).
    """
    k_t = riser.axial_restraint_stiffness
    if k_t <= 0.0:
        return 0.0
    compliance = sum(section_compliance(section, environment) for section in riser.sections)
    return 1.0 / (compliance + 1.0 / k_t)


def section_compliance(section: Section, environment: Environment, points: int = 8) -> float:
    """Axial compliance of a section ``integral ds / EA`` [m/N]: ``L / EA`` when uniform; a
    tapered one's EA varies along it, so Gauss-Legendre quadrature on ``points`` stations
    (1 / EA of a linear taper is smooth: 8 points give about 1e-12 of a stress joint's)."""
    if section.taper is None:
        return section.length / section_properties(section, 0.0, environment).axial_stiffness
    x, w = np.polynomial.legendre.leggauss(points)
    half = 0.5 * section.length
    return half * sum(
        wi
        / section_properties(
            section_at(section, half * (1.0 + xi)), 0.0, environment
        ).axial_stiffness
        for xi, wi in zip(x, w, strict=True)
    )


def operating_tension_change(
    riser: Riser,
    environment: Environment,
    mesh: Mesh | None = None,
    internal_pressure_change: np.ndarray | None = None,
) -> float:
    """Change of effective tension from the installed state to operation ``dT_op`` [N],
    the same at every station (the ends hold the length, not each point).

    ``dT_op = -k_s integral_0^L d_eps ds`` with ``k_s`` of :func:`restraint_stiffness` and
    the free strain ``d_eps`` of :func:`free_axial_strain` (Fyrileiv & Collberg 2005): the
    pipe would grow by ``integral d_eps ds`` at constant effective tension; the restraint
    gives back ``-dT_op / k_s`` of it. A fully fixed uniform pipe gets
    ``dT_op = -E A_s alpha dT - (1 - 2 nu) dp_i A_i``. The installed state is the sea
    temperature with no surface pressure; the sea's pressure does not change.

    Parameters
    ----------
    riser : Riser
        Sections, contents temperature and the axial restraint.
    environment : Environment
        Sea temperature [K] (the installed state), water density and gravity.
    mesh : Mesh, optional
        Required with ``internal_pressure_change``.
    internal_pressure_change : ndarray, optional
        Change of the internal pressure from installation at the mesh's nodes [Pa]
        (linear between them); None = from the riser's own pressures, the operating load case
        less the installed (depressurised) one, ``minimum``, along the near-vertical riser
        (:func:`pipe_pressures`).

    Returns
    -------
    float
        [N]; negative (toward compression) for a hot or pressurised restrained riser.
    """
    k_s = restraint_stiffness(riser, environment)
    if k_s == 0.0:
        return 0.0
    if internal_pressure_change is None:
        return -k_s * free_growth(riser, environment)
    if mesh is None:
        raise ValueError("internal_pressure_change needs the mesh it is given on")
    dp = np.asarray(internal_pressure_change, dtype=float)
    dp_mid = 0.5 * (dp[:-1] + dp[1:])  # exact for a pressure linear in each element
    # a tapered section's A_i / EA at each element's midpoint (uniform ones: constant)
    starts = riser.section_ends
    per_unit = np.array(
        [
            float(
                free_axial_strain(
                    section_at(riser.sections[k], float(mid) - starts[k]), environment, 0.0, 1.0
                )
            )
            for k, mid in zip(mesh.element_section, mesh.midpoints, strict=True)
        ]
    )
    growth = _thermal_growth(riser, environment)
    return -k_s * (growth + float(np.sum(per_unit * dp_mid * mesh.element_lengths)))


def free_growth(riser: Riser, environment: Environment) -> float:
    """Growth of the riser's length from installation to operation at constant effective
    tension ``integral d_eps ds`` [m] (:func:`free_axial_strain`): the thermal part and the
    Poisson / end-cap part of the operating bore pressure. A restrained riser turns it into
    tension (:func:`operating_tension_change`); a tensioner lets it through as stroke
    (:mod:`riser_cli.physics.stroke`)."""
    return _thermal_growth(riser, environment) + _pressure_growth(riser, environment)


def _thermal_growth(riser: Riser, environment: Environment) -> float:
    """``sum alpha dT L_i`` [m]: alpha dT is constant in a section, so exact per section."""
    d_temp = temperature_change(riser, environment)
    return sum(
        float(free_axial_strain(section, environment, d_temp)) * section.length
        for section in riser.sections
    )


def _pressure_growth(riser: Riser, environment: Environment, points: int = 401) -> float:
    """Free growth of the near-vertical riser from its operating pressure [m]:
    ``integral (1 - 2 nu) dp_i A_i / EA ds`` with ``dp_i`` the operating bore pressure less the
    depressurised one (:func:`pipe_pressures`, load cases ``operating`` and ``minimum``).

    ``dp_i`` is piecewise linear in depth (kinks at the contents' free surface and where a
    pressure above its reference falls to zero), so a trapezoid rule on ``points`` stations per
    section is exact but for the kinks (relative error below 1e-5 of the growth). Along a
    tapered section the factor ``A_i / EA`` is taken at each station (its local tube), which
    the trapezoid rule integrates to about 1e-6.
    """
    if riser.internal_pressure == 0.0:
        return 0.0
    growth = 0.0
    ends = riser.section_ends
    for index, section in enumerate(riser.sections):
        s = np.linspace(ends[index], ends[index + 1], points)
        z = riser.top.elevation - s
        operating, _ = pipe_pressures(z, riser, environment, "operating")
        installed, _ = pipe_pressures(z, riser, environment, "minimum")
        # (1 - 2 nu) A_i / EA per pascal: constant in a uniform section, along a taper local
        if section.taper is None:
            per_unit = np.full(s.size, float(free_axial_strain(section, environment, 0.0, 1.0)))
        else:
            per_unit = np.array(
                [
                    float(free_axial_strain(section_at(section, x), environment, 0.0, 1.0))
                    for x in s - ends[index]
                ]
            )
        integrand = per_unit * (operating - installed)
        growth += float(np.sum(0.5 * (integrand[1:] + integrand[:-1]) * np.diff(s)))
    return growth


def series_axial_stiffness(lengths: np.ndarray, axial_stiffness: np.ndarray) -> float:
    """Axial stiffness of pieces in series [N]: ``EA = L / sum(L_i / EA_i)`` (equal force in
    every piece, extensions adding up)."""
    lengths = np.asarray(lengths, dtype=float)
    return float(np.sum(lengths) / np.sum(lengths / np.asarray(axial_stiffness, dtype=float)))


def free_hanging_top_tension(riser: Riser, environment: Environment) -> float:
    """Top effective tension of a free-hanging riser: pipe plus bottom-mass weight [N]."""
    return total_effective_weight(riser, environment) + bottom_mass_weight(riser, environment)


def length_in_air(top_elevation: float, s_start: float, s_end: float) -> float:
    """Length of [s_start, s_end] above MWL for a vertical riser whose top is at z = top_elevation."""
    return max(0.0, min(s_end, top_elevation) - s_start)


@dataclass(frozen=True)
class DiscreteRiser:
    """The riser on a mesh: per-element properties and per-node tension and pressures.

    Per-element arrays have shape (n_elements,), per-node arrays (n_nodes,).

    Attributes
    ----------
    mesh : Mesh
    elevation : ndarray
        z of each node for the near-vertical riser, ``top.elevation - s`` [m].
    submerged : ndarray of bool
        Element below MWL.
    outer_diameter, inner_diameter, steel_area, second_moment : ndarray
        Per element [m], [m], [m^2], [m^4].
    bending_stiffness, axial_stiffness : ndarray
        EI [N*m^2], EA [N] per element.
    dynamic_mass : ndarray
        Mass per length for dynamics [kg/m] per element (added mass only when submerged).
    effective_weight : ndarray
        Effective weight per length [N/m] per element.
    drag_diameter, drag_coefficient, added_mass_coefficient : ndarray
        Morison data per element (zero drag above MWL is left to the solvers: wind is not water).
    yield_strength : ndarray
        [Pa] per element, NaN where the section has none.
    effective_tension, wall_tension : ndarray
        Per node [N].
    internal_pressure, external_pressure : ndarray
        Per node [Pa] (the operating load case).
    corrosion_allowance, fabrication_tolerance : ndarray or None
        Per element [m]: the wall the strength checks take off (corrosion on the bore side;
        the fabrication tolerance given as a length); None = none.
    fabrication_tolerance_fraction : ndarray or None
        Per element, the fabrication tolerance given as a fraction of the local nominal wall
        [-]; None = none.
    contents_column : ndarray or None
        Per node, the contents column alone [Pa] (:func:`contents_column`).
    reference_column : float
        The column at the pressures' reference elevation [Pa] (:func:`reference_column`): a
        load case's bore pressure is ``max(0, p_ref - reference_column + contents_column)``.
    end_outer_diameter, end_inner_diameter : ndarray (n_elements, 2) or None
        OD and ID at the two ends of each element [m] when the riser has a taper (None
        otherwise: every element uniform); :meth:`node_tube` reads them.
    """

    mesh: Mesh
    elevation: np.ndarray
    submerged: np.ndarray
    outer_diameter: np.ndarray
    inner_diameter: np.ndarray
    steel_area: np.ndarray
    second_moment: np.ndarray
    bending_stiffness: np.ndarray
    axial_stiffness: np.ndarray
    dynamic_mass: np.ndarray
    effective_weight: np.ndarray
    drag_diameter: np.ndarray
    drag_coefficient: np.ndarray
    added_mass_coefficient: np.ndarray
    yield_strength: np.ndarray
    effective_tension: np.ndarray
    wall_tension: np.ndarray
    internal_pressure: np.ndarray
    external_pressure: np.ndarray
    corrosion_allowance: np.ndarray | None = None
    fabrication_tolerance: np.ndarray | None = None
    fabrication_tolerance_fraction: np.ndarray | None = None
    contents_column: np.ndarray | None = None
    reference_column: float = 0.0
    end_outer_diameter: np.ndarray | None = None
    end_inner_diameter: np.ndarray | None = None

    @property
    def strength_inner_diameter(self) -> np.ndarray:
        """Bore of the corroded wall ``ID + 2 t_corr`` per element [m] (the strength checks'
        wall; the nominal ``inner_diameter`` without a corrosion allowance)."""
        if self.corrosion_allowance is None:
            return self.inner_diameter
        return self.inner_diameter + 2.0 * self.corrosion_allowance

    def fabrication_allowance(self, element: np.ndarray) -> np.ndarray | None:
        """Fabrication tolerance as a length at each node [m], on the side of ``element`` (one
        element index per node, as :meth:`node_tube`): the length given plus the fraction
        given times the local nominal wall at the node (along a taper the node's own wall, not
        the element's mean, the wall the checks take there); None = none given."""
        if self.fabrication_tolerance is None and self.fabrication_tolerance_fraction is None:
            return None
        element = np.asarray(element, dtype=int)
        out = np.zeros(element.shape)
        if self.fabrication_tolerance is not None:
            out = out + self.fabrication_tolerance[element]
        if self.fabrication_tolerance_fraction is not None:
            od, id_, _, _ = self.node_tube(element)
            out = out + self.fabrication_tolerance_fraction[element] * 0.5 * (od - id_)
        return out

    def node_tube(
        self, element: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The local tube at each node, on the side of ``element`` (one element index per
        node, the element below or above it): OD [m], ID [m], A_s [m^2] and I [m^4].

        A uniform element gives its own values; a taper's element its tube at that node
        (:attr:`end_outer_diameter`), so stresses at a stress joint's ends use the local
        section, not the element's mean.
        """
        element = np.asarray(element, dtype=int)
        if self.end_outer_diameter is None or self.end_inner_diameter is None:
            return (
                self.outer_diameter[element],
                self.inner_diameter[element],
                self.steel_area[element],
                self.second_moment[element],
            )
        nodes = np.arange(element.size)
        end = (element < nodes).astype(int)  # the element above the node: its lower end
        od = self.end_outer_diameter[element, end]
        id_ = self.end_inner_diameter[element, end]
        return (
            od,
            id_,
            np.asarray(tube_area(od, id_), dtype=float),
            np.asarray(tube_second_moment(od, id_), dtype=float),
        )

    @property
    def top_tension(self) -> float:
        """Effective tension at s = 0 [N]."""
        return float(self.effective_tension[0])

    @property
    def wall_thickness(self) -> np.ndarray:
        """Nominal wall thickness ``(OD - ID) / 2`` per element [m]."""
        return 0.5 * (self.outer_diameter - self.inner_diameter)


def section_drag_coefficient(section: Section) -> float:
    """Normal drag coefficient of a section with its strakes [-].

    The covered fraction c of the length takes the strakes' coefficient, the rest the bare
    pipe's: ``Cd = (1 - c) Cd_bare + c Cd_strakes``, both on the section's drag diameter (the
    length-weighted mean that a drag force integrated over the section sees).
    """
    strakes = section.strakes
    if strakes is None:
        return section.drag_coefficient
    c = strakes.coverage
    return (1.0 - c) * section.drag_coefficient + c * strakes.drag_coefficient


def drag_amplification_at(riser: Riser, s: np.ndarray) -> np.ndarray:
    """VIV drag amplification Cd/Cd0 [-] at arc lengths ``s`` [m] (1 without VIV drag)."""
    s = np.asarray(s, dtype=float)
    if not riser.drag_amplification:
        return np.ones_like(s)
    at, factor = (np.asarray(v, dtype=float) for v in zip(*riser.drag_amplification, strict=True))
    return np.interp(s, at, factor)


#: Diameters :func:`element_properties` gives per element besides the SectionProperties.
_DIAMETERS = ("outer_diameter", "inner_diameter", "drag_diameter", "buoyancy_diameter")


def element_properties(riser: Riser, environment: Environment, mesh: Mesh) -> dict[str, np.ndarray]:
    """Per-element section properties on ``mesh``: every :class:`SectionProperties` field and
    the diameters (``outer_diameter``, ``inner_diameter``, ``drag_diameter``,
    ``buoyancy_diameter``), each an array (n_elements,).

    A uniform section's elements take its :func:`section_properties`; a taper's elements the
    exact mean over the element (:func:`mean_section_properties`) and the diameters at the
    element's midpoint (their mean).
    """
    sections = riser.sections
    rho_c = riser.contents_density
    props = [section_properties(s, rho_c, environment) for s in sections]
    sec = mesh.element_section
    fields = {
        name: np.asarray([getattr(p, name) for p in props], dtype=float)[sec]
        for name in SectionProperties.__dataclass_fields__
    }
    for name in _DIAMETERS:
        fields[name] = np.asarray([getattr(x, name) for x in sections], dtype=float)[sec]
    ends = riser.section_ends
    for index, section in enumerate(sections):
        if section.taper is None:
            continue
        top = ends[index]
        for e in np.flatnonzero(sec == index):
            x0, x1 = mesh.nodes[e] - top, mesh.nodes[e + 1] - top
            mean = mean_section_properties(section, rho_c, environment, x0, x1)
            for name in SectionProperties.__dataclass_fields__:
                fields[name][e] = getattr(mean, name)
            middle = section_at(section, 0.5 * (x0 + x1))
            for name in _DIAMETERS:
                fields[name][e] = getattr(middle, name)
    return fields


def discretise(riser: Riser, environment: Environment, mesh: Mesh) -> DiscreteRiser:
    """Evaluate section properties, effective tension and pressures on ``mesh``.

    The effective tension is integrated exactly: the effective weight is constant in each
    element of a uniform section (the mesh has nodes at section ends and at MWL), and in a
    taper each element carries its exact mean (module docstring).
    """
    sec = mesh.element_section
    s_mid = mesh.midpoints
    z_nodes = riser.top.elevation - mesh.nodes
    z_mid = riser.top.elevation - s_mid
    submerged = z_mid < 0.0
    sections = riser.sections

    def per_element(values) -> np.ndarray:
        return np.asarray(values, dtype=float)[sec]

    fields = element_properties(riser, environment, mesh)
    # node areas: the element below the node, the last node takes the last element
    node_elem = np.minimum(np.arange(mesh.nodes.size), mesh.n_elements - 1)
    a_in_nodes = fields["inner_area"][node_elem]
    a_out_nodes = fields["outer_area"][node_elem]
    ends = riser.section_ends
    for index, section in enumerate(sections):
        if section.taper is None:
            continue
        # the local areas at the taper's nodes (the wall tension of each node)
        for n in np.flatnonzero(sec[node_elem] == index):
            local = section_at(section, mesh.nodes[n] - ends[index])
            a_in_nodes[n] = circle_area(local.inner_diameter)
            a_out_nodes[n] = circle_area(local.outer_diameter)

    w = np.where(submerged, fields["effective_weight_submerged"], fields["effective_weight_in_air"])
    m_dyn = np.where(submerged, fields["dynamic_mass_submerged"], fields["dynamic_mass_in_air"])
    top = riser.top_tension + operating_tension_change(riser, environment)
    tension = top - np.concatenate(([0.0], np.cumsum(w * mesh.element_lengths)))

    p_in, p_out = pipe_pressures(z_nodes, riser, environment)
    wall = wall_tension(tension, p_in, p_out, a_in_nodes, a_out_nodes)
    end_od = end_id = None
    if any(x.taper is not None for x in sections):
        end_od = np.repeat(fields["outer_diameter"][:, None], 2, axis=1)
        end_id = np.repeat(fields["inner_diameter"][:, None], 2, axis=1)
        for index, section in enumerate(sections):
            if section.taper is None:
                continue
            for e in np.flatnonzero(sec == index):
                for side in (0, 1):
                    local = section_at(section, mesh.nodes[e + side] - ends[index])
                    end_od[e, side] = local.outer_diameter
                    end_id[e, side] = local.inner_diameter

    return DiscreteRiser(
        mesh=mesh,
        elevation=z_nodes,
        submerged=submerged,
        outer_diameter=fields["outer_diameter"],
        inner_diameter=fields["inner_diameter"],
        steel_area=fields["steel_area"],
        second_moment=fields["second_moment"],
        bending_stiffness=fields["bending_stiffness"],
        axial_stiffness=fields["axial_stiffness"],
        dynamic_mass=m_dyn,
        effective_weight=w,
        drag_diameter=fields["drag_diameter"],
        drag_coefficient=per_element([section_drag_coefficient(s) for s in sections])
        * drag_amplification_at(riser, s_mid),
        added_mass_coefficient=per_element([s.added_mass_coefficient for s in sections]),
        yield_strength=per_element(
            [s.yield_strength if s.yield_strength is not None else np.nan for s in sections]
        ),
        effective_tension=tension,
        wall_tension=wall,
        internal_pressure=p_in,
        external_pressure=p_out,
        corrosion_allowance=_per_section_or_none(
            [section.corrosion_allowance for section in sections], sec
        ),
        fabrication_tolerance=_per_section_or_none(
            [section.fabrication_tolerance for section in sections], sec
        ),
        fabrication_tolerance_fraction=_per_section_or_none(
            [section.fabrication_tolerance_fraction for section in sections], sec
        ),
        contents_column=contents_column(z_nodes, riser, environment),
        reference_column=reference_column(riser, environment),
        end_outer_diameter=end_od,
        end_inner_diameter=end_id,
    )


def _per_section_or_none(values: list[float], element_section: np.ndarray) -> np.ndarray | None:
    """Per-element array of a per-section value, or None when it is zero everywhere."""
    if not any(values):
        return None
    return np.asarray(values, dtype=float)[element_section]


def effective_tension_at(riser: Riser, environment: Environment, s: float) -> float:
    """Static effective tension at arc length ``s`` [N] (exact: w is constant between the
    section ends and MWL, or a polynomial integrated exactly in a taper), with the operating
    change of a restrained riser."""
    tension = riser.top_tension + operating_tension_change(riser, environment)
    ends = riser.section_ends
    for a, b, index in breakpoints(riser):
        if s <= a:
            break
        submerged = riser.top.elevation - 0.5 * (a + b) < 0.0
        start = ends[index]
        tension -= section_piece_weight(
            riser.sections[index],
            riser.contents_density,
            environment,
            a - start,
            min(s, b) - start,
            submerged,
        )
    return tension


def compression_point(riser: Riser, environment: Environment) -> float | None:
    """First arc length where the static effective tension falls below zero, or None [m].

    Evaluated exactly at section ends and MWL (the tension is linear between them). A margin
    of 1e-9 of the top tension absorbs round-off at the end of a free-hanging riser. The
    operating change of a restrained riser (:func:`operating_tension_change`) is included.
    """
    margin = 1e-9 * abs(riser.top_tension)
    tension = riser.top_tension + operating_tension_change(riser, environment)
    ends = riser.section_ends
    for a, b, index in breakpoints(riser):
        section = riser.sections[index]
        submerged = riser.top.elevation - 0.5 * (a + b) < 0.0
        start = ends[index]
        props = mean_section_properties(
            section, riser.contents_density, environment, a - start, b - start
        )
        w = props.effective_weight_submerged if submerged else props.effective_weight_in_air
        end_tension = tension - w * (b - a)
        if tension < -margin:
            return a
        if end_tension < -margin:
            if section.taper is None:
                return a + tension / w
            # a taper's tension is a polynomial in s, monotone where w > 0: bisect
            lo, hi = a, b
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                if effective_tension_at(riser, environment, mid) < -margin:
                    hi = mid
                else:
                    lo = mid
            return 0.5 * (lo + hi)
        tension = end_tension
    return None
