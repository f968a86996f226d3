"""Case keys of the hang-off angle (``riser.top.angle``, ``azimuth``) and the per-section S-N
curve (``sections[i].sn_curve``): what the case layer resolves, and the inputs it refuses at
their YAML path."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
import yaml

from riser_cli.case import load_case_text, resolve
from riser_cli.case.errors import CaseError
from riser_cli.checks.fatigue import SeaStateHistories, fatigue_from_histories
from riser_cli.model.criteria import FatigueSettings

SCR = yaml.safe_load(
    """
name: SCR keys
environment: {water_depth: 1000}
riser:
  top: {elevation: -20, connection: flex_joint, rotational_stiffness: 2.0e4, angle: 12}
  sections:
    - {name: pipe, length: 2200, outer_diameter: 0.2731, wall_thickness: 0.0191,
       youngs_modulus: 2.07e11, density: 7850, drag_coefficient: 1.0,
       added_mass_coefficient: 1.0}
analyses:
  lumped_mass: {element_length: 50, duration: 0}
"""
)


def _doc(**top):
    doc = copy.deepcopy(SCR)
    doc["riser"]["top"].update(top)
    return doc


def _problem_paths(doc) -> list[tuple]:
    with pytest.raises(CaseError) as info:
        resolve(doc)
    return [tuple(p.path) for p in info.value.problems]


def test_angle_resolves_anchor_tension_and_radians():
    loaded = resolve(_doc())
    riser = loaded.case.riser
    assert riser.top.angle == pytest.approx(math.radians(12.0))
    assert riser.top.position == (0.0, 0.0, -20.0)
    x, y, z = riser.bottom.position
    assert (y, z) == (0.0, -1000.0) and 1000.0 < x < 2200.0
    assert riser.top_tension > 0.0
    # the resolved case restates position and tension, and loads again to the same case
    again = resolve(copy.deepcopy(loaded.resolved))
    assert again.case_hash == loaded.case_hash


def test_azimuth_turns_the_anchor_about_the_hang_off():
    straight = resolve(_doc()).case.riser.bottom.position
    turned = resolve(_doc(azimuth=90, position=[5.0, 2.0, -20.0])).case.riser.bottom.position
    assert turned[0] == pytest.approx(5.0, abs=1e-9)
    assert turned[1] - 2.0 == pytest.approx(straight[0], rel=1e-12)


def test_angle_with_a_different_top_tension_is_refused():
    doc = _doc()
    doc["riser"]["top_tension"] = 2.0e6
    assert _problem_paths(doc) == [("riser", "top_tension")]


def test_angle_with_a_different_bottom_position_is_refused():
    doc = _doc()
    doc["riser"]["bottom"] = {"position": [1500.0, 0.0, -1000.0]}
    assert _problem_paths(doc) == [("riser", "bottom", "position")]


@pytest.mark.parametrize(
    "change, path",
    [
        (lambda d: d["riser"].update(bottom={"connection": "pinned", "angle": 5}), "bottom"),
        (lambda d: d["riser"]["top"].pop("angle") and d["riser"]["top"].update(azimuth=10), "top"),
        (lambda d: d["riser"].update(bottom={"connection": "free"}), "top"),
        (lambda d: d["riser"].update(bottom={"elevation": -900}), "bottom"),
        (
            lambda d: d["riser"].update(
                attachments=[{"type": "clump", "arc_length": 100, "mass": 1000}]
            ),
            "top",
        ),
    ],
    ids=["angle-at-bottom", "azimuth-alone", "free-bottom", "bottom-off-bed", "attachments"],
)
def test_inputs_that_do_not_make_a_catenary_are_refused(change, path):
    doc = _doc()
    change(doc)
    paths = _problem_paths(doc)
    assert any(p[:2] == ("riser", path) for p in paths), paths


def test_line_too_short_for_the_angle_is_refused_at_the_angle():
    doc = _doc(angle=60)
    doc["riser"]["sections"][0]["length"] = 1100
    with pytest.raises(CaseError) as info:
        load_case_text(yaml.safe_dump(doc), "scr.yaml")
    problem = info.value.problems[0]
    assert tuple(problem.path) == ("riser", "top", "angle")
    assert "too short" in problem.message and problem.line is not None


def test_section_sn_curve_reaches_the_model_and_the_damage():
    """A station on curve E in a mixed call has the damage of an all-E call, and one on the
    settings' curve (F1) that of an all-F1 call: each station on its own curve."""
    doc = _doc()
    doc["riser"]["sections"][0]["sn_curve"] = "E"
    assert resolve(doc).case.riser.sections[0].sn_curve == "E"

    t = np.linspace(0.0, 100.0, 1001)
    wall = 1e6 + 2e5 * np.sin(2 * np.pi * t / 10.0)
    moment = 5e4 * np.sin(2 * np.pi * t / 10.0 + 0.3)
    two = np.stack([wall, wall], axis=1)
    state = SeaStateHistories(2.0, 10.0, 1.0, two, np.stack([moment, moment], 1), 0 * two, 100.0)
    args = (0.02, 1e-4, 0.27, 0.02)
    settings = FatigueSettings(sn_curve="F1")
    mixed = fatigue_from_histories(settings, [state], *args, sn_curves=["E", None])
    all_e = fatigue_from_histories(settings, [state], *args, sn_curves=["E", "E"])
    all_f1 = fatigue_from_histories(settings, [state], *args)
    assert mixed.damage_per_year[0] == pytest.approx(all_e.damage_per_year[0], rel=1e-12)
    assert mixed.damage_per_year[1] == pytest.approx(all_f1.damage_per_year[1], rel=1e-12)
    # E is the better detail class: less damage for the same stresses
    assert mixed.damage_per_year[0] < mixed.damage_per_year[1]
