"""riser export --xlsx, outputs: {xlsx: true}, riser report (load-case comparison)."""

from __future__ import annotations

import json
import math
import zipfile

import pandas as pd
import pytest
import yaml
from openpyxl import load_workbook
from typer.testing import CliRunner

from riser_cli.cli.app import app
from tests.conftest import CASES

runner = CliRunner()
DRILLSHIP = CASES / "drillship-1500m.yaml"
MINING = CASES / "mining-riser-5000m.yaml"


@pytest.fixture(
    scope="module",
    params=[MINING, pytest.param(DRILLSHIP, marks=pytest.mark.slow)],
    ids=lambda p: p.stem,
)
def xlsx_results(request, tmp_path_factory):
    """A run with outputs: {xlsx: true} (the workbook written by the run). The mining riser
    (static, natural frequencies, frequency and time domain, API RP 2RD: 5 s) by default; the
    drill ship (every table kind, operability and fatigue too: 30 s) under ``slow``."""
    tmp = tmp_path_factory.mktemp("xlsx")
    case = yaml.safe_load(request.param.read_text())
    case["outputs"] = {"xlsx": True}
    path = tmp / request.param.name
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    result = runner.invoke(app, ["run", str(path), "--out", str(tmp / "out"), "--no-plots"])
    assert result.exit_code == 0, result.output
    return tmp / "out"


#: pandas 2's default CSV float parser may be a last bit off (round_trip parses the decimals
#: exactly; pandas 3's default is exact and deprecates the option), so the comparison stays
#: exact under both (Capytaine's hydro extra pins pandas < 3)
_EXACT_FLOATS = {"float_precision": "round_trip"} if int(pd.__version__.split(".")[0]) < 3 else {}


def _assert_workbook_matches_csvs(workbook_path, directory):
    """Every CSV is a sheet with the same header (units in it), the same values as numbers
    (read back by pandas: equal to the CSV within 0, the same 10 significant digits) and a
    frozen header row."""
    # the workbook read once by openpyxl and once by pandas (every sheet at once)
    book = load_workbook(workbook_path)
    frames = pd.read_excel(workbook_path, sheet_name=None)
    csvs = sorted(directory.glob("*.csv"))
    assert csvs
    assert book.sheetnames[0] == "summary"
    for csv_path in csvs:
        sheet = book[csv_path.stem]
        assert sheet.freeze_panes == "A2"
        expected = pd.read_csv(csv_path, comment="#", **_EXACT_FLOATS)
        header = [cell.value for cell in sheet[1]]
        assert header == list(expected.columns)
        body = list(sheet.iter_rows(min_row=2, values_only=True))
        for column_index, column in enumerate(expected.columns):
            if pd.api.types.is_numeric_dtype(expected[column]):
                cells = [row[column_index] for row in body]
                assert all(c is None or isinstance(c, float | int) for c in cells), column
        actual = frames[csv_path.stem]
        pd.testing.assert_frame_equal(actual, expected, check_dtype=False, rtol=0, atol=0)
    summary = json.loads((directory / "summary.json").read_text())
    rows = dict(book["summary"].iter_rows(min_row=2, values_only=True))
    key = "analyses.properties.top_effective_tension_kN"
    assert rows[key] == summary["analyses"]["properties"]["top_effective_tension_kN"]
    verdicts = [k for k in rows if k.startswith("checks.") and k.endswith(".pass")]
    assert verdicts
    for k in verdicts:
        code = k.split(".")[1]
        assert rows[k] == json.dumps(summary["checks"][code]["pass"]), k


def test_outputs_xlsx_writes_a_workbook_equal_to_the_csvs(xlsx_results):
    assert (xlsx_results / "results.xlsx").exists()
    summary = json.loads((xlsx_results / "summary.json").read_text())
    assert "results.xlsx" in summary["files"]
    _assert_workbook_matches_csvs(xlsx_results / "results.xlsx", xlsx_results)


# 11 s of workbook comparison: in the slow run (the run's own workbook stays in the default run)
@pytest.mark.slow
def test_export_writes_the_same_workbook_from_the_directory(xlsx_results, tmp_path):
    target = tmp_path / "export.xlsx"
    result = runner.invoke(app, ["export", str(xlsx_results), "--xlsx", str(target)])
    assert result.exit_code == 0, result.output
    # the table sheets are the same XML as the run's workbook, byte for byte (which the test
    # above compares with the CSVs); the summary sheet, sheet1, may differ: the run writes it
    # before its summary.json is final, so it is compared with summary.json here
    ours, theirs = _sheets(target), _sheets(xlsx_results / "results.xlsx")
    assert ours.keys() == theirs.keys()
    for name in ours:
        if name != "xl/worksheets/sheet1.xml":
            assert ours[name] == theirs[name], name
    book = load_workbook(target, read_only=True)
    rows = dict(book["summary"].iter_rows(min_row=2, values_only=True))
    summary = json.loads((xlsx_results / "summary.json").read_text())
    key = "analyses.properties.top_effective_tension_kN"
    assert rows[key] == summary["analyses"]["properties"]["top_effective_tension_kN"]
    assert book.sheetnames == [
        n for n in load_workbook(xlsx_results / "results.xlsx", read_only=True).sheetnames
    ]


def _sheets(path) -> dict[str, bytes]:
    """The sheet list and the worksheets of an xlsx file (a zip of XML parts)."""
    with zipfile.ZipFile(path) as z:
        names = ["xl/workbook.xml"] + [n for n in z.namelist() if n.startswith("xl/worksheets/")]
        return {n: z.read(n) for n in names}


def test_export_errors(tmp_path):
    """Not a results directory, or no --xlsx: exit 2 with a message, no traceback."""
    bad = runner.invoke(app, ["export", str(tmp_path), "--xlsx", str(tmp_path / "x.xlsx")])
    assert bad.exit_code == 2 and "summary.json" in bad.output
    missing = runner.invoke(app, ["export", str(tmp_path)])
    assert missing.exit_code == 2 and "--xlsx" in missing.output


@pytest.mark.parametrize("command", [["export"], ["report"]])
def test_help(command):
    result = runner.invoke(app, command + ["--help"])
    assert result.exit_code == 0 and "Usage" in result.stdout


def test_report_compares_load_cases(tmp_path):
    """Two load cases of the mining riser: the base case and one with 20 % more bottom mass.
    The heavier case governs the top tension (largest) and the API RP 2RD utilisation; the
    base case governs nothing of those; PASS/FAIL rows name no governing case when all pass."""
    heavy = yaml.safe_load(MINING.read_text())
    heavy["riser"]["bottom_mass"] = "24 te"  # 20 te in the base case
    heavy_path = tmp_path / "heavy.yaml"
    heavy_path.write_text(yaml.safe_dump(heavy, sort_keys=False))
    for path, name in ((MINING, "base"), (heavy_path, "heavy")):
        result = runner.invoke(app, ["run", str(path), "--out", str(tmp_path / name), "--no-plots"])
        assert result.exit_code == 0, result.output
    out = tmp_path / "cmp"
    result = runner.invoke(
        app, ["report", str(tmp_path / "base"), str(tmp_path / "heavy"), "--out", str(out)]
    )
    assert result.exit_code == 0, result.output
    table = pd.read_csv(out / "comparison.csv").set_index("quantity")
    top = table.loc["analyses.properties.top_effective_tension_kN"]
    assert top["governing_case"] == "heavy" and float(top["heavy"]) > float(top["base"])
    u = table.loc["checks.api_rp_2rd.max_utilisation"]
    assert u["governing_case"] == "heavy"
    assert math.isnan(table.loc["checks.api_rp_2rd.pass"]["governing_case"])
    minimum = table.loc["analyses.properties.min_effective_tension_kN"]
    assert minimum["rule"] == "min"
    assert float(minimum["governing_value"]) == min(float(minimum["base"]), float(minimum["heavy"]))
    text = (out / "comparison.md").read_text()
    assert "| `analyses.properties.top_effective_tension_kN` |" in text
    assert "governing case" in result.stdout


def test_fail_on_check_exit_codes(tmp_path):
    """The drill ship with a 6705 kN top tension fails the API RP 16Q minimum top tension
    (T_min = 6701 kN from its data > 6600 kN at the tension ring): --fail-on-check exits 1
    after writing the results, plain run exits 0; the mining riser passes API RP 2RD (0.81,
    governed by the dynamic envelope (frequency or time domain: the waves add a few MPa to
    the 404 MPa of the static von Mises stress at the top) and exits 0 with the flag."""
    low = tmp_path / "drillship-low.yaml"
    low.write_text(DRILLSHIP.read_text().replace("top_tension: 7000 kN", "top_tension: 6705 kN"))
    failing = runner.invoke(
        app,
        [
            "run",
            str(low),
            "--out",
            str(tmp_path / "d"),
            "--no-plots",
            "--fail-on-check",
            "--only",
            "static",
        ],  # the minimum top tension is checked on any envelope
    )
    assert failing.exit_code == 1, failing.output
    assert "check FAIL api_rp_16q" in failing.stdout
    assert (tmp_path / "d" / "summary.json").exists()
    plain = runner.invoke(
        app, ["run", str(low), "--out", str(tmp_path / "d2"), "--no-plots", "--only", "static"]
    )
    assert plain.exit_code == 0
    passing = runner.invoke(
        app, ["run", str(MINING), "--out", str(tmp_path / "m"), "--no-plots", "--fail-on-check"]
    )
    assert passing.exit_code == 0, passing.output
    assert "check PASS api_rp_2rd" in passing.stdout
    summary = json.loads((tmp_path / "m" / "summary.json").read_text())
    entry = summary["checks"]["api_rp_2rd"]
    assert set(entry) >= {"max_utilisation", "governing_arc_length_m", "governing_analysis", "pass"}
    assert (
        entry["governing_analysis"] in ("frequency_domain", "time_domain") and entry["pass"] is True
    )
    report = (tmp_path / "m" / "report.md").read_text()
    assert "## Design checks" in report and "PASS" in report
