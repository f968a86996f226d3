"""The mark-up search of tests/markup.py: it finds each form of hand-written Markdown, passes
plain engineering text, reaches every string of every block type and refuses a block type it
does not know."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest

from riser_cli.model.results import (
    AnalysisOutput,
    Code,
    Column,
    Figure,
    FigureRef,
    KeyFigures,
    Notes,
    Paragraph,
    Series,
    Strong,
    Table,
    TableBlock,
    TextTable,
)
from tests.markup import MARKUP, block_strings, markup_found

FORBIDDEN = [
    "**FAIL**",
    "the code **FAIL**s",
    "see `case.yaml`",
    "![plot](static.png)",
    "[the docs](docs/cases.md)",
    "| a | b |",
    "|---|---|",
    "a | b\n|:---:|---|",
    "- an item",
    "* an item",
    "+ an item",
    "1. the first item",
    "# Heading",
    "## Heading",
    "two points:\n- one\n- two",
    "a heading\n## inside",
    "first paragraph.\n\nsecond paragraph.",
    "first paragraph.\n  \nsecond paragraph.",
    "a setext heading\n---",
    "a setext heading\n===",
    "a table\n| a | b |",
]

ALLOWED = [
    "f = 1/2 rho Cd D |V| V",
    "|V| V is the drag term",
    "T_wall = T_eff + p_i A_i",
    "N = 4, E(m, n) - 1",
    "-0.5 m offset",
    "a * b, a - b",
    "2.5 m (at 30 % of the depth)",
    "mode 1 of 4",
    "C# is not a heading",
    "a sentence wrapped\nonto a second line",
    "bottom_effective_tension_kN",
    "–",
    "-",
    "",
]


@pytest.mark.parametrize("text", FORBIDDEN)
def test_each_form_of_markup_is_found(text):
    assert MARKUP.search(text), text


@pytest.mark.parametrize("text", ALLOWED)
def test_plain_text_passes(text):
    assert not MARKUP.search(text), text


def _table() -> Table:
    return Table(
        "t",
        "T title",
        (
            Column("elevation", np.zeros(2)),
            Column("value", ("x", "y"), label="L label"),
        ),
        description="T description",
    )


BLOCKS = [
    (Paragraph(("a ", Strong("b"), Code("c")), lead="d"), {"a ", "b", "c", "d"}),
    (Notes(("a", ("b ", Code("c"))), title="t"), {"t", "a", "b ", "c"}),
    (TextTable(("h1", "h2"), (("a", (Strong("b"),)),), title="t"), {"t", "h1", "h2", "a", "b"}),
    (KeyFigures((("lab", 1.0, "value"),), title="t"), {"t", "lab"}),
    (TableBlock(_table(), title="own"), {"own", "T title", "T description", "L label"}),
    (TableBlock(_table(), headers=("L label",)), {"", "L label", "T title", "T description"}),
    (FigureRef("fig"), {"fig"}),
]


@pytest.mark.parametrize("block, strings", BLOCKS, ids=lambda b: type(b).__name__)
def test_every_string_of_each_block_type_is_searched(block, strings):
    assert set(block_strings(block)) == strings


def test_an_unknown_block_type_or_run_raises():
    @dataclass(frozen=True)
    class Callout:
        text: str

    with pytest.raises(TypeError, match="Callout"):
        block_strings(Callout("**new**"))
    with pytest.raises(TypeError, match="Callout"):
        block_strings(Paragraph(("a", Callout("b"))))


def test_markup_found_names_the_output_the_block_and_the_string():
    figure = Figure(
        "f", "a `figure`", "elevation", "value", (Series("- s", np.zeros(1), np.zeros(1)),)
    )
    output = AnalysisOutput(
        "static",
        "Static",
        {},
        figures=(figure,),
        report=(Paragraph("plain"), Notes(("ok", "**bad**")), TableBlock(_table(), title="|-|-|")),
    )
    found = markup_found([None, output])
    assert found == [
        "static: Notes #1: '**bad**'",
        "static: TableBlock #2: '|-|-|'",
        "static: figure f: 'a `figure`'",
        "static: figure f: '- s'",
    ]
    assert markup_found([AnalysisOutput("plain", "Plain", {}, report=(Paragraph("ok"),))]) == []
