"""``riser batch``: exit codes, plain progress lines, messages, files."""

from __future__ import annotations

import csv
import json
import re

import pytest
import yaml
from typer.testing import CliRunner

from riser_cli.cli.app import app
from tests.batch_cases import BASE, matrix_case, monte_carlo_case

runner = CliRunner()
PROGRESS = re.compile(
    r"^progress done=(\d+) total=(\d+) failed=(\d+) ran=(\d+) rate=([\d.]+)/s "
    r"elapsed_s=([\d.]+) eta_s=(\d+|\?) executor=(\S+) workers=(\d+)$"
)


def _write(tmp_path, case, name="case.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    return path


def test_batch_help():
    result = runner.invoke(app, ["batch", "--help"])
    assert result.exit_code == 0
    for option in ("--workers", "--scheduler", "--out", "--restart", "--retry-failed"):
        assert option in result.stdout


def test_matrix_batch_writes_store_tables_and_parseable_progress(tmp_path):
    path = _write(
        tmp_path,
        matrix_case(matrix={"vessel.offset": [0, 5, "10 ft"], "riser.top_tension": [4e5, 6e5]}),
    )
    out = tmp_path / "out"
    result = runner.invoke(app, ["batch", str(path), "--out", str(out), "-j", "1"])
    assert result.exit_code == 0, result.output
    assert "batch: 6 variants, 6 ok, 0 failed (6 run now; in-process x1" in result.stdout
    lines = [line for line in result.stderr.splitlines() if line.startswith("progress")]
    assert lines and all(PROGRESS.match(line) for line in lines)
    last = PROGRESS.match(lines[-1]).groups()
    assert last[:3] == ("6", "6", "0")
    for name in ("batch.sqlite", "batch.csv", "batch.xlsx", "summary.json", "report.md"):
        assert (out / name).exists(), name
    summary = json.loads((out / "summary.json").read_text())
    assert summary["analyses"]["batch"]["completed"] == 6
    # rerun: resumes with nothing left to do
    again = runner.invoke(app, ["batch", str(path), "--out", str(out)])
    assert again.exit_code == 0
    assert "0 run now, 6 already stored" in again.stdout


def test_failed_variants_exit_1_with_their_errors(tmp_path):
    path = _write(tmp_path, matrix_case(matrix={"riser.sections[0].inner_diameter": [0.4, 0.6]}))
    result = runner.invoke(app, ["batch", str(path), "--out", str(tmp_path / "o"), "-j", "1"])
    assert result.exit_code == 1
    assert "1 ok, 1 failed" in result.stdout
    assert "failed: variant 1: " in result.stderr
    assert "riser.sections[0].inner_diameter" in result.stderr


def test_bad_batch_value_is_an_input_error_with_its_line(tmp_path):
    text = yaml.safe_dump(matrix_case(matrix={"vessel.offset": [0, "5 kg"]}), sort_keys=False)
    path = tmp_path / "case.yaml"
    path.write_text(text)
    line = next(i for i, t in enumerate(text.splitlines(), 1) if "5 kg" in t)
    result = runner.invoke(app, ["batch", str(path), "--out", str(tmp_path / "o")])
    assert result.exit_code == 2
    assert (
        f"case.yaml:{line}: batch.matrix.vessel.offset[1]: value '5 kg' for vessel.offset"
        in result.stderr
    )
    assert not (tmp_path / "o").exists()


def test_case_without_batch_is_an_input_error(tmp_path):
    result = runner.invoke(app, ["batch", str(_write(tmp_path, BASE))])
    assert result.exit_code == 2
    assert "this case defines no batch" in result.stderr


def test_run_notes_the_batch_and_validate_accepts_it(tmp_path):
    case = monte_carlo_case(
        samples=8, variables={"vessel.offset": {"distribution": "uniform", "low": 0, "high": 1}}
    )
    path = _write(tmp_path, case)
    assert runner.invoke(app, ["validate", str(path)]).exit_code == 0
    result = runner.invoke(app, ["run", str(path), "--out", str(tmp_path / "r"), "--no-plots"])
    assert result.exit_code == 0, result.output
    assert "defines a batch" in result.stderr


def test_monte_carlo_batch_writes_its_outputs(tmp_path):
    case = monte_carlo_case(
        samples=16,
        variables={"riser.top_tension": {"distribution": "normal", "mean": 5e5, "std": 2e4}},
        responses=[{"key": "top_effective_tension_kN", "limit": 520}],
    )
    out = tmp_path / "o"
    result = runner.invoke(app, ["batch", str(_write(tmp_path, case)), "--out", str(out)])
    assert result.exit_code == 0, result.output
    for name in (
        "monte_carlo_samples.csv",
        "monte_carlo.csv",
        "monte_carlo_sensitivity.csv",
        "monte_carlo_hist_top_effective_tension_kn.png",
    ):
        assert (out / name).exists(), name
    mc = json.loads((out / "summary.json").read_text())["analyses"]["monte_carlo"]
    entry = mc["responses"]["top_effective_tension_kN"]
    for key in ("failure_probability", "reliability_index", "mean", "std", "spearman"):
        assert key in entry
    assert "## Monte Carlo risk analysis" in (out / "report.md").read_text()


@pytest.mark.slow
def test_batch_over_a_scatter_file_runs_one_variant_per_sea_state(tmp_path):
    """``batch.scatter_diagram: {file}``: one variant per non-empty cell, Hs and Tp set on the
    case's JONSWAP waves (the properties analysis does not depend on them, so every variant
    gives the base answer), each cell's probability (occurrences / total) a column of
    batch.csv, summing to 1."""
    (tmp_path / "scatter.csv").write_text("hs\\tp,6,8\n1,3,1\n2,,4\n")
    case = matrix_case(scatter_diagram={"file": "scatter.csv"})
    case["environment"]["waves"] = {"type": "jonswap", "height": 2.0, "period": 8.0}
    out = tmp_path / "out"
    result = runner.invoke(app, ["batch", str(_write(tmp_path, case)), "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert "batch: 3 variants, 3 ok" in result.stdout
    text = (out / "batch.csv").read_text().splitlines()
    rows = list(csv.DictReader(line for line in text if not line.startswith("#")))
    assert [float(r["scatter_diagram.probability"]) for r in rows] == [0.375, 0.125, 0.5]
    assert [float(r["environment.waves.height"]) for r in rows] == [1.0, 1.0, 2.0]
    assert rows[2]["label"] == "sea state 3: Hs 2 m, Tp 8 s"
    # a regular wave (or none) cannot take a scatter diagram's Hs and Tp
    case["environment"].pop("waves")
    bad = runner.invoke(app, ["batch", str(_write(tmp_path, case)), "--out", str(tmp_path / "o")])
    assert bad.exit_code != 0 and "jonswap or pierson_moskowitz" in bad.output
