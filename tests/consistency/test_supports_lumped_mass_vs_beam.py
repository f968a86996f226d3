"""A riser with a stiff mid-depth support and a tapered stress joint: the lumped-mass statics
against the static beam (fe) of the project.

500 m of 10.75 in pipe (0.273 m, 20 mm wall) with a 20 m stress joint at the pinned bottom
tapering to 0.36 m / 40 mm, 2 MN top tension, a 1 m/s uniform current, and a support of
1e6 N/m at s = 250 m (the displacement there is a few cm, so the support carries about half
the drag of the span). Both models have the support as a horizontal spring at a node and the
taper's exact segment means. They differ in the discretisation (the lumped chain is second
order) and in the small geometric nonlinearity the lumped model keeps (angles below 1 deg).
Measured: the displacement at the support within 0.01 % and the deflection along the riser
within 0.2 % of the beam's largest deflection, the support reaction (k times the lumped
model's displacement) within 0.06 %; asserted with 2 % and 3 %.
"""

from __future__ import annotations

import numpy as np
import pytest

import riser_cli as riser
from riser_cli.model.analyses import LumpedMassSettings, MeshSettings
from riser_cli.solvers.lumped_mass import solve_lumped_mass

K = 1.0e6
CASE = {
    "name": "support and taper",
    "environment": {
        "water_depth": 500.0,
        "current": {"profile": {"type": "uniform", "surface_speed": 1.0}},
    },
    "riser": {
        "top_tension": 2.0e6,
        "supports": [{"elevation": -250.0, "lateral_stiffness": K}],
        "sections": [
            {"name": "pipe", "length": 480.0, "outer_diameter": 0.273, "wall_thickness": 0.020},
            {
                "name": "stress joint",
                "length": 20.0,
                "outer_diameter": 0.273,
                "wall_thickness": 0.020,
                "taper": {"outer_diameter": 0.36, "wall_thickness": 0.040},
            },
        ],
    },
    "analyses": {"static": {"element_length": 1.0}},
}


@pytest.fixture(scope="module")
def models():
    loaded = riser.load_case(CASE)
    beam = riser.run(loaded).results["static"].first
    lumped = solve_lumped_mass(
        loaded.case, LumpedMassSettings(mesh=MeshSettings(elements=250), duration=0.0)
    )
    return beam, lumped


def test_the_lumped_line_feels_the_support_as_the_beam_does(models):
    beam, lumped = models
    (reaction,) = beam.supports
    s = lumped.line.arc_length
    x = lumped.static.position[:, 0]
    at = int(np.argmin(np.abs(s - 250.0)))
    scale = float(beam.displacement_magnitude.max())
    assert x[at] == pytest.approx(reaction.displacement, abs=2e-2 * scale)
    assert K * abs(x[at]) == pytest.approx(reaction.force_magnitude, rel=3e-2)
    beam_x = np.interp(s, beam.arc_length, beam.displacement[:, 0])
    assert np.max(np.abs(x - beam_x)) < 2e-2 * scale
