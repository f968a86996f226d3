"""Layout helpers shared by the presentations: the figure of a quantity along the riser.

Every "quantity along the riser" figure of the report (stresses, tensions, angles,
utilisations, envelopes, fatigue lives) is drawn by :func:`along_riser`, one line per method,
analysis or statistic, so that they all look alike: the quantity on the x axis against the
elevation (vertical risers), or the arc length on the x axis and the quantity on y for lines
far from vertical (catenaries), whose elevation folds the stations together.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Literal

import numpy as np

from riser_cli.model.quantities import to_output, unit_of
from riser_cli.model.results import Figure, Series


def with_unit(value: float | None, quantity: str, digits: int = 4) -> str:
    """``value`` [SI] in the output unit of ``quantity`` with its label, for report text
    (``12.5 kN``, ``30 deg``; a dimensionless value alone; ``–`` for None or not finite).

    The conversion is the units table's (:mod:`riser_cli.model.quantities`), as in the CSV
    columns, so text and tables never disagree on a unit.
    """
    if value is None or not math.isfinite(float(value)):
        return "–"
    label = unit_of(quantity).label
    number = f"{float(to_output(value, quantity)):.{digits}g}"
    return number if label in ("", "-") else f"{number} {label}"


#: Line styles in turn for the lines of one figure.
STYLES = ("-", "--", "-.", ":")

#: (label, values [SI], elevation or arc length [m]) of one line; a fourth item is its style.
Line = tuple[str, np.ndarray, np.ndarray] | tuple[str, np.ndarray, np.ndarray, str]


def along_riser(
    name: str,
    title: str,
    quantity: str,
    lines: Sequence[Line],
    against: Literal["elevation", "arc_length"] = "elevation",
    label: str = "",
    limits: Sequence[tuple[float, str]] = (),
    log: bool = False,
) -> Figure:
    """A figure of ``quantity`` along the riser, one line per entry of ``lines``.

    Parameters
    ----------
    name, title : str
        File stem and title of the figure.
    quantity : str
        Quantity of the values (its unit comes from the quantity table).
    lines : sequence of (label, values, position[, style])
        Values [SI] at the positions (elevation z or arc length s [m]); styles default to
        :data:`STYLES` in turn.
    against : {"elevation", "arc_length"}
        ``elevation``: the quantity on x against z on y (the riser stands upright in the plot);
        ``arc_length``: s on x, the quantity on y.
    label : str
        Axis label of the quantity without unit (default: its description).
    limits : sequence of (value [SI], label)
        Limits drawn across the plot at that value of the quantity.
    log : bool
        Logarithmic scale for the quantity (lives spanning decades).

    Returns
    -------
    Figure
    """
    series = []
    for index, line in enumerate(lines):
        text, values, position = line[0], line[1], line[2]
        style = line[3] if len(line) > 3 else STYLES[index % len(STYLES)]
        values = np.asarray(values, dtype=float)
        position = np.asarray(position, dtype=float)
        if against == "elevation":
            series.append(Series(text, values, position, style))
        else:
            series.append(Series(text, position, values, style))
    if against == "elevation":
        return Figure(
            name=name,
            title=title,
            x_quantity=quantity,
            y_quantity="elevation",
            series=tuple(series),
            x_label=label,
            vertical_lines=tuple(limits),
            x_log=log,
        )
    if log:
        raise ValueError("a logarithmic quantity axis is drawn against the elevation only")
    return Figure(
        name=name,
        title=title,
        x_quantity="arc_length",
        y_quantity=quantity,
        series=tuple(series),
        y_label=label,
        horizontal_lines=tuple(limits),
    )
