"""Von Mises stress of a pressurised riser: the time domain's per-step kernel (outer fibre) with
its inner-fibre maximum after the run, against the static analysis' stresses at both
fibres."""

from __future__ import annotations

import numpy as np
import pytest

from riser_cli.case.loader import load_case_text
from riser_cli.pipeline.analyses import ANALYSES

CASE = """
name: pressurised riser in a steady current
environment: {water_depth: 300, current: {profile: {type: uniform, surface_speed: 0.5}}}
riser:
  top_tension: 1.5e6
  contents_density: 800
  internal_pressure: 60 MPa
  sections:
    - {length: 300, outer_diameter: 0.273, wall_thickness: 0.02, yield_strength: 552 MPa}
analyses:
  static: {elements: 60}
  time_domain: {elements: 60, duration: 20, time_step: 0.1}
"""


@pytest.fixture(scope="module")
def solved():
    case = load_case_text(CASE).case
    return {
        name: ANALYSES[name].solve(case, case.analyses.get(name), None)
        for name in ("static", "time_domain")
    }


def test_the_inner_fibre_governs_and_the_time_domain_finds_it(solved):
    """60 MPa in a 10.75 in x 20 mm pipe with little bending: the inner fibre's hoop stress
    (Lame) governs the von Mises stress by a third; the time domain, started from the static
    state in a steady current (no waves), keeps that state, so its largest von Mises stress is
    the static one at every node, inner fibre included (2e-4: the small transient of the
    start; the outer fibre alone would be 25 % low)."""
    static = solved["static"].first.stresses
    assert np.all(static.von_mises_inner > 1.2 * static.von_mises_outer)
    vm_td = solved["time_domain"].envelopes["von_mises_stress"].maximum
    np.testing.assert_allclose(vm_td, static.von_mises, rtol=2e-4)
