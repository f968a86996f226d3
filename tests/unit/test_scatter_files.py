"""Scatter diagrams read from CSV files, the lumping rule, and long-term current profiles.

Case-layer checks (no solver runs): the loader reads the file relative to the case file,
normalises occurrences to probabilities (occurrences / total), drops empty cells, names file
and line of a bad cell, and lumps cells into blocks that keep their total probability and
``sum p Hs^m``; a single-cell block is the cell itself.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from riser_cli.case import CaseError, load_case, resolve
from riser_cli.model.environment import Current, CurrentBin, CurrentProfile
from riser_cli.numerics import scatter
from riser_cli.physics.current import bin_current, current_speed
from riser_cli.pipeline.assess_fatigue import fatigue_sea_states

MATRIX = """# occurrences per 1000 years of records
hs\\tp,5-7,7-9,9-11
0-1,10,20,
1-2,5,30,10
2-3,,5,20
"""

LONG = """hs,tp,occurrences,heading
0.5,6,10,0
1.5,8,30,0
1.5,8,30,90
2.5,10,0,90
"""


def _with_scatter(minimal, spec, **fatigue):
    minimal["environment"]["waves"] = {"type": "jonswap", "height": 2.0, "period": 8.0}
    minimal["fatigue"] = {"sn_curve": "D", "scatter_diagram": spec, **fatigue}
    return minimal


def test_matrix_file_becomes_normalised_bin_centre_cells(minimal, write_case, tmp_path):
    """Bin labels a-b are read at their centres, empty cells dropped, probabilities are the
    occurrences over their total (100) and sum to 1; the resolved case holds the rows inline
    and says where they came from."""
    (tmp_path / "scatter.csv").write_text(MATRIX)
    loaded = load_case(write_case(_with_scatter(minimal, {"file": "scatter.csv", "heading": 30})))
    cells = loaded.case.fatigue.scatter_diagram
    assert len(cells) == 7
    assert (cells[0].hs, cells[0].tp, cells[0].probability) == (0.5, 6.0, pytest.approx(0.1))
    assert cells[-1].hs == 2.5 and cells[-1].tp == 10.0 and cells[-1].probability == 0.2
    assert sum(c.probability for c in cells) == pytest.approx(1.0, abs=1e-12)
    assert all(c.heading == pytest.approx(math.radians(30)) for c in cells)
    resolved = loaded.resolved["fatigue"]
    assert isinstance(resolved["scatter_diagram"], list)
    assert resolved["scatter_source"]["total_occurrences"] == 100
    assert "occurrences / total (100)" in loaded.case.fatigue.scatter_source


def test_long_form_with_headings_and_sector_files(minimal, write_case, tmp_path):
    """The long form's heading column gives each cell its heading (probabilities over the
    whole file); sector files are normalised each within itself and weighted by the sector's
    probability."""
    (tmp_path / "long.csv").write_text(LONG)
    case = load_case(write_case(_with_scatter(minimal, {"file": "long.csv"}))).case
    cells = case.fatigue.scatter_diagram
    assert [c.probability for c in cells] == pytest.approx([10 / 70, 30 / 70, 30 / 70])
    assert [c.heading for c in cells] == pytest.approx([0.0, 0.0, math.pi / 2])
    (tmp_path / "a.csv").write_text(MATRIX)
    (tmp_path / "b.csv").write_text("hs,tp,probability\n3,12,0.25\n4,12,0.75\n")
    sectors = {
        "sectors": [
            {"file": "a.csv", "heading": 0, "probability": 0.6},
            {"file": "b.csv", "heading": 180, "probability": 0.4},
        ]
    }
    cells = load_case(write_case(_with_scatter(minimal, sectors))).case.fatigue.scatter_diagram
    assert sum(c.probability for c in cells) == pytest.approx(1.0)
    south = [c for c in cells if c.heading == pytest.approx(math.pi)]
    assert [c.probability for c in south] == pytest.approx([0.1, 0.3])


@pytest.mark.parametrize(
    ("text", "message", "line"),
    [
        (MATRIX.replace("1-2,5,30", "1-2,5,x"), "not a number", 4),
        (MATRIX.replace("0-1,10", "0-1,-10"), "negative occurrences", 3),
        (LONG.replace("1.5,8,30,0", "1.5,8,30"), "3 values", 3),
        ("hs,tp,weight\n1,2,3\n", "scatter diagram header", 1),
    ],
    ids=["number", "negative", "columns", "header"],
)
def test_bad_files_name_the_file_and_line(minimal, write_case, tmp_path, text, message, line):
    (tmp_path / "s.csv").write_text(text)
    with pytest.raises(CaseError) as info:
        load_case(write_case(_with_scatter(minimal, {"file": "s.csv"})))
    (problem,) = [p for p in info.value.problems if message in p.message]
    assert problem.file.endswith("s.csv") and problem.line == line


def test_missing_file_and_sector_probabilities_are_refused(minimal, write_case, tmp_path):
    with pytest.raises(CaseError, match="no such scatter diagram file"):
        load_case(write_case(_with_scatter(minimal, {"file": "none.csv"})))
    (tmp_path / "a.csv").write_text(MATRIX)
    bad = {"sectors": [{"file": "a.csv", "heading": 0, "probability": 0.5}]}
    with pytest.raises(CaseError, match="sum to 0.5"):
        load_case(write_case(_with_scatter(minimal, bad)))


def test_lumping_keeps_probability_and_the_damage_equivalent_height():
    """Per block: p_B = sum p (so the total stays 1), p_B Hs_B^m = sum p Hs^m and Tp_B the
    weighted mean, checked against sums written out here; a block holding one cell returns
    that cell unchanged; headings are never mixed."""
    rng = np.random.default_rng(3)
    hs = rng.uniform(0.2, 6.0, 60)
    tp = rng.uniform(4.0, 16.0, 60)
    p = scatter.normalise(rng.integers(1, 50, 60))
    sector = rng.integers(0, 3, 60)
    m = 3.0
    bh, bt, bp, bg, members = scatter.lump(hs, tp, p, 1.0, 2.0, m, sector)
    assert bp.sum() == pytest.approx(1.0, abs=1e-12)
    for k, cells in enumerate(members):
        assert np.all(sector[cells] == bg[k])
        assert bp[k] * bh[k] ** m == pytest.approx(np.sum(p[cells] * hs[cells] ** m), rel=1e-12)
        assert bt[k] == pytest.approx(np.sum(p[cells] * tp[cells]) / np.sum(p[cells]))
        if cells.size == 1:
            assert (bh[k], bt[k]) == (hs[cells[0]], tp[cells[0]])
    assert sorted(np.concatenate(members).tolist()) == list(range(60))


def test_blocks_rule_gives_at_most_n_blocks_and_leaves_small_diagrams():
    hs, tp = np.repeat(np.arange(0.5, 6, 1.0), 6), np.tile(np.arange(5.0, 17.0, 2.0), 6)
    for n in (1, 4, 9, 20):
        hs_step, tp_step, origin = scatter.block_steps(hs, tp, n)
        out = scatter.lump(hs, tp, np.full(36, 1 / 36), hs_step, tp_step, 3.0, origin=origin)
        assert 1 <= out[0].size <= n
    assert scatter.block_steps(hs, tp, 36)[:2] == (0.0, 0.0)


def test_lumped_file_in_the_case(minimal, write_case, tmp_path):
    """lump: {hs_step, tp_step}: the 7 cells of the matrix in 3 blocks of 2 m x 4 s from 0;
    probabilities still sum to 1; m defaults to the D curve's m1 = 3."""
    (tmp_path / "scatter.csv").write_text(MATRIX)
    spec = {"file": "scatter.csv", "lump": {"hs_step": 2.0, "tp_step": 4.0}}
    case = load_case(write_case(_with_scatter(minimal, spec))).case
    cells = case.fatigue.scatter_diagram
    assert len(cells) == 3 and sum(c.probability for c in cells) == pytest.approx(1.0)
    first = cells[0]  # Hs 0.5/1.5 with Tp 6 (0.1, 0.05): one block
    assert first.probability == pytest.approx(0.15)
    assert first.hs == pytest.approx(((0.1 * 0.5**3 + 0.05 * 1.5**3) / 0.15) ** (1 / 3))
    assert "m = 3" in case.fatigue.scatter_source


def test_current_profiles_pair_with_every_sea_state(minimal):
    """Each sea state runs with each profile; the joint probabilities are the products and
    sum to 1; a profile scaled to a surface speed keeps its shape."""
    minimal["environment"]["current"] = {
        "heading": 0,
        "profile": {"type": "linear", "surface_speed": 1.0, "seabed_speed": 0.2},
    }
    _with_scatter(
        minimal,
        [[2.0, 8.0, 0.25], [3.0, 10.0, 0.75]],
        current_profiles=[
            {"probability": 0.5, "scale": 0.0},
            {"probability": 0.3, "surface_speed": 0.5},
            {"probability": 0.2, "profile": {"type": "uniform", "surface_speed": 0.7}},
        ],
    )
    case = resolve(minimal).case
    cells = fatigue_sea_states(case)
    assert len(cells) == 6
    assert sum(c.probability for c in cells) == pytest.approx(1.0)
    assert cells[4].probability == pytest.approx(0.75 * 0.3)
    own = case.environment.current
    depth = case.environment.water_depth
    assert bin_current(own, cells[0].current, depth) is None
    half = bin_current(own, cells[1].current, depth)
    z = np.array([0.0, -0.5 * depth, -depth])
    assert current_speed(half, depth, z) == pytest.approx(0.5 * current_speed(own, depth, z))
    assert current_speed(bin_current(own, cells[2].current, depth), depth, z) == pytest.approx(0.7)


def test_current_profiles_must_sum_to_one_and_viv_reads_the_same_form(minimal):
    _with_scatter(minimal, [[2.0, 8.0, 1.0]], current_profiles=[{"probability": 0.4}])
    with pytest.raises(CaseError, match="add up to 0.4, not 1"):
        resolve(minimal)
    minimal["fatigue"].pop("current_profiles")
    minimal["analyses"] = {"viv": {"current_distribution": [{"probability": 0.4, "scale": 2}]}}
    minimal["environment"]["current"] = {"profile": {"type": "uniform", "surface_speed": 1.0}}
    (b,) = resolve(minimal).case.analyses.get("viv").current_distribution
    assert isinstance(b, CurrentBin) and b.scale == 2.0
    assert bin_current(
        Current(0.0, CurrentProfile("uniform", 1.0)), b, 100.0
    ).profile.surface_speed == pytest.approx(2.0)
