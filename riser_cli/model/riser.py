"""Riser: sections of pipe, end connections, contents and top tension (frozen, SI, radians).

Arc length s runs from the top connection (s = 0) to the bottom (s = L); sections are listed top
to bottom. Derived properties (areas, EI, masses, effective weight, effective tension) are not
stored here: :mod:`riser_cli.physics.properties` computes them, in one place.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

ConnectionType = Literal["pinned", "fixed", "flex_joint", "free"]


@dataclass(frozen=True)
class EndConnection:
    """How an end of the riser is held.

    Attributes
    ----------
    connection : {"pinned", "fixed", "flex_joint", "free"}
        ``pinned``: no moment (ball joint); ``fixed``: no rotation; ``flex_joint``: rotational
        spring of ``rotational_stiffness`` (or the nonlinear ``moment_angle`` table);
        ``free``: free end (hanging riser, bottom only).
    elevation : float
        z of the end [m] (z = 0 at MWL, up positive).
    rotational_stiffness : float
        Flex-joint stiffness [N*m/rad].
    moment_angle : tuple of (angle [rad], moment [N*m]) or None
        Nonlinear flex-joint law, angles increasing from 0.
    position : tuple of float or None
        [x, y, z] of the end [m], for lines that are not near-vertical.
    angle : float or None
        Top only: hang-off angle from the vertical [rad] of a catenary, for which the case
        layer solved the anchor position and the top tension (``riser.top.angle``).
    azimuth : float
        Top only, with ``angle``: direction from the hang-off to the anchor, from x toward y
        [rad].
    """

    connection: ConnectionType
    elevation: float
    rotational_stiffness: float = 0.0
    moment_angle: tuple[tuple[float, float], ...] | None = None
    position: tuple[float, float, float] | None = None
    angle: float | None = None
    azimuth: float = 0.0

    @property
    def restrains_translation(self) -> bool:
        """True when the end cannot translate (every connection but ``free``)."""
        return self.connection != "free"


@dataclass(frozen=True)
class Strakes:
    """Helical strakes (VIV suppression) on part of a section.

    Attributes
    ----------
    coverage : float
        Fraction of the section's length covered [-], 0 to 1.
    lift_factor : float
        Factor on the lift coefficient of the covered length [-] (0.1: 90 % less lift).
    drag_coefficient : float
        Normal drag coefficient of the covered length [-], on the section's drag diameter.
    """

    coverage: float = 1.0
    lift_factor: float = 0.1
    drag_coefficient: float = 1.6


@dataclass(frozen=True)
class Taper:
    """The lower-end values of a tapered section (stress joint, taper joint).

    Each diameter varies linearly along the section, from the section's own value at its top
    to the value here at its lower end. The mass in air per length scales with the steel area
    (``mass_per_length`` is the value at the top); EI and EA follow the local tube unless the
    section overrides them (then they stay constant).

    Attributes
    ----------
    outer_diameter, inner_diameter : float
        Wall diameters at the lower end [m].
    buoyancy_diameter, drag_diameter : float
        Displaced and drag diameters at the lower end [m] (the outer diameter there unless the
        section gives its own, which then stays constant).
    """

    outer_diameter: float
    inner_diameter: float
    buoyancy_diameter: float
    drag_diameter: float


@dataclass(frozen=True)
class Support:
    """A lateral support of the riser (keel joint, guide frame, centraliser).

    A linear spring on the lateral displacement at one node, in both horizontal planes, acting
    once the displacement magnitude exceeds the contact gap; optionally a rotational spring
    (only without a gap).

    Attributes
    ----------
    name : str
        Label in tables and warnings.
    arc_length : float
        Arc length of the support along the riser [m] (a node of every beam mesh).
    lateral_stiffness : float
        Force per lateral displacement beyond the gap [N/m].
    rotational_stiffness : float
        Moment per rotation [N*m/rad].
    gap : float
        Radial clearance before contact [m]; 0 = a linear spring.
    """

    name: str
    arc_length: float
    lateral_stiffness: float
    rotational_stiffness: float = 0.0
    gap: float = 0.0


@dataclass(frozen=True)
class Section:
    """A length of pipe (or line) along the riser: uniform, or tapered (``taper``).

    All defaults that depend on other fields (drag diameter = outer diameter, mass per length =
    density * steel area, ...) are already resolved by the case loader.

    Attributes
    ----------
    name : str
        Label used in tables.
    length : float
        Length along the riser [m].
    outer_diameter, inner_diameter : float
        Pipe wall diameters [m]; inner 0 = solid.
    youngs_modulus : float
        Young's modulus [Pa].
    density : float
        Wall material density [kg/m^3].
    mass_per_length : float
        Structural mass in air per length, auxiliary lines included [kg/m].
    yield_strength : float or None
        Specified minimum yield strength [Pa].
    drag_diameter : float
        Diameter for Morison drag [m].
    drag_coefficient : float
        Normal drag coefficient [-].
    added_mass_coefficient : float
        Normal added-mass coefficient on the buoyancy diameter [-].
    buoyancy_diameter : float
        Displaced (buoyancy) diameter [m].
    axial_stiffness : float or None
        Override of EA [N].
    bending_stiffness : float or None
        Override of EI [N*m^2].
    tangential_drag_coefficient, tangential_added_mass_coefficient : float
        Coefficients along the line axis (lumped-mass model) [-].
    axial_damping : float
        Axial (structural) damping: tension per unit strain rate [N*s] (lumped-mass model).
    strakes : Strakes or None
        VIV strakes on the section; their drag enters every analysis through
        :func:`riser_cli.physics.properties.section_drag_coefficient`.
    lift_table : tuple of (A/D [-], C_L [-]) or None
        Cross-flow VIV lift coefficient against amplitude ratio for this section; None = the
        VIV analysis' table.
    thermal_expansion : float
        Linear thermal expansion coefficient of the wall alpha [1/K]; default carbon steel.
    poisson_ratio : float
        Poisson's ratio of the wall nu [-] (the end-cap / Poisson term of a restrained pipe).
    corrosion_allowance : float
        Corrosion allowance t_corr [m], taken off the bore side of the wall for the strength
        checks (stresses, DNV-ST-F201 t1 and t2, API RP 2RD); weight, buoyancy and stiffness
        stay on the nominal wall.
    fabrication_tolerance : float
        Fabrication (mill) tolerance of the wall as a length t_fab [m] (DNV-ST-F201 t1).
    fabrication_tolerance_fraction : float
        The same as a fraction of the nominal wall [-] (API 5L / DNV-ST-F101 write 0.125 for
        seamless pipe); the tolerance is ``fabrication_tolerance + fraction * t`` (the case
        layer sets at most one of the two).
    taper : Taper or None
        Lower-end values of a tapered section; None = uniform.
    sn_curve : str or None
        DNV-RP-C203 S-N curve class of the section's fatigue; None = the fatigue settings'.
    """

    name: str
    length: float
    outer_diameter: float
    inner_diameter: float
    youngs_modulus: float
    density: float
    mass_per_length: float
    drag_diameter: float
    drag_coefficient: float
    added_mass_coefficient: float
    buoyancy_diameter: float
    yield_strength: float | None = None
    axial_stiffness: float | None = None
    bending_stiffness: float | None = None
    tangential_drag_coefficient: float = 0.0
    tangential_added_mass_coefficient: float = 0.0
    axial_damping: float = 0.0
    strakes: Strakes | None = None
    lift_table: tuple[tuple[float, float], ...] | None = None
    thermal_expansion: float = 1.17e-5
    poisson_ratio: float = 0.3
    corrosion_allowance: float = 0.0
    fabrication_tolerance: float = 0.0
    fabrication_tolerance_fraction: float = 0.0
    taper: Taper | None = None
    sn_curve: str | None = None

    @property
    def nominal_wall(self) -> float:
        """Nominal wall thickness ``t = (OD - ID) / 2`` [m]."""
        return 0.5 * (self.outer_diameter - self.inner_diameter)

    @property
    def fabrication_allowance(self) -> float:
        """Fabrication tolerance as a length ``t_fab`` [m] (either form of the case)."""
        return self.fabrication_tolerance + self.fabrication_tolerance_fraction * self.nominal_wall


TopTensionKind = Literal["effective", "wall"]


@dataclass(frozen=True)
class BottomMass:
    """A lumped mass at the bottom end (buffer, LMRP).

    Attributes
    ----------
    mass : float
        Mass in air [kg].
    volume : float
        Displaced volume [m^3] (its buoyancy is ``water_density * g * volume``).
    added_mass_coefficient : float
        Added mass as a fraction of the displaced water mass [-].
    """

    mass: float = 0.0
    volume: float = 0.0
    added_mass_coefficient: float = 1.0


AttachmentType = Literal["clump", "buoy", "tether"]


@dataclass(frozen=True)
class Attachment:
    """Something fixed to the line: a clump weight, buoyancy, or a tether to a fixed point.

    Clumps and buoys sit at one point (``arc_length``) or are spread evenly over a length
    (``start`` to ``end``: buoyancy modules along a lazy wave); tethers join the node at
    ``arc_length`` to a fixed ``anchor`` by a linear spring (OTC 5531, "Buoys and Tether").

    Attributes
    ----------
    type : {"clump", "buoy", "tether"}
        Kind of attachment (clump and buoy differ only in name; mass and volume decide).
    name : str
        Label.
    arc_length : float or None
        Arc length of a point attachment or tether node [m].
    start, end : float or None
        Arc-length range of a distributed attachment [m].
    mass : float
        Mass in air, total over the range [kg].
    volume : float
        Displaced volume, total [m^3].
    added_mass_coefficient : float
        Added mass as a fraction of the displaced water mass [-] (normal to the line when
        distributed, in every direction at a point).
    drag_area : float
        Drag coefficient times projected area, total [m^2] (normal to the line when
        distributed, in every direction at a point).
    anchor : tuple of float or None
        Tether: fixed end [x, y, z] [m].
    stiffness : float
        Tether stiffness [N/m].
    length : float
        Tether unstretched length [m]; the tether is slack when shorter.
    """

    type: AttachmentType
    name: str = ""
    arc_length: float | None = None
    start: float | None = None
    end: float | None = None
    mass: float = 0.0
    volume: float = 0.0
    added_mass_coefficient: float = 1.0
    drag_area: float = 0.0
    anchor: tuple[float, float, float] | None = None
    stiffness: float = 0.0
    length: float = 0.0

    @property
    def distributed(self) -> bool:
        """True for an attachment spread over a length."""
        return self.start is not None and self.end is not None


@dataclass(frozen=True)
class Riser:
    """The riser string.

    Attributes
    ----------
    top_tension : float
        Effective tension at s = 0 [N].
    top, bottom : EndConnection
        End connections.
    contents_density : float
        Density of the fluid in the bore [kg/m^3].
    contents_surface_elevation : float
        Elevation of the free surface of the contents column [m] (mud to the top by default).
    sections : tuple of Section
        Top to bottom.
    bottom_mass : BottomMass
        Lumped mass at the bottom end.
    attachments : tuple of Attachment
        Clump weights, buoyancy and tethers (lumped-mass analysis).
    drag_amplification : tuple of (arc length [m], factor [-])
        VIV drag amplification Cd/Cd0 along the riser (linear between the points), set by the
        VIV analysis when ``analyses.viv.drag_amplification`` is on; empty = none.
    contents_temperature : float or None
        Operating temperature of the bore contents [K]; None = the installed (ambient)
        temperature, no thermal load.
    axial_restraint_stiffness : float
        Stiffness of what holds the riser's length against axial growth at the top [N/m], in
        series with the pipe (:func:`riser_cli.physics.properties.restraint_stiffness`):
        ``inf`` for ends fixed to each other (``riser.axial_restraint: fixed``), the
        tensioner's ``compensator_factor * stiffness`` for a linear tensioner, 0 for a
        constant-tension tensioner or a free bottom end (no tension change from growth).
    internal_pressure : float
        Operating (surface) pressure of the contents [Pa] at ``pressure_elevation``; the
        contents' hydrostatic head adds to it below and is taken off above
        (:func:`riser_cli.physics.properties.pipe_pressures`).
    pressure_elevation : float or None
        Reference elevation of the given pressures [m]; None = the top of the riser.
    design_pressure, shut_in_pressure, incidental_pressure : float or None
        The other load cases' pressures at the same reference elevation [Pa]; None = not
        given (incidental: 1.1 x design by default, DNV-ST-F201).
    top_tension_kind : {"effective", "wall"}
        How the case gave the top tension: ``top_tension`` is always the effective tension at
        s = 0; with ``wall`` the case layer converted the given wall tension once
        (:func:`riser_cli.physics.properties.effective_from_wall_tension`).
    supports : tuple of Support
        Lateral supports along the riser, by arc length.
    """

    top_tension: float
    top: EndConnection
    bottom: EndConnection
    contents_density: float
    contents_surface_elevation: float
    sections: tuple[Section, ...]
    bottom_mass: BottomMass = BottomMass()
    attachments: tuple[Attachment, ...] = ()
    drag_amplification: tuple[tuple[float, float], ...] = ()
    contents_temperature: float | None = None
    axial_restraint_stiffness: float = 0.0
    internal_pressure: float = 0.0
    pressure_elevation: float | None = None
    design_pressure: float | None = None
    shut_in_pressure: float | None = None
    incidental_pressure: float | None = None
    top_tension_kind: TopTensionKind = "effective"
    supports: tuple[Support, ...] = ()

    @property
    def length(self) -> float:
        """Total length along the riser [m]."""
        return float(sum(section.length for section in self.sections))

    @property
    def section_ends(self) -> tuple[float, ...]:
        """Arc lengths of the section boundaries, 0 first and L last [m]."""
        ends = [0.0]
        for section in self.sections:
            ends.append(ends[-1] + section.length)
        return tuple(ends)
