"""The ``static`` analysis: solve (:func:`run_static`), assess (summary, envelope) and present
(tables, figures, report) its static states."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from riser_cli.checks.envelope import response_envelope
from riser_cli.model.analyses import StaticSettings
from riser_cli.model.case import Case
from riser_cli.model.quantities import summary_key, to_output
from riser_cli.model.results import (
    Assessment,
    Block,
    Column,
    Figure,
    FigureRef,
    KeyFigures,
    Paragraph,
    Presentation,
    Strong,
    Table,
    TableBlock,
)
from riser_cli.physics.current import current_speed
from riser_cli.pipeline.layout import Line, along_riser
from riser_cli.pipeline.registry import Analysis, StepProgress
from riser_cli.solvers.static import MethodComparison, StaticAnalysis, StaticResult, run_static

NAME = "static"
TITLE = "Static analysis: vessel offset and current"
#: Pascal per lb/in² (the paper's stress unit, quoted beside MPa in the comparison).
PSI = 6894.757293168


def solve(case: Case, settings: StaticSettings, progress: StepProgress | None) -> StaticAnalysis:
    """Every method of ``settings``, the mesh check and the kirk/fe comparison.

    Returns
    -------
    StaticAnalysis
        Per-method results; its ``.first`` is the :class:`StaticResult` of the first method
        that gave numbers (None when every method is outside its assumptions), the state the
        summary keys, the envelope and the key figures hold.
    """
    return run_static(case, settings)


def method_summary(result: StaticResult) -> dict:
    """Summary keys of one method (``docs/results.md``), output units."""
    tension = result.effective_tension
    index = result.max_bending_stress_index
    out = {
        summary_key("max", "bending_stress"): float(
            to_output(result.stresses.bending[index], "bending_stress")
        ),
        summary_key("max_bending_stress", "arc_length"): float(result.arc_length[index]),
        summary_key("max", "von_mises_stress"): float(
            to_output(result.stresses.von_mises.max(), "von_mises_stress")
        ),
        summary_key("max", "displacement"): float(result.displacement_magnitude.max()),
        summary_key("top", "angle"): float(to_output(result.top_angle, "angle")),
        summary_key("bottom", "angle"): float(to_output(result.bottom_angle, "angle")),
        summary_key("top", "effective_tension"): float(to_output(tension[0], "effective_tension")),
        summary_key("bottom", "effective_tension"): float(
            to_output(tension[-1], "effective_tension")
        ),
    }
    if result.nonlinear_joints:
        out["flex_joint_iterations"] = int(result.iterations)
    if result.supports:
        reactions = [to_output(x.force_magnitude, "support_reaction") for x in result.supports]
        out[summary_key("max_support", "reaction")] = float(max(reactions))
        for number, value in enumerate(reactions, start=1):
            out[summary_key(f"support_{number}", "reaction")] = float(value)
    return out


def support_table(case: Case, result: StaticResult, name: str) -> Table:
    """One row per lateral support: where, its displacement and its reaction."""
    rows = result.supports
    top = case.riser.top.elevation
    return Table(
        name=name,
        title=f"Support reactions ({result.label})",
        description="One row per support of riser.supports: the force (and moment) the support "
        "puts on the riser, against its displacement; in_contact is 0 where a gap stays open.",
        columns=(
            Column("support", tuple(x.name for x in rows)),
            Column("arc_length", np.array([x.arc_length for x in rows])),
            Column("elevation", np.array([top - x.arc_length for x in rows])),
            Column("displacement", np.array([x.displacement for x in rows])),
            Column("support_reaction_x", np.array([x.force[0] for x in rows])),
            Column("support_reaction_y", np.array([x.force[1] for x in rows])),
            Column("support_reaction", np.array([x.force_magnitude for x in rows])),
            Column("support_moment", np.array([x.moment_magnitude for x in rows])),
            Column("in_contact", np.array([int(x.in_contact) for x in rows])),
        ),
    )


def station_table(case: Case, result: StaticResult, name: str) -> Table:
    """One row per station: the columns of ``docs/results.md`` and a few more."""
    s = result.stresses
    speed = current_speed(case.environment.current, case.environment.water_depth, result.elevation)
    speed = np.where(result.elevation < 0.0, speed, 0.0)
    return Table(
        name=name,
        title=f"Static state along the riser ({result.label})",
        description="One row per station (mesh node); at a change of section the bending and "
        "von Mises stresses are the larger of the two sections' values.",
        columns=(
            Column("arc_length", result.arc_length),
            Column("elevation", result.elevation),
            Column("displacement_x", result.displacement[:, 0]),
            Column("displacement_y", result.displacement[:, 1]),
            Column("angle", result.angle),
            Column("bending_moment", result.moment_magnitude),
            Column("shear_force", result.shear_magnitude),
            Column("effective_tension", result.effective_tension),
            Column("wall_tension", result.wall_tension),
            Column("bending_stress", s.bending),
            Column("axial_stress", s.axial),
            Column("hoop_stress", s.hoop),
            Column("von_mises_stress", s.von_mises),
            Column("displacement", result.displacement_magnitude),
            Column("radial_stress", s.radial),
            Column("current_speed", speed),
        ),
    )


def comparison_table(case: Case, rows: tuple[MethodComparison, ...]) -> Table:
    """Methods side by side, against the last row (``fe`` on the doubled mesh)."""
    reference = rows[-1].max_bending_stress
    depth = case.environment.water_depth
    top = case.riser.top.elevation
    stress = np.array([r.max_bending_stress for r in rows])
    arc = np.array([r.max_bending_stress_arc_length for r in rows])
    return Table(
        name="static_methods",
        title="Static methods compared (maximum bending stress)",
        description="One row per method and setting; the difference is taken against the "
        "finite-element answer on the finer mesh (the last row).",
        columns=(
            Column("method", tuple(r.label for r in rows)),
            Column("bending_stress", stress, "max"),
            Column("arc_length", arc),
            Column("depth_fraction", (arc - top) / depth),
            Column("relative_difference", (stress - reference) / reference),
            Column("angle", np.array([r.top_angle for r in rows]), "top"),
            Column("angle", np.array([r.bottom_angle for r in rows]), "bottom"),
            Column("displacement", np.array([r.max_displacement for r in rows]), "max"),
        ),
    )


def _find(rows, terms: int, kept: bool) -> MethodComparison | None:
    tag = f"N = {terms}, E(m, n) {'kept' if kept else 'omitted'}"
    return next((r for r in rows if r.label.endswith(tag)), None)


def kirk_explanation(case: Case, settings: StaticSettings, analysis: StaticAnalysis) -> Paragraph:
    """Why the kirk series differs from the converged fe answer, with the numbers."""
    rows = analysis.comparison
    fe = rows[-1]
    depth, top = case.environment.water_depth, case.riser.top.elevation

    def describe(row: MethodComparison, difference: bool = True) -> str:
        sigma = to_output(row.max_bending_stress, "bending_stress")
        psi = row.max_bending_stress / PSI
        pct = 100 * (row.max_bending_stress_arc_length - top) / depth
        text = f"{sigma:.3f} MPa ({psi:,.0f} lb/in²) at {pct:.1f} % of the water depth"
        if difference:
            diff = 100 * (row.max_bending_stress - fe.max_bending_stress) / fe.max_bending_stress
            text += f" ({diff:+.1f} %)"
        return text

    paper = _find(rows, 4, False)
    chosen = _find(rows, settings.kirk_terms, settings.kirk_e_terms)
    no_e = _find(rows, 40, False)
    with_e4 = _find(rows, 4, True)
    with_e40 = _find(rows, 40, True)
    if paper is None or chosen is None or no_e is None or with_e4 is None or with_e40 is None:
        # the comparison always holds the configured series and N = 4 and 40, E(m, n) either way
        raise ValueError("the method comparison lacks a kirk series this explanation cites")
    text = [
        "Converged finite elements: "
        f"{describe(fe, difference=False)}. "
        f"The paper's method (N = 4 sine terms, E(m, n) omitted) gives {describe(paper)}."
    ]
    if chosen is not paper:
        text.append(f" The configured series ({chosen.label}) gives {describe(chosen)}.")
    text.append(
        " Two approximations make the difference, and they partly cancel: omitting the "
        "E(m, n) terms (the off-diagonal part of the varying tension times the curvature, "
        f"Kirk et al. eq 39) alone gives {describe(no_e)} with N = 40, a model error that more "
        "terms do not remove; truncating the series at N = 4 with the E(m, n) terms kept gives "
        f"{describe(with_e4)}. With the E(m, n) terms kept the series converges to the finite "
        f"elements ({describe(with_e40)} with N = 40), so the gap is the method's, not the "
        "finite elements'. (Kirk et al. 1979 report about ±1000 lb/in² at 77 % of the water "
        "depth for their Table 1 riser, API Bulletin 2J case 500-20-1.)"
    )
    return Paragraph("".join(text), lead="Kirk series against finite elements.")


def _skipped_paragraphs(analysis: StaticAnalysis) -> list[Block]:
    return [
        Paragraph((Strong(method), f" gives no numbers for this riser: {reason}."))
        for method, reason in analysis.skipped.items()
    ]


def assess(
    case: Case,
    settings: StaticSettings,
    analysis: StaticAnalysis,
    progress: StepProgress | None,
) -> Assessment:
    """Summary, the envelope the design checks read, and the solver's warnings.

    The summary keys hold the first method that gave numbers; with several methods listed,
    each also appears under its name, a method outside its assumptions as
    ``{"skipped": reason}``. With every method outside its assumptions the summary holds the
    reasons alone and there is no envelope.
    """
    first = analysis.first
    if first is None:
        reason = next(iter(analysis.skipped.values()))
        summary: dict[str, Any] = {"skipped": reason}
        summary.update({m: {"skipped": r} for m, r in analysis.skipped.items()})
        return Assessment(summary=summary, warnings=analysis.warnings)
    summary = method_summary(first)
    if len(settings.methods) > 1:
        for method in settings.methods:
            if method in analysis.results:
                summary[method] = method_summary(analysis.results[method])
            else:
                summary[method] = {"skipped": analysis.skipped[method]}
    # the design checks see the static state as the mean (and the maximum) of the angles
    envelope = response_envelope(
        NAME,
        first.line,
        case.riser,
        effective_tension_min=first.effective_tension,
        effective_tension_max=first.effective_tension,
        bending_moment_max=first.moment_magnitude,
        wall_tension_min=first.wall_tension,
        wall_tension_max=first.wall_tension,
        von_mises_max=first.stresses.von_mises,
        top_angle_mean=first.top_angle,
        top_angle_max=first.top_angle,
        bottom_angle_mean=first.bottom_angle,
        bottom_angle_max=first.bottom_angle,
        bending_stress_max=first.stresses.bending,
    )
    return Assessment(summary=summary, envelopes=(envelope,), warnings=analysis.warnings)


#: What the report says the analysis solves, and how.
INTRODUCTION = (
    "Static equilibrium of the variable-tension beam-column, (EI v'')'' - (T v')' = f "
    "(Kirk et al. 1979 eq 35), in the x and y planes: current drag "
    "f = 1/2 rho Cd D |V| V on the drag diameter (no current above MWL) and the "
    "vessel's mean offset as the displacement of the top connection. Small-angle beam "
    "theory: stations on the vertical, effective tension T of the vertical riser; the "
    "vessel and the wellhead are taken vertical, so an angle at a flex joint is the "
    "angle across the joint. Moments, shear forces and angles are resultants of the "
    "two planes (magnitudes); the shear force is EI v''' (Kirk eq 34). Wall tension "
    "T_wall = T_eff + p_i A_i - p_o A_o; stresses at the outer fibre: bending "
    "M D/(2I), axial T_wall / A_s, Lame hoop and radial stress, von Mises."
)


def present(
    case: Case, settings: StaticSettings, analysis: StaticAnalysis, assessment: Assessment
) -> Presentation:
    """Tables (one per method, the method comparison), figures and the report section."""
    first = analysis.first
    if first is None:
        # every method listed is outside its assumptions: nothing to lay out but the reasons
        return Presentation(report=tuple(_skipped_paragraphs(analysis)))
    methods = list(analysis.results)
    tables = [station_table(case, first, NAME)]
    tables += [station_table(case, analysis.results[m], f"{NAME}_{m}") for m in methods[1:]]
    blocks: list[Block] = [
        Paragraph(INTRODUCTION),
        KeyFigures(
            title=f"Key figures ({first.label})",
            rows=(
                ("Maximum bending stress", first.max_bending_stress, "bending_stress"),
                ("  at arc length", first.max_bending_stress_arc_length, "arc_length"),
                (
                    "Maximum von Mises stress",
                    float(first.stresses.von_mises.max()),
                    "von_mises_stress",
                ),
                ("Maximum bending moment", float(first.moment_magnitude.max()), "bending_moment"),
                ("Maximum displacement", float(first.displacement_magnitude.max()), "displacement"),
                ("Top angle", first.top_angle, "angle"),
                ("Bottom angle", first.bottom_angle, "angle"),
                ("Largest inclination", float(first.angle.max()), "angle"),
                (
                    "Top drop (projection shortening), integral of (1 - cos angle) ds",
                    first.set_down,
                    "length",
                ),
                ("Top effective tension", float(first.effective_tension[0]), "effective_tension"),
                (
                    "Bottom effective tension",
                    float(first.effective_tension[-1]),
                    "effective_tension",
                ),
            ),
        ),
    ]
    blocks += _skipped_paragraphs(analysis)
    if first.supports:
        supports = support_table(case, first, f"{NAME}_supports")
        tables.append(supports)
        blocks.append(TableBlock(supports))
    if first.nonlinear_joints:
        joints = " and ".join(first.nonlinear_joints)
        blocks.append(
            Paragraph(
                f"Nonlinear flex joint ({joints}, moment_angle table): Newton's method on the "
                f"joint angles took {first.iterations} iteration(s) to a relative step below "
                f"{settings.tolerance:g}."
            )
        )
    if analysis.comparison:
        comparison = comparison_table(case, analysis.comparison)
        tables.append(comparison)
        blocks += [TableBlock(comparison), kirk_explanation(case, settings, analysis)]
    coarse, fine = analysis.mesh_check
    blocks.append(
        Paragraph(
            f"Mesh check: {coarse.label} gives a maximum bending stress of "
            f"{to_output(coarse.max_bending_stress, 'bending_stress'):.4f} MPa, "
            f"{fine.label} {to_output(fine.max_bending_stress, 'bending_stress'):.4f} MPa, "
            f"a change of {100 * analysis.mesh_change:.3g} %."
        )
    )
    figures = _figures(analysis)
    blocks += [FigureRef(f.name) for f in figures]
    return Presentation(tables=tuple(tables), figures=figures, report=tuple(blocks))


def _figures(analysis: StaticAnalysis) -> tuple[Figure, ...]:
    results = list(analysis.results.values())
    first = results[0]
    z = first.elevation
    several = len(results) > 1

    def per_method(values: Callable[[StaticResult], np.ndarray]) -> list[Line]:
        return [(r.method if several else r.label, values(r), r.elevation) for r in results]

    displacement: list[Line] = [
        ("x", first.displacement[:, 0], z, "-"),
        ("y", first.displacement[:, 1], z, "--"),
        ("magnitude", first.displacement_magnitude, z, ":"),
    ]
    displacement += [
        (f"{r.method} magnitude", r.displacement_magnitude, r.elevation, "-.") for r in results[1:]
    ]
    return (
        along_riser("static_displacement", "Static displacement", "displacement", displacement),
        along_riser(
            "static_bending_stress",
            "Static bending stress",
            "bending_stress",
            per_method(lambda r: r.stresses.bending),
        ),
        along_riser(
            "static_tension",
            "Effective and wall tension",
            "effective_tension",
            [
                ("effective tension", first.effective_tension, z),
                ("wall tension", first.wall_tension, z),
            ],
            label="Tension",
            limits=((0.0, "zero tension"),),
        ),
        along_riser(
            "static_von_mises",
            "Static von Mises stress",
            "von_mises_stress",
            per_method(lambda r: r.stresses.von_mises),
        ),
    )


ANALYSIS = Analysis(
    name=NAME,
    title=TITLE,
    settings=StaticSettings,
    solve=solve,
    assess=assess,
    present=present,
)
