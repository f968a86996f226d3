"""Derived section properties and effective tension against hand calculations."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from riser_cli.case import load_case, resolve
from riser_cli.model.analyses import MeshSettings, PropertiesSettings
from riser_cli.physics.mesh import build_mesh
from riser_cli.physics.properties import discretise, section_properties
from riser_cli.solvers.properties import solve_properties
from tests.conftest import CASES, HANGING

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


RHO_LINE = HANGING["environment"]["water_density"]


def attachment_line() -> dict:
    """A 100 m line of 50 kg/m, 0.1 m diameter, with a clump (2000 kg, 0.1 m^3), buoyancy
    modules spread over 60-80 m (1.5 m^3) and a tether (no weight)."""
    line = copy.deepcopy(HANGING)
    line["name"] = "line with attachments"
    line["riser"]["attachments"] = [
        {"type": "clump", "arc_length": 50, "mass": 2000, "volume": 0.1},
        {"type": "buoy", "from": 60, "to": 80, "volume": 1.5},
        {
            "type": "tether",
            "arc_length": 30,
            "anchor": [20, 0, -40],
            "stiffness": 1e5,
            "length": 15,
        },
    ]
    return line


def test_line_weight_by_hand_and_by_segment():
    """The line of :func:`attachment_line` by hand:
    W = g (50 * 100 - rho pi/4 0.1^2 100) + g (2000 - rho 0.1) + g (0 - rho 1.5). The lumped
    model spreads the modules over its segments and puts the clump on a node: the same total
    (1e-12), with the environment given or the line's own water density and gravity."""
    from riser_cli.physics.lumped_line import build_lumped_line, line_weight
    from riser_cli.physics.properties import submerged_line_weight

    rho = RHO_LINE
    case = resolve(attachment_line()).case
    hand = G * (50.0 * 100.0 - rho * math.pi / 4 * 0.1**2 * 100.0)
    hand += G * (2000.0 - rho * 0.1) + G * (0.0 - rho * 1.5)
    assert submerged_line_weight(case.riser, case.environment) == pytest.approx(hand, rel=1e-12)
    line = build_lumped_line(case, case.analyses.get("lumped_mass").mesh)
    assert line_weight(line.arrays, case.environment) == pytest.approx(hand, rel=1e-12)
    assert line_weight(line.arrays) == pytest.approx(hand, rel=1e-12)


def test_weight_continuation_keeps_the_line_weight():
    """The lumped-mass statics' fallback blends the weight from the line's mean (lam 0) to
    the true one (lam 1): the whole weight is the same at every step (the supports carry the
    same load), uniform at lam 0 with the clump and the modules' point loads gone, and the
    line itself at lam 1."""
    from riser_cli.physics.lumped_line import build_lumped_line, line_weight, weight_per_length
    from riser_cli.solvers.lumped_mass import _blended

    case = resolve(attachment_line()).case
    arrays = build_lumped_line(case, case.analyses.get("lumped_mass").mesh).arrays
    total = line_weight(arrays)
    w_mean = total / float(np.sum(arrays.unstretched_length))
    for lam in (0.0, 0.3, 0.75, 1.0):
        assert line_weight(_blended(arrays, lam, w_mean)) == pytest.approx(total, rel=1e-12)
    start = _blended(arrays, 0.0, w_mean)
    assert weight_per_length(start) == pytest.approx(
        np.full(arrays.unstretched_length.size, w_mean)
    )
    assert not np.any(start.point_mass) and not np.any(start.point_volume)
    end = _blended(arrays, 1.0, w_mean)
    assert weight_per_length(end) == pytest.approx(weight_per_length(arrays), rel=1e-12)
    assert end.mass_per_length == pytest.approx(arrays.mass_per_length)  # masses untouched


def test_neutral_buoyancy_displacement():
    """A body that weighs nothing in water displaces its own mass of water: 1025 kg in sea
    water of 1025 kg/m^3 displaces 1 m^3; a line of 50 kg/m weighing 200 N/m displaces
    (50 - 200 / g) / rho of area per length, and gives back its weight."""
    from riser_cli.physics.properties import displaced_for_weight, submerged_weight

    env = resolve(attachment_line()).case.environment
    assert displaced_for_weight(1025.0, 0.0, env) == pytest.approx(1.0, rel=1e-15)
    area = displaced_for_weight(50.0, 200.0, env)
    assert area == pytest.approx((50.0 - 200.0 / G) / RHO_LINE, rel=1e-15)
    assert submerged_weight(50.0, area, env) == pytest.approx(200.0, rel=1e-12)


def test_tube_geometry_against_a_grid_of_the_annulus():
    """Area and second moment of a 21 in drilling-riser tube (OD 0.5334 m, ID 0.4938 m)
    summed over a 3000 x 3000 grid of the annulus (midpoint rule, sum of dA and y^2 dA):
    within 2e-3 of the closed forms; the section modulus of API RP 2RD is I / (D / 2)."""
    from riser_cli.checks.api_rp_2rd import section_modulus, steel_area
    from riser_cli.physics.properties import circle_area, tube_area, tube_second_moment

    od, id_ = 0.5334, 0.4938
    n = 3000
    h = od / n
    c = (np.arange(n) + 0.5) * h - od / 2
    x, y = np.meshgrid(c, c)
    r2 = x**2 + y**2
    ring = (r2 <= (od / 2) ** 2) & (r2 >= (id_ / 2) ** 2)
    area = np.count_nonzero(ring) * h**2
    inertia = float(np.sum(y[ring] ** 2)) * h**2
    assert tube_area(od, id_) == pytest.approx(area, rel=2e-3)
    assert tube_second_moment(od, id_) == pytest.approx(inertia, rel=2e-3)
    assert circle_area(od) - circle_area(id_) == pytest.approx(tube_area(od, id_), rel=1e-12)
    assert steel_area(od, id_) == pytest.approx(tube_area(od, id_), rel=1e-15)
    assert section_modulus(od, id_) == pytest.approx(inertia / (od / 2), rel=2e-3)


def test_wall_tension_falls_by_the_steel_weight(minimal):
    """Along a straight vertical pipe the sea and the contents press on the wall normal to
    it, so the wall tension falls by the steel's weight in air alone, ``m_s g`` per metre
    (Sparks 1984), whatever the water and contents densities: below MWL and the contents'
    free surface, the effective tension (which falls by the submerged weight) plus the
    pressure terms of :func:`wall_tension` and :func:`pipe_pressures` must give that."""
    from riser_cli.physics.properties import pipe_pressures

    minimal["riser"]["contents_density"] = 1600.0
    minimal["riser"]["top"] = {"elevation": 10.0}
    minimal["riser"]["contents_surface_elevation"] = -5.0
    minimal["riser"]["sections"][0]["length"] = 110.0
    case = resolve(minimal).case
    line = discretise(
        case.riser, case.environment, build_mesh(case.riser, MeshSettings(elements=22))
    )
    m_s = case.riser.sections[0].mass_per_length
    below = line.elevation < -5.0
    gradient = np.diff(line.wall_tension[below]) / np.diff(line.mesh.nodes[below])
    assert gradient == pytest.approx(np.full(gradient.size, -m_s * G), rel=1e-9)
    # the pressures: hydrostatic below MWL and below the contents' surface, zero above
    p_in, p_out = pipe_pressures(np.array([5.0, -2.0, -105.0]), case.riser, case.environment)
    assert p_out == pytest.approx([0.0, 1025.0 * G * 2.0, 1025.0 * G * 105.0])
    assert p_in == pytest.approx([0.0, 0.0, 1600.0 * G * 100.0])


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
