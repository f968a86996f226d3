"""The ``operability`` analysis: envelope over offsets x currents, watch circle, iso-angles.

:func:`solve` computes the grid of responses (:func:`riser_cli.solvers.operability.solve_operability`,
an :class:`~riser_cli.solvers.operability.OperabilityGrid`); :func:`assess` checks every grid
point against the case's API RP 16Q limits (:func:`riser_cli.checks.operability.check_grid`) and
keeps the check (:class:`OperabilityAssessment`); :func:`present` lays out the grid, watch-circle
and iso-angle tables, the two contour figures and the report section.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from riser_cli.case.errors import CaseError, Problem
from riser_cli.checks.operability import OperabilityCheck, check_grid
from riser_cli.model.analyses import OperabilitySettings
from riser_cli.model.case import Case
from riser_cli.model.criteria import ApiRp16qCriteria
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.quantities import to_output
from riser_cli.model.results import (
    Assessment,
    Block,
    Column,
    Figure,
    FigureRef,
    Paragraph,
    Presentation,
    Series,
    Table,
    TableBlock,
    TextTable,
)
from riser_cli.pipeline.registry import Analysis, StepProgress
from riser_cli.solvers.frequency_domain import FrequencyDomainError
from riser_cli.solvers.operability import OperabilityError, OperabilityGrid, solve_operability

NAME = "operability"
TITLE = "Operability envelope"

_LABELS = {
    "von_mises": "von Mises stress",
    "upper_mean_angle": "upper flex joint, mean angle",
    "upper_max_angle": "upper flex joint, maximum angle",
    "lower_mean_angle": "lower flex joint, mean angle",
    "lower_max_angle": "lower flex joint, maximum angle",
    "": "-",
}


@dataclass(frozen=True, kw_only=True)
class OperabilityAssessment(Assessment):
    """The assessment of the operability envelope, with its API RP 16Q check of the grid.

    Attributes
    ----------
    check : OperabilityCheck
        Utilisation per criterion and grid point, the watch circle per current speed, the
        iso-angle crossings and the tension criteria.
    """

    check: OperabilityCheck


def solve(
    case: Case, settings: OperabilitySettings, progress: StepProgress | None = None
) -> OperabilityGrid:
    """The grid of responses over vessel offsets x surface current speeds.

    Raises
    ------
    CaseError
        The grid cannot be solved for the case's data (the solver says why, at
        ``analyses.operability``).
    """
    try:
        return solve_operability(case, settings)
    except (OperabilityError, FrequencyDomainError) as exc:
        raise CaseError([Problem(str(exc), path=("analyses", NAME), hint=exc.hint)]) from None


def assess(
    case: Case,
    settings: OperabilitySettings,
    grid: OperabilityGrid,
    progress: StepProgress | None = None,
) -> OperabilityAssessment:
    """Check the grid against API RP 16Q: the summary, the check, the warnings."""
    criteria, warnings = criteria_of(case)
    checked = check_grid(
        grid.offsets,
        grid.current_speeds,
        grid.top_angle_mean,
        grid.top_angle_max,
        grid.bottom_angle_mean,
        grid.bottom_angle_max,
        grid.bending_moment_max,
        grid.effective_tension_min,
        grid.effective_tension_max,
        grid.line,
        case.riser,
        case.environment,
        criteria,
        settings.iso_angles,
        analysis=NAME,
    )
    if checked.not_evaluated:
        warnings += (
            Diagnostic(
                "operability-criteria-not-evaluated",
                "the operability envelope leaves out "
                + ", ".join(checked.not_evaluated)
                + " (not evaluated: no section has a yield_strength)",
                "This warning appears because the API RP 16Q von Mises limit is a fraction of "
                "the yield strength; the watch circle holds for the angle limits only. Give "
                "riser.sections[].yield_strength to check the stress too.",
                source=NAME,
            ),
        )
    return OperabilityAssessment(
        summary=summary_of(grid, settings, checked),
        warnings=grid.warnings + warnings,
        check=checked,
    )


def criteria_of(case: Case) -> tuple[ApiRp16qCriteria, tuple[Diagnostic, ...]]:
    """The case's API RP 16Q criteria, or the defaults with a warning."""
    if case.criteria.api_rp_16q is not None:
        return case.criteria.api_rp_16q, ()
    return ApiRp16qCriteria(), (
        Diagnostic(
            "operability-default-criteria",
            "the case has no criteria: api_rp_16q; the operability envelope uses the API RP 16Q "
            "drilling defaults (2 deg mean and 4 deg maximum flex-joint angles, 0.40 yield)",
            "This warning appears because the watch circle is where the API RP 16Q limits are "
            "reached; give criteria: {api_rp_16q: {...}} with the limits of the riser.",
            source=NAME,
        ),
    )


def _pct(offset: float, depth: float) -> float | None:
    return 100.0 * offset / depth if math.isfinite(offset) else None


def _finite(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def summary_of(grid: OperabilityGrid, settings: OperabilitySettings, checked: OperabilityCheck):
    """``summary.json`` keys: the grid, the watch circle per current, the tension checks."""
    depth = grid.water_depth
    circle = []
    for w in checked.watch_circle:
        circle.append(
            {
                "current_speed_m_s": w.current_speed,
                "up_current_offset_pct": _pct(w.up_current, depth),
                "down_current_offset_pct": _pct(w.down_current, depth),
                "up_current_offset_m": _finite(w.up_current),
                "down_current_offset_m": _finite(w.down_current),
                "up_current_criterion": w.up_criterion or None,
                "down_current_criterion": w.down_criterion or None,
                "best_offset_pct": _pct(w.best_offset, depth),
                "min_utilisation": _finite(w.best_utilisation),
            }
        )
    widths = [
        min(-w.up_current, w.down_current)
        for w in checked.watch_circle
        if math.isfinite(w.up_current) and math.isfinite(w.down_current)
    ]
    return {
        "method": grid.method,
        "dynamics": grid.dynamics,
        "wave_components": grid.wave_components,
        "elements": int(grid.line.mesh.n_elements),
        "offset_points": int(grid.offsets.size),
        "max_offset_pct": 100.0 * settings.max_offset,
        "current_speeds_m_s": [float(v) for v in grid.current_speeds],
        "criteria": list(checked.criteria),
        "criteria_not_evaluated": list(checked.not_evaluated),
        "watch_circle": circle,
        "smallest_allowable_offset_pct": (100.0 * min(widths) / depth) if widths else None,
        "positive_tension": bool(np.all(checked.positive_tension)),
        "minimum_top_tension_utilisation": _finite(checked.minimum_top_tension_utilisation),
    }


def _grid_table(grid: OperabilityGrid, checked: OperabilityCheck) -> Table:
    n_v, n_d = grid.top_angle_mean.shape
    speed = np.repeat(grid.current_speeds, n_d)
    offset = np.tile(grid.offsets, n_v)
    columns = [
        Column("current_speed", speed),
        Column("offset_fraction", offset / grid.water_depth),
        Column("vessel_offset", offset),
        Column("angle", grid.top_angle_mean.ravel(), "upper_mean"),
        Column("angle", grid.top_angle_max.ravel(), "upper_max"),
        Column("angle", grid.bottom_angle_mean.ravel(), "lower_mean"),
        Column("angle", grid.bottom_angle_max.ravel(), "lower_max"),
        Column("bending_moment", grid.bending_moment_max.max(axis=2).ravel(), "max"),
        Column("von_mises_stress", checked.von_mises_max.ravel(), "max"),
    ]
    for name in checked.criteria:
        columns.append(Column("utilisation", checked.utilisation[name].ravel(), name))
    columns += [
        Column("utilisation", checked.governing.ravel(), "governing"),
        Column(
            "value",
            tuple(str(c) for c in checked.governing_criterion.ravel()),
            label="governing_criterion",
        ),
        Column(
            "value",
            tuple("yes" if u <= 1.0 else "no" for u in checked.governing.ravel()),
            label="operable",
        ),
    ]
    return Table(
        name=NAME,
        title="Operability grid: response and API RP 16Q utilisation",
        description="One row per current speed and vessel offset (offsets along the current, "
        "negative up-current): flex-joint angles (mean = static, max = static and dynamic), "
        "largest bending moment and von Mises stress, the utilisation of each offset-dependent "
        "API RP 16Q criterion and the governing one.",
        columns=tuple(columns),
    )


def _circle_table(grid: OperabilityGrid, checked: OperabilityCheck) -> Table:
    rows = checked.watch_circle
    depth = grid.water_depth

    def nan(v: float) -> float:
        return v if math.isfinite(v) else math.nan

    return Table(
        name=f"{NAME}_watch_circle",
        title="Allowable offsets (watch circle) per current speed",
        description="One row per current speed: the ends of the operable offset interval "
        "along the current (API RP 16Q governing utilisation <= 1, interpolated between grid "
        "offsets; empty when the limit lies beyond the grid or no offset is operable) and the "
        "criterion that sets each end.",
        columns=(
            Column("current_speed", np.array([w.current_speed for w in rows])),
            Column(
                "offset_fraction", np.array([nan(w.up_current) / depth for w in rows]), "up_current"
            ),
            Column(
                "offset_fraction",
                np.array([nan(w.down_current) / depth for w in rows]),
                "down_current",
            ),
            Column("vessel_offset", np.array([nan(w.up_current) for w in rows]), "up_current"),
            Column("vessel_offset", np.array([nan(w.down_current) for w in rows]), "down_current"),
            Column(
                "value", tuple(w.up_criterion or "-" for w in rows), label="up_current_criterion"
            ),
            Column(
                "value",
                tuple(w.down_criterion or "-" for w in rows),
                label="down_current_criterion",
            ),
            Column("offset_fraction", np.array([w.best_offset / depth for w in rows]), "best"),
            Column("utilisation", np.array([w.best_utilisation for w in rows]), "min"),
            Column(
                "value",
                tuple("yes" if ok else "no" for ok in checked.positive_tension),
                label="positive_tension",
            ),
        ),
    )


def _iso_table(grid: OperabilityGrid, checked: OperabilityCheck) -> Table:
    joint, stat, level, speed, offset = [], [], [], [], []
    for iso in checked.iso_angles:
        for x in iso.offsets:
            joint.append(iso.joint)
            stat.append(iso.statistic)
            level.append(iso.level)
            speed.append(iso.current_speed)
            offset.append(x)
    offset_arr = np.array(offset, dtype=float)
    return Table(
        name=f"{NAME}_iso_angles",
        title="Iso-angle curves of the flex joints",
        description="One row per crossing: the offset at which the upper or lower flex-joint "
        "angle (mean = static, max = static and dynamic) equals the level, per current speed.",
        columns=(
            Column("value", tuple(joint), label="joint"),
            Column("value", tuple(stat), label="statistic"),
            Column("angle", np.array(level, dtype=float), "level"),
            Column("current_speed", np.array(speed, dtype=float)),
            Column("offset_fraction", offset_arr / grid.water_depth),
            Column("vessel_offset", offset_arr),
        ),
    )


def _figures(grid: OperabilityGrid, settings: OperabilitySettings, checked: OperabilityCheck):
    x = grid.offset_fraction
    y = grid.current_speeds
    rows = checked.watch_circle
    depth = grid.water_depth
    lines = []
    for side in ("up_current", "down_current"):
        xs = np.array([getattr(w, side) / depth for w in rows])
        keep = np.isfinite(xs)
        if keep.any():
            lines.append(
                Series(
                    f"allowable offset ({side.replace('_', '-')})",
                    xs[keep],
                    y[keep],
                    "ko-" if side == "up_current" else "ks-",
                )
            )
    top = max(
        1.5, float(np.nanmax(checked.governing)) if np.isfinite(checked.governing).any() else 1.5
    )
    utilisation = Figure(
        name=f"{NAME}_utilisation",
        title="API RP 16Q governing utilisation over offset and current",
        x_quantity="offset_fraction",
        y_quantity="current_speed",
        x_label="Vessel offset along the current (negative: up-current)",
        y_label="Surface current speed",
        series=(
            Series(
                "governing utilisation",
                x,
                y,
                kind="contourf",
                z=np.minimum(checked.governing, top),
                z_quantity="utilisation",
                levels=tuple(np.linspace(0.0, top, 16)),
            ),
            Series(
                "utilisation = 1",
                x,
                y,
                "r--",
                kind="contour",
                z=checked.governing,
                z_quantity="utilisation",
                levels=(1.0,),
            ),
            *lines,
        ),
    )
    series = []
    levels = tuple(settings.iso_angles)
    if levels:
        series += [
            Series(
                "upper flex joint, max angle",
                x,
                y,
                "b-",
                kind="contour",
                z=grid.top_angle_max,
                z_quantity="angle",
                levels=levels,
            ),
            Series(
                "lower flex joint, max angle",
                x,
                y,
                "g--",
                kind="contour",
                z=grid.bottom_angle_max,
                z_quantity="angle",
                levels=levels,
            ),
        ]
    angles = Figure(
        name=f"{NAME}_angles",
        title="Iso-angle curves of the flex joints and the allowable offsets",
        x_quantity="offset_fraction",
        y_quantity="current_speed",
        x_label="Vessel offset along the current (negative: up-current)",
        y_label="Surface current speed",
        series=(*series, *lines),
    )
    return utilisation, angles


def _circle_report(grid: OperabilityGrid, checked: OperabilityCheck) -> TextTable:
    """The watch circle per current speed, as the report shows it."""
    depth = grid.water_depth

    def cell(v: float) -> str:
        if math.isnan(v):
            return "none operable"
        if math.isinf(v):
            return "beyond the grid"
        return f"{100.0 * v / depth:.2f}"

    return TextTable(
        headers=(
            "current [m/s]",
            "up-current limit [% WD]",
            "set by",
            "down-current limit [% WD]",
            "set by",
        ),
        rows=tuple(
            (
                f"{w.current_speed:.3g}",
                cell(w.up_current),
                _LABELS.get(w.up_criterion, w.up_criterion),
                cell(w.down_current),
                _LABELS.get(w.down_criterion, w.down_criterion),
            )
            for w in checked.watch_circle
        ),
    )


def present(
    case: Case,
    settings: OperabilitySettings,
    grid: OperabilityGrid,
    assessment: OperabilityAssessment,
) -> Presentation:
    """Tables, figures and report of the operability envelope."""
    checked = assessment.check
    tables = (_grid_table(grid, checked), _circle_table(grid, checked), _iso_table(grid, checked))
    figures = _figures(grid, settings, checked)
    depth = grid.water_depth
    limits = ", ".join(
        f"{_LABELS[name]} {to_output(value, 'angle'):.3g} deg"
        if name != "von_mises"
        else f"von Mises {to_output(value, 'von_mises_stress'):.4g} MPa"
        for name, value in checked.limits.items()
    )
    dyn = (
        f"static plus frequency-domain dynamics ({grid.wave_components} wave components; the "
        "dynamic response does not depend on the offset, so one solve per current speed)"
        if grid.dynamics
        else "static only (no waves or vessel motion, or dynamics: false)"
    )
    how = (
        "superposition of the still-water state of a unit offset and the zero-offset state of "
        "each current (the static beam model is linear in the offset)"
        if grid.method == "superposition"
        else "a static solve per grid point (a nonlinear flex-joint law)"
    )
    report: list[Block] = [
        Paragraph(
            f"{grid.current_speeds.size} surface current speeds (the case's profile scaled) x "
            f"{grid.offsets.size} vessel offsets from {-100 * settings.max_offset:.3g} % to "
            f"{100 * settings.max_offset:.3g} % of the {depth:.5g} m water depth along the "
            f"current (negative: up-current), {grid.line.mesh.n_elements} elements. Response: "
            f"{dyn}; static states by {how}. Each grid point is checked against the API RP 16Q "
            f"limits of the case ({limits}); the watch circle is the interval of offsets around "
            "the best one where every criterion stays at or below 1, each end the nearest of "
            "the criteria's own crossings of 1, interpolated linearly between grid offsets "
            "(exact for the angles, linear in the offset). Flex-joint angles: mean = static, "
            "max = static and dynamic; the upper joint's angle is taken relative to the vessel."
        ),
        _circle_report(grid, checked),
        Paragraph(
            "Tension criteria (independent of the offset): effective tension positive "
            f"everywhere: {'yes' if np.all(checked.positive_tension) else 'NO'} at every current "
            "speed; minimum top tension utilisation "
            f"{checked.minimum_top_tension_utilisation:.3f}."
        ),
        FigureRef(figures[0].name),
        FigureRef(figures[1].name),
        TableBlock(tables[1]),
    ]
    return Presentation(tables=tables, figures=figures, report=tuple(report))


ANALYSIS: Analysis[OperabilitySettings, OperabilityGrid] = Analysis(
    name=NAME,
    title=TITLE,
    settings=OperabilitySettings,
    solve=solve,
    assess=assess,
    present=present,
)
