"""Hang-off angle of a steel catenary riser (issue 17): the case layer's catenary against the
closed-form elastic catenary, and the lumped-mass statics against the angle asked for.

- Closed form: for one uniform line the top angle fixes V = H / tan(angle) and the grounded
  elastic catenary (Irvine 1981; Jonkman 2007 eqs 2-1 to 2-4) gives the drop as a quadratic in
  H. The layback, top tension and touch-down point of ``solve_hang_off`` are put back into the
  project's independent two-point solver (``solve_catenary``: anchor and fairlead given, H
  and V found by Newton's method): the same H, V and grounded length to 1e-9.
- Piecewise sections: a line cut into sections of equal properties takes the bisection path
  and must give the uniform closed form (1e-9).
- Lumped mass: a 10 in SCR from 1000 m water at 12 deg. A chain-like line (EI 1 N m^2, so the
  catenary holds) reproduces the angle within 0.01 deg (measured 0.0007 deg), the top tension
  within 0.1 % (measured 5e-6) and the touch-down arc length within 2.5 m (measured 0.6 m: the
  first contact node of the 2 m touch-down segments, on a bed that is a spring). With the steel pipe's EI the top angle stays
  within 0.03 deg (measured 0.008 deg): the bending stiffness shifts the touch-down point by
  about the boundary-layer length sqrt(EI / H) = 10 m (measured 7 m), but the top angle, set
  by H / V over the whole suspended length, hardly moves.
"""

from __future__ import annotations

import math

import pytest
import yaml

from riser_cli.case import resolve
from riser_cli.model.analyses import LumpedMassSettings, MeshSettings
from riser_cli.numerics.catenary import solve_catenary, solve_hang_off
from riser_cli.physics.properties import section_properties
from riser_cli.solvers.lumped_mass import solve_lumped_mass

SCR = """
name: SCR hang-off
environment:
  water_depth: 1000
  seabed: {stiffness: 1.0e5, damping: 0, friction: 0.0}
riser:
  top: {elevation: -20, connection: flex_joint, rotational_stiffness: 2.0e4, angle: 12}
  contents_density: 800
  sections:
    - name: pipe
      length: 2200
      outer_diameter: 0.2731
      wall_thickness: 0.0191
      youngs_modulus: 2.07e11
      density: 7850
      drag_coefficient: 1.0
      added_mass_coefficient: 1.0
analyses:
  lumped_mass:
    element_length: 20
    refine: [{from: 1000, to: 1400, element_length: 2}]
    duration: 0
"""


def _scr(bending_stiffness=None):
    doc = yaml.safe_load(SCR)
    if bending_stiffness is not None:
        doc["riser"]["sections"][0]["bending_stiffness"] = bending_stiffness
    return resolve(doc)


@pytest.mark.parametrize("angle_deg", [5.0, 12.0, 20.0])
def test_hang_off_matches_two_point_catenary(angle_deg):
    """solve_hang_off's layback, put into solve_catenary, gives back its H, V and grounded
    length (two independent solutions of the same elastic catenary) to 1e-9."""
    height, length, w, ea = 1000.0, 2600.0, 1100.0, 6.0e9
    sol = solve_hang_off(math.radians(angle_deg), height, [length], [w], [ea])
    assert math.degrees(math.atan2(sol.horizontal_tension, sol.top_vertical)) == pytest.approx(
        angle_deg, rel=1e-12
    )
    ref = solve_catenary(sol.layback, height, length, w, ea, seabed=True)
    assert ref.horizontal_tension == pytest.approx(sol.horizontal_tension, rel=1e-9)
    assert ref.fairlead_tension == pytest.approx(sol.top_tension, rel=1e-9)
    assert ref.suspended_length == pytest.approx(sol.touchdown_arc_length, rel=1e-9)
    x, z, _ = ref.profile([ref.grounded_length])
    assert sol.layback - float(x[0]) == pytest.approx(sol.touchdown_distance, rel=1e-9)


def test_piecewise_sections_give_the_uniform_line():
    """Equal sections through the bisection path: the uniform closed form to 1e-9."""
    angle, height = math.radians(10.0), 1500.0
    one = solve_hang_off(angle, height, [3000.0], [900.0], [5e9])
    three = solve_hang_off(angle, height, [500.0, 1500.0, 1000.0], [900.0] * 3, [5e9] * 3)
    for name in ("horizontal_tension", "layback", "touchdown_arc_length", "touchdown_distance"):
        assert getattr(three, name) == pytest.approx(getattr(one, name), rel=1e-9)


def test_heavier_lower_section_shortens_the_layback():
    """A heavier section near the bed (more weight hanging for the same drop) lowers H for
    the same angle and brings the touch-down point up the line."""
    angle, height = math.radians(12.0), 1000.0
    light = solve_hang_off(angle, height, [1000.0, 1500.0], [1000.0, 1000.0], [5e9, 5e9])
    heavy = solve_hang_off(angle, height, [1000.0, 1500.0], [1000.0, 1500.0], [5e9, 5e9])
    assert heavy.touchdown_arc_length < light.touchdown_arc_length


def test_case_layer_places_the_anchor_by_the_closed_form():
    """The resolved case: anchor at the layback on the bed, top tension the catenary's, both
    from the one-segment closed form of the section's submerged weight and EA."""
    loaded = _scr()
    case = loaded.case
    p = section_properties(case.riser.sections[0], case.riser.contents_density, case.environment)
    sol = solve_hang_off(
        math.radians(12.0), 980.0, [2200.0], [p.effective_weight_submerged], [p.axial_stiffness]
    )
    assert case.riser.bottom.position == pytest.approx((sol.layback, 0.0, -1000.0), rel=1e-12)
    assert case.riser.top.position == (0.0, 0.0, -20.0)
    assert case.riser.top_tension == pytest.approx(sol.top_tension, rel=1e-12)


def test_lumped_mass_reproduces_the_angle_of_a_flexible_line():
    """EI = 1 N m^2: angle 0.01 deg, top tension 0.1 %, touch-down arc length one segment."""
    loaded = _scr(bending_stiffness=1.0)
    case = loaded.case
    p = section_properties(case.riser.sections[0], case.riser.contents_density, case.environment)
    sol = solve_hang_off(
        math.radians(12.0), 980.0, [2200.0], [p.effective_weight_submerged], [p.axial_stiffness]
    )
    settings = case.analyses.get("lumped_mass")
    r = solve_lumped_mass(case, settings)
    f = r.static.top_force
    angle = math.degrees(math.atan2(math.hypot(f[0], f[1]), abs(f[2])))
    assert angle == pytest.approx(12.0, abs=0.01)
    assert r.static.top_tension == pytest.approx(sol.top_tension, rel=1e-3)
    assert r.static.touchdown_arc_length == pytest.approx(sol.touchdown_arc_length, abs=2.5)


def test_lumped_mass_reproduces_the_angle_of_the_steel_pipe():
    """With the pipe's EI: the top angle within 0.03 deg, in the summary as top_angle_deg,
    with layback_m the anchor's distance."""
    from riser_cli.pipeline.analyses.lumped_mass import summary

    loaded = _scr()
    case = loaded.case
    r = solve_lumped_mass(case, case.analyses.get("lumped_mass"))
    out = summary(r)
    assert out["top_angle_deg"] == pytest.approx(12.0, abs=0.03)
    assert out["layback_m"] == pytest.approx(case.riser.bottom.position[0], rel=1e-12)


@pytest.mark.slow
def test_lumped_mass_angle_converges_with_segment_length():
    """The flexible line's top angle with 40, 20 and 10 m segments: within 0.01 deg of the
    angle asked for at 10 m (measured -0.0025, 0.0051, -0.0002 deg: the error is set by where
    the touch-down point falls between nodes, not monotonic)."""
    errors = []
    case = _scr(bending_stiffness=1.0).case
    for length in (40.0, 20.0, 10.0):
        settings = LumpedMassSettings(mesh=MeshSettings(element_length=length), duration=0.0)
        f = solve_lumped_mass(case, settings).static.top_force
        errors.append(abs(math.degrees(math.atan2(math.hypot(f[0], f[1]), -f[2])) - 12.0))
    assert errors[-1] < 0.01
    assert errors[-1] <= errors[0]
