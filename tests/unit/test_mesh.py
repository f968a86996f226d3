"""The shared mesh: section boundaries, MWL, target lengths, element counts."""

from __future__ import annotations

import numpy as np
import pytest

from riser_cli.case import resolve
from riser_cli.model.analyses import MeshSettings
from riser_cli.physics.mesh import MAX_ELEMENTS, MeshTooLargeError, build_mesh, element_count


def _riser(minimal, lengths=(30.0, 50.0, 20.0), top=0.0):
    minimal["riser"]["top"] = {"elevation": top}
    minimal["riser"]["sections"] = [
        {"length": length, "outer_diameter": 0.5, "inner_diameter": 0.4} for length in lengths
    ]
    minimal["environment"]["water_depth"] = sum(lengths) - top
    return resolve(minimal).case.riser


def test_nodes_on_section_boundaries(minimal):
    riser = _riser(minimal)
    mesh = build_mesh(riser, MeshSettings(elements=17))
    for end in riser.section_ends:
        assert np.min(np.abs(mesh.nodes - end)) < 1e-12
    assert mesh.n_elements == 17
    assert set(mesh.element_section) == {0, 1, 2}


def test_element_length_target(minimal):
    riser = _riser(minimal)
    mesh = build_mesh(riser, MeshSettings(element_length=7.0))
    assert mesh.element_lengths.max() <= 7.0 + 1e-12
    assert mesh.n_elements == 5 + 8 + 3  # ceil(30/7), ceil(50/7), ceil(20/7)


def test_mwl_is_a_node(minimal):
    riser = _riser(minimal, lengths=(25.0, 75.0), top=12.0)
    mesh = build_mesh(riser, MeshSettings(elements=10))
    assert np.min(np.abs(mesh.nodes - 12.0)) < 1e-12


def test_count_allocation_proportional(minimal):
    riser = _riser(minimal)
    counts = element_count(riser, MeshSettings(elements=100), 10)
    assert counts == [30, 50, 20]


def test_too_large_refused(minimal):
    riser = _riser(minimal)
    with pytest.raises(MeshTooLargeError):
        element_count(riser, MeshSettings(element_length=1e-6), 10)
    with pytest.raises(MeshTooLargeError):
        element_count(riser, MeshSettings(elements=MAX_ELEMENTS + 1), 10)


# ------------------------------------------------------------------ graded meshes (refine)


def _graded(h_zone, growth, base, zones):
    from riser_cli.model.analyses import MeshRefinement

    return MeshSettings(
        element_length=base,
        refinements=tuple(MeshRefinement(a, b, h_zone) for a, b in zones),
        growth=growth,
    )


def test_graded_mesh_sizes_follow_the_field(minimal):
    """A 1000 m riser refined to 0.5 m over its top 10 m, growth 1.4, base 50 m: inside the
    stretch every element is at most 0.5 m (the count rounds up), away from it neighbouring
    elements differ by at most the growth ratio (1 % allowance for the rounding of each
    interval's count), no element exceeds the base length, and the nodes still fall on the
    section ends and MWL."""
    minimal["riser"]["top_tension"] = 5.0e6
    riser = _riser(minimal, lengths=(300.0, 700.0), top=5.0)
    mesh = build_mesh(riser, _graded(0.5, 1.4, 50.0, [(0.0, 10.0)]))
    lengths = mesh.element_lengths
    inside = mesh.nodes[1:] <= 10.0 + 1e-9
    assert lengths[inside].max() <= 0.5 + 1e-9
    ratio = lengths[1:] / lengths[:-1]
    assert ratio.max() <= 1.4 * 1.01 and ratio.min() >= 1 / (1.4 * 1.01)
    assert lengths.max() <= 50.0 + 1e-9
    for end in list(riser.section_ends) + [5.0]:
        assert np.min(np.abs(mesh.nodes - end)) < 1e-9
    # far cheaper than the fine mesh everywhere: 20 elements in the stretch, then ~ln(100)/ln(1.4)
    # growing ones and 50 m elements
    assert mesh.n_elements < 60


def test_graded_count_is_the_integral_of_the_field(minimal):
    """One section, a zone in the middle: the count is ceil(integral ds / h) with the exact
    integral of the piecewise-linear field h = min(h0, hz + ln(g) d) (by hand: zone L_z / h_z,
    plus on each side ln(h0 / h_z) / ln(g) + (the rest) / h0)."""
    import math

    minimal["riser"]["top_tension"] = 5.0e6
    riser = _riser(minimal, lengths=(1000.0,), top=0.0)
    h0, hz, g = 40.0, 1.0, 1.5
    mesh = build_mesh(riser, _graded(hz, g, h0, [(400.0, 420.0)]))
    ramp = (h0 - hz) / math.log(g)  # length over which h grows from hz to h0
    side_integral = math.log(h0 / hz) / math.log(g)
    expected = 20.0 / hz + 2 * side_integral + (1000.0 - 20.0 - 2 * ramp) / h0
    assert mesh.n_elements == math.ceil(expected - 1e-9)


def test_ungraded_mesh_unchanged(minimal):
    """Without refinements the mesh is the uniform one of before (same nodes bit for bit)."""
    riser = _riser(minimal)
    a = build_mesh(riser, MeshSettings(element_length=7.0))
    b = build_mesh(riser, MeshSettings(element_length=7.0, refinements=(), growth=2.0))
    assert np.array_equal(a.nodes, b.nodes)


def test_graded_mesh_from_the_case_file(minimal):
    """`refine` and `growth` in a case (with unit strings) build the graded mesh."""
    minimal["analyses"] = {
        "frequency_domain": {
            "element_length": "20 m",
            "refine": [{"from": 0, "to": "10 ft", "element_length": "1 ft"}],
            "growth": 1.5,
        }
    }
    case = resolve(minimal).case
    settings = case.analyses.get("frequency_domain").mesh
    assert settings.refinements[0].end == pytest.approx(3.048)
    assert settings.refinements[0].element_length == pytest.approx(0.3048)
    mesh = build_mesh(case.riser, settings)
    assert mesh.element_lengths[0] <= 0.3048 + 1e-12
