"""``riser report``: compare the summaries of several result directories (load cases).

Every number in ``analyses`` and ``checks`` of the ``summary.json`` files becomes a row with
one column per case; the governing case of a row is the one with the largest value, or the
smallest for minima (a key with a ``min`` word), and for PASS/FAIL flags the first failing
case (else the first whose check was not evaluated: its ``pass`` is null and shows as ``not
evaluated``); positions (``*_arc_length_m``) and factors have none. Wall times are left out.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from riser_cli.case.errors import CaseError, Problem
from riser_cli.model.checks import NOT_EVALUATED
from riser_cli.model.comparison import Comparison, ComparisonRow
from riser_cli.pipeline.export import check_results_directory, read_summary
from riser_cli.pipeline.regression import flatten
from riser_cli.reports.atomic import StagedDirectory, UnsafeOutput

#: The files of a comparison directory (they mark it as one ``riser report`` may replace).
COMPARISON_FILES = ("comparison.md", "comparison.csv")


def _rule(key: str) -> str:
    leaf = key.rsplit(".", 1)[-1]
    if leaf.endswith("arc_length_m") or leaf in ("design_factor", "safety_class_factor"):
        return "none"  # positions and factors: nothing governs
    return "min" if "min" in leaf.split("_") else "max"


def _governing(values: tuple, rule: str) -> int | None:
    if rule == "none":
        return None
    if rule == "fail":
        # the first failing case; else the first whose check was not evaluated (not a pass)
        failing = [i for i, v in enumerate(values) if v is False]
        if not failing:
            failing = [i for i, v in enumerate(values) if v == NOT_EVALUATED]
        return failing[0] if failing else None
    numbers = [(v, i) for i, v in enumerate(values) if isinstance(v, int | float)]
    if not numbers:
        return None
    if rule == "min":
        return min(numbers)[1]
    return max(numbers, key=lambda item: (item[0], -item[1]))[1]  # first case on a tie


def compare_directories(directories: Sequence[str | os.PathLike]) -> Comparison:
    """Read ``summary.json`` of each directory and build the comparison."""
    summaries = []
    for directory in directories:
        path = check_results_directory(directory)
        summaries.append(read_summary(path))
    leaves = []
    for summary in summaries:
        tree = {k: summary[k] for k in ("analyses", "checks") if k in summary}
        leaves.append(flatten(tree))
    keys: list[str] = []
    for leaf in leaves:
        for key in leaf:
            if key not in keys and not key.endswith("wall_time_s"):
                keys.append(key)
    rows = []
    for key in keys:
        values = tuple(leaf.get(key) for leaf in leaves)
        if key.startswith("checks.") and key.endswith(".pass"):
            # a null verdict is a check that was not evaluated: say so, never a blank or a pass
            values = tuple(
                NOT_EVALUATED if key in leaf and leaf[key] is None else v
                for v, leaf in zip(values, leaves, strict=True)
            )
            rows.append(ComparisonRow(key, values, _governing(values, "fail"), "fail"))
            continue
        if all(v is None or isinstance(v, str | list) for v in values):
            continue
        rule = "fail" if any(isinstance(v, bool) for v in values) else _rule(key)
        rows.append(ComparisonRow(key, values, _governing(values, rule), rule))
    labels = tuple(Path(d).name or str(d) for d in directories)
    titles = tuple(str(s.get("case", "")) for s in summaries)
    return Comparison(labels=labels, titles=titles, rows=tuple(rows))


def write_comparison(directory: str | os.PathLike, markdown: str, table: str) -> list[Path]:
    """Write ``comparison.md`` and ``comparison.csv`` into ``directory``, as a whole."""
    try:
        with StagedDirectory(Path(directory), markers=COMPARISON_FILES) as out:
            out.write_text(COMPARISON_FILES[0], markdown)
            out.write_text(COMPARISON_FILES[1], table)
    except (UnsafeOutput, OSError) as exc:
        why = str(exc) if isinstance(exc, UnsafeOutput) else exc.strerror or str(exc)
        problem = Problem(f"cannot write the comparison: {why}", file=str(directory))
        raise CaseError([problem]) from None
    return list(out.written)
