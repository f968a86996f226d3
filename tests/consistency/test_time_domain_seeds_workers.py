"""Seeds of the time domain run in parallel give the same results as in turn (slow: process
pools of ``spawn``-started interpreters).

``riser run`` (the CLI, in a subprocess so that the pool's workers start from a real main
module) with ``workers: 1`` and ``workers: 2`` writes the same ``summary.json`` extremes, the
same per-station statistics (``time_domain_extremes.csv``, to the last digit written) and the
same design check; the report shows the extremes table.
"""

from __future__ import annotations

import copy
import json
import os
import subprocess
import sys

import pytest
import yaml

from tests.conftest import ROOT
from tests.unit.test_time_domain_seeds import CASE

pytestmark = pytest.mark.slow


def _run(tmp_path, workers: int) -> tuple[dict, str, str]:
    doc = copy.deepcopy(CASE)
    doc["analyses"]["time_domain"].update(seeds=4, workers=workers)
    path = tmp_path / f"case{workers}.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
    out = tmp_path / f"out{workers}"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run(
        [sys.executable, "-m", "riser_cli", "run", str(path), "--out", str(out), "--no-plots"],
        capture_output=True,
        text=True,
        env=env,
        cwd=tmp_path,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr
    summary = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    # the data lines (the header comment names the case file's hash and the time)
    lines = (out / "time_domain_extremes.csv").read_text(encoding="utf-8").splitlines()
    table = "\n".join(line for line in lines if not line.startswith("#"))
    report = (out / "report.md").read_text(encoding="utf-8")
    return summary, table, report


def test_one_and_two_workers_give_identical_extremes(tmp_path):
    one, table_one, report = _run(tmp_path, 1)
    two, table_two, _ = _run(tmp_path, 2)
    assert one["analyses"]["time_domain"]["extremes"] == two["analyses"]["time_domain"]["extremes"]
    assert table_one == table_two and table_one.count("\n") == 21  # header + 21 stations
    assert one["checks"]["api_rp_2rd"] == two["checks"]["api_rp_2rd"]
    assert one["analyses"]["time_domain"]["extremes"]["seeds"] == [5, 6, 7, 8]
    assert "Extremes of the seeds at the governing stations" in report
    assert "storm MPM" in report
