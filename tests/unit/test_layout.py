"""Report text in output units: ``with_unit`` converts through the units table."""

from __future__ import annotations

import math

from riser_cli.pipeline.layout import with_unit


def test_values_read_in_the_units_of_the_tables():
    # hand conversions: 12 500 N = 12.5 kN, pi/6 rad = 30 deg, 2.5e7 Pa = 25 MPa
    assert with_unit(12_500.0, "effective_tension") == "12.5 kN"
    assert with_unit(math.pi / 6, "heading") == "30 deg"
    assert with_unit(2.5e7, "bending_stress") == "25 MPa"
    assert with_unit(0.02, "wall_thickness") == "20 mm"
    assert with_unit(math.radians(2.345), "angle", 3) == "2.35 deg"


def test_a_dimensionless_value_has_no_unit_and_a_missing_one_reads_as_a_dash():
    assert with_unit(0.8125, "utilisation") == "0.8125"
    assert with_unit(None, "effective_tension") == "–"
    assert with_unit(float("nan"), "angle") == "–"
    assert with_unit(float("inf"), "angle") == "–"
