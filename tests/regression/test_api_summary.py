"""``riser.run(case).summary`` is the summary.json that ``riser run`` writes, for every bundled
case: the Python API and the command line are one code path with one answer."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from riser_cli.cli.app import app
from tests.conftest import BUNDLED, SLOW_BUNDLED
from tests.regression.bundled import bundled_api_run
from tests.unit.test_python_api import assert_same_summary

pytestmark = pytest.mark.xdist_group("bundled")

#: Cases whose second (command-line) run takes more than ~10 s: in the slow run.
SLOW = {"drillship-1500m", "production-riser-1500m-viv"} | SLOW_BUNDLED


@pytest.mark.parametrize(
    "path",
    [pytest.param(p, marks=pytest.mark.slow) if p.stem in SLOW else p for p in BUNDLED],
    ids=lambda p: p.stem,
)
def test_api_summary_is_the_cli_summary_json(path, tmp_path):
    res = bundled_api_run(path)
    out = tmp_path / "out"
    result = CliRunner().invoke(app, ["run", str(path), "--out", str(out), "--no-plots"])
    assert result.exit_code == 0, result.output
    cli = json.loads((out / "summary.json").read_text())
    api = res.summary
    assert set(api) == set(cli)
    assert api["case_hash"] == cli["case_hash"]
    assert api["warnings"] == cli["warnings"]
    assert_same_summary(api, cli)
