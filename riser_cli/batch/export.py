"""The store as a table: ``batch.csv`` and ``batch.xlsx`` (one row per variant).

Columns: ``variant``, ``label``, ``status``, one column per varied key (its dotted path), one
per kept summary value (``analyses.<analysis>.<key>``, unit in its name), then ``error``,
``seed``, timings, the worker, the session, the attempts, the tool version and the variant's
resolved-case SHA-256. A column whose values are all numbers (or empty) is numeric; any other
is text (for instance a matrix of values written with units, ``"10 ft"``).
"""

from __future__ import annotations

import math

import numpy as np

from riser_cli.model.results import Code, Column, Strong, Table, Text, TextTable


def _column(name: str, values: list) -> Column:
    numeric = all(
        v is None or (isinstance(v, int | float) and not isinstance(v, bool)) for v in values
    )
    if numeric:
        return Column(
            "value",
            np.array([math.nan if v is None else float(v) for v in values], dtype=float),
            label=name,
        )
    return Column("value", tuple("" if v is None else str(v) for v in values), label=name)


def store_table(rows, input_keys: list[str] | None = None, name: str = "batch") -> Table:
    """The rows of a store as one :class:`Table` (see the module docstring)."""
    rows = list(rows)
    inputs = list(input_keys or [])
    outputs: list[str] = []
    for row in rows:
        for key in row.inputs:
            if key not in inputs:
                inputs.append(key)
        for key in row.outputs:
            if key not in outputs:
                outputs.append(key)
    columns = [
        _column("variant", [r.variant for r in rows]),
        Column("value", tuple(r.label for r in rows), label="label"),
        Column("value", tuple(r.status for r in rows), label="status"),
    ]
    for key in inputs:
        columns.append(_column(key, [r.inputs.get(key) for r in rows]))
    for key in outputs:
        columns.append(_column(key, [r.outputs.get(key) for r in rows]))
    columns += [
        Column("value", tuple(r.error or "" for r in rows), label="error"),
        _column("seed", [r.seed for r in rows]),
        Column("value", tuple(r.started_utc or "" for r in rows), label="started_utc"),
        _column("wall_time_s", [r.wall_time_s for r in rows]),
        _column("cpu_time_s", [r.cpu_time_s for r in rows]),
        Column("value", tuple(r.worker or "" for r in rows), label="worker"),
        _column("session", [r.session for r in rows]),
        _column("attempts", [r.attempts for r in rows]),
        Column("value", tuple(r.riser_cli_version or "" for r in rows), label="riser_cli_version"),
        Column("value", tuple(r.case_hash or "" for r in rows), label="case_hash"),
    ]
    return Table(
        name=name,
        title="Batch variants",
        description="One row per variant: varied keys, kept summary values, status and error, "
        "timings.",
        columns=tuple(columns),
    )


def governing_variants(rows) -> dict[str, dict]:
    """Per design code (and fatigue): the variant with the largest utilisation.

    From the kept ``checks.<code>.max_utilisation``, ``.pass`` and ``.status`` of the completed
    variants. Each entry: ``governing_variant``, its ``label``, ``inputs`` (varied keys),
    ``max_utilisation`` and ``status``, and how many variants passed, failed and were not evaluated. A variant
    without a ``pass`` counts as not evaluated, never as a pass.
    """
    codes: list[str] = []
    for row in rows:
        for key in row.outputs:
            parts = key.split(".")
            if len(parts) == 3 and parts[0] == "checks" and parts[2] == "status":
                if parts[1] not in codes:
                    codes.append(parts[1])
    out: dict[str, dict] = {}
    for code in codes:
        best = None
        counts = {"pass": 0, "fail": 0, "not evaluated": 0}
        for row in rows:
            if row.status != "ok":
                continue
            verdict = row.outputs.get(f"checks.{code}.pass")
            counts["not evaluated" if verdict is None else ("pass" if verdict else "fail")] += 1
            u = row.outputs.get(f"checks.{code}.max_utilisation")
            if isinstance(u, int | float) and math.isfinite(u) and (best is None or u > best[0]):
                best = (float(u), row)
        entry: dict = {
            "governing_variant": None if best is None else best[1].variant,
            "label": None if best is None else best[1].label,
            "inputs": {} if best is None else dict(best[1].inputs),
            "max_utilisation": None if best is None else best[0],
            "status": "not evaluated"
            if best is None
            else best[1].outputs.get(f"checks.{code}.status", "not evaluated"),
            "variants_passed": counts["pass"],
            "variants_failed": counts["fail"],
            "variants_not_evaluated": counts["not evaluated"],
        }
        out[code] = entry
    return out


def governing_table(governing: dict[str, dict]) -> TextTable:
    """The report's table of :func:`governing_variants`: one row per code."""
    rows = []
    for code, e in governing.items():
        u = e["max_utilisation"]
        inputs = ", ".join(f"{k} = {v}" for k, v in e["inputs"].items())
        what = " ".join(x for x in (e["label"] or "", inputs) if x) or "–"
        status = e["status"]
        shown: Text = (
            "PASS"
            if status == "pass"
            else (Strong("FAIL"),)
            if status == "fail"
            else "NOT EVALUATED"
        )
        rows.append(
            (
                (Code(code),),
                "–" if e["governing_variant"] is None else str(e["governing_variant"]),
                what,
                "–" if u is None else f"{u:.3f}",
                shown,
                f"{e['variants_passed']} / {e['variants_failed']} / {e['variants_not_evaluated']}",
            )
        )
    return TextTable(
        headers=(
            "check",
            "governing variant",
            "its inputs",
            "max utilisation",
            "its result",
            "variants passed / failed / not evaluated",
        ),
        rows=tuple(rows),
    )
