"""Frequency-domain response (fe, kirk) against closed forms and the paper's trends.

The closed-form riser: uniform, neutrally buoyant (effective weight 0, so the tension is
constant), pinned at both ends, driven by a harmonic top displacement A in still water without
drag. Its natural modes are exactly sin(n pi s / L) with
``w_n^2 = ((n pi / L)^4 EI + (n pi / L)^2 T) / m`` (standards.md 5.1), and the forced response is
the modal series (Mindlin & Goodman's split, Kirk et al. 1979 eq 4)

    v(s) = A (1 - s/L) + sum_n q_n sin(n pi s / L),   q_n = w^2 A (2 / (n pi)) / (w_n^2 - w^2),

since the rigid-body part loads mode n with ``w^2 m A integral (1 - s/L) phi_n = w^2 m A L/(n pi)``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from scipy.linalg import eigh

from riser_cli.case import load_case, resolve
from riser_cli.model.analyses import FrequencyDomainSettings, MeshSettings
from riser_cli.model.vessel import HarmonicComponent
from riser_cli.physics.vessel_motion import TopMotion
from riser_cli.solvers.frequency_domain import FrequencyDomainError, solve_frequency_domain
from riser_cli.solvers.frequency_domain.fe import FeSolver
from riser_cli.solvers.frequency_domain.problem import build_problem
from tests.conftest import CASES

L, OD, ID, T, E, RHO = 100.0, 0.5, 0.45, 500.0e3, 207.0e9, 1025.0
M_S = RHO * math.pi / 4 * OD**2  # neutrally buoyant: w = g (m_s - rho A_o) = 0
MASS = M_S + RHO * math.pi / 4 * OD**2  # plus added mass, Ca = 1
EI = E * math.pi / 64 * (OD**4 - ID**4)
AMPLITUDE = 0.5


def _uniform_case(period: float):
    doc = {
        "name": "uniform",
        "environment": {"water_depth": L},
        "vessel": {
            "motion": {"type": "harmonic", "period": period, "surge": {"amplitude": AMPLITUDE}}
        },
        "riser": {
            "top_tension": T,
            "sections": [
                {"length": L, "outer_diameter": OD, "inner_diameter": ID, "mass_per_length": M_S}
            ],
        },
    }
    return resolve(doc).case


def _omega_n(n):
    k = n * math.pi / L
    return np.sqrt((k**4 * EI + k**2 * T) / MASS)


def _series(s, omega, terms=20000):
    """Closed-form displacement, slope and moment EI v'' (module docstring)."""
    n = np.arange(1, terms + 1)
    k = n * math.pi / L
    q = omega**2 * AMPLITUDE * (2 / (n * math.pi)) / (_omega_n(n) ** 2 - omega**2)
    sk = np.sin(np.outer(s, k))
    ck = np.cos(np.outer(s, k))
    v = AMPLITUDE * (1 - s / L) + sk @ q
    slope = -AMPLITUDE / L + ck @ (q * k)
    moment = -EI * (sk @ (q * k**2))
    return v, slope, moment


NO_DRAG = FrequencyDomainSettings(mesh=MeshSettings(elements=200), methods=("fe",), drag=False)


@pytest.mark.parametrize("ratio", [0.6, 0.97, 1.6, 2.9])
def test_fe_without_drag_equals_the_modal_series(ratio):
    """fe (200 elements) against the closed-form modal series (20000 terms) below, near and
    between resonances: displacement, end slope and bending moment within 1 % of the largest
    value along the riser (the acceptance bound; measured: displacement 3e-7, end slope 3e-7,
    moment 1.2e-4, the last from averaging the cubic elements' moments at the nodes)."""
    omega = ratio * _omega_n(1)
    case = _uniform_case(2 * math.pi / omega)
    result = solve_frequency_domain(case, NO_DRAG)
    m = result.method("fe")
    s = result.problem.nodes
    v, slope, moment = _series(s, omega)
    assert result.problem.line.effective_tension == pytest.approx(np.full(s.size, T), rel=1e-9)
    fe_v = np.real(m.displacement[:, 0, 0])  # undamped: in phase with the top motion
    fe_m = np.real(m.moment[:, 0, 0])
    assert np.abs(fe_v - v).max() <= 0.01 * np.abs(v).max()
    assert np.abs(fe_m - moment).max() <= 0.01 * np.abs(moment).max()
    assert np.real(m.slope[-1, 0, 0]) == pytest.approx(slope[-1], rel=0.01)
    assert np.abs(m.displacement[:, 0, 1]).max() == 0.0  # nothing drives the y plane


def test_fe_equals_modal_superposition_of_its_own_matrices():
    """Modal superposition of all eigenvectors of the same K and M (scipy eigh on the free
    DOFs, the prescribed top motion as a load) reproduces the banded complex solve to 1e-6 of
    the largest DOF (measured 1.4e-8: round-off of the dense generalised eigen-solution of
    matrices mixing displacements and rotations): the frequency-response machinery adds
    nothing to the beam model."""
    omega = 1.3 * _omega_n(2)
    case = _uniform_case(2 * math.pi / omega)
    problem, _ = build_problem(case, NO_DRAG)
    u = FeSolver(problem).solve(np.zeros((problem.nodes.size, 2, 2)))[0][:, 0]
    sys = problem.system
    f, c = sys.free, sys.constrained
    k, mm = sys.stiffness.toarray(), sys.mass.toarray()
    uc = np.zeros(c.size)
    uc[list(c).index(sys.top_displacement_dof)] = AMPLITUDE
    load = -(k[np.ix_(f, c)] - omega**2 * mm[np.ix_(f, c)]) @ uc
    w2, phi = eigh(k[np.ix_(f, f)], mm[np.ix_(f, f)])
    modal = phi @ ((phi.T @ load) / (w2 - omega**2))
    assert np.abs(u[f] - modal).max() <= 1e-6 * np.abs(modal).max()


@pytest.mark.parametrize("mode", [1, 2, 3])
def test_resonance_peaks_sit_at_the_natural_periods(mode):
    """Without drag the end slope's magnitude over a sweep of 401 periods (+/- 2 % around the
    closed-form natural period) peaks within one step (0.01 %) of that period."""
    case = _uniform_case(10.0)
    problem, _ = build_problem(case, NO_DRAG)
    t_n = 2 * math.pi / _omega_n(mode)
    periods = t_n * np.linspace(0.98, 1.02, 401)
    omega = 2 * math.pi / periods
    k = omega.size
    sweep = dataclasses.replace(
        problem,
        omega=omega,
        regular=False,
        top=TopMotion(
            np.tile([AMPLITUDE, 0, 0], (k, 1)).astype(complex),
            np.zeros((k, 2), complex),
            (0.0, 0.0),
        ),
        fluid_velocity=np.zeros((problem.nodes.size, k, 2), complex),
        fluid_acceleration=np.zeros((problem.nodes.size, k, 2), complex),
    )
    solver = FeSolver(sweep)
    slope = solver.nodal(solver.solve(np.zeros((problem.nodes.size, 2, 2))))["slope"][-1, :, 0]
    peak = periods[int(np.argmax(np.abs(slope)))]
    assert abs(peak - t_n) <= (periods[1] - periods[0]) * 1.01


@pytest.mark.parametrize("modes", [3, 10])
def test_kirk_without_drag_is_the_truncated_series(modes):
    """On the uniform constant-tension riser Kirk's sine modes are the exact modes, so kirk
    with N modes is exactly the N-term series (1e-9), and it converges to fe as N grows."""
    omega = 1.7 * _omega_n(1)
    case = _uniform_case(2 * math.pi / omega)
    settings = FrequencyDomainSettings(
        mesh=MeshSettings(elements=200), methods=("kirk",), modes=modes, drag=False
    )
    result = solve_frequency_domain(case, settings)
    s = result.problem.nodes
    v, _, moment = _series(s, omega, terms=modes)
    m = result.method("kirk")
    assert np.real(m.displacement[:, 0, 0]) == pytest.approx(v, abs=1e-9 * np.abs(v).max())
    assert np.real(m.moment[:, 0, 0]) == pytest.approx(moment, abs=1e-9 * np.abs(moment).max())
    assert np.allclose(
        2 * math.pi / m.natural_periods, _omega_n(np.arange(1, modes + 1)), rtol=1e-9
    )


# --- API Bulletin 2J riser (Kirk et al. 1979 Table 1) driven by surge in still water -------


@pytest.fixture(scope="module")
def api2j_still():
    case = load_case(CASES / "api2j-500-20-1.yaml").case
    env = dataclasses.replace(case.environment, waves=None, current=None)
    return dataclasses.replace(case, environment=env)


def _figures(m):
    e = m.envelope.extreme
    return np.array(
        [e["bending_stress"].max(), e["displacement"].max(), e["angle"][-1], e["angle"][0]]
    )


def test_kirk_agrees_with_fe_within_its_truncation(api2j_still):
    """2 ft surge at 9 s, drag on. With the same (Lorentz) drag linearisation the two methods
    differ only by Kirk's truncation to the rigid-body mode plus N sine modes. Measured
    differences of max bending stress, max displacement, bottom and top angle amplitudes:
    N = 4 (the paper's): 0.56, 0.07, 0.78, 0.54 %; N = 8: 0.39, 0.003, 0.13, 0.14 %;
    N = 16: 0.07, 1e-4, 0.02, 0.02 %. Bounds: 1.5 % at N = 4 (the paper's truncation), 0.2 % at
    N = 16, and N = 16 closer than N = 4 for every figure. The paper's own drag (|cos| -> 2/pi)
    damps less than Lorentz's 8/(3 pi) (ratio 3/4): its amplitudes are 11-16 % larger here."""
    fe = _figures(
        solve_frequency_domain(
            api2j_still, FrequencyDomainSettings(mesh=MeshSettings(elements=200))
        ).methods[0]
    )
    diffs = {}
    for n in (4, 16):
        settings = FrequencyDomainSettings(
            mesh=MeshSettings(elements=200), methods=("kirk",), modes=n, kirk_drag="equivalent"
        )
        diffs[n] = np.abs(
            _figures(solve_frequency_domain(api2j_still, settings).methods[0]) / fe - 1
        )
    assert diffs[4].max() < 0.015
    assert diffs[16].max() < 0.002
    assert np.all(diffs[16] < diffs[4])
    paper = FrequencyDomainSettings(mesh=MeshSettings(elements=200), methods=("kirk",), modes=16)
    ratio = _figures(solve_frequency_domain(api2j_still, paper).methods[0]) / fe
    assert np.all(ratio > 1.0) and np.all(ratio < 4 / 3)


def _at_resonance(case, surge_ft: float, period: float):
    motion = dataclasses.replace(
        case.vessel.motion, period=period, surge=HarmonicComponent(surge_ft * 0.3048, 0.0)
    )
    return dataclasses.replace(case, vessel=dataclasses.replace(case.vessel, motion=motion))


def test_nonlinear_damping_limits_the_resonant_response(api2j_still):
    """Kirk et al.'s trends at the first natural period (fe's, 9.20 s; the paper quotes
    9.13 s): doubling the surge from 1 to 2 ft and 2 to 4 ft raises the max bending stress
    amplitude by 1.45 and 1.49, less than the factor 2 of the excitation (a linear model gives
    exactly 2, checked off resonance without drag); the equivalent damping of mode 1 exceeds
    that of mode 2 and grows with the excitation (kirk, eq 45)."""
    problem, _ = build_problem(
        api2j_still, FrequencyDomainSettings(mesh=MeshSettings(elements=200))
    )
    sys = problem.system
    f = sys.free
    w2 = eigh(sys.stiffness[f][:, f].toarray(), sys.mass[f][:, f].toarray(), eigvals_only=True)
    t1 = 2 * math.pi / math.sqrt(w2[0])
    assert t1 == pytest.approx(9.13, rel=0.02)  # Kirk et al. 1979: resonance at T = 9.13 s
    stress, zeta = [], []
    for surge in (1.0, 2.0, 4.0):
        settings = FrequencyDomainSettings(
            mesh=MeshSettings(elements=200), methods=("fe", "kirk"), modes=8
        )
        result = solve_frequency_domain(_at_resonance(api2j_still, surge, t1), settings)
        stress.append(result.method("fe").envelope.dynamic["bending_stress"].max())
        zeta.append(result.method("kirk").damping_ratios)
    growth = np.array(stress[1:]) / np.array(stress[:-1])
    assert np.all(growth > 1.0) and np.all(growth < 1.7)
    for z in zeta:
        assert z[0] > z[1] > 0.0
    assert zeta[0][0] < zeta[1][0] < zeta[2][0]
    linear = []
    for surge in (1.0, 2.0):
        settings = FrequencyDomainSettings(mesh=MeshSettings(elements=200), drag=False)
        linear.append(
            solve_frequency_domain(_at_resonance(api2j_still, surge, 0.8 * t1), settings).methods[0]
        )
    assert _figures(linear[1])[0] / _figures(linear[0])[0] == pytest.approx(2.0, rel=1e-12)


def test_kirk_natural_periods_match_the_paper(api2j_still):
    """Kirk et al. (1979), T_r = 1.95: first-mode resonance at 9.13 s, second at 4.3 s; kirk's
    uncoupled modal periods (eq 8) 9.08 and 4.26 s, within 2 %."""
    settings = FrequencyDomainSettings(mesh=MeshSettings(elements=200), methods=("kirk",))
    periods = solve_frequency_domain(api2j_still, settings).methods[0].natural_periods
    assert periods[0] == pytest.approx(9.13, rel=0.02)
    assert periods[1] == pytest.approx(4.3, rel=0.02)


def test_fe_converges_with_the_mesh(api2j_still):
    """Max bending stress amplitude of the bundled regular case (waves, current, surge) on 50,
    100, 200 and 400 elements: successive changes shrink, and 200 vs 400 differ by less than
    0.5 %."""
    case = load_case(CASES / "api2j-500-20-1.yaml").case
    values = []
    for n in (50, 100, 200, 400):
        settings = FrequencyDomainSettings(mesh=MeshSettings(elements=n))
        values.append(
            solve_frequency_domain(case, settings)
            .methods[0]
            .envelope.dynamic["bending_stress"]
            .max()
        )
    changes = np.abs(np.diff(values)) / values[-1]
    assert changes[0] > changes[1] > changes[2]
    assert changes[2] < 0.005


def test_kirk_outside_its_assumptions_gives_no_numbers(minimal):
    """Kirk's sine modes vanish at both ends: with a free bottom (or a fixed end) kirk gives no
    numbers (the natural-frequency behaviour), fe still runs: the result lists kirk under
    skipped with the reason and a method-outside-assumptions warning, the summary holds
    frequency_domain.kirk = {skipped: reason} and the fe keys. kirk alone: only the reason."""
    from riser_cli.pipeline.analyses import frequency_domain as adapter

    minimal["environment"]["waves"] = {"type": "regular", "height": 2.0, "period": 8.0}
    minimal["riser"]["bottom"] = {"connection": "free"}
    minimal["riser"].pop("top_tension")
    minimal["riser"]["bottom_mass"] = 1000.0
    case = resolve(minimal).case
    settings = FrequencyDomainSettings(methods=("fe", "kirk"))
    result = solve_frequency_domain(case, settings)
    assert [m.method for m in result.methods] == ["fe"]
    reason = result.skipped["kirk"]
    assert "pinned or flex-joint" in reason and "bottom is free" in reason
    assert [w.code for w in result.warnings].count("method-outside-assumptions") == 1
    output = adapter.assess(case, settings, result)
    assert output.summary["kirk"] == {"skipped": reason}
    assert output.summary["method"] == "fe"
    assert output.summary["fe"]["max_bending_stress_amplitude_MPa"] > 0.0
    alone = solve_frequency_domain(case, FrequencyDomainSettings(methods=("kirk",)))
    assert alone.methods == () and alone.skipped == {"kirk": reason}
    summary = adapter.assess(case, FrequencyDomainSettings(methods=("kirk",)), alone).summary
    assert summary["skipped"] == reason and summary["kirk"] == {"skipped": reason}
    with pytest.raises(FrequencyDomainError, match="pinned or flex-joint"):
        from riser_cli.solvers.frequency_domain.kirk import check_applicable

        check_applicable(result.problem, "pinned", "free")


def _heaving(minimal, bottom: dict, tensioner: dict | None = None):
    minimal["environment"]["waves"] = {"type": "regular", "height": 4.0, "period": 8.0}
    minimal["vessel"] = {
        "motion": {
            "type": "rao",
            "raos": {
                "headings": [
                    {
                        "heading": 0,
                        "periods": [4, 20],
                        "heave": {"amplitude": [0.5, 0.5], "phase": [30, 30]},
                    }
                ]
            },
        }
    }
    if tensioner:
        minimal["vessel"]["tensioner"] = tensioner
    minimal["riser"]["bottom"] = bottom
    return resolve(minimal).case


def test_dynamic_tension_of_the_quasi_static_axial_model(minimal):
    """Heave Z = 0.5 m/m x 2 m = 1 m at 8 s. A hanging riser (free bottom, 5 t buffer of
    2 m^3) carries the inertia of what hangs below: at the top w^2 Z (m L + m_b + Ca rho V)
    by hand; a linear tensioner of 80 kN/m on a pinned riser changes the tension by k Z = 80 kN
    everywhere; a constant tensioner by nothing (1e-12)."""
    w = 2 * math.pi / 8.0
    hanging = dict(minimal)
    hanging["riser"] = dict(minimal["riser"], bottom_mass=5000.0, bottom_mass_volume=2.0)
    hanging["riser"].pop("top_tension")
    case = _heaving(hanging, {"connection": "free"})
    result = solve_frequency_domain(case, FrequencyDomainSettings(mesh=MeshSettings(elements=50)))
    section = case.riser.sections[0]
    mass = section.mass_per_length * section.length + 5000.0 + 1.0 * 1025.0 * 2.0
    top = result.methods[0].envelope.dynamic["effective_tension"][0]
    assert top == pytest.approx(w**2 * 1.0 * mass, rel=1e-12)
    assert result.methods[0].envelope.dynamic["effective_tension"][-1] == pytest.approx(
        w**2 * (5000.0 + 1025.0 * 2.0), rel=1e-12
    )
    linear = _heaving(
        dict(minimal), {"connection": "pinned"}, {"type": "linear", "stiffness": 8.0e4}
    )
    tension = solve_frequency_domain(
        linear, FrequencyDomainSettings(mesh=MeshSettings(elements=50))
    ).methods[0]
    assert tension.envelope.dynamic["effective_tension"] == pytest.approx(
        np.full(51, 8.0e4), rel=1e-12
    )
    constant = _heaving(dict(minimal), {"connection": "pinned"})
    none = solve_frequency_domain(
        constant, FrequencyDomainSettings(mesh=MeshSettings(elements=50))
    ).methods[0]
    assert np.all(none.envelope.dynamic["effective_tension"] == 0.0)
