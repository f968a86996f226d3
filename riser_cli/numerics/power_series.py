"""Power-series (Frobenius) natural frequencies of a uniform tensioned beam, pinned at both ends.

Free lateral vibration v(s) e^{i w t} of a uniform beam-column whose effective tension falls
linearly along it (Kirk, Etok & Cooper 1979 eq 1 with the inertia term; Moghiseh et al. eq 3;
Huang & Dareing 1968)::

    EI v'''' - (T(s) v')' - m w^2 v = 0,    T(s) = T_0 - w_e s

has no singular point (the leading coefficient EI is constant), so every solution is a power
series that converges for all s. Writing v = sum_n c_n t^n about a point s_a (t = s - s_a,
T_a = T(s_a)) gives the four-term recurrence

    EI (n+1)(n+2)(n+3)(n+4) c_{n+4} = T_a (n+1)(n+2) c_{n+2} - w_e (n+1)^2 c_{n+1} + m w^2 c_n,

with c_0..c_3 free (the Frobenius exponents 0, 1, 2, 3 of Moghiseh eq 3).

Why not one series from top to bottom: in deep water the solutions grow like exp(s sqrt(T/EI))
(exp(1000) and more for a 3000 m riser), so a single series sums terms of 10^400 whose result
is of order one and double precision loses every digit. This kernel instead

1. re-expands the series at equally spaced points (analytic continuation), with pieces short
   enough (h (sqrt(T/EI) + (m w^2/EI)^(1/4) + (w_e/EI)^(1/3)) <= 1) that each series converges
   like 1/n! without cancellation, in scaled variables z_k = h^k v^(k) (all terms of order 1);
2. carries the two-dimensional space of solutions that meet the top conditions as its
   Pluecker coordinates (the 2x2 minors of the 4x2 solution matrix, the compound-matrix method
   of Ng & Reid 1979, J. Comput. Phys. 30), normalised piece by piece; the frequency equation
   of the pinned bottom is then one of these minors, and the growing exponentials cancel
   analytically instead of numerically.

The result is the exact solution of the differential equation to rounding error (no
discretisation), which is what the papers call the exact (Frobenius) frequencies.
"""

from __future__ import annotations

import math

import numpy as np

#: Terms of each local series: with the scaled growth rate <= 1 the tail is below 1e-25.
TERMS = 30
#: Largest number of pieces (an extremely stiff or long line would need more).
MAX_PIECES = 200_000

# pairs (i, j), i < j, indexing the six Pluecker coordinates of a 2-plane in R^4
_PAIRS = ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3))
_INDEX = {pair: k for k, pair in enumerate(_PAIRS)}
_I = np.array([p[0] for p in _PAIRS])
_J = np.array([p[1] for p in _PAIRS])


def _falling(n: np.ndarray, k: int) -> np.ndarray:
    """n (n - 1) ... (n - k + 1), the k-th derivative factor of t^n at t = 1."""
    out = np.ones_like(n, dtype=float)
    for i in range(k):
        out = out * (n - i)
    return out


_N = np.arange(TERMS + 4, dtype=float)
#: (4, TERMS + 4): z_k(1) = sum_n _DERIV[k, n] b_n for the scaled series coefficients b_n
_DERIV = np.stack([_falling(_N, k) for k in range(4)])


def transfer_matrices(p: np.ndarray, q: float, r: np.ndarray) -> np.ndarray:
    """Transfer matrices of the scaled state over pieces of unit scaled length.

    Parameters
    ----------
    p : ndarray
        Scaled tension at the start of each piece, T_a h^2 / EI [-] (any shape).
    q : float
        Scaled tension gradient w_e h^3 / EI [-].
    r : ndarray
        Scaled frequency m w^2 h^4 / EI [-], broadcastable with ``p``.

    Returns
    -------
    ndarray, shape p.shape + (4, 4)
        ``z(1) = Phi z(0)`` with z_k = h^k d^k v / ds^k.
    """
    p, r = np.broadcast_arrays(np.asarray(p, dtype=float), np.asarray(r, dtype=float))
    # b[n, ..., j]: scaled coefficients b_n = c_n h^n of the solution with z(0) = e_j (the term
    # index first, so that each step of the recurrence works on contiguous memory)
    b = np.zeros((TERMS + 4,) + p.shape + (4,))
    for j in range(4):
        b[j, ..., j] = 1.0 / math.factorial(j)
    pe, re = p[..., None], r[..., None]
    for n in range(TERMS):
        b[n + 4] = (
            pe * ((n + 1) * (n + 2)) * b[n + 2] - q * (n + 1) ** 2 * b[n + 1] + re * b[n]
        ) / ((n + 1) * (n + 2) * (n + 3) * (n + 4))
    # Phi[..., k, j] = sum_n DERIV[k, n] b[n, ..., j]
    return np.einsum("kn,n...j->...kj", _DERIV, b)


def compound(phi: np.ndarray) -> np.ndarray:
    """Second compound (6x6 matrix of 2x2 minors) of 4x4 matrices ``phi`` (..., 4, 4).

    ``C[a, b] = phi[i, k] phi[j, l] - phi[i, l] phi[j, k]`` for a = (i, j), b = (k, l), so that
    the Pluecker coordinates of a propagated 2-plane are ``C @ m`` (Cauchy-Binet).
    """
    a_ik = phi[..., _I[:, None], _I[None, :]]
    a_jl = phi[..., _J[:, None], _J[None, :]]
    a_il = phi[..., _I[:, None], _J[None, :]]
    a_jk = phi[..., _J[:, None], _I[None, :]]
    return a_ik * a_jl - a_il * a_jk


def piece_count(
    bending_stiffness: float,
    mass: float,
    tension_max: float,
    weight: float,
    length: float,
    omega_max: float,
) -> int:
    """Pieces needed so that every local series converges fast (scaled growth rate <= 1)."""
    rate = (
        math.sqrt(abs(tension_max) / bending_stiffness)
        + (mass * omega_max**2 / bending_stiffness) ** 0.25
        + (abs(weight) / bending_stiffness) ** (1.0 / 3.0)
    )
    return max(1, math.ceil(length * rate))


def pinned_determinant(
    omega: np.ndarray,
    bending_stiffness: float,
    mass: float,
    top_tension: float,
    weight: float,
    length: float,
) -> np.ndarray:
    """Frequency function of the pinned-pinned beam (zero at the natural frequencies).

    Parameters
    ----------
    omega : ndarray
        Angular frequencies [rad/s].
    bending_stiffness : float
        EI [N*m^2].
    mass : float
        Mass per length for dynamics m [kg/m].
    top_tension : float
        Effective tension at s = 0, T_0 [N].
    weight : float
        Effective weight per length w_e = -dT/ds [N/m].
    length : float
        Length L [m].

    Returns
    -------
    ndarray
        The minor v(L)-v''(L) of the normalised solution plane started with v = v'' = 0 at
        s = 0 (up to a positive factor): it changes sign at each natural frequency.
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    ei = bending_stiffness
    t_max = max(abs(top_tension), abs(top_tension - weight * length))
    pieces = piece_count(ei, mass, t_max, weight, length, float(np.max(omega)))
    if pieces > MAX_PIECES:
        raise ValueError(
            f"the power series would need {pieces:,} pieces (more than {MAX_PIECES:,}): the "
            "line is too slender for it"
        )
    h = length / pieces
    q = weight * h**3 / ei
    r = mass * omega**2 * h**4 / ei  # (n_omega,)
    p_all = (top_tension - weight * h * np.arange(pieces)) * h**2 / ei  # (pieces,)
    # solution plane at the top: spanned by e_1 (slope) and e_3 (third derivative)
    m = np.zeros((omega.size, 6))
    m[:, _INDEX[(1, 3)]] = 1.0
    chunk = max(1, 4096 // max(1, omega.size))
    for start in range(0, pieces, chunk):
        p = p_all[start : start + chunk]
        c = compound(transfer_matrices(p[None, :], q, r[:, None]))  # (n_omega, k, 6, 6)
        for k in range(p.size):
            m = np.einsum("wab,wb->wa", c[:, k], m)
            m /= np.linalg.norm(m, axis=1, keepdims=True)
    return m[:, _INDEX[(0, 2)]]


def _travel_time(mass: float, top_tension: float, weight: float, length: float) -> float:
    """Integral of sqrt(m / T) over the length (string wave travel time) [s], T clipped >= 0."""
    t0, t1 = max(top_tension, 0.0), max(top_tension - weight * length, 0.0)
    if abs(weight) * length < 1e-9 * max(t0, 1.0):
        return length * math.sqrt(mass / t0) if t0 > 0 else math.inf
    return abs(2.0 * math.sqrt(mass) * (math.sqrt(t0) - math.sqrt(t1)) / weight)


def pinned_frequencies(
    count: int,
    bending_stiffness: float,
    mass: float,
    top_tension: float,
    weight: float,
    length: float,
    xtol: float = 1e-13,
) -> np.ndarray:
    """The first ``count`` natural angular frequencies [rad/s] of the pinned-pinned beam.

    Roots of :func:`pinned_determinant` are bracketed by a scan whose step is an eighth of the
    larger of the string and the beam estimates of the spacing between modes (pi over the wave
    travel time; 3 (pi/L)^2 sqrt(EI/m)), then refined all together by the Illinois variant of
    regula falsi (superlinear, always bracketed) to a relative ``xtol``. Requires T(s) >= 0 up
    to the ends (no compression) and EI > 0.
    """
    if bending_stiffness <= 0 or mass <= 0 or length <= 0:
        raise ValueError("the power series needs EI, the mass and the length positive")
    bottom = top_tension - weight * length
    if min(top_tension, bottom) < -1e-9 * max(abs(top_tension), abs(bottom)):
        raise ValueError("the effective tension must not be negative")
    tau = _travel_time(mass, top_tension, weight, length)
    string_spacing = math.pi / tau if math.isfinite(tau) and tau > 0 else 0.0
    beam_spacing = 3.0 * (math.pi / length) ** 2 * math.sqrt(bending_stiffness / mass)
    step = max(string_spacing, beam_spacing) / 8.0
    args = (bending_stiffness, mass, top_tension, weight, length)

    lows: list[float] = []
    highs: list[float] = []
    f_lows: list[float] = []
    f_highs: list[float] = []
    lo = 0.5 * step
    f_lo = float(pinned_determinant(np.array([lo]), *args)[0])
    batch, scanned = 64, 0
    while len(lows) < count:
        grid = lo + step * np.arange(1, batch + 1)
        values = pinned_determinant(grid, *args)
        w_prev = np.concatenate(([lo], grid[:-1]))
        f_prev = np.concatenate(([f_lo], values[:-1]))
        change = np.nonzero(np.sign(values) != np.sign(f_prev))[0]
        for i in change[: count - len(lows)]:
            lows.append(w_prev[i])
            highs.append(grid[i])
            f_lows.append(f_prev[i])
            f_highs.append(values[i])
        lo, f_lo = float(grid[-1]), float(values[-1])
        scanned += batch
        if scanned > 400 * count + 1000:
            raise ValueError("the power-series frequency scan found too few roots")
    return _illinois(
        np.array(lows), np.array(highs), np.array(f_lows), np.array(f_highs), args, xtol
    )


def _illinois(a, b, fa, fb, args, xtol, iterations=200):
    """Refine brackets [a, b] of roots of :func:`pinned_determinant`, all at once."""
    active = np.ones(a.size, dtype=bool)
    for _ in range(iterations):
        idx = np.nonzero(active)[0]
        if idx.size == 0:
            break
        c = b[idx] - fb[idx] * (b[idx] - a[idx]) / (fb[idx] - fa[idx])
        fc = pinned_determinant(c, *args)
        flip = np.sign(fc) != np.sign(fb[idx])
        # the root lies between b and c: b becomes the other end
        a[idx[flip]], fa[idx[flip]] = b[idx[flip]], fb[idx[flip]]
        fa[idx[~flip]] *= 0.5  # Illinois: halve the stale end's value
        b[idx], fb[idx] = c, fc
        done = (np.abs(b[idx] - a[idx]) <= xtol * np.abs(b[idx])) | (fc == 0.0)
        active[idx[done]] = False
    return b
