"""The report blocks of the analyses carry no Markdown: emphasis, typed names, lists and tables
are typed blocks (Strong, Code, Notes, TextTable), marked up by the report writer alone.

Every text a block holds (paragraph runs and lead, notes, text-table cells, titles, labels) is
searched for Markdown syntax written by hand: ``**``, backticks, lines that are table rows
(``| a | b |``, ``|---|``) or bullet items (``- item``). The case sets each option that adds a
block of its own: a kirk series beside fe (the method comparison and its explanation), methods
with a label (galerkin), published reference periods, a tension sweep and the SHEAR7 file.
"""

from __future__ import annotations

import re

import pytest

from riser_cli.case import resolve
from riser_cli.model.results import (
    Block,
    KeyFigures,
    Notes,
    Paragraph,
    TableBlock,
    Text,
    TextTable,
    plain_text,
)
from riser_cli.pipeline.case_data import present_case_data
from riser_cli.pipeline.run import run_analysis
from tests.conftest import MINIMAL

#: Markdown syntax a string must not hold: emphasis, code spans, table rows and rules, bullets.
MARKUP = re.compile(r"\*\*|`|^\s*\|.*\|\s*$|\|\s*-{3,}\s*\||^\s*[-*] ", re.MULTILINE)


def _texts(text: Text) -> list[str]:
    """Each run of a text (plain words and the words of Strong and Code runs)."""
    if isinstance(text, str):
        return [text]
    return [part if isinstance(part, str) else part.text for part in text]


def _strings(block: Block) -> list[str]:
    """Every string a report block holds."""
    if isinstance(block, Paragraph):
        return [block.lead, *_texts(block.text)]
    if isinstance(block, Notes):
        return [block.title, *(s for item in block.items for s in _texts(item))]
    if isinstance(block, TextTable):
        cells = [s for row in block.rows for cell in row for s in _texts(cell)]
        return [block.title, *block.headers, *cells]
    if isinstance(block, KeyFigures):
        return [block.title, *(label for label, _, _ in block.rows)]
    if isinstance(block, TableBlock):
        return [block.title or ""]
    return []


@pytest.fixture(scope="module")
def case():
    """A pinned-pinned riser with every option that adds report blocks."""
    raw = {
        **MINIMAL,
        "environment": {
            "water_depth": 100.0,
            "current": {"profile": {"type": "uniform", "surface_speed": 0.5}},
        },
        "vessel": {"offset": 2.0, "tensioner": {"type": "linear", "stiffness": 5.0e4}},
        "analyses": {
            "properties": {"elements": 40},
            "static": {"methods": ["fe", "kirk"], "elements": 40},
            "natural_frequency": {
                "methods": ["fe", "kirk", "galerkin"],
                "modes": 4,
                "elements": 40,
                "sweep": {"tension_ratios": [1.5, 3.0]},
                "references": [
                    {
                        "name": "hand",
                        "source": "a hand value",
                        "tension_ratio": 2.0,
                        "methods": ["fe"],
                        "periods": [3.0, 1.5],
                        "note": "Illustrative.",
                    }
                ],
                "mds": True,
            },
        },
    }
    return resolve(raw).case


@pytest.mark.parametrize("name", ["properties", "static", "natural_frequency"])
def test_analysis_report_has_no_markdown(case, name):
    output = run_analysis(case, name)
    assert output.report, f"{name} lays out no report blocks"
    kinds = {type(block).__name__ for block in output.report}
    found = [s for block in output.report for s in _strings(block) if MARKUP.search(s)]
    assert not found, f"{name}: Markdown written by hand in {found}"
    if name == "natural_frequency":
        # the published periods are a list, the method names typed names
        assert "Notes" in kinds
        assert any("natural_frequency.mds" in plain_text(b.text) for b in _paragraphs(output))
    if name == "static":
        assert any(b.lead for b in _paragraphs(output)), "kirk explanation has a lead-in"


def test_case_data_has_no_markdown(case):
    report = present_case_data(case).report
    found = [s for block in report for s in _strings(block) if MARKUP.search(s)]
    assert not found, f"case data: Markdown written by hand in {found}"
    tables = [block for block in report if isinstance(block, TextTable)]
    assert [t.title for t in tables] == ["Environment", "Vessel", ""]
    rows = dict(row for t in tables for row in t.rows)  # type: ignore[misc]
    # through the units table: N/m -> kN/m, N -> kN
    assert rows["tensioner"] == "linear heave compensator, 50 kN/m"
    assert rows["top tension (effective)"] == "500 kN"


def _paragraphs(output) -> list[Paragraph]:
    return [b for b in output.report if isinstance(b, Paragraph)]


def test_the_pattern_finds_hand_markup():
    """The search itself: each kind of hand-written mark-up is found, plain text is not."""
    for text in ("**FAIL**", "see `case.yaml`", "| a | b |", "|---|---|", "- an item"):
        assert MARKUP.search(text), text
    for text in ("f = 1/2 rho Cd D |V| V", "T_wall = T_eff + p_i A_i", "N = 4, E(m, n) - 1"):
        assert not MARKUP.search(text), text
