"""The batch engine gives the same results however it runs: 1, 2 or 4 worker processes, a dask
cluster, or interrupted (SIGKILL) and resumed; failed variants keep their errors; a dying worker
fails only its own variant; the store exports to CSV and xlsx without loss."""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time

import numpy as np
import pandas as pd
import pytest
import yaml

from riser_cli.batch import RunOptions, run_batch
from riser_cli.batch.executors import run_chunk
from riser_cli.batch.store import BatchStore
from riser_cli.case import CaseError
from tests.batch_cases import bottom_tension_kN, matrix_case, monte_carlo_case
from tests.conftest import ROOT

MC = dict(
    samples=48,
    seed=11,
    sampler="lhs",
    variables={
        "riser.top_tension": {"distribution": "lognormal", "mu": 13.1, "sigma": 0.1, "label": "T"},
        "riser.sections[0].mass_per_length": {
            "distribution": "triangular",
            "low": 200,
            "mode": 250,
            "high": 320,
            "label": "m1",
        },
        "riser.sections[1].mass_per_length": {
            "expression": "m1 + normal(0, 10)",
            "bounds": [150, 400],
            "label": "m2",
        },
    },
    responses=[{"key": "bottom_effective_tension_kN", "lower_limit": 300}],
)


def _write(tmp_path, case, name="case"):
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    return path


def _results(out):
    """What must not depend on how the batch ran: every row's inputs, outputs, status, error and
    seed, and the Monte Carlo statistics."""
    with BatchStore(out / "batch.sqlite") as store:
        rows = [(r.variant, r.inputs, r.outputs, r.status, r.error, r.seed) for r in store.rows()]
    summary = json.loads((out / "summary.json").read_text())
    return rows, summary["analyses"].get("monte_carlo")


def _run(path, out, **options):
    return run_batch(path, RunOptions(out=out, plots=False, **options))


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("ref")
    path = _write(tmp, monte_carlo_case(**MC))
    report = _run(path, tmp / "one", workers=1)
    assert report.executor == "in-process" and report.ok == 48
    return path, _results(tmp / "one")


@pytest.mark.parametrize("workers", [2, 4])
def test_same_results_with_2_and_4_workers(reference, tmp_path, workers):
    """Bit-identical rows and statistics: the samples and seeds are fixed in the main process,
    the workers only compute, and the statistics read the store by variant index."""
    path, expected = reference
    # oversubscribe: 4 workers even on a 2-core machine (by default they are capped)
    report = _run(path, tmp_path / "out", workers=workers, oversubscribe=True)
    assert report.executor == "process pool" and report.workers == workers
    assert _results(tmp_path / "out") == expected
    with BatchStore(tmp_path / "out" / "batch.sqlite") as store:
        pids = {r.worker for r in store.rows()}
    assert len(pids) >= 2  # the probe ran in this process, the rest in workers


def test_same_results_on_a_dask_cluster(reference, tmp_path):
    distributed = pytest.importorskip("distributed")
    path, expected = reference
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        report = _run(path, tmp_path / "out", scheduler=cluster.scheduler_address)
    assert report.executor == "dask" and report.workers == 2
    assert _results(tmp_path / "out") == expected


def test_resume_runs_only_what_is_missing(reference, tmp_path):
    path, expected = reference
    out = tmp_path / "out"
    _run(path, out, workers=1)
    again = _run(path, out, workers=2)
    assert again.ran == 0 and again.skipped == 48
    assert _results(out) == expected


def _default_sigint() -> None:
    """In the batch's child process before exec: SIGINT back to its default disposition."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _kill_when(out, rows_at_least, process, sig=signal.SIGKILL, only_main=False, timeout=60.0):
    db = out / "batch.sqlite"
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise AssertionError("the batch finished before it could be killed")
        if db.exists():
            try:
                with sqlite3.connect(db, timeout=1) as con:
                    n = con.execute("SELECT COUNT(*) FROM variants").fetchone()[0]
            except sqlite3.OperationalError:
                n = 0
            if n >= rows_at_least:
                if only_main:
                    os.kill(process.pid, sig)
                else:
                    os.killpg(process.pid, sig)
                return process.wait(timeout=30)
        time.sleep(0.01)
    raise AssertionError("no rows were committed in time")


@pytest.mark.parametrize(
    "workers, sig, kind",
    [
        # the in-process stop takes the same resume path as the pool's SIGKILL (the store's
        # committed rows): in the slow run, to keep the default run's budget
        pytest.param(1, signal.SIGKILL, "matrix", marks=pytest.mark.slow),
        (2, signal.SIGKILL, "matrix"),
        (2, signal.SIGINT, "matrix"),
        # the Monte Carlo store resumes by the same rows (12 s): in the slow run
        pytest.param(2, signal.SIGKILL, "monte_carlo", marks=pytest.mark.slow),
    ],
    ids=["in-process-SIGKILL", "pool-SIGKILL", "pool-Ctrl-C", "monte-carlo-pool-SIGKILL"],
)
def test_killed_batch_resumes_with_nothing_lost_and_nothing_repeated(tmp_path, workers, sig, kind):
    """`riser batch` is SIGKILLed (its pool workers then exit by themselves) or gets Ctrl-C
    (SIGINT to the group: exit 130) once some rows are committed; the same command then
    completes it. Rows committed before the stop are kept untouched (same session 1, start time
    and worker), every other variant runs exactly once in session 2, and the results equal an
    uninterrupted run: for a seeded Monte Carlo batch (600 LHS samples) the same samples, the
    same outputs and the same statistics."""
    if kind == "monte_carlo":
        case = monte_carlo_case(**dict(MC, samples=600))
    else:
        case = matrix_case(
            matrix={
                "riser.top_tension": [400e3 + 1e3 * i for i in range(30)],
                "riser.sections[0].mass_per_length": [200.0 + 5 * i for i in range(20)],
            }
        )
    path = _write(tmp_path, case)
    out = tmp_path / "out"
    command = [
        sys.executable,
        "-m",
        "riser_cli",
        "batch",
        str(path),
        "--out",
        str(out),
        "--workers",
        str(workers),
        "--no-plots",
    ]
    process = subprocess.Popen(
        command,
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
        # a user's Ctrl-C: a test run started in the background of a non-interactive shell
        # (`.ci/run &`) inherits SIGINT ignored, and Python then installs no handler for it
        preexec_fn=_default_sigint,
    )
    # SIGKILL of the main process alone leaves its pool workers orphaned: they must notice
    # and exit by themselves
    only_main = workers > 1 and sig == signal.SIGKILL
    code = _kill_when(out, 60 if workers == 1 else 30, process, sig, only_main)
    assert code == (130 if sig == signal.SIGINT else -signal.SIGKILL)
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:
        try:
            os.killpg(process.pid, 0)
        except ProcessLookupError:
            break
        time.sleep(0.1)
    else:
        raise AssertionError("processes of the killed batch are still running")
    with BatchStore(out / "batch.sqlite") as store:
        before = {r.variant: r for r in store.rows()}
    assert 0 < len(before) < 600
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    with BatchStore(out / "batch.sqlite") as store:
        after = {r.variant: r for r in store.rows()}
    assert sorted(after) == list(range(600))
    for index, row in before.items():
        assert after[index] == row  # untouched: not run again
    assert {r.session for i, r in after.items() if i not in before} == {2}
    assert all(r.status == "ok" and r.attempts == 1 for r in after.values())
    reference = tmp_path / "reference"
    _run(path, reference, workers=1)
    assert _results(out)[0] == _results(reference)[0]
    if kind == "monte_carlo":
        assert _results(out)[1] == _results(reference)[1]  # the statistics too
        return
    for row in after.values():
        t, m = row.inputs["riser.top_tension"], row.inputs["riser.sections[0].mass_per_length"]
        assert row.outputs["analyses.properties.bottom_effective_tension_kN"] == pytest.approx(
            bottom_tension_kN(t, m, 250.0), rel=1e-12
        )


def test_failed_variants_keep_their_error_and_do_not_stop_the_batch(tmp_path):
    """An inner diameter that passes the schema but not the case checks (ID >= OD) fails its
    variants only; their error names the variant and the key."""
    case = matrix_case(
        matrix={"riser.sections[0].inner_diameter": [0.40, 0.55], "vessel.offset": [0, 1, 2]}
    )
    report = _run(_write(tmp_path, case), tmp_path / "out", workers=1)
    assert (report.ok, report.failed) == (3, 3)
    with BatchStore(tmp_path / "out" / "batch.sqlite") as store:
        rows = list(store.rows())
    failed = [r for r in rows if r.status == "failed"]
    assert [r.variant for r in failed] == [3, 4, 5]
    for r in failed:
        assert f"variant {r.variant} (riser.sections[0].inner_diameter = 0.55" in r.error
        assert "riser.sections[0].inner_diameter" in r.error
        assert "not smaller than the outer diameter" in r.error
        assert r.outputs == {}


def crash_on_variant_3(context, tasks):
    """A worker function whose process dies on variant 3 (a segfault or an OOM kill)."""
    if any(t.index == 3 for t in tasks):
        os._exit(7)
    return run_chunk(context, tasks)


def test_dying_worker_fails_only_its_variant(tmp_path):
    case = matrix_case(matrix={"vessel.offset": [float(i) for i in range(12)]})
    report = run_batch(
        _write(tmp_path, case),
        RunOptions(
            out=tmp_path / "out", plots=False, workers=2, worker_function=crash_on_variant_3
        ),
    )
    assert (report.ok, report.failed) == (11, 1)
    with BatchStore(tmp_path / "out" / "batch.sqlite") as store:
        rows = {r.variant: r for r in store.rows()}
    assert "worker process running it died 2 times" in rows[3].error
    assert all(rows[i].status == "ok" for i in rows if i != 3)


def test_changed_definition_is_refused(tmp_path):
    path = _write(tmp_path, matrix_case(matrix={"vessel.offset": [0, 1]}))
    _run(path, tmp_path / "out", workers=1)
    _write(tmp_path, matrix_case(matrix={"vessel.offset": [0, 2]}))
    with pytest.raises(CaseError) as info:
        _run(path, tmp_path / "out", workers=1)
    text = info.value.problems[0].text()
    assert "holds the results of a different batch" in text
    assert "settings.matrix.vessel.offset: [0, 1] -> [0, 2]" in text
    assert "--restart" in text
    report = _run(path, tmp_path / "out", workers=1, restart=True)
    assert report.ran == 2 and report.session == 1


def test_export_round_trip_csv_and_xlsx(reference, tmp_path):
    """batch.csv and batch.xlsx (numbers as number cells, the same 10 significant digits as the
    CSV files, riser_cli.reports.xlsx) hold every stored row."""
    from openpyxl import load_workbook

    path, _ = reference
    out = tmp_path / "out"
    _run(path, out, workers=1)
    with BatchStore(out / "batch.sqlite") as store:
        rows = list(store.rows())
    key = "analyses.properties.bottom_effective_tension_kN"
    expected = np.array([r.outputs[key] for r in rows])
    df = pd.read_csv(out / "batch.csv", comment="#")
    assert list(df["variant"]) == list(range(48)) and (df["status"] == "ok").all()
    np.testing.assert_allclose(df[key], expected, rtol=1e-9)
    np.testing.assert_allclose(
        df["riser.top_tension"], [r.inputs["riser.top_tension"] for r in rows], rtol=1e-9
    )
    sheet = load_workbook(out / "batch.xlsx")["batch"]
    header = [c.value for c in sheet[1]]
    col = header.index(key) + 1
    cells = [sheet.cell(row=2 + i, column=col) for i in range(48)]
    assert all(c.data_type == "n" for c in cells)
    np.testing.assert_allclose([c.value for c in cells], expected, rtol=1e-9)
    assert "monte_carlo_samples" in load_workbook(out / "batch.xlsx").sheetnames


def test_large_batches_skip_the_workbook(reference, tmp_path, monkeypatch):
    """Above XLSX_MAX_VARIANTS (set to 10 here) batch.xlsx is not written unless the case asks
    for it (the CSV files are); the report says how to make one."""
    from riser_cli.batch import runner

    monkeypatch.setattr(runner, "XLSX_MAX_VARIANTS", 10)
    path, _ = reference
    out = tmp_path / "out"
    _run(path, out, workers=1)
    assert not (out / "batch.xlsx").exists() and (out / "batch.csv").exists()
    assert "riser export" in (out / "report.md").read_text()
    assert json.loads((out / "summary.json").read_text())["analyses"]["batch"]["workbook"] is None


def always_crash(context, tasks):
    """A worker function whose process always dies (workers that cannot run at all)."""
    os._exit(9)


def test_workers_that_always_die_stop_the_batch(tmp_path, monkeypatch):
    """The pool gives up after MAX_CONSECUTIVE_BREAKS breaks with nothing finished (2 here, to
    keep the test short), instead of restarting forever; the probe variant (run in this
    process) stays stored."""
    from riser_cli.batch import executors
    from riser_cli.batch.executors import WorkersKeepDying

    monkeypatch.setattr(executors, "MAX_CONSECUTIVE_BREAKS", 2)

    case = matrix_case(matrix={"vessel.offset": [float(i) for i in range(6)]})
    with pytest.raises(WorkersKeepDying, match="died 2 times in a row"):
        run_batch(
            _write(tmp_path, case),
            RunOptions(out=tmp_path / "out", plots=False, workers=2, worker_function=always_crash),
        )
    with BatchStore(tmp_path / "out" / "batch.sqlite") as store:
        assert [r.variant for r in store.rows()] == [0]
