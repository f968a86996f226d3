"""The report blocks of the pipeline hold words, not Markdown.

Only the Markdown writer (riser_cli/reports/markdown.py) marks text up: emphasis, typed names,
tables and lists are typed blocks and runs (Strong, Code, TextTable, Notes). Here every string
of the report sections of the lumped-mass and operability analyses, of the summary, envelope
and design-check sections and of the batch and Monte Carlo sections is searched for Markdown
written by hand (tests/markup.py). The cases are small versions of the bundled ones that reach
every branch of that layout: a failing code, one not evaluated, a case without criteria,
dynamics in waves, failed batch variants, samples without an answer.
"""

from __future__ import annotations

import copy
import dataclasses
from pathlib import Path

import pytest
import yaml

from riser_cli.batch import RunOptions, run_batch
from riser_cli.batch import monte_carlo as mc_section
from riser_cli.batch.runner import batch_output
from riser_cli.batch.spec import plan_batch
from riser_cli.batch.store import STORE_NAME, BatchStore
from riser_cli.case import load_case, resolve
from riser_cli.case.batch import load_batch_case
from riser_cli.model.analyses import MeshSettings, OperabilitySettings
from riser_cli.model.results import (
    Notes,
    Paragraph,
    Strong,
    TableBlock,
    TextTable,
    plain_text,
)
from riser_cli.pipeline.run import assess_loaded, present_assessment, run_analysis
from tests.batch_cases import BASE, matrix_case, monte_carlo_case
from tests.conftest import CASES, HANGING
from tests.markup import markup_found


def assert_plain(outputs) -> int:
    """No string of the outputs' report blocks holds mark-up; returns the blocks seen."""
    found = markup_found(outputs)
    assert not found, found
    return sum(len(output.report) for output in outputs)


def _static_case(**criteria) -> dict:
    case = copy.deepcopy(BASE)
    case["analyses"]["static"] = {"elements": 10}
    if criteria:
        case["criteria"] = criteria
    return case


@pytest.mark.parametrize(
    "yield_strength, criteria",
    [
        (1.0e6, {"api_rp_2rd": None}),  # fails: a tiny yield strength
        (None, {"api_rp_2rd": None, "api_rp_16q": {"tensioners": 6}}),  # not evaluated
        (None, {}),  # nothing checked
    ],
)
def test_summary_envelope_and_check_sections_are_plain(yield_strength, criteria):
    doc = _static_case(**criteria)
    for section in doc["riser"]["sections"]:
        if yield_strength is not None:
            section["yield_strength"] = yield_strength
    results = present_assessment(assess_loaded(resolve(doc)))
    sections = [results.overview, results.envelope_output, results.check_output]
    shown = [s for s in sections if s is not None]
    assert assert_plain(shown) > 0
    overview = " ".join(plain_text(b.text) for b in results.overview.report if hasattr(b, "text"))
    assert "Analyses run: properties (" in overview
    if criteria:
        # the first code's verdict: FAIL emphasised, or NOT EVALUATED with the reason
        verdict = results.overview.report[0].rows[0][-1]
        if yield_strength:
            assert verdict == (Strong("FAIL"),)
        else:
            assert plain_text(verdict).startswith("NOT EVALUATED: ")


def test_lumped_mass_section_is_plain():
    """A hanging line in a regular wave, a few seconds of dynamics."""
    doc = copy.deepcopy(HANGING)
    doc["environment"]["waves"] = {"type": "regular", "height": 2.0, "period": 8.0}
    doc["riser"]["top"]["elevation"] = -5.0
    doc["analyses"] = {
        "lumped_mass": {"segments": 10, "duration": 2.0, "time_step": 0.1, "ramp_duration": 1.0}
    }
    output = run_analysis(resolve(doc).case, "lumped_mass")
    assert assert_plain([output]) >= 4


def test_operability_section_is_plain():
    """The drill-ship riser on a coarse grid: the watch-circle table is a TextTable."""
    case = load_case(CASES / "drillship-1500m.yaml").case
    env = case.environment
    case = dataclasses.replace(
        case,
        environment=dataclasses.replace(env, waves=dataclasses.replace(env.waves, components=10)),
    )
    settings = OperabilitySettings(
        mesh=MeshSettings(elements=40), offset_points=5, current_speeds=(0.0, 0.6)
    )
    output = run_analysis(case, "operability", settings)
    assert assert_plain([output]) >= 3
    assert any(isinstance(b, TextTable) for b in output.report)


def _write(tmp_path: Path, doc: dict) -> Path:
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def _sections(path: Path, out: Path):
    report = run_batch(path, RunOptions(out=out, workers=1, plots=False))
    plan = plan_batch(load_batch_case(path))
    store = BatchStore(out / STORE_NAME)
    rows = list(store.rows())
    store.close()
    return plan, rows, report


def test_batch_section_is_plain(tmp_path):
    """A matrix with a design code and variants that fail (a top tension below the weight)."""
    doc = matrix_case(matrix={"vessel.offset": [0, 5], "riser.top_tension": [500e3, 5e3]})
    for section in doc["riser"]["sections"]:
        section["yield_strength"] = 50e6
    doc["analyses"]["static"] = {"elements": 10}
    doc["criteria"] = {"api_rp_2rd": None}
    plan, rows, report = _sections(_write(tmp_path, doc), tmp_path / "out")
    assert report.failed == 2
    output = batch_output(plan, rows, report)
    kinds = {type(b) for b in output.report}
    assert {Paragraph, TextTable, Notes, TableBlock} <= kinds
    assert assert_plain([output]) >= 4


def test_monte_carlo_section_is_plain(tmp_path):
    """Samples of the top tension, some below the riser's weight (no answer)."""
    doc = monte_carlo_case(
        samples=12,
        seed=11,
        variables={"riser.top_tension": {"distribution": "uniform", "low": 20e3, "high": 200e3}},
        responses=[{"key": "bottom_effective_tension_kN", "lower_limit": 30}],
    )
    path = _write(tmp_path, doc)
    plan, rows, _ = _sections(path, tmp_path / "out")
    assert any(r.status == "failed" for r in rows)
    stats = mc_section.analyse(plan.settings, plan.design, rows, plan.source.loaded, str(path))
    output = mc_section.monte_carlo_output(stats, plan.design, rows)
    assert assert_plain([output]) >= 3
