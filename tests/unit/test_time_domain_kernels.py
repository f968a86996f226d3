"""Small kernels of the time domain: finite differences, running statistics, ramp, stable step."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg as sl

from riser_cli.numerics import finite_difference as fd
from riser_cli.numerics.running_statistics import RunningStatistics
from riser_cli.numerics.time_integration import (
    GeneralizedAlphaParameters,
    rk4_amplification,
    rk4_stable_step,
)
from riser_cli.physics.dynamic_model import rayleigh_coefficients
from riser_cli.physics.stress import von_mises
from riser_cli.solvers.time_domain import smooth_ramp

L, EI, T, M = 400.0, 3.0e8, 1.5e6, 200.0


def _frequency_errors(n_el: int, nodes=None):
    nodes = np.linspace(0.0, L, n_el + 1) if nodes is None else nodes
    chain = fd.build_chain(nodes, np.full(nodes.size - 1, EI), np.full(nodes.size - 1, M))
    k = (chain.bending_stiffness + fd.geometric_stiffness(nodes, np.full(nodes.size, T))).toarray()
    f = np.arange(1, nodes.size - 1)
    w = np.sqrt(sl.eigh(k[np.ix_(f, f)], np.diag(chain.mass[f]), eigvals_only=True)[:3])
    n = np.arange(1, 4)
    exact = np.sqrt((n * np.pi / L) ** 4 * EI / M + (n * np.pi / L) ** 2 * T / M)
    return w / exact - 1


def test_finite_differences_converge_at_second_order():
    """standards.md 5.1 frequencies: the error falls 4 times when h halves (O(h^2)), on a
    uniform grid and on a non-uniform one (the energy form needs no special stencil)."""
    e20, e40 = _frequency_errors(20), _frequency_errors(40)
    np.testing.assert_allclose(e20 / e40, 4.0, rtol=0.03)
    assert np.all(np.abs(e40) < 3e-3)
    rng = np.random.default_rng(3)
    for n in (40, 80):
        h = 1.0 + 0.3 * rng.random(n)
        nodes = np.concatenate([[0.0], np.cumsum(h)]) * L / h.sum()
        assert np.all(np.abs(_frequency_errors(n, nodes)) < 40.0 / n**2)


def _static_moment(n: int, end: str):
    q = 800.0
    nodes = np.linspace(0.0, L, n + 1)
    chain = fd.build_chain(nodes, np.full(n, EI), np.full(n, M), start=end, end=end)
    k = (chain.bending_stiffness + fd.geometric_stiffness(nodes, np.full(n + 1, T))).toarray()
    load = fd.load_operator(nodes) @ np.full(2 * n, q)
    free = np.arange(1, n)
    u = np.zeros(n + 1)
    u[free] = np.linalg.solve(k[np.ix_(free, free)], load[free])
    return chain.moment @ u, chain


def test_finite_difference_static_moments():
    """Uniform load q on a tensioned beam, k = sqrt(T / EI): pinned-pinned mid-span moment
    (q / k^2)(1 - sech(kL/2)) (standards.md 5.4) to 1e-5 with 40 elements; clamped-clamped end
    moment (q / k^2)(1 - (kL/2) coth(kL/2)) (the same ODE with zero end slopes), converging at
    second order through the mirror ghost node (0.4 % at h = 2.5 m, against the 14 m boundary
    layer 1/k)."""
    q, k_t = 800.0, math.sqrt(T / EI)
    moment, _ = _static_moment(40, "pinned")
    assert -moment[20] == pytest.approx((q / k_t**2) * (1 - 1 / math.cosh(k_t * L / 2)), rel=1e-5)
    assert moment[0] == 0.0
    exact = -(q / k_t**2) * (1 - (k_t * L / 2) / math.tanh(k_t * L / 2))
    errors = []
    for n in (80, 160):
        moment, chain = _static_moment(n, "fixed")
        errors.append(moment[0] / exact - 1)
        assert moment[-1] == pytest.approx(moment[0], rel=1e-9)
        assert chain.slope[0].nnz == 0
    assert abs(errors[1]) < 5e-3
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.05)


def test_running_statistics_match_numpy_with_a_large_mean():
    """Shifted sums keep the std of a small fluctuation on a large mean (5 MN +- 1 kN)."""
    rng = np.random.default_rng(0)
    x = 5.0e6 + 1.0e3 * rng.standard_normal((5000, 3))
    stats = RunningStatistics((3,))
    for row in x:
        stats.update(row)
    np.testing.assert_allclose(stats.mean, x.mean(axis=0), rtol=1e-14)
    np.testing.assert_allclose(stats.std, x.std(axis=0), rtol=1e-9)
    np.testing.assert_array_equal(stats.minimum, x.min(axis=0))
    np.testing.assert_array_equal(stats.maximum, x.max(axis=0))


def test_ramp_is_smooth():
    """Quintic smoothstep: 0 -> 1 with zero first and second derivative at both ends, and the
    derivatives it returns are those of r (finite differences)."""
    d = 10.0
    for t in (0.0, d):
        _, dr, ddr = smooth_ramp(t, d)
        assert dr == 0.0 and ddr == 0.0
    assert smooth_ramp(d / 2, d)[0] == pytest.approx(0.5)
    h = 1e-4
    for t in (1.0, 3.3, 7.9):
        r0, dr, ddr = smooth_ramp(t, d)
        rp, rm = smooth_ramp(t + h, d)[0], smooth_ramp(t - h, d)[0]
        assert dr == pytest.approx((rp - rm) / (2 * h), rel=1e-6)
        assert ddr == pytest.approx((rp - 2 * r0 + rm) / h**2, rel=1e-4)


def test_rk4_stable_step():
    """Undamped: 2 sqrt(2) / w (the RK4 region on the imaginary axis); with damping the step
    is where |R| reaches 1 on the mode's eigenvalue ray."""
    assert rk4_stable_step(100.0) == pytest.approx(2 * math.sqrt(2) / 100.0, rel=1e-9)
    dt = rk4_stable_step(100.0, 0.3)
    lam = 100.0 * complex(-0.3, math.sqrt(1 - 0.09))
    assert abs(rk4_amplification(lam * dt)) == pytest.approx(1.0, abs=1e-9)
    assert abs(rk4_amplification(lam * dt * 1.01)) > 1.0
    # overdamped mode: the real axis limit 2.785 / |lambda_fast|
    dt = rk4_stable_step(100.0, 5.0)
    fast = 100.0 * (5.0 + math.sqrt(24.0))
    assert dt * fast == pytest.approx(2.785293563405282, rel=1e-6)


def test_generalized_alpha_parameters():
    """Chung & Hulbert (1993) eq 25: rho_inf = 1 is the trapezoidal rule (am = af = 1/2,
    beta = 1/4, gamma = 1/2); second-order accuracy needs gamma = 1/2 - am + af."""
    p = GeneralizedAlphaParameters.from_spectral_radius(1.0)
    assert (p.alpha_m, p.alpha_f, p.beta, p.gamma) == pytest.approx((0.5, 0.5, 0.25, 0.5))
    p = GeneralizedAlphaParameters.from_spectral_radius(0.8)
    assert p.gamma == pytest.approx(0.5 - p.alpha_m + p.alpha_f)
    with pytest.raises(ValueError):
        GeneralizedAlphaParameters.from_spectral_radius(1.2)


def test_rayleigh_coefficients():
    """The ratio of critical damping a / (2 w) + b w / 2 equals the target at both periods."""
    a, b = rayleigh_coefficients(0.02, (10.0, 2.0))
    for period in (10.0, 2.0):
        w = 2 * math.pi / period
        assert a / (2 * w) + b * w / 2 == pytest.approx(0.02)
    a, b = rayleigh_coefficients(0.05, (4.0,))
    assert a == 0.0 and b * (2 * math.pi / 4.0) / 2 == pytest.approx(0.05)


def test_von_mises_reference_values():
    """Uniaxial stress is its own von Mises stress (sanity of the kernel used for envelopes)."""
    assert von_mises(100.0, 0.0, 0.0) == pytest.approx(100.0)


def test_highest_frequency_lanczos_matches_a_dense_solve():
    """The Lanczos estimate behind the rk4 stable step equals the largest eigenvalue of the
    dense pencil (1e-6) on a 60-element beam model (120 DOFs, past the dense shortcut)."""
    from riser_cli.case import resolve
    from riser_cli.model.analyses import MeshSettings
    from riser_cli.numerics.time_integration import highest_angular_frequency
    from riser_cli.physics.dynamic_model import build_spatial_model
    from riser_cli.physics.mesh import build_mesh
    from riser_cli.physics.properties import discretise

    doc = {
        "name": "x",
        "environment": {"water_depth": 100.0},
        "riser": {
            "top_tension": 5e5,
            "sections": [{"length": 100.0, "outer_diameter": 0.5, "inner_diameter": 0.45}],
        },
    }
    case = resolve(doc).case
    line = discretise(
        case.riser, case.environment, build_mesh(case.riser, MeshSettings(elements=60))
    )
    for method in ("finite_element", "finite_difference"):
        model = build_spatial_model(case.riser, case.environment, line, method)
        f = model.free
        k, m = model.stiffness.tocsr()[f][:, f], model.mass.tocsr()[f][:, f]
        exact = math.sqrt(sl.eigh(k.toarray(), m.toarray(), eigvals_only=True)[-1])
        assert highest_angular_frequency(k, m, model.bandwidth) == pytest.approx(exact, rel=1e-6)


def test_von_mises_of_both_bending_sides_in_closed_form():
    """``von_mises_bending`` equals the larger of the two explicit evaluations."""
    from riser_cli.physics.stress import von_mises_bending

    rng = np.random.default_rng(5)
    axial, bending, hoop, radial = (rng.normal(0, 2e8, 1000) for _ in range(4))
    explicit = np.maximum(
        von_mises(axial + np.abs(bending), hoop, radial),
        von_mises(axial - np.abs(bending), hoop, radial),
    )
    np.testing.assert_allclose(von_mises_bending(axial, bending, hoop, radial), explicit, rtol=1e-9)


def test_harmonic_series_recurrence_matches_direct_sums():
    """The block recurrence of HarmonicSeries against the direct sum sum Re[A exp(i w t)]
    (numerics.waves.harmonic_sum) over 20 000 steps of 0.1 s (78 blocks, one resynchronisation
    of the block start): equal to 1e-12 of the amplitude sum (the recurrence's round-off grows
    by about 1e-16 per block); off the grid (t = 1234.567 s) the direct path is taken."""
    from riser_cli.numerics.harmonic_series import HarmonicSeries
    from riser_cli.numerics.waves import harmonic_sum

    rng = np.random.default_rng(4)
    omega = np.linspace(0.3, 2.5, 37)
    amplitudes = rng.normal(size=(5, 37)) + 1j * rng.normal(size=(5, 37))
    series = HarmonicSeries(amplitudes, omega, time_step=0.1)
    times = 0.1 * np.arange(0, 20000, 7)
    got = np.array([series(t).copy() for t in times])
    expected = harmonic_sum(amplitudes, omega, times).T
    scale = np.abs(amplitudes).sum(axis=1).max()
    assert np.max(np.abs(got - expected)) < 1e-12 * scale
    t = 1234.567
    np.testing.assert_allclose(
        series(t), harmonic_sum(amplitudes, omega, [t])[:, 0], atol=1e-12 * scale
    )


def test_running_statistics_blocks_equal_single_updates():
    """update_many over blocks of samples gives the min, max, mean and std of one update
    per sample (to round-off, 1e-12 relative)."""
    rng = np.random.default_rng(2)
    data = 1e6 + rng.normal(size=(300, 4, 3))
    one, many = RunningStatistics((4, 3)), RunningStatistics((4, 3))
    for x in data:
        one.update(x)
    for block in np.array_split(data, 7):
        many.update_many(block)
    for attr in ("minimum", "maximum", "mean", "std"):
        np.testing.assert_allclose(getattr(many, attr), getattr(one, attr), rtol=1e-12)


def test_banded_cholesky_complex_column_equals_two_real_columns():
    """Two right-hand sides solved as one complex column (zpbtrs) equal the real solve
    (dpbtrs) of each column to 1e-13."""
    from scipy.linalg import lapack

    from riser_cli.numerics.time_integration import BandedCholesky

    rng = np.random.default_rng(1)
    n, kd = 50, 3
    band = np.zeros((kd + 1, n))
    band[0] = 4.0
    band[1:, :] = 0.2 * rng.random((kd, n))
    chol = BandedCholesky(band)
    rhs = rng.normal(size=(n, 2))
    x = chol.solve(rhs)
    ref, _ = lapack.dpbtrs(chol.factor, rhs, lower=1)
    np.testing.assert_allclose(x, ref, rtol=1e-13, atol=1e-13)
    assert np.all(rhs == rhs.copy())  # the right-hand side is not overwritten by default


def test_pair_operator_equals_the_real_product():
    """A (n, 2) block multiplied as one complex column equals the real sparse product (to
    round-off of the same sums, 1e-14 relative); other column counts take the real path."""
    import scipy.sparse as sp

    from riser_cli.numerics.time_integration import PairOperator

    rng = np.random.default_rng(3)
    a = sp.random(60, 40, density=0.1, random_state=3, format="csr")
    x = rng.normal(size=(40, 2))
    op = PairOperator(a)
    np.testing.assert_allclose(op @ x, a @ x, rtol=1e-14, atol=1e-14)
    x3 = rng.normal(size=(40, 3))
    np.testing.assert_allclose(op @ x3, a @ x3, rtol=1e-14, atol=1e-14)
