"""Fixed-point iteration of the drag linearisation, shared by the ``fe`` and ``kirk`` methods.

Each iteration solves the linear problem with the current drag tensors G (one 2 x 2 tensor per
node), forms the relative velocity ``u_w - i w v`` of the answer, linearises the quadratic drag
on it (regular: harmonic/Lorentz; random: Gaussian/Borgman over all components, with the
current as the mean velocity) and relaxes the update, ``G <- G + alpha (G_new - G)``: the first
alpha is the ``relaxation`` setting, the next ones follow Aitken's dynamic relaxation (Irons &
Tuck 1969), which damps the oscillation of a drag-dominated resonance (where the drag grows
with the response it limits) and speeds up a current-dominated drag. The residual is
``max_n ||G_new - G|| / max_n ||G_new||`` (Frobenius norms at the nodes); the iteration stops
when it falls below the tolerance and raises :class:`FrequencyDomainError` when it does not
within the iteration limit.

The map ``G -> G_new`` must be continuous for the iteration to get below a small tolerance: a
map that jumps by d near its fixed point leaves the residual cycling at about d, whatever the
relaxation (Aitken's, or an Anderson acceleration, extrapolates a smooth map). This is what
kept two samples of the mining riser's Monte Carlo design (Hs 2.0 m, Tp 4 s, current 1.41 m/s;
Hs 3.35 m, Tp 5.1 s, current 1.83 m/s) at a residual of 3e-4 to 5e-4 for 100 iterations
against a tolerance of 1e-4: short waves barely move the riser below the wave zone, the
current dominates the relative velocity there by 10^10, and the Gaussian quadrature of the
linearisation jumped by 6.6e-4 whenever the rule of the minor axis of the motion switched
(its split sat at the truncation, see :mod:`riser_cli.numerics.drag_linearisation`). With the
quadrature continuous those samples converge in 3 and 4 iterations, as typical seas do.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from riser_cli.numerics.drag_linearisation import gaussian_linearisation, harmonic_linearisation
from riser_cli.solvers.frequency_domain.problem import DynamicProblem, FrequencyDomainError

MIN_RELAXATION = 0.05
MAX_RELAXATION = 1.5


class LinearSolver(Protocol):
    """A method: solution of the linear problem for given drag tensors."""

    name: str

    def solve(self, tensor: np.ndarray) -> np.ndarray: ...

    def displacement(self, solution: np.ndarray) -> np.ndarray: ...


@dataclass(frozen=True)
class Linearised:
    """A converged solution.

    Attributes
    ----------
    solution : ndarray
        The method's unknowns (DOF amplitudes or modal amplitudes).
    tensor : ndarray, shape (n, 2, 2)
        The drag tensors G [m/s] the solution was computed with.
    iterations : int
        Linear solves after the first guess (0 without drag).
    residual : float
        Final relative change of G [-].
    """

    solution: np.ndarray
    tensor: np.ndarray
    iterations: int
    residual: float


def relative_velocity(problem: DynamicProblem, displacement: np.ndarray) -> np.ndarray:
    """Dynamic relative velocity ``u_w - i w v`` (n, k, 2) [m/s]."""
    return problem.fluid_velocity - 1j * problem.omega[None, :, None] * displacement


def linearise(problem: DynamicProblem, velocity: np.ndarray, method: str) -> np.ndarray:
    """Drag tensors G (n, 2, 2) of a relative velocity (n, k, 2): harmonic or Gaussian."""
    if problem.regular:
        return harmonic_linearisation(problem.current, velocity[:, 0, :], method)
    cov = 0.5 * np.real(np.einsum("nka,nkb->nab", velocity, velocity.conj()))
    return gaussian_linearisation(problem.current, cov, method)


def iterate(
    problem: DynamicProblem,
    solver: LinearSolver,
    method: str,
    max_iterations: int,
    tolerance: float,
    relaxation: float,
) -> Linearised:
    """Iterate the drag linearisation of ``solver`` to convergence (see module docstring)."""
    n = problem.nodes.size
    if not problem.has_drag:
        zero = np.zeros((n, 2, 2))
        return Linearised(solver.solve(zero), zero, 0, 0.0)
    tensor = linearise(problem, relative_velocity(problem, problem.rigid_body_estimate()), method)
    alpha = relaxation
    previous: np.ndarray | None = None
    residual = np.inf
    for iteration in range(1, max_iterations + 1):
        solution = solver.solve(tensor)
        new = linearise(problem, relative_velocity(problem, solver.displacement(solution)), method)
        step = new - tensor
        scale = float(np.max(np.linalg.norm(new, axis=(1, 2))))
        change = float(np.max(np.linalg.norm(step, axis=(1, 2))))
        residual = change / scale if scale > 0.0 else 0.0
        # a solver that lags part of the coupling (fe's split solve) must also have settled
        if residual <= tolerance and getattr(solver, "split_change", 0.0) <= tolerance:
            return Linearised(solution, tensor, iteration, residual)
        if previous is not None:
            # Aitken's dynamic relaxation (Irons & Tuck 1969): the factor that would have
            # cancelled the change of the step along its own direction
            diff = step - previous
            denominator = float(np.sum(diff * diff))
            if denominator > 0.0:
                alpha = -alpha * float(np.sum(previous * diff)) / denominator
                alpha = min(max(alpha, MIN_RELAXATION), MAX_RELAXATION)
        previous = step
        tensor = tensor + alpha * step
    raise FrequencyDomainError(
        f"method {solver.name}: the drag linearisation did not converge in {max_iterations} "
        f"iterations (residual {residual:.3g}, tolerance {tolerance:.3g})",
        "raise analyses.frequency_domain.max_iterations or lower relaxation; a resonance "
        "dominated by drag converges slowly",
    )
