"""Run the analyses of a case and hand the results to the report writers."""

from __future__ import annotations

import datetime as _dt
import os
import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from functools import partial
from pathlib import Path

from riser_cli._version import __version__
from riser_cli.case import LoadedCase, load_case
from riser_cli.case.build import ANALYSIS_BUILDERS
from riser_cli.case.errors import CaseError, Problem
from riser_cli.model.errors import AnalysisError
from riser_cli.model.results import AnalysisOutput, CaseResults
from riser_cli.pipeline.analyses import ANALYSES
from riser_cli.pipeline.case_data import present_case_data
from riser_cli.pipeline.checks import present_checks, present_overview
from riser_cli.pipeline.envelopes import present_envelopes
from riser_cli.pipeline.failures import is_solver_failure, solver_failure
from riser_cli.pipeline.fatigue import present_fatigue_section
from riser_cli.reports import write_all

#: Analyses that run the case many times (``riser batch``), skipped by :func:`run_loaded`.
BATCH_ANALYSES = frozenset({"monte_carlo"})

#: Called as each analysis starts: (case name, analysis name, index, count).
ProgressHook = Callable[[str, str, int, int], None]
#: Called while a long analysis steps: (analysis name, done, total), e.g. simulated seconds.
StepProgressHook = Callable[[str, float, float], None]


def selected_analyses(loaded: LoadedCase, only: Sequence[str] | None) -> list[tuple[str, object]]:
    """(name, settings) of the analyses to run; ``properties`` always first.

    ``only`` restricts the run to the analyses named; one the case does not list runs with its
    default settings.
    """
    case = loaded.case
    names = list(case.analyses.names())
    if only:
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
        settings = case.analyses.get(name) or ANALYSIS_BUILDERS[name]({})
        chosen.append((name, settings))
    return chosen


def run_loaded(
    loaded: LoadedCase,
    only: Sequence[str] | None = None,
    progress: ProgressHook | None = None,
    step_progress: StepProgressHook | None = None,
    summary_only: bool = False,
) -> CaseResults:
    """Run the analyses of an already loaded case.

    ``step_progress`` goes to the analyses that step in time (their module sets
    ``REPORTS_PROGRESS``); input problems they find are reported against the case file.
    ``summary_only`` (batches that keep only summary values): an adapter with a
    ``run_summary(case, settings)`` lays out its summary alone (no tables, figures or report),
    and the design checks are skipped.
    """
    outputs: list[AnalysisOutput] = []
    chosen = selected_analyses(loaded, only)
    for index, (name, settings) in enumerate(chosen):
        if progress:
            progress(loaded.case.name, name, index, len(chosen))
        start = time.perf_counter()
        module = ANALYSES[name]
        runner = getattr(module, "run_summary", None) if summary_only else None
        try:
            if runner is not None:
                output = runner(loaded.case, settings)
            elif step_progress is not None and getattr(module, "REPORTS_PROGRESS", False):
                output = module.run(loaded.case, settings, progress=partial(step_progress, name))
            else:
                output = module.run(loaded.case, settings)
        except CaseError as exc:
            raise CaseError(
                replace(p, file=p.file or loaded.source) for p in exc.problems
            ) from None
        except AnalysisError as exc:
            raise exc.in_analysis(name, loaded.source) from None
        except Exception as exc:
            if not is_solver_failure(exc):
                raise
            raise solver_failure(name, exc).in_analysis(name, loaded.source) from exc
        elapsed = time.perf_counter() - start
        outputs.append(_with_time(output, elapsed))
    start = time.perf_counter()
    checks, check_output = ({}, None) if summary_only else present_checks(loaded.case, outputs)
    if check_output is not None:
        check_output = _with_time(check_output, time.perf_counter() - start)
    fatigue, fatigue_output = present_fatigue_section(loaded.case, outputs)
    if fatigue_output is not None:
        checks = {**checks, "fatigue": fatigue}
    envelope_output = present_envelopes(loaded.case, outputs)
    n_warnings = len(loaded.warnings) + sum(
        len(o.warnings)
        for o in (*outputs, envelope_output, check_output, fatigue_output)
        if o is not None
    )
    return CaseResults(
        case_name=loaded.case.name,
        description=loaded.case.description,
        source=loaded.source,
        case_hash=loaded.case_hash,
        resolved=loaded.resolved,
        outputs=tuple(outputs),
        version=__version__,
        created=_dt.datetime.now(_dt.UTC).replace(microsecond=0).isoformat(),
        warnings=loaded.warnings,
        checks=checks,
        check_output=check_output,
        output_options=loaded.case.outputs,
        case_data=present_case_data(loaded.case),
        overview=present_overview(loaded.case, outputs, checks, n_warnings),
        envelope_output=envelope_output,
        fatigue_output=fatigue_output,
    )


def _with_time(output: AnalysisOutput, elapsed: float) -> AnalysisOutput:
    return replace(output, wall_time_s=elapsed)


def run_case(path: str | os.PathLike, only: Sequence[str] | None = None) -> CaseResults:
    """Load the case file at ``path`` and run it."""
    return run_loaded(load_case(path), only)


def output_directory(
    case_path: str | os.PathLike, out: str | os.PathLike | None, many: bool
) -> Path:
    """Where a case's results go: ``results/<stem>/``, ``OUT/`` or ``OUT/<stem>/`` for several."""
    stem = Path(case_path).stem
    if out is None:
        return Path("results") / stem
    return Path(out) / stem if many else Path(out)


def write_results(
    results: CaseResults, directory: str | os.PathLike, plots: bool = True
) -> list[Path]:
    """Write every result file of ``results`` into ``directory`` (atomically, file by file).

    Plots are written when ``plots`` is True and the case's ``outputs: {plots:}`` allows it.
    """
    plots = plots and results.output_options.plots
    return write_all(results, Path(directory), plots=plots)
