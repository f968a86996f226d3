"""The static analysis as users meet it: settings, schema, result files, summary layout."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from riser_cli.case import CaseError, resolve
from riser_cli.cli.app import app
from riser_cli.model.analyses import StaticSettings
from riser_cli.solvers.static import MomentAngleLaw
from tests.conftest import CASES

SPEC_COLUMNS = [
    "arc_length_m",
    "elevation_m",
    "displacement_x_m",
    "displacement_y_m",
    "angle_deg",
    "bending_moment_kNm",
    "shear_force_kN",
    "effective_tension_kN",
    "wall_tension_kN",
    "bending_stress_MPa",
    "axial_stress_MPa",
    "hoop_stress_MPa",
    "von_mises_stress_MPa",
]
SUMMARY_KEYS = {
    "max_bending_stress_MPa",
    "max_bending_stress_arc_length_m",
    "max_von_mises_stress_MPa",
    "max_displacement_m",
    "top_angle_deg",
    "bottom_angle_deg",
    "top_effective_tension_kN",
    "bottom_effective_tension_kN",
}
runner = CliRunner()


def test_builder_defaults_match_the_schema(minimal):
    """``--only static`` builds the settings from {}; the case loader from schema defaults."""
    assert StaticSettings.from_options({}) == StaticSettings()
    minimal["analyses"] = {"static": None}
    loaded = resolve(minimal)
    assert loaded.case.analyses.get("static") == StaticSettings()
    assert loaded.resolved["analyses"]["static"]["methods"] == ["fe"]


@pytest.mark.parametrize(
    "options, fragment",
    [
        ({"methods": ["fem"]}, "not allowed"),
        ({"kirk_terms": 0}, ">= 1"),
        ({"methods": []}, "items"),
    ],
)
def test_bad_static_options_are_case_errors(minimal, options, fragment):
    minimal["analyses"] = {"static": options}
    with pytest.raises(CaseError) as info:
        resolve(minimal)
    assert any(fragment in p.message for p in info.value.problems), info.value


def test_moment_angle_law():
    """Interpolation through (0, 0), last-slope extrapolation, energy = integral of m."""
    law = MomentAngleLaw.from_table([(math.radians(1.0), 100.0), (math.radians(3.0), 150.0)])
    assert law.angles[0] == 0.0 and law.moments[0] == 0.0
    r = math.radians(2.0)
    assert law.moment(r) == pytest.approx(125.0)
    assert law.moment(math.radians(5.0)) == pytest.approx(200.0)  # extrapolated
    grid = np.linspace(0.0, math.radians(4.0), 4001)  # holds the breakpoints 1 and 3 deg
    values = [law.moment(x) for x in grid]
    values = np.array(values)
    integral = float(np.sum(0.5 * (values[1:] + values[:-1]) * np.diff(grid)))
    assert law.energy(grid[-1]) == pytest.approx(integral, rel=1e-8)
    assert law.stiffness(r) == pytest.approx(25.0 / math.radians(1.0))


def test_run_writes_the_static_files(tmp_path):
    """``riser run`` on the API case: static.csv with the contract columns first, one file per
    further method, the comparison table, four plots and the summary layout of several
    methods (first method's keys at the top, every method's keys under its name)."""
    out = tmp_path / "api"
    result = runner.invoke(app, ["run", str(CASES / "api2j-500-20-1.yaml"), "--out", str(out)])
    assert result.exit_code == 0, result.output
    table = pd.read_csv(out / "static.csv", comment="#")
    assert list(table.columns[: len(SPEC_COLUMNS)]) == SPEC_COLUMNS
    assert len(table) == 201
    kirk = pd.read_csv(out / "static_kirk.csv", comment="#")
    assert list(kirk.columns) == list(table.columns)
    methods = pd.read_csv(out / "static_methods.csv", comment="#")
    assert methods["method"].str.contains("N = 4, E\\(m, n\\) omitted").any()
    for name in ("displacement", "bending_stress", "tension", "von_mises"):
        assert (out / f"static_{name}.png").stat().st_size > 1000
    summary = json.loads((out / "summary.json").read_text())["analyses"]["static"]
    assert SUMMARY_KEYS <= set(summary)
    assert SUMMARY_KEYS <= set(summary["fe"]) and SUMMARY_KEYS <= set(summary["kirk"])
    assert {k: summary[k] for k in SUMMARY_KEYS} == {k: summary["fe"][k] for k in SUMMARY_KEYS}
    assert summary["max_bending_stress_MPa"] == pytest.approx(
        table["bending_stress_MPa"].max(), rel=1e-9
    )
    report = (out / "report.md").read_text()
    assert "Kirk series against finite elements" in report
    assert "Mesh check" in report


def test_only_static_on_a_case_without_it(minimal, write_case, tmp_path):
    """``--only static`` runs the default (fe) on any case; a single method has no sub-keys."""
    out = tmp_path / "out"
    result = runner.invoke(
        app, ["run", str(write_case(minimal)), "--only", "static", "--out", str(out), "--no-plots"]
    )
    assert result.exit_code == 0, result.output
    summary = json.loads((out / "summary.json").read_text())["analyses"]["static"]
    assert set(summary) == SUMMARY_KEYS
    assert summary["max_bending_stress_MPa"] == 0.0  # still water, no offset


def test_flex_joint_table_reports_its_iterations(minimal, write_case, tmp_path):
    """With a moment_angle table the summary carries flex_joint_iterations and the report says
    how the joint converged."""
    minimal["environment"]["current"] = {"profile": {"type": "uniform", "surface_speed": 1.0}}
    minimal["riser"]["top"] = {"moment_angle": [[0, 0], [1, 2.0e5], [5, 4.0e5]]}
    minimal["analyses"] = {"static": {}}
    out = tmp_path / "out"
    result = runner.invoke(app, ["run", str(write_case(minimal)), "--out", str(out), "--no-plots"])
    assert result.exit_code == 0, result.output
    summary = json.loads((out / "summary.json").read_text())["analyses"]["static"]
    assert summary["flex_joint_iterations"] >= 1
    assert "Nonlinear flex joint (top, moment_angle table)" in (out / "report.md").read_text()


def test_end_positions_off_the_vertical_warn(minimal):
    """End positions 30 m apart horizontally over 100 m of depth (chord 17 deg off vertical):
    the static beam model warns that the line is not near-vertical."""
    from riser_cli.solvers.static import solve_static

    minimal["riser"]["top"] = {"position": [0.0, 0.0, 0.0]}
    minimal["riser"]["bottom"] = {"position": [30.0, 0.0, -100.0]}
    minimal["riser"]["sections"][0]["length"] = 110.0
    r = solve_static(resolve(minimal).case)
    assert "static-not-near-vertical" in [w.code for w in r.warnings]
    vertical = {
        **minimal,
        "riser": {**minimal["riser"], "bottom": {"position": [0.0, 0.0, -100.0]}},
    }
    vertical["riser"]["sections"] = [{**minimal["riser"]["sections"][0], "length": 100.0}]
    r = solve_static(resolve(vertical).case)
    assert "static-not-near-vertical" not in [w.code for w in r.warnings]
