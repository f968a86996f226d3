"""Time integration of ``M a + C v + (K + alpha(t) G) u = F(t, u, v)`` (pure numpy/scipy kernel).

The semi-discrete equations of a riser (beam elements or finite differences along it) are a
second-order system for the free DOFs with k columns (k = 2: the two horizontal directions,
which share M, C, K and G and are coupled only through F, the Morison drag). ``alpha(t) G`` is
a stiffness that changes in time (the geometric stiffness of a tension that varies with the
vessel heave: parametric excitation).

Schemes:

- :func:`generalized_alpha`: implicit generalized-alpha (Chung & Hulbert 1993, J. Appl. Mech.
  60, eqs 7-10 and 25) with the spectral radius at infinite frequency ``rho_inf``;
  ``rho_inf = 1`` is the energy-conserving trapezoidal rule (Newmark average acceleration),
  ``rho_inf < 1`` damps the highest, unresolved modes with second-order accuracy kept. The
  effective matrix is factorised once in banded Cholesky form (LAPACK ``pbtrf``) and reused;
  the state-dependent force F (drag) is iterated by fixed point on the right-hand side; with a
  tension varying in time the effective matrix is refactorised every step (cheap: the band is
  narrow).
- :func:`runge_kutta4`: the classical explicit 4-stage Runge-Kutta method, fixed step.
- :func:`runge_kutta45`: the adaptive Dormand-Prince 5(4) pair of :mod:`scipy.integrate`,
  sampled at a fixed output interval through its dense output.
- :func:`rk4_stable_step` and :func:`highest_angular_frequency`: the largest stable step of the
  explicit scheme from the highest eigenvalue of the system.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import overload

import numpy as np
import scipy.linalg
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.integrate import RK45
from scipy.linalg import lapack

from riser_cli.numerics.beam import to_banded_lower

try:  # scipy's compiled CSR kernel (private; :class:`PairOperator` falls back to ``@``)
    from scipy.sparse._sparsetools import csr_matvec as _csr_matvec
except ImportError:  # pragma: no cover - depends on the scipy build
    _csr_matvec = None

#: Called after every step (and at the start): ``observer(t, u, v)`` with arrays (n, k).
Observer = Callable[[float, np.ndarray, np.ndarray], None]
#: Called now and then while stepping: ``progress(t, t_end)`` [s].
Progress = Callable[[float, float], None]


class IntegrationError(RuntimeError):
    """The integration failed (a factorisation broke down or the solution diverged)."""


@dataclass(frozen=True)
class SecondOrderSystem:
    """``M a + C v + (K + alpha(t) G) u = F(t, u, v)`` for n DOFs and k columns.

    Attributes
    ----------
    mass, damping, stiffness : scipy.sparse matrix, shape (n, n)
        Symmetric banded M (positive definite), C and K.
    force : callable
        ``force(t, u, v) -> ndarray (n, k)``: every load, state-dependent ones included.
    bandwidth : int
        Half-bandwidth of M, C, K and G (3 for Hermite beam elements, 2 for finite differences).
    parametric_stiffness : scipy.sparse matrix or None
        G, the stiffness multiplied by ``parametric_factor(t)``.
    parametric_factor : callable or None
        ``alpha(t)`` [-].
    force_depends_on_state : bool
        False when F depends on t only (saves one force evaluation per implicit step).
    """

    mass: sp.spmatrix
    damping: sp.spmatrix
    stiffness: sp.spmatrix
    force: Callable[[float, np.ndarray, np.ndarray], np.ndarray]
    bandwidth: int
    parametric_stiffness: sp.spmatrix | None = None
    parametric_factor: Callable[[float], float] | None = None
    force_depends_on_state: bool = True

    @property
    def has_parametric(self) -> bool:
        """True when the stiffness changes in time."""
        return self.parametric_stiffness is not None and self.parametric_factor is not None


@dataclass(frozen=True)
class IntegrationStats:
    """What the stepping took.

    Attributes
    ----------
    steps : int
        Accepted steps.
    solves : int
        Back-substitutions with the factorised matrix (implicit) or mass matrix (explicit).
    factorisations : int
        Cholesky factorisations.
    force_evaluations : int
    max_iterations_reached : int
        Implicit steps whose fixed-point iteration stopped at the limit before converging.
    parametric_treatment : str
        ``none`` or ``refactorise`` (the effective matrix refactorised every step).
    """

    steps: int
    solves: int
    factorisations: int
    force_evaluations: int
    max_iterations_reached: int = 0
    parametric_treatment: str = "none"


class BandedCholesky:
    """Cholesky factor of a symmetric positive definite banded matrix, for repeated solves.

    Two right-hand-side columns (the two horizontal directions) are solved as one complex
    column ``x + i y`` (LAPACK ``zpbtrs`` on the real factor stored as complex): LAPACK's
    banded triangular solves go row by row, so one complex column costs little more than one
    real column, about 60 % of two. The complex column is a view of the C-ordered (n, 2) array,
    no copy.
    """

    def __init__(self, band: np.ndarray):
        factor, info = lapack.dpbtrf(band, lower=1)
        if info != 0:
            raise IntegrationError(
                f"the effective matrix is not positive definite (LAPACK dpbtrf info {info}): "
                "a negative effective tension or a time step far too large"
            )
        self.factor = np.asfortranarray(factor)
        self._complex: np.ndarray | None = None

    def solve(self, rhs: np.ndarray, overwrite: bool = False) -> np.ndarray:
        """``A^-1 rhs`` for rhs of shape (n,) or (n, k) (``overwrite``: rhs may be destroyed)."""
        if rhs.ndim == 2 and rhs.shape[1] == 2:
            if self._complex is None:
                self._complex = np.asfortranarray(self.factor.astype(complex))
            packed = np.ascontiguousarray(rhs, dtype=float)
            if not overwrite and packed is rhs:
                packed = packed.copy()
            x, info = lapack.zpbtrs(self._complex, packed.view(complex), lower=1, overwrite_b=1)
            if info != 0:
                raise IntegrationError(f"LAPACK zpbtrs failed (info {info})")
            return x.view(float)
        x, info = lapack.dpbtrs(self.factor, rhs, lower=1)
        if info != 0:
            raise IntegrationError(f"LAPACK dpbtrs failed (info {info})")
        return x


class PairOperator:
    """``A x`` for a fixed real sparse A and x of shape (n, 2): the two columns as one complex
    vector ``x_0 + i x_1`` (a view, no copy) times A stored complex. One pass over the nonzeros
    with two numbers each is about a third cheaper here than scipy's loop over two real
    columns; the arithmetic is the same (real times real and imaginary parts).

    Other column counts fall back to the real product. scipy's own ``@`` checks its operands
    on every call (a third of the product's time at these sizes); the compiled kernel it ends
    in (``csr_matvec``, private) is called directly when it is there, ``@`` otherwise.
    """

    def __init__(self, matrix: sp.spmatrix):
        self.real = sp.csr_matrix(matrix, dtype=float)
        self.real.sum_duplicates()
        self.complex = self.real.astype(complex)
        self.shape = self.real.shape
        c = self.complex
        self._args = (c.shape[0], c.shape[1], c.indptr, c.indices, c.data)

    def __matmul__(self, x: np.ndarray) -> np.ndarray:
        if x.ndim == 2 and x.shape[1] == 2:
            packed = np.ascontiguousarray(x, dtype=float).view(complex)[:, 0]
            if _csr_matvec is None:  # pragma: no cover - another scipy layout
                return (self.complex @ packed).view(float).reshape(-1, 2)
            m, n, indptr, indices, data = self._args
            out = np.zeros(m, dtype=complex)
            _csr_matvec(m, n, indptr, indices, data, packed, out)
            return out.view(float).reshape(-1, 2)
        return self.real @ x


def _mass_solver(mass: sp.spmatrix, bandwidth: int) -> Callable[[np.ndarray], np.ndarray]:
    """``M^-1 x``: elementwise for a diagonal (lumped) mass, banded Cholesky otherwise."""
    if (abs(sp.triu(mass, 1)).sum() == 0.0) if mass.nnz else True:
        inv = 1.0 / mass.diagonal()
        return lambda x: inv[:, None] * x if x.ndim == 2 else inv * x
    return BandedCholesky(to_banded_lower(mass, bandwidth)).solve


@dataclass(frozen=True)
class GeneralizedAlphaParameters:
    """Chung & Hulbert (1993) parameters from the spectral radius at infinite frequency."""

    alpha_m: float
    alpha_f: float
    beta: float
    gamma: float

    @classmethod
    def from_spectral_radius(cls, rho_inf: float) -> GeneralizedAlphaParameters:
        """Chung & Hulbert (1993) eq 25: optimal high-frequency dissipation for ``rho_inf``."""
        if not 0.0 <= rho_inf <= 1.0:
            raise ValueError(f"spectral radius must be in [0, 1], not {rho_inf}")
        alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0)
        alpha_f = rho_inf / (rho_inf + 1.0)
        gamma = 0.5 - alpha_m + alpha_f
        beta = 0.25 * (1.0 - alpha_m + alpha_f) ** 2
        return cls(alpha_m=alpha_m, alpha_f=alpha_f, beta=beta, gamma=gamma)


def _norm(x: np.ndarray) -> float:
    # einsum, not BLAS dot: a threaded BLAS wakes its threads for long vectors, which costs
    # milliseconds on a busy machine for a microsecond sum
    flat = x.reshape(-1)
    return math.sqrt(float(np.einsum("i,i->", flat, flat)))


def generalized_alpha(
    system: SecondOrderSystem,
    u0: np.ndarray,
    v0: np.ndarray,
    t0: float,
    dt: float,
    n_steps: int,
    observer: Observer | None = None,
    rho_inf: float = 0.9,
    tolerance: float = 1.0e-3,
    max_iterations: int = 10,
    progress: Progress | None = None,
) -> IntegrationStats:
    """Implicit generalized-alpha integration (Chung & Hulbert 1993) with a reused factorisation.

    Equilibrium is imposed at the intermediate times (Chung & Hulbert 1993 eq 7)::

        M a_{n+1-am} + C v_{n+1-af} + K u_{n+1-af} = F_{n+1-af}

    with Newmark's displacement and velocity updates (eqs 8-9). In terms of the unknown
    acceleration the step solves ``S a_{n+1} = rhs`` with the effective matrix
    ``S = (1-am) M + (1-af) gamma dt C + (1-af) beta dt^2 K`` factorised once. The force
    F(t, u, v) is evaluated at a predicted state (the acceleration extrapolated linearly from the
    last two steps), then iterated (fixed point, each iteration one back-substitution) until its
    change over the iteration is below ``tolerance`` times its change over the step
    (``max_iterations = 0``: the force of the predicted state only). With a parametric
    stiffness ``alpha(t) G`` the effective matrix changes every step and is refactorised
    (banded Cholesky, as cheap as a pair of back-substitutions for this narrow band).

    Parameters
    ----------
    system : SecondOrderSystem
    u0, v0 : ndarray, shape (n, k)
        Initial displacement and velocity.
    t0, dt : float
        Start time and step [s].
    n_steps : int
    observer : callable, optional
        ``observer(t, u, v)`` after every step and at t0.
    rho_inf : float
        Spectral radius at infinite frequency, 0 to 1 (1: no numerical dissipation).
    tolerance : float
        Change of the force over an iteration, relative to its change over the step, at which
        the iteration stops [-].
    max_iterations : int
        Fixed-point iterations per step at most (0: none).
    progress : callable, optional
        ``progress(t, t_end)``, about every 0.5 % of the steps.
    """
    p = GeneralizedAlphaParameters.from_spectral_radius(rho_inf)
    am, af, beta, gamma = p.alpha_m, p.alpha_f, p.beta, p.gamma
    m, c, k0 = system.mass.tocsr(), system.damping.tocsr(), system.stiffness.tocsr()
    u = np.array(u0, dtype=float, copy=True)
    v = np.array(v0, dtype=float, copy=True)
    bw = system.bandwidth
    c1, c2 = (1.0 - af) * gamma * dt, (1.0 - af) * beta * dt**2
    s0 = (1.0 - am) * m + c1 * c + c2 * k0
    s0_band = to_banded_lower(s0, bw)
    factor = BandedCholesky(s0_band)
    factorisations, solves, evaluations, unconverged = 1, 0, 0, 0
    g, alpha = _parametric(system)
    # a tension that changes in time changes S every step: refactorise it (the band is narrow,
    # so LAPACK pbtrf costs about as much as one back-substitution pair)
    g_band = to_banded_lower(g, bw) if g is not None else None
    # The mass matrix is eliminated from the right-hand side with the effective matrix itself:
    # (1 - am) M = S - c1 C - c2 K(t), so with rho = am / (1 - am)
    #     S a_{n+1} = F - am M a_n - C w1 - K w2 - G w3
    # becomes a_{n+1} = -rho a_n + S^-1 [F + C (rho c1 a_n - w1) + K (rho c2 a_n - w2)
    #                                      + G (rho c2 alpha_{n+1} a_n - w3)],
    # which needs one banded product with K (and G) per step instead of products with M, C,
    # K and G; a diagonal C (the drag's secant) is applied elementwise.
    rho = am / (1.0 - am)
    c_diagonal = abs(c - sp.diags(c.diagonal())).sum() == 0.0 if c.nnz else True
    # (n, k), not (n, 1): a broadcast product costs several times an elementwise one here
    c_diag = np.repeat(c.diagonal()[:, None], u.shape[1], axis=1) if u.ndim == 2 else c.diagonal()
    products = [k0] + ([g] if g is not None else []) + ([] if c_diagonal else [c])
    stacked = PairOperator(sp.hstack(products))

    # initial acceleration from equilibrium at t0
    f_n = system.force(t0, u, v)
    evaluations += 1
    k_u = k0 @ u if g is None else k0 @ u + alpha(t0) * (g @ u)
    a = _mass_solver(system.mass, bw)(f_n - c @ v - k_u)
    solves += 1
    if observer:
        observer(t0, u, v)
    t_end = t0 + n_steps * dt
    report_every = max(1, n_steps // 200)
    state_dependent = system.force_depends_on_state
    c_u, c_v = beta * dt**2, gamma * dt
    c_uhat, c_vhat = (0.5 - beta) * dt**2, (1.0 - gamma) * dt
    # Every vector a step needs before its solve is a linear combination of the state
    # (u, v, a_n, a_{n-1}): they come from one small matrix product (one call instead of
    # some twenty elementwise operations). Rows of ``combos``:
    #   K vector   rho c2 a - (1 - af) u_hat - af u
    #   G vector   rho c2 alpha_1 a - (1 - af) alpha_1 u_hat - af alpha_n u   (parametric)
    #   C vector   rho c1 a - w1, w1 = (1 - af) v_hat + af v                   (C diagonal)
    #   u_hat, v_hat (Newmark predictors) and the predicted state u_p, v_p
    #   (acceleration extrapolated linearly, a_p = 2 a_n - a_{n-1}).
    n_g = 1 if g is not None else 0
    ic = 1 + n_g  # the C vector row (the last of the product's rows when C is not diagonal)
    iu_hat, iv_hat, iu_p, iv_p = ic + 1, ic + 2, ic + 3, ic + 4
    n_rows = ic + 5
    coefficients = np.zeros((n_rows, 4))

    def _set_coefficients(alpha_n: float, alpha_1: float) -> None:
        q = coefficients
        # columns: u, v, a, a_previous
        q[0] = (-1.0, -(1.0 - af) * dt, rho * c2 - (1.0 - af) * c_uhat, 0.0)
        if n_g:
            q[1] = (
                -((1.0 - af) * alpha_1 + af * alpha_n),
                -(1.0 - af) * alpha_1 * dt,
                alpha_1 * (rho * c2 - (1.0 - af) * c_uhat),
                0.0,
            )
        q[ic] = (0.0, -1.0, rho * c1 - (1.0 - af) * c_vhat, 0.0)
        q[iu_hat] = (1.0, dt, c_uhat, 0.0)
        q[iv_hat] = (0.0, 1.0, c_vhat, 0.0)
        q[iu_p] = (1.0, dt, c_uhat + 2.0 * c_u, -c_u)
        q[iv_p] = (0.0, 1.0, c_vhat + 2.0 * c_v, -c_v)

    # rows multiplied by [K, G, C] side by side (C applied elementwise when diagonal)
    stacked_rows = ic if c_diagonal else ic + 1
    state = np.zeros((4,) + u.shape)
    state[0], state[1], state[2], state[3] = u, v, a, a
    combos = np.zeros((n_rows,) + u.shape)
    flat_state = state.reshape(4, -1)
    flat_combos = combos.reshape(n_rows, -1)
    scratch = np.empty_like(u)
    rhs = np.empty_like(u)
    alpha_1 = alpha(t0) if g is not None else 0.0
    _set_coefficients(alpha_1, alpha_1)
    for step in range(1, n_steps + 1):
        t1 = t0 + step * dt
        if g_band is not None:  # that is, g is not None
            alpha_n, alpha_1 = alpha_1, alpha(t1)
            band = s0_band + (c2 * alpha_1) * g_band
            factor = BandedCholesky(band)
            factorisations += 1
            _set_coefficients(alpha_n, alpha_1)
        np.dot(coefficients, flat_state, out=flat_combos)
        u_hat, v_hat = combos[iu_hat], combos[iv_hat]
        base = stacked @ combos[:stacked_rows].reshape(-1, u.shape[1])
        if c_diagonal:
            c_vec = combos[ic]
            c_vec *= c_diag
            base += c_vec
        np.multiply(f_n, af, out=scratch)
        base += scratch
        f_new = system.force(t1, combos[iu_p], combos[iv_p])
        evaluations += 1
        np.multiply(f_new, 1.0 - af, out=rhs)
        rhs += base
        a_new = factor.solve(rhs, overwrite=True)  # may be a view of rhs: rhs is not used again
        a = state[2]
        np.multiply(a, rho, out=scratch)
        a_new -= scratch
        solves += 1
        u_new = v_new = None
        if state_dependent:
            for iteration in range(max_iterations):
                u_new, v_new = u_hat + c_u * a_new, v_hat + c_v * a_new
                f_next = system.force(t1, u_new, v_new)
                evaluations += 1
                change = f_next - f_new
                f_new = f_next
                # converged when the iteration moves the force by less than ``tolerance`` of
                # its change over the step; the state it was evaluated at is the step's
                if _norm(change) <= tolerance * _norm(f_next - f_n):
                    break
                change *= 1.0 - af
                a_new += factor.solve(change, overwrite=True)
                u_new = v_new = None
                solves += 1
                if iteration == max_iterations - 1:
                    unconverged += 1
        # the new state: u, v from the Newmark updates, a_{n+1}, and a_n as the previous
        state[3] = a
        state[2] = a_new
        if u_new is None:
            np.multiply(a_new, c_u, out=state[0])
            state[0] += u_hat
            np.multiply(a_new, c_v, out=state[1])
            state[1] += v_hat
        else:
            state[0], state[1] = u_new, v_new
        u, v = state[0], state[1]
        f_n = f_new  # the force at the accepted state (or at t1 when it has no state)
        if observer:
            observer(t1, u, v)
        if step % report_every == 0:
            if not np.isfinite(u).all():
                raise IntegrationError(f"the solution diverged at t = {t1:.6g} s")
            if progress:
                progress(t1, t_end)
    if progress:
        progress(t_end, t_end)
    return IntegrationStats(
        steps=n_steps,
        solves=solves,
        factorisations=factorisations,
        force_evaluations=evaluations,
        max_iterations_reached=unconverged,
        parametric_treatment="refactorise" if g is not None else "none",
    )


def _no_parametric_factor(t: float) -> float:
    return 0.0


def _parametric(
    system: SecondOrderSystem,
) -> tuple[sp.csr_matrix | None, Callable[[float], float]]:
    """G in CSR form (None without a parametric stiffness) and its factor ``alpha(t)``."""
    if system.parametric_stiffness is None or system.parametric_factor is None:
        return None, _no_parametric_factor
    return system.parametric_stiffness.tocsr(), system.parametric_factor


def _acceleration_function(system: SecondOrderSystem):
    """``a(t, u, v) = M^-1 (F - C v - K(t) u)`` and the number of mass solves it made."""
    m_solve = _mass_solver(system.mass, system.bandwidth)
    c, k0 = system.damping.tocsr(), system.stiffness.tocsr()
    g, alpha = _parametric(system)

    def accel(t: float, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        r = system.force(t, u, v) - c @ v - k0 @ u
        if g is not None:
            r -= alpha(t) * (g @ u)
        return m_solve(r)

    return accel


def runge_kutta4(
    system: SecondOrderSystem,
    u0: np.ndarray,
    v0: np.ndarray,
    t0: float,
    dt: float,
    n_steps: int,
    observer: Observer | None = None,
    progress: Progress | None = None,
) -> IntegrationStats:
    """Classical 4-stage Runge-Kutta on the first-order form (u, v), fixed step ``dt`` [s].

    Stable only below :func:`rk4_stable_step` of the highest mode; the caller checks.
    """
    accel = _acceleration_function(system)
    u = np.array(u0, dtype=float, copy=True)
    v = np.array(v0, dtype=float, copy=True)
    if observer:
        observer(t0, u, v)
    t_end = t0 + n_steps * dt
    report_every = max(1, n_steps // 200)
    half = 0.5 * dt
    for step in range(1, n_steps + 1):
        t = t0 + (step - 1) * dt
        k1u, k1v = v, accel(t, u, v)
        k2u = v + half * k1v
        k2v = accel(t + half, u + half * k1u, k2u)
        k3u = v + half * k2v
        k3v = accel(t + half, u + half * k2u, k3u)
        k4u = v + dt * k3v
        k4v = accel(t + dt, u + dt * k3u, k4u)
        u = u + (dt / 6.0) * (k1u + 2.0 * k2u + 2.0 * k3u + k4u)
        v = v + (dt / 6.0) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)
        if observer:
            observer(t + dt, u, v)
        if step % report_every == 0:
            if not np.isfinite(u).all():
                raise IntegrationError(f"the solution diverged at t = {t + dt:.6g} s")
            if progress:
                progress(t + dt, t_end)
    if progress:
        progress(t_end, t_end)
    return IntegrationStats(
        steps=n_steps, solves=4 * n_steps, factorisations=1, force_evaluations=4 * n_steps
    )


def runge_kutta45(
    system: SecondOrderSystem,
    u0: np.ndarray,
    v0: np.ndarray,
    t0: float,
    t_end: float,
    sample_interval: float,
    observer: Observer | None = None,
    rtol: float = 1.0e-6,
    atol: float = 1.0e-9,
    progress: Progress | None = None,
) -> IntegrationStats:
    """Adaptive Dormand-Prince 5(4) (``scipy.integrate.RK45``), observed every ``sample_interval``.

    The observer sees the dense-output interpolant at t0, t0 + h, t0 + 2h, ... so that the
    statistics of the run are on a uniform time grid like those of the fixed-step schemes.
    """
    accel = _acceleration_function(system)
    shape = np.shape(u0)
    size = int(np.prod(shape))
    evaluations = 0

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        nonlocal evaluations
        evaluations += 1
        u = y[:size].reshape(shape)
        v = y[size:].reshape(shape)
        return np.concatenate([v.ravel(), accel(t, u, v).ravel()])

    y0 = np.concatenate([np.ravel(u0), np.ravel(v0)]).astype(float)
    solver = RK45(rhs, t0, y0, t_end, rtol=rtol, atol=atol, max_step=sample_interval)
    n_samples = int(round((t_end - t0) / sample_interval))
    next_index = 0
    steps = 0
    if observer:
        observer(t0, np.reshape(y0[:size], shape), np.reshape(y0[size:], shape))
    next_index = 1
    last_report = t0
    while solver.status == "running":
        message = solver.step()
        if solver.status == "failed":
            raise IntegrationError(f"RK45 failed at t = {solver.t:.6g} s: {message}")
        steps += 1
        dense = solver.dense_output()
        while next_index <= n_samples and t0 + next_index * sample_interval <= solver.t + 1e-12:
            ts = t0 + next_index * sample_interval
            y = dense(min(ts, solver.t))
            if observer:
                observer(ts, y[:size].reshape(shape), y[size:].reshape(shape))
            next_index += 1
        if not np.isfinite(solver.y).all():
            raise IntegrationError(f"the solution diverged at t = {solver.t:.6g} s")
        if progress and solver.t - last_report >= 0.005 * (t_end - t0):
            progress(solver.t, t_end)
            last_report = solver.t
    if progress:
        progress(t_end, t_end)
    return IntegrationStats(
        steps=steps, solves=evaluations, factorisations=1, force_evaluations=evaluations
    )


@overload
def rk4_amplification(z: complex) -> complex: ...


@overload
def rk4_amplification(z: np.ndarray) -> np.ndarray: ...


def rk4_amplification(z: complex | np.ndarray) -> complex | np.ndarray:
    """Stability function of classical RK4, ``R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24``."""
    return 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)))


def rk4_stable_step(angular_frequency: float, damping_ratio: float = 0.0) -> float:
    """Largest step [s] for which RK4 is stable on a mode of ``angular_frequency`` [rad/s].

    The mode's eigenvalues ``lambda = w (-zeta +- i sqrt(1 - zeta^2))`` (real for zeta >= 1)
    must satisfy ``|R(lambda dt)| <= 1``; found by bisection along the ray (the RK4 region is
    star-shaped about the origin). Undamped: ``dt = 2 sqrt(2) / w``.
    """
    if angular_frequency <= 0.0:
        return math.inf
    w, z = angular_frequency, max(0.0, damping_ratio)
    if z < 1.0:
        lambdas = [complex(-z * w, w * math.sqrt(1.0 - z * z))]
    else:
        root = w * math.sqrt(z * z - 1.0)
        lambdas = [complex(-z * w + root, 0.0), complex(-z * w - root, 0.0)]

    def stable(dt: float) -> bool:
        return all(abs(rk4_amplification(lam * dt)) <= 1.0 + 1e-12 for lam in lambdas)

    lo, hi = 0.0, 4.0 / min(abs(lam) for lam in lambdas if lam != 0) if any(lambdas) else 1.0
    while stable(hi):
        hi *= 2.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if stable(mid):
            lo = mid
        else:
            hi = mid
    return lo


def highest_angular_frequency(
    stiffness: sp.spmatrix, mass: sp.spmatrix, bandwidth: int, tolerance: float = 1.0e-6
) -> float:
    """Highest natural angular frequency [rad/s] of ``K x = w^2 M x`` (Lanczos, ARPACK).

    The largest eigenvalue of the pencil is well separated in beam models (the highest modes
    of the element), so the Lanczos iteration converges in a few dozen steps.
    """
    n = stiffness.shape[0]
    if n == 1:
        return math.sqrt(max(stiffness.toarray()[0, 0] / mass.toarray()[0, 0], 0.0))
    m_solve = _mass_solver(mass, bandwidth)
    k = stiffness.tocsr()
    if n <= 40:
        top = scipy.linalg.eigh(k.toarray(), mass.toarray(), eigvals_only=True)[-1]
        return math.sqrt(max(float(top), 0.0))
    minv = spla.LinearOperator((n, n), matvec=lambda x: m_solve(np.ravel(x)), dtype=float)
    value = spla.eigsh(
        k,
        k=1,
        M=mass.tocsc(),
        Minv=minv,
        which="LA",
        tol=tolerance,
        return_eigenvectors=False,
        maxiter=20 * n,
    )[0]
    return math.sqrt(max(float(value), 0.0))
