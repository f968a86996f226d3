"""Lateral supports (issue 17) against closed forms of beams on an intermediate support.

The riser is a weightless (neutrally buoyant) pinned-pinned pipe of 20 m under the uniform
drag of a uniform current, with a top tension so small that ``T L^2 / EI`` is 2e-4: an
untensioned Euler-Bernoulli beam to that order. With q the drag per length and a spring k at
mid-span, compatibility of the mid deflection (5 q L^4 / (384 EI) of the simply supported
beam less R L^3 / (48 EI) of the reaction) with the spring's ``R / k`` gives

    R = (5/8 q L) / (1 + 48 EI / (k L^3))                 (Roark, table 8.1, cases 1e and 2e)

so a stiff spring reproduces the rigid support's 5/8 q L of the continuous beam on three
supports and a soft one the unsupported beam. With a contact gap g the spring acts only
beyond it: ``R = (d_0 - g) / (L^3 / (48 EI) + 1 / k)`` when the free deflection d_0 exceeds
g, else nothing.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

import riser_cli as riser

RHO_W = 1025.0
OD, ID = 0.5, 0.45
LENGTH = 20.0
SPEED = 1.0
E = 207e9
EI = E * math.pi / 64.0 * (OD**4 - ID**4)
#: drag per length of the uniform current, 1/2 rho Cd D U^2 with Cd = 1 [N/m]
Q = 0.5 * RHO_W * 1.0 * OD * SPEED**2
#: deflection of the simply supported beam at mid-span under q [m]
FREE_DEFLECTION = 5.0 * Q * LENGTH**4 / (384.0 * EI)

BEAM = {
    "name": "beam on an intermediate support",
    "environment": {
        "water_depth": LENGTH,
        "current": {"profile": {"type": "uniform", "surface_speed": SPEED}},
    },
    "riser": {
        "top_tension": 100.0,
        "sections": [
            {
                "name": "pipe",
                "length": LENGTH,
                "outer_diameter": OD,
                "inner_diameter": ID,
                # neutrally buoyant: the effective weight is zero, the tension constant
                "mass_per_length": RHO_W * math.pi / 4.0 * OD**2,
            }
        ],
    },
    "analyses": {"static": {"element_length": 0.25}},
}


def _static(**support):
    doc = copy.deepcopy(BEAM)
    if support:
        doc["riser"]["supports"] = [{"arc_length": LENGTH / 2.0, **support}]
    result = riser.run(riser.load_case(doc)).results["static"].first
    return result


def _elastic_reaction(k: float) -> float:
    return 0.625 * Q * LENGTH / (1.0 + 48.0 * EI / (k * LENGTH**3))


def test_the_unsupported_beam_is_the_simply_supported_closed_form():
    """Sanity of the set-up: mid deflection 5 q L^4 / (384 EI) within 1e-4 (the 2e-4 of
    T L^2 / EI shortens it by about a tenth of that)."""
    result = _static()
    mid = int(np.argmin(np.abs(result.arc_length - LENGTH / 2.0)))
    assert result.displacement_magnitude[mid] == pytest.approx(FREE_DEFLECTION, rel=1e-4)


@pytest.mark.parametrize(
    "k",
    [
        1e12,  # rigid: 5/8 q L of the continuous beam on three supports
        48.0 * EI / LENGTH**3,  # as stiff as the beam: half of it
        1.0,  # soft: the unsupported beam
    ],
)
def test_a_support_reaction_is_the_closed_form_of_the_beam_on_an_elastic_support(k):
    """Reaction within 1e-4 of the closed form (module docstring) plus 1e-6 q L (the soft
    spring's near-zero reaction); the tension's 2e-4 effect is shared by the beam's and the
    spring's deflection, so it moves R by less than 1e-4."""
    result = _static(lateral_stiffness=k)
    (reaction,) = result.supports
    assert reaction.force_magnitude == pytest.approx(
        _elastic_reaction(k), rel=1e-4, abs=1e-6 * Q * LENGTH
    )
    # the reaction pushes back against the current's drag (+x)
    assert reaction.force[0] <= 0.0
    assert reaction.displacement == pytest.approx(reaction.force_magnitude / k, rel=1e-9)


def test_the_summary_reports_each_support_reaction_in_kn():
    doc = copy.deepcopy(BEAM)
    doc["riser"]["supports"] = [{"arc_length": LENGTH / 2.0, "lateral_stiffness": 1e12}]
    summary = riser.run(riser.load_case(doc)).summary["analyses"]["static"]
    expected = 0.625 * Q * LENGTH / 1e3
    assert summary["support_1_reaction_kN"] == pytest.approx(expected, rel=1e-4)
    assert summary["max_support_reaction_kN"] == summary["support_1_reaction_kN"]
    # the kirk series has no point springs: it leaves itself out with the reason
    doc["analyses"]["static"]["methods"] = ["fe", "kirk"]
    run = riser.run(riser.load_case(doc))
    assert "skipped" in run.summary["analyses"]["static"]["kirk"]
    codes = [w.code for w in run.warnings]
    assert "method-outside-assumptions" in codes


@pytest.mark.parametrize("gap_fraction", [0.4, 1.5])
def test_a_gap_delays_the_contact(gap_fraction):
    """A stiff support with a gap g: reaction (d_0 - g) / (L^3 / (48 EI) + 1 / k) when the
    free deflection d_0 exceeds g (within 1e-4, as above), none and the free deflection when
    it does not (the contact iteration of the static fe)."""
    k = 1e9
    gap = gap_fraction * FREE_DEFLECTION
    result = _static(lateral_stiffness=k, gap=gap)
    (reaction,) = result.supports
    expected = max(0.0, FREE_DEFLECTION - gap) / (LENGTH**3 / (48.0 * EI) + 1.0 / k)
    assert reaction.force_magnitude == pytest.approx(expected, rel=1e-4, abs=1e-6 * Q * LENGTH)
    assert reaction.in_contact == (gap_fraction < 1.0)
    if gap_fraction < 1.0:
        assert reaction.displacement == pytest.approx(gap + expected / k, rel=1e-4)
    else:
        assert reaction.displacement == pytest.approx(FREE_DEFLECTION, rel=1e-4)


def test_a_rigid_mid_support_makes_the_fundamental_the_second_mode():
    """Natural frequencies of the pinned-pinned beam: a rigid support at mid-span leaves the
    antisymmetric modes, so the lowest frequency is the unsupported beam's second, the
    closed form ``w_n = (n pi / L)^2 sqrt(EI / m) sqrt(1 + T L^2 / (n^2 pi^2 EI))`` with n = 2
    (four times the fundamental of this near-untensioned beam; twice it for a string). Within
    1e-4: the fe's discretisation on 80 elements (the mesh of the test) is 1e-6 off."""
    doc = copy.deepcopy(BEAM)
    doc["analyses"] = {"natural_frequency": {"modes": 3, "elements": 80}}
    m = 2.0 * RHO_W * math.pi / 4.0 * OD**2  # the pipe's mass and its added mass (Ca = 1)
    t = doc["riser"]["top_tension"]

    def closed_form(n: int) -> float:
        w = (n * math.pi / LENGTH) ** 2 * math.sqrt(EI / m)
        return w * math.sqrt(1.0 + t * LENGTH**2 / (n**2 * math.pi**2 * EI)) / (2.0 * math.pi)

    free = riser.run(riser.load_case(copy.deepcopy(doc)))
    doc["riser"]["supports"] = [{"arc_length": LENGTH / 2.0, "lateral_stiffness": 1e14}]
    held = riser.run(riser.load_case(doc))
    f_free = free.results["natural_frequency"].result("fe").frequencies
    f_held = held.results["natural_frequency"].result("fe").frequencies
    assert f_free[0] == pytest.approx(closed_form(1), rel=1e-4)
    assert f_held[0] == pytest.approx(closed_form(2), rel=1e-4)
    assert f_held[0] == pytest.approx(f_free[1], rel=1e-6)
