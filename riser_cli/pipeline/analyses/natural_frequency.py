"""The ``natural_frequency`` analysis: periods by method, mode shapes, sweep and references
(solve), their summary (assess), tables, plots and the SHEAR7 mode file (present)."""

from __future__ import annotations

import math

import numpy as np

from riser_cli.model.analyses import NaturalFrequencySettings
from riser_cli.model.case import Case
from riser_cli.model.quantities import column_name, to_output, unit_of
from riser_cli.model.results import (
    Assessment,
    Block,
    Code,
    Column,
    Figure,
    FigureRef,
    Inline,
    KeyFigures,
    ModeShapeFile,
    Notes,
    Paragraph,
    Presentation,
    Series,
    Strong,
    Table,
    TableBlock,
)
from riser_cli.pipeline.layout import along_riser
from riser_cli.pipeline.registry import Analysis, StepProgress
from riser_cli.solvers.natural_frequency import (
    MethodResult,
    NaturalFrequencyResult,
    solve_natural_frequency,
)

NAME = "natural_frequency"
TITLE = "Natural frequencies"

#: Plain names of the methods for the report.
METHOD_TITLES = {
    "fe": "finite elements (reference)",
    "kirk": "Kirk et al. 1979 eq 8, uncoupled sine modes",
    "galerkin": "Kirk et al. 1979 eqs 7, 11-13, coupled sine series",
    "rayleigh_ritz": "Kirk et al. 1979 Appendix B, two-term Rayleigh-Ritz",
    "power_series": "exact power series (Frobenius)",
}
_STYLES = {"fe": "-o", "kirk": "--", "galerkin": "-.", "rayleigh_ritz": ":", "power_series": "x"}
#: Mode shapes and sweep curves drawn (all are in the CSV files).
PLOTTED_MODES = 4


def solve(
    case: Case, settings: NaturalFrequencySettings, progress: StepProgress | None
) -> NaturalFrequencyResult:
    """Periods by every method asked, fe mode shapes, the tension sweep and the references."""
    return solve_natural_frequency(case, settings)


def _list(values: np.ndarray) -> list[float | None]:
    return [None if not math.isfinite(v) else float(v) for v in np.asarray(values, dtype=float)]


def _method_summary(result: MethodResult) -> dict:
    if result.skipped:
        return {"skipped": result.skipped}
    return {"periods_s": _list(result.periods), "frequencies_hz": _list(result.frequencies)}


def _relative(values: np.ndarray, reference: np.ndarray) -> np.ndarray:
    n = min(values.size, reference.size)
    out = np.full(reference.size, np.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        out[:n] = values[:n] / reference[:n] - 1.0
    return out


def assess(
    case: Case,
    settings: NaturalFrequencySettings,
    result: NaturalFrequencyResult,
    progress: StepProgress | None,
) -> Assessment:
    """Periods and frequencies of the first method (and of each under its name), the tension,
    the periods at the references' tensions and along the sweep; no envelope (no response)."""
    results = result.results
    first = results[0]
    summary: dict = {
        "method": first.method,
        **_method_summary(first),
        column_name("top_tension"): float(to_output(result.top_tension, "top_tension")),
        "tension_ratio": float(result.tension_ratio),
        "elements": int(result.line.mesh.n_elements),
    }
    for r in results:
        summary[r.method] = _method_summary(r)
    if result.references:
        summary["references"] = _references_summary(result)
    if result.sweep is not None:
        summary["sweep"] = _sweep_summary(result)
    return Assessment(summary=summary, warnings=result.warnings)


def present(
    case: Case,
    settings: NaturalFrequencySettings,
    result: NaturalFrequencyResult,
    assessment: Assessment,
) -> Presentation:
    """Tables, figures, the report section and the SHEAR7 mode file."""
    results = result.results
    tables: list[Table] = []
    figures: list[Figure] = []
    report: list[Block] = []
    report.append(Paragraph(_intro(case, result)))
    report.append(
        KeyFigures(
            rows=(
                ("Top effective tension", result.top_tension, "top_tension"),
                ("Tension ratio T_top / riser weight", result.tension_ratio, "tension_ratio"),
                ("Effective weight of the riser", result.riser_weight, "weight"),
            ),
            title="Tension",
        )
    )
    tables.append(_frequency_table(results))
    comparison = _comparison_table(results, result.settings.modes)
    tables.append(comparison)
    report.append(TableBlock(comparison))
    for r in results:
        if r.skipped:
            report.append(
                Paragraph((Strong(r.method), f" gives no numbers for this riser: {r.skipped}."))
            )
        elif r.label:
            report.append(Paragraph((Strong(r.method), f": {r.label}.")))
    if result.shapes is not None:
        tables.append(_modes_table(result))
        figures.append(_modes_figure(result))
        report.append(FigureRef(figures[-1].name))
    mode_files: tuple[ModeShapeFile, ...] = ()
    if result.uniform_shapes is not None:
        u = result.uniform_shapes
        mode_files = (
            ModeShapeFile(
                name="natural_frequency",
                angular_frequencies=u.omega,
                position=u.position,
                displacement=u.displacement,
                slope=u.slope,
                curvature=u.curvature,
                description=f"x/L = 0 at the {u.origin}",
            ),
        )
        report.append(
            Paragraph(
                (
                    Code("natural_frequency.mds"),
                    f": the {u.omega.size} fe modes at {u.position.size} equally spaced SHEAR7 "
                    f"nodes, node 1 (x/L = 0) at the {u.origin}; shape normalised to max 1, "
                    "slope [1/m] and curvature [1/m^2] in SI (layout in "
                    "docs/natural_frequency.md).",
                )
            )
        )
    if result.references:
        refs_table = _references_table(result)
        tables.append(refs_table)
        report.append(_references_notes(result))
        report.append(TableBlock(refs_table))
    if result.sweep is not None:
        tables.append(_sweep_table(result))
        figures.append(_sweep_figure(result))
        report.append(
            Paragraph(
                (
                    "Tension sweep: natural periods against the top tension (Kirk et al. 1979 "
                    f"Fig 2), the first {PLOTTED_MODES} modes plotted, all in ",
                    Code("natural_frequency_sweep.csv"),
                    ".",
                )
            )
        )
        report.append(FigureRef(figures[-1].name))
    return Presentation(
        tables=tuple(tables), figures=tuple(figures), report=tuple(report), mode_files=mode_files
    )


def _intro(case: Case, result: NaturalFrequencyResult) -> tuple[Inline, ...]:
    names: list[Inline] = []
    for index, r in enumerate(result.results):
        if index:
            names.append(", ")
        names += [Code(r.method), f" ({METHOD_TITLES[r.method]})"]
    riser = case.riser
    return (
        "Free lateral vibration of the tensioned beam-column (Kirk et al. 1979 eq 1) with the "
        "static effective tension T(s) and the mass per length for dynamics (structure, "
        f"contents and added mass). Ends: top {riser.top.connection}, bottom "
        f"{riser.bottom.connection}. Methods: ",
        *names,
        f". The fe mesh has {result.line.mesh.n_elements} elements; relative differences are "
        "to fe. Method details and assumptions: docs/natural_frequency.md.",
    )


def _frequency_table(results) -> Table:
    method, mode, omega = [], [], []
    for r in results:
        if r.skipped:
            continue
        for index, w in enumerate(r.omega, start=1):
            method.append(r.method)
            mode.append(str(index))
            omega.append(w)
    omega_arr = np.asarray(omega, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        period = 2.0 * math.pi / omega_arr
    return Table(
        name="natural_frequency",
        title="Natural frequencies by method",
        description="One row per method and mode; empty where a mode buckles.",
        columns=(
            Column("method", tuple(method)),
            Column("mode", tuple(mode)),
            Column("period", period),
            Column("frequency", omega_arr / (2.0 * math.pi)),
            Column("angular_frequency", omega_arr),
        ),
    )


def _comparison_table(results, modes: int) -> Table:
    ok = [r for r in results if not r.skipped]
    n = max([modes] + [r.omega.size for r in ok]) if ok else modes
    columns = [Column("mode", tuple(str(k) for k in range(1, n + 1)))]
    padded = {}
    for r in ok:
        values = np.full(n, np.nan)
        values[: r.omega.size] = r.periods
        padded[r.method] = values
        columns.append(Column("period", values, statistic=r.method))
    if "fe" in padded:
        for method, values in padded.items():
            if method != "fe":
                columns.append(
                    Column("relative_difference", _relative(values, padded["fe"]), method)
                )
    return Table(
        name="natural_frequency_comparison",
        title="Natural periods by method and their difference to fe",
        description="One row per mode; period_<method> and relative_difference_<method> "
        "(to fe) columns.",
        columns=tuple(columns),
    )


def _modes_table(result: NaturalFrequencyResult) -> Table:
    shapes = result.shapes
    if shapes is None:
        raise ValueError("the result has no fe mode shapes")
    n_modes, n_nodes = shapes.displacement.shape
    mode = tuple(str(k) for k in range(1, n_modes + 1) for _ in range(n_nodes))
    return Table(
        name="natural_frequency_modes",
        title="Mode shapes (fe)",
        description="Long format: one row per mode and station; each mode scaled so that its "
        "largest displacement is +1 m (slope and curvature of that scaled shape).",
        columns=(
            Column("mode", mode),
            Column("arc_length", np.tile(shapes.arc_length, n_modes)),
            Column("elevation", np.tile(shapes.elevation, n_modes)),
            Column("displacement", shapes.displacement.ravel()),
            Column("slope", shapes.slope.ravel()),
            Column("curvature", shapes.curvature.ravel()),
        ),
    )


def _modes_figure(result: NaturalFrequencyResult) -> Figure:
    shapes = result.shapes
    if shapes is None:
        raise ValueError("the result has no fe mode shapes")
    lines = []
    for k in range(min(PLOTTED_MODES, shapes.displacement.shape[0])):
        period = 2.0 * math.pi / shapes.omega[k]
        # one colour per mode, all solid
        lines.append(
            (f"mode {k + 1}, {period:.3g} s", shapes.displacement[k], shapes.elevation, "-")
        )
    return along_riser(
        "natural_frequency_modes",
        "First mode shapes (fe), largest displacement scaled to 1",
        "displacement",
        lines,
        label="Normalised mode displacement",
        limits=((0.0, ""),),
    )


def _reference_periods(result: NaturalFrequencyResult, index: int, r: MethodResult):
    """(published, computed) periods [s] of method result ``r`` at reference ``index``."""
    ref = result.references[index].reference
    target = np.array([np.nan if p is None else p for p in ref.periods], dtype=float)
    values = np.full(target.size, np.nan)
    values[: r.omega.size] = r.periods[: target.size]
    return target, values


def _references_summary(result: NaturalFrequencyResult) -> dict:
    """Per reference: its tension ratio and each method's periods at that tension."""
    summary: dict = {}
    for index, ref_result in enumerate(result.references):
        entry: dict = {"tension_ratio": float(ref_result.tension_ratio)}
        for r in ref_result.results:
            if r.skipped:
                entry[r.method] = {"skipped": r.skipped}
            else:
                entry[r.method] = {"periods_s": _list(_reference_periods(result, index, r)[1])}
        summary[ref_result.reference.name] = entry
    return summary


def _references_notes(result: NaturalFrequencyResult) -> Notes:
    """One point per reference: where it comes from and at which tension."""
    unit = unit_of("top_tension").label
    items = []
    for ref_result in result.references:
        ref = ref_result.reference
        text = (
            f": {ref.source}, tension ratio {ref_result.tension_ratio:.4g} "
            f"({to_output(ref_result.top_tension, 'top_tension'):.5g} {unit})."
        )
        if ref.note:
            text += f" {ref.note}"
        items.append((Code(ref.name), text))
    return Notes(
        tuple(items),
        title="Published periods compared with the computed ones at the same tension",
    )


def _references_table(result: NaturalFrequencyResult) -> Table:
    name, method, mode, ratio, published, computed, relative = ([] for _ in range(7))
    for index, ref_result in enumerate(result.references):
        for r in ref_result.results:
            if r.skipped:
                continue
            target, values = _reference_periods(result, index, r)
            diff = _relative(values, target)
            for k in range(target.size):
                name.append(ref_result.reference.name)
                method.append(r.method)
                mode.append(str(k + 1))
                ratio.append(ref_result.tension_ratio)
                published.append(target[k])
                computed.append(values[k])
                relative.append(diff[k])
    return Table(
        name="natural_frequency_references",
        title="Published and computed natural periods",
        description="One row per reference, method and mode; relative difference = computed / "
        "published - 1; empty where the published value is skipped.",
        columns=(
            Column("source", tuple(name)),
            Column("method", tuple(method)),
            Column("mode", tuple(mode)),
            Column("tension_ratio", np.asarray(ratio)),
            Column("reference_period", np.asarray(published)),
            Column("period", np.asarray(computed)),
            Column("relative_difference", np.asarray(relative)),
        ),
    )


def _sweep_summary(result: NaturalFrequencyResult) -> dict:
    """Tension ratios, top tensions and each method's periods at every sweep point."""
    sweep = result.sweep
    if sweep is None:
        raise ValueError("the result has no tension sweep")
    summary: dict = {
        "tension_ratios": _list(sweep.tension_ratios),
        "top_tensions_kN": _list(to_output(sweep.top_tensions, "top_tension")),
    }
    per_method: dict[str, list] = {}
    for row in sweep.results:
        for r in row:
            values = np.full(result.settings.modes, np.nan)
            values[: r.omega.size] = r.periods if r.omega.size else []
            per_method.setdefault(r.method, []).append(_list(values))
    for key, rows in per_method.items():
        summary[key] = {"periods_s": rows}
    return summary


def _sweep_table(result: NaturalFrequencyResult) -> Table:
    sweep = result.sweep
    if sweep is None:
        raise ValueError("the result has no tension sweep")
    method, ratio, top, mode, omega = ([] for _ in range(5))
    for point, row in enumerate(sweep.results):
        for r in row:
            for k in range(r.omega.size):
                method.append(r.method)
                ratio.append(sweep.tension_ratios[point])
                top.append(sweep.top_tensions[point])
                mode.append(str(k + 1))
                omega.append(r.omega[k])
    omega_arr = np.asarray(omega, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        period = 2.0 * math.pi / omega_arr
    return Table(
        name="natural_frequency_sweep",
        title="Natural periods against top tension",
        description="One row per method, sweep point and mode.",
        columns=(
            Column("method", tuple(method)),
            Column("tension_ratio", np.asarray(ratio)),
            Column("top_tension", np.asarray(top)),
            Column("mode", tuple(mode)),
            Column("period", period),
            Column("frequency", omega_arr / (2.0 * math.pi)),
        ),
    )


def _sweep_figure(result: NaturalFrequencyResult) -> Figure:
    sweep, asked = result.sweep, result.settings.sweep
    if sweep is None or asked is None:
        raise ValueError("the result has no tension sweep")
    by_tension = bool(asked.top_tensions)
    x = sweep.top_tensions if by_tension else sweep.tension_ratios
    series = []
    methods = [r.method for r in sweep.results[0]] if sweep.results else []
    for index, method in enumerate(methods):
        n = min(PLOTTED_MODES, result.settings.modes)
        periods = np.full((len(sweep.results), n), np.nan)
        for point, row in enumerate(sweep.results):
            r = row[index]
            m = min(n, r.omega.size)
            periods[point, :m] = r.periods[:m]
        if np.isnan(periods).all():
            continue
        for k in range(n):
            # colour = mode, line style = method; one legend entry per method
            label = f"{method}, modes 1-{n}" if k == 0 else f"_{method} mode {k + 1}"
            series.append(Series(label, x, periods[:, k], f"C{k}{_STYLES[method]}"))
    return Figure(
        name="natural_frequency_sweep",
        title="Natural periods against top tension (colour = mode)",
        x_quantity="top_tension" if by_tension else "tension_ratio",
        y_quantity="period",
        x_label="Top effective tension" if by_tension else "Tension ratio T_top / riser weight",
        y_label="Natural period",
        series=tuple(series),
    )


ANALYSIS = Analysis(
    name=NAME,
    title=TITLE,
    settings=NaturalFrequencySettings,
    solve=solve,
    assess=assess,
    present=present,
)
