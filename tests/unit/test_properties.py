"""Derived section properties and effective tension against hand calculations."""

from __future__ import annotations

import math

import numpy as np
import pytest

from riser_cli.case import load_case, resolve
from riser_cli.model.analyses import MeshSettings, PropertiesSettings
from riser_cli.physics.mesh import build_mesh
from riser_cli.physics.properties import discretise, section_properties
from riser_cli.solvers.properties import solve_properties
from tests.conftest import CASES

# exact unit definitions (NIST): independent of pint
FT, INCH, LB, LBF, G = 0.3048, 0.0254, 0.45359237, 4.4482216152605, 9.80665


def api_hand_calculation() -> dict:
    """Kirk et al. (1979) Table 1 riser by hand: top/bottom effective tension, weight."""
    top = 1.927e5 * LBF
    mass = 172.42 * LB / FT
    rho_w, rho_c = 64.0 * LB / FT**3, 89.8 * LB / FT**3
    a_i = math.pi / 4 * (14.75 * INCH) ** 2
    a_o = math.pi / 4 * (16.0 * INCH) ** 2
    w = G * (mass + rho_c * a_i - rho_w * a_o)
    length = 520 * FT
    return {"top": top, "w": w, "weight": w * length, "bottom": top - w * length}


def test_api2j_tension_matches_hand_calculation():
    hand = api_hand_calculation()
    loaded = load_case(CASES / "api2j-500-20-1.yaml")
    result = solve_properties(loaded.case, PropertiesSettings())
    tension = result.line.effective_tension
    assert tension[0] / 1e3 == pytest.approx(857.2, abs=0.05)  # issue 2: 857.2 kN
    assert tension[0] == pytest.approx(hand["top"], rel=1e-12)
    assert tension[-1] == pytest.approx(hand["bottom"], rel=1e-9)
    assert result.riser_weight == pytest.approx(hand["weight"], rel=1e-9)
    assert result.line.effective_weight[0] == pytest.approx(hand["w"], rel=1e-12)
    # Kirk et al. 1979: tension ratio 1.95 for T1 = 1.927e5 lb
    assert result.tension_ratio == pytest.approx(1.95, abs=0.005)


def test_section_formulas_by_hand(minimal):
    minimal["environment"]["water_density"] = 1000.0
    minimal["riser"]["contents_density"] = 1500.0
    section = minimal["riser"]["sections"][0]
    section.update(
        {
            "youngs_modulus": 2.0e11,
            "mass_per_length": 300.0,
            "buoyancy_diameter": 0.8,
            "added_mass_coefficient": 0.5,
        }
    )
    case = resolve(minimal).case
    p = section_properties(case.riser.sections[0], 1500.0, case.environment)
    od, id_ = 0.5, 0.45
    assert p.steel_area == pytest.approx(math.pi / 4 * (od**2 - id_**2))
    assert p.second_moment == pytest.approx(math.pi / 64 * (od**4 - id_**4))
    assert p.bending_stiffness == pytest.approx(2.0e11 * math.pi / 64 * (od**4 - id_**4))
    a_b = math.pi / 4 * 0.8**2
    contents = 1500.0 * math.pi / 4 * id_**2
    assert p.dynamic_mass_submerged == pytest.approx(300.0 + contents + 0.5 * 1000.0 * a_b)
    assert p.effective_weight_submerged == pytest.approx(G * (300.0 + contents - 1000.0 * a_b))
    assert p.effective_weight_in_air == pytest.approx(G * (300.0 + contents))


def test_part_above_water_has_no_buoyancy(minimal):
    minimal["riser"]["top"] = {"elevation": 10.0}
    minimal["riser"]["sections"][0]["length"] = 110.0
    case = resolve(minimal).case
    mesh = build_mesh(case.riser, MeshSettings(elements=7))
    assert 10.0 in mesh.nodes  # a node at MWL
    line = discretise(case.riser, case.environment, mesh)
    p = section_properties(case.riser.sections[0], 0.0, case.environment)
    expected_bottom = (
        case.riser.top_tension - 10 * p.effective_weight_in_air - 100 * p.effective_weight_submerged
    )
    assert line.effective_tension[-1] == pytest.approx(expected_bottom, rel=1e-12)
    assert not line.submerged[0] and line.submerged[-1]


def test_wall_tension_and_pressures(minimal):
    minimal["riser"]["contents_density"] = 1600.0
    case = resolve(minimal).case
    line = discretise(
        case.riser, case.environment, build_mesh(case.riser, MeshSettings(elements=10))
    )
    z = line.elevation[-1]
    p_i = 1600.0 * G * (0.0 - z)
    p_o = 1025.0 * G * (-z)
    assert line.internal_pressure[-1] == pytest.approx(p_i)
    assert line.external_pressure[-1] == pytest.approx(p_o)
    expected = line.effective_tension[-1] + p_i * math.pi / 4 * 0.45**2 - p_o * math.pi / 4 * 0.5**2
    assert line.wall_tension[-1] == pytest.approx(expected)


def test_free_hanging_top_tension_is_the_weight(minimal):
    del minimal["riser"]["top_tension"]
    minimal["riser"]["bottom"] = {"connection": "free"}
    minimal["riser"]["sections"][0]["length"] = 80.0
    minimal["riser"]["bottom_mass"] = 1000.0
    minimal["riser"]["bottom_mass_volume"] = 0.2
    loaded = resolve(minimal)
    case = loaded.case
    assert case.riser.bottom.elevation == pytest.approx(-80.0)
    line = discretise(
        case.riser, case.environment, build_mesh(case.riser, MeshSettings(elements=4))
    )
    assert line.effective_tension[-1] == pytest.approx(G * (1000.0 - 1025.0 * 0.2), rel=1e-9)
    assert loaded.resolved["riser"]["top_tension"] == pytest.approx(line.effective_tension[0])


def test_negative_tension_inside_riser_warns(minimal):
    # heavy top section, very buoyant bottom section: tension dips below zero in between
    minimal["riser"]["top_tension"] = 20.0e3
    minimal["riser"]["sections"] = [
        {
            "name": "heavy",
            "length": 50.0,
            "outer_diameter": 0.5,
            "inner_diameter": 0.3,
            "mass_per_length": 600.0,
        },
        {
            "name": "buoyant",
            "length": 50.0,
            "outer_diameter": 0.5,
            "inner_diameter": 0.45,
            "mass_per_length": 50.0,
            "buoyancy_diameter": 1.5,
        },
    ]
    loaded = resolve(minimal)
    result = solve_properties(loaded.case, PropertiesSettings())
    assert result.line.effective_tension.min() < 0 < result.line.effective_tension[-1]
    assert [w.code for w in result.warnings] == ["non-positive-effective-tension"]
    assert "buckles" in result.warnings[0].reason


def test_effective_tension_linear_between_nodes(minimal):
    case = resolve(minimal).case
    coarse = discretise(
        case.riser, case.environment, build_mesh(case.riser, MeshSettings(elements=2))
    )
    fine = discretise(
        case.riser, case.environment, build_mesh(case.riser, MeshSettings(elements=50))
    )
    assert np.interp(fine.mesh.nodes, coarse.mesh.nodes, coarse.effective_tension) == pytest.approx(
        fine.effective_tension, rel=1e-12
    )


def test_line_weight_by_hand_and_by_segment():
    """A 100 m line of 50 kg/m, 0.1 m diameter, with a clump (2000 kg, 0.1 m^3), buoyancy
    modules spread over 60-80 m (1.5 m^3) and a tether (no weight): by hand
    W = g (50 * 100 - rho pi/4 0.1^2 100) + g (2000 - rho 0.1) + g (0 - rho 1.5). The lumped
    model spreads the modules over its segments and puts the clump on a node: the same total
    (1e-12)."""
    from riser_cli.physics.lumped_line import build_lumped_line, line_weight
    from riser_cli.physics.properties import submerged_line_weight

    rho = 1025.0
    doc = {
        "name": "line with attachments",
        "environment": {"water_depth": 200.0, "water_density": rho, "gravity": G},
        "riser": {
            "top": {"elevation": -10.0, "connection": "pinned"},
            "bottom": {"connection": "free"},
            "sections": [
                {
                    "length": 100.0,
                    "outer_diameter": 0.1,
                    "inner_diameter": 0.0,
                    "mass_per_length": 50.0,
                    "axial_stiffness": 1.0e8,
                    "bending_stiffness": 0.0,
                }
            ],
            "attachments": [
                {"type": "clump", "arc_length": 50, "mass": 2000, "volume": 0.1},
                {"type": "buoy", "from": 60, "to": 80, "volume": 1.5},
                {
                    "type": "tether",
                    "arc_length": 30,
                    "anchor": [20, 0, -40],
                    "stiffness": 1e5,
                    "length": 15,
                },
            ],
        },
        "analyses": {"lumped_mass": {"segments": 20, "duration": 0}},
    }
    case = resolve(doc).case
    hand = G * (50.0 * 100.0 - rho * math.pi / 4 * 0.1**2 * 100.0)
    hand += G * (2000.0 - rho * 0.1) + G * (0.0 - rho * 1.5)
    assert submerged_line_weight(case.riser, case.environment) == pytest.approx(hand, rel=1e-12)
    line = build_lumped_line(case, case.analyses.get("lumped_mass").mesh)
    assert line_weight(line.arrays, case.environment) == pytest.approx(hand, rel=1e-12)


def test_series_axial_stiffness_is_that_of_springs_in_series():
    """Two pieces of 10 m and 30 m, EA 1e8 N and 3e7 N: springs k_i = EA_i / L_i in series,
    1 / k = 1 / k_1 + 1 / k_2, and EA = k L over the 40 m."""
    from riser_cli.physics.properties import series_axial_stiffness

    k = 1.0 / (10.0 / 1e8 + 30.0 / 3e7)
    ea = series_axial_stiffness(np.array([10.0, 30.0]), np.array([1e8, 3e7]))
    assert ea == pytest.approx(k * 40.0, rel=1e-14)


def test_catenary_top_tension_estimate_against_the_lumped_statics():
    """The bundled chain mooring (no bending stiffness to speak of, uniform weight): the
    elastic-catenary estimate of its top tension, from the line's submerged weight and series
    EA, is the lumped-mass statics' top tension to 1e-3 (measured 8e-5; the statics add the
    sea-bed springs and the discretisation)."""
    import dataclasses

    from riser_cli.physics.lumped_line import estimated_top_tension
    from riser_cli.solvers.lumped_mass import solve_lumped_mass

    case = load_case(CASES / "catenary-mooring.yaml").case
    estimate = estimated_top_tension(case.riser, case.environment, case.vessel)
    statics = dataclasses.replace(case.analyses.get("lumped_mass"), duration=0.0)
    solved = solve_lumped_mass(case, statics).static.top_tension
    assert estimate == pytest.approx(solved, rel=1e-3)
