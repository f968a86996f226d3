"""``riser run`` with the time-domain analysis: files, columns, progress, input errors."""

from __future__ import annotations

import pandas as pd
from typer.testing import CliRunner

from riser_cli.cli.app import app
from tests.conftest import MINIMAL

runner = CliRunner()


def _case(**time_domain):
    doc = {**MINIMAL, "riser": {**MINIMAL["riser"]}}
    doc["vessel"] = {
        "offset": 2.0,
        "motion": {"type": "harmonic", "period": 8.0, "surge": {"amplitude": 1.0}},
    }
    doc["environment"] = {
        "water_depth": 100.0,
        "current": {"profile": {"type": "uniform", "surface_speed": 0.5}},
    }
    doc["analyses"] = {"time_domain": {"elements": 20, "history_stations": [50.0], **time_domain}}
    return doc


def test_run_writes_the_time_domain_files(write_case, tmp_path):
    path = write_case(_case(snapshot_times=[30.0, 32.0], convergence_study=True))
    out = tmp_path / "out"
    result = runner.invoke(app, ["run", str(path), "--out", str(out)])
    assert result.exit_code == 0, result.output
    # plain progress lines when not on a terminal
    assert "time_domain: 100%" in result.stderr
    table = pd.read_csv(out / "time_domain.csv", comment="#")
    for column in (
        "bending_stress_max_MPa",
        "displacement_x_std_m",
        "von_mises_stress_max_MPa",
        "effective_tension_min_kN",
        "angle_mean_deg",
    ):
        assert column in table.columns
    assert len(table) == 21
    history = pd.read_csv(out / "time_domain_history.csv", comment="#")
    assert set(history["station"]) == {0, 10, 20}  # top, s = 50 m, bottom
    assert {"time_s", "angle_deg", "effective_tension_kN"} <= set(history.columns)
    snapshots = pd.read_csv(out / "time_domain_snapshots.csv", comment="#")
    assert sorted(set(snapshots["time_s"])) == [30.0, 32.0]
    spectra = pd.read_csv(out / "time_domain_spectra.csv", comment="#")
    assert "displacement_spectral_density_x_m2_s_rad" in spectra.columns
    convergence = pd.read_csv(out / "time_domain_convergence.csv", comment="#")
    assert list(convergence["method"]) == ["base", "time step halved", "element length halved"]
    report = (out / "report.md").read_text()
    assert "Time-domain dynamics" in report and "statistics and envelopes cover" in report


def test_rk4_with_an_unstable_step_is_an_input_error(write_case, tmp_path):
    path = write_case(_case(scheme="rk4", time_step=0.05, duration=1.0))
    out = tmp_path / "out"
    result = runner.invoke(app, ["run", str(path), "--out", str(out)])
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output
    line = next(l for l in result.stderr.splitlines() if l.startswith("error:"))
    assert str(path) in line and "analyses.time_domain.time_step" in line
    assert "above the largest stable step of the rk4 scheme" in line
    assert not out.exists()


def test_damping_ratio_needs_periods(write_case, tmp_path):
    path = write_case(_case(damping={"ratio": 0.02}))
    result = runner.invoke(app, ["validate", str(path)])
    assert result.exit_code == 2
    assert "analyses.time_domain.damping" in result.stderr
