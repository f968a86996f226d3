"""The one table of result quantities and their output units.

CSV headers (``<quantity>[_<statistic>]_<unit>``), summary keys, report tables and the docs
(``docs/results.md``) are all generated from :data:`QUANTITIES`. Values inside the package are SI
(N, m, Pa, rad, s); :func:`to_output` converts to the output unit at the edge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Unit:
    """An output unit.

    Attributes
    ----------
    suffix : str
        Spelling in column names and summary keys (``kN``, ``kNm``, ``MPa``).
    label : str
        Spelling in reports and plot axes (``kN``, ``kN·m``, ``MPa``).
    si_per_unit : float
        Size of one output unit in SI (1 kN = 1000 N).
    """

    suffix: str
    label: str
    si_per_unit: float


UNITS: dict[str, Unit] = {
    unit.suffix: unit
    for unit in (
        Unit("", "-", 1.0),
        Unit("m", "m", 1.0),
        Unit("mm", "mm", 1.0e-3),
        Unit("m2", "m²", 1.0),
        Unit("m4", "m⁴", 1.0),
        Unit("kg", "kg", 1.0),
        Unit("kg_m", "kg/m", 1.0),
        Unit("N_m", "N/m", 1.0),
        Unit("kN", "kN", 1.0e3),
        Unit("kNm", "kN·m", 1.0e3),
        Unit("kNm2", "kN·m²", 1.0e3),
        Unit("MPa", "MPa", 1.0e6),
        Unit("deg", "deg", math.pi / 180.0),
        Unit("s", "s", 1.0),
        Unit("Hz", "Hz", 1.0),
        Unit("rad_s", "rad/s", 1.0),
        Unit("m_s", "m/s", 1.0),
        Unit("pct", "%", 0.01),
        Unit("1_m", "1/m", 1.0),
        Unit("1_yr", "1/year", 1.0 / 31557600.0),
        Unit("yr", "year", 31557600.0),
        Unit("hz", "Hz", 1.0),
        # frequency-domain analysis (issue 5)
        Unit("m_m", "m/m", 1.0),
        Unit("deg_m", "deg/m", math.pi / 180.0),
        Unit("m2_s_rad", "m²·s/rad", 1.0),
        Unit("MPa2_s_rad", "MPa²·s/rad", 1.0e12),
        # case data of the report (issue 15)
        Unit("kg_m3", "kg/m³", 1.0),
        Unit("m_s2", "m/s²", 1.0),
        Unit("m3", "m³", 1.0),
        Unit("t", "t", 1.0e3),
        Unit("kN_m", "kN/m", 1.0e3),
        # 1 kN·m/deg = 1000 N·m per pi/180 rad
        Unit("kNm_deg", "kN·m/deg", 1.0e3 * 180.0 / math.pi),
        # temperature (issue 17): absolute temperatures and their differences in kelvin
        Unit("K", "K", 1.0),
    )
}


@dataclass(frozen=True)
class QuantitySpec:
    """A result quantity.

    Attributes
    ----------
    name : str
        Snake-case name, the stem of column names and summary keys.
    unit : str
        Output unit suffix (key of :data:`UNITS`); ``""`` for plain numbers and text.
    description : str
        What it is, for the docs and the report.
    """

    name: str
    unit: str
    description: str


def _q(name: str, unit: str, description: str) -> QuantitySpec:
    return QuantitySpec(name, unit, description)


QUANTITIES: dict[str, QuantitySpec] = {
    q.name: q
    for q in (
        # stations and geometry
        _q("arc_length", "m", "Arc length from the top connection, s = 0 at the top"),
        _q("elevation", "m", "Elevation z above mean water level (negative below)"),
        _q("section", "", "Name of the section the station lies in"),
        _q("station", "", "Station (node) index along the riser, 0 at the top"),
        # section properties
        _q("length", "m", "Length along the riser"),
        _q("outer_diameter", "m", "Outer diameter of the pipe wall"),
        _q("inner_diameter", "m", "Inner (bore) diameter"),
        _q("wall_thickness", "mm", "Wall thickness of the pipe (fatigue thickness effect)"),
        _q("steel_area", "m2", "Wall cross-section area pi/4 (OD^2 - ID^2)"),
        _q("inner_area", "m2", "Bore area pi/4 ID^2"),
        _q("second_moment", "m4", "Second moment of area pi/64 (OD^4 - ID^4)"),
        _q("bending_stiffness", "kNm2", "Bending stiffness EI"),
        _q("axial_stiffness", "kN", "Axial stiffness EA"),
        _q("structural_mass", "kg_m", "Structural mass per length in air"),
        _q("contents_mass", "kg_m", "Mass of the bore contents per length"),
        _q("added_mass", "kg_m", "Hydrodynamic added mass per length"),
        _q("dynamic_mass", "kg_m", "Mass per length for dynamics: structural + contents + added"),
        _q("effective_weight", "N_m", "Effective (submerged) weight per length"),
        _q("section_weight", "kN", "Effective weight of the whole section"),
        _q("weight", "kN", "Effective (submerged) weight"),
        _q("drag_diameter", "m", "Diameter used for Morison drag"),
        _q("buoyancy_diameter", "m", "Displaced diameter (buoyancy modules included)"),
        _q("drag_coefficient", "", "Normal drag coefficient"),
        _q("added_mass_coefficient", "", "Normal added-mass coefficient"),
        _q("yield_strength", "MPa", "Specified minimum yield strength"),
        # forces and pressures
        _q("effective_tension", "kN", "Effective tension (wall tension corrected for pressure)"),
        _q("wall_tension", "kN", "True wall tension carried by the pipe wall"),
        _q("internal_pressure", "MPa", "Pressure of the bore contents"),
        _q("external_pressure", "MPa", "Hydrostatic pressure of the sea outside"),
        _q("tension_ratio", "", "Top tension / effective weight of the riser"),
        # response along the riser (shared by the static and dynamic analyses)
        _q("displacement_x", "m", "Horizontal displacement along x"),
        _q("displacement_y", "m", "Horizontal displacement along y"),
        _q("displacement", "m", "Horizontal displacement magnitude sqrt(x^2 + y^2)"),
        _q("angle", "deg", "Inclination from the vertical"),
        _q("slope", "", "dv/ds, the slope of the deflected riser"),
        _q("curvature", "1_m", "Curvature d2v/ds2"),
        _q("bending_moment", "kNm", "Bending moment"),
        _q("shear_force", "kN", "Shear force"),
        _q("bending_stress", "MPa", "Bending stress at the outer fibre M D/(2I)"),
        _q("axial_stress", "MPa", "Axial stress T_wall / A_s"),
        _q("hoop_stress", "MPa", "Hoop stress at the outer fibre (Lame)"),
        _q("radial_stress", "MPa", "Radial stress at the outer fibre (Lame)"),
        _q("von_mises_stress", "MPa", "Von Mises equivalent stress"),
        _q("current_speed", "m_s", "Current speed"),
        _q("support", "", "Name of a lateral support (riser.supports)"),
        _q("support_reaction", "kN", "Lateral reaction of a support on the riser (magnitude)"),
        _q("reaction", "kN", "Lateral reaction of a support (summary keys support_N_reaction)"),
        _q("support_reaction_x", "kN", "Lateral reaction of a support on the riser along x"),
        _q("support_reaction_y", "kN", "Lateral reaction of a support on the riser along y"),
        _q("support_moment", "kNm", "Reaction moment of a support's rotational spring"),
        _q("in_contact", "", "The support's contact gap is closed (1) or open (0)"),
        _q("load_per_length", "N_m", "Distributed load per length"),
        # modes and frequencies
        _q("method", "", "Solution method"),
        _q("mode", "", "Mode number"),
        _q("period", "s", "Period"),
        _q("frequency", "hz", "Frequency"),
        _q("angular_frequency", "rad_s", "Angular frequency"),
        _q("damping_ratio", "pct", "Damping ratio as a percentage of critical"),
        _q("time", "s", "Time"),
        # time domain
        _q("relative_change", "pct", "Change relative to a reference run"),
        _q("time_step", "s", "Time step of the integration"),
        _q("element_length", "m", "Length of the longest element of the mesh"),
        # extreme statistics of several seeds (issue 18)
        _q("seed", "", "Wave seed of one realisation of a random sea"),
        _q("storm_duration", "s", "Duration of the design storm of the extreme statistics"),
        _q("record_duration", "s", "Length of the statistics window of one simulated record"),
        # checks
        _q("utilisation", "", "Utilisation of a design-code limit (1 = at the limit)"),
        _q("code", "", "Design code (criteria key)"),
        # fatigue
        _q("fatigue_damage_rate", "1_yr", "Palmgren-Miner fatigue damage per year"),
        _q("fatigue_life", "yr", "Fatigue life 1 / damage per year"),
        # static analysis: method comparison
        _q("depth_fraction", "pct", "Depth below MWL as a fraction of the water depth"),
        _q("relative_difference", "pct", "Relative difference from the reference answer"),
        # natural frequency comparisons
        _q(
            "top_tension",
            "kN",
            "Tension at the top: the effective tension at s = 0 (beam-column analyses) or the magnitude of the line's pull on its top support (lumped mass)",
        ),
        _q("reference_period", "s", "Published natural period a computed one is compared with"),
        _q("source", "", "Where a reference value comes from"),
        # batches and Monte Carlo
        _q("value", "", "A value in the unit its column name or axis label gives (batch tables)"),
        _q("probability_density", "", "Probability density, per unit of the variable"),
        _q("sensitivity_index", "", "Sensitivity index (rank correlation or Sobol' index)"),
        # waves, vessel motion and frequency-domain response (issue 5)
        _q("wave_amplitude", "m", "Amplitude of a wave component"),
        _q("wave_spectral_density", "m2_s_rad", "Wave elevation spectral density S(w), one-sided"),
        _q(
            "displacement_spectral_density",
            "m2_s_rad",
            "Spectral density of the horizontal displacement along its major axis",
        ),
        _q(
            "bending_stress_spectral_density",
            "MPa2_s_rad",
            "Spectral density of the bending stress along the moment's major axis",
        ),
        _q("zero_crossing_period", "s", "Zero-up-crossing period of a response, 2 pi sqrt(m0/m2)"),
        _q("surge_rao", "m_m", "Surge RAO amplitude per unit wave amplitude"),
        _q("sway_rao", "m_m", "Sway RAO amplitude per unit wave amplitude"),
        _q("heave_rao", "m_m", "Heave RAO amplitude per unit wave amplitude"),
        _q("roll_rao", "deg_m", "Roll RAO amplitude per unit wave amplitude"),
        _q("pitch_rao", "deg_m", "Pitch RAO amplitude per unit wave amplitude"),
        _q("yaw_rao", "deg_m", "Yaw RAO amplitude per unit wave amplitude"),
        _q(
            "rao_translation",
            "m_m",
            "Translation RAO amplitude (surge, sway, heave) per unit wave amplitude",
        ),
        _q(
            "rao_rotation",
            "deg_m",
            "Rotation RAO amplitude (roll, pitch, yaw) per unit wave amplitude",
        ),
        _q("phase", "deg", "Phase lag relative to the wave elevation at the vessel"),
        _q("surge_phase", "deg", "Surge RAO phase lag"),
        _q("sway_phase", "deg", "Sway RAO phase lag"),
        _q("heave_phase", "deg", "Heave RAO phase lag"),
        _q("roll_phase", "deg", "Roll RAO phase lag"),
        _q("pitch_phase", "deg", "Pitch RAO phase lag"),
        _q("yaw_phase", "deg", "Yaw RAO phase lag"),
        # lumped-mass lines
        _q("horizontal_tension", "kN", "Horizontal part of the line's pull on its top support"),
        _q("touchdown_arc_length", "m", "Arc length from the top of the first sea-bed contact"),
        _q("layback", "m", "Horizontal distance from the hang-off to the anchor"),
        _q(
            "dynamic_tension_amplification",
            "",
            "Maximum dynamic tension / maximum quasi-static tension",
        ),
        _q("position_x", "m", "x coordinate"),
        _q("position_y", "m", "y coordinate"),
        _q(
            "horizontal_distance",
            "m",
            "Horizontal distance from the top in the vertical plane through the ends",
        ),
        # fatigue sea states and the report (issue 7)
        _q("sea_state", "", "Sea state of the fatigue scatter diagram"),
        _q("analysis", "", "Analysis that gave the values"),
        _q("significant_wave_height", "m", "Significant wave height Hs of a sea state"),
        _q("peak_period", "s", "Spectral peak period Tp of a sea state"),
        _q("probability", "", "Probability of occurrence"),
        _q("wave_heading", "deg", "Direction of travel of the waves, from +x toward +y"),
        _q(
            "fatigue_stress",
            "MPa",
            "Axial stress at a point of the wall from wall tension and bending, SCF not applied",
        ),
        _q("wall_angle", "deg", "Angle around the pipe wall from the local x axis toward y"),
        _q("fatigue_damage_share", "pct", "Share of the long-term fatigue damage at a station"),
        # operability envelope
        _q("vessel_offset", "m", "Mean vessel offset along the current (negative: up-current)"),
        _q(
            "offset_fraction",
            "pct",
            "Mean vessel offset along the current as a fraction of the water depth (negative: up-current)",
        ),
        # vortex-induced vibration (issue 16)
        _q("direction", "", "Direction of the VIV response: cross_flow or in_line"),
        _q("excited", "", "1 when the mode is excited, 0 when not"),
        _q("power_in_start", "m", "Arc length of the top of the mode's VIV power-in zone"),
        _q("power_in_end", "m", "Arc length of the bottom of the mode's VIV power-in zone"),
        _q("reduced_velocity", "", "Reduced velocity U / (f D)"),
        _q("time_share", "", "Fraction of the time a VIV mode responds"),
        _q("modal_amplitude", "m", "VIV amplitude of a mode at its antinode"),
        _q(
            "amplitude_ratio",
            "",
            "VIV amplitude over the hydrodynamic diameter A/D (rms: root-mean-square amplitude)",
        ),
        _q("drag_amplification", "", "VIV drag amplification Cd / Cd0"),
        _q("stress_range", "MPa", "Bending stress range of the VIV response"),
        _q("surface_speed", "m_s", "Current speed at the mean water level"),
        _q("current_scale", "", "Factor on the case's current profile"),
        # case data of the report: the inputs shown with their units (issue 15)
        _q("water_depth", "m", "Water depth from mean water level to the sea bed"),
        _q("density", "kg_m3", "Mass density (sea water, bore contents)"),
        _q("gravity", "m_s2", "Acceleration of gravity"),
        _q("heading", "deg", "Direction of the current or of the vessel offset, from +x toward +y"),
        _q("wave_height", "m", "Height of a regular wave, crest to trough"),
        _q("motion_amplitude", "m", "Amplitude of a harmonic motion of the vessel"),
        _q("tensioner_stiffness", "kN_m", "Heave stiffness of a linear tensioner"),
        _q(
            "tensioner_stroke",
            "m",
            "Riser top's vertical motion relative to the vessel at the tensioner, from neutral",
        ),
        _q("set_down", "m", "Set-down of a tension-leg platform at its offset"),
        _q("rotational_stiffness", "kNm_deg", "Rotational stiffness of a flex joint"),
        _q("mass", "t", "Mass of a lumped item (the bottom assembly)"),
        _q("volume", "m3", "Displaced volume of a lumped item"),
        # temperature (issue 17)
        _q("temperature", "K", "Absolute temperature (contents, sea)"),
        _q("temperature_change", "K", "Rise of the wall temperature from installation"),
        _q(
            "restraint_stiffness",
            "kN_m",
            "Axial stiffness resisting the riser's growth: pipe and top restraint in series",
        ),
        _q(
            "operating_tension_change",
            "kN",
            "Change of effective tension of a restrained riser from installation to operation",
        ),
    )
}


def unit_of(quantity: str) -> Unit:
    """Output unit of ``quantity`` (KeyError names the quantity if it is not in the table)."""
    try:
        return UNITS[QUANTITIES[quantity].unit]
    except KeyError as exc:
        raise KeyError(f"quantity {quantity!r} is not in riser_cli.model.quantities") from exc


def column_name(quantity: str, statistic: str | None = None) -> str:
    """CSV column / summary key for ``quantity``: ``<quantity>[_<statistic>]_<unit>``.

    >>> column_name("effective_tension", "max")
    'effective_tension_max_kN'
    """
    unit = unit_of(quantity).suffix
    stem = quantity if statistic is None else f"{quantity}_{statistic}"
    return f"{stem}_{unit}" if unit else stem


def summary_key(prefix: str, quantity: str, statistic: str | None = None) -> str:
    """Summary key ``<prefix>_<quantity>[_<statistic>]_<unit>``, e.g. ``top_effective_tension_kN``."""
    name = column_name(quantity, statistic)
    return f"{prefix}_{name}" if prefix else name


def to_output(value, quantity: str):
    """Convert an SI value (scalar or array) of ``quantity`` to its output unit."""
    return value / unit_of(quantity).si_per_unit
