"""``report.md``: the human report, rendered from the analyses' report blocks."""

from __future__ import annotations

import math

import numpy as np

from riser_cli.model.quantities import QUANTITIES, to_output, unit_of
from riser_cli.model.results import (
    AnalysisOutput,
    CaseResults,
    Code,
    FigureRef,
    KeyFigures,
    Notes,
    Paragraph,
    Strong,
    Table,
    TableBlock,
    Text,
    TextTable,
)
from riser_cli.reports.atomic import OutputDirectory
from riser_cli.reports.provenance import one_line

NAME = "markdown"


def fmt(value: float) -> str:
    """Four significant digits, plain notation for ordinary magnitudes."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    value = float(value)
    if value == 0.0:
        return "0"
    magnitude = abs(value)
    if 1e-3 <= magnitude < 1e6:
        digits = max(0, 3 - int(math.floor(math.log10(magnitude))))
        return f"{value:,.{digits}f}"
    return f"{value:.4g}"


def _header(quantity: str, statistic: str | None = None) -> str:
    unit = unit_of(quantity).label
    name = quantity.replace("_", " ") + (f" {statistic.replace('_', ' ')}" if statistic else "")
    return f"{name} [{unit}]" if unit and unit != "-" else name


def table_markdown(
    table: Table, max_rows: int | None = None, headers: tuple[str, ...] | None = None
) -> str:
    """Markdown table in output units (the columns named by their CSV ``headers``, or all)."""
    columns = table.columns
    if headers is not None:
        columns = tuple(table.column(h) for h in headers)
    heads = [c.label or _header(c.quantity, c.statistic) for c in columns]
    lines = ["| " + " | ".join(heads) + " |", "|" + "---|" * len(heads)]
    rows = table.n_rows if max_rows is None else min(max_rows, table.n_rows)
    converted = [
        c.values if c.is_text else to_output(np.asarray(c.values, dtype=float), c.quantity)
        for c in columns
    ]
    for r in range(rows):
        cells = [_text_cell(v[r]) if isinstance(v, tuple) else fmt(v[r]) for v in converted]
        lines.append("| " + " | ".join(cells) + " |")
    if rows < table.n_rows:
        lines.append(f"\n({rows} of {table.n_rows} rows; all in `{table.name}.csv`)")
    return "\n".join(lines)


def _text_cell(value) -> str:
    """A text cell on one line, its ``|`` escaped (a name must not split a table row)."""
    return one_line(str(value)).replace("|", "\\|")


def inline_markdown(text: Text) -> str:
    """Mark-up of a paragraph's runs: emphasis in ``**``, typed names in backticks."""
    if isinstance(text, str):
        return text
    parts = []
    for part in text:
        if isinstance(part, Strong):
            parts.append(f"**{part.text}**")
        elif isinstance(part, Code):
            parts.append(f"`{part.text}`")
        else:
            parts.append(part)
    return "".join(parts)


def paragraph_markdown(block: Paragraph) -> str:
    """A paragraph, its lead-in emphasised."""
    body = inline_markdown(block.text)
    return f"**{block.lead}** {body}" if block.lead else body


def notes_markdown(block: Notes) -> str:
    """A titled bullet list."""
    items = "\n".join(f"- {inline_markdown(item)}" for item in block.items)
    return f"{block.title}:\n\n{items}" if block.title else items


def text_table_markdown(block: TextTable) -> str:
    """A table of text cells (a cell's ``|`` escaped, kept on one line)."""

    def cell(value: Text) -> str:
        return one_line(inline_markdown(value)).replace("|", "\\|")

    lines = ["| " + " | ".join(block.headers) + " |", "|" + "---|" * len(block.headers)]
    lines += ["| " + " | ".join(cell(c) for c in row) + " |" for row in block.rows]
    text = "\n".join(lines)
    return f"**{block.title}**\n\n{text}" if block.title else text


def key_figures_markdown(block: KeyFigures) -> str:
    """Two-column table of named values."""
    lines = ["| quantity | value |", "|---|---|"]
    for label, value, quantity in block.rows:
        unit = unit_of(quantity).label
        unit = "" if unit == "-" else f" {unit}"
        lines.append(f"| {label} | {fmt(to_output(value, quantity))}{unit} |")
    return "\n".join(lines)


def section_markdown(output: AnalysisOutput, written: set[str]) -> str:
    """The report section of one analysis."""
    parts = [f"## {output.title}", ""]
    for block in output.report:
        if isinstance(block, Paragraph):
            parts += [paragraph_markdown(block), ""]
        elif isinstance(block, Notes):
            parts += [notes_markdown(block), ""]
        elif isinstance(block, TextTable):
            parts += [text_table_markdown(block), ""]
        elif isinstance(block, KeyFigures):
            parts += [f"**{block.title}**", "", key_figures_markdown(block), ""]
        elif isinstance(block, TableBlock):
            title = block.title or block.table.title
            parts += [f"**{title}** (`{block.table.name}.csv`)", ""]
            parts += [table_markdown(block.table, block.max_rows, block.headers), ""]
        elif isinstance(block, FigureRef):
            if f"{block.name}.png" in written:
                title = next((f.title for f in output.figures if f.name == block.name), block.name)
                parts += [f"![{title}]({block.name}.png)", ""]
    files = [f"`{t.name}.csv`" for t in output.tables]
    if files:
        parts += ["Files: " + ", ".join(files), ""]
    if output.wall_time_s:
        parts.append(f"_Wall time {output.wall_time_s:.3f} s._")
        parts.append("")
    return "\n".join(parts)


def report_text(results: CaseResults, written: set[str] | None = None) -> str:
    """The whole report: summary, warnings, case data, one section per analysis, the
    envelopes, design checks and fatigue, provenance."""
    written = written or set()
    lines = [
        f"# {one_line(results.case_name)}",
        "",
        f"riser_cli {results.version} · case `{one_line(results.case_file_name())}` · "
        f"resolved-case SHA-256 `{results.case_hash[:16]}` · {results.created}",
        "",
    ]
    if results.description:
        # a description may span lines; other control characters are escaped
        text = "\n".join(one_line(line) for line in results.description.strip().split("\n"))
        lines += [text, ""]
    if results.overview is not None:
        lines.append(section_markdown(results.overview, written))
    warnings = results.all_warnings()
    lines += ["## Warnings", ""]
    if warnings:
        lines += [
            f"- **{w.code}** ({w.source}): {w.message}. {w.reason}".rstrip() for w in warnings
        ]
    else:
        lines.append("None.")
    lines.append("")
    if results.case_data is not None:
        lines.append(section_markdown(results.case_data, written))
    for output in results.all_outputs():
        lines.append(section_markdown(output, written))
    lines += [
        "## Provenance",
        "",
        f"- Tool: riser_cli {results.version}",
        f"- Case file: `{one_line(results.source)}`",
        f"- Resolved case: `case.resolved.yaml`, SHA-256 `{results.case_hash}`",
        f"- Run: {results.created}",
        f"- Units: columns are `<quantity>_<unit>`; see the quantity table in the docs "
        f"({len(QUANTITIES)} quantities).",
        "",
    ]
    return "\n".join(lines)


def write(results: CaseResults, out: OutputDirectory, **_options) -> None:
    """Write ``report.md``."""
    written = {p.name for p in out.written}
    out.write_text("report.md", report_text(results, written))
