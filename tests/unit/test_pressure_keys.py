"""The pressure keys of ``riser:`` and the sections' wall allowances (issue 17): their two forms,
the model values, the resolved case that reads back the same, and the refusals with the YAML
path."""

from __future__ import annotations

import copy

import pytest

import riser_cli as riser
from tests.conftest import MINIMAL


def _with(section: dict | None = None, criteria: dict | None = None, **keys) -> dict:
    doc = copy.deepcopy(MINIMAL)
    doc["riser"].update(keys)
    doc["riser"]["sections"][0].update(section or {})
    if criteria is not None:
        doc["criteria"] = criteria
    return doc


def test_defaults_are_off():
    model = riser.load_case(copy.deepcopy(MINIMAL)).case.riser
    assert model.internal_pressure == 0.0 and model.pressure_elevation is None
    assert model.design_pressure is None and model.shut_in_pressure is None
    assert model.incidental_pressure is None and model.top_tension_kind == "effective"
    section = model.sections[0]
    assert section.corrosion_allowance == 0.0 and section.fabrication_allowance == 0.0


def test_both_forms_of_a_pressure_in_si():
    at_top = riser.load_case(_with(internal_pressure="30 MPa", shut_in_pressure=3.2e7))
    model = at_top.case.riser
    assert model.internal_pressure == pytest.approx(30e6)
    assert model.shut_in_pressure == pytest.approx(32e6) and model.pressure_elevation is None
    at_depth = riser.load_case(
        _with(
            internal_pressure={"pressure": "4351 psi", "elevation": "-295.2756 ft"},
            design_pressure={"pressure": "34.5 MPa", "elevation": -90.0},
            incidental_pressure={"pressure": 38e6, "elevation": -90.0},
        )
    )
    model = at_depth.case.riser
    assert model.internal_pressure == pytest.approx(4351 * 6894.757, rel=1e-6)
    assert model.pressure_elevation == pytest.approx(-90.0, abs=0.01)
    assert model.design_pressure == pytest.approx(34.5e6)
    assert model.incidental_pressure == pytest.approx(38e6)


@pytest.mark.parametrize(
    ("given", "length", "fraction"),
    [(0.125, 0.0, 0.125), ("12.5 %", 0.0, 0.125), ("1 mm", 0.001, 0.0), ("0.04 in", 0.001016, 0.0)],
)
def test_fabrication_tolerance_a_fraction_or_a_length(given, length, fraction):
    loaded = riser.load_case(_with({"fabrication_tolerance": given}))
    section = loaded.case.riser.sections[0]
    assert section.fabrication_tolerance == pytest.approx(length, rel=1e-9)
    assert section.fabrication_tolerance_fraction == pytest.approx(fraction, rel=1e-9)
    assert section.fabrication_allowance == pytest.approx(length + fraction * 0.025, rel=1e-9)
    # the resolved case reads back as the same case (a length as a string in metres)
    again = riser.load_case(loaded.resolved)
    assert again.case.riser == loaded.case.riser
    assert again.resolved == loaded.resolved


def test_top_wall_tension_becomes_the_effective_tension_once():
    """In air at the top, T_eff = T_wall - p_i A_i; the resolved case keeps the wall value."""
    loaded = riser.load_case(
        _with(top_tension_kind="wall", top_tension=600e3, internal_pressure="1 MPa")
    )
    bore = 3.141592653589793 / 4 * 0.45**2
    assert loaded.case.riser.top_tension == pytest.approx(600e3 - 1e6 * bore, rel=1e-12)
    assert loaded.resolved["riser"]["top_tension"] == 600e3
    assert riser.load_case(loaded.resolved).case.riser == loaded.case.riser


@pytest.mark.parametrize(
    ("doc", "path", "words"),
    [
        (
            _with(
                internal_pressure={"pressure": 30e6, "elevation": -90.0},
                design_pressure={"pressure": 34e6, "elevation": -50.0},
            ),
            ("riser", "design_pressure", "elevation"),
            "one reference elevation",
        ),
        (
            _with(internal_pressure={"pressure": 30e6, "elevation": -90.0}, design_pressure=34e6),
            ("riser", "design_pressure"),
            "one reference elevation",
        ),
        (
            _with(design_pressure=34e6, criteria={"dnv_st_f201": {"design_pressure": 30e6}}),
            ("criteria", "dnv_st_f201", "design_pressure"),
            "contradicts",
        ),
        (
            _with(
                internal_pressure={"pressure": 30e6, "elevation": -90.0},
                criteria={"dnv_st_f201": {"design_pressure": 30e6}},
            ),
            ("criteria", "dnv_st_f201", "design_pressure"),
            "a pressure at the top",
        ),
        (
            _with(
                {"corrosion_allowance": 0.003},
                criteria={"dnv_st_f201": {"corrosion_allowance": 0.002}},
            ),
            ("criteria", "dnv_st_f201", "corrosion_allowance"),
            "both given",
        ),
        (
            _with(internal_pressure=30e6, design_pressure="20 MPa"),
            ("riser", "design_pressure"),
            "is below internal_pressure",
        ),
        (
            _with(design_pressure=30e6, incidental_pressure="29 MPa"),
            ("riser", "incidental_pressure"),
            "is below design_pressure",
        ),
        (
            _with({"fabrication_tolerance": "5 kg"}),
            ("riser", "sections", 0, "fabrication_tolerance"),
            "neither a length nor a fraction",
        ),
        (
            _with({"fabrication_tolerance": "20 mm", "corrosion_allowance": "6 mm"}),
            ("riser", "sections", 0, "fabrication_tolerance"),
            "take the whole wall",
        ),
    ],
)
def test_contradictory_or_impossible_input_is_refused_where_it_is(doc, path, words):
    with pytest.raises(riser.CaseError) as info:
        riser.load_case(doc)
    (problem,) = info.value.problems
    assert problem.path == path
    assert words in problem.message and problem.hint


def test_wall_kind_without_a_top_tension_is_refused():
    doc = _with(top_tension_kind="wall")
    del doc["riser"]["top_tension"]
    doc["riser"]["bottom"] = {"connection": "free"}
    with pytest.raises(riser.CaseError) as info:
        riser.load_case(doc)
    assert any(p.path == ("riser", "top_tension_kind") for p in info.value.problems)


@pytest.mark.parametrize(
    ("keys", "path"),
    [
        ({"internal_pressure": "30 m"}, ("riser", "internal_pressure")),
        ({"internal_pressure": {"pressure": "30 MPa", "depth": 5}}, ("riser", "internal_pressure")),
        ({"design_pressure": {"pressure": -1.0}}, ("riser", "design_pressure", "pressure")),
        ({"top_tension_kind": "true"}, ("riser", "top_tension_kind")),
    ],
)
def test_schema_errors_name_the_key(keys, path):
    with pytest.raises(riser.CaseError) as info:
        riser.load_case(_with(**keys))
    assert any(p.path[: len(path)] == path for p in info.value.problems), info.value.problems


def test_fraction_of_one_or_more_is_refused():
    with pytest.raises(riser.CaseError) as info:
        riser.load_case(_with({"fabrication_tolerance": 1.5}))
    assert any(
        p.path == ("riser", "sections", 0, "fabrication_tolerance") for p in info.value.problems
    )
