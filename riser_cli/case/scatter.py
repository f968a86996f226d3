"""Wave scatter diagrams from CSV files (``fatigue.scatter_diagram: {file: ...}``, and
``batch.scatter_diagram``).

The loader reads the file relative to the case file, turns occurrences into probabilities
(occurrences / total; per sector times the sector's probability when sectors are given as
files of their own), drops empty cells, lumps the cells into blocks when asked
(:mod:`riser_cli.numerics.scatter`) and writes the rows ``[Hs, Tp, probability, heading]``
inline into the resolved case, with ``scatter_source`` saying what was done (solvers never
read files; the case hash covers the rows).

Two CSV forms (``#`` lines are comments, cells separated by commas):

- a matrix, the common metocean layout: the first row holds the Tp values (its first cell is
  a label, e.g. ``hs\\tp``), each further row an Hs value then its occurrences per Tp; an empty
  cell is 0. A value may be a bin ``a-b``, taken at its centre ``(a + b) / 2``;
- a long table with the header ``hs,tp,occurrences`` (or ``probability`` for the last),
  optionally ``heading`` [deg], one row per cell.
"""

from __future__ import annotations

import csv
import io
import math
import os

import numpy as np

from riser_cli.case.errors import Problem
from riser_cli.case.yamlio import Marks
from riser_cli.numerics import scatter
from riser_cli.numerics.sn_damage import sn_curve

#: Scatter files larger than this are refused unread [bytes].
MAX_SCATTER_FILE_BYTES = 20_000_000
#: Most cells a scatter diagram may hold after lumping (each is a dynamic run).
MAX_SCATTER_CELLS = 5000
#: Problems reported per file before giving up.
_MAX_PROBLEMS = 20
#: Names the long form accepts for the weight column.
_WEIGHT_NAMES = ("occurrences", "occurrence", "count", "counts", "probability", "frequency")

#: Files read in this process: (path, mtime, size) -> (cells, problems); the variants of a
#: batch read their base case's file once.
_FILES: dict = {}
_FILES_SIZE = 8


def _path(name: str, case_file: str) -> str:
    if os.path.isabs(name):
        return name
    base = os.path.dirname(case_file) if case_file and not case_file.startswith("<") else ""
    return os.path.join(base, name)


def _value(text: str) -> float:
    """A number, or the centre of a bin ``a-b`` (a leading minus is a sign)."""
    text = text.strip()
    dash = text.find("-", 1)
    if dash > 0 and text[dash - 1] not in "eE":
        return 0.5 * (float(text[:dash]) + float(text[dash + 1 :]))
    return float(text)


def read_scatter_csv(
    path: str,
) -> tuple[list[tuple[float, float, float, float | None]], list[Problem]]:
    """Cells ``(hs [m], tp [s], occurrences, heading [deg] or None)`` of a scatter CSV file
    (either form, see the module docstring), and the problems found (file and line)."""
    try:
        stat = os.stat(path)
    except OSError:
        return [], [
            Problem(
                "no such scatter diagram file",
                file=path,
                hint="the path is relative to the case file",
            )
        ]
    key = (path, stat.st_mtime_ns, stat.st_size)
    if key in _FILES:
        cells, problems = _FILES[key]
        return list(cells), list(problems)
    if stat.st_size > MAX_SCATTER_FILE_BYTES:
        return [], [
            Problem(
                f"the scatter diagram file is larger than {MAX_SCATTER_FILE_BYTES:,} bytes",
                file=path,
            )
        ]
    try:
        with open(path, encoding="utf-8-sig") as handle:
            text = handle.read()
    except (OSError, UnicodeDecodeError) as exc:
        return [], [Problem(f"cannot read the scatter diagram file: {exc}", file=path)]
    cells, problems = _parse(text, path)
    if len(_FILES) >= _FILES_SIZE:
        _FILES.pop(next(iter(_FILES)))
    _FILES[key] = (tuple(cells), tuple(problems))
    return cells, problems


def _parse(text: str, path: str) -> tuple[list, list[Problem]]:
    rows = [
        (number, [c.strip() for c in next(csv.reader(io.StringIO(line)))])
        for number, line in enumerate(text.splitlines(), start=1)
        if line.strip() and not line.lstrip().startswith("#")
    ]
    if len(rows) < 2:
        return [], [
            Problem("the scatter diagram file needs a header row and at least one row", file=path)
        ]
    header_line, header = rows[0]
    names = [h.lower() for h in header]
    if "hs" in names and "tp" in names:
        return _long_form(rows, names, path)
    return _matrix_form(rows, path)


def _long_form(rows, names, path):
    weight = next((n for n in _WEIGHT_NAMES if n in names), None)
    if weight is None:
        return [], [
            Problem(
                f"scatter diagram header: {', '.join(names)}",
                file=path,
                line=rows[0][0],
                hint="the long form's header is hs,tp,occurrences (or probability), optionally heading",
            )
        ]
    i_h, i_t, i_w = names.index("hs"), names.index("tp"), names.index(weight)
    i_d = names.index("heading") if "heading" in names else None
    cells, problems = [], []
    for number, row in rows[1:]:
        if len(row) != len(names):
            problems.append(
                Problem(f"{len(row)} values, the header has {len(names)}", file=path, line=number)
            )
        else:
            try:
                hs, tp, w = _value(row[i_h]), _value(row[i_t]), float(row[i_w] or 0.0)
                heading = None if i_d is None else float(row[i_d])
            except ValueError:
                problems.append(Problem("a value is not a number", file=path, line=number))
            else:
                problems += _cell_problems(hs, tp, w, heading, path, number)
                cells.append((hs, tp, w, heading))
        if len(problems) > _MAX_PROBLEMS:
            break
    return cells, problems


def _matrix_form(rows, path):
    header_line, header = rows[0]
    problems: list[Problem] = []
    try:
        periods = [_value(c) for c in header[1:]]
    except ValueError:
        return [], [
            Problem(
                "the first row of a scatter matrix holds the Tp values after a label cell",
                file=path,
                line=header_line,
                hint="a matrix: first row label,Tp1,Tp2,...; then Hs,n1,n2,... per row; or the "
                "long form with the header hs,tp,occurrences",
            )
        ]
    if not periods:
        return [], [Problem("the scatter matrix has no Tp columns", file=path, line=header_line)]
    cells = []
    for number, row in rows[1:]:
        if len(row) > len(header):
            problems.append(
                Problem(f"{len(row)} values, the Tp row has {len(header)}", file=path, line=number)
            )
            continue
        try:
            hs = _value(row[0])
            counts = [float(c) if c else 0.0 for c in row[1:]]
        except ValueError:
            problems.append(Problem("a value is not a number", file=path, line=number))
            continue
        for tp, w in zip(periods, counts, strict=False):
            problems += _cell_problems(hs, tp, w, None, path, number)
            cells.append((hs, tp, w, None))
        if len(problems) > _MAX_PROBLEMS:
            break
    return cells, problems


def _cell_problems(hs, tp, w, heading, path, number) -> list[Problem]:
    values = (hs, tp, w) + (() if heading is None else (heading,))
    if not all(math.isfinite(v) for v in values):
        return [Problem("a value is not finite", file=path, line=number)]
    if w < 0.0:
        return [Problem(f"negative occurrences ({w:g})", file=path, line=number)]
    if w > 0.0 and (hs <= 0.0 or tp <= 0.0):
        return [Problem(f"Hs {hs:g} m and Tp {tp:g} s must be positive", file=path, line=number)]
    return []


def _sectors(spec: dict) -> list[dict]:
    """``[{file, heading, probability}]`` of a scatter block (one entry without sectors)."""
    if "sectors" in spec:
        return list(spec["sectors"])
    return [{"file": spec["file"], "heading": spec.get("heading"), "probability": None}]


def expand_scatter(
    spec: dict, where: tuple, marks: Marks, filename: str, sn: tuple[str, str] | None
):
    """The rows ``[Hs, Tp, probability, heading [deg] or None]`` of a scatter block read from
    its files, the ``scatter_source`` description, and the problems found.

    ``sn``: the fatigue block's (curve, environment), whose first slope m1 is the default
    exponent of the lumping rule.
    """

    def problem(message: str, path: tuple, hint: str = "") -> Problem:
        return Problem(message, path=path, line=marks.line(path), hint=hint, file=filename)

    has_file, has_sectors = "file" in spec, "sectors" in spec
    if has_file == has_sectors:
        return (
            None,
            None,
            [
                problem(
                    "give the scatter diagram's file or its sectors, not both"
                    if has_file
                    else "a scatter diagram block needs a file or sectors",
                    where,
                    "scatter_diagram: {file: scatter.csv} or {sectors: [{file, heading, probability}]}",
                )
            ],
        )
    sectors = _sectors(spec)
    problems: list[Problem] = []
    if has_sectors:
        total = sum(float(s["probability"]) for s in sectors)
        if abs(total - 1.0) > 1e-3:
            problems.append(
                problem(
                    f"the sectors' probabilities sum to {total:.6g}, not 1",
                    where + ("sectors",),
                    "give each sector the fraction of the time its waves come from it",
                )
            )
    hs, tp, p, heading = [], [], [], []
    occurrences = 0.0
    files = []
    for sector in sectors:
        path = _path(sector["file"], filename)
        files.append(sector["file"])
        cells, found = read_scatter_csv(path)
        problems += found
        if found:
            continue
        weights = np.array([c[2] for c in cells])
        if not weights.sum() > 0.0:
            problems.append(Problem("the scatter diagram has no occurrences", file=path))
            continue
        occurrences += float(weights.sum())
        share = 1.0 if sector.get("probability") is None else float(sector["probability"])
        probabilities = scatter.normalise(weights) * share
        for (h, t, w, d), q in zip(cells, probabilities, strict=True):
            if w <= 0.0:  # empty cells are dropped
                continue
            d = d if d is not None else sector.get("heading")
            hs.append(h)
            tp.append(t)
            p.append(float(q))
            heading.append(d)
    if problems:
        return None, None, problems
    cells_read = len(hs)
    source: dict = {"files": files, "cells": cells_read, "total_occurrences": occurrences}
    rows_hs, rows_tp, rows_p, rows_heading = np.array(hs), np.array(tp), np.array(p), heading
    lump = spec.get("lump")
    if lump:
        curve = sn_curve(*sn) if sn is not None else None
        exponent = float(lump.get("exponent", curve.m1 if curve is not None else 3.0))
        codes = {d: k for k, d in enumerate(dict.fromkeys(rows_heading))}
        g = np.array([codes[d] for d in rows_heading], dtype=int)
        if "blocks" in lump:
            hs_step, tp_step, origin = scatter.block_steps(rows_hs, rows_tp, int(lump["blocks"]), g)
        else:
            hs_step = float(lump.get("hs_step", math.inf))
            tp_step = float(lump.get("tp_step", math.inf))
            origin = (0.0, 0.0)
        if hs_step > 0.0 and tp_step > 0.0:
            bh, bt, bp, bg, _ = scatter.lump(
                rows_hs, rows_tp, rows_p, hs_step, tp_step, exponent, g, origin
            )
            back = {k: d for d, k in codes.items()}
            rows_hs, rows_tp, rows_p = bh, bt, bp
            rows_heading = [back[int(k)] for k in bg]
        source["lump"] = {
            "hs_step": hs_step,
            "tp_step": tp_step,
            "origin": list(origin),
            "exponent": exponent,
            "blocks": len(rows_hs),
        }
    if len(rows_hs) > MAX_SCATTER_CELLS:
        return (
            None,
            None,
            [
                problem(
                    f"the scatter diagram has {len(rows_hs)} cells, more than {MAX_SCATTER_CELLS}",
                    where,
                    "lump it into blocks: lump: {hs_step: 1, tp_step: 2} or lump: {blocks: 50}",
                )
            ],
        )
    rows = [
        [float(h), float(t), float(q)] + ([float(d)] if d is not None else [])
        for h, t, q, d in zip(rows_hs, rows_tp, rows_p, rows_heading, strict=True)
    ]
    return rows, source, []


def expand_scatter_files(doc: dict, marks: Marks, filename: str) -> list[Problem]:
    """Replace ``fatigue.scatter_diagram: {file: ...}`` (and ``batch.scatter_diagram``) by the
    rows the files hold (in place); ``scatter_source`` beside it says what was read."""
    problems: list[Problem] = []
    fatigue = doc.get("fatigue")
    if isinstance(fatigue, dict) and isinstance(fatigue.get("scatter_diagram"), dict):
        sn = (fatigue.get("sn_curve", "F1"), fatigue.get("environment", "seawater_cp"))
        rows, source, found = expand_scatter(
            fatigue["scatter_diagram"], ("fatigue", "scatter_diagram"), marks, filename, sn
        )
        problems += found
        if rows is not None:
            fatigue["scatter_diagram"] = rows
            fatigue["scatter_source"] = source
    batch = doc.get("batch")
    if isinstance(batch, dict) and isinstance(batch.get("scatter_diagram"), dict):
        spec = batch["scatter_diagram"]
        curve: tuple[str, str] | None = None
        if isinstance(fatigue, dict):
            curve = (fatigue.get("sn_curve", "F1"), fatigue.get("environment", "seawater_cp"))
        rows, source, found = expand_scatter(
            spec, ("batch", "scatter_diagram"), marks, filename, curve
        )
        problems += found
        if rows is not None:
            batch["scatter_diagram"] = rows
            batch["scatter_source"] = source
    return problems
