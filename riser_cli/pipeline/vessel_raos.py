"""The figures of the vessel's RAO table: amplitude and phase per DOF, one line per heading.

Layout only: the values are the case's :class:`~riser_cli.model.vessel.RaoTable` as loaded (in
the project's conventions, whatever file they came from), in the output units of the
quantities ``<dof>_rao`` and ``<dof>_phase``. A DOF whose amplitude is zero at every heading
and period has no figures.
"""

from __future__ import annotations

import numpy as np

from riser_cli.model.results import Block, Figure, FigureRef, Paragraph, Series
from riser_cli.model.vessel import RAO_DOFS, RaoTable
from riser_cli.pipeline.layout import STYLES, with_unit


def rao_figures(table: RaoTable) -> tuple[Figure, ...]:
    """Amplitude and phase lag against the wave period, per DOF, one line per heading."""
    labels = [with_unit(h, "heading") for h in table.headings]
    out: list[Figure] = []
    for j, dof in enumerate(RAO_DOFS):
        amplitude = table.amplitudes[:, :, j]
        if not np.any(amplitude > 0.0):
            continue
        for part, quantity, values, y_label in (
            ("amplitude", f"{dof}_rao", amplitude, f"{dof.capitalize()} RAO amplitude"),
            ("phase", f"{dof}_phase", table.phases[:, :, j], f"{dof.capitalize()} phase lag"),
        ):
            out.append(
                Figure(
                    name=f"vessel_rao_{dof}_{part}",
                    title=f"Vessel {dof} RAO {part} per wave heading ({table.source})",
                    x_quantity="period",
                    y_quantity=quantity,
                    x_label="Wave period",
                    y_label=y_label,
                    series=tuple(
                        Series(
                            f"heading {label}",
                            table.periods,
                            values[i],
                            STYLES[(i // 10) % len(STYLES)] + ".",
                        )
                        for i, label in enumerate(labels)
                    ),
                )
            )
    return tuple(out)


def rao_blocks(figures: tuple[Figure, ...], source: str) -> tuple[Block, ...]:
    """The report's paragraph and figure references for the RAO figures."""
    if not figures:
        return ()
    return (
        Paragraph(
            f"Vessel RAOs ({source}) in the project's conventions: amplitude per unit wave "
            "amplitude and phase lag relative to the wave elevation at the RAO origin, per "
            "degree of freedom, one line per wave heading (direction of travel).",
            lead="RAOs",
        ),
        *(FigureRef(f.name) for f in figures),
    )
