"""Design-case regression: compare a run's ``summary.json`` with a stored baseline.

A baseline is a ``summary.json`` (its ``analyses`` and ``checks``) plus two optional keys:

- ``_provenance``: dotted key -> where the expected value comes from (hand calculation, paper,
  closed form, or "frozen regression value"); ``--update`` keeps the sources it has and marks
  values it adds as frozen;
- ``_tolerances``: dotted key (or a prefix ending in ``.*``) -> ``{"rtol": .., "atol": ..}`` or
  ``"ignore"``.

Wall times are never compared. A leaf is a number, a string, a boolean, None or a list (of any
of these, of lists or of mappings); lists and mappings inside a leaf are compared element by
element with the leaf's rtol and atol, and a difference names the element, e.g.
``analyses.operability.watch_circle[3].up_current_offset_m: -31.2 != -31.3 (...)``.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

from riser_cli.case.errors import CaseError, Problem
from riser_cli.reports.atomic import write_atomic

COMPARED_SECTIONS = ("analyses", "checks")
FROZEN = "frozen regression value"


@dataclass(frozen=True)
class Difference:
    """One compared value.

    Attributes
    ----------
    key : str
        Dotted path, e.g. ``analyses.properties.top_effective_tension_kN``.
    expected, actual : object
        Baseline and run values (None when missing).
    status : {"ok", "changed", "missing", "new"}
        ``changed`` and ``missing`` fail the check.
    relative : float or None
        |actual - expected| / |expected| for numbers; for a list, that of the first element
        beyond the tolerance, or the largest one when all are within it.
    detail : str
        What differs, element by element: ``"[3].offset_m: 12.000001 != 12.0 (rtol 1e-06,
        atol 1e-09)"``; empty when nothing does.
    """

    key: str
    expected: object
    actual: object
    status: str
    relative: float | None = None
    detail: str = ""

    @property
    def fails(self) -> bool:
        """True when this difference fails the check."""
        return self.status in ("changed", "missing")

    @property
    def message(self) -> str:
        """One line naming the key (and element) that differs and how."""
        if self.status == "missing":
            return f"{self.key}: missing (expected {_short(self.expected)})"
        if self.status == "new":
            return f"{self.key}: new ({_short(self.actual)})"
        return f"{self.key}{self.detail}" if self.detail else f"{self.key}: {self.status}"


def flatten(tree: dict, prefix: str = "") -> dict[str, object]:
    """Leaves of a nested dict under dotted keys (lists are leaves)."""
    out: dict[str, object] = {}
    for key, value in tree.items():
        if str(key).startswith("_"):
            continue
        dotted = f"{prefix}.{key}" if prefix else str(key)
        if isinstance(value, dict):
            out.update(flatten(value, dotted))
        else:
            out[dotted] = value
    return out


def compared_leaves(summary: dict) -> dict[str, object]:
    """The leaves a regression compares (analyses and checks, no wall times)."""
    leaves = flatten({k: summary[k] for k in COMPARED_SECTIONS if k in summary})
    return {k: v for k, v in leaves.items() if not k.endswith("wall_time_s")}


def _tolerance(key: str, tolerances: dict, rtol: float, atol: float):
    for pattern, value in tolerances.items():
        if pattern == key or (pattern.endswith(".*") and key.startswith(pattern[:-1])):
            if value == "ignore":
                return None
            return value.get("rtol", rtol), value.get("atol", atol)
    return rtol, atol


def _is_number(value) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _differences(expected, actual, rtol: float, atol: float, where: str = ""):
    """Compare two leaf values element by element.

    Returns the failing elements as ``(where, message, relative)`` and the largest relative
    difference of the numbers compared. Numbers pass when |actual - expected| <= atol + rtol
    |expected| (NaN equals NaN); strings, booleans and None must be equal; lists must have the
    same length; a mapping must have the expected keys (added keys pass, as new keys do at the
    top level).
    """
    if _is_number(expected) and _is_number(actual):
        if expected == actual or (math.isnan(expected) and math.isnan(actual)):
            return [], 0.0
        diff = abs(actual - expected)
        relative = diff / abs(expected) if expected else math.inf
        if diff <= atol + rtol * abs(expected):
            return [], relative
        text = f"{actual!r} != {expected!r} (rtol {rtol:g}, atol {atol:g})"
        return [(where, text, relative)], relative
    if isinstance(expected, list) and isinstance(actual, list):
        failures, worst = [], 0.0
        if len(expected) != len(actual):
            failures.append((where, f"length {len(actual)} != {len(expected)}", None))
        for i, (e, a) in enumerate(zip(expected, actual, strict=False)):
            inner, relative = _differences(e, a, rtol, atol, f"{where}[{i}]")
            failures.extend(inner)
            worst = max(worst, relative)
        return failures, worst
    if isinstance(expected, dict) and isinstance(actual, dict):
        failures, worst = [], 0.0
        for key, e in expected.items():
            if key not in actual:
                failures.append((f"{where}.{key}", "missing", None))
                continue
            inner, relative = _differences(e, actual[key], rtol, atol, f"{where}.{key}")
            failures.extend(inner)
            worst = max(worst, relative)
        return failures, worst
    # strings, booleans, None and changes of type (True == 1 in Python, but not here)
    if type(expected) is type(actual) and expected == actual:
        return [], 0.0
    return [(where, f"{_short(actual)} != {_short(expected)}", None)], 0.0


def _short(value, width: int = 80) -> str:
    text = repr(value)
    return text if len(text) <= width else text[: width - 3] + "..."


def _close(expected, actual, rtol: float, atol: float) -> tuple[bool, float | None, str]:
    """Whether ``actual`` is within tolerance of ``expected``, the relative difference
    (None when not numeric), and a description of the first failing element."""
    failures, worst = _differences(expected, actual, rtol, atol)
    numeric = _is_number(expected) and _is_number(actual)
    if not failures:
        return True, (worst if numeric or isinstance(expected, list) else None), ""
    where, text, relative = failures[0]
    detail = f"{where}: {text}"
    if len(failures) > 1:
        detail += f" (and {len(failures) - 1} more element{'s' if len(failures) > 2 else ''})"
    return False, relative, detail


def compare(baseline: dict, summary: dict, rtol: float, atol: float) -> list[Difference]:
    """Every compared value of ``baseline`` against ``summary``, plus the new keys."""
    expected = compared_leaves(baseline)
    actual = compared_leaves(summary)
    tolerances = baseline.get("_tolerances", {})
    out: list[Difference] = []
    for key, value in expected.items():
        tol = _tolerance(key, tolerances, rtol, atol)
        if tol is None:
            continue
        if key not in actual:
            out.append(Difference(key, value, None, "missing"))
            continue
        ok, relative, detail = _close(value, actual[key], *tol)
        status = "ok" if ok else "changed"
        out.append(Difference(key, value, actual[key], status, relative, detail))
    for key in actual.keys() - expected.keys():
        out.append(Difference(key, None, actual[key], "new"))
    return sorted(out, key=lambda d: d.key)


def baseline_path(baseline_dir: Path, case_path: Path) -> Path:
    """``<baseline_dir>/<case stem>/summary.json``."""
    return Path(baseline_dir) / Path(case_path).stem / "summary.json"


def _line_of(text: str, key: str) -> int | None:
    """First line of ``text`` where the JSON key ``key`` appears (for messages)."""
    needle = json.dumps(key) + ":"
    for number, line in enumerate(text.splitlines(), start=1):
        if needle in line.replace('" :', '":'):
            return number
    return None


def _tolerance_problem(value) -> str | None:
    """What is wrong with one ``_tolerances`` entry, or None."""
    if value == "ignore":
        return None
    if not isinstance(value, dict) or not value:
        return 'expected "ignore" or {"rtol": .., "atol": ..}'
    unknown = sorted(set(value) - {"rtol", "atol"})
    if unknown:
        return f"unknown key {unknown[0]!r} (rtol and atol are allowed)"
    for name, number in value.items():
        if not _is_number(number) or _unusable_numbers(number) or number < 0:
            return f"{name} must be a finite number >= 0, not {_short(number, 40)}"
    return None


class _LongInteger(str):
    """The digits of a JSON integer too long to convert (Python refuses beyond 4300 digits)."""


def _parse_int(digits: str):
    return _LongInteger(digits) if len(digits) > 400 else int(digits)


def _unusable_numbers(value, path: tuple = ()) -> list[tuple[tuple, object]]:
    """The numbers of ``value`` no run can be compared with: NaN, infinities (``NaN`` and
    ``Infinity`` are not JSON, but Python reads them) and integers beyond the float range.
    A run's ``summary.json`` writes an undefined value as ``null``."""
    if isinstance(value, dict):
        return [bad for k, v in value.items() for bad in _unusable_numbers(v, (*path, str(k)))]
    if isinstance(value, list):
        return [bad for i, v in enumerate(value) for bad in _unusable_numbers(v, (*path, i))]
    if isinstance(value, float) and not math.isfinite(value):
        return [(path, value)]
    if isinstance(value, _LongInteger):
        return [(path, f"an integer of {len(value.lstrip('-'))} digits")]
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) > 2**1023:
        return [(path, f"an integer of {len(str(abs(value)))} digits")]
    return []


def _last_key(path: tuple) -> str | None:
    keys = [part for part in path if isinstance(part, str)]
    return keys[-1] if keys else None


def load_baseline(path: Path, strict: bool = True) -> dict:
    """Read and check a baseline file.

    ``strict``: a baseline must hold at least one value to compare (one not ignored by its
    ``_tolerances``); ``riser check --update`` reads the old baseline with ``strict=False``.

    Raises
    ------
    CaseError
        The file cannot be read, is not JSON (with the line), is not laid out as a baseline
        (a mapping; ``analyses`` and ``checks`` mappings; ``_tolerances`` entries ``"ignore"``
        or ``{"rtol", "atol"}`` numbers >= 0), or, when ``strict``, holds nothing to compare.
    """
    name = str(path)
    # --update reads the old baseline too (to keep its _tolerances and _provenance), so a
    # broken one must be mended or removed first
    hint = "fix the file, or delete it and write it again with riser check --update"
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        why = exc.strerror if isinstance(exc, OSError) else "not a UTF-8 text file"
        raise CaseError([Problem(f"cannot read the baseline: {why}", file=name)]) from None
    try:
        data = json.loads(text, parse_int=_parse_int)
    except (json.JSONDecodeError, RecursionError) as exc:
        message = getattr(exc, "msg", "nested too deeply")
        line = getattr(exc, "lineno", None)
        raise CaseError(
            [Problem(f"the baseline is not valid JSON: {message}", line=line, hint=hint, file=name)]
        ) from None
    problems: list[Problem] = []
    if not isinstance(data, dict):
        raise CaseError(
            [Problem("a baseline is a JSON object (a summary.json)", line=1, hint=hint, file=name)]
        )
    for key in (*COMPARED_SECTIONS, "_tolerances", "_provenance"):
        if key in data and not isinstance(data[key], dict):
            problems.append(Problem("expected a mapping", (key,), _line_of(text, key), hint, name))
    for section in COMPARED_SECTIONS:
        if isinstance(data.get(section), dict):
            for where, value in _unusable_numbers(data[section], (section,)):
                leaf = _last_key(where)
                problems.append(
                    Problem(
                        f"{value} cannot be compared (a value is a finite number, or null)",
                        where,
                        _line_of(text, leaf) if leaf else None,
                        hint,
                        name,
                    )
                )
    tolerances = data.get("_tolerances", {})
    if isinstance(tolerances, dict):
        for key, value in tolerances.items():
            why = _tolerance_problem(value)
            if why:
                problems.append(Problem(why, ("_tolerances", key), _line_of(text, key), hint, name))
    if problems:
        raise CaseError(problems)
    if strict:
        leaves = compared_leaves(data)
        compared = [k for k in leaves if _tolerance(k, tolerances, 0.0, 0.0) is not None]
        if not compared:
            raise CaseError(
                [
                    Problem(
                        "the baseline holds no values to compare (nothing under analyses or "
                        "checks, or every value ignored by _tolerances)",
                        hint="write it with riser check --update",
                        file=name,
                    )
                ]
            )
    return data


def updated_baseline(
    old: dict | None, summary: dict, version: str, date: str
) -> tuple[dict, list[str]]:
    """New baseline from ``summary`` keeping the old provenance and tolerances.

    Returns the baseline and the keys whose value changed although the old baseline named an
    independent source for them (those sources need checking by hand).
    """
    old = old or {}
    provenance = dict(old.get("_provenance", {}))
    leaves = compared_leaves(summary)
    old_leaves = compared_leaves(old) if old else {}
    suspicious = []
    for key, value in leaves.items():
        source = provenance.get(key)
        if source is None:
            provenance[key] = f"{FROZEN} (riser_cli {version}, {date})"
        elif not source.startswith(FROZEN) and key in old_leaves:
            ok, _, _ = _close(old_leaves[key], value, 1e-9, 0.0)
            if not ok:
                suspicious.append(key)
    for key in list(provenance):
        if key not in leaves:
            del provenance[key]
    new = {
        "case": summary.get("case"),
        "riser_cli_version": version,
        "_provenance": dict(sorted(provenance.items())),
    }
    if "_tolerances" in old:
        new["_tolerances"] = old["_tolerances"]
    for section in COMPARED_SECTIONS:
        if section in summary:
            new[section] = _strip_times(summary[section])
    return new, suspicious


def _strip_times(tree):
    if isinstance(tree, dict):
        return {k: _strip_times(v) for k, v in tree.items() if k != "wall_time_s"}
    return tree


def write_baseline(path: Path, baseline: dict) -> None:
    """Write a baseline file atomically."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    write_atomic(Path(path), (json.dumps(baseline, indent=2, allow_nan=False) + "\n").encode())
