"""``riser batch``: run (or resume) the batch of a case, with a progress bar."""

from __future__ import annotations

import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

import typer

from riser_cli.cli.common import EXIT_FAILED, EXIT_INTERNAL, EXIT_OK, err, guarded, is_terminal, out

if TYPE_CHECKING:
    from riser_cli.batch import Progress

#: Plain progress lines are printed at most this often [s].
PLAIN_INTERVAL_S = 1.0


def _eta(seconds: float | None) -> str:
    if seconds is None:
        return "?"
    return f"{seconds:.0f}"


class PlainProgress:
    """``progress done=120 total=1000 failed=2 rate=35.2/s elapsed_s=3.4 eta_s=25`` lines."""

    def __init__(self) -> None:
        self.last = -1.0e9

    def __call__(self, p: Progress) -> None:
        now = time.monotonic()
        if p.done < p.total and now - self.last < PLAIN_INTERVAL_S and p.ran:
            return
        self.last = now
        err.print(
            f"progress done={p.done} total={p.total} failed={p.failed} ran={p.ran} "
            f"rate={p.rate:.1f}/s elapsed_s={p.elapsed_s:.1f} eta_s={_eta(p.remaining_s)} "
            f"executor={(p.executor or 'none').replace(' ', '_')} workers={p.workers}",
            markup=False,
        )


class RichProgress:
    """A rich progress bar with the rate and the time to completion (terminals only)."""

    def __init__(self) -> None:
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            TaskID,
            TextColumn,
            TimeElapsedColumn,
            TimeRemainingColumn,
        )
        from rich.progress import Progress as Bar

        self.bar = Bar(
            TextColumn("[bold]batch[/]"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.fields[rate]}"),
            TextColumn("failed {task.fields[failed]}"),
            TimeElapsedColumn(),
            TextColumn("eta"),
            TimeRemainingColumn(),
            TextColumn("{task.fields[where]}"),
            console=err,
            transient=False,
        )
        self.task: TaskID | None = None

    def __enter__(self) -> RichProgress:
        self.bar.start()
        return self

    def __exit__(self, *_: object) -> None:
        self.bar.stop()

    def __call__(self, p: Progress) -> None:
        fields: dict[str, Any] = {
            "rate": f"{p.rate:.1f}/s",
            "failed": p.failed,
            "where": f"{p.executor} x{p.workers}" if p.executor else "",
        }
        if self.task is None:
            self.task = self.bar.add_task("batch", total=p.total, completed=p.done, **fields)
        self.bar.update(self.task, completed=p.done, **fields)


def command(
    case: Path = typer.Argument(..., help="Case file with a batch: block or analyses.monte_carlo."),
    out_dir: Path | None = typer.Option(
        None, "--out", "-o", help="Results directory (default results/<case stem>/)."
    ),
    workers: int | None = typer.Option(
        None,
        "--workers",
        "-j",
        min=1,
        help="Worker processes (default: the case's workers, else every core; small batches "
        "run in-process). 1 = in this process.",
    ),
    scheduler: str | None = typer.Option(
        None, "--scheduler", help="Run on a dask.distributed cluster: tcp://host:8786."
    ),
    scheduler_timeout: float = typer.Option(
        5.0,
        "--scheduler-timeout",
        min=0.1,
        help="Seconds to wait for the dask scheduler to answer before giving up (exit 2).",
    ),
    restart: bool = typer.Option(
        False,
        "--restart",
        help="Discard the stored results of a previous batch in the "
        "results directory and start again.",
    ),
    retry_failed: bool = typer.Option(
        False, "--retry-failed", help="Run the variants that failed before again."
    ),
    no_plots: bool = typer.Option(False, "--no-plots", help="Skip the PNG plots."),
    oversubscribe: bool = typer.Option(
        False,
        "--oversubscribe",
        help="Start every worker asked for, even more than the machine's cores (by default "
        "the workers are capped at the cores, with a warning).",
    ),
    max_variants: int | None = typer.Option(
        None,
        "--max-variants",
        min=1,
        help="Largest batch to accept (default 100,000 variants, or RISER_MAX_VARIANTS).",
    ),
) -> None:
    """Run every variant of a batch (resumes an interrupted one) and write the store, batch.csv,
    batch.xlsx, summary.json, report.md and, for Monte Carlo, its statistics and plots.

    Exit codes: 0 every variant ran, 1 some variants failed (their errors are in the store),
    2 bad input, 130 interrupted (rerun the same command to resume).
    """

    def action() -> int:
        # the batch engine (dask, pandas, the pipeline) is loaded only when a batch runs
        from riser_cli.batch import BatchInterrupted, RunOptions, run_batch
        from riser_cli.batch.executors import WorkersKeepDying
        from riser_cli.case.batch import variant_limit
        from riser_cli.pipeline import output_directory

        directory = output_directory(case, out_dir, many=False)
        options = RunOptions(
            out=directory,
            workers=workers,
            scheduler=scheduler,
            scheduler_timeout_s=scheduler_timeout,
            restart=restart,
            retry_failed=retry_failed,
            plots=not no_plots,
            oversubscribe=oversubscribe,
            warn=lambda message: err.print(f"warning: {message}", markup=False),
        )
        try:
            with variant_limit(max_variants):
                if is_terminal():
                    with RichProgress() as bar:
                        options.progress = bar
                        report = run_batch(case, options)
                else:
                    options.progress = PlainProgress()
                    report = run_batch(case, options)
        except WorkersKeepDying as exc:
            err.print(f"error: {exc}", markup=False)
            return EXIT_INTERNAL
        except BatchInterrupted as stop:
            r = stop.report
            err.print(
                f"interrupted: {r.ok + r.failed} of {r.total} variants are stored in "
                f"{directory}/batch.sqlite; rerun the same command to resume",
                markup=False,
            )
            return 130
        for index, message in report.errors[:5]:
            first = message.splitlines()[0] if message else ""
            err.print(f"failed: variant {index}: {first}", markup=False)
        resumed = f", {report.skipped} already stored" if report.skipped else ""
        out.print(
            f"batch: {report.total} variants, {report.ok} ok, {report.failed} failed "
            f"({report.ran} run now{resumed}; {report.executor or 'nothing to run'}"
            f"{f' x{report.workers}' if report.ran else ''}, {report.wall_time_s:.1f} s)",
            markup=False,
        )
        out.print(f"wrote {directory}/ ({len(report.files)} files and batch.sqlite)", markup=False)
        return EXIT_FAILED if report.failed else EXIT_OK

    guarded(action)
