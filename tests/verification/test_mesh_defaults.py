"""The automatic default mesh gives converged moments; coarse meshes raise ``mesh-too-coarse``.

Reproducer of the too-coarse defaults (tests/cases/ttr-1015m-flex-joint.yaml): a 1015 m
top-tensioned riser with a stiff top flex joint (k l_b / EI = 0.96) and the boundary-layer
length sqrt(EI / T) = 6.4 m at the top. The reference is convergence itself: the same
analysis on the automatic mesh with every element halved (and, in the slow tests, quartered).
The moment at a stiff end converges about linearly in the end element length (docs/meshing.md:
70.65 kN*m on 0.625 m, 70.51 on 1.25 m, 69.98 on 2.5 m, 68.20 on 5 m, 65.62 on 10 m elements
in the frequency domain), so 1 % is a tolerance the old uniform 200-element default (5 m,
2.6 % from its halving) fails and the automatic mesh (1.6 m at the joint, 0.2 % from its
halving) passes with a margin.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from riser_cli.case import load_case
from riser_cli.model.analyses import FrequencyDomainSettings, MeshSettings
from riser_cli.physics.mesh import build_mesh
from riser_cli.physics.mesh_rules import (
    END_FRACTION,
    auto_mesh_settings,
    bending_length,
    halved_mesh_settings,
    mesh_warnings,
    resolution_layers,
    resolve_mesh_settings,
)
from riser_cli.physics.properties import effective_tension_at, section_properties
from riser_cli.solvers.frequency_domain import solve_frequency_domain
from riser_cli.solvers.frequency_domain.problem import DEFAULT_ELEMENTS as FD_ELEMENTS
from tests.conftest import CASES

TTR = Path(__file__).resolve().parents[1] / "cases" / "ttr-1015m-flex-joint.yaml"


def _ttr():
    return load_case(TTR).case


def _top_moment_amplitude(case, mesh: MeshSettings) -> float:
    """Frequency-domain bending-moment amplitude at the top flex joint [N*m]."""
    settings = dataclasses.replace(
        case.analyses.get("frequency_domain") or FrequencyDomainSettings(), mesh=mesh
    )
    result = solve_frequency_domain(case, settings)
    return float(result.method("fe").envelope.dynamic["bending_moment"][0])


def test_auto_mesh_grades_from_a_quarter_of_the_boundary_layer_at_the_stiff_end():
    """At the top flex joint the elements are at most l_b / 4, with l_b computed here from the
    section's EI and the top tension; neighbours differ by at most the growth ratio 1.3 (plus
    the rounding of the element counts, 5 %); the longest element is the old uniform default's
    (1015 m / 100); and the count stays below twice the old default."""
    case = _ttr()
    riser = case.riser
    props = section_properties(riser.sections[0], riser.contents_density, case.environment)
    l_b = np.sqrt(props.bending_stiffness / effective_tension_at(riser, case.environment, 0.0))
    mesh = build_mesh(riser, auto_mesh_settings(case, 100))
    h = mesh.element_lengths
    top = mesh.nodes[1:] <= 3.0 * l_b
    assert h[top].max() <= l_b / 4.0 * (1 + 1e-9)
    assert h.max() <= riser.length / 100 * (1 + 1e-9)
    assert np.max(h[1:] / h[:-1]) < 1.3 * 1.05 and np.max(h[:-1] / h[1:]) < 1.3 * 1.05
    assert mesh.n_elements < 200


def test_explicit_meshes_are_kept_and_pinned_uniform_risers_keep_the_old_default():
    """A user's mesh passes through unchanged; a pinned-pinned riser out of the waves has no
    stiff place, so the automatic mesh is the old uniform default (the API 2J case)."""
    case = _ttr()
    explicit = MeshSettings(element_length=7.0)
    assert resolve_mesh_settings(case, explicit, 100) is explicit
    api = load_case(CASES / "api2j-500-20-1.yaml").case
    assert auto_mesh_settings(api, 200, waves=False, dynamics=False) == MeshSettings(elements=200)


def test_soft_flex_joints_are_pins_and_stiff_ones_are_refined():
    """A flex joint with k l_b / EI below 0.05 carries under 5 % of the fixed-end moment: no
    refined layer; the reproducer's 0.96 gets one."""
    case = _ttr()
    labels = [layer.label for layer in resolution_layers(case, waves=False)]
    assert any("top flex joint" in x for x in labels)
    soft = dataclasses.replace(
        case.riser, top=dataclasses.replace(case.riser.top, rotational_stiffness=1.0e5)
    )
    labels = [x.label for x in resolution_layers(dataclasses.replace(case, riser=soft), False)]
    assert not any("top flex joint" in x for x in labels)


def test_coarse_meshes_warn_and_the_automatic_mesh_does_not():
    """The old 100-element default (10-15 m elements against l_b = 6.4 m at the top) raises
    ``mesh-too-coarse`` at the top flex joint and in the wave zone, with the refine fix; the
    automatic mesh raises none."""
    case = _ttr()
    coarse = build_mesh(case.riser, MeshSettings(elements=100))
    warnings = mesh_warnings(case, coarse, "time_domain")
    text = " ".join(w.message + w.reason for w in warnings)
    assert {w.code for w in warnings} == {"mesh-too-coarse"}
    assert "top flex joint" in text and "wave zone" in text and "refine:" in text
    fine = build_mesh(case.riser, auto_mesh_settings(case, 100))
    assert mesh_warnings(case, fine, "time_domain") == []


def test_bending_length_is_none_without_tension():
    assert bending_length(1.0e8, 0.0) is None
    assert bending_length(1.0e8, 4.0e6) == pytest.approx(5.0)


def test_frequency_domain_top_moment_converges_on_the_default_mesh():
    """The flex-joint moment amplitude on the default mesh (the case gives none) is within 1 %
    of the answer with every element halved (module docstring: 0.2 % measured; the old
    200-element default was 2.6 % from its own halving and 3.5 % below the 0.625 m answer)."""
    case = _ttr()
    default = _top_moment_amplitude(case, MeshSettings())
    auto = resolve_mesh_settings(case, MeshSettings(), FD_ELEMENTS)
    halved = _top_moment_amplitude(case, halved_mesh_settings(auto, FD_ELEMENTS))
    assert default == pytest.approx(halved, rel=0.01)
    assert auto.refinements and min(r.element_length for r in auto.refinements) <= (
        END_FRACTION * 6.5
    )


@pytest.mark.slow
def test_frequency_domain_old_default_was_off_and_quartered_mesh_agrees():
    """Against the automatic mesh quartered: the default within 1 % (measured 0.3 %), the old
    uniform 200 elements more than 2.5 % low (measured 3.5 %)."""
    case = _ttr()
    auto = resolve_mesh_settings(case, MeshSettings(), FD_ELEMENTS)
    quarter = halved_mesh_settings(halved_mesh_settings(auto, FD_ELEMENTS), FD_ELEMENTS)
    reference = _top_moment_amplitude(case, quarter)
    assert _top_moment_amplitude(case, MeshSettings()) == pytest.approx(reference, rel=0.01)
    assert _top_moment_amplitude(case, MeshSettings(elements=200)) < 0.975 * reference


@pytest.mark.slow
def test_time_domain_top_stress_and_api_rp_2rd_utilisation_converge():
    """Time domain, 60 s of the regular sea: the largest bending stress at the flex joint and
    the API RP 2RD utilisation on the default mesh within 1 % of the automatic mesh quartered
    (measured 0.3 % and 0.2 %); the old 100-element default was 19 % and 9 % low."""
    from riser_cli.pipeline.run import run_loaded

    loaded = load_case(TTR)

    def run(mesh: MeshSettings | None):
        case = loaded.case
        if mesh is not None:
            td = dataclasses.replace(case.analyses.get("time_domain"), mesh=mesh)
            items = tuple(td if s.name == "time_domain" else s for s in case.analyses.items)
            case = dataclasses.replace(
                case, analyses=dataclasses.replace(case.analyses, items=items)
            )
        results = run_loaded(dataclasses.replace(loaded, case=case), only=["time_domain"])
        output = next(o for o in results.outputs if o.name == "time_domain")
        return output.summary["max_bending_stress_MPa"], results.checks["api_rp_2rd"][
            "max_utilisation"
        ]

    from riser_cli.solvers.time_domain import DEFAULT_ELEMENTS as TD_ELEMENTS

    auto = resolve_mesh_settings(loaded.case, MeshSettings(), TD_ELEMENTS)
    quarter = halved_mesh_settings(halved_mesh_settings(auto, TD_ELEMENTS), TD_ELEMENTS)
    stress, utilisation = run(None)
    ref_stress, ref_utilisation = run(quarter)
    old_stress, old_utilisation = run(MeshSettings(elements=100))
    assert stress == pytest.approx(ref_stress, rel=0.01)
    assert utilisation == pytest.approx(ref_utilisation, rel=0.01)
    assert old_stress < 0.95 * ref_stress and old_utilisation < 0.95 * ref_utilisation


@pytest.mark.slow
def test_lumped_mass_warns_on_segments_longer_than_the_touchdown_boundary_layer():
    """Lazy-wave cable (statics only): the case's 1 m segments resolve the touch-down boundary
    layer sqrt(EI / T) (about 3.9 m at s = 131-137 m, where the case header puts the
    touch-down); 5 m segments do not and raise ``mesh-too-coarse``."""
    from riser_cli.solvers.lumped_mass import solve_lumped_mass

    case = load_case(CASES / "lazy-wave-flexible.yaml").case
    settings = dataclasses.replace(case.analyses.get("lumped_mass"), duration=0.0)

    def codes(mesh):
        result = solve_lumped_mass(case, dataclasses.replace(settings, mesh=mesh))
        return [w for w in result.warnings if w.code == "mesh-too-coarse"]

    assert codes(settings.mesh) == []
    coarse = codes(MeshSettings(element_length=5.0))
    assert len(coarse) == 1 and "touch-down" in coarse[0].message


def _without_mesh(case, name):
    settings = case.analyses.get(name)
    return dataclasses.replace(settings, mesh=MeshSettings()) if settings else None


@pytest.mark.slow
@pytest.mark.parametrize("name", ["api2j-500-20-1", "drillship-1500m", "mining-riser-5000m"])
def test_bundled_cases_converge_on_the_automatic_mesh(name):
    """Each bundled beam case with its mesh keys removed: the largest static bending moment and
    the largest frequency-domain bending-moment amplitude change by less than 1 % when the
    automatic mesh is halved (convergence as the reference; the issue's design tolerance)."""
    from riser_cli.model.analyses import StaticSettings
    from riser_cli.physics.properties import discretise
    from riser_cli.solvers.static import _mesh_settings as static_mesh
    from riser_cli.solvers.static import solve_static_on

    case = load_case(CASES / f"{name}.yaml").case
    static = _without_mesh(case, "static") or StaticSettings()
    auto = static_mesh(case, static)

    def static_moment(mesh):
        line = discretise(case.riser, case.environment, build_mesh(case.riser, mesh))
        result = solve_static_on(case, line, static)
        return float(np.linalg.norm(result.bending_moment, axis=1).max())

    fine = halved_mesh_settings(auto, 200)
    assert static_moment(auto) == pytest.approx(static_moment(fine), rel=0.01)
    fd = _without_mesh(case, "frequency_domain") or FrequencyDomainSettings()
    fd_auto = resolve_mesh_settings(case, MeshSettings(), FD_ELEMENTS)

    def fd_moment(mesh):
        result = solve_frequency_domain(case, dataclasses.replace(fd, mesh=mesh, methods=("fe",)))
        return float(result.method("fe").envelope.dynamic["bending_moment"].max())

    fd_fine = halved_mesh_settings(fd_auto, FD_ELEMENTS)
    assert fd_moment(fd_auto) == pytest.approx(fd_moment(fd_fine), rel=0.01)
