"""PNG writer: renders the :class:`Figure` specs of every analysis with matplotlib (Agg).

Two rules keep the plots honest: a series without a single finite point is left out of its
figure, and a figure left with no series is not written at all (nor linked from report.md,
which links only the files written). The layout is matplotlib's constrained layout, with long
axis labels and titles wrapped, so that no text falls outside the saved canvas.
"""

from __future__ import annotations

import io
import textwrap
from dataclasses import replace

import numpy as np

from riser_cli.model.quantities import QUANTITIES, to_output, unit_of
from riser_cli.model.results import CaseResults, Figure
from riser_cli.reports.atomic import OutputDirectory
from riser_cli.reports.provenance import provenance_line

NAME = "plots"
_LIMIT_COLOURS = ("C3", "C4", "C5", "0.3")
_LIMIT_DASHES = (":", "--", "-.", ":")


#: Figure size [in] and resolution [dpi] of every PNG.
FIGSIZE = (6.4, 4.8)
DPI = 110
#: Characters per line of a wrapped x label, y label and title: about the axes' width and
#: height at the default 10 pt font (DejaVu Sans averages ~0.6 em a character).
_WRAP = {"x": 72, "y": 58, "title": 58}


def _axis_label(label: str, quantity: str, axis: str = "x") -> str:
    text = label or QUANTITIES[quantity].description
    unit = unit_of(quantity).label
    text = f"{text} [{unit}]" if unit and unit != "-" else text
    return textwrap.fill(text, _WRAP[axis], break_on_hyphens=False)


def _has_finite(series) -> bool:
    """True when the series has something to draw: one finite point (both coordinates), a
    finite sample (histogram) or a finite grid value (contours)."""
    x = np.asarray(series.x, dtype=float)
    if series.kind == "histogram":
        return bool(np.isfinite(x).any())
    if series.kind in ("contour", "contourf"):
        return series.z is not None and bool(np.isfinite(np.asarray(series.z, float)).any())
    y = np.asarray(series.y, dtype=float)
    if x.shape != y.shape:
        return bool(np.isfinite(y).any())
    return bool((np.isfinite(x) & np.isfinite(y)).any())


def drawable(figure: Figure) -> Figure | None:
    """``figure`` without its series that have no finite value; None when none is left
    (the figure would be an empty frame: it is not written)."""
    kept = tuple(s for s in figure.series if _has_finite(s))
    if not kept:
        return None
    return figure if len(kept) == len(figure.series) else replace(figure, series=kept)


def _draw(ax, series, figure: Figure) -> None:
    """One series, drawn as its ``kind`` says (line, scatter, histogram, bar)."""
    x = to_output(np.asarray(series.x, dtype=float), figure.x_quantity)
    if series.kind == "histogram":
        x = x[np.isfinite(x)]
        if x.size:
            bins = int(np.clip(np.sqrt(x.size), 10, 60))
            ax.hist(x, bins=bins, density=True, alpha=0.45, color="C0", label=series.label)
        return
    y = to_output(np.asarray(series.y, dtype=float), figure.y_quantity)
    if series.kind in ("contour", "contourf") and series.z is not None:
        _draw_contour(ax, series, x, y)
        return
    if series.kind == "scatter":
        ax.plot(
            x, y, series.style if series.style != "-" else ".", ms=2, alpha=0.5, label=series.label
        )
    elif series.kind == "bar":
        bars = [s for s in figure.series if s.kind == "bar"]
        rank = next(i for i, s in enumerate(bars) if s is series)
        width = 0.8 / len(bars)
        ax.bar(x - 0.4 + width * (rank + 0.5), y, width=width, label=series.label)
    else:
        ax.plot(x, y, series.style, label=series.label)


def _draw_contour(ax, series, x, y) -> None:
    """Filled contours with a colour bar, or labelled contour lines (with a legend entry)."""
    z = to_output(np.asarray(series.z, dtype=float), series.z_quantity)
    levels = (
        to_output(np.asarray(series.levels, dtype=float), series.z_quantity)
        if series.levels
        else None
    )
    if not np.isfinite(z).any():
        return
    if series.kind == "contourf":
        filled = ax.contourf(x, y, z, levels=levels if levels is not None else 20, cmap="viridis")
        unit = unit_of(series.z_quantity).label
        text = f"{series.label} [{unit}]" if unit and unit != "-" else series.label
        ax.figure.colorbar(filled, ax=ax, label=text)
        return
    colour = series.style[0] if series.style and series.style[0] in "bgrcmykw" else "k"
    dashes = "--" if "--" in series.style else ("-." if "-." in series.style else "-")
    lines = ax.contour(x, y, z, levels=levels, colors=colour, linestyles=dashes, linewidths=1.0)
    ax.clabel(lines, fmt="%.3g", fontsize="x-small")
    ax.plot([], [], color=colour, linestyle=dashes, label=series.label)


def build_figure(figure: Figure, provenance: str):
    """The matplotlib figure of one :class:`Figure` spec, laid out.

    Drawn on its own Agg canvas, outside pyplot: writing results leaves the caller's backend
    (a notebook's inline plots) and pyplot's figure list alone, and nothing needs closing.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure as Canvas
    from matplotlib.layout_engine import ConstrainedLayoutEngine

    fig = Canvas(figsize=FIGSIZE, dpi=DPI)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    # constrained layout sizes the axes to their labels; the rect leaves a strip at the
    # bottom for the provenance line, which the layout does not place
    fig.set_layout_engine(ConstrainedLayoutEngine(rect=(0.0, 0.025, 1.0, 0.975)))
    for series in figure.series:
        _draw(ax, series, figure)
    if figure.x_tick_labels:
        ax.set_xticks(range(len(figure.x_tick_labels)))
        ax.set_xticklabels(figure.x_tick_labels, rotation=30, ha="right", fontsize="small")
    # limit lines: grey for one, distinct colours and dashes when several share a plot
    many = len(figure.vertical_lines) + len(figure.horizontal_lines) > 1
    for k, (value, label) in enumerate(figure.vertical_lines + figure.horizontal_lines):
        colour = _LIMIT_COLOURS[k % len(_LIMIT_COLOURS)] if many else "0.4"
        dash = _LIMIT_DASHES[k % len(_LIMIT_DASHES)] if many else ":"
        if k < len(figure.vertical_lines):
            ax.axvline(
                to_output(value, figure.x_quantity), color=colour, lw=0.9, ls=dash, label=label
            )
        else:
            ax.axhline(
                to_output(value, figure.y_quantity), color=colour, lw=0.9, ls=dash, label=label
            )
    if figure.x_log:
        ax.set_xscale("log")
    ax.set_xlabel(_axis_label(figure.x_label, figure.x_quantity, "x"))
    ax.set_ylabel(_axis_label(figure.y_label, figure.y_quantity, "y"))
    ax.set_title(textwrap.fill(figure.title, _WRAP["title"]))
    ax.grid(True, alpha=0.3)
    if len(figure.series) > 1 or figure.vertical_lines or figure.horizontal_lines:
        ax.legend(fontsize="small")
    fig.text(0.01, 0.005, provenance[:110], fontsize=5, color="0.5")
    return fig


def render_png(figure: Figure, provenance: str) -> bytes:
    """PNG bytes of one figure (the canvas of :data:`FIGSIZE` at :data:`DPI`)."""
    fig = build_figure(figure, provenance)
    buffer = io.BytesIO()
    fig.savefig(
        buffer,
        format="png",
        metadata={"Software": provenance.split(" | ")[0], "Description": provenance},
    )
    return buffer.getvalue()


def write(results: CaseResults, out: OutputDirectory, plots: bool = True, **_options) -> None:
    """Write one PNG per figure that has something to draw (nothing when ``plots`` is False)."""
    if not plots:
        return
    provenance = provenance_line(results)
    # the case data's figures (the vessel's RAOs) first, then the analyses'
    data = (results.case_data,) if results.case_data is not None else ()
    for output in (*data, *results.all_outputs()):
        for figure in output.figures:
            shown = drawable(figure)
            if shown is not None:
                out.write_bytes(f"{figure.name}.png", render_png(shown, provenance))
