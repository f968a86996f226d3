"""Run the analyses of a case and hand the results to the report writers."""

from __future__ import annotations

import datetime as _dt
import os
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from functools import partial
from pathlib import Path
from typing import Any

from riser_cli._version import __version__
from riser_cli.case import LoadedCase, load_case
from riser_cli.case.errors import CaseError, Problem
from riser_cli.model.case import Case
from riser_cli.model.checks import CheckResult, CodeCheck, DesignChecks
from riser_cli.model.errors import AnalysisError
from riser_cli.model.results import AnalysisOutput, Assessment, CaseResults
from riser_cli.pipeline.analyses import ANALYSES
from riser_cli.pipeline.assess_fatigue import NAME as FATIGUE_NAME
from riser_cli.pipeline.assess_fatigue import TITLE as FATIGUE_TITLE
from riser_cli.pipeline.assess_fatigue import assess_fatigue
from riser_cli.pipeline.case_data import present_case_data
from riser_cli.pipeline.checks import NAME as CHECKS_NAME
from riser_cli.pipeline.checks import TITLE as CHECKS_TITLE
from riser_cli.pipeline.checks import assess_checks, present_checks, present_overview
from riser_cli.pipeline.envelopes import present_envelopes
from riser_cli.pipeline.failures import is_solver_failure, solver_failure
from riser_cli.pipeline.fatigue import present_fatigue
from riser_cli.pipeline.load_cases import (
    OFFSET_FREE,
    OffsetLoadCase,
    case_of,
    offset_load_cases,
    present_load_cases,
    renamed_envelope,
    renamed_presentation,
    run_name,
    with_governing_load_cases,
)
from riser_cli.pipeline.outputs import RESULT_MARKERS
from riser_cli.pipeline.registry import Analysis
from riser_cli.pipeline.stroke import CODE as STROKE_CODE
from riser_cli.pipeline.stroke import TITLE as STROKE_TITLE
from riser_cli.pipeline.stroke import assess_strokes, stroke_summary, with_stroke_check
from riser_cli.reports import write_all
from riser_cli.reports.atomic import UnsafeOutput

#: Analyses that run the case many times (``riser batch``), skipped by :func:`run_loaded`.
BATCH_ANALYSES = frozenset({"monte_carlo"})

#: Called as each analysis starts: (case name, analysis name, index, count).
ProgressHook = Callable[[str, str, int, int], None]
#: Called while a long analysis steps: (analysis name, done, total), e.g. simulated seconds.
StepProgressHook = Callable[[str, float, float], None]


def selected_analyses(loaded: LoadedCase, only: Sequence[str] | None) -> list[tuple[str, object]]:
    """(name, settings) of the analyses to run, in the order of the case's ``analyses:``.

    ``only`` restricts the run to the analyses named (``properties`` then runs first, whether
    named or not); one the case does not list runs with its default settings.
    """
    case = loaded.case
    names = list(case.analyses.names())
    if only:
        batch = [n for n in only if n in BATCH_ANALYSES]
        if batch:
            # analyses of the schema that run many cases: `riser batch` runs them
            raise CaseError(
                Problem(
                    f"{name} is a batch analysis: run it with `riser batch {loaded.source}`",
                    hint="`riser run --only` takes the per-case analyses: " + ", ".join(ANALYSES),
                    file=loaded.source,
                )
                for name in batch
            )
        unknown = [n for n in only if n not in ANALYSES]
        if unknown:
            raise CaseError(
                Problem(
                    f"unknown analysis {name!r}",
                    hint="available: " + ", ".join(ANALYSES),
                    file=loaded.source,
                )
                for name in unknown
            )
        names = ["properties"] + [n for n in only if n != "properties"]
    chosen = []
    for name in dict.fromkeys(names):
        if name in BATCH_ANALYSES:
            continue  # runs many cases: `riser batch` runs it, not the per-case pipeline
        settings = case.analyses.get(name) or ANALYSES[name].default_settings()
        chosen.append((name, settings))
    return chosen


@dataclass(frozen=True)
class AnalysisRun:
    """One analysis of a run: its settings, the solver's typed result and its assessment.

    Attributes
    ----------
    entry : Analysis
        The registry entry.
    settings : object
        The analysis' settings class instance.
    result : object
        What ``entry.solve`` returned (``StaticAnalysis``, ``NaturalFrequencyResult``...).
    assessment : Assessment
        Summary, envelopes, fatigue, warnings.
    wall_time_s : float
        Solve and assessment time [s].
    case : Case or None
        The case it ran on when that differs from the loaded one (the VIV-amplified drag).
    """

    entry: Analysis
    settings: Any
    result: Any
    assessment: Assessment
    wall_time_s: float
    case: Case | None = None

    @property
    def name(self) -> str:
        """Analysis key."""
        return self.entry.name


@dataclass(frozen=True)
class CaseAssessment:
    """A run before layout: every analysis' typed result and assessment, and the checks.

    Attributes
    ----------
    loaded : LoadedCase
    runs : tuple of AnalysisRun
        In the order run.
    checks : DesignChecks
        Design codes and fatigue, typed.
    checks_time_s : float
        Time the design checks took [s].
    load_cases : tuple of OffsetLoadCase
        The offsets of a load-case set (``vessel.offsets``), whose runs are named
        ``<analysis>_<load case>``; empty for a case run once.
    """

    loaded: LoadedCase
    runs: tuple[AnalysisRun, ...]
    checks: DesignChecks
    checks_time_s: float = 0.0
    load_cases: tuple[OffsetLoadCase, ...] = ()


def _call(loaded: LoadedCase, name: str, step: Callable[..., Any], *args: Any) -> Any:
    """``step(*args)``, one step of an analysis; input problems point at the case file, solver
    failures name the analysis."""
    try:
        return step(*args)
    except CaseError as exc:
        raise CaseError(replace(p, file=p.file or loaded.source) for p in exc.problems) from None
    except AnalysisError as exc:
        raise exc.in_analysis(name, loaded.source) from None
    except Exception as exc:
        if not is_solver_failure(exc):
            raise
        raise solver_failure(name, exc).in_analysis(name, loaded.source) from exc


def run_analysis(
    case: Case,
    name: str,
    settings: Any = None,
    present: bool = True,
    progress: Callable[[float, float], None] | None = None,
) -> AnalysisOutput:
    """Solve, assess and (with ``present``) lay out one analysis of ``case``, outside a run.

    ``settings`` default to the case's own for ``name`` (or the analysis' defaults). For tests,
    benchmarks and scripts that study one analysis; a run also does the design checks.
    """
    entry = ANALYSES[name]
    chosen = settings or case.analyses.get(name) or entry.default_settings()
    start = time.perf_counter()
    result = entry.solve(case, chosen, progress)
    assessment = entry.assess(case, chosen, result, progress)
    shown = entry.present(case, chosen, result, assessment) if present else None
    return AnalysisOutput.of(name, entry.title, assessment, shown, time.perf_counter() - start)


def assess_loaded(
    loaded: LoadedCase,
    only: Sequence[str] | None = None,
    progress: ProgressHook | None = None,
    step_progress: StepProgressHook | None = None,
) -> CaseAssessment:
    """Solve and assess the analyses of a loaded case, then run its design checks and fatigue.

    Nothing is laid out: this is what batches and Monte Carlo call. ``step_progress`` goes to
    the analyses that step in time (``reports_progress``). A case with ``vessel.offsets`` runs
    as a load-case set (:mod:`riser_cli.pipeline.load_cases`).
    """
    load_cases = offset_load_cases(loaded.case)
    if load_cases:
        return _assess_load_case_set(loaded, load_cases, only, progress, step_progress)
    runs = _run_analyses(loaded, loaded.case, only, progress, step_progress)
    runs, stroke = _with_strokes(loaded.case, runs)
    start = time.perf_counter()
    checks = _design_checks(loaded.case, runs, stroke)
    return CaseAssessment(loaded, tuple(runs), checks, time.perf_counter() - start)


def _run_analyses(
    loaded: LoadedCase,
    case: Case,
    only: Sequence[str] | None,
    progress: ProgressHook | None,
    step_progress: StepProgressHook | None,
    skip: Sequence[str] = (),
) -> list[AnalysisRun]:
    """Solve and assess every analysis of the run on ``case`` (the loaded case or one load
    case of its set) but those in ``skip``, VIV's amplified drag handed on."""
    loaded_case = case
    runs: list[AnalysisRun] = []
    chosen = [(n, s) for n, s in _viv_first(selected_analyses(loaded, only)) if n not in skip]
    for index, (name, settings) in enumerate(chosen):
        if progress:
            progress(case.name, name, index, len(chosen))
        entry = ANALYSES[name]
        hook = (
            partial(step_progress, name)
            if step_progress is not None and entry.reports_progress
            else None
        )
        start = time.perf_counter()
        result = _call(loaded, name, entry.solve, case, settings, hook)
        assessment = _call(loaded, name, entry.assess, case, settings, result, hook)
        ran_on = None if case is loaded.case else case
        runs.append(
            AnalysisRun(entry, settings, result, assessment, time.perf_counter() - start, ran_on)
        )
        profile = getattr(assessment, "drag_profile", ())
        if profile:
            # one iteration: the analyses after VIV see its amplified drag (docs/viv.md)
            case = replace(
                loaded_case, riser=replace(loaded_case.riser, drag_amplification=profile)
            )
    return runs


def _with_strokes(case: Case, runs: list[AnalysisRun]) -> tuple[list[AnalysisRun], Any]:
    """The runs with their stroke keys, and the stroke check (None without a limit)."""
    strokes, stroke = assess_strokes(case, [(run.name, run.settings, run.result) for run in runs])
    runs = [
        _with_summary(run, stroke_summary(strokes[run.name])) if run.name in strokes else run
        for run in runs
    ]
    return runs, stroke


def _design_checks(case: Case, runs: Sequence[AnalysisRun], stroke: Any) -> DesignChecks:
    """The codes of ``criteria:`` on every envelope, the stroke check and the fatigue."""
    checks = assess_checks(case, [env for run in runs for env in run.assessment.envelopes])
    if stroke is not None:
        checks = with_stroke_check(checks, stroke)
    fatigue = assess_fatigue(
        case, [f for run in runs for f in run.assessment.fatigue], [run.name for run in runs]
    )
    if fatigue is not None:
        checks = replace(
            checks, fatigue=fatigue, summary={**checks.summary, "fatigue": fatigue.summary}
        )
    return checks


def _renamed_run(run: AnalysisRun, label: str) -> AnalysisRun:
    """A run of one load case under its set name (``static_far``): summary, envelopes,
    fatigue and laid-out files carry the load case."""
    entry = run.entry
    present = entry.present

    def present_renamed(case: Case, settings: Any, result: Any, assessment: Any):
        return renamed_presentation(present(case, settings, result, assessment), label)

    renamed = replace(
        entry,
        name=run_name(entry.name, label),
        title=f"{entry.title} ({label} offset)",
        present=present_renamed,
    )
    assessment = replace(
        run.assessment,
        envelopes=tuple(renamed_envelope(env, label) for env in run.assessment.envelopes),
        fatigue=tuple(
            replace(f, analysis=run_name(f.analysis, label)) for f in run.assessment.fatigue
        ),
        # a warning of one offset's run says which offset it comes from
        warnings=tuple(
            replace(w, source=run_name(w.source, label)) if w.source == entry.name else w
            for w in run.assessment.warnings
        ),
    )
    return replace(run, entry=renamed, assessment=assessment)


def _renamed_result(result: CheckResult, label: str) -> CheckResult:
    """A check result of one load case under its set name, its notes too."""
    name = run_name(result.analysis, label)
    notes = tuple(n.replace(f"{result.analysis}:", f"{name}:", 1) for n in result.notes)
    return replace(result, analysis=name, notes=notes)


def _assess_load_case_set(
    loaded: LoadedCase,
    load_cases: Sequence[OffsetLoadCase],
    only: Sequence[str] | None,
    progress: ProgressHook | None,
    step_progress: StepProgressHook | None,
) -> CaseAssessment:
    """Every analysis on each offset of the set, then the checks on all of them together."""
    runs: list[AnalysisRun] = []
    stroke_results = []
    for number, item in enumerate(load_cases):
        case = case_of(loaded.case, item)
        # the analyses that do not depend on the offset run with the first load case only
        skip = OFFSET_FREE if number else ()
        own, stroke = _with_strokes(
            case, _run_analyses(loaded, case, only, progress, step_progress, skip)
        )
        for run in own:
            if run.name in OFFSET_FREE:
                runs.append(replace(run, case=None))
            else:
                runs.append(_renamed_run(run, item.label))
        if stroke is not None:
            names = {run.name for run in own}
            stroke_results += [
                _renamed_result(r, item.label) if r.analysis in names else r
                for r in stroke.results
                if r.analysis in names or number == 0
            ]
    merged = None
    if stroke_results:
        merged = CodeCheck(code=STROKE_CODE, title=STROKE_TITLE, results=tuple(stroke_results))
    start = time.perf_counter()
    checks = _design_checks(loaded.case, runs, merged)
    checks = replace(checks, summary=with_governing_load_cases(checks.summary, load_cases))
    return CaseAssessment(
        loaded, tuple(runs), checks, time.perf_counter() - start, tuple(load_cases)
    )


def _with_summary(run: AnalysisRun, extra: dict) -> AnalysisRun:
    """``run`` with keys added to its assessment's summary."""
    assessment = replace(run.assessment, summary={**run.assessment.summary, **extra})
    return replace(run, assessment=assessment)


def _viv_first(chosen: list[tuple[str, Any]]) -> list[tuple[str, Any]]:
    """VIV with ``drag_amplification`` runs right after ``properties``, so that the analyses
    after it take its amplified drag."""
    viv = [(n, s) for n, s in chosen if n == "viv" and getattr(s, "drag_amplification", False)]
    if not viv:
        return chosen
    rest = [(n, s) for n, s in chosen if n != "viv"]
    head = [item for item in rest if item[0] == "properties"]
    return head + viv + [item for item in rest if item[0] != "properties"]


def present_assessment(assessed: CaseAssessment, summary_only: bool = False) -> CaseResults:
    """Lay out an assessed run for the writers; ``summary_only`` keeps the summaries and
    warnings alone (no tables, figures or report text)."""
    loaded = assessed.loaded
    case = loaded.case
    full = not summary_only
    outputs = tuple(
        AnalysisOutput.of(
            run.name,
            run.entry.title,
            run.assessment,
            run.entry.present(run.case or case, run.settings, run.result, run.assessment)
            if full
            else None,
            run.wall_time_s,
        )
        for run in assessed.runs
    )
    checks = assessed.checks
    check_output = None
    if checks.codes:
        envelopes = [env for run in assessed.runs for env in run.assessment.envelopes]
        check_output = AnalysisOutput.of(
            CHECKS_NAME,
            CHECKS_TITLE,
            Assessment(checks.summary, warnings=checks.warnings),
            present_checks(case, envelopes, checks) if full else None,
            assessed.checks_time_s,
        )
    fatigue_output = None
    if checks.fatigue is not None:
        fatigue_output = AnalysisOutput.of(
            FATIGUE_NAME,
            FATIGUE_TITLE,
            Assessment(checks.fatigue.summary, warnings=checks.fatigue.warnings),
            present_fatigue(case, checks.fatigue) if full else None,
        )
    if assessed.load_cases:
        outputs += (
            present_load_cases(case, assessed.load_cases, outputs, assessed.checks.summary, full),
        )
    envelope_output = present_envelopes(case, outputs) if full else None
    n_warnings = len(loaded.warnings) + sum(
        len(o.warnings)
        for o in (*outputs, envelope_output, check_output, fatigue_output)
        if o is not None
    )
    return CaseResults(
        case_name=case.name,
        description=case.description,
        source=loaded.source,
        case_hash=loaded.case_hash,
        resolved=loaded.resolved,
        outputs=outputs,
        version=__version__,
        created=_dt.datetime.now(_dt.UTC).replace(microsecond=0).isoformat(),
        warnings=loaded.warnings,
        checks=checks.summary,
        check_output=check_output,
        output_options=case.outputs,
        case_data=present_case_data(case) if full else None,
        overview=present_overview(case, outputs, checks.summary, n_warnings) if full else None,
        envelope_output=envelope_output,
        fatigue_output=fatigue_output,
    )


def run_loaded(
    loaded: LoadedCase,
    only: Sequence[str] | None = None,
    progress: ProgressHook | None = None,
    step_progress: StepProgressHook | None = None,
    summary_only: bool = False,
) -> CaseResults:
    """Run the analyses of an already loaded case: assess, then lay out.

    ``summary_only`` (batches that keep only summary values): no tables, figures or report;
    the design checks still run on the envelopes.
    """
    assessed = assess_loaded(loaded, only, progress, step_progress)
    return present_assessment(assessed, summary_only=summary_only)


def run_case(path: str | os.PathLike, only: Sequence[str] | None = None) -> CaseResults:
    """Load the case file at ``path`` and run it."""
    return run_loaded(load_case(path), only)


def write_results(
    results: CaseResults,
    directory: str | os.PathLike,
    plots: bool = True,
    extra: dict[str, bytes] | None = None,
    keep: tuple[str, ...] = (),
    markers: tuple[str, ...] = RESULT_MARKERS,
) -> list[Path]:
    """Write every result file of ``results`` into ``directory``, as a whole.

    The run is written into a hidden sibling directory that then replaces ``directory`` (see
    :class:`riser_cli.reports.atomic.StagedDirectory`): a reader, or a run killed half-way,
    sees the complete old results or the complete new ones, and no file of an earlier run is
    left (but the ``keep`` entries, e.g. a batch store). Plots are written when ``plots`` is
    True and the case's ``outputs: {plots:}`` allows it.

    Raises
    ------
    CaseError
        ``directory`` holds files riser did not write, or it cannot be written.
    """
    plots = plots and results.output_options.plots
    try:
        return write_all(
            results, Path(directory), plots=plots, extra=extra, keep=keep, markers=markers
        )
    except UnsafeOutput as exc:
        raise CaseError(
            [Problem(str(exc), file=str(directory), hint="give a new or empty directory")]
        ) from None
    except OSError as exc:
        raise CaseError(
            [Problem(f"cannot write the results: {exc.strerror or exc}", file=str(directory))]
        ) from None
