"""Waves and vessel motion in case files: RAO CSV files, inline tables, checks and warnings."""

from __future__ import annotations

import math

import numpy as np
import pytest

from riser_cli.case import CaseError, load_case, resolve
from riser_cli.model.vessel import RaoMotion

CSV = """# test RAOs: heading [deg], period [s], m/m, deg/m, deg lag
heading,period,surge_amplitude,surge_phase,heave_amplitude,heave_phase,pitch_amplitude,pitch_phase
0,5,0.05,90,0.10,0,0.20,80
0,10,0.40,95,0.60,10,0.90,85
0,20,0.90,90,1.00,0,0.30,90
180,5,0.05,-90,0.10,0,0.20,-80
180,10,0.40,-95,0.60,10,0.90,-85
180,20,0.90,-90,1.00,0,0.30,-90
"""


def _rao_case(minimal, raos, waves=None):
    minimal["environment"]["waves"] = waves or {"type": "regular", "height": 4.0, "period": 10.0}
    minimal["vessel"] = {"motion": {"type": "rao", "hang_off": [10.0, 0.0, -5.0], "raos": raos}}
    return minimal


def test_rao_file_is_read_relative_to_the_case_and_put_inline(minimal, write_case, tmp_path):
    """The CSV next to the case file is read by the loader: the model holds 2 headings x 3
    periods, rotations converted from deg/m to rad/m; the resolved case carries the data inline
    (so the case hash covers it) and names the file."""
    (tmp_path / "raos.csv").write_text(CSV)
    loaded = load_case(write_case(_rao_case(minimal, {"file": "raos.csv"})))
    motion = loaded.case.vessel.motion
    assert isinstance(motion, RaoMotion)
    assert motion.raos.periods.tolist() == [5.0, 10.0, 20.0]
    assert np.degrees(motion.raos.headings).tolist() == [0.0, 180.0]
    assert motion.raos.amplitudes[0, 1, 4] == pytest.approx(0.9 * math.pi / 180)
    assert motion.raos.phases[1, 0, 0] == pytest.approx(-math.pi / 2)
    assert motion.raos.amplitudes[0, :, 1].tolist() == [0.0, 0.0, 0.0]  # sway not given
    raos = loaded.resolved["vessel"]["motion"]["raos"]
    assert raos["from_file"] == "raos.csv" and "file" not in raos
    assert len(raos["headings"]) == 2
    before = loaded.case_hash
    (tmp_path / "raos.csv").write_text(CSV.replace("0.40,95", "0.41,95"))
    assert load_case(write_case(_rao_case(minimal, {"file": "raos.csv"}))).case_hash != before


def test_inline_rao_tables_equal_the_csv(minimal, write_case, tmp_path):
    """The same RAOs given inline build the same model."""
    (tmp_path / "raos.csv").write_text(CSV)
    from_file = load_case(write_case(_rao_case(minimal, {"file": "raos.csv"}), "a.yaml")).case
    headings = []
    for h, sign in ((0, 1), (180, -1)):
        headings.append(
            {
                "heading": h,
                "periods": [5, 10, 20],
                "surge": {
                    "amplitude": [0.05, 0.4, 0.9],
                    "phase": [sign * 90, sign * 95, sign * 90],
                },
                "heave": {"amplitude": [0.1, 0.6, 1.0], "phase": [0, 10, 0]},
                "pitch": {"amplitude": [0.2, 0.9, 0.3], "phase": [sign * 80, sign * 85, sign * 90]},
            }
        )
    inline = load_case(write_case(_rao_case(minimal, {"headings": headings}), "b.yaml")).case
    a, b = from_file.vessel.motion.raos, inline.vessel.motion.raos
    assert np.allclose(a.amplitudes, b.amplitudes) and np.allclose(a.phases, b.phases)


@pytest.mark.parametrize(
    "text, message",
    [
        (CSV.replace("pitch_phase", "pich_phase"), "unknown columns pich_phase"),
        (CSV.replace("180,10,0.40", "180,10,abc"), "not a number"),
        (
            CSV.replace("180,20,0.90,-90,1.00,0,0.30,-90", "180,25,0.90,-90,1.00,0,0.30,-90"),
            "other periods",
        ),
        (CSV.replace("0,10,0.40,95,0.60,10,0.90,85\n", ""), "other periods"),
    ],
)
def test_bad_rao_files_are_input_errors_with_file_and_line(
    minimal, write_case, tmp_path, text, message
):
    (tmp_path / "raos.csv").write_text(text)
    with pytest.raises(CaseError) as info:
        load_case(write_case(_rao_case(minimal, {"file": "raos.csv"})))
    assert any(message in p.message for p in info.value.problems), info.value


def test_missing_rao_file_and_both_sources(minimal, write_case):
    with pytest.raises(CaseError) as info:
        load_case(write_case(_rao_case(minimal, {"file": "nope.csv"})))
    assert "no such RAO file" in str(info.value)
    with pytest.raises(CaseError) as info:
        resolve(
            _rao_case(minimal, {"file": "x.csv", "headings": [{"heading": 0, "periods": [10]}]})
        )
    assert "not both" in str(info.value)


def test_regular_period_outside_the_rao_table_warns(minimal, write_case, tmp_path):
    (tmp_path / "raos.csv").write_text(CSV)
    case = _rao_case(
        minimal, {"file": "raos.csv"}, {"type": "regular", "height": 2.0, "period": 25.0}
    )
    codes = [w.code for w in load_case(write_case(case)).warnings]
    assert "rao-period-outside-table" in codes


def test_spectrum_energy_outside_the_rao_table_warns(minimal, write_case, tmp_path):
    """JONSWAP Tp 10 s: its short-period tail (below 5 s) lies outside the 5-20 s table."""
    (tmp_path / "raos.csv").write_text(CSV)
    case = _rao_case(
        minimal, {"file": "raos.csv"}, {"type": "jonswap", "height": 4.0, "period": 10.0}
    )
    warnings = {w.code: w for w in load_case(write_case(case)).warnings}
    assert "rao-spectrum-outside-table" in warnings
    assert "%" in warnings["rao-spectrum-outside-table"].message
    inside = _rao_case(
        minimal,
        {"file": "raos.csv"},
        {"type": "jonswap", "height": 4.0, "period": 10.0, "period_range": [5.0, 20.0]},
    )
    codes = [w.code for w in load_case(write_case(inside)).warnings]
    assert "rao-spectrum-outside-table" not in codes


def test_wave_heading_far_from_the_rao_headings_warns(minimal, write_case, tmp_path):
    (tmp_path / "raos.csv").write_text(CSV)
    case = _rao_case(
        minimal,
        {"file": "raos.csv"},
        {"type": "regular", "height": 2.0, "period": 10.0, "heading": 90},
    )
    assert "rao-heading-coverage" in [w.code for w in load_case(write_case(case)).warnings]


def test_regular_wave_needs_height_and_period(minimal):
    """The contract keys stay required for the parametric waves (spectrum tables need none)."""
    minimal["environment"]["waves"] = {"type": "regular", "period": 9.0}
    with pytest.raises(CaseError) as info:
        resolve(minimal)
    assert any(
        p.path == ("environment", "waves") and "missing required key 'height'" in p.message
        for p in info.value.problems
    )
    minimal["environment"]["waves"] = {"type": "spectrum_table"}
    with pytest.raises(CaseError) as info:
        resolve(minimal)
    assert "missing required key 'spectrum'" in str(info.value)


def test_spectrum_table_case(minimal):
    """A table in Hz loads; its Hs is 4 sqrt(m0) of the table (trapezoid, by hand: a triangle
    from 0.05 to 0.15 Hz peaking at 10 m^2/Hz has m0 = 0.5 m^2, Hs = 2.828 m)."""
    minimal["environment"]["waves"] = {
        "type": "spectrum_table",
        "spectrum": {"frequency_unit": "Hz", "points": [[0.05, 0.0], [0.1, 10.0], [0.15, 0.0]]},
    }
    waves = resolve(minimal).case.environment.waves
    assert waves.height == pytest.approx(4 * math.sqrt(0.5), rel=1e-12)
    assert waves.period == pytest.approx(10.0)


def test_a_spread_sea_warns_for_directions_outside_the_rao_headings(minimal, write_case, tmp_path):
    """A table of headings 0, 45, 90, 135, 180 deg (a WAMIT run over half the circle): a
    long-crested head sea at 180 deg is covered, but spread by cos-2s (s = 4, 9 directions)
    half its directions lie beyond 180 deg, in the 180 deg gap back to 0 deg: warned, with the
    number of such directions; a spread sea at 90 deg (directions 90 +/- 70 deg) is covered."""
    rows = ["heading,period,surge_amplitude,surge_phase"]
    for h in (0, 45, 90, 135, 180):
        rows += [f"{h},{t},0.5,0" for t in (5, 10, 20)]
    (tmp_path / "half.csv").write_text("\n".join(rows) + "\n")
    sea = {"type": "jonswap", "height": 4.0, "period": 10.0, "period_range": [5.0, 20.0]}
    spread = {"type": "cos2s", "s": 4, "directions": 9}

    def codes(waves):
        case = _rao_case(minimal, {"file": "half.csv"}, waves)
        return {w.code: w.message for w in load_case(write_case(case)).warnings}

    assert "rao-heading-coverage" not in codes(dict(sea, heading=180))
    message = codes(dict(sea, heading=180, spreading=spread))["rao-heading-coverage"]
    assert "4 wave directions of the sea" in message and "180 deg apart" in message
    assert "rao-heading-coverage" not in codes(dict(sea, heading=90, spreading=spread))
