"""Tapered sections and lateral supports in the case file (issue 17): the keys, their
defaults, the resolved case reading back, and the refusals at their YAML paths."""

from __future__ import annotations

import copy

import pytest

import riser_cli as riser
from tests.conftest import MINIMAL


def _taper(**taper) -> dict:
    doc = copy.deepcopy(MINIMAL)
    doc["riser"]["sections"] = [
        {"name": "pipe", "length": 80.0, "outer_diameter": 0.5, "inner_diameter": 0.45},
        {
            "name": "stress joint",
            "length": 20.0,
            "outer_diameter": 0.5,
            "wall_thickness": "25 mm",
            "taper": taper,
        },
    ]
    return doc


def _supports(*supports) -> dict:
    doc = copy.deepcopy(MINIMAL)
    doc["riser"]["supports"] = list(supports)
    return doc


def test_a_taper_gives_its_lower_end_and_follows_the_outer_diameter_by_default():
    section = riser.load_case(_taper(outer_diameter=0.6, wall_thickness="40 mm")).case.riser
    taper = section.sections[1].taper
    assert taper is not None
    assert taper.outer_diameter == pytest.approx(0.6)
    assert taper.inner_diameter == pytest.approx(0.52)
    # buoyancy and drag diameters default to the outer diameter at each end
    assert taper.buoyancy_diameter == pytest.approx(0.6)
    assert taper.drag_diameter == pytest.approx(0.6)
    # no inner diameter or wall at the lower end: the bore stays the section's
    same_bore = riser.load_case(_taper(outer_diameter=0.6)).case.riser.sections[1].taper
    assert same_bore is not None and same_bore.inner_diameter == pytest.approx(0.45)


def test_a_given_buoyancy_diameter_stays_constant_along_a_taper():
    doc = _taper(outer_diameter=0.6)
    doc["riser"]["sections"][1]["buoyancy_diameter"] = 0.9
    taper = riser.load_case(doc).case.riser.sections[1].taper
    assert taper is not None
    assert taper.buoyancy_diameter == pytest.approx(0.9)
    assert taper.drag_diameter == pytest.approx(0.9)


def test_the_resolved_case_reads_back_as_the_same_riser():
    doc = _taper(outer_diameter=0.6, wall_thickness=0.04)
    doc["riser"]["supports"] = [{"elevation": -30, "lateral_stiffness": "5e6 N/m"}]
    loaded = riser.load_case(doc)
    again = riser.load_case(copy.deepcopy(loaded.resolved))
    assert again.case.riser == loaded.case.riser


def test_a_support_by_elevation_is_at_its_arc_length():
    case = riser.load_case(
        _supports({"elevation": -60, "lateral_stiffness": "5e6 N/m", "gap": "20 mm"})
    ).case
    (support,) = case.riser.supports
    assert support.arc_length == pytest.approx(60.0)  # top at MWL
    assert support.lateral_stiffness == pytest.approx(5e6)
    assert support.gap == pytest.approx(0.02)
    assert support.name == "support 1"


@pytest.mark.parametrize(
    ("taper", "path", "words"),
    [
        (
            {"outer_diameter": 0.6, "inner_diameter": 0.7},
            ("riser", "sections", 1, "taper", "inner_diameter"),
            "not between 0 and its outer diameter",
        ),
        (
            {"outer_diameter": 0.6, "inner_diameter": 0.5, "wall_thickness": 0.04},
            ("riser", "sections", 1, "taper", "wall_thickness"),
            "disagree",
        ),
    ],
)
def test_an_impossible_taper_is_refused_where_it_is(taper, path, words):
    with pytest.raises(riser.CaseError) as info:
        riser.load_case(_taper(**taper))
    (problem,) = info.value.problems
    assert problem.path == path
    assert words in problem.message and problem.hint


def test_a_taper_with_a_stiffness_override_is_refused():
    doc = _taper(outer_diameter=0.6)
    doc["riser"]["sections"][1]["bending_stiffness"] = 1e8
    with pytest.raises(riser.CaseError) as info:
        riser.load_case(doc)
    (problem,) = info.value.problems
    assert problem.path == ("riser", "sections", 1, "taper")
    assert "bending_stiffness" in problem.message


@pytest.mark.parametrize(
    ("support", "path", "words"),
    [
        ({"lateral_stiffness": 1e6}, ("riser", "supports", 0), "neither elevation nor"),
        (
            {"elevation": -150, "lateral_stiffness": 1e6},
            ("riser", "supports", 0, "elevation"),
            "off the riser",
        ),
        (
            {"arc_length": 40, "elevation": -30, "lateral_stiffness": 1e6},
            ("riser", "supports", 0, "arc_length"),
            "disagree",
        ),
        (
            {"arc_length": 40, "lateral_stiffness": 1e6, "gap": 0.01, "rotational_stiffness": 1e7},
            ("riser", "supports", 0, "rotational_stiffness"),
            "gap",
        ),
    ],
)
def test_an_impossible_support_is_refused_where_it_is(support, path, words):
    with pytest.raises(riser.CaseError) as info:
        riser.load_case(_supports(support))
    (problem,) = info.value.problems
    assert problem.path == path
    assert words in problem.message and problem.hint


def test_a_misspelt_support_key_is_caught_by_the_schema():
    with pytest.raises(riser.CaseError) as info:
        riser.load_case(_supports({"arc_length": 40, "lateral_stifness": 1e6}))
    paths = [p.path for p in info.value.problems]
    assert ("riser", "supports", 0, "lateral_stifness") in paths


def test_supports_on_a_line_laid_out_between_two_positions_are_refused():
    doc = _supports({"arc_length": 40, "lateral_stiffness": 1e6})
    doc["riser"]["top"] = {"position": [0.0, 0.0, 0.0]}
    doc["riser"]["bottom"] = {"position": [30.0, 0.0, -95.0]}
    with pytest.raises(riser.CaseError) as info:
        riser.load_case(doc)
    paths = [p.path for p in info.value.problems]
    assert ("riser", "supports") in paths
