"""Numerical failures of the solvers on a valid case, as :class:`AnalysisError` with advice.

The solvers use NumPy, SciPy and LAPACK; on an extreme but allowed case they can fail with a
singular matrix, an eigenvalue iteration that does not converge, or numbers that leave
floating-point range. :func:`solver_failure` says which analysis failed, what happened and what
to change, so the command line reports it as bad input (exit 2), not as a bug.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse.linalg import ArpackError, ArpackNoConvergence

from riser_cli.model.errors import AnalysisError
from riser_cli.numerics.time_integration import IntegrationError

#: Exceptions that mean "the numbers of this case defeat the solver", not "a bug in riser".
SOLVER_FAILURES: tuple[type[BaseException], ...] = (
    np.linalg.LinAlgError,
    ArpackError,
    ArpackNoConvergence,
    IntegrationError,
    OverflowError,
    FloatingPointError,
    ZeroDivisionError,
)

_ADVICE = {
    "singular": (
        "the system matrix is singular or too badly conditioned to solve",
        "check that the pipe properties (diameters, wall thickness, Young's modulus, mass) and "
        "the top tension are realistic and that the end connections hold the riser; a mesh "
        "with far fewer or far more elements can also help",
    ),
    "eigen": (
        "the eigenvalue solver did not converge",
        "ask for fewer modes, use a mesh of a few hundred elements, and check that the mass "
        "and stiffness of the sections are realistic",
    ),
    "range": (
        "a computed number left floating-point range (an overflow or a division by zero)",
        "some input is extreme for its key: check the magnitudes and units of the diameters, "
        "moduli, tensions, densities and loads",
    ),
    "diverged": (
        "the time integration failed",
        "use a smaller time step, a longer ramp, or check the loads and the mesh",
    ),
}


def is_solver_failure(exc: BaseException) -> bool:
    """True for the exceptions that mean "the numbers of this case defeat the solver".

    Those of :data:`SOLVER_FAILURES`, and SuperLU's ``RuntimeError("Factor is exactly
    singular")`` (SciPy raises no more specific type for it).
    """
    if isinstance(exc, SOLVER_FAILURES):
        return True
    return type(exc) is RuntimeError and "singular" in str(exc).lower()


def solver_failure(analysis: str, exc: BaseException) -> AnalysisError:
    """An :class:`AnalysisError` for the solver exception ``exc`` raised by ``analysis``."""
    if isinstance(exc, ArpackError | ArpackNoConvergence):
        kind = "eigen"
    elif isinstance(exc, np.linalg.LinAlgError) or type(exc) is RuntimeError:
        kind = "singular"
    elif isinstance(exc, IntegrationError):
        kind = "diverged"
    else:
        kind = "range"
    what, hint = _ADVICE[kind]
    detail = str(exc).strip()
    message = f"{what} ({type(exc).__name__}: {detail})" if detail else what
    return AnalysisError(message, analysis=analysis, hint=hint)
