"""The figures of the vessel's RAOs (issue 18): amplitude and phase per DOF, one line per
heading holding the table's values, referenced from the case data. (That they are written
and linked for a bundled RAO case: tests/regression/test_bundled_reports.py.)"""

from __future__ import annotations

import numpy as np

from riser_cli.case import load_case
from riser_cli.model.results import FigureRef
from riser_cli.pipeline.case_data import present_case_data
from riser_cli.pipeline.vessel_raos import rao_figures
from tests.conftest import CASES


def test_rao_figures_hold_the_table_per_dof_and_heading():
    case = load_case(CASES / "mining-riser-5000m-risk.yaml").case
    table = case.vessel.motion.raos
    figures = rao_figures(table)
    moving = [j for j in range(6) if np.any(table.amplitudes[:, :, j] > 0)]
    assert len(figures) == 2 * len(moving) >= 4
    for figure in figures:
        dof, part = figure.name.removeprefix("vessel_rao_").split("_")
        j = ["surge", "sway", "heave", "roll", "pitch", "yaw"].index(dof)
        values = table.amplitudes if part == "amplitude" else table.phases
        assert len(figure.series) == table.headings.size
        for i, series in enumerate(figure.series):
            assert np.array_equal(series.x, table.periods)
            assert np.array_equal(series.y, values[i, :, j])
    section = present_case_data(case)
    assert [f.name for f in section.figures] == [f.name for f in figures]
    refs = [b.name for b in section.report if isinstance(b, FigureRef)]
    assert refs == [f.name for f in figures]


def test_no_rao_figures_without_raos():
    case = load_case(CASES / "drillship-1500m.yaml").case
    section = present_case_data(case)
    assert section.figures == () and not any(isinstance(b, FigureRef) for b in section.report)
