"""Linearised Morison drag: Lorentz, Borgman and their forms with a current, against closed
forms, energy balances and Monte Carlo estimates."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from riser_cli.numerics.drag_linearisation import (
    BORGMAN,
    LORENTZ,
    gaussian_linearisation,
    gaussian_mean_speed_1d,
    harmonic_linearisation,
)


def _harmonic(mean, amp, method="equivalent"):
    return harmonic_linearisation(np.array([mean], float), np.array([amp], complex), method)[0]


def test_lorentz_equals_the_energy_balance_of_a_harmonic_velocity():
    """u = U cos(wt): the quadratic drag dissipates c0 U^3 int |cos|^3 = c0 U^3 T 4/(3 pi) per
    cycle; the linear drag c0 G u dissipates c0 G U^2 T / 2; equal when G = 8/(3 pi) U (Lorentz
    1913). The kernel gives that G to 1e-7 (its 256-phase average), and the energies, integrated
    here by adaptive quadrature, agree to 1e-7."""
    amplitude = 1.7
    g = _harmonic([0.0, 0.0], [amplitude * np.exp(0.4j), 0.0])
    assert g[0, 0] == pytest.approx(LORENTZ * amplitude, rel=1e-7)
    quadratic = quad(lambda t: abs(amplitude * math.cos(t)) ** 3, 0, 2 * math.pi, limit=200)[0]
    linear = g[0, 0] * quad(lambda t: (amplitude * math.cos(t)) ** 2, 0, 2 * math.pi)[0]
    assert linear == pytest.approx(quadratic, rel=1e-7)
    assert LORENTZ == pytest.approx(8 / (3 * math.pi), rel=1e-15)


def test_harmonic_with_strong_current_is_the_tangent_in_line_and_secant_across():
    """|U| >= |u~|: |U + u|(U + u) = U^2 + 2 U u + u^2 has fundamental 2 |U| u in line, and a
    small cross-flow motion sees |U|: G = diag(2|U|, |U|) exactly (1e-9)."""
    g = _harmonic([3.0, 0.0], [1.0j, 0.0])
    assert g == pytest.approx(np.diag([6.0, 3.0]), abs=1e-9)


def test_kirk_mean_form_is_two_over_pi():
    """Kirk et al. (1979): |cos w t| -> 2/pi, so G = 2/pi |U~| I without current (1e-4, the
    kinked |cos| averaged over 256 phases)."""
    g = _harmonic([0.0, 0.0], [2.0, 0.0], method="mean")
    assert g == pytest.approx(np.eye(2) * 2 / math.pi * 2.0, rel=1e-4)


def test_circular_motion_has_constant_speed():
    """u~ = U (cos, sin): |u| = U always, so |u| u is linear: G = U I exactly."""
    g = _harmonic([0.0, 0.0], [1.3, 1.3j])
    assert g == pytest.approx(1.3 * np.eye(2), abs=1e-12)


def test_borgman_closed_form_and_monte_carlo():
    """Zero-mean Gaussian u, sigma 0.8: G = sqrt(8/pi) sigma (Borgman 1967), 1e-6 from the
    quadrature. Monte Carlo (2e6 samples, seed 3) of E[|u| u u] / E[u^2] agrees within 0.5 %
    (about 4 standard errors of that estimate)."""
    sigma = 0.8
    g = gaussian_linearisation(np.zeros((1, 2)), np.array([[[sigma**2, 0], [0, 0]]]))[0]
    assert g[0, 0] == pytest.approx(BORGMAN * sigma, rel=1e-6)
    u = np.random.default_rng(3).normal(0.0, sigma, 2_000_000)
    estimate = np.mean(np.abs(u) * u * u) / np.mean(u * u)
    assert g[0, 0] == pytest.approx(estimate, rel=5e-3)
    # a motion without a cross-flow part sees the mean speed across: E|u| = sqrt(2/pi) sigma
    assert g[1, 1] == pytest.approx(math.sqrt(2 / math.pi) * sigma, rel=1e-6)


def test_gaussian_with_current_is_twice_the_mean_speed():
    """u ~ N(U, s^2) in line: G = E[d(|u|u)/du] = 2 E|u| with the closed form
    E|u| = s sqrt(2/pi) exp(-U^2/2s^2) + U erf(U/(s sqrt 2)); 1e-6 for U/s from 0 to 3."""
    for mean in (0.0, 0.3, 1.0, 3.0):
        g = gaussian_linearisation(np.array([[mean, 0.0]]), np.array([[[1.0, 0], [0, 0]]]))[0]
        assert g[0, 0] == pytest.approx(2 * gaussian_mean_speed_1d(mean, 1.0), rel=1e-6)


def test_two_dimensional_gaussian_against_monte_carlo():
    """A current across an elliptic random motion: the statistical linearisation
    E[|u| I + u u^T/|u|] against a 2e6-sample Monte Carlo, and against the mean-square-error
    form E[f u~^T] E[u~ u~^T]^-1 (equal by Stein's lemma), within 0.5 %."""
    mean = np.array([0.4, -0.2])
    cov = np.array([[0.5, 0.2], [0.2, 0.3]])
    g = gaussian_linearisation(mean[None], cov[None])[0]
    rng = np.random.default_rng(11)
    d = rng.multivariate_normal(np.zeros(2), cov, 2_000_000)
    u = mean + d
    speed = np.hypot(u[:, 0], u[:, 1])
    f = speed[:, None] * u
    mse = ((f - f.mean(axis=0)).T @ d / len(d)) @ np.linalg.inv(d.T @ d / len(d))
    scale = np.abs(g).max()
    assert np.abs(g - mse).max() < 5e-3 * scale
    jac = np.eye(2) * speed.mean() + (u[:, :, None] * u[:, None, :] / speed[:, None, None]).mean(
        axis=0
    )
    assert np.abs(g - jac).max() < 5e-3 * scale


def test_gaussian_with_a_strong_current_is_twice_the_mean_speed():
    """As above for a current that dominates the motion, U/s from 3 to 1e4 (deep stations of a
    riser in current, short waves): 2 E|u| in closed form within 1e-6. Before the split of the
    quadrature was clipped to 3 sd and its weights normalised, U/s beyond 8 was 6.6e-4 low (a
    16-point panel 16 sd wide) and U/s = 7 1.3e-4 off."""
    for ratio in (3.0, 4.5, 6.0, 7.0, 8.0, 10.0, 30.0, 1e4):
        g = gaussian_linearisation(np.array([[ratio, 0.0]]), np.array([[[1.0, 0], [0, 0]]]))[0]
        assert g[0, 0] == pytest.approx(2 * gaussian_mean_speed_1d(ratio, 1.0), rel=1e-6), ratio
        # across the motion: E|u| itself
        assert g[1, 1] == pytest.approx(gaussian_mean_speed_1d(ratio, 1.0), rel=1e-6), ratio


def test_vanishing_motion_tends_to_the_tangent_whatever_the_other_stations():
    """A station whose motion vanishes against the current has the tangent of |u| u at the
    current, ``J = |U| I + U U^T/|U|`` (the limit of E[d(|u|u)/du]), to 1e-9 for a motion 1e-6
    of the current and exactly without motion; and each station's G depends on its own mean
    and covariance only: the same station computed next to an in-line (one-dimensional) or a
    two-dimensional motion gives the same G. Before the fix it was 1.3e-3 below J, and the
    rule of every station changed with the dimension of the others' motions (6.6e-4 jumps)."""
    current = np.array([0.98852083, -0.50524424])
    speed = np.linalg.norm(current)
    tangent = speed * np.eye(2) + np.outer(current, current) / speed
    tiny = np.array([[1.0, 0.3], [0.3, 0.2]]) * 1e-12 * speed**2
    for cov in (np.zeros((2, 2)), tiny, np.diag([1e-20, 1e-28])):
        g = gaussian_linearisation(current[None], cov[None])[0]
        assert np.abs(g - tangent).max() <= 1e-9 * speed, cov
    neighbours = {
        "in line": np.array([[0.5, 0.0], [0.0, 0.0]]),
        "two-dimensional": np.array([[0.5, 0.1], [0.1, 0.2]]),
    }
    station = np.diag([1e-20, 1e-28])
    alone = gaussian_linearisation(current[None], station[None])[0]
    for name, other in neighbours.items():
        both = gaussian_linearisation(np.stack([current, [0.3, 0.0]]), np.stack([station, other]))
        assert np.abs(both[0] - alone).max() <= 1e-12 * speed, name
