"""The case-data section of the report: environment, vessel, riser and design basis, with units.

The numbers are the resolved case (SI inside, shown in the engineering units of the result
tables); the sections with their derived properties are the table of the ``properties``
analysis, which follows.
"""

from __future__ import annotations

import math

from riser_cli.model.case import Case
from riser_cli.model.results import AnalysisOutput, Paragraph
from riser_cli.model.riser import EndConnection
from riser_cli.model.vessel import HarmonicMotion, RaoMotion

NAME = "case"
TITLE = "Case data"


def _g(value: float, digits: int = 4) -> str:
    return f"{value:.{digits}g}"


def _table(rows: list[tuple[str, str]]) -> str:
    lines = ["| item | value |", "|---|---|"]
    lines += [f"| {item} | {value} |" for item, value in rows]
    return "\n".join(lines)


def _deg(angle: float) -> str:
    return f"{math.degrees(angle):.4g} deg"


def environment_rows(case: Case) -> list[tuple[str, str]]:
    """Water, current and waves."""
    env = case.environment
    rows = [
        ("water depth", f"{_g(env.water_depth, 6)} m"),
        ("water density", f"{_g(env.water_density)} kg/m³"),
        ("gravity", f"{_g(env.gravity, 6)} m/s²"),
    ]
    current = env.current
    if current is None:
        rows.append(("current", "none"))
    else:
        p = current.profile
        if p.type == "uniform":
            text = f"uniform {_g(p.surface_speed)} m/s"
        elif p.type == "linear":
            text = (
                f"linear, {_g(p.surface_speed)} m/s at MWL to {_g(p.seabed_speed)} m/s at the "
                "sea bed"
            )
        elif p.type == "power_law":
            text = f"power law, {_g(p.surface_speed)} m/s at MWL, exponent {_g(p.exponent, 3)}"
        else:
            text = (
                f"table of {len(p.depths)} depths, {_g(min(p.speeds))} to {_g(max(p.speeds))} m/s"
            )
        rows.append(("current", f"{text}, toward {_deg(current.heading)}"))
    waves = env.waves
    if waves is None:
        rows.append(("waves", "none"))
    elif waves.is_regular:
        rows.append(
            (
                "waves",
                f"regular (Airy), H = {_g(waves.height)} m, T = {_g(waves.period)} s, toward "
                f"{_deg(waves.heading)}",
            )
        )
    elif waves.type == "record":
        duration = waves.record_time[-1] - waves.record_time[0] if waves.record_time else 0.0
        rows.append(
            (
                "waves",
                f"elevation record ({waves.record_source}), {len(waves.record_time)} samples over "
                f"{_g(duration)} s, 4 std = {_g(waves.height)} m, toward {_deg(waves.heading)}",
            )
        )
    else:
        kind = {
            "jonswap": "JONSWAP",
            "pierson_moskowitz": "Pierson-Moskowitz",
            "spectrum_table": "tabulated spectrum",
        }[waves.type]
        gamma = ""
        if waves.type == "jonswap":
            gamma = (
                f", gamma {_g(waves.gamma, 3)}"
                if waves.gamma is not None
                else ", gamma from Tp / sqrt(Hs) (DNV-RP-C205)"
            )
        rows.append(
            (
                "waves",
                f"{kind}, Hs = {_g(waves.height)} m, Tp = {_g(waves.period)} s{gamma}, toward "
                f"{_deg(waves.heading)}; {waves.components} components, seed {waves.seed}",
            )
        )
    return rows


def vessel_rows(case: Case) -> list[tuple[str, str]]:
    """Offset, motion and tensioner."""
    v = case.vessel
    rows = [("mean offset", f"{_g(v.offset)} m toward {_deg(v.offset_heading)}")]
    motion = v.motion
    if motion is None:
        rows.append(("motion of the top", "none"))
    elif isinstance(motion, HarmonicMotion):
        parts = [
            f"{name} {_g(c.amplitude)} m lagging {_deg(c.phase)}"
            for name, c in (("surge", motion.surge), ("sway", motion.sway), ("heave", motion.heave))
            if c.amplitude > 0
        ]
        period = f", T = {_g(motion.period)} s" if motion.period is not None else ""
        rows.append(("motion of the top", "harmonic: " + (", ".join(parts) or "none") + period))
    elif isinstance(motion, RaoMotion):
        t = motion.raos
        x, y, z = motion.hang_off
        rows.append(
            (
                "motion of the top",
                f"RAOs ({t.source}): {t.headings.size} headings, periods {_g(t.periods[0])} s to "
                f"{_g(t.periods[-1])} s; hang-off point ({_g(x)}, {_g(y)}, {_g(z)}) m",
            )
        )
    tensioner = v.tensioner
    rows.append(
        (
            "tensioner",
            "constant tension"
            if tensioner.type == "constant"
            else f"linear heave compensator, {_g(tensioner.stiffness / 1e3)} kN/m",
        )
    )
    return rows


def _end(end: EndConnection) -> str:
    if end.position is not None:
        x, y, z = end.position
        text = f"at ({_g(x, 6)}, {_g(y, 6)}, {_g(z, 6)}) m, {end.connection.replace('_', ' ')}"
    else:
        text = f"z = {_g(end.elevation, 6)} m, {end.connection.replace('_', ' ')}"
    if end.connection == "flex_joint":
        text += f", {_g(end.rotational_stiffness * math.pi / 180.0 / 1e3)} kN·m/deg"
        if end.moment_angle:
            text += f" (nonlinear table of {len(end.moment_angle)} points)"
    return text


def riser_rows(case: Case) -> list[tuple[str, str]]:
    """Length, ends, tension, contents, bottom mass."""
    r = case.riser
    rows = [
        (
            "length",
            f"{_g(r.length, 6)} m in {len(r.sections)} section{'s' if len(r.sections) > 1 else ''}",
        ),
        ("top connection", _end(r.top)),
        ("bottom connection", _end(r.bottom)),
        ("top tension (effective)", f"{_g(r.top_tension / 1e3, 6)} kN"),
        (
            "contents",
            f"{_g(r.contents_density)} kg/m³ up to z = {_g(r.contents_surface_elevation)} m"
            if r.contents_density > 0
            else "none (empty bore)",
        ),
    ]
    if r.bottom_mass.mass > 0 or r.bottom_mass.volume > 0:
        b = r.bottom_mass
        rows.append(
            (
                "bottom mass",
                f"{_g(b.mass / 1e3)} t, volume {_g(b.volume)} m³, Ca {_g(b.added_mass_coefficient, 3)}",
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
            return "none" if v is None else _deg(v)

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
    """The report section with the case's input data (no files)."""
    blocks = [
        Paragraph("**Environment**\n\n" + _table(environment_rows(case))),
        Paragraph("**Vessel**\n\n" + _table(vessel_rows(case))),
        Paragraph(
            "**Riser** (sections and their derived properties: see the section-properties "
            "tables below)\n\n" + _table(riser_rows(case))
        ),
    ]
    basis = design_basis_rows(case)
    if basis:
        blocks.append(Paragraph("**Design basis**\n\n" + _table(basis)))
    analyses = ", ".join(f"`{n}`" for n in case.analyses.names())
    blocks.append(Paragraph(f"Analyses asked for: {analyses}."))
    return AnalysisOutput(name=NAME, title=TITLE, summary={}, report=tuple(blocks))
