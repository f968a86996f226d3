"""Wave elevation records in case files (``environment.waves: {type: record, ...}``).

The loader reads the CSV relative to the case file and writes the samples inline into the
resolved case (solvers never read files, the case hash covers the record); mistakes are
CaseErrors naming the file and line or the YAML path.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from riser_cli.case import CaseError, load_case, resolve
from riser_cli.pipeline import run_case

PERIOD, AMPLITUDE, DT, SAMPLES = 8.0, 1.2, 0.5, 160  # 80 s = 10 periods


def _record_text(rows=None, header="time,elevation"):
    if rows is None:
        rows = [
            (i * DT, AMPLITUDE * math.cos(2 * math.pi * i * DT / PERIOD)) for i in range(SAMPLES)
        ]
    body = "\n".join(f"{t:.6f},{e:.9f}" for t, e in rows)
    return f"# synthetic regular wave\n{header}\n{body}\n"


def _case(minimal, waves, analyses=None):
    minimal["environment"]["waves"] = waves
    minimal["analyses"] = analyses or {"lumped_mass": {"segments": 20, "duration": 0}}
    return minimal


def test_record_file_is_read_relative_to_the_case_and_put_inline(minimal, write_case, tmp_path):
    """The model holds the samples, Hs = 4 std (a regular wave: 4 a / sqrt 2) and the mean
    period 2 pi m0 / m1 (the wave's period); the resolved case carries the record inline and
    names the file; editing the file changes the case hash."""
    (tmp_path / "sea.csv").write_text(_record_text())
    loaded = load_case(write_case(_case(minimal, {"type": "record", "file": "sea.csv"})))
    waves = loaded.case.environment.waves
    assert waves.type == "record" and len(waves.record_time) == SAMPLES
    assert waves.record_elevation[0] == pytest.approx(AMPLITUDE)
    assert waves.height == pytest.approx(4 * AMPLITUDE / math.sqrt(2), rel=1e-6)
    assert waves.period == pytest.approx(PERIOD, rel=1e-6)
    assert waves.record_source == "sea.csv"
    resolved = loaded.resolved["environment"]["waves"]
    assert resolved["from_file"] == "sea.csv" and "file" not in resolved
    assert len(resolved["record"]["time"]) == SAMPLES
    before = loaded.case_hash
    (tmp_path / "sea.csv").write_text(_record_text().replace("1.200000000", "1.300000000"))
    again = load_case(write_case(_case(minimal, {"type": "record", "file": "sea.csv"})))
    assert again.case_hash != before


def test_inline_record_equals_the_file(minimal, write_case, tmp_path):
    (tmp_path / "sea.csv").write_text(_record_text())
    from_file = load_case(write_case(_case(minimal, {"type": "record", "file": "sea.csv"})))
    t = [i * DT for i in range(SAMPLES)]
    e = [AMPLITUDE * math.cos(2 * math.pi * x / PERIOD) for x in t]
    inline = resolve(_case(minimal, {"type": "record", "record": {"time": t, "elevation": e}}))
    a, b = from_file.case.environment.waves, inline.case.environment.waves
    assert np.allclose(a.record_elevation, b.record_elevation, atol=1e-9)
    assert b.record_source == "inline"


@pytest.mark.parametrize(
    "text, message, line",
    [
        (_record_text(header="t,eta"), "wave record header", 2),
        (_record_text().replace("0.500000,", "0.5x,"), "not a number", 4),
        (_record_text().replace("0.500000,", "0.500000,1,"), "3 values", 4),
    ],
    ids=["header", "number", "columns"],
)
def test_bad_record_files_name_the_line(minimal, write_case, tmp_path, text, message, line):
    (tmp_path / "sea.csv").write_text(text)
    with pytest.raises(CaseError) as info:
        load_case(write_case(_case(minimal, {"type": "record", "file": "sea.csv"})))
    problem = info.value.problems[0]
    assert message in problem.message and problem.line == line
    assert problem.file.endswith("sea.csv")


def test_missing_file_uneven_times_and_both_sources_are_refused(minimal, write_case, tmp_path):
    with pytest.raises(CaseError, match="no such wave record file"):
        load_case(write_case(_case(minimal, {"type": "record", "file": "nope.csv"})))
    rows = [(i * DT + (0.1 if i == 7 else 0.0), 0.1 * (-1) ** i) for i in range(SAMPLES)]
    (tmp_path / "uneven.csv").write_text(_record_text(rows))
    with pytest.raises(CaseError) as info:
        load_case(write_case(_case(minimal, {"type": "record", "file": "uneven.csv"})))
    problem = info.value.problems[0]
    assert "not sampled uniformly" in problem.message and "uneven.csv" in problem.message
    assert problem.path == ("environment", "waves", "record", "time")
    both = {"type": "record", "file": "sea.csv", "record": {"time": [0, 1], "elevation": [0, 1]}}
    with pytest.raises(CaseError, match="either as a file or inline"):
        resolve(_case(minimal, both))
    with pytest.raises(CaseError, match="needs a file or an inline record"):
        resolve(_case(minimal, {"type": "record"}))
    short = {"type": "record", "record": {"time": [0, 1, 2], "elevation": [0, 1, 0]}}
    with pytest.raises(CaseError, match="at least 16"):
        resolve(_case(minimal, short))


def test_unused_spectrum_keys_warn(minimal):
    t = [i * DT for i in range(SAMPLES)]
    waves = {
        "type": "record",
        "height": 3.0,
        "gamma": 3.3,
        "record": {"time": t, "elevation": [math.sin(x) for x in t]},
    }
    loaded = resolve(_case(minimal, waves))
    unused = [w.message for w in loaded.warnings if w.code == "unused-key"]
    assert any("height" in m for m in unused) and any("gamma" in m for m in unused)
    assert len(unused) == 2  # the schema defaults of spectra (components, seed) are not the user's


def test_frequency_domain_refuses_a_record_with_harmonic_motion_and_lumped_mass_warns_when_it_repeats(
    minimal, write_case, tmp_path
):
    """The frequency domain takes a record as its spectrum estimate, an irregular sea, which a
    harmonic vessel motion cannot go with (an input problem); the lumped-mass analysis runs the
    record and warns when the simulation outlasts it (the filter's periodic extension repeats
    it)."""
    (tmp_path / "sea.csv").write_text(_record_text())
    doc = _case(
        minimal,
        {"type": "record", "file": "sea.csv"},
        {"frequency_domain": {"methods": ["fe"]}},
    )
    doc["vessel"] = {"motion": {"type": "harmonic", "period": 8.0, "surge": {"amplitude": 1.0}}}
    with pytest.raises(CaseError, match="cannot go with an irregular sea"):
        run_case(write_case(doc))
    doc["analyses"] = {"lumped_mass": {"segments": 20, "duration": 100.0, "time_step": 0.2}}
    results = run_case(write_case(doc))
    codes = [w.code for w in results.output("lumped_mass").warnings]
    assert "wave-record-repeats" in codes
