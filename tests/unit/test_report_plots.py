"""Report figures and tables of lines that are not vertical, and the PNG layout (issue 13).

A catenary's station at arc length s is not at z = top z - s: the envelope and check plots,
``envelopes.csv`` and ``checks.csv`` must put it at its solved z, which lies in the water
column and ends at the two end positions the case gives. Every text of every figure must lie
on the saved canvas, and a figure with nothing finite to draw is not written nor linked.
"""

from __future__ import annotations

import copy
from dataclasses import replace

import numpy as np
import pytest
import yaml
from matplotlib import pyplot as plt

from riser_cli.model.quantities import QUANTITIES
from riser_cli.model.results import Figure, Series
from riser_cli.pipeline import run_case, write_results
from riser_cli.reports.plots import build_figure, drawable
from tests.conftest import CASES

CATENARY = CASES / "catenary-mooring.yaml"
API = CASES / "api2j-500-20-1.yaml"
#: Sea-bed penetration of the chain on its springs: submerged weight ~1000 N/m over a
#: stiffness of 1e5 N/m/m is ~1 cm; 0.1 m leaves room for the coarse mesh.
PENETRATION = 0.1


def _figures(results) -> dict[str, Figure]:
    return {f.name: f for o in results.all_outputs() for f in o.figures}


def _tables(results) -> dict:
    return {t.name: t for o in results.all_outputs() for t in o.tables}


@pytest.fixture(scope="module")
def catenary(tmp_path_factory):
    """The bundled catenary, statics only on 22 segments, with a yield strength and API RP
    2RD so that the checks give a utilisation at every station."""
    raw = yaml.safe_load(CATENARY.read_text())
    raw = copy.deepcopy(raw)
    raw["analyses"] = {
        "properties": {"elements": 22},
        "lumped_mass": {"segments": 22, "duration": 0},
    }
    raw["riser"]["sections"][0]["yield_strength"] = 4.1e8
    raw["criteria"] = {"api_rp_2rd": {"design_case": "operating"}}
    path = tmp_path_factory.mktemp("catenary") / "catenary.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return raw, run_case(path)


@pytest.fixture(scope="module")
def api2j():
    """The bundled API 2J drilling riser, properties and statics only."""
    return run_case(API, only=["static"])


def test_catenary_envelopes_and_checks_lie_between_the_sea_bed_and_the_fairlead(catenary):
    raw, results = catenary
    depth = raw["environment"]["water_depth"]
    top_z = raw["riser"]["top"]["position"][2]
    anchor_z = raw["riser"]["bottom"]["position"][2]
    figures = _figures(results)
    checked = ["envelopes_bending_stress", "envelopes_von_mises", "envelopes_tension"]
    checked.append("checks_utilisation")
    for name in checked:
        figure = figures[name]
        assert figure.y_quantity == "elevation"
        assert figure.series, name
        for series in figure.series:
            z = np.asarray(series.y, dtype=float)
            # the line hangs in the water: from the fairlead to the sea bed, not to top z - L
            assert z.max() <= top_z + 1e-9, (name, series.label)
            assert z.min() >= -depth - PENETRATION, (name, series.label)
            # pinned ends at the case's end positions
            assert z[0] == pytest.approx(top_z, abs=1e-9), (name, series.label)
            assert z[-1] == pytest.approx(anchor_z, abs=1e-6), (name, series.label)
    tables = _tables(results)
    for name in ("envelopes", "checks"):
        z = np.asarray(tables[name].column("elevation_m").values, dtype=float)
        assert z.max() <= top_z + 1e-9 and z.min() >= -depth - PENETRATION, name
    # the checks table carries the same z as the solved shape, station by station
    shape = tables["lumped_mass"]
    checks = tables["checks"]
    rows = np.asarray(checks.column("analysis").values) == "lumped_mass"
    np.testing.assert_allclose(
        np.asarray(checks.column("elevation_m").values, float)[rows],
        np.asarray(shape.column("elevation_m").values, float),
        atol=1e-9,
    )


def test_a_line_far_from_vertical_is_also_drawn_against_arc_length(catenary):
    raw, results = catenary
    figures = _figures(results)
    length = raw["riser"]["sections"][0]["length"]
    for name in ("envelopes_bending_stress", "envelopes_von_mises", "envelopes_tension"):
        by_s = figures[f"{name}_arc_length"]
        assert by_s.x_quantity == "arc_length"
        for series in by_s.series:
            s = np.asarray(series.x, dtype=float)
            assert s[0] == 0.0 and s[-1] == pytest.approx(length)
    by_s = figures["checks_utilisation_arc_length"]
    utilisation = figures["checks_utilisation"]
    assert [x.label for x in by_s.series] == [x.label for x in utilisation.series]
    for along, against_z in zip(by_s.series, utilisation.series, strict=True):
        np.testing.assert_array_equal(along.y, against_z.x)
        assert along.x[0] == 0.0 and along.x[-1] == pytest.approx(length)
    # the properties analysis knows no shape of a two-point line: no elevation column, and
    # its (vertical-hang) tension profile is drawn against arc length
    properties = _tables(results)["properties"]
    assert "elevation_m" not in {c.header for c in properties.columns}
    assert figures["properties_tension"].x_quantity == "arc_length"


def test_a_vertical_riser_keeps_elevation_equal_to_top_minus_arc_length(api2j):
    results = api2j
    figures = _figures(results)
    assert not any(name.endswith("_arc_length") for name in figures)
    table = _tables(results)["envelopes"]
    s = np.asarray(table.column("arc_length_m").values, float)
    z = np.asarray(table.column("elevation_m").values, float)
    top = yaml.safe_load(API.read_text())["riser"]["top"]
    top_z = top.get("elevation", 0.0)
    np.testing.assert_allclose(z, top_z - s, atol=1e-9)


def text_outside_canvas(fig) -> list[tuple[str, tuple[float, ...]]]:
    """Texts drawn on ``fig`` (titles, axis labels, offset texts, tick labels within the view,
    legend entries, contour labels, figure texts, colour-bar labels) whose window extent on
    the Agg canvas leaves the canvas; half a pixel of slack for anti-aliasing."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    width, height = fig.canvas.get_width_height()
    texts = list(fig.texts)
    for ax in fig.axes:
        texts += [ax.title, ax._left_title, ax._right_title, *ax.texts]
        for axis in (ax.xaxis, ax.yaxis):
            texts += [axis.label, axis.get_offset_text()]
            lo, hi = sorted(axis.get_view_interval())
            # relative to the axis (spectra of 1e-9 m^2 s would take an absolute slack of
            # 1e-9 as a whole tick step)
            slack = 1e-9 * max(abs(lo), abs(hi))
            # tick labels exist for locations outside the view too; only those inside are drawn
            for locs, labels in (
                (axis.get_majorticklocs(), axis.get_majorticklabels()),
                (axis.get_minorticklocs(), axis.get_minorticklabels()),
            ):
                texts += [
                    t for v, t in zip(locs, labels, strict=True) if lo - slack <= v <= hi + slack
                ]
        legend = ax.get_legend()
        if legend is not None:
            texts += list(legend.get_texts())
    out = []
    for text in texts:
        if not text.get_visible() or not text.get_text().strip():
            continue
        box = text.get_window_extent(renderer)
        if box.x0 < -0.5 or box.y0 < -0.5 or box.x1 > width + 0.5 or box.y1 > height + 0.5:
            out.append((text.get_text(), tuple(round(v, 1) for v in box.extents)))
    return out


def assert_on_canvas(figure: Figure) -> None:
    """Every text of the rendered ``figure`` lies within its canvas."""
    shown = drawable(figure)
    assert shown is not None, figure.name
    fig = build_figure(shown, "riser_cli test | provenance of the figure " * 4)
    try:
        clipped = text_outside_canvas(fig)
    finally:
        plt.close(fig)
    assert not clipped, (figure.name, clipped)


def _longest(n: int) -> list[str]:
    """The quantities with the ``n`` longest descriptions (the default axis labels)."""
    return sorted(QUANTITIES, key=lambda q: len(QUANTITIES[q].description))[-n:]


def _representative() -> list[Figure]:
    """Cheap figures with the texts that push a layout hardest: the longest default axis
    labels (in both axes, with large tick values), a long title, a many-entry legend,
    rotated category labels, a logarithmic axis, a colour bar."""
    t = np.linspace(0.0, 120.0, 50)
    figures = []
    long_y = _longest(3)
    for k, quantity in enumerate(long_y):
        other = long_y[(k + 1) % len(long_y)]
        figures.append(
            Figure(
                name=f"long_{quantity}",
                title="A long title that names the analysis, the quantity and the load case "
                "it belongs to",
                x_quantity=other,
                y_quantity=quantity,
                series=tuple(
                    Series(f"series number {i} with a long label", t * 1e5, 8.5e5 + i * t * 1e3)
                    for i in range(6)
                ),
                vertical_lines=((1e6, "a limit"),),
                horizontal_lines=((9e5, "another limit"),),
            )
        )
    figures.append(
        Figure(
            name="bars",
            title="Bars",
            x_quantity="value",
            y_quantity="utilisation",
            series=(Series("a", np.arange(4.0), np.array([0.5, 1.2, 0.3, 0.9]), kind="bar"),),
            x_tick_labels=("minimum top tension", "upper mean angle", "lower max angle", "x"),
            horizontal_lines=((1.0, "limit"),),
        )
    )
    figures.append(
        Figure(
            name="log",
            title="Log axis",
            x_quantity="fatigue_life",
            y_quantity="elevation",
            series=(Series("life", np.logspace(0, 9, 30), -np.linspace(0, 1500, 30)),),
            x_log=True,
        )
    )
    grid = np.linspace(1.0, 20.0, 12)
    figures.append(
        Figure(
            name="contours",
            title="Filled contours",
            x_quantity="period",
            y_quantity="significant_wave_height",
            series=(
                Series(
                    "a colour-bar label of some length",
                    grid,
                    grid,
                    kind="contourf",
                    z=np.add.outer(grid, grid),
                ),
            ),
        )
    )
    return figures


@pytest.mark.parametrize("figure", _representative(), ids=lambda f: f.name)
def test_no_text_of_a_figure_leaves_the_canvas(figure):
    assert_on_canvas(figure)


def test_catenary_envelope_figures_keep_their_texts_on_the_canvas(catenary):
    _, results = catenary
    for figure in results.envelope_output.figures:
        assert_on_canvas(figure)


def test_series_without_finite_values_are_dropped_and_empty_figures_not_written(tmp_path, api2j):
    nan = np.full(5, np.nan)
    s = np.arange(5.0)
    mixed = Figure(
        "mixed",
        "m",
        "utilisation",
        "elevation",
        (Series("none", nan, -s), Series("some", s / 10, -s)),
    )
    empty = Figure("empty", "e", "utilisation", "elevation", (Series("none", nan, -s),))
    assert [x.label for x in drawable(mixed).series] == ["some"]
    assert drawable(empty) is None
    # the API 2J drilling riser has only angle (single-valued) checks: no per-station
    # utilisation to plot along the riser, so no such figure is written nor linked; the
    # angles' utilisations are drawn as bars instead
    results = api2j
    checks = next(o for o in results.all_outputs() if o.name == "checks")
    names = {f.name for f in checks.figures}
    assert "checks_criteria_utilisation" in names
    out = tmp_path / "api2j"
    # the design-check section alone: the other sections' plots are not under test (time)
    write_results(
        replace(results, outputs=(), envelope_output=None, fatigue_output=None), out, plots=True
    )
    report = (out / "report.md").read_text(encoding="utf-8")
    assert not (out / "checks_utilisation.png").exists()
    assert "checks_utilisation.png" not in report
    assert (out / "checks_criteria_utilisation.png").exists()
    assert "(checks_criteria_utilisation.png)" in report
    bars = next(f for f in checks.figures if f.name == "checks_criteria_utilisation")
    heights = {s.label: np.asarray(s.y, float) for s in bars.series}
    angle = list(bars.x_tick_labels).index("lower mean angle")
    summary = results.checks["api_rp_16q"]
    # the lower mean angle governs the static analysis: its bar is the check's maximum
    assert heights["static"][angle] == pytest.approx(summary["max_utilisation"], rel=1e-12)
