"""Time-domain solver against closed forms and an independent frequency-domain solve.

Closed forms: the natural period of a uniform tensioned pinned-pinned beam (standards.md 5.1),
the Mathieu instability of a parametrically excited mode (growth rate eps w1 / 4 at twice the
natural frequency), the quasi-static tension of a heave compensator and of a hanging string.
Independent reference: the steady harmonic response from a direct complex solve
``(K + i w C - w^2 M) u = F`` on the same matrices (the comparisons with the frequency-domain
solver are in tests/consistency/test_time_domain_vs_frequency_domain.py). Each test states its
tolerance and why.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg as sl

from riser_cli.case import resolve
from riser_cli.model.analyses import (
    LiftSettings,
    MeshSettings,
    StructuralDamping,
    TimeDomainSettings,
)
from riser_cli.physics.dynamic_model import (
    MorisonLoads,
    PrecomputedKinematics,
    build_spatial_model,
    mass_below,
)
from riser_cli.physics.mesh import build_mesh
from riser_cli.physics.properties import discretise
from riser_cli.solvers.time_domain import (
    TimeDomainInputs,
    UnstableTimeStepError,
    solve_time_domain,
)

L, EI, T0, OD = 100.0, 3.0e7, 5.0e5, 0.5
MASS = 1025.0 * math.pi / 4 * OD**2  # neutrally buoyant: the tension is T0 everywhere


def uniform_case(drag=0.0, motion=None, tensioner=None, added_mass=0.0, current=None):
    """Uniform weightless pinned-pinned riser, constant tension T0 (standards.md 5.1 set-up)."""
    doc = {
        "name": "uniform",
        "environment": {"water_depth": L, "water_density": 1025.0},
        "riser": {
            "top_tension": T0,
            "top": {"connection": "pinned", "elevation": 0.0},
            "bottom": {"connection": "pinned"},
            "sections": [
                {
                    "length": L,
                    "outer_diameter": OD,
                    "inner_diameter": 0.0,
                    "bending_stiffness": EI,
                    "mass_per_length": MASS,
                    "added_mass_coefficient": added_mass,
                    "drag_coefficient": drag,
                }
            ],
        },
    }
    vessel = {}
    if motion:
        vessel["motion"] = {"type": "harmonic", **motion}
    if tensioner:
        vessel["tensioner"] = tensioner
    if vessel:
        doc["vessel"] = vessel
    if current is not None:
        doc["environment"]["current"] = {"profile": {"type": "uniform", "surface_speed": current}}
    return resolve(doc).case


def omega_n(n: int, tension: float = T0, mass: float = MASS) -> float:
    """Standards.md 5.1: pinned-pinned beam under constant tension."""
    k = n * math.pi / L
    return math.sqrt(k**4 * EI / mass + k**2 * tension / mass)


def mode_shape(case, settings, n: int = 1, amplitude: float = 0.1):
    """Initial (u, v) in mode n of the exact solution sin(n pi s / L), both directions."""
    line = discretise(case.riser, case.environment, build_mesh(case.riser, settings.mesh))
    model = build_spatial_model(case.riser, case.environment, line, settings.spatial)
    s = line.mesh.nodes
    u = np.zeros((model.n_dofs, 2))
    u[model.translation_dofs, 0] = amplitude * np.sin(n * math.pi * s / L)
    if model.rotation_dofs is not None:
        u[model.rotation_dofs, 0] = amplitude * n * math.pi / L * np.cos(n * math.pi * s / L)
    return u, np.zeros_like(u)


def measured_period(times: np.ndarray, values: np.ndarray) -> float:
    """Mean period from the upward zero crossings (linear interpolation between samples)."""
    up = np.flatnonzero((values[:-1] < 0.0) & (values[1:] >= 0.0))
    crossings = times[up] - values[up] * (times[up + 1] - times[up]) / (values[up + 1] - values[up])
    return float(np.mean(np.diff(crossings)))


FREE_VIBRATION = [
    # (scheme, spatial, elements, extra settings)
    ("implicit", "finite_element", 20, {"spectral_radius": 1.0}),
    ("implicit", "finite_element", 20, {"spectral_radius": 0.9}),
    ("rk4", "finite_element", 10, {}),
    ("rk45", "finite_element", 10, {}),
    ("implicit", "finite_difference", 40, {}),
]


@pytest.mark.parametrize("scheme,spatial,elements,extra", FREE_VIBRATION)
def test_free_vibration_period(scheme, spatial, elements, extra):
    """Free vibration in mode 1 oscillates at the closed-form period (standards.md 5.1).

    Tolerance 0.5 % (issue 6). The discretisation errors are far below it: Hermite elements
    give the mode-1 frequency to about 1e-7 with 10-20 elements, finite differences to 3e-4
    with 40 nodes (O(h^2)); generalized-alpha at T/100 lengthens the period by about
    (w dt)^2 / 12 = 3e-4; RK4 at its stable step is exact to 1e-8 for mode 1.
    """
    case = uniform_case()
    period = 2 * math.pi / omega_n(1)
    dt = period / 100 if scheme != "rk4" else None
    settings = TimeDomainSettings(
        mesh=MeshSettings(elements=elements),
        scheme=scheme,
        spatial=spatial,
        time_step=dt if scheme != "rk45" else period / 100,
        duration=(10 if scheme == "implicit" else 3) * period,
        ramp_duration=0.0,
        history_stations=(L / 2,),
        relative_tolerance=1e-8,
        **extra,
    )
    result = solve_time_domain(case, settings, initial=mode_shape(case, settings))
    mid = list(result.history_nodes).index(int(np.argmin(np.abs(result.line.mesh.nodes - L / 2))))
    measured = measured_period(result.history_times, result.histories["displacement_x"][:, mid])
    assert measured == pytest.approx(period, rel=0.005)
    # and far closer than the tolerance, as the error budget above says
    assert abs(measured / period - 1) < 1.5e-3


def _complex_steady_state(case, settings, omega, surge, load=None):
    """Direct complex solve (K + i w C - w^2 M) u = F on the solver's own matrices."""
    line = discretise(case.riser, case.environment, build_mesh(case.riser, settings.mesh))
    model = build_spatial_model(case.riser, case.environment, line, settings.spatial)
    from riser_cli.physics.dynamic_model import rayleigh_coefficients

    a, b = rayleigh_coefficients(settings.damping.ratio, settings.damping.periods)
    k, m = model.stiffness.toarray(), model.mass.toarray()
    c = a * m + b * k
    dyn = k + 1j * omega * c - omega**2 * m
    f, top = model.free, model.top_dof
    rhs = -dyn[np.ix_(f, [top])].ravel() * surge
    if load is not None:
        rhs = rhs + load[f]
    u = np.zeros(model.n_dofs, dtype=complex)
    u[top] = surge
    u[f] = sl.solve(dyn[np.ix_(f, f)], rhs)
    return model, u


def test_harmonic_top_motion_matches_complex_solve():
    """Drag off, 3 % Rayleigh damping, harmonic surge: the steady amplitudes equal |u| of the
    complex solve on the same matrices.

    Tolerance 2 % (issue 6); the expected error is generalized-alpha's amplitude and phase
    error at w dt = 2 pi / 100 (below 0.1 %) plus the remains of the start-up transient of the
    first mode after zeta w1 t = 5.3 decay times (e^-5.3 = 0.5 %); measured 0.34 % on the
    displacement amplitudes and 0.6 % on the largest bending moment.
    """
    period = 5.0
    case = uniform_case(motion={"period": period, "surge": {"amplitude": 1.0}})
    w1 = omega_n(1)
    settings = TimeDomainSettings(
        mesh=MeshSettings(elements=40),
        time_step=period / 100,
        duration=130.0,
        ramp_duration=2 * period,
        statistics_start=130.0 - 4 * period,
        damping=StructuralDamping(ratio=0.03, periods=(2 * math.pi / w1, 2 * math.pi / omega_n(4))),
    )
    result = solve_time_domain(case, settings)
    model, u = _complex_steady_state(case, settings, 2 * math.pi / period, 1.0)
    amplitude = np.abs(u[model.translation_dofs])
    env = result.envelopes["displacement_x"]
    measured = 0.5 * (env.maximum - env.minimum)
    assert np.max(np.abs(measured - amplitude)) <= 0.02 * amplitude.max()
    moment = np.abs(model.moment_map @ u)
    assert result.envelopes["bending_moment"].maximum.max() == pytest.approx(moment.max(), rel=0.02)
    # the finite-difference model against its own complex solve
    fd = TimeDomainSettings(**{**settings.__dict__, "spatial": "finite_difference"})
    result_fd = solve_time_domain(case, fd)
    model_fd, u_fd = _complex_steady_state(case, fd, 2 * math.pi / period, 1.0)
    env_fd = result_fd.envelopes["displacement_x"]
    assert (
        np.max(
            np.abs(
                0.5 * (env_fd.maximum - env_fd.minimum) - np.abs(u_fd[model_fd.translation_dofs])
            )
        )
        <= 0.02 * np.abs(u_fd).max()
    )


def test_fluid_kinematics_input_matches_complex_solve():
    """Round-2 plug: a uniform harmonic fluid acceleration given as precomputed kinematics
    drives the riser like the Morison inertia load rho (1 + Ca) A u_dot in a complex solve.

    Drag off, 3 % Rayleigh damping; tolerance 2 % as for the top motion (same error budget).
    The fluid velocity is given too but does nothing without drag.
    """
    period = 6.0
    case = uniform_case(added_mass=1.0)
    omega = 2 * math.pi / period
    settings = TimeDomainSettings(
        mesh=MeshSettings(elements=40),
        time_step=period / 100,
        duration=150.0,
        ramp_duration=2 * period,
        statistics_start=150.0 - 4 * period,
        damping=StructuralDamping(
            ratio=0.03,
            periods=(
                2 * math.pi / omega_n(1, mass=2 * MASS),
                2 * math.pi / omega_n(4, mass=2 * MASS),
            ),
        ),
    )
    line = discretise(case.riser, case.environment, build_mesh(case.riser, settings.mesh))
    nodes = np.arange(line.mesh.nodes.size)
    times = np.arange(0.0, 151.0, 0.01)
    acc_amp = 0.5
    acc = np.zeros((times.size, nodes.size, 2))
    acc[:, :, 0] = acc_amp * np.cos(omega * times)[:, None]
    vel = np.zeros_like(acc)
    vel[:, :, 0] = acc_amp / omega * np.sin(omega * times)[:, None]
    kin = PrecomputedKinematics(times, nodes, vel, acc)
    result = solve_time_domain(
        case, settings, TimeDomainInputs(kinematics=lambda _line: kin, periods=(period,))
    )
    model = build_spatial_model(case.riser, case.environment, line)
    loads = MorisonLoads(case.riser, case.environment, line)
    load = loads.inertia_operator(model.load_map) @ np.full(nodes.size, acc_amp)
    model, u = _complex_steady_state(case, settings, omega, 0.0, load=load)
    amplitude = np.abs(u[model.translation_dofs])
    env = result.envelopes["displacement_x"]
    assert np.max(np.abs(0.5 * (env.maximum - env.minimum) - amplitude)) <= 0.02 * amplitude.max()


def _mathieu_growth(omega_ratio: float, eps: float, periods: float = 20.0):
    """Amplitude growth of mode 1 under a heave-driven tension eps-modulation."""
    w1 = omega_n(1)
    delta_t = eps * MASS * w1**2 * (L / math.pi) ** 2
    heave = 1.0
    period = 2 * math.pi / (omega_ratio * w1)
    case = uniform_case(
        motion={"period": period, "heave": {"amplitude": heave, "phase": 90.0}},
        tensioner={"type": "linear", "stiffness": delta_t / heave},
    )
    t1 = 2 * math.pi / w1
    settings = TimeDomainSettings(
        mesh=MeshSettings(elements=20),
        time_step=t1 / 100,
        duration=periods * t1,
        ramp_duration=0.0,
        history_stations=(L / 2,),
        spectral_radius=1.0,
    )
    result = solve_time_domain(case, settings, initial=mode_shape(case, settings, amplitude=1e-3))
    mid = list(result.history_nodes).index(int(np.argmin(np.abs(result.line.mesh.nodes - L / 2))))
    x = result.histories["displacement_x"][:, mid]
    t = result.history_times
    return t, x, w1


def test_mathieu_instability_at_twice_the_natural_frequency():
    """Parametric excitation: a heave-driven tension at 2 w1 makes mode 1 grow as e^(mu t) with
    mu = eps w1 / 4 (first Mathieu tongue, q = eps / 2; undamped, no drag).

    eps = 0.1; the growth rate fitted to the peaks over 20 periods must be within 10 % of the
    small-eps theory, whose O(eps^2) corrections are about 1 %; and outside the tongue (the
    tension at 3 w1, and at 2 w1 (1 + eps)) the mode stays bounded (below 1.5 times its start).
    """
    eps = 0.1
    t, x, w1 = _mathieu_growth(2.0, eps)
    peaks = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])) + 1
    rate = np.polyfit(t[peaks], np.log(x[peaks]), 1)[0]
    assert rate == pytest.approx(eps * w1 / 4, rel=0.10)
    assert x[peaks[-1]] > 10 * 1e-3  # it really grew (theory: e^(pi) = 23 times)
    for ratio in (3.0, 2.0 * (1 + eps)):
        _, x_out, _ = _mathieu_growth(ratio, eps)
        assert np.max(np.abs(x_out)) < 1.5e-3, ratio


def test_compensator_tension_follows_heave_with_the_contract_sign():
    """Linear tensioner: T(t) = top_tension - f k stroke, stroke = -heave of the vessel, so the
    top tension rises by f k A when the vessel is at its highest (pull-type tensioner).

    Exact to round-off: the tension is quasi-static by construction (axial dynamics
    neglected); checked against f k A by hand and at the time of the highest heave.
    """
    k, f, amplitude, period = 8.0e4, 0.5, 2.0, 10.0
    case = uniform_case(
        motion={"period": period, "heave": {"amplitude": amplitude}},
        tensioner={"type": "linear", "stiffness": k, "compensator_factor": f},
    )
    settings = TimeDomainSettings(
        mesh=MeshSettings(elements=20), time_step=0.05, duration=60.0, ramp_duration=20.0
    )
    result = solve_time_domain(case, settings)
    env = result.envelopes["effective_tension"]
    assert env.maximum.max() == pytest.approx(T0 + f * k * amplitude, rel=1e-9)
    assert env.minimum.min() == pytest.approx(T0 - f * k * amplitude, rel=1e-9)
    t = result.history_times
    top = result.histories["effective_tension"][:, 0]
    after = t >= 20.0
    heave = amplitude * np.cos(2 * math.pi * t[after] / period)
    np.testing.assert_allclose(top[after] - T0, f * k * heave, atol=1e-6 * T0)


def test_hanging_string_tension_follows_heave_acceleration():
    """Free bottom (hanging riser with a buffer): the top tension changes by the heave
    acceleration times the mass hanging below (pipe, contents, buffer and its added mass),
    summed by hand here."""
    doc = {
        "name": "hanging",
        "environment": {"water_depth": 600.0, "water_density": 1025.0},
        "vessel": {"motion": {"type": "harmonic", "period": 8.0, "heave": {"amplitude": 1.5}}},
        "riser": {
            "top": {"connection": "pinned", "elevation": 0.0},
            "bottom": {"connection": "free"},
            "bottom_mass": 5000.0,
            "bottom_mass_volume": 1.0,
            "bottom_mass_added_mass_coefficient": 1.0,
            "contents_density": 1025.0,
            "sections": [
                {
                    "length": 500.0,
                    "outer_diameter": 0.3,
                    "inner_diameter": 0.25,
                    "mass_per_length": 150.0,
                    "drag_coefficient": 0.0,
                }
            ],
        },
    }
    case = resolve(doc).case
    settings = TimeDomainSettings(
        mesh=MeshSettings(elements=50), time_step=0.05, duration=60.0, ramp_duration=16.0
    )
    result = solve_time_domain(case, settings)
    total = 500.0 * (150.0 + 1025.0 * math.pi / 4 * 0.25**2) + 5000.0 + 1025.0 * 1.0
    acc = (2 * math.pi / 8.0) ** 2 * 1.5
    top_static = result.line.effective_tension[0]
    assert result.envelopes["effective_tension"].maximum[0] == pytest.approx(
        top_static + total * acc, rel=1e-6
    )
    line = result.line
    np.testing.assert_allclose(mass_below(case.riser, case.environment, line)[0], total, rtol=1e-12)


def test_rk4_refuses_an_unstable_time_step():
    """rk4 with a user step above the stable step stops with a clear message."""
    case = uniform_case()
    settings = TimeDomainSettings(
        mesh=MeshSettings(elements=10), scheme="rk4", time_step=0.05, duration=1.0
    )
    with pytest.raises(
        UnstableTimeStepError, match=r"time_step 0.05 s is above the largest stable step"
    ):
        solve_time_domain(case, settings)


def test_rk4_stable_step_estimate_is_sharp():
    """The stable-step estimate is the real limit: 5 % below it RK4 stays bounded over 2000
    steps, 10 % above it the highest mode grows without bound (so the refusal above is neither
    loose nor wrong). Checked on the bare kernel with the model's own matrices."""
    from riser_cli.numerics.time_integration import (
        IntegrationError,
        SecondOrderSystem,
        runge_kutta4,
    )
    from riser_cli.physics.dynamic_model import TensionVariation, rk4_stable_time_step

    case = uniform_case()
    line = discretise(
        case.riser, case.environment, build_mesh(case.riser, MeshSettings(elements=10))
    )
    model = build_spatial_model(case.riser, case.environment, line)
    f = model.free
    none = TensionVariation("none", np.zeros(line.mesh.nodes.size))
    stable, _ = rk4_stable_time_step(model, none, 0.0, (0.0, 0.0))
    k, m = model.stiffness.tocsr()[f][:, f], model.mass.tocsr()[f][:, f]
    system = SecondOrderSystem(m, 0 * m, k, lambda t, u, v: np.zeros_like(u), model.bandwidth)
    rng = np.random.default_rng(1)
    u0 = 1e-3 * rng.standard_normal((f.size, 2))
    peak = []
    runge_kutta4(
        system,
        u0,
        0 * u0,
        0.0,
        0.95 * stable,
        2000,
        observer=lambda t, u, v: peak.append(np.abs(u).max()),
    )
    assert max(peak) < 0.1
    with pytest.raises(IntegrationError, match="diverged"):
        runge_kutta4(system, u0, 0 * u0, 0.0, 1.1 * stable, 20000)


def test_lift_drives_the_cross_flow_direction_at_the_strouhal_frequency():
    """A uniform current along x with lift: the cross-flow (y) response oscillates at the
    shedding frequency St U / D (here off resonance), the in-line one does not."""
    speed, st = 1.0, 0.2
    case = uniform_case(drag=1.0, current=speed)
    f_s = st * speed / OD
    settings = TimeDomainSettings(
        mesh=MeshSettings(elements=20),
        time_step=0.02,
        duration=120.0,
        ramp_duration=10.0,
        statistics_start=60.0,
        lift=LiftSettings(coefficient=0.8, strouhal_number=st),
        history_stations=(L / 2,),
        damping=StructuralDamping(ratio=0.02, periods=(2 * math.pi / omega_n(1),)),
    )
    result = solve_time_domain(case, settings)
    psd_y = result.spectra["displacement_y"][:, 1]
    peak = result.spectrum_frequencies[int(np.argmax(psd_y))]
    assert peak == pytest.approx(f_s, rel=0.05)
    assert (
        result.envelopes["displacement_y"].std.max()
        > 10 * result.envelopes["displacement_x"].std.max()
    )
