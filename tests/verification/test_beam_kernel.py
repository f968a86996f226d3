"""The shared Hermite beam-column kernel against closed forms (standards.md section 5).

Tolerances: cubic Hermite elements converge as h^4 in displacement and h^2 in moment; with 200
elements over the span the errors below are far smaller than the stated bounds, which leave
room for coarser meshes without hiding a wrong formula (a wrong geometric stiffness moves the
results by O(1)).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.sparse.linalg as spla

from riser_cli.case import resolve
from riser_cli.model.analyses import MeshSettings
from riser_cli.physics.beam_model import (
    build_beam_system,
    distributed_load_vector,
    solve_static,
    stress_resultants,
)
from riser_cli.physics.mesh import build_mesh
from riser_cli.physics.properties import discretise

EI, T, Q, L = 3.0e8, 1.5e6, 800.0, 400.0


def uniform_case(top="pinned", bottom="pinned", length=L, ei=EI, mass_per_length=None):
    """A uniform weightless (neutrally buoyant) riser: constant tension T, chosen EI."""
    od = 0.5
    doc = {
        "name": "uniform",
        "environment": {"water_depth": length, "water_density": 1025.0},
        "riser": {
            "top_tension": T,
            "top": {"connection": top},
            "bottom": {"connection": bottom},
            "sections": [
                {
                    "length": length,
                    "outer_diameter": od,
                    "inner_diameter": 0.0,
                    "bending_stiffness": ei,
                    # neutral buoyancy: w = 0, so T(s) = T everywhere
                    "mass_per_length": mass_per_length or 1025.0 * math.pi / 4 * od**2,
                    "added_mass_coefficient": 0.0,
                }
            ],
        },
    }
    return resolve(doc).case


def system_for(case, elements=200):
    line = discretise(
        case.riser, case.environment, build_mesh(case.riser, MeshSettings(elements=elements))
    )
    return build_beam_system(case.riser, case.environment, line)


def test_tension_is_constant_for_neutral_buoyancy():
    case = uniform_case()
    system = system_for(case, 10)
    assert np.allclose(system.line.effective_tension, T, rtol=1e-12)


def test_static_uniform_load_pinned_pinned_closed_form():
    """Standards section 5.4: midspan deflection, moment and end slope."""
    system = system_for(uniform_case())
    nodes = system.line.mesh.nodes.size
    u = solve_static(system, distributed_load_vector(system, np.full(nodes, Q)))
    res = stress_resultants(system, u)
    k = math.sqrt(T / EI)
    mid = nodes // 2
    y_mid = Q * L**2 / (8 * T) - Q / (T * k**2) * (1 - 1 / math.cosh(k * L / 2))
    m_max = Q / k**2 * (1 - 1 / math.cosh(k * L / 2))
    theta0 = Q * L / (2 * T) - Q / (T * k) * math.tanh(k * L / 2)
    assert res["displacement"][mid] == pytest.approx(y_mid, rel=1e-6)
    assert y_mid == pytest.approx(10.560, abs=1e-3)  # standards.md value
    # sign: positive load, moment EI v'' negative at midspan (sagging toward +v)
    assert -res["moment"][mid] == pytest.approx(m_max, rel=1e-4)
    assert res["slope"][0] == pytest.approx(theta0, rel=1e-6)


def test_static_offset_is_a_rigid_rotation():
    system = system_for(uniform_case(), 50)
    u = solve_static(system, np.zeros(system.n_dofs), {system.top_displacement_dof: 3.0})
    res = stress_resultants(system, u)
    s = system.line.mesh.nodes
    assert res["displacement"] == pytest.approx(3.0 * (1 - s / L), abs=1e-9)
    assert np.abs(res["moment"]).max() < 1e-3


def test_natural_frequencies_pinned_pinned_constant_tension():
    """Standards section 5.1, first 10 modes to 1e-5."""
    m = 200.0
    case = uniform_case(mass_per_length=m)
    # keep T constant although the riser is now heavy: use the system with a constant tension
    line = discretise(
        case.riser, case.environment, build_mesh(case.riser, MeshSettings(elements=200))
    )
    system = build_beam_system(
        case.riser, case.environment, line, node_tension=np.full(line.mesh.nodes.size, T)
    )
    f = system.free
    vals = spla.eigsh(
        system.stiffness[f][:, f], k=10, M=system.mass[f][:, f], sigma=0.0, which="LM"
    )[0]
    omega = np.sqrt(np.sort(vals))
    n = np.arange(1, 11)
    exact = np.sqrt((n * math.pi / L) ** 4 * EI / m + (n * math.pi / L) ** 2 * T / m)
    assert omega == pytest.approx(exact, rel=1e-5)


def test_lame_against_thin_wall_limit():
    from riser_cli.physics.stress import lame_stresses

    d, t, p = 1.0, 0.005, 10e6
    hoop, radial = lame_stresses(p, 0.0, d, d - 2 * t)
    # thin-wall formula p D_i / (2 t) within 1 % for D/t = 200; exact Lame at the outer fibre
    assert hoop == pytest.approx(p * (d - 2 * t) / (2 * t), rel=0.01)
    ri, ro = (d - 2 * t) / 2, d / 2
    assert hoop == pytest.approx(2 * p * ri**2 / (ro**2 - ri**2), rel=1e-12)
    assert radial == pytest.approx(0.0, abs=1e-6)


def test_current_profiles():
    from riser_cli.model.environment import Current, CurrentProfile
    from riser_cli.physics.current import current_speed

    z = np.array([1.0, 0.0, -50.0, -100.0])
    linear = Current(0.0, CurrentProfile("linear", surface_speed=1.0, seabed_speed=0.2))
    assert current_speed(linear, 100.0, z) == pytest.approx([0.0, 1.0, 0.6, 0.2])
    power = Current(0.0, CurrentProfile("power_law", surface_speed=1.0, exponent=0.5))
    assert current_speed(power, 100.0, z) == pytest.approx([0.0, 1.0, math.sqrt(0.5), 0.0])
    table = Current(0.0, CurrentProfile("table", depths=(0.0, 40.0), speeds=(1.0, 0.2)))
    assert current_speed(table, 100.0, z) == pytest.approx([0.0, 1.0, 0.2, 0.2])
