"""No section of a bundled case's report carries Markdown written by hand.

The same search as the unit tests of each section (tests/markup.py), over what the bundled
cases really lay out: the summary, the case data, every analysis, the envelopes, the design
checks and fatigue. It reads the shared runs of tests/regression/bundled.py: no extra solve.
"""

from __future__ import annotations

import pytest

from tests.conftest import BUNDLED_RUNS
from tests.markup import markup_found
from tests.regression.bundled import bundled_run

#: Shares the bundled runs with the other regression modules on one worker.
pytestmark = pytest.mark.xdist_group("bundled")


@pytest.mark.parametrize("path", BUNDLED_RUNS, ids=lambda p: p.stem)
def test_bundled_report_blocks_hold_no_markdown(path):
    results = bundled_run(path)
    sections = [results.overview, results.case_data, *results.all_outputs()]
    assert sum(len(s.report) for s in sections if s is not None) > 0
    found = markup_found(sections)
    assert not found, found
