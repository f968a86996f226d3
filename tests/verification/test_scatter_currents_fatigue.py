"""Fatigue over scatter diagrams read from files and over long-term current profiles
(drill-ship case, frequency domain).

- Current profiles: the damage over a list of profiles is the probability-weighted sum of the
  damage of separate runs, each with one of the profiles as the case's current (Miner's sum is
  linear in the time fractions).
- Lumping: the damage of the lumped diagram lies within a stated tolerance of the unlumped one
  (the rule keeps each block's probability and sum p Hs^m, the damage of a linear response of
  a one-slope curve with m = 3, so what is left is the period averaging and the drag
  linearisation).
"""

from __future__ import annotations

import copy

import numpy as np
import pytest
import yaml

from riser_cli.case import resolve
from riser_cli.pipeline.run import run_analysis
from tests.conftest import CASES

MATRIX = """hs\\tp,5-7,7-9,9-11,11-13
0-1,10,20,5,
1-2,5,30,10,2
2-3,,5,20,5
3-4,,,4,6
"""


def _drillship(fatigue: dict, current=None, filename="<case>", element_length=None):
    doc = yaml.safe_load((CASES / "drillship-1500m.yaml").read_text())
    doc = copy.deepcopy(doc)
    doc["fatigue"] = fatigue
    if current is not None:
        doc["environment"]["current"] = current
    doc["analyses"] = {"frequency_domain": doc["analyses"]["frequency_domain"]}
    if element_length is not None:  # a coarse mesh where the test is about the weighting
        doc["analyses"]["frequency_domain"]["element_length"] = element_length
    return resolve(doc, filename=filename).case


def _damage_rate(case) -> np.ndarray:
    (assessment,) = run_analysis(case, "frequency_domain", present=False).fatigue
    return assessment.method("dirlik").damage_rate


def test_damage_over_current_profiles_is_the_weighted_sum_of_separate_runs():
    """Two profiles (the case's current as it is and at 1.5 times its speed, probabilities 0.3
    and 0.7) with the case's one sea state: D = 0.3 D(U) + 0.7 D(1.5 U) at every station,
    each D from a run with that current as the case's. Tolerance 1e-9 relative: the same solves
    weighted the same way; a product of probabilities applied twice, or a current left
    unchanged, would be off by tens of per cent (the drag linearisation and the mean offset
    both change with the current)."""
    base = {"sn_curve": "D", "environment": "free_corrosion"}
    profiles = [{"probability": 0.3, "scale": 1.0}, {"probability": 0.7, "scale": 1.5}]
    both = _damage_rate(_drillship({**base, "current_profiles": profiles}, element_length=25.0))
    doc = yaml.safe_load((CASES / "drillship-1500m.yaml").read_text())
    current = doc["environment"]["current"]
    separate = []
    for scale in (1.0, 1.5):
        c = copy.deepcopy(current)
        c["profile"]["surface_speed"] = c["profile"]["surface_speed"] * scale
        if "seabed_speed" in c["profile"]:
            c["profile"]["seabed_speed"] = c["profile"]["seabed_speed"] * scale
        separate.append(_damage_rate(_drillship(base, current=c, element_length=25.0)))
    expected = 0.3 * separate[0] + 0.7 * separate[1]
    assert both == pytest.approx(expected, rel=1e-9)
    assert not np.allclose(separate[0], separate[1], rtol=0.05, atol=0.0)


@pytest.mark.slow
def test_lumped_scatter_damage_is_close_to_the_unlumped(tmp_path):
    """A 4 x 4 occurrence matrix (12 cells) against the same lumped into at most 4 blocks:
    the largest damage rate along the riser agrees within 10 % (0.2 % found). Why 10 %: within a block the
    damage-equivalent Hs is exact for a response linear in Hs at a fixed period; the periods
    are averaged (the response moves with Tp by some per cent per second near the peak), and
    the drag linearisation makes the response a little less than linear in Hs. The
    probability-weighted mean Hs instead of the Hs^3 mean would be low by about 20 % in Hs, so
    about 50 % in damage."""
    (tmp_path / "scatter.csv").write_text(MATRIX)
    base = {"sn_curve": "D", "environment": "free_corrosion"}
    name = str(tmp_path / "case.yaml")
    full = _drillship({**base, "scatter_diagram": {"file": "scatter.csv"}}, filename=name)
    lumped = _drillship(
        {**base, "scatter_diagram": {"file": "scatter.csv", "lump": {"blocks": 4}}}, filename=name
    )
    assert len(full.fatigue.scatter_diagram) == 12
    assert len(lumped.fatigue.scatter_diagram) <= 4
    assert sum(c.probability for c in lumped.fatigue.scatter_diagram) == pytest.approx(1.0)
    d_full, d_lumped = _damage_rate(full).max(), _damage_rate(lumped).max()
    assert d_lumped == pytest.approx(d_full, rel=0.10)


def test_a_failing_fatigue_cell_is_named_by_its_scatter_row_or_current_profile():
    """Cells run sea state by sea state, each with every current profile: with 3 sea states x
    2 profiles, cell 4 (0-based) is sea state 2 (the third row) with profile 0; without a
    scatter diagram the profile is named; with neither, the case's waves."""
    from riser_cli.model.criteria import FatigueSettings, SeaState
    from riser_cli.model.environment import CurrentBin
    from riser_cli.pipeline.assess_fatigue import _cell_path, with_currents

    seas = tuple(SeaState(hs=h, tp=8.0, probability=1 / 3) for h in (1.0, 2.0, 3.0))
    bins = (CurrentBin(probability=0.5, scale=0.5), CurrentBin(probability=0.5, scale=1.0))
    both = FatigueSettings(scatter_diagram=seas, current_profiles=bins)
    cells = with_currents(seas, both)
    assert (cells[4].hs, cells[4].current) == (3.0, bins[0])
    assert _cell_path(both, 4) == ("fatigue", "scatter_diagram", 2)
    assert _cell_path(FatigueSettings(current_profiles=bins), 1) == (
        "fatigue",
        "current_profiles",
        1,
    )
    assert _cell_path(FatigueSettings(), 0) == ("environment", "waves")
