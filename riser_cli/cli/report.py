"""``riser report``: compare several result directories (load cases)."""

from __future__ import annotations

from pathlib import Path

import typer

from riser_cli.cli.common import EXIT_OK, guarded, out


def command(
    results_dirs: list[Path] = typer.Argument(
        ..., help="Result directories written by riser run (one per load case).", show_default=False
    ),
    out_dir: Path = typer.Option(
        Path("comparison"),
        "--out",
        "-o",
        help="Directory for comparison.md and comparison.csv.",
    ),
) -> None:
    """Compare load cases: the governing case per quantity, as Markdown and CSV."""

    def action() -> int:
        from riser_cli.pipeline import check_output_directory
        from riser_cli.pipeline.compare import (
            COMPARISON_FILES,
            compare_directories,
            write_comparison,
        )
        from riser_cli.reports.comparison import comparison_csv, comparison_markdown

        inputs = [Path(d) / "summary.json" for d in results_dirs]
        check_output_directory(out_dir, inputs, markers=COMPARISON_FILES)
        comparison = compare_directories(results_dirs)
        markdown = comparison_markdown(comparison)
        write_comparison(out_dir, markdown, comparison_csv(comparison))
        print(markdown, end="")
        out.print(f"wrote {out_dir}/comparison.md and comparison.csv", markup=False)
        return EXIT_OK

    guarded(action)
