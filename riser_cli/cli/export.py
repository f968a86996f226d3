"""``riser export``: write a results directory as one workbook."""

from __future__ import annotations

from pathlib import Path

import typer

from riser_cli.cli.common import EXIT_OK, guarded, out


def command(
    results_dir: Path = typer.Argument(
        ..., help="A results directory written by riser run.", show_default=False
    ),
    xlsx: Path | None = typer.Option(
        None,
        "--xlsx",
        help="Workbook to write: a summary sheet and one sheet per CSV table (units in the "
        "header row, numbers as numbers, frozen header).",
    ),
) -> None:
    """Export a results directory (summary.json and CSV tables) to a spreadsheet."""

    def action() -> int:
        from riser_cli.case.errors import CaseError, Problem
        from riser_cli.pipeline.export import export_xlsx

        if xlsx is None:
            raise CaseError([Problem("nothing to export", hint="give --xlsx FILE")])
        path = export_xlsx(results_dir, xlsx)
        out.print(f"wrote {path}", markup=False)
        return EXIT_OK

    guarded(action)
