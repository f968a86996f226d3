"""The design-check section of a run: the codes against every envelope, then their layout.

The analyses hand their :class:`~riser_cli.model.checks.StationEnvelope` objects over in
``Assessment.envelopes``; :func:`assess_checks` runs the codes of the case's ``criteria:``
against all of them (:func:`riser_cli.checks.runner.run_checks`), typed (the ``checks``
entries of summary.json, the warnings); :func:`present_checks` lays out ``checks.csv``
(utilisation per station), the utilisation figures and the check tables of the report, and
:func:`present_overview` the verdict of every check at the top of the report. The layout is
blocks without mark-up (:class:`~riser_cli.model.results.TextTable`, ``Strong("FAIL")``...).

Hook for new analyses: give the analysis' ``Assessment`` an ``envelopes=(...)`` built with
:func:`riser_cli.checks.envelope.response_envelope` from the analysis' per-station extremes
(effective tension min/max, bending moment max, and the flex-joint angles when it has them);
nothing here changes.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from riser_cli.checks.runner import TITLES, checked_codes, run_checks
from riser_cli.model.case import Case
from riser_cli.model.checks import CodeCheck, CriterionResult, DesignChecks, StationEnvelope
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.results import (
    AnalysisOutput,
    Block,
    Code,
    Column,
    Figure,
    FigureRef,
    Inline,
    Notes,
    Paragraph,
    Presentation,
    Series,
    Strong,
    Table,
    Text,
    TextTable,
)
from riser_cli.pipeline.layout import along_riser, with_unit

NAME = "checks"
TITLE = "Design checks"


def _number(value: float | None, quantity: str) -> str:
    return with_unit(value, quantity)


def _verdict(passed: bool | None, reason: str = "") -> tuple[Inline, ...]:
    if passed is None:
        return ("NOT EVALUATED" + (f": {reason}" if reason else ""),)
    return ("PASS",) if passed else (Strong("FAIL"),)


def entry_verdict(entry: dict) -> Text:
    """Verdict of a ``checks.<code>`` summary entry: PASS, FAIL (emphasised) or NOT EVALUATED
    with the reason; a pass with criteria that no analysis evaluated names them.

    A missing ``pass`` is not a pass (it reads NOT EVALUATED). The words alone are
    :func:`riser_cli.model.results.plain_text` of it.
    """
    passed = entry.get("pass")
    if passed is None:
        return _verdict(None, entry.get("reason", ""))
    text = _verdict(passed)
    missing = entry.get("not_evaluated")
    if missing:
        reasons = entry.get("not_evaluated_reasons") or {}
        text += (
            "; NOT EVALUATED: "
            + ", ".join(
                f"{name} ({reasons[name]})" if name in reasons else name for name in missing
            ),
        )
    return text


def _utilisation(u: float | None) -> str:
    return "–" if u is None else f"{u:.3f}"


def _criterion_row(
    code: str, analysis: str, c: CriterionResult, arc: np.ndarray
) -> tuple[Text, ...]:
    where = c.arc_length
    if c.per_station and c.governing_index is not None:
        where = float(arc[c.governing_index])
    return (
        code,
        c.name,
        analysis,
        _number(where, "arc_length"),
        _number(c.value, c.quantity),
        _number(c.limit, c.quantity),
        _utilisation(c.max_utilisation),
        _verdict(c.passed, c.note),
    )


def check_table(checks: Sequence[CodeCheck]) -> TextTable:
    """One row per code, criterion and analysis: where it governs, value, limit, verdict."""
    return TextTable(
        headers=(
            "code",
            "criterion",
            "analysis",
            "governing s",
            "value",
            "limit",
            "utilisation",
            "result",
        ),
        rows=tuple(
            _criterion_row(check.code, result.analysis, c, result.arc_length)
            for check in checks
            for result in check.results
            for c in result.criteria
        ),
    )


def _governing(entry: dict) -> tuple[str, str, str]:
    """Max utilisation, governing s [m] and governing analysis of a summary entry."""
    s = entry.get("governing_arc_length_m")
    return (
        _utilisation(entry.get("max_utilisation")),
        "–" if s is None else f"{s:.1f}",
        str(entry.get("governing_analysis", "–")),
    )


def code_overview(checks: Sequence[CodeCheck], summary: dict) -> TextTable:
    """One row per code: governing utilisation, where, which analysis, the verdict."""
    return TextTable(
        headers=("code", "max utilisation", "governing s [m]", "governing analysis", "result"),
        rows=tuple(
            (
                (check.title, " (", Code(check.code), ")"),
                *_governing(summary[check.code]),
                entry_verdict(summary[check.code]),
            )
            for check in checks
        ),
    )


def _overview_title(code: str, entry: dict) -> str:
    """The name of a check in the overview (the fatigue line says the shortest life)."""
    if code != "fatigue":
        return TITLES.get(code, code)
    life = entry.get("min_fatigue_life_yr")
    method = entry.get("method", "")
    title = f"Fatigue, DNV-RP-C203 ({method.replace('_', ' ')})" if method else "Fatigue"
    if entry.get("pass") is None:
        title += ", not assessed"
    elif entry.get("max_utilisation") is not None:
        shown = "infinite" if life is None else f"{life:.4g} years"
        title += f": shortest life {shown}, required {entry['required_life_yr']:g}"
    return title


def present_overview(
    case: Case, outputs: Sequence[AnalysisOutput], checks: dict, warnings: int
) -> AnalysisOutput:
    """The summary at the top of the report: every check's verdict and the analyses run."""
    blocks: list[Block] = []
    if checks:
        blocks.append(
            TextTable(
                headers=(
                    "check",
                    "max utilisation",
                    "governing s [m]",
                    "governing analysis",
                    "result",
                ),
                rows=tuple(
                    (_overview_title(code, entry), *_governing(entry), entry_verdict(entry))
                    for code, entry in checks.items()
                ),
            )
        )
        missing = yield_strength_warning(case)
        if missing is not None:
            blocks.append(Paragraph(f"{missing.message}.", lead="Warning:"))
    else:
        blocks.append(
            Paragraph(
                (
                    "The case has no ",
                    Code("criteria:"),
                    " or ",
                    Code("fatigue:"),
                    " block: nothing is checked.",
                )
            )
        )
    ran: list[Inline] = ["Analyses run: "]
    for index, output in enumerate(outputs):
        if index:
            ran.append(", ")
        ran += [Code(output.name), f" ({output.wall_time_s:.2f} s)"]
    ran.append(
        ". "
        + (
            f"{warnings} warning{'s' if warnings != 1 else ''}, listed below."
            if warnings
            else "No warnings."
        )
    )
    blocks.append(Paragraph(tuple(ran)))
    return AnalysisOutput(name="overview", title="Summary", summary={}, report=tuple(blocks))


#: Codes checked station by station, one result per envelope (the others: single values).
STATION_CODES = ("api_rp_2rd", "api_rp_16q", "dnv_st_f201")

#: Codes whose stress criteria need the sections' yield strength.
YIELD_CODES = ("api_rp_2rd", "api_rp_16q", "dnv_st_f201")


def yield_strength_warning(case: Case) -> Diagnostic | None:
    """The warning of a case whose criteria need a yield strength that no section has.

    Without ``yield_strength`` the von Mises checks (API RP 2RD, API RP 16Q) and the DNV-ST-F201
    combined-loading, burst and collapse checks have no capacity: they are not evaluated, which must not
    read as a pass.
    """
    codes = [c for c in case.criteria.codes() if c in YIELD_CODES]
    if not codes:
        return None
    sections = case.riser.sections
    if any(s.yield_strength is not None and math.isfinite(s.yield_strength) for s in sections):
        return None
    affected = {
        "api_rp_2rd": "API RP 2RD von Mises",
        "api_rp_16q": "API RP 16Q von Mises",
        "dnv_st_f201": "DNV-ST-F201 combined loading, burst and collapse",
    }
    return Diagnostic(
        "no-yield-strength",
        "no section of the riser has a yield_strength, so the "
        + ", ".join(affected[c] for c in codes)
        + " checks are NOT EVALUATED",
        "This warning appears because `criteria:` asks for stress checks whose capacity is a "
        "fraction of the yield strength; give riser.sections[].yield_strength (e.g. "
        "`yield_strength: 552 MPa` for X80).",
        source=NAME,
    )


def _result_elevation(case: Case, env: StationEnvelope, arc_length: np.ndarray) -> np.ndarray:
    """True z at the check stations [m]: the envelope's (solved shape or top z - s), carried
    over by arc length should the check's stations differ from the envelope's."""
    z = env.station_elevation(case.riser.top.elevation)
    s = np.asarray(env.arc_length, dtype=float)
    arc_length = np.asarray(arc_length, dtype=float)
    if arc_length.shape == s.shape and np.array_equal(arc_length, s):
        return z
    return np.interp(arc_length, s, z)


def single_value_figure(checks: Sequence[CodeCheck]) -> Figure | None:
    """Bars of the criteria that give one utilisation per analysis (flex-joint angles,
    minimum top tension...), one bar per analysis, against the limit 1; None without any.

    These criteria have no station, so they cannot share the utilisation-along-the-riser
    plot; a case checked only by them (a drilling riser without yield strengths) would
    otherwise show an empty frame.
    """
    categories: list[tuple[str, str]] = []
    for check in checks:
        for result in check.results:
            for c in result.criteria:
                key = (check.code, c.name)
                if not c.per_station and c.utilisation is not None and key not in categories:
                    categories.append(key)
    if not categories:
        return None
    analyses = list(dict.fromkeys(r.analysis for check in checks for r in check.results))
    series = []
    for analysis in analyses:
        u = np.full(len(categories), np.nan)
        for check in checks:
            for result in check.results:
                if result.analysis != analysis:
                    continue
                for c in result.criteria:
                    key = (check.code, c.name)
                    if key in categories and not c.per_station and c.utilisation is not None:
                        u[categories.index(key)] = float(c.utilisation)
        series.append(Series(analysis, np.arange(len(categories), dtype=float), u, kind="bar"))
    several_codes = len({code for code, _ in categories}) > 1
    labels = tuple(
        (f"{code}: " if several_codes else "") + name.replace("_", " ") for code, name in categories
    )
    return Figure(
        name="checks_criteria_utilisation",
        title="Utilisation of the single-valued design criteria",
        x_quantity="value",
        y_quantity="utilisation",
        x_label="Criterion",
        y_label="Utilisation",
        series=tuple(series),
        horizontal_lines=((1.0, "limit"),),
        x_tick_labels=labels,
    )


def assess_checks(case: Case, envelopes: Sequence[StationEnvelope]) -> DesignChecks:
    """The codes of ``criteria:`` run against every envelope, typed (no layout).

    Without criteria the result holds no codes. The fatigue is added by the run
    (:func:`riser_cli.pipeline.assess_fatigue.assess_fatigue`).
    """
    if not checked_codes(case):
        return DesignChecks()
    checks = tuple(run_checks(case, list(envelopes)))
    summary = {check.code: check.summary() for check in checks}
    warnings = tuple(
        Diagnostic(
            "design-check-failed",
            f"{check.title} fails ({', '.join(summary[check.code].get('failed_criteria', []))})",
            "This warning appears because a design-code limit of `criteria:` is exceeded; "
            "see the check table in report.md.",
            source=NAME,
        )
        for check in checks
        if check.passed is False
    )
    no_yield = yield_strength_warning(case)
    if no_yield is not None:
        warnings += (no_yield,)
    return DesignChecks(codes=checks, summary=summary, warnings=warnings)


def present_checks(
    case: Case, envelopes: Sequence[StationEnvelope], assessed: DesignChecks
) -> Presentation:
    """The design-check section: ``checks.csv``, the utilisation figures, the check table."""
    checks = assessed.codes
    summary = assessed.summary
    # one row per code, analysis and station: analyses on different meshes all fit
    rows_code: list[str] = []
    rows_analysis: list[str] = []
    rows_arc: list[np.ndarray] = []
    rows_u: list[np.ndarray] = []
    rows_z: list[np.ndarray] = []
    # (label, utilisation, elevation, arc length) of each code and analysis
    lines: list[tuple[str, np.ndarray, np.ndarray, np.ndarray]] = []
    for check in checks:
        if check.code not in STATION_CODES:
            continue  # a check of single values (the tensioner stroke): no station rows
        # run_checks gives one result per envelope, in order: the envelope knows the true z
        for env, result in zip(envelopes, check.results, strict=True):
            n = result.arc_length.size
            rows_code += [check.code] * n
            rows_analysis += [result.analysis] * n
            rows_arc.append(result.arc_length)
            rows_u.append(result.utilisation)
            elevation = _result_elevation(case, env, result.arc_length)
            rows_z.append(elevation)
            lines.append(
                (
                    f"{check.code}_{result.analysis}",
                    result.utilisation,
                    elevation,
                    np.asarray(result.arc_length, dtype=float),
                )
            )
    tables: tuple[Table, ...] = ()
    figures: tuple[Figure, ...] = ()
    report: list[Block] = [
        Paragraph(
            "Each code is checked against every analysis that gives an envelope of its "
            "response; the governing analysis is the one with the largest utilisation "
            "(demand / capacity, 1 = at the limit). Envelope extremes are combined as if "
            "they occurred together (conservative)."
        ),
        code_overview(checks, summary),
        check_table(checks),
    ]
    if rows_arc:
        arc = np.concatenate(rows_arc)
        table = Table(
            name="checks",
            title="Utilisation of the design checks along the riser",
            description="One row per code, analysis and station (elevation: the station's z in "
            "the static position).",
            columns=(
                Column("code", tuple(rows_code)),
                Column("analysis", tuple(rows_analysis)),
                Column("arc_length", arc),
                Column("elevation", np.concatenate(rows_z)),
                Column("utilisation", np.concatenate(rows_u)),
            ),
        )
        tables = (table,)
        limit = ((1.0, "limit"),)
        # one style for every line, as the codes and analyses are told apart by colour
        figure = along_riser(
            "checks_utilisation",
            "Design-check utilisation along the riser",
            "utilisation",
            [(label, u, z, "-") for label, u, z, _ in lines],
            label="Utilisation",
            limits=limit,
        )
        figures = (figure,)
        report.append(FigureRef(figure.name))
        top = case.riser.top.elevation
        if any(not env.is_near_vertical(top) for env in envelopes):
            # a catenary or lazy wave: z folds the stations together, arc length does not
            by_s = along_riser(
                "checks_utilisation_arc_length",
                "Design-check utilisation along the line",
                "utilisation",
                [(label, u, s, "-") for label, u, _, s in lines],
                against="arc_length",
                label="Utilisation",
                limits=limit,
            )
            figures += (by_s,)
            report.append(FigureRef(by_s.name))
    bars = single_value_figure(checks)
    if bars is not None:
        figures += (bars,)
        report.append(FigureRef(bars.name))
    notes = sorted(
        {n for check in checks for r in check.results for n in r.notes}
        | {
            f"{check.code} {c.name} ({r.analysis}): {c.note}"
            for check in checks
            for r in check.results
            for c in r.criteria
            if c.note
        }
    )
    if notes:
        report.append(Notes(tuple(notes)))
    if not envelopes:
        report.append(Paragraph("No analysis gave an envelope; nothing was checked."))
    return Presentation(tables=tables, figures=figures, report=tuple(report))
