"""The case-data section of the report: environment, vessel, riser and design basis, with units.

The numbers are the resolved case (SI inside), converted and labelled through the units table
(:mod:`riser_cli.model.quantities`), so they read in the units of the result tables; the
sections with their derived properties are the table of the ``properties`` analysis, which
follows. The tables are :class:`~riser_cli.model.results.TextTable` blocks: the report writer
lays them out.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from riser_cli.model.case import Case
from riser_cli.model.environment import Spreading, Waves
from riser_cli.model.quantities import to_output, unit_of
from riser_cli.model.results import AnalysisOutput, Block, Code, Inline, Paragraph, TextTable
from riser_cli.model.riser import EndConnection
from riser_cli.model.vessel import HarmonicMotion, RaoMotion
from riser_cli.pipeline.layout import with_unit
from riser_cli.pipeline.vessel_raos import rao_blocks, rao_figures

NAME = "case"
TITLE = "Case data"


def _g(value: float, digits: int = 4) -> str:
    return f"{value:.{digits}g}"


def _value(value: float, quantity: str, digits: int = 4) -> str:
    """``value`` [SI] in the output unit of ``quantity``, with the unit's label (``12.5 kN``)."""
    return with_unit(value, quantity, digits)


def _number(value: float, quantity: str, digits: int = 4) -> str:
    """``value`` [SI] in the output unit of ``quantity``, without the unit (a range's start)."""
    return _g(to_output(value, quantity), digits)


def _point(point: Sequence[float], digits: int = 4) -> str:
    """A point (x, y, z) [m] in output units: ``(x, y, z) m``."""
    quantities = ("position_x", "position_y", "elevation")
    numbers = ", ".join(_number(v, q, digits) for v, q in zip(point, quantities, strict=True))
    return f"({numbers}) {unit_of('elevation').label}"


def _deg(angle: float) -> str:
    """A direction [rad] in its output unit (the current's and the offset's heading)."""
    return _value(angle, "heading")


def environment_rows(case: Case) -> list[tuple[str, str]]:
    """Water, current and waves."""
    env = case.environment
    rows = [
        ("water depth", _value(env.water_depth, "water_depth", 6)),
        ("water density", _value(env.water_density, "density")),
        ("gravity", _value(env.gravity, "gravity", 6)),
    ]
    current = env.current
    if current is None:
        rows.append(("current", "none"))
    else:
        p = current.profile
        if p.type == "uniform":
            text = f"uniform {_value(p.surface_speed, 'current_speed')}"
        elif p.type == "linear":
            text = (
                f"linear, {_value(p.surface_speed, 'current_speed')} at MWL to "
                f"{_value(p.seabed_speed, 'current_speed')} at the sea bed"
            )
        elif p.type == "power_law":
            text = (
                f"power law, {_value(p.surface_speed, 'current_speed')} at MWL, exponent "
                f"{_g(p.exponent, 3)}"
            )
        else:
            text = (
                f"table of {len(p.depths)} depths, {_number(min(p.speeds), 'current_speed')} to "
                f"{_value(max(p.speeds), 'current_speed')}"
            )
        rows.append(("current", f"{text}, toward {_deg(current.heading)}"))
    waves = env.waves
    if waves is None:
        rows.append(("waves", "none"))
    elif waves.type == "combined":
        count = len(waves.partitions)
        rows.append(
            (
                "waves",
                f"multi-directional sea of {count} partitions, Hs = "
                f"{_value(waves.height, 'significant_wave_height')} (root sum of squares)",
            )
        )
        for index, part in enumerate(waves.partitions):
            rows.append((f"waves, partition {index + 1}", wave_text(part)))
    else:
        rows.append(("waves", wave_text(waves)))
    return rows


def spreading_text(spreading: Spreading | None) -> str:
    """``", cos-2s spreading s = 4 over +/-180 deg, 9 equal-energy directions"`` (or "")."""
    if spreading is None:
        return ""
    symbol = "s" if spreading.type == "cos2s" else "n"
    name = "cos-2s" if spreading.type == "cos2s" else "cos^n"
    width = spreading.max_angle
    if width is None:
        width = math.pi if spreading.type == "cos2s" else 0.5 * math.pi
    return (
        f", {name} spreading {symbol} = {_g(spreading.exponent, 4)} over +/-"
        f"{_value(width, 'wave_heading')}, {spreading.directions} "
        f"{spreading.discretisation.replace('_', '-')} directions"
    )


def wave_text(waves: Waves) -> str:
    """One line describing a regular wave, a record or one spectrum (not a combined sea)."""
    if waves.is_regular:
        return (
            f"regular (Airy), H = {_value(waves.height, 'wave_height')}, T = "
            f"{_value(waves.period, 'period')}, toward {_value(waves.heading, 'wave_heading')}"
        )
    if waves.type == "record":
        duration = waves.record_time[-1] - waves.record_time[0] if waves.record_time else 0.0
        return (
            f"elevation record ({waves.record_source}), {len(waves.record_time)} samples over "
            f"{_value(duration, 'time')}, 4 std = "
            f"{_value(waves.height, 'significant_wave_height')}, toward "
            f"{_value(waves.heading, 'wave_heading')}"
        )
    kind = {
        "jonswap": "JONSWAP",
        "pierson_moskowitz": "Pierson-Moskowitz",
        "spectrum_table": "tabulated spectrum",
    }.get(waves.type, waves.type)
    gamma = ""
    if waves.type == "jonswap":
        gamma = (
            f", gamma {_g(waves.gamma, 3)}"
            if waves.gamma is not None
            else ", gamma from Tp / sqrt(Hs) (DNV-RP-C205)"
        )
    return (
        f"{kind}, Hs = {_value(waves.height, 'significant_wave_height')}, Tp = "
        f"{_value(waves.period, 'peak_period')}{gamma}, toward "
        f"{_value(waves.heading, 'wave_heading')}{spreading_text(waves.spreading)}; "
        f"{waves.components} components, seed {waves.seed}"
    )


def vessel_rows(case: Case) -> list[tuple[str, str]]:
    """Offset, motion and tensioner."""
    v = case.vessel
    rows = [
        (
            "mean offset",
            f"{_value(v.offset, 'vessel_offset')} toward {_deg(v.offset_heading)}",
        )
    ]
    motion = v.motion
    if motion is None:
        rows.append(("motion of the top", "none"))
    elif isinstance(motion, HarmonicMotion):
        parts = [
            f"{name} {_value(c.amplitude, 'motion_amplitude')} lagging {_value(c.phase, 'phase')}"
            for name, c in (("surge", motion.surge), ("sway", motion.sway), ("heave", motion.heave))
            if c.amplitude > 0
        ]
        period = f", T = {_value(motion.period, 'period')}" if motion.period is not None else ""
        rows.append(("motion of the top", "harmonic: " + (", ".join(parts) or "none") + period))
    elif isinstance(motion, RaoMotion):
        t = motion.raos
        rows.append(
            (
                "motion of the top",
                f"RAOs ({t.source}): {t.headings.size} headings, periods "
                f"{_value(t.periods[0], 'period')} to {_value(t.periods[-1], 'period')}; "
                f"hang-off point {_point(motion.hang_off)} from the RAO origin",
            )
        )
    tensioner = v.tensioner
    rows.append(
        (
            "tensioner",
            "constant tension"
            if tensioner.type == "constant"
            else f"linear heave compensator, {_value(tensioner.stiffness, 'tensioner_stiffness')}",
        )
    )
    return rows


def _end(end: EndConnection) -> str:
    if end.position is not None:
        text = f"at {_point(end.position, 6)}, {end.connection.replace('_', ' ')}"
    else:
        text = f"z = {_value(end.elevation, 'elevation', 6)}, {end.connection.replace('_', ' ')}"
    if end.connection == "flex_joint":
        text += f", {_value(end.rotational_stiffness, 'rotational_stiffness')}"
        if end.moment_angle:
            text += f" (nonlinear table of {len(end.moment_angle)} points)"
    return text


def riser_rows(case: Case) -> list[tuple[str, str]]:
    """Length, ends, tension, contents, bottom mass."""
    r = case.riser
    rows = [
        (
            "length",
            f"{_value(r.length, 'length', 6)} in {len(r.sections)} "
            f"section{'s' if len(r.sections) > 1 else ''}",
        ),
        ("top connection", _end(r.top)),
        ("bottom connection", _end(r.bottom)),
        ("top tension (effective)", _value(r.top_tension, "top_tension", 6)),
        (
            "contents",
            f"{_value(r.contents_density, 'density')} up to z = "
            f"{_value(r.contents_surface_elevation, 'elevation')}"
            if r.contents_density > 0
            else "none (empty bore)",
        ),
    ]
    if r.contents_temperature is not None:
        restraint = (
            "ends fixed"
            if r.axial_restraint_stiffness == float("inf")
            else f"top restraint {_value(r.axial_restraint_stiffness, 'restraint_stiffness')}"
        )
        rows.append(
            (
                "contents temperature",
                f"{_value(r.contents_temperature, 'temperature', 5)}, sea "
                f"{_value(case.environment.sea_temperature, 'temperature', 5)}; {restraint}",
            )
        )
    if r.bottom_mass.mass > 0 or r.bottom_mass.volume > 0:
        b = r.bottom_mass
        rows.append(
            (
                "bottom mass",
                f"{_value(b.mass, 'mass')}, volume {_value(b.volume, 'volume')}, Ca "
                f"{_g(b.added_mass_coefficient, 3)}",
            )
        )
    if r.attachments:
        rows.append(("attachments", ", ".join(a.name or a.type for a in r.attachments)))
    return rows


def design_basis_rows(case: Case) -> list[tuple[str, str]]:
    """The codes of ``criteria:`` and the fatigue settings."""
    c = case.criteria
    rows = []
    if c.api_rp_2rd is not None:
        q = c.api_rp_2rd
        rows.append(
            (
                "API RP 2RD",
                f"{q.design_case} design case, von Mises <= C_f C_a yield = {q.cf:g} x "
                f"{q.allowable_factor:.4g} yield",
            )
        )
    if c.api_rp_16q is not None:
        p = c.api_rp_16q

        def limit(v):
            return "none" if v is None else _value(v, "angle")

        rows.append(
            (
                "API RP 16Q",
                f"{p.mode.replace('_', ' ')}: von Mises <= {p.stress_fraction:g} yield; flex-joint "
                f"angles upper mean {limit(p.upper_mean_angle)} / max {limit(p.upper_max_angle)}, "
                f"lower mean {limit(p.lower_mean_angle)} / max {limit(p.lower_max_angle)}; "
                f"minimum top tension with N = {p.tensioners}, n = {p.tensioners_failed}, "
                f"R_f = {p.reduction_factor:g}",
            )
        )
    if c.dnv_st_f201 is not None:
        d = c.dnv_st_f201
        rows.append(
            (
                "DNV-ST-F201",
                f"{d.safety_class} safety class (gamma_SC {d.safety_factor:g}), gamma_m "
                f"{d.gamma_m:g}, gamma_F {d.gamma_f:g}, gamma_E {d.gamma_e:g}",
            )
        )
    f = case.fatigue
    if f is not None:
        cells = len(f.scatter_diagram) or 1
        rows.append(
            (
                "fatigue",
                f"DNV-RP-C203 {f.sn_curve} ({f.environment.replace('_', ' ')}), SCF {f.scf:g}, "
                f"DFF {f.design_fatigue_factor:g}, design life {f.design_life:g} years, "
                f"{cells} sea state{'s' if cells > 1 else ''}",
            )
        )
    return rows


def present_case_data(case: Case) -> AnalysisOutput:
    """The report section with the case's input data; its only files are the figures of the
    vessel's RAOs (when the vessel moves by RAOs)."""

    def table(rows: list[tuple[str, str]], title: str = "") -> TextTable:
        return TextTable(("item", "value"), tuple(rows), title=title)

    motion = case.vessel.motion
    figures = rao_figures(motion.raos) if isinstance(motion, RaoMotion) else ()
    source = motion.raos.source if isinstance(motion, RaoMotion) else ""
    blocks: list[Block] = [
        table(environment_rows(case), "Environment"),
        table(vessel_rows(case), "Vessel"),
        *rao_blocks(figures, source),
        Paragraph(
            "(sections and their derived properties: see the section-properties tables below)",
            lead="Riser",
        ),
        table(riser_rows(case)),
    ]
    basis = design_basis_rows(case)
    if basis:
        blocks.append(table(basis, "Design basis"))
    analyses: list[Inline] = ["Analyses asked for: "]
    for index, name in enumerate(case.analyses.names()):
        analyses += [", "] if index else []
        analyses.append(Code(name))
    blocks.append(Paragraph((*analyses, ".")))
    return AnalysisOutput(name=NAME, title=TITLE, summary={}, figures=figures, report=tuple(blocks))
