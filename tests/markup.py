"""Search report blocks for Markdown written by hand.

The analyses lay out typed blocks (:mod:`riser_cli.model.results`): emphasis is a ``Strong``
run, a typed name a ``Code`` run, a list ``Notes``, a table ``TextTable`` or ``TableBlock``.
Only the Markdown writer (riser_cli/reports/markdown.py) marks them up, so no string a block
holds may carry Markdown of its own. This module is the one search for that, shared by the
tests of each section and by the scan of the bundled cases.

What counts as mark-up (:data:`MARKUP`): ``**``, backticks, an image or link (``![``, ``](``),
a line that is a table row (``| a | b |``) or holds a table rule (``|---|``), a line that is a
bullet item (``- item``, ``* item``, ``+ item``) or a numbered one (``1. item``), a heading
(``# `` at a line start), and a line break that makes structure: a blank line (a paragraph
break; a new paragraph is a new block) or a line of ``-`` or ``=`` under a line (a setext
heading). A line break inside a sentence is a soft break in Markdown and is allowed; a break
that starts a list, heading or table row is found by the line-start forms above. Bars inside a
line (``f = 1/2 rho Cd D |V| V``) are not a table row and stay allowed.

Not searched: the Diagnostic warnings. They are terminal text (printed by the command line,
listed by ``riser check``) that the report quotes, and may keep backticks around a case key.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from riser_cli.model.results import (
    AnalysisOutput,
    Block,
    Code,
    Figure,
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

#: Markdown syntax that a string of a report block must not hold (see the module docstring).
MARKUP = re.compile(
    r"""
      \*\*                                  # strong emphasis
    | `                                     # code span
    | !\[ | \]\(                            # image, link
    | ^[ \t]*\|.*\|[ \t]*$                  # a line that is a table row: | a | b |
    | \|[ \t]*:?-{3,}:?[ \t]*\|             # a table rule: |---| or |:---:|
    | ^[ \t]*[-*+][ \t]                     # a bullet item: - item
    | ^[ \t]*\d+[.)][ \t]                   # a numbered item: 1. item
    | ^[ \t]*\#{1,6}(?:[ \t]|$)             # a heading: # Title
    | \n[ \t]*\n                            # a blank line: a paragraph break
    | \n[ \t]*(?:=+|-+)[ \t]*$              # a setext heading's underline
    """,
    re.MULTILINE | re.VERBOSE,
)


def _runs(text: Text) -> list[str]:
    """The words of a text: the string, or each run's (plain, ``Strong``, ``Code``)."""
    if isinstance(text, str):
        return [text]
    out = []
    for part in text:
        if isinstance(part, str):
            out.append(part)
        elif isinstance(part, Strong | Code):
            out.append(part.text)
        else:
            raise TypeError(f"unknown run {type(part).__name__} in {text!r}")
    return out


def _table_strings(table: Table, headers: tuple[str, ...] | None = None) -> list[str]:
    """A table's title, description and the labels of the columns shown."""
    columns = table.columns if headers is None else tuple(table.column(h) for h in headers)
    return [table.title, table.description, *(c.label for c in columns if c.label)]


def block_strings(block: Block) -> list[str]:
    """Every string a report block holds, for each type of :data:`Block`.

    Raises
    ------
    TypeError
        For a block (or a run of text) of a type not known here, so that a new block type
        cannot pass unsearched: add it here.
    """
    if isinstance(block, Paragraph):
        return [block.lead, *_runs(block.text)]
    if isinstance(block, Notes):
        return [block.title, *(s for item in block.items for s in _runs(item))]
    if isinstance(block, TextTable):
        cells = [s for row in block.rows for cell in row for s in _runs(cell)]
        return [block.title, *block.headers, *cells]
    if isinstance(block, KeyFigures):
        return [block.title, *(label for label, _, _ in block.rows)]
    if isinstance(block, TableBlock):
        own = [block.title or "", *(block.headers or ())]
        return own + _table_strings(block.table, block.headers)
    if isinstance(block, FigureRef):
        return [block.name]
    raise TypeError(f"unknown report block {type(block).__name__}: search its strings here")


def figure_strings(figure: Figure) -> list[str]:
    """The title and labels of a figure (the report shows its title, the plot the rest)."""
    lines = figure.vertical_lines + figure.horizontal_lines
    return [
        figure.title,
        figure.x_label,
        figure.y_label,
        *(series.label for series in figure.series),
        *(label for _, label in lines),
        *figure.x_tick_labels,
    ]


def markup_found(outputs: Iterable[AnalysisOutput | None]) -> list[str]:
    """Each string with mark-up in the outputs' report blocks, figures and tables.

    Parameters
    ----------
    outputs : iterable of AnalysisOutput or None
        Sections of a run (None, a section the run has not, is skipped).

    Returns
    -------
    list of str
        ``<output>: <block type> #<index>: <string>`` per offending string (empty when the
        outputs are plain), for an assertion message.
    """
    found = []
    for output in outputs:
        if output is None:
            continue
        places: list[tuple[str, list[str]]] = [
            (f"{type(block).__name__} #{i}", block_strings(block))
            for i, block in enumerate(output.report)
        ]
        places += [(f"figure {f.name}", figure_strings(f)) for f in output.figures]
        places += [(f"table {t.name}", _table_strings(t)) for t in output.tables]
        for where, strings in places:
            found += [f"{output.name}: {where}: {s!r}" for s in strings if MARKUP.search(s)]
    return found
