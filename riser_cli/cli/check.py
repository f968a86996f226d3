"""``riser check``: run cases and compare their summary.json with stored baselines."""

from __future__ import annotations

import datetime as _dt
import json
import math
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from riser_cli._version import __version__
from riser_cli.cli.common import EXIT_FAILED, EXIT_OK, err, guarded, out
from riser_cli.cli.run import load_all, output_directories, print_warnings

if TYPE_CHECKING:
    from riser_cli.case import LoadedCase
    from riser_cli.model.results import CaseResults


def run_loaded(item: LoadedCase) -> CaseResults:
    """:func:`riser_cli.run` (the public API) laid out for the writers, imported when the
    cases are run (not at start)."""
    from riser_cli.api import run

    return run(item).laid_out


def _value(value) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, list):
        return "[" + ", ".join(_value(v) for v in value[:6]) + (", ...]" if len(value) > 6 else "]")
    return json.dumps(value)


def command(
    cases: list[Path] = typer.Argument(..., help="Case files (YAML).", show_default=False),
    baseline: Path | None = typer.Option(
        None,
        "--baseline",
        "-b",
        help="Baseline directory holding <case stem>/summary.json "
        "(default: expected/ beside each case file).",
    ),
    rtol: float = typer.Option(1e-6, "--rtol", help="Relative tolerance."),
    atol: float = typer.Option(1e-9, "--atol", help="Absolute tolerance."),
    update: bool = typer.Option(False, "--update", help="Rewrite the baselines from this run."),
    out_dir: Path | None = typer.Option(
        None, "--out", "-o", help="Where to write the run's results."
    ),
    show_all: bool = typer.Option(
        False, "--all", help="List every compared value, not only differences."
    ),
) -> None:
    """Run cases and compare summary.json with baselines; exit 1 on any difference."""

    def action() -> int:
        from rich.table import Table

        from riser_cli.case.errors import CaseError, Problem
        from riser_cli.pipeline import case_inputs, check_output_file, write_results
        from riser_cli.pipeline.regression import (
            baseline_path,
            compare,
            load_baseline,
            updated_baseline,
            write_baseline,
        )
        from riser_cli.reports.summary_json import summary_dict

        wrong = [
            Problem(f"must be a finite number >= 0, not {value}", path=(name,))
            for name, value in (("--rtol", rtol), ("--atol", atol))
            if not math.isfinite(value) or value < 0
        ]
        if wrong:
            raise CaseError(wrong)
        loaded = load_all(cases)
        directories = output_directories(cases, loaded, out_dir)
        targets = [baseline_path(baseline or path.parent / "expected", path) for path in cases]
        if update:
            inputs = [f for item in loaded for f in case_inputs(item)]
            for target in targets:
                check_output_file(target, inputs, option="--baseline")
        # every baseline is read (and refused when unusable) before anything is solved
        baselines = {
            target: load_baseline(target, strict=not update)
            for target in targets
            if target.exists()
        }
        failed = False
        for path, item, directory, target in zip(cases, loaded, directories, targets, strict=True):
            results = run_loaded(item)
            print_warnings(results)
            files = write_results(results, directory, plots=False)
            summary = summary_dict(results, [f.name for f in files])
            if update:
                old = baselines.get(target)
                date = _dt.date.today().isoformat()
                new, suspicious = updated_baseline(old, summary, __version__, date)
                write_baseline(target, new)
                out.print(f"updated {target}", markup=False)
                for key in suspicious:
                    err.print(
                        f"warning: {key} changed although {target} names an independent "
                        "source for it; check that source",
                        markup=False,
                    )
                continue
            if target not in baselines:
                err.print(
                    f"error: {path}: no baseline {target} (create it with --update)", markup=False
                )
                failed = True
                continue
            diffs = compare(baselines[target], summary, rtol, atol)
            bad = [d for d in diffs if d.fails]
            shown = diffs if show_all else [d for d in diffs if d.status != "ok"]
            if shown and out.is_terminal:
                table = Table(title=f"{path} vs {target}")
                for head in ("key", "expected", "actual", "rel. diff", "status"):
                    table.add_column(head, overflow="fold")
                for d in shown:
                    rel = "-" if d.relative is None else f"{d.relative:.2e}"
                    table.add_row(d.key, _value(d.expected), _value(d.actual), rel, d.status)
                out.print(table)
            elif shown:
                # plain, tab-separated lines when the output is not a terminal
                for d in shown:
                    rel = "-" if d.relative is None else f"{d.relative:.2e}"
                    print(f"{d.status}\t{d.key}\t{_value(d.expected)}\t{_value(d.actual)}\t{rel}")
            # which element of a list differs, and by how much
            for d in bad:
                if d.detail and isinstance(d.expected, list):
                    out.print(f"  {d.message}", markup=False, soft_wrap=True)
            compared = sum(1 for d in diffs if d.status != "new")
            verdict = "FAIL" if bad else "ok"
            out.print(
                f"{verdict} {path}: {compared} values compared, {len(bad)} beyond "
                f"rtol={rtol:g} atol={atol:g}",
                markup=False,
            )
            failed |= bool(bad)
        return EXIT_FAILED if failed else EXIT_OK

    guarded(action)
