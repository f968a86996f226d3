"""Faults of a batch's store and cluster (issue 14, "Baselines, stores and clusters").

- A damaged ``batch.sqlite`` ends in exit 2 naming the file and ``--restart``, which then
  recovers it.
- A bad or unreachable ``--scheduler`` ends in exit 2 within seconds, with no traceback and
  nothing written.
- A dask worker lost mid-batch (a ``LocalCluster``; skipped when dask.distributed is not
  installed): its variants run again elsewhere, or, when they keep killing their workers, only
  they are recorded as failed.
"""

from __future__ import annotations

import os
import shutil
import socket
import sqlite3
import threading
from pathlib import Path

import pytest

from riser_cli.batch import RunOptions, run_batch
from riser_cli.batch.executors import run_chunk
from riser_cli.batch.store import BatchStore
from tests.reliability.helpers import invoke, leftovers, snapshot


@pytest.fixture
def stored(batch_case, tmp_path) -> Path:
    """A finished batch: its results directory."""
    out = tmp_path / "out"
    result = invoke("batch", batch_case, "--out", out, "--no-plots")
    assert result.code == 0, result.stderr
    return out


def _random_bytes(path: Path) -> None:
    path.write_bytes(os.urandom(4096))


def _header_then_garbage(path: Path) -> None:
    path.write_bytes(b"SQLite format 3\x00" + b"\xa5" * 8192)


def _truncated(path: Path) -> None:
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2 + 100])


def _other_layout(path: Path) -> None:
    path.unlink()
    with sqlite3.connect(path) as db:
        db.execute("CREATE TABLE variants (x)")


def _a_directory(path: Path) -> None:
    path.unlink()
    path.mkdir()


DAMAGE = {
    "random bytes": _random_bytes,
    "header then garbage": _header_then_garbage,
    "truncated": _truncated,
    "other layout": _other_layout,
    "a directory": _a_directory,
}


@pytest.mark.parametrize("damage", sorted(DAMAGE))
def test_damaged_store_names_the_file_and_restart(stored, batch_case, damage):
    store = stored / "batch.sqlite"
    for extra in ("batch.sqlite-wal", "batch.sqlite-shm"):
        (stored / extra).unlink(missing_ok=True)
    DAMAGE[damage](store)
    before = snapshot(stored)
    invoke("batch", batch_case, "--out", stored, "--no-plots").refused(
        str(store), "cannot be read", "--restart"
    )
    assert snapshot(stored) == before
    if store.is_dir():
        # --restart removes a store file only; a directory there is the user's to move
        invoke("batch", batch_case, "--out", stored, "--restart").refused(
            str(store), "is a directory"
        )
        assert snapshot(stored) == before
        store.rmdir()
    again = invoke("batch", batch_case, "--out", stored, "--no-plots", "--restart")
    assert again.code == 0, again.stderr
    with BatchStore(store) as fresh:
        assert [r.status for r in fresh.rows()] == ["ok", "ok", "ok"]


# --------------------------------------------------------------------------- --scheduler


class _Server:
    """A TCP server on localhost that answers like a web server, or accepts and says nothing."""

    def __init__(self, reply: bytes | None):
        self.socket = socket.socket()
        self.socket.bind(("127.0.0.1", 0))
        self.socket.listen()
        self.reply = reply
        self.open: list[socket.socket] = []
        threading.Thread(target=self._serve, daemon=True).start()

    @property
    def address(self) -> str:
        return f"tcp://127.0.0.1:{self.socket.getsockname()[1]}"

    def _serve(self) -> None:
        while True:
            try:
                conn, _ = self.socket.accept()
            except OSError:
                return
            self.open.append(conn)
            if self.reply is not None:
                conn.sendall(self.reply)

    def close(self) -> None:
        for conn in self.open:
            conn.close()
        self.socket.close()


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


@pytest.mark.parametrize(
    "address, fragment",
    [
        ("garbage://x y", "is not valid"),
        ("nohost", "is not valid"),
        ("http://host:8786", "unknown scheme 'http'"),
        ("tcp://host:99999", "port must be 1 to 65535"),
        ("tcp://host:8786; rm -rf /", "is not valid"),
        ("tcp://riser-no-such-host.invalid:8786", "is not known"),
        ("refused", "Connection refused"),
        ("web server", "does not speak the dask protocol"),
        ("silent", "no dask scheduler answered"),
    ],
)
def test_bad_scheduler_is_refused_in_seconds(batch_case, tmp_path, address, fragment):
    server = None
    if address == "refused":
        address = f"tcp://127.0.0.1:{_free_port()}"
    elif address in ("web server", "silent"):
        reply = (
            b"HTTP/1.1 200 OK\r\nContent-Length: 5\r\n\r\nhello"
            if address == "web server"
            else None
        )
        server = _Server(reply)
        address = server.address
    try:
        out = tmp_path / "out"
        invoke(
            "batch", batch_case, "--out", out, "--scheduler", address, "--scheduler-timeout", "1"
        ).refused("--scheduler", fragment)
    finally:
        if server is not None:
            server.close()
    assert not out.exists() and not leftovers(tmp_path)


# --------------------------------------------------------------------------- a lost dask worker


def kill_worker_once(context, tasks):
    """Kill the worker process running variant 1, the first time only (a marker file beside
    the case says it happened)."""
    marker = Path(context.filename).with_suffix(".killed")
    if any(t.index == 1 for t in tasks) and not marker.exists():
        marker.write_text("killed\n")
        os._exit(9)
    return run_chunk(context, tasks)


def kill_worker_always(context, tasks):
    if any(t.index == 1 for t in tasks):
        os._exit(9)
    return run_chunk(context, tasks)


@pytest.fixture
def cluster():
    distributed = pytest.importorskip("distributed", reason="dask.distributed is not installed")
    import dask

    # a task is tried on two workers before it counts as killing them (default 3)
    with dask.config.set({"distributed.scheduler.allowed-failures": 1}):
        with distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as local:
            yield local


@pytest.mark.slow
@pytest.mark.parametrize("function", [kill_worker_once, kill_worker_always])
def test_a_dask_worker_lost_mid_batch(cluster, batch_case, tmp_path, function):
    """Lost once: dask runs the chunk again on another worker and every variant is stored.
    Lost every time: that variant fails with the reason, the others are stored."""
    out = tmp_path / "out"
    report = run_batch(
        batch_case,
        RunOptions(
            out=out, plots=False, scheduler=cluster.scheduler_address, worker_function=function
        ),
    )
    assert report.executor == "dask" and report.total == 3
    with BatchStore(out / "batch.sqlite") as store:
        rows = {r.variant: r for r in store.rows()}
    assert sorted(rows) == [0, 1, 2]
    if function is kill_worker_once:
        assert (report.ok, report.failed) == (3, 0)
        assert all(r.status == "ok" for r in rows.values())
    else:
        assert (report.ok, report.failed) == (2, 1)
        assert rows[1].status == "failed" and "died" in rows[1].error
    assert (out / "summary.json").is_file() and not leftovers(tmp_path)
    shutil.rmtree(out)
