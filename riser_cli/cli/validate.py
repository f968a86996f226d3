"""``riser validate``: check case files without solving."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import typer

from riser_cli.cli.common import EXIT_BAD_INPUT, EXIT_OK, err, guarded, out, print_problems

if TYPE_CHECKING:
    from riser_cli.case import LoadedCase


def load_case(path: Path) -> LoadedCase:
    """:func:`riser_cli.load_case` (the public API), imported when a case is read (not at
    ``riser`` start)."""
    from riser_cli.api import load_case as load

    return load(path)


def command(
    cases: list[Path] = typer.Argument(..., help="Case files (YAML).", show_default=False),
) -> None:
    """Validate case files: prints 'ok <file>' for each valid one, every problem otherwise."""

    def action() -> int:
        from riser_cli.case import CaseError

        code = EXIT_OK
        for path in cases:
            try:
                loaded = load_case(path)
            except CaseError as exc:
                print_problems(exc)
                code = EXIT_BAD_INPUT
                continue
            for warning in loaded.warnings:
                err.print(f"warning: {path}: {warning.text()}", markup=False)
            out.print(f"ok {path}", markup=False)
        return code

    guarded(action)
