"""The public Python API (``import riser_cli as riser``): names, validation, results, files.

The API and the command line must give the same answers from the same validation: a varied
case is checked as a case file with those values would be, ``run`` writes nothing, and
``write`` writes what ``riser run`` writes (tests/regression/test_api_summary.py compares the
summaries of every bundled case).
"""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

import riser_cli as riser
from riser_cli.cli.app import app
from tests.batch_cases import matrix_case, monte_carlo_case
from tests.conftest import CASES

API2J = CASES / "api2j-500-20-1.yaml"
PUBLIC = {
    "AnalysisError",
    "CaseError",
    "LoadedCase",
    "RunResult",
    "__version__",
    "load_case",
    "numerics",
    "run",
    "run_batch",
    "vary",
}


def assert_same_summary(api: dict, cli: dict, rtol: float = 1e-9) -> None:
    """Same keys and values; numbers to ``rtol`` (an eigen-solver's start vector moves the
    last digits between two runs of one case), the run's time stamps and timings left out."""

    def same(a, b, where: str) -> None:
        if isinstance(a, dict):
            assert isinstance(b, dict) and set(a) == set(b), (where, set(a) ^ set(b))
            for key in a:
                if "wall_time" not in key and "cpu_time" not in key:
                    same(a[key], b[key], f"{where}.{key}")
        elif isinstance(a, list):
            assert isinstance(b, list) and len(a) == len(b), where
            for i, (x, y) in enumerate(zip(a, b, strict=True)):
                same(x, y, f"{where}[{i}]")
        elif isinstance(a, float) and not isinstance(b, bool):
            assert b == pytest.approx(a, rel=rtol, abs=1e-12), where
        else:
            assert a == b, where

    skip = ("created", "wall_time_s", "case_file", "files")
    same(
        {k: v for k, v in api.items() if k not in skip},
        {k: v for k, v in cli.items() if k not in skip},
        "",
    )


@pytest.fixture(scope="module")
def api2j():
    return riser.load_case(API2J)


def test_every_public_name_is_there_and_documented():
    assert set(riser.__all__) == PUBLIC
    for name in PUBLIC - {"__version__"}:
        value = getattr(riser, name)
        assert value.__doc__ and len(value.__doc__) > 40, name
    assert issubclass(riser.CaseError, Exception)
    assert issubclass(riser.AnalysisError, Exception)
    assert not issubclass(riser.CaseError, riser.AnalysisError)
    with pytest.raises(AttributeError):
        _ = riser.no_such_name  # type: ignore[attr-defined]


def test_importing_the_package_stays_light():
    """``import riser_cli`` must not pull the solvers, scipy or pandas (the CLI starts with it)."""
    code = (
        "import sys, riser_cli\n"
        "heavy = [m for m in ('scipy', 'pandas', 'matplotlib', 'riser_cli.pipeline') "
        "if m in sys.modules]\n"
        "print(','.join(heavy))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""


def test_load_case_takes_a_path_a_dict_and_yaml_text(api2j):
    text = API2J.read_text()
    from_text = riser.load_case(text)
    from_dict = riser.load_case(yaml.safe_load(text))
    # the same case whatever the source: the resolved case and its hash agree
    assert from_text.case_hash == api2j.case_hash == from_dict.case_hash
    assert from_dict.case == api2j.case
    assert from_dict.source == "<dict>" and from_text.source == "<text>"


def test_load_case_refuses_what_is_not_a_case():
    with pytest.raises(riser.CaseError, match="not int"):
        riser.load_case(3)  # type: ignore[arg-type]
    with pytest.raises(riser.CaseError, match="no such file"):
        riser.load_case("no/such/case.yaml")


def test_vary_changes_values_with_units_and_leaves_the_case_alone(api2j):
    varied = riser.vary(api2j, {"riser.top_tension": "2.1e6 N", "vessel.offset": 30.0})
    assert varied.case.riser.top_tension == pytest.approx(2.1e6)
    assert varied.resolved["vessel"]["offset"] == pytest.approx(30.0)
    assert varied.case_hash != api2j.case_hash
    # the original is not changed (a copy was varied)
    assert api2j.case.riser.top_tension == pytest.approx(1.927e5 * 4.4482216152605)
    # indices as batches write them; a unit string converts as in a case file
    thick = riser.vary(api2j, {"riser.sections[0].outer_diameter": "17 in"})
    assert thick.case.riser.sections[0].outer_diameter == pytest.approx(17 * 0.0254)


def test_vary_of_a_dict_case_equals_the_file_with_that_value(api2j):
    raw = yaml.safe_load(API2J.read_text())
    raw["vessel"]["offset"] = 12.5
    assert riser.vary(api2j, {"vessel.offset": 12.5}).case_hash == riser.load_case(raw).case_hash


@pytest.mark.parametrize(
    ("changes", "words"),
    [
        ({"riser.top_tension": "-3 N"}, ["riser.top_tension", "must be > 0"]),
        ({"riser.top_tensio": 1e6}, ["unknown key 'top_tensio'", "did you mean 'top_tension'"]),
        ({"riser.sections[7].length": 3.0}, ["riser.sections[7]", "index 7 does not exist"]),
        ({"riser..top": 1.0}, ["not a dotted case path"]),
        ({"vessel.offset": "3 kg"}, ["vessel.offset"]),
    ],
)
def test_vary_refuses_bad_values_with_the_message_the_cli_prints(api2j, changes, words, tmp_path):
    with pytest.raises(riser.CaseError) as caught:
        riser.vary(api2j, changes)
    message = str(caught.value)
    for word in words:
        assert word in message, message
    path = next(iter(changes))
    if "[" in path or ".." in path:
        return
    # the CLI, on a file with the same value, names the same path and the same reason
    raw = yaml.safe_load(API2J.read_text())
    node = raw
    *parents, last = path.split(".")
    for part in parents:
        node = node[part]
    node[last] = changes[path]
    case_file = tmp_path / "case.yaml"
    case_file.write_text(yaml.safe_dump(raw, sort_keys=False))
    result = CliRunner().invoke(app, ["validate", str(case_file)])
    assert result.exit_code == 2
    for word in words:
        assert word in result.stderr, result.stderr


def test_run_writes_nothing_and_gives_summary_results_and_checks(api2j, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    res = riser.run(riser.vary(api2j, {"vessel.offset": 30.0}), only=["static"])
    assert list(tmp_path.iterdir()) == []
    assert set(res.summary["analyses"]) == {"properties", "static"}
    assert res.summary["case_hash"] == res.case.case_hash
    static = res.summary["analyses"]["static"]
    assert static["max_bending_stress_MPa"] > 0
    assert res.checks.summary == res.summary["checks"]
    check = res.checks.code("api_rp_16q")
    governing = check.governing()
    assert governing is not None and governing.analysis == "static"
    assert np.asarray(governing.arc_length).size > 2  # utilisation per station
    assert res.passed is False  # a lower flex-joint angle fails on this case
    assert any(w.code == "no-yield-strength" for w in res.warnings)


def test_write_writes_what_the_cli_writes(api2j, tmp_path):
    res = riser.run(api2j, only=["static", "natural_frequency"])
    files = res.write(tmp_path / "api", plots=False)
    cli_out = tmp_path / "cli"
    result = CliRunner().invoke(
        app,
        ["run", str(API2J), "--only", "static,natural_frequency", "--out", str(cli_out)]
        + ["--no-plots"],
    )
    assert result.exit_code in (0, 1), result.output
    assert sorted(p.name for p in files) == sorted(p.name for p in cli_out.iterdir())
    written = json.loads((tmp_path / "api" / "summary.json").read_text())
    assert written == res.summary
    cli = json.loads((cli_out / "summary.json").read_text())
    assert_same_summary(written, cli)


def test_write_refuses_a_directory_of_other_files(api2j, tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    res = riser.run(api2j, only=["properties"])
    with pytest.raises(riser.CaseError, match="holds other files"):
        res.write(tmp_path)
    assert (tmp_path / "notes.txt").read_text() == "mine"


def test_an_unknown_analysis_is_a_case_error(api2j):
    with pytest.raises(riser.CaseError, match="unknown analysis 'statics'"):
        riser.run(api2j, only=["statics"])


def test_a_solver_failure_is_an_analysis_error(api2j, monkeypatch):
    from dataclasses import replace

    from riser_cli.pipeline import analyses

    def singular(case, settings, progress=None):
        raise np.linalg.LinAlgError("Singular matrix")

    entry = replace(analyses.ANALYSES["static"], solve=singular)
    monkeypatch.setitem(analyses.ANALYSES, "static", entry)
    with pytest.raises(riser.AnalysisError) as caught:
        riser.run(api2j, only=["static"])
    assert caught.value.analysis == "static"
    assert "singular" in str(caught.value).lower()


def test_run_batch_gives_the_batch_table(tmp_path):
    case = matrix_case(matrix={"vessel.offset": [0.0, 5.0], "riser.top_tension": [4e5, 6e5]})
    table = riser.run_batch(case, workers=1)
    assert len(table) == 4
    assert set(table["status"]) == {"ok"}
    assert {"vessel.offset", "riser.top_tension"} <= set(table.columns)
    assert table.attrs["summary"]["analyses"]["batch"]["completed"] == 4
    # the same table as `riser batch` writes to batch.csv
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    out = tmp_path / "out"
    table_file = riser.run_batch(path, workers=1, out=out)
    assert (out / "batch.csv").exists()
    numbers = [c for c in table.columns if c.startswith("analyses.")]
    assert numbers
    np.testing.assert_allclose(table[numbers].to_numpy(), table_file[numbers].to_numpy())


def test_run_batch_gives_the_monte_carlo_statistics():
    """The failure probability of the statistics is the share of the table's samples above
    the limit (the count estimate), whatever the sampling."""
    case = monte_carlo_case(
        samples=40,
        seed=7,
        variables={"riser.top_tension": {"distribution": "uniform", "low": 4e5, "high": 6e5}},
        responses=[{"key": "top_effective_tension_kN", "limit": 550.0, "name": "top"}],
    )
    table = riser.run_batch(case, workers=1)
    assert len(table) == 40 and set(table["status"]) == {"ok"}
    column = next(c for c in table.columns if c.endswith("top_effective_tension_kN"))
    share = float((table[column] > 550.0).mean())
    top = table.attrs["monte_carlo"]["responses"]["top"]
    assert top["failure_probability"] == pytest.approx(share)
    assert 0.1 < share < 0.4  # uniform on 400-600 kN: a quarter above 550 kN


def test_run_batch_of_a_case_without_batch_is_a_case_error(api2j):
    with pytest.raises(riser.CaseError):
        riser.run_batch(api2j, workers=1)


def _python_blocks(text: str) -> list[str]:
    blocks, inside, lines = [], False, []
    for line in text.splitlines():
        if line.startswith("```python"):
            inside, lines = True, []
        elif line.startswith("```") and inside:
            inside = False
            blocks.append("\n".join(lines))
        elif inside:
            lines.append(line)
    return blocks


def test_the_examples_of_the_python_api_page_run(tmp_path, monkeypatch, capsys):
    """docs/python-api.md and the README: every example on the bundled cases runs as printed
    (the batch examples name files of the reader's)."""
    from tests.conftest import ROOT

    (tmp_path / "cases").symlink_to(CASES, target_is_directory=True)
    monkeypatch.chdir(tmp_path)
    blocks = _python_blocks((ROOT / "docs" / "python-api.md").read_text())
    readme = [b for b in _python_blocks((ROOT / "README.md").read_text()) if "riser_cli" in b]
    assert readme
    # the README's example without its batch line (a file of the reader's)
    blocks += ["\n".join(line for line in readme[0].splitlines() if "run_batch" not in line)]
    runnable = [b for b in blocks if "run_batch" not in b]
    assert len(runnable) >= 4
    namespace: dict = {}  # one namespace, as a reader runs the page top to bottom
    for block in runnable:
        exec(compile(block, "docs/python-api.md", "exec"), namespace)
    assert (tmp_path / "results" / "offset-30" / "summary.json").exists()
    printed = capsys.readouterr().out.splitlines()
    assert len(printed) == 4  # the loop: one line per offset


def test_results_are_the_solvers_typed_results(api2j):
    """``results[name]`` is what the solver returns (SI arrays), and its numbers are the
    summary's in output units."""
    from riser_cli.solvers.natural_frequency import NaturalFrequencyResult
    from riser_cli.solvers.static import StaticAnalysis, StaticResult

    res = riser.run(api2j, only=["static", "natural_frequency"])
    static = res.results["static"]
    assert isinstance(static, StaticAnalysis) and isinstance(static.first, StaticResult)
    peak = float(np.max(static.first.stresses.bending))
    assert res.summary["analyses"]["static"]["max_bending_stress_MPa"] == pytest.approx(peak / 1e6)
    assert isinstance(res.results["natural_frequency"], NaturalFrequencyResult)
    assert set(res.assessments) == {"properties", "static", "natural_frequency"}
    assert res.assessments["static"].envelopes  # what the design checks consumed


@pytest.mark.parametrize(
    ("call", "words"),
    [
        (lambda c: riser.vary(c, [("vessel.offset", 1.0)]), "mapping of dotted paths"),
        (lambda c: riser.vary(API2J, {"vessel.offset": 1.0}), "takes a loaded case"),
        (lambda c: riser.vary(c, {1: 2.0}), "not a dotted case path"),
        (lambda c: riser.load_case("cases/a\0b.yaml"), "NUL"),
        (lambda c: riser.run_batch(c, workers=0), "at least 1"),
        (lambda c: riser.run_batch(c, workers="2"), "at least 1"),
    ],
)
def test_wrong_arguments_are_case_errors_not_tracebacks(api2j, call, words):
    with pytest.raises(riser.CaseError, match=words):
        call(api2j)


def test_a_varied_value_is_not_reported_at_the_line_of_the_value_it_replaced(api2j):
    """The file's line of ``vessel.offset`` holds a valid value; a bad varied value must not
    be reported as if that line were wrong."""
    with pytest.raises(riser.CaseError) as caught:
        riser.vary(api2j, {"vessel.offset": "abc"})
    (problem,) = caught.value.problems
    offset_line = api2j.marks.values[("vessel", "offset")]
    assert problem.path == ("vessel", "offset") and problem.line != offset_line
    # at most the line of the block it sits in (`vessel:`)
    assert problem.line == api2j.marks.keys[("vessel",)]


def test_only_takes_one_name_as_a_string(api2j):
    res = riser.run(api2j, only="properties")
    assert set(res.summary["analyses"]) == {"properties"}


def test_passed_follows_the_case_on_checks_not_evaluated(api2j):
    """The API 2J case has no yield strength: its von Mises check is not evaluated. With
    ``criteria: {not_evaluated: ignore}`` only real failures count (as --fail-on-check)."""
    raw = yaml.safe_load(API2J.read_text())
    generous = {
        f"{end}_{kind}_angle": "45 deg" for end in ("upper", "lower") for kind in ("mean", "max")
    }
    raw["criteria"] = {"api_rp_16q": {"mode": "drilling", **generous}, "not_evaluated": "ignore"}
    ignoring = riser.run(raw, only=["static"])
    entry = ignoring.summary["checks"]["api_rp_16q"]
    assert entry["not_evaluated"] and entry["pass"] is True
    assert ignoring.passed is True
    raw["criteria"]["not_evaluated"] = "fail"
    assert riser.run(raw, only=["static"]).passed is False


def test_the_summary_lists_the_files_once_written(api2j, tmp_path):
    res = riser.run(api2j, only=["properties"])
    assert res.summary["files"] == []
    first = res.write(tmp_path / "a", plots=False)
    assert sorted(res.summary["files"]) == sorted(p.name for p in first)
    again = res.write(tmp_path / "a", plots=False)  # a riser results directory: replaced
    assert sorted(p.name for p in again) == sorted(p.name for p in first)
