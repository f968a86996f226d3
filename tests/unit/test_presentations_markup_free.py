"""The presentations of the frequency-domain and time-domain analyses and of the fatigue section
hold no Markdown: emphasis, typed names, lists and tables are report blocks (Strong, Code,
Notes, TextTable) that only the Markdown writer marks up. The blocks, figures and tables are
searched by tests/markup.py."""

from __future__ import annotations

import copy

import pytest

from riser_cli.case import resolve
from riser_cli.model.results import Notes, Paragraph
from riser_cli.pipeline import run_loaded
from tests.conftest import MINIMAL
from tests.markup import markup_found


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


@pytest.mark.parametrize("name", ["frequency_domain", "time_domain", "fatigue"])
def test_presentations_hold_no_markdown(results, name):
    output = results.fatigue_output if name == "fatigue" else results.output(name)
    assert output is not None and output.report
    found = markup_found([output])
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
