"""Rainflow fatigue of the lumped-mass analysis against the time-domain beam analysis, and the
touch-down zone fatigue of a steel catenary riser (issue 17).

- Both apply: the API 2J riser (near-vertical, tensioned, ball joints) under harmonic surge
  of the vessel, drag off, so that both models are linear and the stress at every point
  around the wall is a sine. The lumped-mass line (hinges between straight segments, OTC 5531)
  and the time-domain Hermite beam are different discretisations of the same beam; the damage
  rate at the worst station agrees within 10 % (measured 1 %: the amplitudes within 0.3 %, the
  damage their cube to fifth power) and the worst station is the same to one element.
- The SCR pipeline: a 10 in SCR hung at 12 deg (``riser.top.angle``) under 2 m heave at 10 s
  and a fatigue block: the fatigue check names ``lumped_mass`` as governing, its summary gives
  ``min_fatigue_life_years``, and the shortest life lies in the touch-down zone (within 30 m
  of the static touch-down point, where the line's curvature changes most).
- Slow: the SCR's touch-down damage converges with the segment length of the touch-down zone
  (10, 5, 2.5 m: 4.61, 5.08, 5.22e-7 1/s, 10 % then 2.8 %, about second order; asserted
  5 % for 5 -> 2.5 m), the record length (statistics windows of 4, 8 and 20 heave periods:
  within 1 %; the loading is periodic, so each whole period adds the same damage; asserted
  2 %) and the time step (0.2, 0.1, 0.05 s: within 1.2 %; asserted 3 % for 0.1 -> 0.05 s).
"""

from __future__ import annotations

from dataclasses import replace

import pytest
import yaml

import riser_cli as riser
from riser_cli.case import resolve
from riser_cli.model.analyses import LumpedMassSettings, MeshSettings, TimeDomainSettings
from riser_cli.pipeline.assess_fatigue import lumped_mass_fatigue, time_domain_fatigue
from riser_cli.solvers.lumped_mass import solve_lumped_mass
from riser_cli.solvers.time_domain import solve_time_domain
from tests.conftest import CASES

PERIOD = 12.0
RAMP = 24.0
DURATION = RAMP + 8 * PERIOD
FATIGUE = {
    "sn_curve": "D",
    "environment": "air",
    "scf": 1.3,
    "design_life": 20,
    "design_fatigue_factor": 1,
}


@pytest.fixture(scope="module")
def api2j():
    doc = yaml.safe_load((CASES / "api2j-500-20-1.yaml").read_text())
    doc["environment"].pop("current")
    doc["environment"].pop("waves")
    doc["riser"]["sections"][0]["drag_coefficient"] = 0.0
    doc["vessel"]["motion"]["period"] = PERIOD
    doc["fatigue"] = dict(FATIGUE)
    return resolve(doc).case


def _worst(assessment):
    g = assessment.governing
    i = g.governing_index
    return float(g.damage_rate[i]), float(assessment.arc_length[i])


def test_lumped_mass_fatigue_matches_time_domain(api2j):
    """Worst-station damage rate within 10 % (measured 1 %), the same station to 3 m."""
    lm = LumpedMassSettings(
        mesh=MeshSettings(elements=60), duration=DURATION, time_step=0.05, ramp_duration=RAMP
    )
    lumped, _ = lumped_mass_fatigue(api2j, lm, solve_lumped_mass(api2j, lm, stress_histories=True))
    td = TimeDomainSettings(
        mesh=MeshSettings(elements=60),
        duration=DURATION,
        time_step=0.05,
        ramp_duration=RAMP,
        history_every_station=True,
    )
    beam, _ = time_domain_fatigue(api2j, td, solve_time_domain(api2j, td))
    assert lumped is not None and beam is not None
    d_lm, s_lm = _worst(lumped)
    d_td, s_td = _worst(beam)
    assert d_lm == pytest.approx(d_td, rel=0.10)
    assert s_lm == pytest.approx(s_td, abs=3.0)


SCR = """
name: SCR touch-down fatigue
environment:
  water_depth: 1000
  seabed: {stiffness: 1.0e5, damping: 5000, friction: 0.0}
vessel:
  motion: {type: harmonic, period: 10.0, heave: {amplitude: 2.0, phase: 0}}
riser:
  top: {elevation: -20, connection: flex_joint, rotational_stiffness: 2.0e4, angle: 12}
  contents_density: 800
  sections:
    - {name: pipe, length: 2200, outer_diameter: 0.2731, wall_thickness: 0.0191,
       youngs_modulus: 2.07e11, density: 7850, drag_coefficient: 1.0,
       added_mass_coefficient: 1.0}
fatigue: {sn_curve: E, environment: seawater_cp, scf: 1.2}
analyses:
  lumped_mass:
    element_length: 40
    refine: [{from: 1050, to: 1450, element_length: 5}]
    duration: 60
    time_step: 0.1
    ramp_duration: 20
"""


def _scr(**lumped):
    doc = yaml.safe_load(SCR)
    doc["analyses"]["lumped_mass"].update(lumped)
    return resolve(doc)


def test_scr_touchdown_fatigue_in_the_check():
    """The fatigue check governed by lumped_mass, its shortest life at the touch-down zone."""
    summary = riser.run(_scr()).summary
    check = summary["checks"]["fatigue"]
    assert check["governing_analysis"] == "lumped_mass"
    lm = summary["analyses"]["lumped_mass"]
    assert lm["min_fatigue_life_years"] == pytest.approx(check["min_fatigue_life_yr"])
    assert abs(check["governing_arc_length_m"] - lm["touchdown_arc_length_m"]) < 30.0


def _touchdown_damage(loaded, **settings):
    case = loaded.case
    base = case.analyses.get("lumped_mass")
    lm = replace(base, **settings)
    assessment, _ = lumped_mass_fatigue(
        case, lm, solve_lumped_mass(case, lm, stress_histories=True)
    )
    return _worst(assessment)


@pytest.mark.slow
def test_scr_touchdown_fatigue_converges():
    """Segment length 5 -> 2.5 m within 5 %, record 4 -> 8 periods within 2 %, time step
    0.1 -> 0.05 s within 3 % (module docstring)."""
    loaded = _scr()
    base, _ = _touchdown_damage(loaded)
    fine_mesh = _scr(refine=[{"from": 1050, "to": 1450, "element_length": 2.5}])
    fine, _ = _touchdown_damage(fine_mesh)
    assert fine == pytest.approx(base, rel=0.05)
    longer, _ = _touchdown_damage(loaded, duration=100.0)
    assert longer == pytest.approx(base, rel=0.02)
    finer_step, _ = _touchdown_damage(loaded, time_step=0.05)
    assert finer_step == pytest.approx(base, rel=0.03)
