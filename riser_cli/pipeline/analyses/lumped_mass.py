"""The ``lumped_mass`` analysis: 3-D statics and dynamics of the line.

:func:`solve` runs the lumped-mass solver (:func:`riser_cli.solvers.lumped_mass.solve_lumped_mass`,
a :class:`~riser_cli.solvers.lumped_mass.LumpedMassResult`); :func:`assess` gives its summary,
the per-node envelope of the design checks and the solver's warnings; :func:`present` lays
out the node table, the time histories, the figures and the report section.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from riser_cli.checks.envelope import response_envelope
from riser_cli.checks.fatigue import SECONDS_PER_YEAR
from riser_cli.model.analyses import LumpedMassSettings
from riser_cli.model.case import Case
from riser_cli.model.checks import FatigueAssessment, StationEnvelope
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.quantities import column_name, summary_key, to_output
from riser_cli.model.results import (
    Assessment,
    Block,
    Column,
    Figure,
    FigureRef,
    KeyFigures,
    Paragraph,
    Presentation,
    Series,
    Table,
    TableBlock,
)
from riser_cli.physics.mesh import Mesh
from riser_cli.physics.properties import contents_column, discretise, pipe_pressures
from riser_cli.pipeline.assess_fatigue import lumped_mass_fatigue
from riser_cli.pipeline.case_data import spreading_text
from riser_cli.pipeline.layout import along_riser, with_unit
from riser_cli.pipeline.registry import Analysis, StepProgress
from riser_cli.solvers.lumped_mass import LumpedMassResult, solve_lumped_mass

NAME = "lumped_mass"
TITLE = "Lumped-mass line statics and dynamics"


def solve(
    case: Case, settings: LumpedMassSettings, progress: StepProgress | None = None
) -> LumpedMassResult:
    """Statics, then dynamics over ``duration`` (none for 0), of the case's line; with
    ``fatigue:`` the stress histories at every node too (the case's own sea state)."""
    return solve_lumped_mass(case, settings, stress_histories=case.fatigue is not None)


def assess(
    case: Case,
    settings: LumpedMassSettings,
    result: LumpedMassResult,
    progress: StepProgress | None = None,
) -> Assessment:
    """Summary, the per-node envelope of the design checks, the solver's warnings and, with
    ``fatigue:`` and a duration, the rainflow fatigue at every node over the sea states
    (:func:`riser_cli.pipeline.assess_fatigue.lumped_mass_fatigue`)."""
    out = summary(result)
    fatigue: FatigueAssessment | None = None
    fatigue_warnings: tuple[Diagnostic, ...] = ()
    if case.fatigue is not None:
        fatigue, fatigue_warnings = lumped_mass_fatigue(case, settings, result)
    if fatigue is not None:
        head = fatigue.governing
        life = float(head.life[head.governing_index])
        out["min_fatigue_life_years"] = (
            float(life / SECONDS_PER_YEAR) if math.isfinite(life) else None
        )
        out[summary_key("min_fatigue_life", "arc_length")] = float(
            fatigue.arc_length[head.governing_index]
        )
    return Assessment(
        summary=out,
        envelopes=(check_envelope(case, result),),
        fatigue=() if fatigue is None else (fatigue,),
        warnings=tuple(result.warnings) + tuple(fatigue_warnings),
    )


def _out(value: float, quantity: str) -> float:
    return float(to_output(float(value), quantity))


def _horizontal_distance(result: LumpedMassResult) -> np.ndarray:
    """Horizontal distance of the static nodes from the top, along the top-to-bottom plane."""
    x = result.static.position
    line = result.line
    direction = line.bottom_position[:2] - line.top_position[:2]
    norm = float(np.linalg.norm(direction))
    rel = x[:, :2] - x[0, :2]
    if norm < 1e-9 * max(line.length, 1.0):
        return np.linalg.norm(rel, axis=1)
    return rel @ (direction / norm)


def hang_off_figures(result: LumpedMassResult) -> tuple[float, float] | None:
    """Static top angle [rad] and layback [m] of a line set up by ``riser.top.angle``.

    The angle is the direction of the line's pull on the top support (the top segment's
    tension plus the top node's share of the weight lies along the tangent at the top); the
    layback the horizontal distance from the hang-off to the anchor the case layer placed.
    None for other lines.
    """
    line = result.line
    if line.top_angle is None:
        return None
    top_f = result.static.top_force
    angle = math.atan2(float(np.hypot(top_f[0], top_f[1])), abs(float(top_f[2])))
    layback = float(np.hypot(*(line.bottom_position[:2] - line.top_position[:2])))
    return angle, layback


def summary(result: LumpedMassResult) -> dict:
    """Summary keys of ``analyses.lumped_mass`` (output units)."""
    st = result.static
    out = {
        summary_key("static", "top_tension"): _out(st.top_tension, "top_tension"),
        summary_key("static", "horizontal_tension"): _out(
            st.horizontal_tension, "horizontal_tension"
        ),
        summary_key("static_bottom", "effective_tension"): _out(
            float(np.linalg.norm(st.bottom_force)), "effective_tension"
        ),
        summary_key("static_max", "effective_tension"): _out(
            st.effective_tension.max(), "effective_tension"
        ),
        summary_key("static_min", "effective_tension"): _out(
            st.effective_tension.min(), "effective_tension"
        ),
        summary_key("static_max", "bending_moment"): _out(
            st.bending_moment.max(), "bending_moment"
        ),
        summary_key("static_max", "bending_stress"): _out(
            st.bending_stress.max(), "bending_stress"
        ),
        summary_key("static_max", "von_mises_stress"): _out(
            st.von_mises_stress.max(), "von_mises_stress"
        ),
        summary_key("static_top", "angle"): _out(st.angle[0], "angle"),
        summary_key("static_bottom", "angle"): _out(st.angle[-1], "angle"),
    }
    hang_off = hang_off_figures(result)
    if hang_off is not None:
        out[summary_key("top", "angle")] = _out(hang_off[0], "angle")
        out[column_name("layback")] = _out(hang_off[1], "layback")
    if not math.isnan(st.touchdown_arc_length):
        out[column_name("touchdown_arc_length")] = _out(
            st.touchdown_arc_length, "touchdown_arc_length"
        )
    dyn = result.dynamic
    if dyn is None:
        out[summary_key("max", "effective_tension")] = out[
            summary_key("static_max", "effective_tension")
        ]
        out[summary_key("min", "effective_tension")] = out[
            summary_key("static_min", "effective_tension")
        ]
        out[summary_key("max", "bending_moment")] = out[summary_key("static_max", "bending_moment")]
        out[summary_key("max", "bending_stress")] = out[summary_key("static_max", "bending_stress")]
    else:
        out.update(
            {
                column_name("top_tension", "max"): _out(dyn.top_tension_max, "top_tension"),
                column_name("top_tension", "min"): _out(dyn.top_tension_min, "top_tension"),
                summary_key("max", "effective_tension"): _out(
                    dyn.max_effective_tension, "effective_tension"
                ),
                summary_key("min", "effective_tension"): _out(
                    dyn.min_effective_tension, "effective_tension"
                ),
                summary_key("max", "bending_moment"): _out(
                    dyn.max_bending_moment, "bending_moment"
                ),
                summary_key("max", "bending_stress"): _out(
                    dyn.max_bending_stress, "bending_stress"
                ),
                summary_key("max", "von_mises_stress"): _out(
                    dyn.max_von_mises_stress, "von_mises_stress"
                ),
                summary_key("max_top", "angle"): _out(dyn.max_top_angle, "angle"),
                summary_key("max_bottom", "angle"): _out(dyn.max_bottom_angle, "angle"),
                summary_key("quasi_static_max", "effective_tension"): _out(
                    dyn.quasi_static_max_tension, "effective_tension"
                ),
                "dynamic_tension_amplification": float(dyn.dynamic_tension_amplification),
                summary_key("statistics_start", "time"): dyn.window_start,
                summary_key("statistics_end", "time"): dyn.window_end,
                "wave_components": int(result.wave_components),
            }
        )
    if dyn is None:
        out[summary_key("max_top", "angle")] = out[summary_key("static_top", "angle")]
        out[summary_key("max_bottom", "angle")] = out[summary_key("static_bottom", "angle")]
        out[column_name("top_tension", "max")] = out[summary_key("static", "top_tension")]
        out[column_name("top_tension", "min")] = out[summary_key("static", "top_tension")]
    out["wall_time_s"] = float(result.wall_time_s)
    return out


def _waves_text(case: Case, result: LumpedMassResult) -> str:
    """One sentence on the waves that loaded the line (empty without waves)."""
    waves = case.environment.waves
    if waves is None or result.wave_components == 0:
        return ""
    if waves.type == "regular":
        sea = f"a regular wave H = {waves.height:.4g} m, T = {waves.period:.4g} s"
    elif waves.type == "record":
        sea = (
            f"the wave record {waves.record_source} ({len(waves.record_time)} samples, "
            f"{result.wave_components} Fourier components; linear filtering, OTC 5531 eqs 12-13)"
        )
    elif waves.type == "combined":
        sea = (
            f"a multi-directional sea of {len(waves.partitions)} partitions, "
            f"{result.wave_components} components at their own headings"
        )
    else:
        sea = (
            f"a {waves.type} sea of {result.wave_components} components (seed {waves.seed}"
            f"{spreading_text(waves.spreading)})"
        )
    stretching = {
        "none": "none (kinematics and wetting to MWL)",
        "vertical": "vertical (MWL kinematics up to the instantaneous surface)",
        "wheeler": "Wheeler, to the instantaneous surface",
    }[result.settings.stretching]
    return (
        f" Waves: {sea}, heading {with_unit(waves.heading, 'heading')}; stretching "
        f"{stretching}; nodes below z = {result.wave_cutoff_depth:.4g} m, where the waves have "
        "decayed to 1e-3 of their surface kinematics, feel the current alone."
    )


def check_envelope(case: Case, result: LumpedMassResult) -> StationEnvelope:
    """Per-node extremes for the design checks (:func:`riser_cli.checks.envelope.response_envelope`).

    Effective tension min/max, bending moment and von Mises maxima over the statistics window
    (the statics for ``duration: 0``); wall tension shifted from the effective tension by the
    pressure terms at the static node elevations (the line need not be vertical, so the
    pressures come from the solved shape, not from the arc length); the end angles are the end
    segments' inclinations from the vertical, static (mean) and largest; the stations' elevations
    are the static node z (a catenary's arc length is not its depth).
    """
    line, st = result.line, result.static
    mesh = Mesh(nodes=line.arc_length, element_section=line.segment_section)
    discrete = discretise(case.riser, case.environment, mesh)
    env, dyn = result.envelope, result.dynamic
    t_min = st.effective_tension if env is None else env.tension_min
    t_max = st.effective_tension if env is None else env.tension_max
    moment = st.bending_moment if env is None else env.moment_max
    von_mises = st.von_mises_stress if env is None else env.von_mises_max
    shift = st.wall_tension - st.effective_tension
    z = st.position[:, 2]
    p_in, p_out = pipe_pressures(z, case.riser, case.environment)
    envelope = response_envelope(
        NAME,
        discrete,
        case.riser,
        effective_tension_min=t_min,
        effective_tension_max=t_max,
        bending_moment_max=moment,
        wall_tension_min=t_min + shift,
        wall_tension_max=t_max + shift,
        von_mises_max=von_mises,
        top_angle_mean=float(st.angle[0]),
        top_angle_max=float(st.angle[0] if dyn is None else dyn.max_top_angle),
        bottom_angle_mean=float(st.angle[-1]),
        bottom_angle_max=float(st.angle[-1] if dyn is None else dyn.max_bottom_angle),
    )
    return replace(
        envelope,
        internal_pressure=p_in,
        external_pressure=p_out,
        contents_column=contents_column(z, case.riser, case.environment),
        functional_effective_tension=st.effective_tension,
        # plots and tables put the stations at their true static z, not top z - s
        elevation=z,
    )


def present(
    case: Case,
    settings: LumpedMassSettings,
    result: LumpedMassResult,
    assessment: Assessment,
) -> Presentation:
    """Tables, figures and report blocks of a :class:`LumpedMassResult`."""
    line, st = result.line, result.static
    names = tuple(s.name for s in case.riser.sections)
    n = line.n_nodes
    columns = [
        Column("station", tuple(str(i) for i in range(n))),
        Column("arc_length", line.arc_length),
        Column("section", tuple(names[i] for i in line.node_section)),
        Column("position_x", st.position[:, 0]),
        Column("position_y", st.position[:, 1]),
        Column("elevation", st.position[:, 2]),
        Column("effective_tension", st.effective_tension),
        Column("wall_tension", st.wall_tension),
        Column("bending_moment", st.bending_moment),
        Column("curvature", st.curvature),
        Column("bending_stress", st.bending_stress),
        Column("von_mises_stress", st.von_mises_stress),
        Column("angle", st.angle),
    ]
    env = result.envelope
    if env is not None:
        columns += [
            Column("effective_tension", env.tension_min, "min"),
            Column("effective_tension", env.tension_max, "max"),
            Column("bending_moment", env.moment_max, "max"),
            Column("curvature", env.curvature_max, "max"),
            Column("bending_stress", env.bending_stress_max, "max"),
            Column("von_mises_stress", env.von_mises_max, "max"),
            Column("position_x", env.position_min[:, 0], "min"),
            Column("position_x", env.position_max[:, 0], "max"),
            Column("position_y", env.position_min[:, 1], "min"),
            Column("position_y", env.position_max[:, 1], "max"),
            Column("elevation", env.position_min[:, 2], "min"),
            Column("elevation", env.position_max[:, 2], "max"),
        ]
    window = (
        f" Envelopes (min/max columns) cover t = {result.dynamic.window_start:g} s to "
        f"{result.dynamic.window_end:g} s, after the build-up ramp."
        if result.dynamic is not None
        else ""
    )
    stations = Table(
        name="lumped_mass",
        title="Lumped-mass line: static equilibrium and dynamic envelopes",
        description="One row per node; columns without min/max are the static equilibrium."
        + window,
        columns=tuple(columns),
    )
    tables = [stations]
    figures = []
    horizontal = _horizontal_distance(result)
    shape = Figure(
        name="lumped_mass_shape",
        title="Static shape of the line",
        x_quantity="horizontal_distance",
        y_quantity="elevation",
        series=(Series("static equilibrium", horizontal, st.position[:, 2]),),
        horizontal_lines=((-case.environment.water_depth, "sea bed"), (0.0, "mean water level")),
    )
    figures.append(shape)
    tension = [("static", st.effective_tension, line.arc_length, "-")]
    if env is not None:
        tension += [
            ("dynamic minimum", env.tension_min, line.arc_length, "--"),
            ("dynamic maximum", env.tension_max, line.arc_length, "--"),
        ]
    figures.append(
        along_riser(
            "lumped_mass_tension",
            "Effective tension along the line",
            "effective_tension",
            tension,
            against="arc_length",
            limits=((0.0, "zero tension"),),
        )
    )
    hist, dynamic = result.history, result.dynamic
    if hist is not None and dynamic is not None:  # (both come with the dynamics)
        hcols = [
            Column("time", hist.time),
            Column("top_tension", hist.top_tension),
            Column("position_x", hist.top_position[:, 0], "top"),
            Column("position_y", hist.top_position[:, 1], "top"),
            Column("elevation", hist.top_position[:, 2], "top"),
            Column("touchdown_arc_length", hist.touchdown_arc_length),
            Column("position_x", hist.touchdown_x, "touchdown"),
        ]
        for k, node in enumerate(hist.nodes):
            tag = f"at_{line.arc_length[node]:.6g}m"
            hcols += [
                Column("position_x", hist.position[:, k, 0], tag),
                Column("position_y", hist.position[:, k, 1], tag),
                Column("elevation", hist.position[:, k, 2], tag),
                Column("effective_tension", hist.effective_tension[:, k], tag),
                Column("bending_moment", hist.bending_moment[:, k], tag),
            ]
        tables.append(
            Table(
                name="lumped_mass_history",
                title="Lumped-mass time histories",
                description="One row per output time, the build-up ramp included; columns "
                "at_<s>m belong to the node at arc length s.",
                columns=tuple(hcols),
            )
        )
        figures.append(
            Figure(
                name="lumped_mass_top_tension",
                title="Top tension in time",
                x_quantity="time",
                y_quantity="top_tension",
                y_label="Top tension (magnitude of the pull on the top node)",
                series=(Series("top tension", hist.time, hist.top_tension),),
                vertical_lines=((dynamic.window_start, "end of ramp"),),
            )
        )
    used = result.settings  # as the solver ran them
    scheme = (
        "Houbolt's scheme"
        if used.scheme == "houbolt"
        else f"generalized-alpha (rho_inf = {used.spectral_radius:g})"
    )
    top_mode = (
        "held at the hang-off point"
        if line.top_mode == "position"
        else "held horizontally, with the tensioner force vertically"
    )
    text = (
        f"Lumped-mass model (van den Boom, Dekker & van Elsacker, OTC 5531, 1987): "
        f"{n - 1} segments, {n} nodes; axial elasticity, bending from the angle between "
        "successive segments, Morison drag and added mass in local axes, sea-bed springs. "
        f"The top is {top_mode}. Static equilibrium by Newton iterations "
        f"({result.static_iterations} iterations)"
    )
    if result.dynamic is not None:
        d = result.dynamic
        text += (
            f"; then {d.steps} time steps of {used.time_step:g} s by {scheme} "
            f"({d.newton_iterations / max(d.steps, 1):.2f} Newton iterations per step). "
            f"Statistics cover t = {d.window_start:g} s to {d.window_end:g} s. The dynamic "
            "tension amplification is the maximum dynamic tension over the largest static "
            "tension with the top at its extreme excursions (OTC 5531)."
        )
        text += _waves_text(case, result)
    else:
        text += "; statics only (duration 0)."
    rows = [
        ("Static top tension", st.top_tension, "top_tension"),
        ("Static horizontal tension", st.horizontal_tension, "horizontal_tension"),
        ("Static maximum effective tension", st.effective_tension.max(), "effective_tension"),
        ("Static maximum bending moment", st.bending_moment.max(), "bending_moment"),
        ("Static top angle", st.angle[0], "angle"),
    ]
    if not math.isnan(st.touchdown_arc_length):
        rows.append(("Touch-down point (static)", st.touchdown_arc_length, "touchdown_arc_length"))
    hang_off = hang_off_figures(result)
    if hang_off is not None and result.line.top_angle is not None:
        rows += [
            ("Hang-off angle (static)", hang_off[0], "angle"),
            ("Layback, hang-off to anchor", hang_off[1], "layback"),
        ]
        text += (
            f" The anchor was placed for a hang-off angle of "
            f"{with_unit(result.line.top_angle, 'angle')} (riser.top.angle) by the elastic "
            "catenary with sea-bed contact, which also gave the top tension; the statics with "
            "the line's bending stiffness and the sea-bed springs give the angle above."
        )
    if result.dynamic is not None:
        d = result.dynamic
        rows += [
            ("Top tension, maximum", d.top_tension_max, "top_tension"),
            ("Top tension, minimum", d.top_tension_min, "top_tension"),
            ("Maximum effective tension", d.max_effective_tension, "effective_tension"),
            ("Minimum effective tension", d.min_effective_tension, "effective_tension"),
            ("Maximum bending moment", d.max_bending_moment, "bending_moment"),
            ("Maximum bending stress", d.max_bending_stress, "bending_stress"),
            (
                "Dynamic tension amplification",
                d.dynamic_tension_amplification,
                "dynamic_tension_amplification",
            ),
        ]
    report: list[Block] = [
        Paragraph(text),
        KeyFigures(rows=tuple(rows)),
        FigureRef("lumped_mass_shape"),
        FigureRef("lumped_mass_tension"),
    ]
    if hist is not None:
        report.append(FigureRef("lumped_mass_top_tension"))
    report.append(TableBlock(stations, max_rows=12))
    return Presentation(tables=tuple(tables), figures=tuple(figures), report=tuple(report))


ANALYSIS: Analysis[LumpedMassSettings, LumpedMassResult] = Analysis(
    name=NAME,
    title=TITLE,
    settings=LumpedMassSettings,
    solve=solve,
    assess=assess,
    present=present,
)
