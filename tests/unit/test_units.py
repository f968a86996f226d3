"""Unit strings through pint, and the same riser in SI and US units."""

from __future__ import annotations

import math

import pytest
import yaml

from riser_cli.case import load_case, load_case_text
from riser_cli.case.units import UnitProblem, to_canonical
from tests.conftest import CASES

FT, INCH, LB, LBF, PSI = 0.3048, 0.0254, 0.45359237, 4.4482216152605, 4.4482216152605 / 0.0254**2


@pytest.mark.parametrize(
    "text, unit, expected",
    [
        ("520 ft", "m", 520 * FT),
        ("16 in", "m", 16 * INCH),
        ("1.927e5 lbf", "N", 1.927e5 * LBF),
        ("30e6 psi", "Pa", 30e6 * PSI),
        ("64 lb/ft**3", "kg/m**3", 64 * LB / FT**3),
        ("0.84 ft/s", "m/s", 0.84 * FT),
        ("0.1 rad", "degree", math.degrees(0.1)),
        ("14 ppg", "kg/m**3", 14 * LB / 0.003785411784),
        ("20 te", "kg", 20000.0),
        ("100 kN*m/deg", "N*m/radian", 100e3 * 180 / math.pi),
        ("2.5", "m", 2.5),
        ("12.5 %", "", 0.125),  # a percentage is a hundredth, not a bare number
    ],
)
def test_conversions(text, unit, expected):
    assert to_canonical(text, unit) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("text", ["5 kg", "3 m/s", "abc", "ft", "5 fathomz", "5 %", "5%"])
def test_bad_lengths(text):
    with pytest.raises(UnitProblem):
        to_canonical(text, "m")


def _flat(tree, prefix=""):
    if isinstance(tree, dict):
        out = {}
        for k, v in tree.items():
            out.update(_flat(v, f"{prefix}.{k}"))
        return out
    if isinstance(tree, list):
        out = {}
        for i, v in enumerate(tree):
            out.update(_flat(v, f"{prefix}[{i}]"))
        return out
    return {prefix: tree}


def test_si_and_us_resolve_to_the_same_case():
    """The API 2J riser in SI numbers resolves to the same values as in US unit strings."""
    us = load_case(CASES / "api2j-500-20-1.yaml")
    si_doc = yaml.safe_load((CASES / "api2j-500-20-1.yaml").read_text())
    env, riser, section = si_doc["environment"], si_doc["riser"], si_doc["riser"]["sections"][0]
    env["water_depth"] = 520 * FT
    env["water_density"] = 64.0 * LB / FT**3
    env["current"]["profile"]["surface_speed"] = 0.84 * FT
    env["waves"]["height"] = 20 * FT
    si_doc["vessel"]["offset"] = 15 * FT
    si_doc["vessel"]["motion"]["surge"]["amplitude"] = 2 * FT
    riser["top_tension"] = 1.927e5 * LBF
    riser["contents_density"] = 89.8 * LB / FT**3
    section.update(
        {
            "length": 520 * FT,
            "outer_diameter": 16 * INCH,
            "inner_diameter": 14.75 * INCH,
            "youngs_modulus": 30e6 * PSI,
            "density": 490 * LB / FT**3,
            "mass_per_length": 172.42 * LB / FT,
            "drag_diameter": 26 * INCH,
        }
    )
    si = load_case_text(yaml.safe_dump(si_doc), "si.yaml")
    a, b = _flat(us.resolved), _flat(si.resolved)
    assert a.keys() == b.keys()
    for key in a:
        if isinstance(a[key], float):
            assert b[key] == pytest.approx(a[key], rel=1e-9, abs=1e-12), key
        else:
            assert a[key] == b[key], key
