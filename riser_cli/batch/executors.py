"""Where the variants run: in this process, in a pool of worker processes, or on dask.

A worker computes and returns; it never writes the store. The worker function
:func:`run_chunk` is a module-level function of plain picklable data, so it runs the same under
the ``spawn`` start method (used here on every platform), in a ``concurrent.futures`` pool and on
a ``dask.distributed`` cluster. Each executor is an iterator of :class:`Outcome` in completion
order; the runner stores them as they come.

A worker process that dies (killed, out of memory, a crash in a native library) breaks a
process pool: the variants it was running are then run again one at a time, and a variant whose
worker dies :data:`MAX_ATTEMPTS` times is recorded as failed with that reason.
"""

from __future__ import annotations

import fnmatch
import os
import re
import signal
import socket
import threading
import time
import traceback
from collections import deque
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from multiprocessing import get_context
from typing import Any, Protocol

from riser_cli._version import __version__
from riser_cli.case import CaseError
from riser_cli.case.batch import resolve_variant
from riser_cli.case.yamlio import Marks
from riser_cli.model.errors import AnalysisError
from riser_cli.model.results import CaseResults
from riser_cli.pipeline import run_loaded

#: Times a variant is started before a dying worker process marks it failed.
MAX_ATTEMPTS = 2
#: Pool breaks in a row, with no task finished in between, that stop the batch (workers that
#: cannot start at all, say).
MAX_CONSECUTIVE_BREAKS = 4


class WorkersKeepDying(RuntimeError):
    """The worker processes die before finishing anything: the batch cannot go on."""


@dataclass(frozen=True)
class WorkerContext:
    """What every worker needs, sent once per worker.

    Attributes
    ----------
    template : dict
        The base case as written, without its batch blocks.
    filename : str
        The case file (for messages).
    analyses : tuple of str
        Analyses each variant runs.
    outputs : tuple of str
        Glob patterns of the summary keys kept (empty = all).
    keep_results : bool
        Hand back the full results of each variant.
    marks : Marks or None
        Line numbers of the case file, for error messages.
    """

    template: dict
    filename: str
    analyses: tuple[str, ...]
    outputs: tuple[str, ...] = ()
    keep_results: bool = False
    marks: Marks | None = None


@dataclass(frozen=True)
class Task:
    """One variant to run: its index, the keys it sets, what the store records of it."""

    index: int
    overrides: dict
    inputs: dict
    seed: int
    label: str = ""
    attempts: int = 1


@dataclass
class Outcome:
    """A finished variant, as the store records it."""

    index: int
    status: str
    inputs: dict
    seed: int
    label: str = ""
    outputs: dict | None = None
    error: str | None = None
    started_utc: str | None = None
    wall_time_s: float | None = None
    cpu_time_s: float | None = None
    worker: str | None = None
    attempts: int = 1
    version: str = __version__
    case_hash: str | None = None
    results: CaseResults | None = field(default=None, repr=False)


#: Keys of ``checks.<code>`` every variant keeps, whatever the patterns: the design-check
#: verdict of each load case (the batch report names the governing variant per code).
CHECK_KEYS = ("max_utilisation", "pass", "status")


def flatten_summary(results: CaseResults, patterns: Sequence[str] = ()) -> dict:
    """Summary values as ``{"analyses.<analysis>.<key>": value}``; lists get ``[i]``.

    Keeps numbers, booleans, text and nulls; ``patterns`` (globs) select keys, empty = all.
    The design checks come as ``checks.<code>.<key>``: ``max_utilisation``, ``pass`` and
    ``status`` of every code (and fatigue) always, the other keys as the patterns say.
    """
    flat: dict = {}

    def walk(value, key: str) -> None:
        if isinstance(value, dict):
            for k, v in value.items():
                walk(v, f"{key}.{k}")
        elif isinstance(value, list | tuple):
            for i, v in enumerate(value):
                walk(v, f"{key}[{i}]")
        else:
            if hasattr(value, "item") and not isinstance(value, str):
                value = value.item()
            if value is None or isinstance(value, bool | int | float | str):
                flat[key] = value

    for output in results.outputs:
        walk(output.summary, f"analyses.{output.name}")
    walk(results.checks, "checks")
    if patterns:
        flat = {
            k: v
            for k, v in flat.items()
            if any(fnmatch.fnmatchcase(k, p) for p in patterns)
            or (k.startswith("checks.") and k.rsplit(".", 1)[-1] in CHECK_KEYS)
        }
    return flat


def _worker_id() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def run_variant(context: WorkerContext, task: Task) -> Outcome:
    """Validate and run one variant; never raises for a problem of the variant itself."""
    started = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
    wall0, cpu0 = time.perf_counter(), time.process_time()
    outcome = Outcome(
        index=task.index,
        status="failed",
        inputs=task.inputs,
        seed=task.seed,
        label=task.label,
        started_utc=started,
        worker=_worker_id(),
        attempts=task.attempts,
    )
    try:
        loaded = resolve_variant(
            context.template, task.overrides, task.index, context.marks, context.filename
        )
        outcome.case_hash = loaded.case_hash
        # only the summary is stored unless the full results are kept
        results = run_loaded(loaded, list(context.analyses), summary_only=not context.keep_results)
        outcome.outputs = flatten_summary(results, context.outputs)
        outcome.status = "ok"
        if context.keep_results:
            outcome.results = results
    except CaseError as exc:
        outcome.error = "\n".join(p.text() for p in exc.problems)
    except AnalysisError as exc:
        # a valid variant the solver cannot handle: what failed and what to change
        outcome.error = f"variant {task.index}: {exc}"
    except (KeyboardInterrupt, SystemExit):
        raise
    except Exception as exc:  # noqa: BLE001 - a failed variant must not stop the batch
        where = traceback.extract_tb(exc.__traceback__)[-1]
        outcome.error = (
            f"variant {task.index}: {type(exc).__name__}: {exc} "
            f"(in {os.path.basename(where.filename)}:{where.lineno} {where.name})"
        )
    outcome.wall_time_s = time.perf_counter() - wall0
    outcome.cpu_time_s = time.process_time() - cpu0
    return outcome


def run_chunk(context: WorkerContext | None, tasks: list[Task]) -> list[Outcome]:
    """Run several variants (the unit of work sent to a worker)."""
    context = context if context is not None else _CONTEXT["context"]
    return [run_variant(context, task) for task in tasks]


def died_outcome(task: Task) -> Outcome:
    """The failed outcome of a variant whose worker process kept dying."""
    return Outcome(
        index=task.index,
        status="failed",
        inputs=task.inputs,
        seed=task.seed,
        label=task.label,
        attempts=task.attempts,
        error=(
            f"variant {task.index}: the worker process running it died {task.attempts} times "
            "(killed, out of memory, or a crash in a native library)"
        ),
    )


def chunked(tasks: Sequence[Task], size: int) -> list[list[Task]]:
    """Consecutive groups of ``size`` tasks."""
    size = max(1, int(size))
    return [list(tasks[i : i + size]) for i in range(0, len(tasks), size)]


# --------------------------------------------------------------------------- executors


class Executor(Protocol):
    """What the batch runner needs of an executor (workers, if any, are read with getattr)."""

    name: str

    def run(self, tasks: Iterable[Task]) -> Iterator[list[Outcome]]: ...


class InProcess:
    """Run the variants one after the other in this process."""

    name = "in-process"
    workers = 1

    def __init__(self, context: WorkerContext):
        self.context = context

    def run(self, tasks: Iterable[Task]) -> Iterator[list[Outcome]]:
        """Outcomes, one list per variant."""
        for task in tasks:
            yield [run_variant(self.context, task)]


_CONTEXT: dict = {}


def _init_worker(context: WorkerContext, parent: int) -> None:
    """Pool worker start-up: keep the context, leave Ctrl-C to the main process, and exit when
    the main process is gone (a killed main process must not leave workers behind)."""
    _CONTEXT["context"] = context
    signal.signal(signal.SIGINT, signal.SIG_IGN)

    def watch() -> None:
        while True:
            time.sleep(0.5)
            if os.getppid() != parent:
                os._exit(1)

    threading.Thread(target=watch, daemon=True, name="riser-parent-watch").start()


class ProcessPool:
    """A ``concurrent.futures`` pool of ``spawn``-started worker processes.

    Parameters
    ----------
    context : WorkerContext
    workers : int
    chunk_size : int
        Variants per task sent to a worker.
    function : callable
        The worker function ``(context or None, tasks) -> outcomes`` (module level).
    """

    name = "process pool"

    def __init__(
        self,
        context: WorkerContext,
        workers: int,
        chunk_size: int = 1,
        function: Callable = run_chunk,
        max_attempts: int = MAX_ATTEMPTS,
    ):
        self.context = context
        self.workers = max(1, int(workers))
        self.chunk_size = max(1, int(chunk_size))
        self.function = function
        self.max_attempts = max_attempts
        self.restarts = 0

    def _pool(self) -> ProcessPoolExecutor:
        return ProcessPoolExecutor(
            max_workers=self.workers,
            mp_context=get_context("spawn"),
            initializer=_init_worker,
            initargs=(self.context, os.getpid()),
        )

    def run(self, tasks: Iterable[Task]) -> Iterator[list[Outcome]]:
        """Outcomes, one list per finished chunk, in completion order."""
        queue: deque[list[Task]] = deque(chunked(list(tasks), self.chunk_size))
        suspects: deque[Task] = deque()  # variants in flight when a worker died
        pool = self._pool()
        in_flight: dict[Future, list[Task]] = {}
        breaks = 0
        try:
            while queue or suspects or in_flight:
                # after a worker died, run the suspects one at a time to find the culprit
                while suspects and not in_flight:
                    task = suspects.popleft()
                    in_flight[pool.submit(self.function, None, [task])] = [task]
                while not suspects and queue and len(in_flight) < 2 * self.workers:
                    chunk = queue.popleft()
                    in_flight[pool.submit(self.function, None, chunk)] = chunk
                done, _ = wait(in_flight, return_when=FIRST_COMPLETED)
                broken: list[Task] = []
                for future in done:
                    chunk = in_flight.pop(future)
                    try:
                        outcomes = future.result()
                    except BrokenProcessPool:
                        broken.extend(chunk)
                    else:
                        breaks = 0
                        yield outcomes
                if broken:
                    breaks += 1
                    if breaks >= MAX_CONSECUTIVE_BREAKS:
                        raise WorkersKeepDying(
                            f"the worker processes died {breaks} times in a row without "
                            "finishing a variant; the stored results are kept (rerun with "
                            "--workers 1 to see the error in this process)"
                        )
                    # every task still in flight is lost with the pool
                    for chunk in in_flight.values():
                        broken.extend(chunk)
                    in_flight.clear()
                    _terminate(pool)
                    self.restarts += 1
                    alone = len(broken) == 1
                    failed: list[Outcome] = []
                    for task in sorted(broken, key=lambda t: t.index):
                        # only a variant that ran alone is known to have killed its worker
                        attempts = task.attempts + 1 if alone else task.attempts
                        again = Task(
                            task.index, task.overrides, task.inputs, task.seed, task.label, attempts
                        )
                        if alone and task.attempts >= self.max_attempts:
                            failed.append(died_outcome(task))
                        else:
                            suspects.append(again)
                    if failed:
                        yield failed
                    pool = self._pool()
        finally:
            for future in in_flight:
                future.cancel()
            _terminate(pool)


def _terminate(pool: ProcessPoolExecutor) -> None:
    """Stop a pool now, its running workers included."""
    processes = list(getattr(pool, "_processes", {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        if process.is_alive():
            process.terminate()
    for process in processes:
        process.join(timeout=5)


#: Seconds to wait for a dask scheduler to answer before giving up.
SCHEDULER_TIMEOUT_S = 5.0
#: Address schemes of ``dask.distributed`` communications (``inproc`` only from Python, for a
#: cluster in this process).
SCHEDULER_SCHEMES = ("tcp", "tls", "ws", "wss", "ucx", "inproc")
_ADDRESS = re.compile(
    r"^(?:(?P<scheme>[a-z]+)://)?"
    r"(?P<host>\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9](?:[A-Za-z0-9.-]*[A-Za-z0-9])?)"
    r":(?P<port>[0-9]{1,5})/?$"
)
_INPROC = re.compile(r"^inproc://[\w.:/-]+$")


class SchedulerProblem(ValueError):
    """A scheduler address that is malformed, or a scheduler that does not answer."""


def check_scheduler_address(address: str) -> str:
    """The address if it reads ``[scheme://]host:port`` with a dask scheme and a port in
    1..65535; otherwise :class:`SchedulerProblem` saying what is expected."""
    text = str(address).strip()
    if _INPROC.match(text):
        return text
    match = _ADDRESS.match(text)
    expected = "expected scheme://host:port, e.g. tcp://scheduler:8786"
    if match is None:
        raise SchedulerProblem(f"scheduler address {address!r} is not valid ({expected})")
    scheme = match["scheme"] or "tcp"
    if scheme not in SCHEDULER_SCHEMES[:-1]:
        raise SchedulerProblem(
            f"scheduler address {address!r}: unknown scheme {scheme!r} (one of "
            f"{', '.join(SCHEDULER_SCHEMES[:-1])}; {expected})"
        )
    if not 1 <= int(match["port"]) <= 65535:
        raise SchedulerProblem(f"scheduler address {address!r}: port must be 1 to 65535")
    return text


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return f"{type(exc).__name__}: {text.splitlines()[0]}" if text else type(exc).__name__


def _reach(address: str, timeout_s: float) -> None:
    """Open and close a TCP connection to a ``tcp://`` scheduler: a refused port, an unknown
    host or a silent network is found in at most ``timeout_s`` [s], with its reason."""
    match = _ADDRESS.match(address)
    if match is None or (match["scheme"] or "tcp") != "tcp":
        return
    host = match["host"].strip("[]")
    try:
        socket.create_connection((host, int(match["port"])), timeout=timeout_s).close()
    except socket.gaierror as exc:
        raise SchedulerProblem(
            f"scheduler host {host!r} is not known ({exc.strerror or exc})"
        ) from None
    except TimeoutError:
        raise SchedulerProblem(f"nothing answered at {address} within {timeout_s:g} s") from None
    except OSError as exc:
        raise SchedulerProblem(
            f"cannot connect to {address}: {exc.strerror or _first_line(exc)}"
        ) from None


def _identity(address: str, timeout_s: float) -> dict:
    """The scheduler's answer to ``identity``, asked on a fresh event loop in a thread of its
    own (the caller may be running an event loop), bounded by ``timeout_s`` [s]."""
    import asyncio

    from distributed.comm import connect

    async def ask() -> dict:
        comm = await connect(address, timeout=timeout_s)
        try:
            await comm.write({"op": "identity", "reply": True})
            return await comm.read()
        finally:
            await comm.close()

    answer: dict = {}

    def target() -> None:
        try:
            answer["reply"] = asyncio.run(asyncio.wait_for(ask(), timeout_s))
        except BaseException as exc:  # noqa: BLE001 - reported below, whatever it is
            answer["error"] = exc

    thread = threading.Thread(target=target, name="riser-scheduler-probe", daemon=True)
    thread.start()
    thread.join(timeout_s + 1.0)
    error = answer.get("error")
    if thread.is_alive() or isinstance(error, TimeoutError | asyncio.TimeoutError):
        raise SchedulerProblem(f"no dask scheduler answered at {address} within {timeout_s:g} s")
    if isinstance(error, OSError):
        raise SchedulerProblem(f"cannot connect to {address} ({_first_line(error)})")
    if error is not None:
        # e.g. a web server: its bytes read as a dask message of absurd length
        raise SchedulerProblem(
            f"what answers at {address} does not speak the dask protocol ({_first_line(error)})"
        )
    reply = answer.get("reply")
    if not isinstance(reply, dict) or reply.get("type") != "Scheduler":
        raise SchedulerProblem(f"what answers at {address} is not a dask scheduler")
    return reply


#: Exceptions of ``distributed`` that mean a chunk was lost with its workers, by class name
#: (``distributed`` is optional, so its classes cannot be imported here).
LOST_CHUNK_ERRORS = frozenset({"KilledWorker", "FutureCancelledError", "CancelledError"})


class DaskCluster:
    """Run on a ``dask.distributed`` cluster (``pip install 'riser-cli[dask]'``).

    Every worker of the cluster needs riser installed at the same version. Dask reschedules
    the tasks of a lost worker itself; a task whose workers keep dying ends as failed variants
    (``KilledWorker``).

    Parameters
    ----------
    context : WorkerContext
    address : str
        Scheduler address, ``tcp://host:8786`` (checked by :func:`check_scheduler_address`).
    chunk_size : int or None
        Variants per task; default from the number of worker threads.
    timeout_s : float
        Seconds to wait for the scheduler in :meth:`connect`.
    function : callable
        The worker function ``(context, tasks) -> outcomes`` (module level; tests pass one that
        kills its worker).
    """

    name = "dask"

    def __init__(
        self,
        context: WorkerContext,
        address: str,
        chunk_size: int | None = None,
        timeout_s: float = SCHEDULER_TIMEOUT_S,
        function: Callable = run_chunk,
    ):
        self.context = context
        self.function = function
        self.address = check_scheduler_address(address)
        self.chunk_size = chunk_size
        self.timeout_s = float(timeout_s)
        self.workers = 0
        self.client: Any = None  # a distributed.Client once connected

    def connect(self) -> None:
        """Connect to the scheduler now (before anything is stored).

        Raises
        ------
        SchedulerProblem
            dask.distributed is not installed, or the scheduler did not answer in time.
        """
        if self.client is not None:
            return
        try:
            from distributed import Client
        except ImportError:
            raise SchedulerProblem(
                "a dask scheduler needs dask.distributed: pip install 'riser-cli[dask]'"
            ) from None
        # the address answers, and as a dask scheduler: checked first, because a Client that
        # fails to connect lingers (and waits again when it is collected)
        _reach(self.address, self.timeout_s)
        _identity(self.address, self.timeout_s)
        try:
            self.client = Client(self.address, timeout=f"{self.timeout_s}s", set_as_default=False)
        except Exception as exc:  # noqa: BLE001 - whatever the connection raises
            raise SchedulerProblem(
                f"cannot connect to the dask scheduler at {self.address} ({_first_line(exc)})"
            ) from None

    def close(self) -> None:
        """Disconnect from the scheduler."""
        if self.client is not None:
            self.client.close()
            self.client = None

    def run(self, tasks: Iterable[Task]) -> Iterator[list[Outcome]]:
        """Outcomes, one list per finished chunk, in completion order."""
        self.connect()
        from distributed import as_completed

        tasks = list(tasks)
        client = self.client
        futures = []
        try:
            self.workers = max(1, sum(client.nthreads().values()))
            size = self.chunk_size or max(1, min(50, len(tasks) // (self.workers * 10) or 1))
            # the context (the case template, a few kB) travels with each task rather than
            # scattered: scattered data lives only on the workers, and a batch whose failing
            # chunk kills them all would lose it and have dask cancel every other chunk
            context = self.context
            chunks = {}
            for chunk in chunked(tasks, size):
                future = client.submit(self.function, context, chunk, pure=False)
                chunks[future.key] = chunk
                futures.append(future)
            with client.as_current():
                for future in as_completed(futures):
                    try:
                        outcomes = future.result()
                    except Exception as exc:  # noqa: BLE001 - KilledWorker and friends
                        # a chunk dask gave up on (its workers died) or cancelled (lost
                        # dependencies): its variants died and a later run retries them
                        if type(exc).__name__ not in LOST_CHUNK_ERRORS:
                            raise
                        outcomes = [
                            died_outcome(
                                Task(t.index, t.overrides, t.inputs, t.seed, t.label, MAX_ATTEMPTS)
                            )
                            for t in chunks[future.key]
                        ]
                    yield outcomes
        finally:
            for future in futures:
                if not future.done():
                    future.cancel()
            self.close()
