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
from riser_cli.pipeline.outputs import RESULT_MARKERS
from riser_cli.reports import write_all
from riser_cli.reports.atomic import UnsafeOutput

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
    ``run_summary(case, settings)`` lays out its summary alone (no tables, figures or report);
    the design checks still run on the envelopes it gives.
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
    # batches keep the design-check verdicts of every variant, so they are computed in
    # summary-only runs too (cheap: the envelopes are already there)
    checks, check_output = present_checks(loaded.case, outputs)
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
