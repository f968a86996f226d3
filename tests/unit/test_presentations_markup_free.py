"""The presentations of the frequency-domain and time-domain analyses and of the fatigue section
hold no Markdown: emphasis, typed names, lists and tables are report blocks (Strong, Code,
Notes, TextTable) that only the Markdown writer marks up."""

from __future__ import annotations

import copy
import re
from collections.abc import Iterator

import pytest

from riser_cli.case import resolve
from riser_cli.model.results import (
    AnalysisOutput,
    KeyFigures,
    Notes,
    Paragraph,
    TableBlock,
    Text,
    TextTable,
)
from riser_cli.pipeline import run_loaded
from tests.conftest import MINIMAL

#: Markdown a string of a presentation must not carry: emphasis, inline code, list items,
#: table rows, headings, links and images, and paragraphs glued into one string.
MARKUP = {
    "emphasis": re.compile(r"\*\*|__"),
    "inline code": re.compile(r"`"),
    "list item": re.compile(r"(^|\n)\s*([-*+]|\d+\.) "),
    "table row": re.compile(r"(^|\n)\s*\|"),
    "heading": re.compile(r"(^|\n)#{1,6} "),
    "link or image": re.compile(r"\]\("),
    "paragraph break": re.compile(r"\n\s*\n"),
}


@pytest.fixture(scope="module")
def results():
    """A short run that reaches every block of the three presentations: a skipped method (kirk
    on a free-bottom riser), a random sea, the time domain's convergence study, and fatigue by
    both analyses (their notes)."""
    doc = copy.deepcopy(MINIMAL)
    doc["environment"]["waves"] = {"type": "jonswap", "height": 2.0, "period": 8.0}
    doc["environment"]["waves"]["components"] = 20
    doc["riser"]["bottom"] = {"connection": "free"}
    doc["riser"].pop("top_tension")
    doc["riser"]["bottom_mass"] = 1000.0
    doc["fatigue"] = {"sn_curve": "D"}
    doc["analyses"] = {
        "frequency_domain": {"methods": ["fe", "kirk"], "elements": 10},
        "time_domain": {
            "elements": 10,
            "duration": 20.0,
            "ramp_duration": 5.0,
            "convergence_study": True,
        },
    }
    return run_loaded(resolve(doc))


def _words(text: Text) -> Iterator[str]:
    if isinstance(text, str):
        yield text
    else:
        yield from (part if isinstance(part, str) else part.text for part in text)


def strings(output: AnalysisOutput) -> Iterator[str]:
    """Every string of a presentation that the report or a plot shows."""
    for block in output.report:
        if isinstance(block, Paragraph):
            yield block.lead
            yield from _words(block.text)
        elif isinstance(block, Notes):
            yield block.title
            for item in block.items:
                yield from _words(item)
        elif isinstance(block, TextTable):
            yield block.title
            yield from block.headers
            for row in block.rows:
                for cell in row:
                    yield from _words(cell)
        elif isinstance(block, KeyFigures):
            yield block.title
            yield from (label for label, _, _ in block.rows)
        elif isinstance(block, TableBlock):
            yield block.title or ""
    for table in output.tables:
        yield table.title
        yield table.description
    for figure in output.figures:
        yield from (figure.title, figure.x_label, figure.y_label)
        yield from (series.label for series in figure.series)
        yield from (label for _, label in figure.vertical_lines + figure.horizontal_lines)
        yield from figure.x_tick_labels


@pytest.mark.parametrize("name", ["frequency_domain", "time_domain", "fatigue"])
def test_presentations_hold_no_markdown(results, name):
    output = results.fatigue_output if name == "fatigue" else results.output(name)
    assert output is not None and output.report
    found = [
        (what, text)
        for text in strings(output)
        for what, pattern in MARKUP.items()
        if pattern.search(text)
    ]
    assert not found, found


def test_the_run_reaches_the_blocks_that_carried_markdown(results):
    """The skipped method is named in the frequency-domain section, and each fatigue
    assessment's notes are a list of their own (not a paragraph)."""
    fd = results.output("frequency_domain")
    named = [b for b in fd.report if isinstance(b, Paragraph) and "gives no numbers" in str(b)]
    assert len(named) == 1
    assert results.fatigue_output is not None
    notes = [b for b in results.fatigue_output.report if isinstance(b, Notes)]
    assert len(notes) == 2 and all(len(n.items) >= 2 for n in notes)
