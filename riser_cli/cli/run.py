"""``riser run``: load, validate, run the analyses, write the result files."""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from riser_cli.cli.common import EXIT_FAILED, EXIT_OK, err, guarded, is_terminal, out

if TYPE_CHECKING:
    from riser_cli.case import LoadedCase
    from riser_cli.model.results import CaseResults
    from riser_cli.pipeline.run import ProgressHook, StepProgressHook


def run_loaded(
    item: LoadedCase,
    only: Sequence[str] | None = None,
    progress: ProgressHook | None = None,
    step_progress: StepProgressHook | None = None,
) -> CaseResults:
    """:func:`riser_cli.run` (the public API) laid out for the writers, imported when a case is
    run: the pipeline (and with it the solvers, scipy and matplotlib) is not loaded at
    ``riser`` start."""
    from riser_cli.api import run

    return run(item, only, progress=progress, step_progress=step_progress).laid_out


def _one_line(text: str) -> str:
    from riser_cli.reports.provenance import one_line

    return one_line(text)


def split_names(values: list[str] | None) -> list[str] | None:
    """``--only a --only b,c`` -> ``[a, b, c]``."""
    if not values:
        return None
    return [name.strip() for value in values for name in value.split(",") if name.strip()]


def load_all(paths: list[Path]) -> list[LoadedCase]:
    """Load every case first, so that one bad file stops the run before anything is written."""
    from riser_cli.api import load_case
    from riser_cli.case.errors import CaseError, Problem

    loaded, problems = [], []
    for path in paths:
        try:
            loaded.append(load_case(path))
        except CaseError as exc:
            problems.extend(exc.problems)
    if problems:
        raise CaseError(problems)
    stems = [p.stem for p in paths]
    duplicates = sorted({s for s in stems if stems.count(s) > 1})
    if duplicates:
        raise CaseError(
            Problem(
                f"several cases are named {stem!r}; their result directories would collide",
                file=str(stem),
                hint="rename one of the files",
            )
            for stem in duplicates
        )
    return loaded


def output_directories(
    paths: list[Path], loaded: list[LoadedCase], out_dir: Path | None
) -> list[Path]:
    """The results directory of each case, each checked before anything is solved (a path that
    cannot be written, or that holds an input, is refused now rather than after the run)."""
    from riser_cli.pipeline import case_inputs, check_output_directory, output_directory

    many = len(paths) > 1
    inputs = [f for item in loaded for f in case_inputs(item)]
    return [check_output_directory(output_directory(path, out_dir, many), inputs) for path in paths]


def print_warnings(results: CaseResults) -> None:
    """Physics and numerics warnings on stderr."""
    for warning in results.all_warnings():
        err.print(f"warning: {results.case_file_name()}: {warning.text()}", markup=False)


def print_checks(path: Path, results: CaseResults) -> None:
    """One line per design code: ``check PASS|FAIL|NOT EVALUATED <code> <file>: ...``.

    PASS and FAIL give the utilisation and where; NOT EVALUATED gives the reason. A pass with
    criteria that no analysis evaluated names them after the utilisation.
    """
    for code, entry in results.checks.items():
        passed = entry.get("pass")
        if passed is None:
            reason = entry.get("reason") or "no value was computed"
            out.print(f"check NOT EVALUATED {code} {path.name}: {reason}", markup=False)
            continue
        verdict = "PASS" if passed else "FAIL"
        u = entry.get("max_utilisation")
        where = entry.get("governing_arc_length_m")
        detail = "no utilisation" if u is None else f"max utilisation {u:.3f}"
        if u is not None and where is not None:
            detail += f" at s = {where:.1f} m ({entry.get('governing_analysis')})"
        failed = entry.get("failed_criteria")
        if failed:
            detail += "; failed: " + ", ".join(failed)
        missing = entry.get("not_evaluated")
        if missing:
            reasons = entry.get("not_evaluated_reasons") or {}
            detail += "; NOT EVALUATED: " + ", ".join(
                f"{name} ({reasons[name]})" if name in reasons else name for name in missing
            )
        out.print(f"check {verdict} {code} {path.name}: {detail}", markup=False)


def command(
    cases: list[Path] = typer.Argument(..., help="Case files (YAML).", show_default=False),
    out_dir: Path | None = typer.Option(
        None,
        "--out",
        "-o",
        help="Results directory (default results/<case stem>/; with several "
        "cases, one sub-directory each).",
    ),
    only: list[str] | None = typer.Option(
        None,
        "--only",
        help="Run only these analyses (repeat or comma-separate); properties always runs.",
    ),
    no_plots: bool = typer.Option(False, "--no-plots", help="Skip the PNG plots (faster)."),
    fail_on_check: bool = typer.Option(
        False,
        "--fail-on-check",
        help="Exit 1 when a design check of the case's criteria (or fatigue) fails, or was "
        "not evaluated unless the case sets criteria: {not_evaluated: ignore} (results are "
        "written).",
    ),
) -> None:
    """Run the analyses a case asks for and write summary.json, report.md, CSVs and plots."""

    def action() -> int:
        from riser_cli.pipeline import write_results

        names = split_names(only)
        loaded = load_all(cases)
        directories = output_directories(cases, loaded, out_dir)
        failed = False
        for path, item, directory in zip(cases, loaded, directories, strict=True):
            progress = _progress_printer() if not is_terminal() else None
            with _step_progress(item.case.name) as step_progress:
                results = run_loaded(item, names, progress=progress, step_progress=step_progress)
            print_warnings(results)
            if "batch" in item.resolved or "monte_carlo" in item.case.analyses.names():
                err.print(
                    f"note: {path} defines a batch; `riser run` ran the case itself, "
                    f"`riser batch {path}` runs the batch",
                    markup=False,
                )
            files = write_results(results, directory, plots=not no_plots)
            out.print(f"wrote {directory}/ ({len(files)} files)", markup=False)
            print_checks(path, results)
            failed |= bool(results.failed_checks(item.case.criteria.not_evaluated))
        return EXIT_FAILED if (fail_on_check and failed) else EXIT_OK

    guarded(action)


def _progress_printer() -> ProgressHook:
    def hook(case_name: str, analysis: str, index: int, count: int) -> None:
        err.print(
            f"running {analysis} ({index + 1}/{count}) for {_one_line(case_name)}", markup=False
        )

    return hook


@contextmanager
def _step_progress(case_name: str) -> Iterator[StepProgressHook]:
    """Progress of the analyses that step in time: a rich bar on a terminal, else plain lines."""
    if not is_terminal():
        last: dict[str, int] = {}

        def plain(analysis: str, done: float, total: float) -> None:
            tenth = int(10 * done / total) if total > 0 else 10
            if tenth > last.get(analysis, -1):
                last[analysis] = tenth
                err.print(
                    f"{analysis}: {10 * tenth}% (t = {done:.6g} s of {total:.6g} s)", markup=False
                )

        yield plain
        return
    from rich.markup import escape
    from rich.progress import (
        BarColumn,
        Progress,
        TaskID,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    columns = (
        TextColumn("{task.description}"),
        BarColumn(),
        TextColumn("t = {task.completed:.1f} of {task.total:.1f} s"),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
    )
    with Progress(*columns, console=err, transient=True) as bar:
        tasks: dict[str, TaskID] = {}

        def draw(analysis: str, done: float, total: float) -> None:
            if analysis not in tasks:
                # the name is text, not rich markup, and stays on one line
                label = escape(f"{_one_line(case_name)}: {analysis}")
                tasks[analysis] = bar.add_task(label, total=total)
            bar.update(tasks[analysis], completed=done, total=total)

        yield draw
