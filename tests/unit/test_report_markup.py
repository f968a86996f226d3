"""The report blocks of the analyses carry no Markdown: emphasis, typed names, lists and tables
are typed blocks (Strong, Code, Notes, TextTable), marked up by the report writer alone.

Every string a block holds is searched for Markdown written by hand (tests/markup.py). The case
sets each option that adds a block of its own: a kirk series beside fe (the method comparison
and its explanation), methods with a label (galerkin), published reference periods, a tension
sweep and the SHEAR7 file.
"""

from __future__ import annotations

import pytest

from riser_cli.case import resolve
from riser_cli.model.results import Paragraph, TextTable, plain_text
from riser_cli.pipeline.case_data import present_case_data
from riser_cli.pipeline.run import run_analysis
from tests.conftest import MINIMAL
from tests.markup import markup_found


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
    found = markup_found([output])
    assert not found, found
    if name == "natural_frequency":
        # the published periods are a list, the method names typed names
        assert "Notes" in kinds
        assert any("natural_frequency.mds" in plain_text(b.text) for b in _paragraphs(output))
    if name == "static":
        assert any(b.lead for b in _paragraphs(output)), "kirk explanation has a lead-in"


def test_case_data_has_no_markdown(case):
    section = present_case_data(case)
    found = markup_found([section])
    assert not found, found
    report = section.report
    tables = [block for block in report if isinstance(block, TextTable)]
    assert [t.title for t in tables] == ["Environment", "Vessel", ""]
    rows = dict(row for t in tables for row in t.rows)  # type: ignore[misc]
    # through the units table: N/m -> kN/m, N -> kN
    assert rows["tensioner"] == "linear heave compensator, 50 kN/m"
    assert rows["top tension (effective)"] == "500 kN"


def _paragraphs(output) -> list[Paragraph]:
    return [b for b in output.report if isinstance(b, Paragraph)]
