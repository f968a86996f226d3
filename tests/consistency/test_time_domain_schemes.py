"""The time-domain schemes against each other and against the energy balance.

- rk4 and the implicit generalized-alpha scheme on the API 2J riser at resonance (surge at
  the first natural period, with drag and current): the two integrate the same semi-discrete
  equations by unrelated methods, so their agreement checks both (issue 6: within 2 %);
- energy: the trapezoidal rule (rho_inf = 1) conserves the energy of undamped free vibration;
  rho_inf < 1 only takes energy out; with drag the energy lost equals the work of the drag.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse.linalg as spla
import yaml

from riser_cli.case import resolve
from riser_cli.model.analyses import MeshSettings, StructuralDamping, TimeDomainSettings
from riser_cli.numerics.morison import drag_force
from riser_cli.numerics.time_integration import SecondOrderSystem, generalized_alpha, runge_kutta4
from riser_cli.physics.dynamic_model import build_spatial_model
from riser_cli.physics.mesh import build_mesh
from riser_cli.physics.properties import discretise
from riser_cli.solvers.time_domain import solve_time_domain

CASES = Path(__file__).resolve().parents[2] / "cases"


def _api2j(elements: int):
    doc = yaml.safe_load((CASES / "api2j-500-20-1.yaml").read_text())
    case = resolve(doc).case
    line = discretise(
        case.riser, case.environment, build_mesh(case.riser, MeshSettings(elements=elements))
    )
    model = build_spatial_model(case.riser, case.environment, line)
    f = model.free
    k, m = model.stiffness.tocsc()[f][:, f], model.mass.tocsc()[f][:, f]
    w1 = math.sqrt(spla.eigsh(k, k=1, M=m, sigma=0.0, which="LM", return_eigenvectors=False)[0])
    doc["vessel"]["motion"]["period"] = 2 * math.pi / w1
    return resolve(doc).case, 2 * math.pi / w1


def test_rk4_and_implicit_agree_on_api2j_at_resonance():
    """API 2J, surge 2 ft at the first natural period (9.2 s with 40 elements), drag and
    current on: rk4 (its own stable step, 2.1 ms) and implicit (T1 / 200) agree on the maxima
    within 2 % (issue 6). The expected gap is the implicit scheme's period error,
    (w dt)^2 / 12 = 8e-5, and its iteration tolerance; measured 0.02 % on the bending stress
    and 0.006 % on the angles."""
    case, t1 = _api2j(40)
    common = dict(mesh=MeshSettings(elements=40), duration=2 * t1 + 3 * t1, ramp_duration=2 * t1)
    implicit = solve_time_domain(case, TimeDomainSettings(time_step=t1 / 200, **common))
    explicit = solve_time_domain(case, TimeDomainSettings(scheme="rk4", **common))
    a, b = implicit.key_maxima(), explicit.key_maxima()
    for key in ("max_bending_stress", "max_top_angle", "max_bottom_angle", "max_displacement"):
        assert a[key] == pytest.approx(b[key], rel=0.02), key
    # resonance really happened: the dynamic top angle range is several times the static one
    angle = implicit.envelopes["angle"]
    assert angle.maximum[0] - angle.minimum[0] > 1.0 * np.pi / 180


def _free_system(elements=20, drag=None):
    doc = {
        "name": "energy",
        "environment": {"water_depth": 100.0},
        "riser": {
            "top_tension": 5.0e5,
            "sections": [
                {
                    "length": 100.0,
                    "outer_diameter": 0.5,
                    "inner_diameter": 0.0,
                    "bending_stiffness": 3.0e7,
                    "mass_per_length": 201.2,
                    "added_mass_coefficient": 0.0,
                }
            ],
        },
    }
    case = resolve(doc).case
    line = discretise(
        case.riser, case.environment, build_mesh(case.riser, MeshSettings(elements=elements))
    )
    model = build_spatial_model(case.riser, case.environment, line)
    f = model.free
    k, m = model.stiffness.tocsr()[f][:, f], model.mass.tocsr()[f][:, f]
    s = line.mesh.nodes
    u0 = np.zeros((model.n_dofs, 2))
    u0[model.translation_dofs, 0] = 0.1 * np.sin(np.pi * s / 100) + 0.02 * np.sin(
        3 * np.pi * s / 100
    )
    u0[model.rotation_dofs, 0] = 0.1 * np.pi / 100 * np.cos(
        np.pi * s / 100
    ) + 0.06 * np.pi / 100 * np.cos(3 * np.pi * s / 100)
    u0[model.translation_dofs, 1] = 0.05 * np.sin(2 * np.pi * s / 100)
    u0[model.rotation_dofs, 1] = 0.1 * np.pi / 100 * np.cos(2 * np.pi * s / 100)
    return model, k, m, u0[f]


def _energy(k, m, u, v):
    return 0.5 * float(np.sum(v * (m @ v)) + np.sum(u * (k @ u)))


def test_trapezoidal_rule_conserves_energy():
    """rho_inf = 1 (Newmark average acceleration): the discrete energy of undamped linear free
    vibration is an invariant, kept to round-off (1e-9) over 400 steps of T1 / 20."""
    model, k, m, u0 = _free_system()
    system = SecondOrderSystem(
        m, 0 * m, k, lambda t, u, v: np.zeros_like(u), model.bandwidth, force_depends_on_state=False
    )
    energies = []
    generalized_alpha(
        system,
        u0,
        0 * u0,
        0.0,
        0.2,
        400,
        observer=lambda t, u, v: energies.append(_energy(k, m, u, v)),
        rho_inf=1.0,
    )
    e = np.array(energies)
    assert np.max(np.abs(e / e[0] - 1)) < 1e-9


def test_numerical_damping_only_takes_energy_out():
    """rho_inf < 1 and RK4 dissipate: the energy of mode-1 free vibration never rises above
    its start, and at T1 / 20 over 20 periods generalized-alpha loses little (measured 0.07 %
    for rho_inf = 0.9 and 0.6 % for 0.8; bounds 0.2 % and 1 %) because it stays second-order
    accurate; RK4 at 0.9 times its stable step loses less than 1e-4 over 2000 steps."""
    model, k, m, _ = _free_system()
    f, s = model.free, model.line.mesh.nodes
    u = np.zeros((model.n_dofs, 2))
    u[model.translation_dofs, 0] = 0.1 * np.sin(np.pi * s / 100)
    u[model.rotation_dofs, 0] = 0.1 * np.pi / 100 * np.cos(np.pi * s / 100)
    u1 = u[f]
    system = SecondOrderSystem(
        m, 0 * m, k, lambda t, u, v: np.zeros_like(u), model.bandwidth, force_depends_on_state=False
    )
    for rho, bound in ((0.9, 2e-3), (0.8, 1e-2)):
        energies: list[float] = []

        def record(t, u, v, out=energies):
            out.append(_energy(k, m, u, v))

        generalized_alpha(system, u1, 0 * u1, 0.0, 0.2, 400, observer=record, rho_inf=rho)
        e = np.array(energies)
        assert e.max() <= e[0] * (1 + 1e-12)
        assert 1 - bound < e[-1] / e[0] < 1.0
    from riser_cli.physics.dynamic_model import TensionVariation, rk4_stable_time_step

    stable, _ = rk4_stable_time_step(
        model, TensionVariation("none", np.zeros(s.size)), 0.0, (0.0, 0.0)
    )
    energies = []
    runge_kutta4(
        system,
        u1,
        0 * u1,
        0.0,
        0.9 * stable,
        2000,
        observer=lambda t, u, v: energies.append(_energy(k, m, u, v)),
    )
    e = np.array(energies)
    assert e.max() <= e[0] * (1 + 1e-9) and e[-1] / e[0] > 1 - 1e-4


def test_drag_work_equals_energy_lost():
    """Quadratic drag in still water (both directions coupled through |v|): the energy lost
    equals the work of the drag force, integrated by the trapezoidal rule from the same
    steps, within 0.5 % (the quadrature error of the work integral at T1 / 100)."""
    model, k, m, u0 = _free_system()
    f = model.free
    line = model.line
    # drag 1/2 rho Cd D |v| v with Cd = 1 on the 0.5 m pipe at both ends of every element
    n_el = line.mesh.n_elements
    gather = np.stack([np.arange(n_el), np.arange(1, n_el + 1)], axis=1).ravel()
    load_map = model.load_map.tocsr()[f]
    trans = model.translation_dofs
    position = -np.ones(model.n_dofs, dtype=int)
    position[f] = np.arange(f.size)
    node = position[trans]

    def force(t, u, v):
        vn = np.zeros((trans.size, 2))
        vn[node >= 0] = v[node[node >= 0]]
        ve = vn[gather]
        return load_map @ drag_force(1025.0, 1.0, 0.5, -ve)

    system = SecondOrderSystem(m, 0 * m, k, force, model.bandwidth)
    rows = []
    dt = 2 * np.pi / 1.6126 / 100
    generalized_alpha(
        system,
        u0,
        0 * u0,
        0.0,
        dt,
        600,
        observer=lambda t, u, v: rows.append(
            (_energy(k, m, u, v), float(np.sum(force(t, u, v) * v)))
        ),
        rho_inf=1.0,
        tolerance=1e-10,
        max_iterations=50,
    )
    e = np.array([r[0] for r in rows])
    power = np.array([r[1] for r in rows])
    work = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * dt)])
    assert e[-1] < 0.9 * e[0]  # the drag really acted
    assert np.all(np.diff(e) <= 1e-12 * e[0])
    np.testing.assert_allclose(e - e[0], work, atol=5e-3 * (e[0] - e[-1]))


def test_start_from_rest_reaches_the_static_equilibrium():
    """Moghiseh et al.'s start at rest (eqs 6-7) with the current and the offset ramped in ends
    at the static equilibrium the other start begins from: with 5 % Rayleigh damping and no top
    motion, the mean displacement and moment after the transients match the static start's to
    0.5 % of their largest value (bound: the first-mode transient left after 300 s,
    e^-(zeta w1 t) < 1e-3 without counting the drag's damping; measured 3e-14)."""
    doc = yaml.safe_load((CASES / "api2j-500-20-1.yaml").read_text())
    del doc["vessel"]["motion"]
    del doc["environment"]["waves"]
    case = resolve(doc).case
    common = dict(
        mesh=MeshSettings(elements=40),
        time_step=0.2,
        duration=400.0,
        ramp_duration=60.0,
        statistics_start=300.0,
        damping=StructuralDamping(ratio=0.05, periods=(9.2, 2.0)),
    )
    rest = solve_time_domain(case, TimeDomainSettings(initial_state="rest", **common))
    static = solve_time_domain(case, TimeDomainSettings(initial_state="static", **common))
    for q in ("displacement_x", "bending_moment"):
        a, b = rest.envelopes[q].mean, static.envelopes[q].mean
        assert np.max(np.abs(a - b)) <= 5e-3 * np.max(np.abs(b)), q
    # the static start does not move at all (it is the equilibrium)
    assert static.envelopes["displacement_x"].std.max() < 1e-9
