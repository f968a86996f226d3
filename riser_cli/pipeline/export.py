"""``riser export``: a results directory as one workbook."""

from __future__ import annotations

import json
import os
from pathlib import Path

from riser_cli.case.errors import CaseError, Problem
from riser_cli.pipeline.outputs import XLSX_SIGNATURE, check_output_file
from riser_cli.reports.atomic import recover_directory, write_atomic
from riser_cli.reports.xlsx import directory_workbook


def check_results_directory(directory: str | os.PathLike) -> Path:
    """The directory as a Path, or a :class:`CaseError` when it holds no results."""
    path = Path(directory)
    recover_directory(path)  # a run killed while swapping its results in
    if not path.is_dir():
        raise CaseError([Problem("no such results directory", file=str(path))])
    if not (path / "summary.json").exists():
        raise CaseError(
            [
                Problem(
                    "not a results directory (no summary.json)",
                    file=str(path),
                    hint="give a directory written by riser run",
                )
            ]
        )
    return path


def read_summary(directory: Path) -> dict:
    """The ``summary.json`` of a results directory, or a :class:`CaseError` naming it."""
    path = Path(directory) / "summary.json"
    try:
        summary = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError, RecursionError) as exc:
        why = exc.strerror if isinstance(exc, OSError) else str(exc) or type(exc).__name__
        raise CaseError(
            [Problem(f"cannot read summary.json: {why}", file=str(path), hint=_RERUN)]
        ) from None
    if not isinstance(summary, dict):
        raise CaseError([Problem("summary.json is not a JSON object", file=str(path), hint=_RERUN)])
    return summary


_RERUN = "run the case again to write the directory anew"


def result_tables(directory: Path, summary: dict) -> list[str]:
    """The CSV files of a results directory: those its ``summary.json`` lists (the run's own
    files, whatever else the directory holds), else every ``*.csv`` in it."""
    files = summary.get("files")
    if isinstance(files, list) and all(isinstance(f, str) for f in files):
        names = [f for f in files if f.endswith(".csv") and "/" not in f and "\\" not in f]
        missing = [f for f in names if not (Path(directory) / f).is_file()]
        if missing:
            raise CaseError(
                [
                    Problem(
                        f"summary.json lists {missing[0]}, which is not in the directory",
                        file=str(directory),
                        hint=_RERUN,
                    )
                ]
            )
        return names
    return sorted(p.name for p in Path(directory).glob("*.csv"))


def export_xlsx(directory: str | os.PathLike, target: str | os.PathLike) -> Path:
    """Write the workbook of results ``directory`` to ``target`` (atomically).

    ``target`` is checked before the workbook is built: it must be writable, not a directory
    or a device, not a file of another kind, and not one of the files it is built from.
    """
    source = check_results_directory(directory)
    summary = read_summary(source)
    names = result_tables(source, summary)
    inputs = [source / "summary.json", *(source / name for name in names)]
    check_output_file(
        target, inputs, option="--xlsx", signature=XLSX_SIGNATURE, kind="an xlsx workbook"
    )
    try:
        data = directory_workbook(source, summary, names)
    except (OSError, UnicodeDecodeError) as exc:
        why = exc.strerror if isinstance(exc, OSError) else "a CSV file is not UTF-8 text"
        raise CaseError(
            [Problem(f"cannot read the results: {why}", file=str(source), hint=_RERUN)]
        ) from None
    try:
        return write_atomic(Path(target), data)
    except OSError as exc:
        raise CaseError(
            [Problem(f"cannot write the workbook: {exc.strerror or exc}", file=str(target))]
        ) from None
