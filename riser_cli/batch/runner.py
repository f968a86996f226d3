"""Run a batch: plan, resume from the store, execute, store, export, post-process.

:func:`run_batch` is what ``riser batch`` calls. Rerunning it on the same results directory
resumes: the variants already in the store are skipped (failed ones too, unless
``retry_failed``), so nothing is lost and nothing runs twice; a store made for another batch
definition is refused.
"""

from __future__ import annotations

import datetime as _dt
import os
import shutil
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import cast

from riser_cli._version import __version__
from riser_cli.batch import monte_carlo
from riser_cli.batch.executors import (
    SCHEDULER_TIMEOUT_S,
    DaskCluster,
    Executor,
    InProcess,
    Outcome,
    ProcessPool,
    SchedulerProblem,
    Task,
    WorkerContext,
    run_chunk,
    run_variant,
)
from riser_cli.batch.export import governing_table, governing_variants, store_table
from riser_cli.batch.spec import BatchPlan, definition_changes, plan_batch
from riser_cli.batch.store import STORE_NAME, BatchStore, StoreCorrupt, StoreMismatch
from riser_cli.case import CaseError, LoadedCase, Problem
from riser_cli.case.batch import BatchSource, load_batch_case
from riser_cli.model.batch import MonteCarloSettings
from riser_cli.model.results import (
    AnalysisOutput,
    Block,
    CaseResults,
    Code,
    Inline,
    Notes,
    Paragraph,
    TableBlock,
)
from riser_cli.pipeline import case_inputs, check_output_directory, run_loaded, write_results
from riser_cli.reports.provenance import provenance_line
from riser_cli.reports.xlsx import sheet_from_table, workbook_bytes

#: Automatic mode runs in this process when the rest of the batch would take less [s] (a pool
#: of spawned workers costs about a second to start).
IN_PROCESS_SECONDS = 3.0
#: Largest batch whose ``batch.xlsx`` is written without ``outputs: {xlsx: true}`` (a workbook
#: of 10,000 rows takes longer to write than the statistics; ``riser export`` makes one later).
XLSX_MAX_VARIANTS = 2000
#: Target duration of one task sent to a worker [s] (amortises the inter-process traffic).
TASK_SECONDS = 0.25
MAX_CHUNK = 64
#: What a batch's results directory holds besides its result files (kept when they are
#: rewritten), and the files that mark a directory as one a batch may write into.
BATCH_KEEP = (STORE_NAME, f"{STORE_NAME}-wal", f"{STORE_NAME}-shm", "variants")
BATCH_MARKERS = ("summary.json", STORE_NAME)


@dataclass(frozen=True)
class Progress:
    """Where a running batch stands.

    Attributes
    ----------
    done : int
        Variants in the store (this session and before).
    total : int
    failed : int
        Failed variants in the store.
    ran : int
        Variants run in this session.
    elapsed_s : float
        Time since this session started [s].
    executor : str
        ``in-process``, ``process pool`` or ``dask``.
    workers : int
    """

    done: int
    total: int
    failed: int
    ran: int
    elapsed_s: float
    executor: str = ""
    workers: int = 1

    @property
    def rate(self) -> float:
        """Variants per second in this session."""
        return self.ran / self.elapsed_s if self.elapsed_s > 0 else 0.0

    @property
    def remaining_s(self) -> float | None:
        """Estimated time to completion [s], None before the first variant of the session."""
        if self.ran == 0 or self.rate == 0:
            return None
        return (self.total - self.done) / self.rate


@dataclass
class RunOptions:
    """How to run a batch.

    Attributes
    ----------
    out : Path
        Results directory (store, tables, summary).
    workers : int or None
        Overrides the case's ``workers``; None = as the case says, else automatic.
    scheduler : str or None
        Overrides the case's scheduler address.
    restart : bool
        Discard the store of a previous batch in ``out`` first.
    retry_failed : bool
        Run the failed variants again.
    plots : bool
        Write the PNG figures.
    progress : callable or None
        Called with a :class:`Progress` after each stored result.
    worker_function : callable
        The pool's worker function (tests inject one that crashes).
    scheduler_timeout_s : float
        Seconds to wait for the dask scheduler to answer.
    oversubscribe : bool
        Start as many worker processes as asked even when that is more than the cores (by
        default the count is capped at the cores, with a warning: more processes than cores only
        share the same cores and make the batch slower).
    warn : callable or None
        Called with each warning as it arises (the command line prints it at once); the
        warnings are also kept in :attr:`BatchReport.warnings`.
    """

    out: Path
    workers: int | None = None
    scheduler: str | None = None
    restart: bool = False
    retry_failed: bool = False
    plots: bool = True
    progress: Callable[[Progress], None] | None = None
    worker_function: Callable = run_chunk
    scheduler_timeout_s: float = SCHEDULER_TIMEOUT_S
    oversubscribe: bool = False
    warn: Callable[[str], None] | None = None


def capped_workers(requested: int, cores: int, oversubscribe: bool) -> tuple[int, str | None]:
    """Worker processes to start for ``requested`` on ``cores`` cores, and a warning if capped."""
    if requested <= cores or oversubscribe:
        return requested, None
    return cores, (
        f"{requested} workers asked for but this machine has {cores} cores: running {cores} "
        "(more processes than cores only make the batch slower; --oversubscribe keeps "
        f"{requested})"
    )


@dataclass
class BatchReport:
    """What a batch run did."""

    plan: BatchPlan
    out: Path
    total: int
    ok: int
    failed: int
    ran: int
    skipped: int
    executor: str
    workers: int
    session: int
    wall_time_s: float
    files: list[Path] = field(default_factory=list)
    errors: list[tuple[int, str]] = field(default_factory=list)
    interrupted: bool = False
    warnings: list[str] = field(default_factory=list)


class BatchInterrupted(Exception):
    """The batch was stopped (Ctrl-C); everything stored so far is kept."""

    def __init__(self, report: BatchReport):
        super().__init__("interrupted")
        self.report = report


def _tasks(plan: BatchPlan, pending: list[int]) -> list[Task]:
    tasks = []
    for index in pending:
        v = plan.variants[index]
        tasks.append(Task(v.index, v.overrides(), v.inputs, v.seed, v.label))
    return tasks


def _open_store(plan: BatchPlan, options: RunOptions) -> BatchStore:
    path = Path(options.out) / STORE_NAME
    if options.restart:
        for suffix in ("", "-wal", "-shm"):
            candidate = Path(str(path) + suffix)
            if candidate.is_dir() and not candidate.is_symlink():
                raise CaseError(
                    [
                        Problem(
                            "is a directory, not a batch store; --restart removes only a store",
                            file=str(candidate),
                            hint="move the directory away, or choose another --out directory",
                        )
                    ]
                )
            if os.path.lexists(candidate):
                candidate.unlink()
        variants_dir = Path(options.out) / "variants"
        if variants_dir.is_dir():
            shutil.rmtree(variants_dir)
    try:
        store = BatchStore(path)
    except StoreCorrupt as exc:
        raise CaseError(
            [
                Problem(
                    f"the batch store cannot be read ({exc.reason})",
                    file=str(path),
                    hint="rerun with --restart to discard it and run the batch again, or "
                    "choose another --out directory",
                )
            ]
        ) from None
    try:
        store.begin_session(
            plan.definition_hash,
            plan.definition,
            {
                "case_file": plan.source.filename,
                "riser_cli_version": __version__,
                "kind": plan.kind,
                "variants": len(plan.variants),
            },
        )
    except StoreMismatch as exc:
        store.close()
        changes = definition_changes(exc.old_definition, exc.new_definition)
        raise CaseError(
            [
                Problem(
                    f"{path} holds the results of a different batch, and results of two "
                    f"batches are not mixed; what changed: {'; '.join(changes)}",
                    file=plan.source.filename,
                    hint="rerun with --restart to discard the stored results, or choose "
                    "another --out directory",
                )
            ]
        ) from None
    return store


def _connect(
    context: WorkerContext, address: str, options: RunOptions, filename: str
) -> DaskCluster:
    """Connect to the dask scheduler, or a :class:`CaseError` saying why not."""
    try:
        cluster = DaskCluster(
            context,
            address,
            timeout_s=options.scheduler_timeout_s,
            function=options.worker_function,
        )
        cluster.connect()
    except SchedulerProblem as exc:
        raise CaseError(
            [
                Problem(
                    str(exc),
                    path=("--scheduler",),
                    file=filename,
                    hint="start the scheduler (dask scheduler), check the address, or run "
                    "without --scheduler on this machine",
                )
            ]
        ) from None
    return cluster


def _chunk_size(seconds_per_variant: float, pending: int, workers: int) -> int:
    by_time = int(TASK_SECONDS / max(seconds_per_variant, 1e-6))
    by_balance = max(1, pending // (4 * workers))
    return max(1, min(MAX_CHUNK, by_time, by_balance))


def run_batch(case: str | os.PathLike | BatchSource, options: RunOptions) -> BatchReport:
    """Run (or resume) the batch of a case file.

    Raises
    ------
    CaseError
        Bad case or batch, or a store that holds another batch.
    BatchInterrupted
        On Ctrl-C, after the store is closed with every finished variant in it.
    """
    source = case if isinstance(case, BatchSource) else load_batch_case(case)
    plan = plan_batch(source)
    out = Path(options.out)
    # refused now, before the store is made or anything runs
    inputs = case_inputs(cast(LoadedCase, source.loaded))
    check_output_directory(out, inputs, markers=BATCH_MARKERS)
    context = WorkerContext(
        template=source.template,
        filename=source.filename,
        analyses=plan.analyses,
        outputs=plan.outputs,
        keep_results=plan.keep_results,
        marks=source.marks,
    )
    scheduler = options.scheduler or plan.execution.scheduler
    cluster = _connect(context, scheduler, options, source.filename) if scheduler else None
    try:
        store = _open_store(plan, options)
    except BaseException:
        if cluster is not None:
            cluster.close()
        raise
    start = time.perf_counter()
    total = len(plan.variants)
    done = store.done(include_failed=not options.retry_failed)
    pending = [i for i in range(total) if i not in done]
    counts = store.counts()
    report = BatchReport(
        plan=plan,
        out=out,
        total=total,
        ok=counts.get("ok", 0),
        failed=counts.get("failed", 0),
        ran=0,
        skipped=total - len(pending),
        executor="",
        workers=1,
        session=store.session,
        wall_time_s=0.0,
    )
    workers = options.workers or plan.execution.workers

    recorded: set[int] = set()
    previously_failed = (
        {r.variant for r in store.rows() if r.status == "failed"} if options.retry_failed else set()
    )

    def stored(outcomes: list[Outcome]) -> None:
        if plan.keep_results:
            for outcome in outcomes:
                if outcome.results is not None:
                    write_results(
                        outcome.results, out / "variants" / f"{outcome.index:06d}", plots=False
                    )
                    outcome.results = None
        fresh = [o for o in outcomes if o.index not in recorded]
        store.record(fresh, replace=options.retry_failed)
        for outcome in fresh:
            recorded.add(outcome.index)
            if outcome.index in previously_failed:
                report.failed -= 1  # a retried variant replaces its failed row
            if outcome.status == "ok":
                report.ok += 1
            else:
                report.failed += 1
        report.ran += len(fresh)
        for outcome in outcomes:
            if outcome.status == "failed" and len(report.errors) < 20:
                report.errors.append((outcome.index, outcome.error or ""))
        if options.progress:
            options.progress(
                Progress(
                    report.ok + report.failed,
                    total,
                    report.failed,
                    report.ran,
                    time.perf_counter() - start,
                    report.executor,
                    report.workers,
                )
            )

    try:
        tasks = _tasks(plan, pending)
        if options.progress:
            options.progress(Progress(report.ok + report.failed, total, report.failed, 0, 0.0))
        executor: Executor | None
        if tasks and cluster is not None:
            executor = cluster
        elif tasks:
            # the first variant runs here: it times the analysis and checks the set-up
            report.executor, report.workers = "in-process", 1
            probe = run_variant(context, tasks[0])
            stored([probe])
            tasks = tasks[1:]
            per_variant = probe.wall_time_s or 0.0
            cores = os.cpu_count() or 1
            if workers is None:
                small = len(tasks) * per_variant < IN_PROCESS_SECONDS
                workers = 1 if (small or cores == 1) else cores
            workers, warning = capped_workers(workers, cores, options.oversubscribe)
            if warning:
                report.warnings.append(warning)
                if options.warn:
                    options.warn(warning)
            if workers <= 1 or not tasks:
                executor = InProcess(context)
            else:
                executor = ProcessPool(
                    context,
                    workers,
                    _chunk_size(per_variant, len(tasks), workers),
                    function=options.worker_function,
                )
        else:
            executor = None
        if executor is not None and tasks:
            report.executor = executor.name
            report.workers = getattr(executor, "workers", 1) or 1
            for outcomes in executor.run(tasks):
                report.workers = getattr(executor, "workers", report.workers) or report.workers
                stored(outcomes)
    except KeyboardInterrupt:
        report.interrupted = True
        report.wall_time_s = time.perf_counter() - start
        store.close()
        raise BatchInterrupted(report) from None
    except BaseException:
        store.close()
        raise
    finally:
        if cluster is not None:
            cluster.close()
    report.wall_time_s = time.perf_counter() - start
    rows = list(store.rows())
    store.close()
    report.files = finish(plan, rows, out, options.plots, report)
    return report


def batch_output(plan: BatchPlan, rows, report: BatchReport) -> AnalysisOutput:
    """The ``batch`` section of the stored rows: ``batch.csv``, the summary (counts, the
    governing variant of each design code) and the report blocks."""
    rows = list(rows)
    loaded = plan.source.loaded
    input_keys = list(dict.fromkeys(k for v in plan.variants for k in v.inputs))
    table = store_table(rows, input_keys)
    ok = sum(1 for r in rows if r.status == "ok")
    failed = sum(1 for r in rows if r.status == "failed")
    summary = {
        "kind": plan.kind,
        "variants": len(plan.variants),
        "completed": ok,
        "failed": failed,
        "missing": len(plan.variants) - ok - failed,
        "analyses": list(plan.analyses),
        "definition_sha256": plan.definition_hash,
        "store": STORE_NAME,
        "workbook": "batch.xlsx"
        if len(plan.variants) <= XLSX_MAX_VARIANTS or loaded.case.outputs.xlsx
        else None,
        "sessions": report.session,
        "executor": report.executor,
        "workers": report.workers,
        "variant_wall_time_s": sum(r.wall_time_s or 0.0 for r in rows),
    }
    workbook = len(plan.variants) <= XLSX_MAX_VARIANTS or loaded.case.outputs.xlsx
    files: tuple[Inline, ...] = (
        (" and ", Code("batch.xlsx"), ".")
        if workbook
        else (
            f" (no workbook above {XLSX_MAX_VARIANTS} variants unless the case sets ",
            Code("outputs: {xlsx: true}"),
            "; ",
            Code("riser export"),
            " writes one from this directory).",
        )
    )
    blocks: list[Block] = [
        Paragraph(
            (
                f"{len(plan.variants)} variants of this case, each validated as a full case and "
                f"run with {', '.join(plan.analyses)}: {ok} completed, {failed} failed. One row "
                "per variant in ",
                Code(STORE_NAME),
                " (SQLite), ",
                Code("batch.csv"),
                *files,
            )
        ),
    ]
    governing = governing_variants(rows)
    if governing:
        summary["checks"] = governing
        blocks += [
            Paragraph(
                (
                    "Design checks: the governing variant of each code is the one with the "
                    "largest utilisation (",
                    Code("checks.<code>.max_utilisation"),
                    " in ",
                    Code("batch.csv"),
                    ").",
                )
            ),
            governing_table(governing),
        ]
    failures = [r for r in rows if r.status == "failed"]
    if failures:
        blocks.append(
            Notes(
                tuple(f"variant {r.variant}: {r.error}" for r in failures[:10]),
                title="Failed variants (first 10)",
            )
        )
    blocks.append(TableBlock(table, max_rows=30))
    return AnalysisOutput(
        name="batch",
        title="Batch",
        summary=summary,
        tables=(table,),
        report=tuple(blocks),
        wall_time_s=report.wall_time_s,
    )


def finish(plan: BatchPlan, rows, out: Path, plots: bool, report: BatchReport) -> list[Path]:
    """Write the batch's tables, workbook, summary, report and plots from the stored rows."""
    rows = list(rows)
    source = plan.source
    loaded = source.loaded
    base = run_loaded(loaded, ["properties"])
    batch = batch_output(plan, rows, report)
    outputs = [*base.outputs]
    if plan.kind == "monte_carlo":
        mc = plan.settings
        assert isinstance(mc, MonteCarloSettings) and plan.design is not None
        start = time.perf_counter()
        stats = monte_carlo.analyse(mc, plan.design, rows, loaded, source.filename)
        mc_output = monte_carlo.monte_carlo_output(stats, plan.design, rows)
        outputs.append(replace(mc_output, wall_time_s=time.perf_counter() - start))
    outputs.append(batch)
    results = CaseResults(
        case_name=base.case_name,
        description=base.description,
        source=base.source,
        case_hash=base.case_hash,
        resolved=base.resolved,
        outputs=tuple(outputs),
        version=__version__,
        created=_dt.datetime.now(_dt.UTC).replace(microsecond=0).isoformat(),
        warnings=base.warnings,
    )
    tables = [t for o in outputs[1:] for t in o.tables]
    extra = {}
    if len(plan.variants) <= XLSX_MAX_VARIANTS or loaded.case.outputs.xlsx:
        extra["batch.xlsx"] = workbook_bytes(
            {"provenance": provenance_line(results)}, [sheet_from_table(t) for t in tables]
        )
    # the whole directory is replaced, the store (and kept variant results) carried over
    return write_results(
        results, out, plots=plots, extra=extra, keep=BATCH_KEEP, markers=BATCH_MARKERS
    )
