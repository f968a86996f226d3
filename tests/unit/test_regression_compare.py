"""Baseline comparison logic of ``riser check``."""

from __future__ import annotations

from riser_cli.pipeline.regression import compare, updated_baseline


def _summary(**values):
    return {"analyses": {"a": dict(values, wall_time_s=1.0)}}


def test_equal_within_tolerance():
    diffs = compare(_summary(x=1.0, y=[1.0, 2.0]), _summary(x=1.0 + 1e-9, y=[1.0, 2.0]), 1e-6, 0.0)
    assert [d.status for d in diffs] == ["ok", "ok"]


def test_changed_missing_new_and_times_ignored():
    baseline = _summary(x=1.0, gone=3.0)
    current = _summary(x=1.1, fresh=2.0)
    current["analyses"]["a"]["wall_time_s"] = 99.0
    statuses = {d.key: d.status for d in compare(baseline, current, 1e-6, 0.0)}
    assert statuses == {
        "analyses.a.x": "changed",
        "analyses.a.gone": "missing",
        "analyses.a.fresh": "new",
    }


def test_list_length_and_booleans():
    assert compare(_summary(y=[1.0]), _summary(y=[1.0, 2.0]), 1e-6, 0)[0].status == "changed"
    assert compare(_summary(p=True), _summary(p=False), 1e-6, 0)[0].status == "changed"


def test_per_key_tolerances():
    baseline = _summary(x=1.0, y=1.0)
    baseline["_tolerances"] = {"analyses.a.x": {"rtol": 0.2}, "analyses.a.y": "ignore"}
    diffs = compare(baseline, _summary(x=1.1, y=5.0), 1e-6, 0.0)
    assert [(d.key, d.status) for d in diffs] == [("analyses.a.x", "ok")]


def test_update_marks_new_values_frozen():
    old = {"_provenance": {"analyses.a.x": "hand calculation: 1"}, "analyses": {"a": {"x": 1.0}}}
    new, suspicious = updated_baseline(old, _summary(x=2.0, z=3.0), "9.9", "2026-01-01")
    assert new["_provenance"]["analyses.a.x"] == "hand calculation: 1"
    assert new["_provenance"]["analyses.a.z"].startswith("frozen regression value (riser_cli 9.9")
    assert suspicious == ["analyses.a.x"]
    assert "wall_time_s" not in new["analyses"]["a"]


# Lists (of numbers, lists or mappings) are compared element by element with the leaf's rtol
# and atol. The drill ship's analyses.operability.watch_circle is a list of mappings; compared
# as one value it failed on values 1e-12 apart (a new machine's last bits).


def _circle(offset: float) -> list[dict]:
    return [
        {"current_speed_m_s": 0.0, "offset_m": 31.28, "criterion": "lower_mean_angle"},
        {"current_speed_m_s": 0.15, "offset_m": offset, "criterion": "lower_mean_angle"},
    ]


def test_list_of_mappings_within_rtol_passes():
    """1e-12 relative (far inside rtol 1e-6) in a mapping inside a list: ok."""
    (d,) = compare(_summary(c=_circle(12.0)), _summary(c=_circle(12.0 * (1 + 1e-12))), 1e-6, 0)
    assert d.status == "ok" and not d.fails
    assert d.relative is not None and 0 < d.relative < 1e-11


def test_list_element_beyond_rtol_is_named():
    """12.000001 against 12.0 is 8.3e-8 relative: beyond rtol 1e-8, and the message names the
    element and both values and the tolerances."""
    (d,) = compare(_summary(c=_circle(12.0)), _summary(c=_circle(12.000001)), 1e-8, 1e-9)
    assert d.status == "changed"
    assert d.message == "analyses.a.c[1].offset_m: 12.000001 != 12.0 (rtol 1e-08, atol 1e-09)"
    assert abs(d.relative - 1e-6 / 12.0) < 1e-15


def test_nested_values_obey_atol():
    """Near zero rtol is no help: 0 against 5e-10 passes with atol 1e-9, 5e-9 does not."""
    base = _summary(c=[{"m": [0.0, 1.0]}])
    assert compare(base, _summary(c=[{"m": [5e-10, 1.0]}]), 1e-6, 1e-9)[0].status == "ok"
    (d,) = compare(base, _summary(c=[{"m": [5e-9, 1.0]}]), 1e-6, 1e-9)
    assert d.status == "changed" and d.detail.startswith("[0].m[0]: 5e-09 != 0.0")


def test_lists_of_lists_and_several_elements():
    """The first differing element is named, and how many more differ."""
    (d,) = compare(
        _summary(g=[[1.0, 2.0], [3.0, 4.0]]), _summary(g=[[1.0, 2.1], [3.0, 4.1]]), 1e-6, 0
    )
    assert (
        d.fails and d.detail.startswith("[0][1]: 2.1 != 2.0") and "(and 1 more element)" in d.detail
    )
    ok = compare(_summary(g=[[1.0, 2.0]]), _summary(g=[[1.0 + 1e-12, 2.0]]), 1e-6, 0)
    assert ok[0].status == "ok"


def test_length_mismatches_are_reported():
    (d,) = compare(_summary(c=_circle(1.0)), _summary(c=_circle(1.0)[:1]), 1e-6, 0)
    assert d.fails and d.message == "analyses.a.c: length 1 != 2"
    (d,) = compare(_summary(c=[{"m": [1.0, 2.0]}]), _summary(c=[{"m": [1.0]}]), 1e-6, 0)
    assert d.fails and d.detail == "[0].m: length 1 != 2"


def test_strings_booleans_and_none_are_exact():
    """Whatever the tolerance: a changed string, True against 1, None against 0 all fail."""
    (d,) = compare(
        _summary(c=_circle(1.0)),
        _summary(c=_circle(1.0)[:1] + [{**_circle(1.0)[1], "criterion": "upper_max_angle"}]),
        1.0,
        1.0,
    )
    assert d.fails and d.detail == "[1].criterion: 'upper_max_angle' != 'lower_mean_angle'"
    assert compare(_summary(p=[True]), _summary(p=[1]), 1.0, 1.0)[0].detail == "[0]: 1 != True"
    assert compare(_summary(p=[None]), _summary(p=[0.0]), 1.0, 1.0)[0].fails
    assert (
        compare(_summary(p=["a", None, False]), _summary(p=["a", None, False]), 0, 0)[0].status
        == "ok"
    )


def test_keys_of_nested_mappings():
    """A key missing from a mapping in a list fails; an added key passes (as a new top-level
    key does)."""
    (d,) = compare(_summary(c=[{"x": 1.0, "y": 2.0}]), _summary(c=[{"x": 1.0}]), 1e-6, 0)
    assert d.fails and d.detail == "[0].y: missing"
    assert (
        compare(_summary(c=[{"x": 1.0}]), _summary(c=[{"x": 1.0, "z": 3.0}]), 1e-6, 0)[0].status
        == "ok"
    )


def test_per_key_tolerance_applies_inside_lists():
    baseline = _summary(c=_circle(12.0))
    baseline["_tolerances"] = {"analyses.a.c": {"rtol": 1e-3}}
    assert compare(baseline, _summary(c=_circle(12.001)), 1e-9, 0)[0].status == "ok"
