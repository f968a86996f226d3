"""Every bundled case produces the engineer's report with its plots (issue 7).

Each case runs once (module fixture) and is written with plots; the tests read report.md and
the files as a reviewer would: the sections of an analysis note, every linked plot present as
a PNG, every PNG linked, the case data with units, the check table with PASS/FAIL, the
envelope plots where an analysis gives a response, fatigue where the case asks for it, and the
provenance (tool version, case hash, date) equal to summary.json's.
"""

from __future__ import annotations

import json
import re

import numpy as np
import pandas as pd
import pytest
import yaml

from riser_cli.pipeline import write_results
from riser_cli.reports.plots import drawable
from tests.conftest import BUNDLED_RUNS
from tests.regression.bundled import bundled_run
from tests.unit.test_report_plots import assert_on_canvas

PNG = b"\x89PNG\r\n\x1a\n"


#: Shares the bundled runs with the other regression module on one worker.
pytestmark = pytest.mark.xdist_group("bundled")


@pytest.fixture(scope="module", params=BUNDLED_RUNS, ids=lambda p: p.stem)
def results(request):
    return request.param, bundled_run(request.param)


@pytest.fixture(scope="module")
def written(results, tmp_path_factory):
    path, case_results = results
    out = tmp_path_factory.mktemp(path.stem)
    write_results(case_results, out, plots=True)
    raw = yaml.safe_load(path.read_text())
    return path, raw, out, (out / "report.md").read_text(encoding="utf-8")


def test_report_links_plots_that_exist(written):
    _, _, out, report = written
    links = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", report)
    assert len(links) >= 2
    for name in links:
        data = (out / name).read_bytes()
        assert data.startswith(PNG) and len(data) > 5000, name
    unlinked = {p.name for p in out.glob("*.png")} - set(links)
    assert not unlinked, f"plots not in the report: {sorted(unlinked)}"


def test_report_reads_like_an_analysis_note(written):
    path, raw, out, report = written
    summary = json.loads((out / "summary.json").read_text())
    headings = re.findall(r"^## (.+)$", report, flags=re.M)
    assert headings[:3] == ["Summary", "Warnings", "Case data"]
    assert headings[-1] == "Provenance"
    assert "Section properties and tension" in headings
    # case data with units
    for row in ("| water depth |", "| water density |", "| top connection |", "| mean offset |"):
        assert row in report, row
    assert re.search(r"\| water depth \| [\d.]+ m \|", report)
    assert "**Sections: input data**" in report and "**Sections: derived properties" in report
    assert "bending stiffness [kN·m²]" in report and "outer diameter [m]" in report
    # provenance: version, full resolved-case hash, date of the run
    assert f"riser_cli {summary['riser_cli_version']}" in report
    assert summary["case_hash"] in report
    assert summary["created"] in report
    # every analysis has its section
    titles = {"static", "natural_frequency", "frequency_domain", "lumped_mass"}
    for name in titles & set(raw["analyses"]):
        assert f"`{name}`" in report


def test_report_has_checks_envelopes_and_fatigue_where_the_case_asks(written):
    path, raw, out, report = written
    summary = json.loads((out / "summary.json").read_text())
    analyses = set(raw["analyses"])
    if raw.get("criteria"):
        assert "## Design checks" in report
        for code in raw["criteria"]:
            entry = summary["checks"][code]
            verdict = "PASS" if entry["pass"] else "**FAIL**"
            assert re.search(
                rf"\| [^|]*\| {entry['max_utilisation']:.3f} \|[^\n]*{re.escape(verdict)}", report
            )
        # the utilisation along the riser where a per-station criterion was evaluated
        # (an empty frame otherwise is not written), the single-valued criteria as bars
        table = pd.read_csv(out / "checks.csv", comment="#")
        along = bool(np.isfinite(table["utilisation"].to_numpy(float)).any())
        assert (out / "checks_utilisation.png").exists() == along
        if not along:
            assert (out / "checks_criteria_utilisation.png").exists()
    if analyses & {"static", "frequency_domain"}:
        assert "## Response envelopes and limits" in report
        for name in ("bending_stress", "von_mises", "tension"):
            assert (out / f"envelopes_{name}.png").exists()
        if raw.get("criteria"):
            text = (out / "envelopes.csv").read_text()
            assert "von_mises_stress_max_MPa" in text
    if "natural_frequency" in analyses:
        assert (out / "natural_frequency_modes.png").exists()
    if "frequency_domain" in analyses and raw["environment"].get("waves", {}).get("type") not in (
        None,
        "regular",
    ):
        assert (out / "frequency_domain_stress_spectra.png").exists()
    if raw.get("fatigue"):
        assert "## Fatigue" in report
        assert (out / "fatigue.csv").exists() and (out / "fatigue_life.png").exists()
        entry = summary["checks"]["fatigue"]
        fatigue_analyses = {"frequency_domain", "time_domain", "lumped_mass"} & set(analyses)
        # with VIV, its damage adds to the wave damage: the sum ("combined") governs
        governing = {"viv", "combined"} if "viv" in analyses else fatigue_analyses
        assert entry["governing_analysis"] in governing
        if "viv" in analyses and fatigue_analyses:
            assert entry["viv_damage_included"] is True
            assert (out / "fatigue_combined.csv").exists()
        if len(fatigue_analyses) == 2:  # each analysis's own tables, the shorter life governs
            assert (out / "fatigue_time_domain.csv").exists()
            # each analysis's headline method: the case's, or Dirlik standing for rainflow
            headline = {
                a: entry["method"] if entry["method"] in entry[a] else "dirlik"
                for a in fatigue_analyses
            }
            lives = {a: entry[a][headline[a]]["min_fatigue_life_yr"] for a in fatigue_analyses}
            assert entry["governing_analysis"] == min(lives, key=lives.get)
        assert f"{entry['min_fatigue_life_yr']:.4g} years" in report
    if raw["riser"]["top"].get("connection") == "flex_joint" and "api_rp_16q" in (
        raw.get("criteria") or {}
    ):
        # the flex-joint angles of every analysis against the API RP 16Q limits
        assert (out / "envelopes_flex_joint_angles.png").exists()
        rows = (out / "flex_joint_angles.csv").read_text().splitlines()
        assert rows[1].startswith("analysis,angle_upper_mean_deg,angle_upper_max_deg")
        assert "API RP 16Q" in report and "Flex-joint (end) angles per analysis" in report


def test_rao_cases_plot_their_raos_in_the_case_data(results, written):
    """A vessel moving by RAOs: amplitude and phase PNGs per moving DOF, linked from the case
    data (issue 18)."""
    _, case_results = results
    _, raw, out, report = written
    if (raw.get("vessel") or {}).get("motion", {}).get("type") != "rao":
        return
    figures = case_results.case_data.figures
    assert {"vessel_rao_heave_amplitude", "vessel_rao_heave_phase"} <= {f.name for f in figures}
    case_data = report.split("## Case data", 1)[1].split("\n## ", 1)[0]
    for figure in figures:
        assert (out / f"{figure.name}.png").read_bytes().startswith(PNG), figure.name
        assert f"]({figure.name}.png)" in case_data, figure.name


def test_every_written_png_has_data_and_every_figure_with_data_is_written(results, written):
    _, case_results = results
    _, _, out, _ = written
    for output in case_results.all_outputs():
        for figure in output.figures:
            assert (out / f"{figure.name}.png").exists() == (drawable(figure) is not None), (
                figure.name
            )


@pytest.mark.slow
def test_no_text_of_any_bundled_figure_leaves_the_canvas(results):
    _, case_results = results
    for output in case_results.all_outputs():
        for figure in output.figures:
            if drawable(figure) is not None:
                assert_on_canvas(figure)
