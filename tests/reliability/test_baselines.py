"""Baselines of ``riser check`` (issue 14, "Baselines, stores and clusters").

A baseline with nothing to compare fails; a malformed one ends in exit 2 naming the file and
the line, before anything is solved; numbers no run can match (NaN, infinities, integers past
the float range) are refused; per-key and command-line tolerances apply inside lists of
mappings.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from riser_cli.pipeline.regression import compare
from tests.reliability.helpers import REPRO, invoke, leftovers

LONG = "1" + "0" * 5000


@pytest.fixture
def checked(tmp_path) -> Path:
    """The base case with a baseline written by ``riser check --update``."""
    case = tmp_path / "repro.yaml"
    case.write_text(REPRO)
    result = invoke("check", case, "--update", "--out", tmp_path / "r")
    assert result.code == 0, result.stderr
    return case


def _baseline(case: Path) -> Path:
    return case.parent / "expected" / case.stem / "summary.json"


@pytest.fixture
def no_solving(monkeypatch):
    def boom(*_args, **_kwargs):
        raise AssertionError("solved before the baseline was read")

    monkeypatch.setattr("riser_cli.cli.check.run_loaded", boom)


@pytest.mark.parametrize(
    "text, line, fragment",
    [
        ('{"version": "x"}', None, "holds no values to compare"),
        ('{"analyses": {}, "checks": {}}', None, "holds no values to compare"),
        (
            '{"analyses": {"properties": {"riser_length_m": 158.5}},\n'
            ' "_tolerances": {"analyses.*": "ignore"}}',
            None,
            "every value ignored",
        ),
        ('{\n  "analyses": {\n    "properties": {"a": 1,}\n  }\n}', 3, "not valid JSON"),
        ("", 1, "not valid JSON"),
        ("[" * 100_000, None, "not valid JSON"),
        ("[1, 2]", 1, "a baseline is a JSON object"),
        ('{\n "analyses": [1, 2]\n}', 2, "analyses: expected a mapping"),
        ('{"analyses": {"p": {"x": 1}},\n "_tolerances": []}', 2, "_tolerances: expected"),
        (
            '{"analyses": {"p": {"x": 1}},\n "_tolerances": {"analyses.p.x": {"rtol": -1}}}',
            2,
            "rtol must be a finite number >= 0",
        ),
        (
            '{"analyses": {"p": {"x": 1}},\n "_tolerances": {"analyses.p.x": {"tol": 1}}}',
            2,
            "unknown key 'tol'",
        ),
        ('{"analyses": {"p": {\n"x": NaN}}}', 2, "analyses.p.x: nan cannot be compared"),
        ('{"analyses": {"p": {\n"x": [1, Infinity]}}}', 2, "x[1]: inf cannot be compared"),
        ('{"analyses": {"p": {\n"x": 1e999}}}', 2, "inf cannot be compared"),
        ('{"analyses": {"p": {\n"x": ' + LONG + "}}}", 2, "integer of 5001 digits"),
        ('{"analyses": {"p": {\n"x": 1' + "0" * 330 + "}}}", 2, "integer of 331 digits"),
    ],
)
def test_unusable_baseline_is_refused_with_file_and_line(checked, no_solving, text, line, fragment):
    target = _baseline(checked)
    target.write_text(text)
    where = f"{target}:{line}:" if line else f"{target}:"
    invoke("check", checked, "--out", checked.parent / "r").refused(where, fragment)


def test_unreadable_baseline(checked, no_solving):
    target = _baseline(checked)
    target.write_bytes(b"\xff\xfe{")
    invoke("check", checked).refused(str(target), "not a UTF-8 text file")


def test_update_with_a_broken_baseline_says_to_delete_it(checked, no_solving):
    """--update keeps the old baseline's tolerances and sources, so it reads the old file
    too; a broken one is named, with how to get past it."""
    target = _baseline(checked)
    target.write_text("{oops")
    invoke("check", checked, "--update").refused(str(target), "delete it")
    assert target.read_text() == "{oops"


@pytest.mark.parametrize("option, value", [("--rtol", "nan"), ("--rtol", "-1"), ("--atol", "inf")])
def test_bad_command_line_tolerance(checked, no_solving, option, value):
    invoke("check", checked, option, value).refused(option, "finite number >= 0")


def test_unwritable_baseline_is_refused_before_solving(tmp_path, no_solving):
    case = tmp_path / "repro.yaml"
    case.write_text(REPRO)
    (tmp_path / "afile").write_text("x")
    invoke("check", case, "--update", "--baseline", tmp_path / "afile").refused(
        "--baseline", "is a file, not a directory"
    )
    invoke("check", case, "--update", "--baseline", "/proc/riser").refused(
        "--baseline", "cannot write in /proc"
    )
    assert not leftovers(tmp_path) and not (tmp_path / "repro").exists()


def test_a_good_baseline_passes_and_a_change_fails(checked):
    ok = invoke("check", checked, "--out", checked.parent / "r")
    assert ok.code == 0 and "9 values compared" in ok.stdout, ok.stdout + ok.stderr
    target = _baseline(checked)
    data = json.loads(target.read_text())
    data["analyses"]["properties"]["riser_length_m"] *= 1.01
    target.write_text(json.dumps(data))
    changed = invoke("check", checked, "--out", checked.parent / "r")
    assert changed.code == 1 and "riser_length_m" in changed.stdout + changed.stderr


# --------------------------------------------------------------------------- lists of mappings

CIRCLE = {
    "analyses": {
        "operability": {
            "watch_circle": [
                {"heading_deg": 0.0, "offset_m": 31.2, "ok": True},
                {"heading_deg": 90.0, "offset_m": 40.0, "ok": True},
            ]
        }
    }
}


def _run_with(offset: float) -> dict:
    run = json.loads(json.dumps(CIRCLE))
    run["analyses"]["operability"]["watch_circle"][1]["offset_m"] = offset
    return run


@pytest.mark.parametrize(
    "offset, rtol, atol, tolerances, passes",
    [
        (40.0 * (1 + 5e-7), 1e-6, 0.0, {}, True),
        (40.0 * (1 + 5e-6), 1e-6, 0.0, {}, False),
        (40.0 * (1 + 5e-6), 1e-5, 0.0, {}, True),
        (40.3, 0.0, 0.5, {}, True),
        (40.3, 0.0, 0.1, {}, False),
        (40.3, 1e-9, 0.0, {"analyses.operability.watch_circle": {"atol": 0.5}}, True),
        (40.3, 1e-9, 0.0, {"analyses.operability.*": {"rtol": 0.01}}, True),
        (41.0, 1e-9, 0.0, {"analyses.operability.*": {"rtol": 0.01}}, False),
        (41.0, 1e-9, 0.0, {"analyses.operability.watch_circle": "ignore"}, True),
    ],
)
def test_lists_of_mappings_honour_rtol_and_atol(offset, rtol, atol, tolerances, passes):
    baseline = {**CIRCLE, "_tolerances": tolerances}
    diffs = compare(baseline, _run_with(offset), rtol, atol)
    assert (not any(d.fails for d in diffs)) is passes
    if not passes:
        (bad,) = [d for d in diffs if d.fails]
        assert "watch_circle[1].offset_m" in bad.message
