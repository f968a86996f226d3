"""Batch variants: the base case with some keys set, validated like any case file.

The batch engine (:mod:`riser_cli.batch`) builds each variant of a ``batch:`` block or of
``analyses.monte_carlo`` here: the base case (:func:`variant_template`) with the variant's keys
set at their dotted paths (:mod:`riser_cli.case.paths`), then validated and built by
:func:`riser_cli.case.resolve`, the path every case file takes. The checks of the batch blocks
themselves run inside that load (:mod:`riser_cli.case.batch_checks`).
"""

from __future__ import annotations

import copy
import os
from collections.abc import Mapping
from dataclasses import dataclass

from riser_cli.case.batch_checks import (
    MAX_VARIANTS,
    MAX_VARIANTS_ENV,
    describe_value,
    max_variants,
    variant_limit,
    variant_template,
)
from riser_cli.case.errors import CaseError, Problem, format_path
from riser_cli.case.loader import LoadedCase, read_case_text, resolve
from riser_cli.case.paths import PathError, get_path, parse_path, set_path
from riser_cli.case.schema import schema_problems, validator_at
from riser_cli.case.yamlio import Marks, load_yaml
from riser_cli.model.batch import BatchSettings

__all__ = [
    "MAX_VARIANTS",
    "MAX_VARIANTS_ENV",
    "BatchSource",
    "build_batch",
    "describe_overrides",
    "load_batch_case",
    "max_variants",
    "resolve_variant",
    "variant_limit",
    "variant_raw",
    "variant_template",
]


def variant_raw(template: dict, overrides: Mapping[str, object]) -> dict:
    """A copy of ``template`` with every dotted key of ``overrides`` set."""
    raw = copy.deepcopy(template)
    for key, value in overrides.items():
        set_path(raw, key, copy.deepcopy(value))
    return raw


def describe_overrides(overrides: Mapping[str, object], limit: int = 6) -> str:
    """``vessel.offset = 10, riser.top_tension = '200 kN'`` (the first ``limit`` keys)."""
    items = list(overrides.items())
    text = ", ".join(f"{k} = {describe_value(v)}" for k, v in items[:limit])
    if len(items) > limit:
        text += f", ... ({len(items)} keys)"
    return text or "the base case"


def resolve_variant(
    template: dict,
    overrides: Mapping[str, object],
    index: int,
    marks: Marks | None = None,
    filename: str = "<case>",
) -> LoadedCase:
    """Validate and build one variant through :func:`riser_cli.case.resolve`.

    Raises
    ------
    CaseError
        Every problem of the variant; each message starts with the variant and the keys it
        sets, so a bad value is traced to its variant and key.
    """
    label = f"variant {index} ({describe_overrides(overrides)})"
    try:
        raw = variant_raw(template, overrides)
    except PathError as exc:
        raise CaseError(
            [
                Problem(
                    f"{label}: cannot set {format_path(exc.at)}",
                    file=filename,
                    hint="check the key",
                )
            ]
        ) from None
    try:
        return resolve(raw, marks, filename, schema_checked=_schema_valid(template, overrides))
    except CaseError as exc:
        keys = {parse_path(k) for k in overrides}
        problems = []
        for p in exc.problems:
            varied = any(p.path[: len(k)] == k for k in keys)
            note = " (a varied key)" if varied else ""
            problems.append(Problem(f"{label}{note}: {p.message}", p.path, p.line, p.hint, p.file))
        raise CaseError(problems) from None


#: Base cases (variant templates) checked against the schema: id -> (template, passed); the
#: entry keeps its template alive, so the id is not reused while it exists.
_VALID_TEMPLATES: dict = {}


def _schema_valid(template: dict, overrides: Mapping[str, object]) -> bool:
    """True when the variant is known to pass the case schema without validating it whole.

    That is when the base case passes it and every key the variant sets is already a number in
    the base case and gets a number its own schema accepts (the Monte Carlo samples): nothing
    else in the document changes. Otherwise False, and the variant is validated in full (which
    also gives the messages of any problem).
    """
    hit = _VALID_TEMPLATES.get(id(template))
    if hit is None or hit[0] is not template:
        passed = not schema_problems(template, Marks(), "")
        if len(_VALID_TEMPLATES) >= 8:
            _VALID_TEMPLATES.pop(next(iter(_VALID_TEMPLATES)))
        _VALID_TEMPLATES[id(template)] = (template, passed)
    elif not hit[1]:
        return False
    else:
        passed = True
    if not passed:
        return False
    for key, value in overrides.items():
        if isinstance(value, bool) or not isinstance(value, int | float):
            return False
        try:
            path = parse_path(key)
            current = get_path(template, path)
        except PathError:
            return False
        if isinstance(current, bool) or not isinstance(current, int | float):
            return False
        validator = validator_at(path)
        if validator is None or not validator.is_valid(value):
            return False
    return True


@dataclass(frozen=True)
class BatchSource:
    """A case file with a batch, as the batch engine needs it.

    Attributes
    ----------
    loaded : LoadedCase
        The validated base case (batch blocks included).
    raw : dict
        The case as written (the variants are built from it).
    marks : Marks
        Line numbers of ``raw``.
    filename : str
    """

    loaded: LoadedCase
    raw: dict
    marks: Marks
    filename: str

    @property
    def template(self) -> dict:
        """The base case of every variant (batch blocks removed, unit strings as numbers)."""
        return variant_template(self.raw, numbers=True)


def load_batch_case(path: str | os.PathLike) -> BatchSource:
    """Load and validate a case file for ``riser batch``."""
    filename = os.fspath(path)
    raw, marks = load_yaml(read_case_text(path), filename)
    if not isinstance(raw, dict):
        raise CaseError([Problem("a case file is a mapping of keys", line=1, file=filename)])
    loaded = resolve(raw, marks, filename)
    return BatchSource(loaded=loaded, raw=raw, marks=marks, filename=filename)


def build_batch(doc: dict) -> BatchSettings | None:
    """The :class:`BatchSettings` of a resolved case, or None when it has no ``batch:``."""
    block = doc.get("batch")
    return None if block is None else BatchSettings.from_options(block)
