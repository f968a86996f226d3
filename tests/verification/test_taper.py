"""Tapered sections (issue 17): the exact weight of a taper, and a stress joint's bending
stress and tension against a reference made of many short uniform steps.

A taper's OD and ID are linear along it, so its steel area ``A_s = pi/4 (OD^2 - ID^2)`` and
the displaced area are quadratic and their integrals are closed forms: with the end values
D_1, D_2 (and d_1, d_2) over the length L,

    integral of D^2 ds = L (D_1^2 + D_1 D_2 + D_2^2) / 3,

and the submerged weight of the empty taper is ``g (rho_s int A_s - rho_w pi/4 int D^2)``.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

import riser_cli as riser
from riser_cli.model.analyses import MeshSettings
from riser_cli.physics.mesh import build_mesh
from riser_cli.physics.properties import discretise, total_effective_weight

G, RHO_W, RHO_S = 9.80665, 1025.0, 7850.0

#: a 300 m riser with a 20 m stress joint at the bottom, thick (0.36 m, 40 mm wall) at the
#: fixed wellhead and as the pipe (0.273 m, 20 mm) at its top
STRESS_JOINT = {
    "name": "stress joint",
    "environment": {
        "water_depth": 300.0,
        "current": {"profile": {"type": "uniform", "surface_speed": 1.0}},
    },
    "vessel": {"offset": 6.0},
    "riser": {
        "top_tension": 1.5e6,
        "bottom": {"connection": "fixed"},
        "sections": [
            {"name": "pipe", "length": 280.0, "outer_diameter": 0.273, "wall_thickness": 0.020},
            {
                "name": "stress joint",
                "length": 20.0,
                "outer_diameter": 0.273,
                "wall_thickness": 0.020,
                "taper": {"outer_diameter": 0.36, "wall_thickness": 0.040},
            },
        ],
    },
    "analyses": {"static": {}},
}
#: a fine mesh over the stress joint, 5 cm elements
FINE = {"element_length": 2.0, "refine": [{"from": 280, "to": 300, "element_length": 0.05}]}


def _squares(a: float, b: float) -> float:
    """Mean of the square of a linear function from a to b."""
    return (a * a + a * b + b * b) / 3.0


def test_the_weight_of_a_taper_is_the_hand_integral():
    """Exact (1e-12) on any mesh: the element means are exact integrals of the quadratics."""
    case = riser.load_case(copy.deepcopy(STRESS_JOINT)).case
    d1, d2 = 0.273, 0.36
    i1, i2 = 0.273 - 0.040, 0.36 - 0.080
    steel = math.pi / 4.0 * 20.0 * (_squares(d1, d2) - _squares(i1, i2))
    outer = math.pi / 4.0 * 20.0 * _squares(d1, d2)
    taper = G * (RHO_S * steel - RHO_W * outer)
    pipe = G * 280.0 * math.pi / 4.0 * (RHO_S * (d1**2 - i1**2) - RHO_W * d1**2)
    assert total_effective_weight(case.riser, case.environment) == pytest.approx(
        pipe + taper, rel=1e-12
    )
    for elements in (3, 40, 700):
        line = discretise(
            case.riser, case.environment, build_mesh(case.riser, MeshSettings(elements=elements))
        )
        assert case.riser.top_tension - line.effective_tension[-1] == pytest.approx(
            pipe + taper, rel=1e-12
        )


def test_a_given_mass_per_length_scales_with_the_steel_area():
    """A taper's ``mass_per_length`` is its value at the top and scales with A_s: the steel
    mass of the taper is m_0 int A_s / A_s(0) (hand integral, 1e-12)."""
    doc = copy.deepcopy(STRESS_JOINT)
    doc["riser"]["sections"][1]["mass_per_length"] = 200.0
    case = riser.load_case(doc).case
    d1, d2, i1, i2 = 0.273, 0.36, 0.233, 0.28
    ratio = (_squares(d1, d2) - _squares(i1, i2)) / (d1**2 - i1**2)
    taper = G * (200.0 * 20.0 * ratio - RHO_W * math.pi / 4.0 * 20.0 * _squares(d1, d2))
    pipe = G * 280.0 * math.pi / 4.0 * (RHO_S * (d1**2 - i1**2) - RHO_W * d1**2)
    assert total_effective_weight(case.riser, case.environment) == pytest.approx(
        pipe + taper, rel=1e-12
    )


def _static(doc: dict):
    return riser.run(riser.load_case(doc)).results["static"].first


def _stepped(steps: int) -> dict:
    """The stress joint as ``steps`` uniform sections with the taper's midpoint values."""
    doc = copy.deepcopy(STRESS_JOINT)
    doc["riser"]["sections"].pop()
    for i in range(steps):
        f = (i + 0.5) / steps
        doc["riser"]["sections"].append(
            {
                "name": f"step {i + 1}",
                "length": 20.0 / steps,
                "outer_diameter": 0.273 + f * (0.36 - 0.273),
                "wall_thickness": 0.020 + f * 0.020,
            }
        )
    doc["analyses"]["static"] = dict(FINE)
    return doc


def _ends(result) -> tuple[float, float, float]:
    """Bending stress at the thick (bottom) and thin (s = 280 m) ends, bottom tension."""
    thin = int(np.argmin(np.abs(result.arc_length - 280.0)))
    return (
        float(result.stresses.bending[-1]),
        float(result.stresses.bending[thin]),
        float(result.effective_tension[-1]),
    )


@pytest.fixture(scope="module")
def reference() -> tuple[float, float, float]:
    """The stepped stress joint, Richardson-extrapolated from 100 and 400 steps: a step's
    section is the taper's at the step's middle, so the stress at the wellhead (taken with
    the last step's section) is off by O(1 / steps); 1/n extrapolation removes that (the two
    step counts then agree to 1e-5)."""
    coarse = np.array(_ends(_static(_stepped(100))))
    fine = np.array(_ends(_static(_stepped(400))))
    return tuple(fine + (fine - coarse) / 3.0)


def test_the_stress_joint_stresses_and_tension_match_the_stepped_reference(reference):
    """On a converged mesh (5 cm elements in the joint) the taper's bending stress at the
    thick and at the thin end agree with the stepped reference within 1e-4 and the tension
    within 1e-6 (the steps' weight is off by O(h^2)); on the automatic mesh (the taper rule:
    about 1 m elements) within 0.2 % and 1e-6."""
    thick, thin, tension = reference
    doc = copy.deepcopy(STRESS_JOINT)
    doc["analyses"]["static"] = dict(FINE)
    fine = _ends(_static(doc))
    assert fine[0] == pytest.approx(thick, rel=1e-4)
    assert fine[1] == pytest.approx(thin, rel=1e-4)
    assert fine[2] == pytest.approx(tension, rel=1e-6)
    auto = _ends(_static(copy.deepcopy(STRESS_JOINT)))
    assert auto[0] == pytest.approx(thick, rel=2e-3)
    assert auto[1] == pytest.approx(thin, rel=2e-3)
    assert auto[2] == pytest.approx(tension, rel=1e-6)
    # the moment peaks at the fixed wellhead: the joint's thick end carries the largest stress
    assert thick > 10.0 * thin


def test_a_coarse_user_mesh_in_a_taper_is_warned():
    doc = copy.deepcopy(STRESS_JOINT)
    doc["analyses"]["static"] = {"element_length": 10.0}
    run = riser.run(riser.load_case(doc))
    messages = [w.message for w in run.warnings if w.code == "mesh-too-coarse"]
    assert any("taper of stress joint" in m for m in messages)


def test_a_fractional_fabrication_tolerance_takes_the_local_wall_along_a_taper():
    """``fabrication_tolerance: 0.125`` on the stress joint: at every node the DNV envelope's
    t_fab is 12.5 % of the wall there, linear from 20 mm at the joint's top to 40 mm at the
    wellhead (2.5 to 5 mm), not of an element's mean wall; at the joint's top it is the
    pipe's 2.5 mm, so the check's wall is continuous where the two sections meet."""
    from riser_cli.checks.envelope import properties_envelope

    doc = copy.deepcopy(STRESS_JOINT)
    for section in doc["riser"]["sections"]:
        section["fabrication_tolerance"] = 0.125
    case = riser.load_case(doc).case
    line = discretise(
        case.riser, case.environment, build_mesh(case.riser, MeshSettings(elements=30))
    )
    env = properties_envelope(line, case.riser)
    s = np.asarray(env.arc_length)
    wall = np.where(s <= 280.0, 0.020, 0.020 + 0.020 * (s - 280.0) / 20.0)
    np.testing.assert_allclose(env.fabrication_tolerance, 0.125 * wall, rtol=1e-12)
