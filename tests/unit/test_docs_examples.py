"""The case files in docs/examples run as documented."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from riser_cli.case import load_case
from riser_cli.pipeline import run_loaded, write_results
from tests.conftest import ROOT

EXAMPLES = ROOT / "docs" / "examples"


def test_rao_example_runs_and_plots_the_raos(tmp_path):
    """docs/examples/rao-example.yaml: the RAO CSV next to it is read, no consistency warning
    (its period_range lies inside the RAO periods), and the report holds the RAO plots and the
    interpolated table at the wave heading (surge 0.62 m/m at 10 s, as in the CSV)."""
    loaded = load_case(EXAMPLES / "rao-example.yaml")
    assert not [w for w in loaded.warnings if w.code.startswith("rao-")]
    results = run_loaded(loaded)
    files = {p.name for p in write_results(results, tmp_path)}
    assert {"frequency_domain_raos.csv", "frequency_domain_rao_translations.png"} <= files
    table = pd.read_csv(tmp_path / "frequency_domain_raos.csv", comment="#")
    row = table[table["period_s"] == 10.0].iloc[0]
    assert math.isclose(row["surge_rao_m_m"], 0.62) and math.isclose(row["pitch_rao_deg_m"], 0.90)
    summary = results.output("frequency_domain").summary
    assert summary["wave_components"] == 100 and summary["linearisation_iterations"] > 0
    assert "frequency_domain_rao_translations.png" in (tmp_path / "report.md").read_text()


# a 200 s lumped-mass comparison (14 s): in the slow run; the other examples stay here
@pytest.mark.slow
def test_wave_record_example_gives_the_response_to_its_spectrum():
    """docs/examples/wave-record-example.yaml: the CSV is the JONSWAP sea of rao-example.yaml
    (Hs 4 m, Tp 10 s, 100 components over 4-25 s, seed 1) summed at the wave reference point
    (checked here against that sum, 1e-6 m: the file's 6 decimals). The lumped-mass response
    to the record, filtered into kinematics (OTC 5531 eqs 12-13), equals the response to the
    spectrum's own components after the record's leading edge: bending moments at the quarter
    and half points and the quarter point's in-line position within 0.5 % of their ranges
    over t = 60-200 s (measured 0.05 %; the record is not periodic and is tapered over its
    first 16 s, so the first tens of seconds carry the filter's edge error: 1.9 % of the range
    over 0-20 s, 0.6 % over 20-40 s, 0.2 % over 40-60 s, the ramp covering 0-30 s)."""
    import copy

    import numpy as np

    from riser_cli.case import resolve
    from riser_cli.case.yamlio import load_yaml
    from riser_cli.physics.sea_state import wave_components

    loaded = load_case(EXAMPLES / "wave-record-example.yaml")
    record = loaded.case.environment.waves
    raw, _ = load_yaml((EXAMPLES / "rao-example.yaml").read_text(), "rao-example")
    spectrum_waves = raw["environment"]["waves"]
    doc = copy.deepcopy(loaded.resolved)
    doc["environment"]["waves"] = spectrum_waves
    spectrum_case = resolve(doc).case
    comps = wave_components(spectrum_case.environment.waves, spectrum_case.environment)
    t = np.asarray(record.record_time)
    eta = (comps.amplitude * np.cos(np.outer(t, comps.omega) + comps.phase)).sum(axis=1)
    assert np.max(np.abs(np.asarray(record.record_elevation) - eta)) < 1e-6
    from_record = run_loaded(loaded).output("lumped_mass")
    settings = loaded.case.analyses.get("lumped_mass")
    from riser_cli.pipeline.run import run_analysis

    from_spectrum = run_analysis(spectrum_case, "lumped_mass", settings)
    a = from_record.tables[1]
    b = from_spectrum.tables[1]
    time = np.asarray(a.column("time_s").values)
    window = time >= 60.0
    for name in (
        "bending_moment_at_39.624m_kNm",
        "bending_moment_at_79.248m_kNm",
        "position_x_at_39.624m_m",
    ):
        x = np.asarray(a.column(name).values)[window]
        y = np.asarray(b.column(name).values)[window]
        assert np.max(np.abs(x - y)) < 5e-3 * (y.max() - y.min()), name
