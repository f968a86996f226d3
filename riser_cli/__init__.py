"""riser: marine riser analysis, text in and text out, and a Python API.

``import riser_cli as riser`` (docs/python-api.md)::

    case = riser.load_case("cases/api2j-500-20-1.yaml")
    res = riser.run(riser.vary(case, {"vessel.offset": 30.0}), only=["static"])
    res.summary["analyses"]["static"]["max_bending_stress_MPa"]

Names: :func:`load_case`, :func:`vary`, :func:`run` (a :class:`RunResult`),
:func:`run_batch` (a pandas DataFrame), :class:`CaseError` (bad input),
:class:`AnalysisError` (a solver failed on a valid case), ``__version__``; the numerical
kernels are in :mod:`riser_cli.numerics`.

Layers (imports point one way)::

    cli -> api -> batch -> pipeline -> {case, solvers, checks, reports} -> model, physics -> numerics

``numerics`` holds pure numerical kernels and imports nothing of the package; ``physics``
evaluates the model (section properties, tension, mesh); ``solvers`` are pure functions from
typed model objects to typed results; ``case`` is the only place that sees raw YAML data;
``reports`` write files and do no physics; ``api`` is what scripts call and the command line
is a thin shell over it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from riser_cli._version import __version__

if TYPE_CHECKING:
    from riser_cli import numerics
    from riser_cli.api import RunResult, load_case, run, run_batch, vary
    from riser_cli.case.errors import CaseError
    from riser_cli.case.loader import LoadedCase
    from riser_cli.model.errors import AnalysisError

__all__ = [
    "AnalysisError",
    "CaseError",
    "LoadedCase",
    "RunResult",
    "__version__",
    "load_case",
    "numerics",
    "run",
    "run_batch",
    "vary",
]

# imported on first use, so that ``import riser_cli`` (and the command line's start) stays light
_LAZY = {
    "AnalysisError": "riser_cli.model.errors",
    "CaseError": "riser_cli.case.errors",
    "LoadedCase": "riser_cli.case.loader",
    "RunResult": "riser_cli.api",
    "load_case": "riser_cli.api",
    "run": "riser_cli.api",
    "run_batch": "riser_cli.api",
    "vary": "riser_cli.api",
    "numerics": "riser_cli.numerics",
}


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'riser_cli' has no attribute {name!r}")
    import importlib

    imported = importlib.import_module(module)
    value = imported if module == f"riser_cli.{name}" else getattr(imported, name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
