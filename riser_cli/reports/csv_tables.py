"""CSV writer: one ``<table>.csv`` per table, ``<quantity>_<unit>`` headers, output units.

The first line is a ``#`` comment with the provenance (read with ``pandas.read_csv(path,
comment="#")``); numbers carry 10 significant digits; missing values are empty.
"""

from __future__ import annotations

import csv
import io
import math
from typing import SupportsFloat

import numpy as np

from riser_cli.model.quantities import to_output
from riser_cli.model.results import CaseResults, Table
from riser_cli.reports.atomic import OutputDirectory
from riser_cli.reports.provenance import one_line, provenance_line

NAME = "csv"


def table_text(table: Table, provenance: str) -> str:
    """CSV text of ``table`` in output units."""
    buffer = io.StringIO()
    buffer.write(f"# {provenance} | {one_line(table.title)}\n")
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow([c.header for c in table.columns])
    converted = [
        c.values
        if c.is_text
        else np.asarray(to_output(np.asarray(c.values, dtype=float), c.quantity))
        for c in table.columns
    ]
    for row in range(table.n_rows):
        writer.writerow([cell_text(values[row]) for values in converted])
    return buffer.getvalue()


def cell_text(value: str | SupportsFloat) -> str:
    """The text of one CSV cell: numbers with 10 significant digits (``-0.0`` as ``0``), NaN
    as an empty cell, names on one line. The workbook (``reports/xlsx.py``) reads its cells
    from this text, so that both hold the same values."""
    if isinstance(value, str):
        # one row per line: a name with a line break would otherwise span lines
        return one_line(value)
    number = float(value)
    if math.isnan(number):
        return ""
    return f"{number + 0.0:.10g}"  # + 0.0 turns -0.0 into 0


def write(results: CaseResults, out: OutputDirectory, **_options) -> None:
    """Write every table of every analysis."""
    provenance = provenance_line(results)
    for output in results.all_outputs():
        for table in output.tables:
            out.write_text(f"{table.name}.csv", table_text(table, provenance))
