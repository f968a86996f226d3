"""Verdicts of checks that were not evaluated: never a PASS (issue 13).

A check the run could not evaluate (fatigue without an analysis that gives stress ranges, a
stress check without a yield strength) has ``pass: null`` and ``status: "not evaluated"`` with
the reason; ``riser run`` prints NOT EVALUATED, and ``--fail-on-check`` exits 1 on it unless
the case sets ``criteria: {not_evaluated: ignore}``. A batch keeps every variant's verdicts and
names the governing variant of each code.

The property tested is logical, not numerical: a verdict must follow from something computed.
The cases are tiny (10 elements, a 1 s lumped-mass run) so that the tests stay cheap.
"""

from __future__ import annotations

import copy
import json
import re

import numpy as np
import pandas as pd
import pytest
import yaml
from typer.testing import CliRunner

from riser_cli.cli.app import app
from riser_cli.model.checks import CheckResult, CodeCheck, CriterionResult
from riser_cli.model.results import CaseResults
from tests import conftest
from tests.batch_cases import BASE, matrix_case

runner = CliRunner()

#: The 100 m chain-like line of tests/conftest.py hanging from a pinned top: lumped-mass
#: statics only (no dynamics, so no stress ranges for fatigue), 10 segments.
HANGING = {
    **copy.deepcopy(conftest.HANGING),
    "analyses": {
        "properties": {"elements": 10},
        "lumped_mass": {"segments": 10, "duration": 0.0},
    },
    "fatigue": {"sn_curve": "F1"},
}


def _write(tmp_path, case, name="case.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    return path


def _run(path, out, *flags):
    return runner.invoke(app, ["run", str(path), "--out", str(out), "--no-plots", *flags])


def test_fatigue_without_stress_ranges_is_not_evaluated_and_fails_the_check_flag(tmp_path):
    """Lumped-mass statics alone compute no stress ranges: fatigue is NOT EVALUATED (pass null, the
    reason names the analyses that would give them); --fail-on-check exits 1, and exits 0
    when the case says criteria: {not_evaluated: ignore}; without the flag the run exits 0."""
    path = _write(tmp_path, HANGING)
    result = _run(path, tmp_path / "a", "--fail-on-check")
    assert result.exit_code == 1, result.output
    assert re.search(
        r"^check NOT EVALUATED fatigue case\.yaml: .*frequency_domain", result.stdout, re.M
    )
    assert "check PASS" not in result.stdout
    entry = json.loads((tmp_path / "a" / "summary.json").read_text())["checks"]["fatigue"]
    assert entry["pass"] is None and entry["status"] == "not evaluated"
    assert "frequency_domain or time_domain" in entry["reason"]
    report = (tmp_path / "a" / "report.md").read_text()
    summary_section = report.split("## Summary", 1)[1].split("\n## ", 1)[0]
    assert "NOT EVALUATED: no analysis of this case gives stress ranges" in summary_section

    assert _run(path, tmp_path / "b").exit_code == 0

    ignoring = copy.deepcopy(HANGING)
    ignoring["criteria"] = {"not_evaluated": "ignore"}
    path = _write(tmp_path, ignoring, "ignoring.yaml")
    result = _run(path, tmp_path / "c", "--fail-on-check")
    assert result.exit_code == 0, result.output
    assert "check NOT EVALUATED fatigue ignoring.yaml" in result.stdout
    entry = json.loads((tmp_path / "c" / "summary.json").read_text())["checks"]["fatigue"]
    assert entry["pass"] is None  # ignoring changes the exit code, not the verdict


def _static_case(yield_strength=None, **criteria):
    case = copy.deepcopy(BASE)
    case["analyses"]["static"] = {"elements": 10}
    case["vessel"] = {"offset": 5.0}
    case["criteria"] = criteria
    if yield_strength is not None:
        for section in case["riser"]["sections"]:
            section["yield_strength"] = yield_strength
    return case


def test_missing_yield_strength_warns_at_the_top_and_the_stress_checks_are_not_evaluated(
    tmp_path,
):
    """API RP 2RD and DNV-ST-F201 without any yield_strength: a warning on stderr and in the
    report's Summary, both codes NOT EVALUATED with that reason, --fail-on-check exits 1. The
    same case with a yield strength is evaluated and passes (so the datum is the cause)."""
    path = _write(tmp_path, _static_case(api_rp_2rd=None, dnv_st_f201=None))
    result = _run(path, tmp_path / "a", "--fail-on-check")
    assert result.exit_code == 1, result.output
    assert re.search(
        r"^warning: case\.yaml: .*no section of the riser has a yield_strength", result.stderr, re.M
    )
    checks = json.loads((tmp_path / "a" / "summary.json").read_text())["checks"]
    for code in ("api_rp_2rd", "dnv_st_f201"):
        assert checks[code]["pass"] is None and checks[code]["status"] == "not evaluated"
        assert "yield_strength" in checks[code]["reason"]
        assert f"check NOT EVALUATED {code} case.yaml: no section has a yield_strength" in (
            result.stdout
        )
    assert set(checks["dnv_st_f201"]["not_evaluated"]) == {"combined_loading", "burst", "collapse"}
    report = (tmp_path / "a" / "report.md").read_text()
    summary_section = report.split("## Summary", 1)[1].split("\n## ", 1)[0]
    assert "**Warning:** no section of the riser has a yield_strength" in summary_section
    assert summary_section.count("NOT EVALUATED") >= 2
    checks_section = report.split("## Design checks", 1)[1].split("\n## ", 1)[0]
    assert "| von_mises | static |" in checks_section
    assert "NOT EVALUATED: no section has a yield_strength" in checks_section

    path = _write(tmp_path, _static_case(552e6, api_rp_2rd=None, dnv_st_f201=None), "steel.yaml")
    result = _run(path, tmp_path / "b", "--fail-on-check")
    assert result.exit_code == 0, result.output
    assert "yield_strength" not in result.stderr
    checks = json.loads((tmp_path / "b" / "summary.json").read_text())["checks"]
    for code in ("api_rp_2rd", "dnv_st_f201"):
        assert checks[code]["pass"] is True and checks[code]["status"] == "pass"
        assert checks[code]["max_utilisation"] < 1.0


def _criterion(name, passed, u=None, note=""):
    return CriterionResult(name, name, u, passed, note=note)


def test_a_code_partly_evaluated_passes_with_its_missing_criteria_listed():
    """A code whose evaluated criteria pass and whose other criterion no analysis evaluated:
    status pass, the missing one listed with its reason; --fail-on-check counts it unless the
    case ignores not-evaluated checks. A criterion that one analysis evaluates is not
    missing. Nothing evaluated at all: pass null."""
    arc = np.array([0.0, 1.0])
    a = CheckResult(
        "c",
        "C",
        "properties",
        arc,
        (_criterion("stress", True, 0.5), _criterion("angle", None, note="no angle")),
    )
    b = CheckResult(
        "c",
        "C",
        "static",
        arc,
        (_criterion("stress", True, 0.6), _criterion("angle", None, note="no angle")),
    )
    entry = CodeCheck("c", "C", (a, b)).summary()
    assert (entry["pass"], entry["status"], entry["max_utilisation"]) == (True, "pass", 0.6)
    assert entry["not_evaluated"] == ["angle"]
    assert entry["not_evaluated_reasons"] == {"angle": "no angle"}
    results = CaseResults("n", "s", "h", {}, (), "v", "t", checks={"c": entry})
    assert results.failed_checks("fail") == ["c"] and results.failed_checks("ignore") == []

    c = CheckResult(
        "c", "C", "dynamic", arc, (_criterion("stress", True, 0.4), _criterion("angle", True, 0.2))
    )
    entry = CodeCheck("c", "C", (a, c)).summary()
    assert entry["status"] == "pass" and "not_evaluated" not in entry

    none = CheckResult("c", "C", "properties", arc, (_criterion("stress", None, note="no yield"),))
    entry = CodeCheck("c", "C", (none,)).summary()
    assert entry["pass"] is None and entry["status"] == "not evaluated"
    assert entry["reason"] == "no yield"
    failing = CheckResult("c", "C", "static", arc, (_criterion("stress", False, 1.2),))
    assert CodeCheck("c", "C", (none, failing)).summary()["status"] == "fail"
    # an entry without "pass" (older or foreign summaries) is not a pass either
    assert CaseResults("n", "s", "h", {}, (), "v", "t", checks={"x": {}}).failed_checks() == ["x"]


@pytest.mark.parametrize("only", ["monte_carlo", "static,monte_carlo"])
def test_only_a_batch_analysis_points_to_riser_batch(tmp_path, only):
    path = _write(tmp_path, BASE)
    result = _run(path, tmp_path / "o", "--only", only)
    assert result.exit_code == 2, result.output
    assert "monte_carlo is a batch analysis: run it with `riser batch" in result.output
    assert "unknown analysis" not in result.output
    assert "Traceback" not in result.output


def test_batch_keeps_the_check_verdicts_and_names_the_governing_variant(tmp_path):
    """Near / far offsets of a static API RP 2RD case: batch.csv has every variant's
    checks.api_rp_2rd.max_utilisation, pass and status, equal to those of `riser run` on the
    same variant (the full pipeline, not the batch's summary-only path); the governing variant
    is the one with the largest utilisation, the farthest offset (its static bending is the
    largest: the bending moment grows with the offset)."""
    case = matrix_case(matrix={"vessel.offset": [0, 5, 10]})
    for section in case["riser"]["sections"]:
        section["yield_strength"] = 50e6  # low, so that the bending shows in the utilisation
    case["analyses"]["static"] = {"elements": 10}
    case["criteria"] = {"api_rp_2rd": None}
    path = _write(tmp_path, case)
    out = tmp_path / "batch"
    result = runner.invoke(app, ["batch", str(path), "--out", str(out), "-j", "1", "--no-plots"])
    assert result.exit_code == 0, result.output
    table = pd.read_csv(out / "batch.csv", comment="#")
    u = table["checks.api_rp_2rd.max_utilisation"].to_numpy()
    assert list(table["checks.api_rp_2rd.status"]) == ["pass"] * 3
    assert list(table["checks.api_rp_2rd.pass"]) == [True] * 3
    assert np.all(np.diff(u) > 0.0)  # grows with the offset
    for offset, value in zip([0, 5, 10], u, strict=True):
        single = copy.deepcopy(case)
        single.pop("batch")
        single["vessel"] = {"offset": offset}
        p = _write(tmp_path, single, f"single{offset}.yaml")
        assert _run(p, tmp_path / f"s{offset}").exit_code == 0
        entry = json.loads((tmp_path / f"s{offset}" / "summary.json").read_text())["checks"]
        # CSV round trip to 10 significant digits
        assert value == pytest.approx(entry["api_rp_2rd"]["max_utilisation"], rel=1e-9)
    governing = json.loads((out / "summary.json").read_text())["analyses"]["batch"]["checks"]
    entry = governing["api_rp_2rd"]
    assert entry["governing_variant"] == 2 and entry["inputs"] == {"vessel.offset": 10}
    assert entry["max_utilisation"] == pytest.approx(u.max(), rel=1e-9)
    assert (entry["variants_passed"], entry["variants_failed"]) == (3, 0)
    report = (out / "report.md").read_text()
    assert re.search(r"\| `api_rp_2rd` \| 2 \| vessel\.offset = 10 \| " + f"{u.max():.3f}", report)


def test_load_case_comparison_shows_a_check_that_was_not_evaluated(tmp_path):
    """`riser report` of a case that passes API RP 2RD and the same case without a yield
    strength: the pass row says PASS and NOT EVALUATED (not a blank), and the case that was
    not evaluated governs the row (nothing shows that it passes)."""
    steel = _write(tmp_path, _static_case(552e6, api_rp_2rd=None), "steel.yaml")
    bare = _write(tmp_path, _static_case(api_rp_2rd=None), "bare.yaml")
    assert _run(steel, tmp_path / "steel").exit_code == 0
    assert _run(bare, tmp_path / "bare").exit_code == 0
    out = tmp_path / "cmp"
    result = runner.invoke(
        app, ["report", str(tmp_path / "steel"), str(tmp_path / "bare"), "--out", str(out)]
    )
    assert result.exit_code == 0, result.output
    text = (out / "comparison.md").read_text()
    row = next(line for line in text.splitlines() if "`checks.api_rp_2rd.pass`" in line)
    assert row.split("|")[2:5] == [" PASS ", " **NOT EVALUATED** ", " bare "]


def test_operability_leaves_out_a_criterion_with_no_value_and_says_so():
    """The API RP 16Q grid without a yield strength: von Mises has no value anywhere, so it is
    listed as not evaluated and is not part of `criteria`; the governing utilisation is that
    of the angles, by hand max(angle / limit) = max(1/2, 3/4) = 0.75 (drilling limits 2 deg
    mean, 4 deg maximum). With a yield strength, von Mises is a criterion again."""
    from riser_cli.case import resolve
    from riser_cli.checks.operability import check_grid
    from riser_cli.model.analyses import MeshSettings
    from riser_cli.physics.mesh import build_mesh
    from riser_cli.physics.properties import discretise

    for yield_strength in (None, 552e6):
        doc = _static_case(yield_strength, api_rp_16q={"tensioners": 6})
        case = resolve(doc).case
        line = discretise(case.riser, case.environment, build_mesh(case.riser, MeshSettings(10)))
        n = line.mesh.nodes.size
        shape = (1, 3)
        deg = np.pi / 180.0
        checked = check_grid(
            np.array([0.0, 1.0, 2.0]),
            np.array([0.0]),
            np.full(shape, 1.0 * deg),
            np.full(shape, 3.0 * deg),
            np.full(shape, 1.0 * deg),
            np.full(shape, 3.0 * deg),
            np.zeros((1, 3, n)),
            np.full((1, n), 4.0e5),
            np.full((1, n), 4.0e5),
            line,
            case.riser,
            case.environment,
            case.criteria.api_rp_16q,
        )
        if yield_strength is None:
            assert checked.not_evaluated == ("von_mises",)
            assert "von_mises" not in checked.criteria
            assert np.allclose(checked.governing, 0.75, rtol=1e-12)
        else:
            assert checked.not_evaluated == () and "von_mises" in checked.criteria


def test_monte_carlo_criteria_limit_without_yield_strength_is_an_input_error():
    """limit: criteria needs the allowable stress; without a yield strength there is none,
    and the message says so (instead of 'no limit is known', or samples that pass)."""
    from riser_cli.batch.limits import criteria_limit
    from riser_cli.case import CaseError, resolve

    loaded = resolve(_static_case(api_rp_2rd=None))
    with pytest.raises(CaseError, match="needs a yield_strength, and no section has one"):
        criteria_limit(loaded, "analyses.static.max_von_mises_stress_MPa")
    steel = resolve(_static_case(552e6, api_rp_2rd=None))
    # C_f C_a sigma_y = 1 x 2/3 x 552 MPa
    assert criteria_limit(steel, "analyses.static.max_von_mises_stress_MPa") == pytest.approx(368.0)


def test_frequency_domain_batch_variants_are_checked_like_a_full_run(tmp_path):
    """The frequency domain runs summary-only in a batch; its variants still get the design
    check, equal to that of the full pipeline (`run_loaded`) on the same variant: the
    summary-only path gives the same envelope, so the verdict does not depend on the path."""
    from riser_cli.case import resolve
    from riser_cli.pipeline import run_loaded

    case = matrix_case(matrix={"environment.waves.height": [4.0]})
    case["environment"]["waves"] = {"type": "regular", "height": 1.0, "period": 8.0}
    for section in case["riser"]["sections"]:
        section["yield_strength"] = 50e6
    case["analyses"]["frequency_domain"] = {"elements": 10}
    case["criteria"] = {"api_rp_2rd": None}
    path = _write(tmp_path, case)
    result = runner.invoke(
        app, ["batch", str(path), "--out", str(tmp_path / "b"), "-j", "1", "--no-plots"]
    )
    assert result.exit_code == 0, result.output
    table = pd.read_csv(tmp_path / "b" / "batch.csv", comment="#")
    assert list(table["checks.api_rp_2rd.governing_analysis"]) == ["frequency_domain"]
    for height, value in zip([4.0], table["checks.api_rp_2rd.max_utilisation"], strict=True):
        single = copy.deepcopy(case)
        single.pop("batch")
        single["environment"]["waves"]["height"] = height
        full = run_loaded(resolve(single)).checks["api_rp_2rd"]
        assert value == pytest.approx(full["max_utilisation"], rel=1e-9)  # CSV: 10 digits
