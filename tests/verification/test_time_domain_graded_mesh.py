"""A graded mesh in the time domain: fine elements in the wave zone, the base length below.

The beam elements' nodal moment (element-end curvatures averaged) converges slowly just below
MWL, where linear waves put a load jump and the largest moment of the mining riser
(docs/time_domain.md, "A caution"): at the paper's 2.5 m elements the wave-zone bending stress
is about 6 % high. Refining only the top 30 m (`refine`, elements growing back to the base
length by `growth` 1.3 per element) must give the answer of the uniformly fine mesh: the same
elements where the moment peaks, and below them a riser whose response is quasi-static and
smooth. Tolerance 0.1 % (measured 1e-5 over 120 s: the remaining difference is the coarse deep
mesh's effect on the top's dynamics); at a third of the cost.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from riser_cli.case import load_case
from riser_cli.model.analyses import MeshRefinement, MeshSettings
from riser_cli.solvers.time_domain import refined_mesh, solve_time_domain
from tests.conftest import CASES


def _wave_zone_stress(mesh):
    case = load_case(CASES / "mining-riser-5000m.yaml").case
    settings = dataclasses.replace(case.analyses.get("time_domain"), mesh=mesh, duration=120.0)
    result = solve_time_domain(case, settings)
    nodes = result.line.mesh.nodes
    stress = result.envelopes["bending_stress"].maximum
    zone = nodes < 30.0
    return nodes.size - 1, float(stress[zone].max())


# a mesh convergence study (11 s): in the slow run, with the other convergence studies
@pytest.mark.slow
def test_refined_wave_zone_gives_the_fine_mesh_answer():
    """Mining riser in its JONSWAP sea and current, 120 s: 2.5 m elements refined to 0.625 m
    over the top 30 m against 0.625 m everywhere (module docstring); uniform 2.5 m elements are
    4 % to 9 % high (measured 6.2 % over 200 s)."""
    graded_n, graded = _wave_zone_stress(
        MeshSettings(element_length=2.5, refinements=(MeshRefinement(0.0, 30.0, 0.625),))
    )
    fine_n, fine = _wave_zone_stress(MeshSettings(element_length=0.625))
    coarse_n, coarse = _wave_zone_stress(MeshSettings(element_length=2.5))
    assert graded_n < 2100 < fine_n == 8000 and coarse_n == 2000
    assert graded == pytest.approx(fine, rel=1e-3)
    assert 1.04 < coarse / fine < 1.09


def test_convergence_study_halves_the_refined_lengths_too():
    """The convergence study's finer mesh halves the base and every refined element length."""
    mesh = MeshSettings(element_length=2.5, refinements=(MeshRefinement(0.0, 30.0, 0.625),))
    case = load_case(CASES / "mining-riser-5000m.yaml").case
    finer = refined_mesh(case, mesh)
    assert finer.element_length == 1.25
    assert [r.element_length for r in finer.refinements] == [0.3125]
    assert finer.refinements[0].start == 0.0 and finer.refinements[0].end == 30.0
    assert np.isclose(finer.growth, mesh.growth)
