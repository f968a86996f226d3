"""Shared command-line plumbing: consoles, error printing, exit codes."""

from __future__ import annotations

import sys
import traceback
from collections.abc import Callable

import typer
from rich.console import Console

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


def guarded(action: Callable[[], int]) -> None:
    """Run ``action``; turn user mistakes into exit code 2 and crashes into exit 3."""
    try:
        code = action()
    except CaseError as exc:
        print_problems(exc)
        raise typer.Exit(EXIT_BAD_INPUT) from None
    except AnalysisError as exc:
        # a valid case the solver cannot handle: the user changes the case, so exit 2
        err.print(f"error: {analysis_failure_text(exc)}", markup=False)
        raise typer.Exit(EXIT_BAD_INPUT) from None
    except typer.Exit:
        raise
    except KeyboardInterrupt:
        err.print("interrupted", markup=False)
        raise typer.Exit(130) from None
    except Exception as exc:  # noqa: BLE001 - last line of defence for users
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
