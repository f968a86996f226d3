"""Equivalent linearisation of the quadratic Morison drag on a relative velocity (kernel).

The drag per length ``f = c0 |u| u`` with ``c0 = 1/2 rho Cd D`` acts on the relative velocity
``u = U + u~(t)`` in the plane normal to the riser: a steady part U (the current) plus a
dynamic part u~ (waves minus the riser's velocity). A frequency-domain analysis replaces the
dynamic part of f by ``c0 G u~``, with a 2 x 2 tensor G [m/s] per station that depends on the
size of the motion, and iterates until G and the motion agree.

Two ways of choosing G, for the two kinds of excitation:

- **regular (harmonic) motion**, ``u~(theta) = Re[U~ exp(i theta)]`` over one cycle: the
  minimum mean-square-error (equivalent) linearisation ``G = <(f - <f>) u~^T> <u~ u~^T>^-1``,
  the cycle average written <.>. For a one-dimensional motion without current this is the
  energy-equivalent factor of Lorentz (1913), ``G = 8/(3 pi) |U~|``: the linear drag dissipates
  per cycle the same energy as the quadratic one. With a steady current the same formula gives
  the harmonic-balance coefficient of the fundamental (``2 |U|`` once |U| exceeds |U~|).
- **random (Gaussian) motion** with mean U and covariance Sigma: statistical linearisation
  (Atalik & Utku 1976), ``G = E[d(|u| u)/du] = E[|u| I + u u^T / |u|]``, equal to the
  mean-square-error form by Stein's lemma. For one dimension and no current it is Borgman's
  (1967) ``sqrt(8/pi) sigma``; with current it is ``2 E|u|`` (Borgman 1967, with mean).

A third, ``mean``, is the secant form ``G = <|u|> I`` of Kirk, Etok & Cooper (1979, eqs 28-30),
who replace ``|cos w t|`` by its mean 2/pi (``2/pi |U~|`` in one dimension, no current).

Where the dynamic motion has fewer than two dimensions (an in-line motion), the regular form
has no information about the direction without motion; there G takes the limit of the
mean-square-error form for a vanishing motion in quadrature, ``<2 sin^2(theta + alpha) J>``
with ``J = |u| I + u u^T / |u|`` the Jacobian of ``|u| u``.

Expectations over the Gaussian use Gauss-Legendre quadrature on [-8, 8] standard deviations
along the principal axes of Sigma, in two panels split where the relative velocity can vanish
(the kink of ``|u|``, at ``-mu/s`` standard deviations). The split is clipped to [-3, 3]: a
kink further out sits where the density is below 4e-3 of its peak and costs the rule less
than 5e-7, while a split at the truncation (a strong current, ``|U|`` beyond 8 standard
deviations) would leave one 16-point panel 16 standard deviations wide, whose weights sum to
1 - 6.6e-4. The weights are normalised to sum to one (the mass beyond 8 standard deviations is
1e-15), so that E[1] is exact and the rule tends to the point value as the motion vanishes.
The expectations are then accurate to about 5e-7 of the speed in one dimension, and G is a
continuous function of the mean and covariance: the drag iteration converges to tolerances
far below 1e-4. (The earlier split at the truncation made G of a current-dominated station
1.3e-3 too small and let it jump by 6.6e-4 whenever the rule of the minor axis changed, which
kept the residual of the drag iteration above 1e-4 on strongly current-dominated seas.)
"""

from __future__ import annotations

import math

import numpy as np

#: Lorentz's energy-equivalent factor on the amplitude of a harmonic velocity [-].
LORENTZ = 8.0 / (3.0 * math.pi)
#: Borgman's factor on the standard deviation of a zero-mean Gaussian velocity [-].
BORGMAN = math.sqrt(8.0 / math.pi)
#: Kirk et al. (1979): the mean of |cos w t| [-].
KIRK_MEAN = 2.0 / math.pi

#: Phases per cycle of the harmonic average: the |u|^3 integrand of the equivalent form errs
#: like P^-4, the kinked |u| of the secant form and of the null-direction limit like P^-2 (5e-5).
_PHASES = 256
#: Gauss-Legendre points on each side of the kink, per principal direction.
_GAUSS_POINTS = 16
#: Truncation of the Gaussian [standard deviations].
_TAIL = 8.0
#: Largest distance of the panel split from the mean [standard deviations] (module docstring).
_SPLIT = 3.0
#: Gauss-Legendre nodes and weights on [-1, 1] (computed once).
_LEGENDRE = np.polynomial.legendre.leggauss(_GAUSS_POINTS)


def _jacobian(u: np.ndarray) -> np.ndarray:
    """``|u| I + u u^T / |u|`` for u of shape (..., 2) -> (..., 2, 2) (0 at u = 0)."""
    speed = np.hypot(u[..., 0], u[..., 1])
    safe = np.where(speed > 0.0, speed, 1.0)
    outer = u[..., :, None] * u[..., None, :] / safe[..., None, None]
    eye = np.eye(2) * speed[..., None, None]
    return np.where((speed > 0.0)[..., None, None], eye + outer, 0.0)


def harmonic_linearisation(mean, amplitude, method: str = "equivalent") -> np.ndarray:
    """G [m/s] of a steady plus harmonic relative velocity, at n stations.

    Parameters
    ----------
    mean : array_like, shape (n, 2)
        Steady relative velocity U [m/s] (the current).
    amplitude : array_like, complex, shape (n, 2)
        Complex amplitude U~ of the dynamic relative velocity [m/s].
    method : {"equivalent", "mean"}
        Mean-square-error (Lorentz) or secant (Kirk et al. 1979) linearisation.

    Returns
    -------
    ndarray, shape (n, 2, 2)
        The dynamic drag per length is ``c0 G u~``.
    """
    mean = np.asarray(mean, dtype=float)
    amp = np.asarray(amplitude, dtype=complex)
    theta = 2.0 * math.pi * np.arange(_PHASES) / _PHASES
    dyn = (
        amp.real[:, None, :] * np.cos(theta)[None, :, None]
        - amp.imag[:, None, :] * np.sin(theta)[None, :, None]
    )  # (n, P, 2)
    u = mean[:, None, :] + dyn
    speed = np.hypot(u[..., 0], u[..., 1])
    if method == "mean":
        return speed.mean(axis=1)[:, None, None] * np.eye(2)[None]
    if method != "equivalent":
        raise ValueError(f"unknown drag linearisation {method!r}")
    force = speed[..., None] * u
    force = force - force.mean(axis=1, keepdims=True)
    a = np.einsum("npi,npj->nij", force, dyn) / _PHASES
    b = 0.5 * np.real(amp[:, :, None] * amp[:, None, :].conj())
    lam, vec = np.linalg.eigh(b)  # ascending
    out = np.zeros_like(a)
    big = lam[:, 1]
    for index in range(2):
        ok = lam[:, index] > 1e-10 * big
        e = vec[:, :, index]  # (n, 2)
        # range directions: A e e^T / lambda
        with np.errstate(divide="ignore", invalid="ignore"):
            part = (
                np.einsum("nij,nj,nk->nik", a, e, e)
                / np.where(ok, lam[:, index], 1.0)[:, None, None]
            )
        out += np.where(ok[:, None, None], part, 0.0)
    # directions without motion: limit of the error-minimising form (see module docstring)
    null = lam < (1e-10 * big)[:, None]
    if np.any(null):
        e1 = vec[:, :, 1]
        alpha = np.angle(np.einsum("ni,ni->n", e1, amp))
        moving = big > 0.0
        weight = np.where(
            moving[:, None], 2.0 * np.sin(theta[None, :] + alpha[:, None]) ** 2, 1.0
        )  # no motion at all: the tangent at the mean
        jac = np.einsum("np,npij->nij", weight, _jacobian(u)) / _PHASES
        for index in range(2):
            e = vec[:, :, index]
            part = np.einsum("nij,nj,nk->nik", jac, e, e)
            out += np.where(null[:, index, None, None], part, 0.0)
    return out


def _gauss_nodes(mu: np.ndarray, s: np.ndarray):
    """Standard-normal nodes and weights per station, split at the kink -mu/s. Shapes (n, 2m).

    The split is clipped to [-_SPLIT, _SPLIT] and the weights sum to one (module docstring).
    """
    x, w = _LEGENDRE
    with np.errstate(divide="ignore", invalid="ignore"):
        kink = np.where(s > 0.0, -mu / np.where(s > 0.0, s, 1.0), 0.0)
    kink = np.clip(kink, -_SPLIT, _SPLIT)
    lo_mid, lo_half = 0.5 * (kink - _TAIL), 0.5 * (kink + _TAIL)
    hi_mid, hi_half = 0.5 * (kink + _TAIL), 0.5 * (_TAIL - kink)
    nodes = np.concatenate(
        [
            lo_mid[:, None] + lo_half[:, None] * x[None, :],
            hi_mid[:, None] + hi_half[:, None] * x[None, :],
        ],
        axis=1,
    )
    weights = np.concatenate([lo_half[:, None] * w[None, :], hi_half[:, None] * w[None, :]], axis=1)
    weights = weights * np.exp(-0.5 * nodes**2)
    return nodes, weights / weights.sum(axis=1, keepdims=True)


def gaussian_linearisation(mean, covariance, method: str = "equivalent") -> np.ndarray:
    """G [m/s] of a Gaussian relative velocity with a mean, at n stations.

    Parameters
    ----------
    mean : array_like, shape (n, 2)
        Mean relative velocity U [m/s].
    covariance : array_like, shape (n, 2, 2)
        Covariance of the dynamic relative velocity [m^2/s^2].
    method : {"equivalent", "mean"}
        Statistical linearisation ``E[|u| I + u u^T/|u|]`` or the secant ``E|u| I``.

    Returns
    -------
    ndarray, shape (n, 2, 2)
    """
    mean = np.asarray(mean, dtype=float)
    cov = np.asarray(covariance, dtype=float)
    lam, vec = np.linalg.eigh(0.5 * (cov + np.swapaxes(cov, 1, 2)))
    s = np.sqrt(np.maximum(lam, 0.0))  # (n, 2)
    mu = np.einsum("nki,nk->ni", vec, mean)  # mean in principal coordinates
    x1, w1 = _gauss_nodes(mu[:, 1], s[:, 1])
    if np.all(s[:, 0] <= 1e-12 * np.maximum(s[:, 1], 1e-300)):
        # motion in one direction at every station: the minor axis is a single point
        x0, w0 = np.zeros((mu.shape[0], 1)), np.ones((mu.shape[0], 1))
    else:
        x0, w0 = _gauss_nodes(mu[:, 0], s[:, 0])
    u0 = mu[:, 0, None] + s[:, 0, None] * x0  # (n, a): minor-axis nodes
    u1 = mu[:, 1, None] + s[:, 1, None] * x1  # (n, b): major-axis nodes
    weight = w0[:, :, None] * w1[:, None, :]
    # velocities are far from overflow: sqrt of the squares (np.hypot is slower)
    speed = np.sqrt((u0 * u0)[:, :, None] + (u1 * u1)[:, None, :])
    mean_speed = np.einsum("nab,nab->n", weight, speed)
    if method == "mean":
        return mean_speed[:, None, None] * np.eye(2)[None]
    if method != "equivalent":
        raise ValueError(f"unknown drag linearisation {method!r}")
    # E[u_i u_j / |u|] with the weights over |u| (0 where u = 0, the limit of the integrand)
    np.divide(weight, speed, out=weight, where=speed > 0.0)
    weight[speed <= 0.0] = 0.0
    g = np.empty(mean.shape[:1] + (2, 2))
    g[:, 0, 0] = mean_speed + np.einsum("na,na->n", u0 * u0, weight.sum(axis=2))
    g[:, 1, 1] = mean_speed + np.einsum("nb,nb->n", u1 * u1, weight.sum(axis=1))
    g[:, 0, 1] = g[:, 1, 0] = np.einsum("na,na->n", u0, np.matmul(weight, u1[:, :, None])[..., 0])
    return np.einsum("nij,njk,nlk->nil", vec, g, vec)


def gaussian_mean_speed_1d(mean, std) -> np.ndarray:
    """``E|u|`` of u ~ N(mean, std^2), closed form: ``s sqrt(2/pi) exp(-m^2/2s^2) + m erf(m/(s sqrt 2))``."""
    m = np.asarray(mean, dtype=float)
    s = np.asarray(std, dtype=float)
    from scipy.special import erf

    with np.errstate(divide="ignore", invalid="ignore"):
        gauss = s * math.sqrt(2.0 / math.pi) * np.exp(-(m**2) / (2.0 * s**2))
        tail = m * erf(m / (s * math.sqrt(2.0)))
    return np.where(s > 0.0, gauss + tail, np.abs(m))
