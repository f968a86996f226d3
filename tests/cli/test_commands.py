"""The commands: --version, --help, validate, schema, run, check."""

from __future__ import annotations

import json
import shutil

import pandas as pd
import pytest
from typer.testing import CliRunner

from riser_cli import __version__
from riser_cli.cli.app import app
from tests.conftest import BUNDLED, CASES

runner = CliRunner()
API = CASES / "api2j-500-20-1.yaml"


def test_version():
    result = runner.invoke(app, ["--version"])
    assert result.exit_code == 0
    assert result.stdout.strip() == f"riser {__version__}"


@pytest.mark.parametrize("command", [[], ["run"], ["validate"], ["schema"], ["check"]])
def test_help(command):
    result = runner.invoke(app, command + ["--help"])
    assert result.exit_code == 0
    assert "Usage" in result.stdout


def test_validate_prints_ok_per_file():
    result = runner.invoke(app, ["validate", *map(str, BUNDLED)])
    assert result.exit_code == 0, result.output
    assert result.stdout.splitlines() == [f"ok {p}" for p in BUNDLED]


def test_schema_prints_json():
    result = runner.invoke(app, ["schema"])
    assert result.exit_code == 0
    schema = json.loads(result.stdout)
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"


def test_run_writes_the_full_result_set(tmp_path):
    result = runner.invoke(app, ["run", str(API), "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    names = {p.name for p in tmp_path.iterdir()}
    assert {"summary.json", "report.md", "case.resolved.yaml", "properties.csv"} <= names
    assert not [n for n in names if n.endswith(".tmp")]
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["riser_cli_version"] == __version__
    assert len(summary["case_hash"]) == 64
    assert set(summary["files"]) == names
    table = pd.read_csv(tmp_path / "properties.csv", comment="#")
    assert "effective_tension_kN" in table.columns and "arc_length_m" in table.columns
    assert table["effective_tension_kN"].iloc[0] == pytest.approx(857.17, abs=0.01)
    # every output carries the version and the case hash
    for name in ("report.md", "case.resolved.yaml", "properties.csv"):
        text = (tmp_path / name).read_text()
        assert __version__ in text and summary["case_hash"][:16] in text, name


def test_several_cases_get_their_own_directories(tmp_path, minimal, write_case):
    """Three small cases (the property is about the directories, not the physics)."""
    paths = []
    for name in ("near", "far", "transverse"):
        case = dict(minimal, name=name, analyses={"static": {}})
        paths.append(write_case(case, name=f"{name}.yaml"))
    out = tmp_path / "out"
    result = runner.invoke(app, ["run", *map(str, paths), "--out", str(out), "--no-plots"])
    assert result.exit_code == 0, result.output
    assert {p.name for p in out.iterdir()} == {"near", "far", "transverse"}
    for name in ("near", "far", "transverse"):
        assert json.loads((out / name / "summary.json").read_text())["case"] == name


@pytest.mark.slow
def test_bundled_cases_get_their_own_directories(tmp_path):
    result = runner.invoke(app, ["run", *map(str, BUNDLED), "--out", str(tmp_path), "--no-plots"])
    assert result.exit_code == 0, result.output
    assert {p.name for p in tmp_path.iterdir()} == {p.stem for p in BUNDLED}


def test_resolved_case_reruns_to_the_same_hash(tmp_path):
    runner.invoke(app, ["run", str(API), "--out", str(tmp_path / "a"), "--no-plots"])
    first = json.loads((tmp_path / "a" / "summary.json").read_text())["case_hash"]
    resolved = tmp_path / "a" / "case.resolved.yaml"
    runner.invoke(app, ["run", str(resolved), "--out", str(tmp_path / "b"), "--no-plots"])
    second = json.loads((tmp_path / "b" / "summary.json").read_text())["case_hash"]
    assert first == second


def test_check_passes_then_fails_on_a_changed_case(tmp_path):
    baseline = tmp_path / "expected"
    shutil.copytree(CASES / "expected", baseline)
    ok = runner.invoke(
        app, ["check", str(API), "--baseline", str(baseline), "--out", str(tmp_path / "r")]
    )
    assert ok.exit_code == 0, ok.output
    assert "ok " in ok.stdout
    changed = tmp_path / "api2j-500-20-1.yaml"
    changed.write_text(API.read_text().replace("1.927e5 lbf", "1.937e5 lbf"))
    bad = runner.invoke(
        app, ["check", str(changed), "--baseline", str(baseline), "--out", str(tmp_path / "r2")]
    )
    assert bad.exit_code == 1, bad.output
    assert "top_effective_tension_kN" in bad.stdout and "changed" in bad.stdout
    loose = runner.invoke(
        app,
        [
            "check",
            str(changed),
            "--baseline",
            str(baseline),
            "--rtol",
            "0.02",
            "--out",
            str(tmp_path / "r3"),
        ],
    )
    assert loose.exit_code == 0, loose.output


def test_check_update_keeps_provenance(tmp_path):
    baseline = tmp_path / "expected"
    shutil.copytree(CASES / "expected", baseline)
    changed = tmp_path / "api2j-500-20-1.yaml"
    changed.write_text(API.read_text().replace("1.927e5 lbf", "1.937e5 lbf"))
    result = runner.invoke(
        app,
        [
            "check",
            str(changed),
            "--baseline",
            str(baseline),
            "--update",
            "--out",
            str(tmp_path / "r"),
        ],
    )
    assert result.exit_code == 0, result.output
    assert "names an independent source" in result.stderr
    data = json.loads((baseline / "api2j-500-20-1" / "summary.json").read_text())
    key = "analyses.properties.top_effective_tension_kN"
    assert data["_provenance"][key].startswith("hand calculation")
    assert data["analyses"]["properties"]["top_effective_tension_kN"] == pytest.approx(
        861.6, abs=0.1
    )


def test_check_without_baseline_fails(tmp_path):
    result = runner.invoke(
        app, ["check", str(API), "--baseline", str(tmp_path), "--out", str(tmp_path / "r")]
    )
    assert result.exit_code == 1
    assert "no baseline" in result.stderr
