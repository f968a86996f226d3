"""The natural-frequency analysis end to end: result files, summary keys, report, mds layout,
methods outside their assumptions, buckling in a sweep, and input errors."""

from __future__ import annotations

import copy
import csv
import json
import math

import numpy as np
import pytest
import yaml

from riser_cli.case import CaseError, load_case, resolve
from riser_cli.model.analyses import NaturalFrequencySettings, TensionSweep
from riser_cli.pipeline import run_case
from riser_cli.pipeline.run import write_results
from riser_cli.solvers.natural_frequency import solve_natural_frequency
from tests.conftest import CASES

API = CASES / "api2j-500-20-1.yaml"
DRILLSHIP = CASES / "drillship-1500m.yaml"


def _csv(path):
    with open(path, encoding="utf-8") as handle:
        lines = [line for line in handle if not line.startswith("#")]
    return list(csv.DictReader(lines))


@pytest.fixture(scope="module")
def api_files(tmp_path_factory):
    out = tmp_path_factory.mktemp("api")
    results = run_case(API)
    write_results(results, out, plots=True)
    return out, results


@pytest.fixture(scope="module")
def drillship_files(tmp_path_factory):
    out = tmp_path_factory.mktemp("drillship")
    write_results(run_case(DRILLSHIP, only=["natural_frequency"]), out, plots=False)
    return out


def test_frequency_table_columns_and_rows(api_files):
    out, _ = api_files
    rows = _csv(out / "natural_frequency.csv")
    assert list(rows[0]) == [
        "method",
        "mode",
        "period_s",
        "frequency_hz",
        "angular_frequency_rad_s",
    ]
    methods = {r["method"] for r in rows}
    assert methods == {"fe", "kirk", "galerkin", "rayleigh_ritz", "power_series"}
    assert sum(r["method"] == "fe" for r in rows) == 10
    assert sum(r["method"] == "galerkin" for r in rows) == 4  # 4 terms give 4 modes
    for r in rows:
        period, f, w = (
            float(r["period_s"]),
            float(r["frequency_hz"]),
            float(r["angular_frequency_rad_s"]),
        )
        assert period * f == pytest.approx(1.0, rel=1e-9)
        assert w == pytest.approx(2 * math.pi * f, rel=1e-9)


def test_summary_keys_follow_the_results_contract(api_files):
    _, results = api_files
    summary = results.output("natural_frequency").summary
    for method in ("fe", "kirk", "galerkin", "rayleigh_ritz", "power_series"):
        assert set(summary[method]) == {"periods_s", "frequencies_hz"}
    assert summary["method"] == "fe"
    assert summary["periods_s"] == summary["fe"]["periods_s"]
    assert summary["frequencies_hz"] == summary["fe"]["frequencies_hz"]
    assert len(summary["fe"]["periods_s"]) == 10
    refs = summary["references"]
    assert set(refs) == {"table2_frobenius", "table2_eq_b9", "table2_eq_8", "resonance_periods"}
    assert refs["table2_frobenius"]["tension_ratio"] == pytest.approx(1.0)
    assert len(summary["sweep"]["tension_ratios"]) == 7
    assert np.array(summary["sweep"]["fe"]["periods_s"]).shape == (7, 10)
    # the sweep point at the case's own tension ratio (1.95 ~ 1.954) is close to the case
    assert summary["tension_ratio"] == pytest.approx(1.954, abs=5e-4)


def test_mode_shape_table_long_format(api_files):
    out, results = api_files
    rows = _csv(out / "natural_frequency_modes.csv")
    assert list(rows[0]) == [
        "mode",
        "arc_length_m",
        "elevation_m",
        "displacement_m",
        "slope",
        "curvature_1_m",
    ]
    n_nodes = results.output("natural_frequency").summary["elements"] + 1
    assert len(rows) == 10 * n_nodes
    for mode in range(1, 11):
        v = np.array([float(r["displacement_m"]) for r in rows if r["mode"] == str(mode)])
        assert np.max(np.abs(v)) == pytest.approx(1.0, rel=1e-12)
        assert np.max(v) == pytest.approx(1.0, rel=1e-12)  # the peak is positive
        assert v[0] == 0.0 and v[-1] == 0.0  # pinned ends


def test_mode_shape_is_the_sine_for_constant_tension():
    """A uniform neutrally buoyant riser: mode n is sin(n pi s / L) with slope and curvature."""
    od = 0.5
    doc = {
        "name": "sine",
        "environment": {"water_depth": 400.0},
        "riser": {
            "top_tension": 1.5e6,
            "sections": [
                {
                    "length": 400.0,
                    "outer_diameter": od,
                    "inner_diameter": 0.0,
                    "bending_stiffness": 3.0e8,
                    "mass_per_length": 1025.0 * math.pi / 4 * od**2,
                    "added_mass_coefficient": 0.0,
                }
            ],
        },
    }
    result = solve_natural_frequency(resolve(doc).case, NaturalFrequencySettings(modes=3))
    s = result.shapes.arc_length
    for n in range(1, 4):
        k = n * math.pi / 400.0
        sine = np.sin(k * s)
        sign = np.sign(result.shapes.displacement[n - 1] @ sine)
        scale = sign / np.max(np.abs(sine))
        assert result.shapes.displacement[n - 1] == pytest.approx(scale * sine, abs=1e-6)
        assert result.shapes.slope[n - 1] == pytest.approx(scale * k * np.cos(k * s), abs=1e-6 * k)
        assert result.shapes.curvature[n - 1] == pytest.approx(
            -scale * k**2 * sine, abs=2e-4 * k**2
        )


def _read_mds(path):
    lines = path.read_text().split("\n")
    n_modes, n_nodes = (int(x) for x in lines[0].split())
    omega = np.array([float(lines[1 + i].split()[1]) for i in range(n_modes)])
    block = np.array([[float(x) for x in line.split()] for line in lines[1 + n_modes :] if line])
    return n_modes, n_nodes, omega, block


def test_mds_layout(drillship_files):
    """SHEAR7 .mds: counts, (mode, omega) lines, then mode/node/shape/slope/curvature rows."""
    n_modes, n_nodes, omega, block = _read_mds(drillship_files / "natural_frequency.mds")
    assert (n_modes, n_nodes) == (20, 201)
    assert block.shape == (n_modes * n_nodes, 5)
    fe = {
        int(r["mode"]): float(r["angular_frequency_rad_s"])
        for r in _csv(drillship_files / "natural_frequency.csv")
        if r["method"] == "fe"
    }
    assert omega == pytest.approx([fe[m] for m in range(1, 21)], rel=1e-9)
    assert np.all(block[:, 0] == np.repeat(np.arange(1, 21), n_nodes))
    assert np.all(block[:, 1] == np.tile(np.arange(1, n_nodes + 1), n_modes))
    length = 1499.5
    dx = length / (n_nodes - 1)
    for mode in range(n_modes):
        rows = block[mode * n_nodes : (mode + 1) * n_nodes]
        shape, slope, curvature = rows[:, 2], rows[:, 3], rows[:, 4]
        assert np.max(np.abs(shape)) == pytest.approx(1.0, rel=1e-12)
        assert shape[0] == pytest.approx(0.0, abs=1e-12) and shape[-1] == pytest.approx(
            0.0, abs=1e-12
        )
        # x runs up from the bottom: the slope is d(shape)/dx there, central differences agree
        fd = (shape[2:] - shape[:-2]) / (2 * dx)
        scale = np.max(np.abs(slope))
        assert np.max(np.abs(fd - slope[1:-1])) < 0.02 * scale * (mode + 1)
        fd2 = (shape[2:] - 2 * shape[1:-1] + shape[:-2]) / dx**2
        assert np.corrcoef(fd2, curvature[1:-1])[0, 1] > 0.99


def test_mds_origin_top_reverses_the_nodes():
    case = load_case(DRILLSHIP).case
    base = case.analyses.get("natural_frequency")
    from dataclasses import replace

    bottom = solve_natural_frequency(case, replace(base, modes=3)).uniform_shapes
    top = solve_natural_frequency(case, replace(base, modes=3, mds_origin="top")).uniform_shapes
    # two separate eigen-solves: equal to the solver's convergence, 1e-9 of the peak values
    for a, b in (
        (top.displacement, bottom.displacement[:, ::-1]),
        (top.slope, -bottom.slope[:, ::-1]),
        (top.curvature, bottom.curvature[:, ::-1]),
    ):
        assert a == pytest.approx(b, abs=1e-9 * np.max(np.abs(b)))


def test_report_section(api_files):
    out, _ = api_files
    text = (out / "report.md").read_text()
    section = text[text.index("## Natural frequencies") : text.index("## Provenance")]
    assert "Natural periods by method and their difference to fe" in section
    assert "relative difference kirk [%]" in section
    assert "![First mode shapes" in section
    assert "natural_frequency_sweep.png" in section
    assert "table2_frobenius" in section and "Ca = 1.0" in section
    for name in ("natural_frequency_modes.png", "natural_frequency_sweep.png"):
        assert (out / name).stat().st_size > 1000
    refs = _csv(out / "natural_frequency_references.csv")
    assert list(refs[0]) == [
        "source",
        "method",
        "mode",
        "tension_ratio",
        "reference_period_s",
        "period_s",
        "relative_difference_pct",
    ]
    sweep = _csv(out / "natural_frequency_sweep.csv")
    assert list(sweep[0]) == [
        "method",
        "tension_ratio",
        "top_tension_kN",
        "mode",
        "period_s",
        "frequency_hz",
    ]
    assert len(sweep) == 7 * (10 + 10 + 4 + 10 + 10)


def test_summary_json_round_trips(api_files):
    out, _ = api_files
    data = json.loads((out / "summary.json").read_text())
    nf = data["analyses"]["natural_frequency"]
    assert nf["fe"]["periods_s"][0] == pytest.approx(9.197, abs=1e-3)


def _modified(path, edit):
    raw = yaml.safe_load(path.read_text())
    # only the natural-frequency analysis matters here (the kirk static method would only add
    # its own skipped entry for non-pinned ends)
    raw["analyses"].pop("static", None)
    edit(raw)
    return resolve(raw).case


def test_methods_outside_their_assumptions_give_no_numbers():
    """Fixed ends stop the sine methods; flex joints and sections stop the power series."""

    def fixed(raw):
        raw["riser"]["bottom"] = {"connection": "fixed"}
        raw["analyses"]["natural_frequency"] = {
            "methods": ["fe", "kirk", "galerkin", "rayleigh_ritz", "power_series"]
        }

    case = _modified(API, fixed)
    result = solve_natural_frequency(case, case.analyses.get("natural_frequency"))
    assert not result.result("fe").skipped
    for method in ("kirk", "galerkin", "rayleigh_ritz"):
        assert "fixed end" in result.result(method).skipped
        assert result.result(method).omega.size == 0
    assert "fixed end" in result.result("power_series").skipped
    codes = [w.code for w in result.warnings]
    assert codes.count("method-outside-assumptions") == 4
    case = load_case(DRILLSHIP).case
    settings = NaturalFrequencySettings(methods=("fe", "power_series"), modes=3)
    reason = solve_natural_frequency(case, settings).result("power_series").skipped
    assert "not uniform" in reason and "flex joint" in reason
    assert "8 sections" in reason and "above MWL" in reason


def test_skipped_method_in_summary_and_tables(tmp_path):
    def free_bottom(raw):
        raw["analyses"] = {"natural_frequency": {"methods": ["kirk", "fe"], "modes": 3}}

    raw = yaml.safe_load((CASES / "mining-riser-5000m.yaml").read_text())
    free_bottom(raw)
    path = tmp_path / "mining.yaml"
    path.write_text(yaml.safe_dump(raw))
    results = run_case(path)
    summary = results.output("natural_frequency").summary
    assert summary["method"] == "kirk"
    assert "free bottom" in summary["kirk"]["skipped"]
    assert "periods_s" not in summary  # the first method gave no numbers
    assert len(summary["fe"]["periods_s"]) == 3
    write_results(results, tmp_path / "out", plots=False)
    rows = _csv(tmp_path / "out" / "natural_frequency.csv")
    assert {r["method"] for r in rows} == {"fe"}
    assert "**kirk** gives no numbers" in (tmp_path / "out" / "report.md").read_text()


def test_sweep_with_compression_and_buckling():
    """T_r 0.95: compression near the bottom, still stable (fe gives periods, the power series
    refuses); T_r 0.2: the riser buckles, no periods and a warning."""
    case = load_case(API).case
    settings = NaturalFrequencySettings(
        methods=("fe", "power_series"), modes=3, sweep=TensionSweep(tension_ratios=(0.2, 0.95))
    )
    result = solve_natural_frequency(case, settings)
    buckled, compressed = result.sweep.results
    assert "buckles" in buckled[0].skipped
    assert np.all(np.isfinite(compressed[0].omega))
    assert "compression" in compressed[1].skipped
    codes = {w.code for w in result.warnings}
    assert {"sweep-compression", "buckled"} <= codes
    # less tension, longer periods
    assert compressed[0].periods[0] > result.result("fe").periods[0]


def test_sweep_point_at_own_tension_equals_the_case():
    case = load_case(API).case
    top = case.riser.top_tension
    settings = NaturalFrequencySettings(
        methods=("fe", "kirk"), modes=4, sweep=TensionSweep(top_tensions=(top,))
    )
    result = solve_natural_frequency(case, settings)
    for own, swept in zip(result.results, result.sweep.results[0], strict=True):
        assert swept.omega == pytest.approx(own.omega, rel=1e-10)


def test_moment_angle_flex_joint_is_linearised():
    def table(raw):
        raw["riser"]["top"] = {"connection": "flex_joint", "moment_angle": [[0, 0], [2, 200e3]]}

    case = _modified(API, table)
    result = solve_natural_frequency(case, NaturalFrequencySettings(modes=2))
    assert "flex-joint-linearised" in {w.code for w in result.warnings}
    stiff = copy.deepcopy(yaml.safe_load(API.read_text()))
    stiff["analyses"].pop("static", None)
    stiff["riser"]["top"] = {"connection": "flex_joint", "rotational_stiffness": "100 kN*m/deg"}
    same = solve_natural_frequency(resolve(stiff).case, NaturalFrequencySettings(modes=2))
    assert result.result("fe").omega == pytest.approx(same.result("fe").omega, rel=1e-12)


@pytest.mark.parametrize(
    "options, message",
    [
        ({"sweep": {"tension_ratios": [1.0], "top_tensions": [1e6]}}, "one of the two"),
        ({"sweep": {}}, "one of the two"),
        (
            {
                "references": [
                    {
                        "source": "x",
                        "methods": ["fe"],
                        "periods": [1.0],
                        "tension_ratio": 1.0,
                        "top_tension": 1e6,
                    }
                ]
            },
            "not both",
        ),
        (
            {
                "references": [
                    {"name": "a", "source": "x", "methods": ["fe"], "periods": [1.0]},
                    {"name": "a", "source": "y", "methods": ["fe"], "periods": [1.0]},
                ]
            },
            "used twice",
        ),
        ({"methods": ["fe", "frobenius"]}, "not allowed"),
        ({"galerkin_terms": 51}, "<= 50"),
    ],
)
def test_bad_options_are_case_errors(options, message):
    raw = yaml.safe_load(API.read_text())
    raw["analyses"]["natural_frequency"] = options
    with pytest.raises(CaseError) as info:
        resolve(raw)
    text = "\n".join(p.message for p in info.value.problems)
    assert message in text
    assert all(p.path[:2] == ("analyses", "natural_frequency") for p in info.value.problems)
