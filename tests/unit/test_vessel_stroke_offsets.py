"""Case keys of issue 17's vessel items: vessel.tensioner.stroke_limit, vessel.tlp and
vessel.offsets (the load-case set), their errors, and the verdicts of the stroke check."""

from __future__ import annotations

import copy
import math

import pytest

import riser_cli as riser
from riser_cli.pipeline.load_cases import offset_load_cases
from tests.conftest import MINIMAL

HARMONIC = {"type": "harmonic", "period": 10.0, "heave": {"amplitude": 0.5}}


def _doc(**vessel) -> dict:
    doc = copy.deepcopy(MINIMAL)
    doc["vessel"] = vessel
    return doc


def test_a_stroke_limit_is_both_ways_or_each_way_in_any_length_unit():
    both = riser.load_case(_doc(tensioner={"stroke_limit": "10 ft"})).case.vessel.tensioner
    assert both.stroke_limit_up == both.stroke_limit_down == pytest.approx(3.048)
    up = riser.load_case(_doc(tensioner={"stroke_limit": {"up": 2.5}})).case.vessel.tensioner
    assert (up.stroke_limit_up, up.stroke_limit_down) == (2.5, None)
    assert riser.load_case(copy.deepcopy(MINIMAL)).case.vessel.tensioner.has_stroke_limit is False


@pytest.mark.parametrize(
    "vessel",
    [
        {"tensioner": {"stroke_limit": "3 kg"}},
        {"tensioner": {"stroke_limit": -1.0}},
        {"tensioner": {"stroke_limit": {"sideways": 1.0}}},
        {"tlp": {}},
        {"offsets": {}},
        {"offsets": {"far": "5 kg"}},
        {"offsets": {"far": "-5%"}},
        {"offsets": {"aft": 5.0}},
    ],
)
def test_bad_vessel_keys_are_refused(vessel):
    with pytest.raises(riser.CaseError):
        riser.load_case(_doc(**vessel))


def test_an_offset_beyond_the_tendons_is_refused_where_it_is():
    with pytest.raises(riser.CaseError) as info:
        riser.load_case(_doc(tlp={"tendon_length": 20.0}, offsets={"far": 30.0}))
    (problem,) = info.value.problems
    assert problem.path == ("vessel", "offsets", "far")
    assert "tendon length" in problem.message and problem.hint


def test_offsets_in_per_cent_of_the_depth_and_their_headings():
    """Far with the current (heading 30 deg), near against it, cross at +90 deg; 5 % of the
    100 m depth is 5 m."""
    doc = _doc(offsets={"near": "5%", "far": "5 %", "cross": "2 m"})
    doc["environment"]["current"] = {
        "heading": 30.0,
        "profile": {"type": "uniform", "surface_speed": 0.5},
    }
    cases = offset_load_cases(riser.load_case(doc).case)
    assert [c.label for c in cases] == ["near", "far", "cross"]
    assert [c.offset for c in cases] == pytest.approx([5.0, 5.0, 2.0])
    assert [math.degrees(c.heading) for c in cases] == pytest.approx([210.0, 30.0, 120.0])
    # a given heading wins
    doc["vessel"]["offsets"]["heading"] = 90.0
    far = offset_load_cases(riser.load_case(doc).case)[1]
    assert math.degrees(far.heading) == pytest.approx(90.0)


def test_far_is_away_from_the_anchor_of_a_line_given_by_its_ends():
    doc = _doc(offsets={"near": 3.0, "far": 3.0})
    doc["riser"]["top"] = {"position": [0.0, 0.0, 0.0]}
    doc["riser"]["bottom"] = {"position": [0.0, -80.0, -100.0]}
    doc["riser"]["sections"][0]["length"] = 150.0
    near, far = offset_load_cases(riser.load_case(doc).case)
    assert math.degrees(far.heading) == pytest.approx(90.0)  # the anchor lies toward -y
    assert math.degrees(near.heading) == pytest.approx(270.0)


def test_without_a_dynamic_analysis_the_stroke_is_not_evaluated_never_a_pass():
    doc = _doc(tensioner={"stroke_limit": 1.0})
    doc["analyses"] = {"static": {}}
    entry = riser.run(doc).summary["checks"]["tensioner_stroke"]
    assert entry["pass"] is None and entry["status"] == "not evaluated"
    assert "dynamic analysis" in entry["reason"]


def test_a_stroke_beyond_the_limit_fails_and_warns():
    doc = _doc(tensioner={"stroke_limit": {"up": 0.4, "down": 5.0}}, motion=HARMONIC)
    doc["analyses"] = {"frequency_domain": {"elements": 20}}
    run = riser.run(doc)
    entry = run.summary["checks"]["tensioner_stroke"]
    assert entry["pass"] is False and entry["failed_criteria"] == ["stroke_up"]
    assert entry["max_utilisation"] == pytest.approx(0.5 / 0.4)
    fd = run.summary["analyses"]["frequency_domain"]
    assert fd["max_stroke_up_m"] == pytest.approx(0.5) and fd["max_stroke_down_m"] == 0.5
    messages = [w["message"] for w in run.summary["warnings"]]
    assert any("Tensioner stroke fails" in m for m in messages)


def test_a_limit_given_one_way_leaves_the_other_not_evaluated():
    doc = _doc(tensioner={"stroke_limit": {"down": 5.0}}, motion=HARMONIC)
    doc["analyses"] = {"frequency_domain": {"elements": 20}}
    entry = riser.run(doc).summary["checks"]["tensioner_stroke"]
    assert entry["pass"] is True and entry["not_evaluated"] == ["stroke_up"]


def test_a_hanging_riser_has_no_stroke():
    doc = _doc(tensioner={"stroke_limit": 1.0}, motion=HARMONIC)
    doc["riser"] = {
        "bottom": {"connection": "free"},
        "sections": [{"length": 50.0, "outer_diameter": 0.5, "inner_diameter": 0.45}],
    }
    doc["analyses"] = {"frequency_domain": {"elements": 20}}
    summary = riser.run(doc).summary
    entry = summary["checks"]["tensioner_stroke"]
    assert entry["pass"] is None and "free bottom" in entry["reason"]
    assert "max_stroke_up_m" not in summary["analyses"]["frequency_domain"]


def test_a_case_without_the_keys_gets_no_stroke_keys():
    doc = _doc(motion=HARMONIC)
    doc["analyses"] = {"frequency_domain": {"elements": 20}}
    summary = riser.run(doc).summary
    assert "tensioner_stroke" not in summary.get("checks", {})
    assert not any("stroke" in key for key in summary["analyses"]["frequency_domain"])


def test_an_offset_in_per_cent_is_of_the_water_depth_not_metres():
    """5 % of 1500 m is 75 m (in 100 m of water 5 % and 5 m coincide): the unit walk of the
    schema must leave "5%" to the builder, pint reading "%" as a plain number."""
    doc = _doc(offsets={"near": "5%", "far": "2.5 %", "cross": "30 m"})
    doc["environment"]["water_depth"] = 1500.0
    doc["riser"]["sections"][0]["length"] = 1500.0
    doc["riser"]["top_tension"] = 2.0e7
    offsets = riser.load_case(doc).case.vessel.offsets
    assert (offsets.near, offsets.far, offsets.cross) == pytest.approx((75.0, 37.5, 30.0))
