"""Tensioner stroke and TLP set-down (issue 17) against hand calculations and between methods.

- TLP set-down: l - sqrt(l^2 - x^2) against a hand number, and the static hang-off point of a
  line given by end positions lowered by it (lumped-mass statics).
- The mean stroke of a vertical riser under an offset against the hand calculation of a taut
  string: its top sinks by the shortening of its vertical projection, 1/2 integral (H / T)^2
  ds with the horizontal tension H = X / integral ds / T, and a linear tensioner's tension
  change -k h stretches it back by C dT (C = L / EA).
- The heave-only dynamic stroke of the time domain against the frequency domain on one case,
  and the dynamic set-down of a TLP surging about its offset (exact in the time domain,
  linearised in the frequency domain).
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

import riser_cli as riser
from riser_cli.physics.stroke import projection_shortening, tlp_set_down

G, RHO = 9.80665, 1025.0
DEPTH, LENGTH = 300.0, 300.0
OD, ID = 0.27, 0.23
MASS = 120.0  # kg/m
EA = 5.0e8  # N, a soft axial stiffness so that the stretch matters
TOP_TENSION = 1.2e6

VERTICAL = {
    "name": "vertical riser",
    "environment": {"water_depth": DEPTH},
    "vessel": {"offset": 15.0, "tensioner": {"stroke_limit": 3.0}},
    "riser": {
        "top_tension": TOP_TENSION,
        "sections": [
            {
                "name": "pipe",
                "length": LENGTH,
                "outer_diameter": OD,
                "inner_diameter": ID,
                "mass_per_length": MASS,
                "axial_stiffness": EA,
                # a taut string: the bending boundary layers sqrt(EI / T) ~ 3 cm are negligible
                "bending_stiffness": 1.0e3,
            }
        ],
    },
}


def _vertical(**vessel) -> dict:
    doc = copy.deepcopy(VERTICAL)
    doc["vessel"].update(vessel)
    return doc


def test_tlp_set_down_against_a_hand_number():
    """l = 1000 m, x = 50 m: 1000 - sqrt(997 500) = 1.25078 m (x^2 / 2l = 1.25 m)."""
    assert tlp_set_down(1000.0, 50.0) == pytest.approx(1.2507822, abs=1e-6)
    assert tlp_set_down(1000.0, -50.0) == tlp_set_down(1000.0, 50.0)
    assert tlp_set_down(1000.0, 0.0) == 0.0
    with pytest.raises(ValueError):
        tlp_set_down(100.0, 100.0)


def test_projection_shortening_of_a_straight_inclined_line():
    """A straight line at angle a over length L shortens by L (1 - cos a)."""
    s = np.linspace(0.0, 200.0, 11)
    slope = np.full(s.size, math.tan(0.2))
    assert projection_shortening(s, slope) == pytest.approx(200.0 * (1.0 - math.cos(0.2)))


def _hand_stroke(offset: float, stiffness: float) -> tuple[float, float]:
    """(projection shortening, stroke) of the taut string: T(s) = T_top - w s, x' = H / T."""
    w = G * (MASS - RHO * math.pi / 4.0 * OD**2)
    s = np.linspace(0.0, LENGTH, 20001)
    tension = TOP_TENSION - w * s
    flexibility = np.trapezoid(1.0 / tension, s)
    h_force = offset / flexibility
    shortening = float(np.trapezoid(0.5 * (h_force / tension) ** 2, s))
    # top motion relative to the vessel: h = -shortening + C dT, with dT = -k h
    compliance = LENGTH / EA
    h, _ = np.linalg.solve(np.array([[1.0, -compliance], [stiffness, 1.0]]), [-shortening, 0.0])
    return shortening, float(h)


@pytest.mark.parametrize("stiffness", [0.0, 2.0e6])
def test_mean_stroke_of_a_vertical_riser_under_an_offset_against_the_hand_calculation(stiffness):
    """The mean stroke (frequency domain, harmonic heave) of a 300 m taut riser offset by 15 m,
    constant tension and a linear tensioner (f k C = 1.2, so the stretch gives back more than
    half of the stroke), against the string hand calculation within 1 % (the beam's bending
    stiffness and the mesh of 100 elements)."""
    tensioner = {"stroke_limit": 3.0}
    if stiffness:
        tensioner.update(type="linear", stiffness=stiffness)
    doc = _vertical(
        tensioner=tensioner,
        motion={"type": "harmonic", "period": 12.0, "heave": {"amplitude": 0.5}},
    )
    doc["analyses"] = {"frequency_domain": {"elements": 100}}
    summary = riser.run(doc).summary
    shortening, stroke = _hand_stroke(15.0, stiffness)
    assert shortening == pytest.approx(15.0**2 / (2 * LENGTH), rel=0.1)  # about x^2 / 2L
    fd = summary["analyses"]["frequency_domain"]
    assert fd["mean_stroke_m"] == pytest.approx(stroke, rel=0.01)
    # the heave adds its amplitude, reduced by the same stretch factor, each way
    gain = stroke / -shortening
    assert fd["max_stroke_down_m"] == pytest.approx(-stroke + 0.5 * gain, rel=0.01)
    assert fd["max_stroke_up_m"] == pytest.approx(max(stroke + 0.5 * gain, 0.0), abs=1e-3)
    check = summary["checks"]["tensioner_stroke"]
    assert check["status"] == "pass"
    assert check["max_utilisation"] == pytest.approx(fd["max_stroke_down_m"] / 3.0, rel=1e-9)


def test_tlp_set_down_adds_to_the_mean_stroke():
    """A TLP (tendons 280 m) at 15 m offset sets down by l - sqrt(l^2 - x^2) = 0.4021 m: the
    vessel sinks, so the riser rises relative to it by that much more (constant tension)."""
    motion = {"type": "harmonic", "period": 12.0, "heave": {"amplitude": 0.5}}
    analyses = {"frequency_domain": {"elements": 60}}
    plain = riser.run({**_vertical(motion=motion), "analyses": analyses}).summary
    tlp = riser.run(
        {**_vertical(motion=motion, tlp={"tendon_length": 280.0}), "analyses": analyses}
    ).summary
    set_down = 280.0 - math.sqrt(280.0**2 - 15.0**2)
    assert set_down == pytest.approx(0.40207, abs=1e-5)
    a, b = plain["analyses"]["frequency_domain"], tlp["analyses"]["frequency_domain"]
    assert b["set_down_m"] == pytest.approx(set_down, rel=1e-12)
    assert b["mean_stroke_m"] - a["mean_stroke_m"] == pytest.approx(set_down, rel=1e-9)


CATENARY = {
    "name": "catenary from a TLP",
    "environment": {"water_depth": 200.0},
    "vessel": {"offset": 12.0, "tlp": {"tendon_length": 180.0}},
    "riser": {
        "top": {"position": [0.0, 0.0, 0.0]},
        "bottom": {"position": [-250.0, 0.0, -200.0]},
        "sections": [
            {
                "name": "line",
                "length": 380.0,
                "outer_diameter": 0.25,
                "inner_diameter": 0.20,
            }
        ],
    },
    "analyses": {"lumped_mass": {"segments": 38, "duration": 0}},
}


def test_tlp_set_down_lowers_the_static_hang_off_point():
    """The lumped-mass statics of a line hung off a TLP at 12 m offset: the hang-off point is
    at x = 12 m and z = -(180 - sqrt(180^2 - 12^2)) = -0.4004 m (to 1e-6 m, the statics'
    tolerance)."""
    run = riser.run(copy.deepcopy(CATENARY))
    top = run.results["lumped_mass"].static.position[0]
    assert top[0] == pytest.approx(12.0, abs=1e-6)
    assert top[2] == pytest.approx(-tlp_set_down(180.0, 12.0), abs=1e-6)
    assert tlp_set_down(180.0, 12.0) == pytest.approx(0.40045, abs=1e-5)


def test_heave_only_stroke_time_domain_against_frequency_domain():
    """A heave of 1.2 m amplitude and nothing else, a linear tensioner: the time domain's
    extremes over the window and the frequency domain's amplitude agree within 0.5 % (time
    steps of T/100 sample the crest), and both are the heave times 1 / (1 + k C)."""
    tensioner = {"type": "linear", "stiffness": 1.0e6, "stroke_limit": {"up": 2.0, "down": 2.0}}
    doc = _vertical(
        offset=0.0,
        tensioner=tensioner,
        motion={"type": "harmonic", "period": 10.0, "heave": {"amplitude": 1.2}},
    )
    doc["analyses"] = {
        "frequency_domain": {"elements": 30},
        "time_domain": {"elements": 30, "duration": 60.0, "time_step": 0.1},
    }
    summary = riser.run(doc).summary
    fd, td = summary["analyses"]["frequency_domain"], summary["analyses"]["time_domain"]
    gain = 1.0 / (1.0 + 1.0e6 * LENGTH / EA)
    assert fd["max_stroke_up_m"] == pytest.approx(1.2 * gain, rel=1e-9)
    assert fd["max_stroke_down_m"] == pytest.approx(1.2 * gain, rel=1e-9)
    assert abs(fd["mean_stroke_m"]) < 1e-12
    for key in ("max_stroke_up_m", "max_stroke_down_m"):
        assert td[key] == pytest.approx(fd[key], rel=0.005)
    assert summary["checks"]["tensioner_stroke"]["status"] == "pass"


def test_a_tlp_surging_about_its_offset_sets_down_in_both_dynamic_analyses():
    """A TLP (tendons 200 m) at 20 m offset surging 6 m along it, no heave: the time domain
    follows the set-down exactly, its stroke range sd(26) - sd(14) = 1.20660 m (within 0.2 %:
    the crest sampled at T/100); the frequency domain linearises it, 2 a x / sqrt(l^2 - x^2)
    = 1.20605 m (exact); the two agree within 0.2 %."""
    doc = _vertical(
        offset=20.0,
        tlp={"tendon_length": 200.0},
        motion={"type": "harmonic", "period": 10.0, "surge": {"amplitude": 6.0}},
    )
    doc["analyses"] = {
        "frequency_domain": {"elements": 30},
        "time_domain": {"elements": 30, "duration": 60.0, "time_step": 0.1},
    }
    summary = riser.run(doc).summary
    fd, td = summary["analyses"]["frequency_domain"], summary["analyses"]["time_domain"]
    exact = tlp_set_down(200.0, 26.0) - tlp_set_down(200.0, 14.0)
    linear = 2.0 * 6.0 * 20.0 / math.sqrt(200.0**2 - 20.0**2)
    assert exact == pytest.approx(1.20660, abs=1e-5)
    assert linear == pytest.approx(1.20605, abs=1e-5)
    # the range is up + down while the extremes straddle the neutral position: check that
    for run in (fd, td):
        assert run["max_stroke_up_m"] > 0 and run["max_stroke_down_m"] > 0
    fd_range = fd["max_stroke_up_m"] + fd["max_stroke_down_m"]
    td_range = td["max_stroke_up_m"] + td["max_stroke_down_m"]
    assert fd_range == pytest.approx(linear, rel=1e-9)
    assert td_range == pytest.approx(exact, rel=2e-3)
    assert td_range == pytest.approx(fd_range, rel=2e-3)


@pytest.mark.parametrize("stiffness", [0.0, 2.0e6])
def test_a_hot_pressurised_riser_grows_into_the_tensioner_stroke(stiffness):
    """The riser's free growth from 60 K of heating and 20 MPa at the top, delta = alpha dT L +
    (1 - 2 nu) p A_i L / EA (hand calculation), rises through the tensioner: the mean stroke
    gains delta / (1 + f k C) against the same riser cold and unpressurised (no offset, so no
    projection shortening whose change with the tension would mix in; relative 1e-6), and a
    linear tensioner's
    restraint changes the effective tension by -k_s delta with k_s = 1 / (C + 1 / k)."""
    tensioner = {"stroke_limit": 3.0}
    if stiffness:
        tensioner.update(type="linear", stiffness=stiffness)
    cold = _vertical(tensioner=tensioner, motion={"type": "harmonic", "period": 12.0})
    cold["analyses"] = {"frequency_domain": {"elements": 100}}
    cold["vessel"]["offset"] = 0.0
    hot = copy.deepcopy(cold)
    hot["environment"]["sea_temperature"] = "4 degC"
    hot["riser"].update(contents_temperature="64 degC", internal_pressure="20 MPa")
    a_i = math.pi / 4 * ID**2
    growth = 1.17e-5 * 60.0 * LENGTH + (1 - 2 * 0.3) * 20e6 * a_i * LENGTH / EA
    compliance = LENGTH / EA
    gain = 1.0 / (1.0 + stiffness * compliance)
    mean = {
        name: riser.run(doc).summary["analyses"]["frequency_domain"]["mean_stroke_m"]
        for name, doc in (("cold", cold), ("hot", hot))
    }
    assert mean["hot"] - mean["cold"] == pytest.approx(gain * growth, rel=1e-6)
    if stiffness:
        k_s = 1.0 / (compliance + 1.0 / stiffness)
        top = {
            name: riser.run({**doc, "analyses": {"properties": {}}}).summary["analyses"][
                "properties"
            ]["top_effective_tension_kN"]
            for name, doc in (("cold", cold), ("hot", hot))
        }
        assert (top["hot"] - top["cold"]) * 1e3 == pytest.approx(-k_s * growth, rel=1e-6)
