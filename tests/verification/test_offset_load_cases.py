"""Near, far and cross offsets as one load-case set (issue 17), whose governing offset is known
by construction.

A vertical riser in a uniform current offset by the same 15 m three ways: far (with the
current) adds the offset's inclination to the current's at the sea bed, near takes it away,
cross adds it at right angles. The static beam is linear in the offset and the current
(pinned ends, tension independent of both), so the bottom angles obey superposition: with a
the offset's part and c the current's, far = a + c, near = |c - a|, cross = sqrt(a^2 + c^2),
hence cross^2 = (far^2 + near^2) / 2 for the bottom slopes (tan of the angles) whatever a and
c are, to the solver's precision (1e-6 asserted). The far offset governs the stress check.
"""

from __future__ import annotations

import copy
import math

import pytest

import riser_cli as riser

CASE = {
    "name": "offset set",
    "environment": {
        "water_depth": 300.0,
        "current": {"heading": 45.0, "profile": {"type": "uniform", "surface_speed": 1.2}},
    },
    "vessel": {"offsets": {"near": "5%", "far": "5%", "cross": "5%"}},
    "riser": {
        "top_tension": 1.2e6,
        "sections": [
            {
                "name": "pipe",
                "length": 300.0,
                "outer_diameter": 0.27,
                "inner_diameter": 0.23,
                "yield_strength": 448e6,
            }
        ],
    },
    "analyses": {"static": {"elements": 100}, "natural_frequency": {"modes": 3, "elements": 50}},
    "criteria": {"api_rp_2rd": {}},
}


@pytest.fixture(scope="module")
def run():
    return riser.run(copy.deepcopy(CASE))


def test_every_analysis_runs_once_per_offset_in_its_direction(run):
    analyses = run.summary["analyses"]
    assert [k for k in analyses if k.startswith("static")] == [
        "static_near",
        "static_far",
        "static_cross",
    ]
    # the natural frequencies do not depend on the offset: one run, under its own name
    assert [k for k in analyses if k.startswith("natural")] == ["natural_frequency"]
    offsets = analyses["load_cases"]
    assert {k: v["heading_deg"] for k, v in offsets.items()} == pytest.approx(
        {"near": 225.0, "far": 45.0, "cross": 135.0}
    )
    assert all(v["offset_m"] == pytest.approx(15.0) for v in offsets.values())
    # the static top carries each offset, along its heading
    for label, heading in (("near", 225.0), ("far", 45.0), ("cross", 135.0)):
        top = run.results[f"static_{label}"].first
        dx, dy = top.displacement[0]
        assert math.hypot(dx, dy) == pytest.approx(15.0, rel=1e-9)
        assert math.degrees(math.atan2(dy, dx)) % 360.0 == pytest.approx(heading)


def test_bottom_angles_superpose_and_far_governs(run):
    angle = {
        label: run.summary["analyses"][f"static_{label}"]["bottom_angle_deg"]
        for label in ("near", "far", "cross")
    }
    assert angle["far"] > angle["cross"] > angle["near"]
    slope = {label: math.tan(math.radians(a)) for label, a in angle.items()}
    assert slope["cross"] ** 2 == pytest.approx(
        (slope["far"] ** 2 + slope["near"] ** 2) / 2, rel=1e-6
    )
    check = run.summary["checks"]["api_rp_2rd"]
    assert check["governing_load_case"] == "far"
    assert check["governing_analysis"] == "static_far"


def test_the_report_shows_the_offsets_side_by_side(run, tmp_path):
    run.write(tmp_path)
    report = (tmp_path / "report.md").read_text()
    assert "Key figures per offset" in report and "Governing offset of each check" in report
    for label in ("near", "far", "cross"):
        assert (tmp_path / f"static_{label}.csv").exists()
    assert (tmp_path / "load_cases_bending_moment_max.png").exists()
