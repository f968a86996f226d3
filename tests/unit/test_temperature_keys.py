"""The temperature keys (issue 17): units with pint's offsets, defaults, the axial restraint
and the refusals with the YAML path."""

from __future__ import annotations

import copy
import math

import pytest

import riser_cli as riser
from tests.conftest import MINIMAL


def _load(riser_keys=None, section=None, environment=None, vessel=None):
    doc = copy.deepcopy(MINIMAL)
    doc["riser"].update(riser_keys or {})
    if doc["riser"].get("top_tension", 0) is None:
        del doc["riser"]["top_tension"]
    doc["riser"]["sections"][0].update(section or {})
    doc["environment"].update(environment or {})
    if vessel is not None:
        doc["vessel"] = vessel
    return riser.load_case(doc).case


def test_defaults_are_steel_at_4_degc_with_no_thermal_load():
    case = _load()
    assert case.environment.sea_temperature == pytest.approx(277.15)
    assert case.riser.contents_temperature is None
    assert case.riser.axial_restraint_stiffness == 0.0
    section = case.riser.sections[0]
    assert (section.thermal_expansion, section.poisson_ratio) == (1.17e-5, 0.3)


def test_temperatures_in_celsius_and_fahrenheit_are_absolute_not_differences():
    case = _load({"contents_temperature": "194 degF"}, environment={"sea_temperature": "4 degC"})
    assert case.riser.contents_temperature == pytest.approx(363.15)
    assert case.environment.sea_temperature == pytest.approx(277.15)
    section = _load(section={"thermal_expansion": "9e-6 1/K", "poisson_ratio": 0.32}).riser.sections
    assert section[0].thermal_expansion == pytest.approx(9e-6)


def test_the_axial_restraint_follows_the_tensioner_or_is_fixed():
    linear = {"tensioner": {"type": "linear", "stiffness": 2.0e6, "compensator_factor": 0.25}}
    assert _load(vessel=linear).riser.axial_restraint_stiffness == pytest.approx(5.0e5)
    assert math.isinf(_load({"axial_restraint": "fixed"}).riser.axial_restraint_stiffness)
    # a free bottom end grows whatever holds the top
    free = _load(
        {"axial_restraint": "fixed", "bottom": {"connection": "free"}, "top_tension": None}
    )
    assert free.riser.axial_restraint_stiffness == 0.0


@pytest.mark.parametrize(
    ("keys", "path", "words"),
    [
        # a plain number is kelvin: 90 is not 90 degC
        ({"contents_temperature": 90}, ("riser", "contents_temperature"), "173.15"),
        ({"contents_temperature": "90 m"}, ("riser", "contents_temperature"), "temperature"),
        ({"axial_restraint": "clamped"}, ("riser", "axial_restraint"), "not allowed"),
    ],
)
def test_wrong_temperature_keys_are_refused_where_they_are(keys, path, words):
    with pytest.raises(riser.CaseError) as info:
        _load(keys)
    (problem,) = info.value.problems
    assert problem.path == path
    assert words in problem.message


def test_a_poisson_ratio_above_one_half_is_refused():
    with pytest.raises(riser.CaseError) as info:
        _load(section={"poisson_ratio": 0.6})
    (problem,) = info.value.problems
    assert problem.path == ("riser", "sections", 0, "poisson_ratio")


def test_a_riser_never_in_compression_has_the_euler_check_not_evaluated():
    doc = copy.deepcopy(MINIMAL)
    doc["criteria"] = {"euler_buckling": {}}
    entry = riser.run(doc, only=["properties"]).checks.summary["euler_buckling"]
    assert entry["pass"] is None
    assert entry["status"] == "not evaluated"
    assert "no length is in compression" in entry["reason"]
    # unasked, a riser in tension has no Euler check at all
    assert (
        "euler_buckling"
        not in riser.run(copy.deepcopy(MINIMAL), only=["properties"]).checks.summary
    )
