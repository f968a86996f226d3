"""The ``natural_frequency`` analysis: periods by method, mode shapes, sweep and references."""

from __future__ import annotations

import math

import numpy as np

from riser_cli.model.analyses import NaturalFrequencySettings
from riser_cli.model.case import Case
from riser_cli.model.quantities import to_output
from riser_cli.model.results import (
    AnalysisOutput,
    Block,
    Column,
    Figure,
    FigureRef,
    KeyFigures,
    ModeShapeFile,
    Paragraph,
    Series,
    Table,
    TableBlock,
)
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


def run(case: Case, settings: NaturalFrequencySettings) -> AnalysisOutput:
    """Run the analysis and lay out its tables, summary and report section."""
    return present(case, solve_natural_frequency(case, settings))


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


def present(case: Case, result: NaturalFrequencyResult) -> AnalysisOutput:
    """Tables, figures, summary and report blocks of a :class:`NaturalFrequencyResult`."""
    settings = result.settings
    results = result.results
    first = results[0]
    summary: dict = {
        "method": first.method,
        **_method_summary(first),
        "top_tension_kN": float(to_output(result.top_tension, "top_tension")),
        "tension_ratio": float(result.tension_ratio),
        "elements": int(result.line.mesh.n_elements),
    }
    for r in results:
        summary[r.method] = _method_summary(r)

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
    comparison = _comparison_table(results, settings.modes)
    tables.append(comparison)
    report.append(TableBlock(comparison))
    for r in results:
        if r.skipped:
            report.append(
                Paragraph(f"**{r.method}** gives no numbers for this riser: {r.skipped}.")
            )
        elif r.label:
            report.append(Paragraph(f"**{r.method}**: {r.label}."))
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
                f"`natural_frequency.mds`: the {u.omega.size} fe modes at "
                f"{u.position.size} equally spaced SHEAR7 nodes, node 1 (x/L = 0) at the "
                f"{u.origin}; shape normalised to max 1, slope [1/m] and curvature [1/m^2] in "
                "SI (layout in docs/natural_frequency.md)."
            )
        )
    if result.references:
        refs_table, refs_summary, refs_text = _references(result)
        summary["references"] = refs_summary
        tables.append(refs_table)
        report.append(Paragraph(refs_text))
        report.append(TableBlock(refs_table))
    if result.sweep is not None:
        sweep_table, sweep_summary = _sweep(result)
        summary["sweep"] = sweep_summary
        tables.append(sweep_table)
        figures.append(_sweep_figure(result))
        report.append(
            Paragraph(
                "Tension sweep: natural periods against the top tension (Kirk et al. 1979 "
                f"Fig 2), the first {PLOTTED_MODES} modes plotted, all in "
                "`natural_frequency_sweep.csv`."
            )
        )
        report.append(FigureRef(figures[-1].name))
    return AnalysisOutput(
        name=NAME,
        title=TITLE,
        summary=summary,
        tables=tuple(tables),
        figures=tuple(figures),
        report=tuple(report),
        warnings=result.warnings,
        mode_files=mode_files,
    )


def _intro(case: Case, result: NaturalFrequencyResult) -> str:
    names = ", ".join(f"`{r.method}` ({METHOD_TITLES[r.method]})" for r in result.results)
    riser = case.riser
    return (
        "Free lateral vibration of the tensioned beam-column (Kirk et al. 1979 eq 1) with the "
        "static effective tension T(s) and the mass per length for dynamics (structure, "
        f"contents and added mass). Ends: top {riser.top.connection}, bottom "
        f"{riser.bottom.connection}. Methods: {names}. The fe mesh has "
        f"{result.line.mesh.n_elements} elements; relative differences are to fe. "
        "Method details and assumptions: docs/natural_frequency.md."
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
    series = []
    for k in range(min(PLOTTED_MODES, shapes.displacement.shape[0])):
        period = 2.0 * math.pi / shapes.omega[k]
        series.append(
            Series(f"mode {k + 1}, {period:.3g} s", shapes.displacement[k], shapes.elevation)
        )
    return Figure(
        name="natural_frequency_modes",
        title="First mode shapes (fe), largest displacement scaled to 1",
        x_quantity="displacement",
        y_quantity="elevation",
        x_label="Normalised mode displacement",
        series=tuple(series),
        vertical_lines=((0.0, ""),),
    )


def _references(result: NaturalFrequencyResult):
    name, method, mode, ratio, published, computed, relative = ([] for _ in range(7))
    summary: dict = {}
    lines = ["Published periods compared with the computed ones at the same tension:"]
    for ref_result in result.references:
        ref = ref_result.reference
        target = np.array([np.nan if p is None else p for p in ref.periods], dtype=float)
        entry: dict = {"tension_ratio": float(ref_result.tension_ratio)}
        line = (
            f"- `{ref.name}`: {ref.source}, tension ratio {ref_result.tension_ratio:.4g} "
            f"({to_output(ref_result.top_tension, 'top_tension'):.5g} kN)."
        )
        if ref.note:
            line += f" {ref.note}"
        lines.append(line)
        for r in ref_result.results:
            if r.skipped:
                entry[r.method] = {"skipped": r.skipped}
                continue
            values = np.full(target.size, np.nan)
            values[: r.omega.size] = r.periods[: target.size]
            diff = _relative(values, target)
            entry[r.method] = {"periods_s": _list(values)}
            for k in range(target.size):
                name.append(ref.name)
                method.append(r.method)
                mode.append(str(k + 1))
                ratio.append(ref_result.tension_ratio)
                published.append(target[k])
                computed.append(values[k])
                relative.append(diff[k])
        summary[ref.name] = entry
    table = Table(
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
    return table, summary, "\n".join(lines)


def _sweep(result: NaturalFrequencyResult):
    sweep = result.sweep
    if sweep is None:
        raise ValueError("the result has no tension sweep")
    method, ratio, top, mode, omega = ([] for _ in range(5))
    summary: dict = {
        "tension_ratios": _list(sweep.tension_ratios),
        "top_tensions_kN": _list(to_output(sweep.top_tensions, "top_tension")),
    }
    per_method: dict[str, list] = {}
    for point, row in enumerate(sweep.results):
        for r in row:
            per_method.setdefault(r.method, [])
            values = np.full(result.settings.modes, np.nan)
            values[: r.omega.size] = r.periods if r.omega.size else []
            per_method[r.method].append(_list(values))
            for k in range(r.omega.size):
                method.append(r.method)
                ratio.append(sweep.tension_ratios[point])
                top.append(sweep.top_tensions[point])
                mode.append(str(k + 1))
                omega.append(r.omega[k])
    for key, rows in per_method.items():
        summary[key] = {"periods_s": rows}
    omega_arr = np.asarray(omega, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        period = 2.0 * math.pi / omega_arr
    table = Table(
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
    return table, summary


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
