"""Shared command-line plumbing: consoles, error printing, exit codes.

Every ``riser`` module imports only typer, rich and this module at start: ``riser --help``
lists the commands without loading the case layer, the pipeline or the numerical libraries
(scipy, pandas, matplotlib). Each command imports what it needs when it runs
(``benchmarks/cli_start.py`` times the start, ``tests/unit/test_architecture.py`` checks it).
"""

from __future__ import annotations

import sys
import traceback
from collections.abc import Callable
from typing import TYPE_CHECKING, cast

import typer
from rich.console import Console

if TYPE_CHECKING:
    from riser_cli.case.errors import CaseError
    from riser_cli.model.errors import AnalysisError

#: Exit codes: 0 ok, 1 a check failed (differences, design checks), 2 bad input, 3 internal error.
EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_INTERNAL = 0, 1, 2, 3

out = Console(highlight=False, soft_wrap=True)
err = Console(stderr=True, highlight=False, soft_wrap=True)


class State:
    """Global options."""

    debug: bool = False


def print_problems(error: CaseError) -> None:
    """One line per problem on stderr."""
    for problem in error.problems:
        err.print(f"error: {problem.text()}", markup=False)


def analysis_failure_text(exc: AnalysisError) -> str:
    """``case.yaml: analyses.static: the analysis failed: ... (what to change)`` on one line."""
    where = f"analyses.{exc.analysis}" if exc.analysis else "analyses"
    text = f"{exc.file or '<case>'}: {where}: the analysis failed: {exc.message}"
    return text + (f" ({exc.hint})" if exc.hint else "")


def _is_a(exc: BaseException, name: str) -> bool:
    """True when ``exc`` is an instance of the package's exception class ``name``.

    Matched by class name, not ``isinstance``, so that nothing is imported here: a command that
    needs none does not load the case layer, and an import that failed is not tried again while
    its error is being reported.
    """
    return any(
        cls.__name__ == name and cls.__module__.startswith("riser_cli.")
        for cls in type(exc).__mro__
    )


def guarded(action: Callable[[], int]) -> None:
    """Run ``action``; turn user mistakes into exit code 2 and crashes into exit 3."""
    try:
        code = action()
    except typer.Exit:
        raise
    except KeyboardInterrupt:
        err.print("interrupted", markup=False)
        raise typer.Exit(130) from None
    except Exception as exc:  # noqa: BLE001 - last line of defence for users
        if _is_a(exc, "CaseError"):
            print_problems(cast("CaseError", exc))
            raise typer.Exit(EXIT_BAD_INPUT) from None
        if _is_a(exc, "AnalysisError"):
            # a valid case the solver cannot handle: the user changes the case, so exit 2
            failure = analysis_failure_text(cast("AnalysisError", exc))
            err.print(f"error: {failure}", markup=False)
            raise typer.Exit(EXIT_BAD_INPUT) from None
        if State.debug:
            traceback.print_exc()
        else:
            err.print(
                f"internal error: {type(exc).__name__}: {exc}. This is a bug in riser; rerun "
                "with --debug for the traceback and report it.",
                markup=False,
            )
        raise typer.Exit(EXIT_INTERNAL) from None
    raise typer.Exit(code)


def is_terminal() -> bool:
    """True when stderr is an interactive terminal (progress bars only then)."""
    return sys.stderr.isatty()
