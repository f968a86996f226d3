"""A rigid lateral support in the dynamic beam analyses: a 100 m neutrally buoyant pipe,
pinned at both ends, its top surged harmonically by 1 m (period 10 s), with a support of
1e10 N/m at mid-depth. The support node must stay put in the frequency domain and in the
time domain with both spatial models (the finite-element beam and the finite-difference
chain each take the spring at the node), while the top moves 1 m: measured 1.1e-6 m at
mid-depth in all three (asserted below 1e-3 m). Without the support the same node moves
0.87-0.90 m (the riser's first mode is near the 10 s period; asserted above 0.3 m)."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

import riser_cli as riser

RHO_W, OD = 1025.0, 0.5
CASE = {
    "name": "surged pipe with a mid support",
    "environment": {"water_depth": 100.0},
    "vessel": {"motion": {"type": "harmonic", "period": 10.0, "surge": {"amplitude": 1.0}}},
    "riser": {
        "top_tension": 2.0e5,
        "supports": [{"arc_length": 50.0, "lateral_stiffness": 1.0e10}],
        "sections": [
            {
                "name": "pipe",
                "length": 100.0,
                "outer_diameter": OD,
                "inner_diameter": 0.45,
                "mass_per_length": RHO_W * math.pi / 4.0 * OD**2,
            }
        ],
    },
    "analyses": {
        "frequency_domain": {"elements": 100},
        "time_domain": {"elements": 100, "duration": 60.0},
    },
}


def _mid_amplitudes(doc: dict) -> tuple[float, float]:
    run = riser.run(riser.load_case(doc))
    fd = run.results["frequency_domain"].methods[0]
    td = run.results["time_domain"]
    nodes = td.line.mesh.nodes
    mid = int(np.argmin(np.abs(nodes - 50.0)))
    envelope = td.envelopes["displacement_x"]
    swing = 0.5 * float(np.asarray(envelope.maximum)[mid] - np.asarray(envelope.minimum)[mid])
    return float(np.abs(fd.displacement[mid]).max()), swing


@pytest.mark.parametrize("spatial", ["finite_element", "finite_difference"])
def test_a_rigid_support_holds_its_node_in_the_dynamic_analyses(spatial):
    doc = copy.deepcopy(CASE)
    doc["analyses"]["time_domain"]["spatial"] = spatial
    frequency_domain, time_domain = _mid_amplitudes(doc)
    assert frequency_domain < 1e-3
    assert time_domain < 1e-3
    free = copy.deepcopy(doc)
    del free["riser"]["supports"]
    free_fd, free_td = _mid_amplitudes(free)
    assert free_fd > 0.3 and free_td > 0.3


def test_the_kirk_modal_method_leaves_itself_out_with_supports():
    doc = copy.deepcopy(CASE)
    doc["analyses"] = {"frequency_domain": {"elements": 100, "methods": ["fe", "kirk"]}}
    run = riser.run(riser.load_case(doc))
    assert "kirk" in run.results["frequency_domain"].skipped
    assert "skipped" in run.summary["analyses"]["frequency_domain"]["kirk"]
