"""The comparison of load cases (``riser report``) as Markdown and CSV text; no physics."""

from __future__ import annotations

import csv
import io
import json

from riser_cli.model.comparison import Comparison

_RULES = {
    "max": "largest",
    "min": "smallest",
    "fail": "first FAIL (else first not evaluated)",
    "none": "–",
}


def _cell(value) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "PASS" if value else "FAIL"
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, list):
        return json.dumps(value)
    if value == "not evaluated":
        return "NOT EVALUATED"
    return str(value)


def comparison_markdown(comparison: Comparison) -> str:
    """Markdown: the cases, then one row per quantity with the governing case."""
    lines = ["# Load-case comparison", "", "| label | case |", "|---|---|"]
    lines += [f"| {a} | {b} |" for a, b in zip(comparison.labels, comparison.titles, strict=True)]
    lines += ["", "| quantity | " + " | ".join(comparison.labels) + " | governing case | rule |"]
    lines.append("|---|" + "---|" * (len(comparison.labels) + 2))
    for row in comparison.rows:
        cells = [_cell(v) for v in row.values]
        if row.governing is not None:
            cells[row.governing] = f"**{cells[row.governing]}**"
        governing = "–" if row.governing is None else comparison.labels[row.governing]
        lines.append(
            f"| `{row.key}` | " + " | ".join(cells) + f" | {governing} | {_RULES[row.rule]} |"
        )
    return "\n".join(lines) + "\n"


def comparison_csv(comparison: Comparison) -> str:
    """CSV: quantity, one column per case, governing_case, governing_value, rule."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["quantity", *comparison.labels, "governing_case", "governing_value", "rule"])
    for row in comparison.rows:
        values = [_cell(v) for v in row.values]
        if row.governing is None:
            governing, value = "", ""
        else:
            governing, value = comparison.labels[row.governing], values[row.governing]
        writer.writerow([row.key, *values, governing, value, row.rule])
    return buffer.getvalue()
