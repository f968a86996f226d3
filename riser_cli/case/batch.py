"""Batches in the case file: the ``batch:`` block, ``analyses.monte_carlo``, and variants.

This module is the case layer's part of the batch engine: it checks and builds the batch
settings, reads dotted case paths (``riser.sections[2].drag_coefficient``), and turns one
variant (the base case with some keys set) into a validated case through
:func:`riser_cli.case.resolve`, the same path every case file takes.
"""

from __future__ import annotations

import contextlib
import contextvars
import copy
import difflib
import math
import os
import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, overload

from riser_cli.case.errors import CaseError, Path, Problem, format_path
from riser_cli.case.schema import normalise, range_problems, schema_problems, subschema_at
from riser_cli.case.yamlio import Marks, load_yaml
from riser_cli.model.batch import (
    BatchSettings,
    Distribution,
    Execution,
    LoadCase,
    MonteCarloSettings,
    RandomVariable,
    Response,
)
from riser_cli.numerics.expressions import ExpressionError, parse
from riser_cli.numerics.sampling import parameter_problem

if TYPE_CHECKING:  # riser_cli.case.loader imports this module
    from riser_cli.case.loader import LoadedCase

_PART = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)((?:\[[0-9]+\])*)")
_INDEX = re.compile(r"\[([0-9]+)\]")
#: Blocks a variant cannot vary (the batch itself).
_NOT_VARIABLE = (("batch",), ("analyses", "monte_carlo"))
#: Keys of analyses.monte_carlo that only say where it runs (not part of its definition).
EXECUTION_KEYS = ("workers",)


#: Most variants one batch may have (matrix combinations times case-list entries, or Monte
#: Carlo runs): above it the batch is refused at load time, before anything is built or run.
MAX_VARIANTS = 100_000
#: Environment variable that overrides :data:`MAX_VARIANTS` (a positive whole number).
MAX_VARIANTS_ENV = "RISER_MAX_VARIANTS"
_VARIANT_LIMIT: contextvars.ContextVar[int | None] = contextvars.ContextVar(
    "riser_variant_limit", default=None
)


class PathError(ValueError):
    """A dotted path that cannot be read."""


def max_variants() -> int:
    """The batch size limit in force: :func:`variant_limit`, else the environment, else the default.

    Raises
    ------
    CaseError
        ``RISER_MAX_VARIANTS`` is set but is not a positive whole number.
    """
    limit = _VARIANT_LIMIT.get()
    if limit is not None:
        return limit
    text = os.environ.get(MAX_VARIANTS_ENV, "").strip()
    if not text:
        return MAX_VARIANTS
    if not text.isdigit() or int(text) < 1:
        raise CaseError(
            [
                Problem(
                    f"{MAX_VARIANTS_ENV}={text[:40]!r} is not a positive whole number",
                    file=MAX_VARIANTS_ENV,
                    hint=f"set it to the largest batch to allow, e.g. {MAX_VARIANTS}, or unset it",
                )
            ]
        )
    return int(text)


@contextlib.contextmanager
def variant_limit(limit: int | None) -> Iterator[None]:
    """Within the block, batches of up to ``limit`` variants load (None: leave it as it is)."""
    token = _VARIANT_LIMIT.set(limit if limit is not None else _VARIANT_LIMIT.get())
    try:
        yield
    finally:
        _VARIANT_LIMIT.reset(token)


def parse_path(text: str) -> Path:
    """``"riser.sections[2].drag_coefficient"`` -> ``("riser", "sections", 2, "drag_coefficient")``."""
    if not isinstance(text, str) or not text:
        raise PathError("an empty key")
    parts: list[str | int] = []
    for chunk in text.split("."):
        match = _PART.fullmatch(chunk)
        if not match:
            raise PathError(f"{text!r} is not a dotted case path (e.g. riser.sections[0].length)")
        parts.append(match.group(1))
        parts.extend(int(i) for i in _INDEX.findall(match.group(2)))
    return tuple(parts)


def get_path(data: object, path: Path) -> object:
    """Value at ``path`` in nested dicts and lists; KeyError when absent."""
    for part in path:
        if isinstance(part, int):
            if not isinstance(data, list) or part >= len(data):
                raise KeyError(part)
            data = data[part]
        else:
            if not isinstance(data, dict) or part not in data:
                raise KeyError(part)
            data = data[part]
    return data


def set_path(data: dict, path: Path, value: object) -> None:
    """Set ``path`` in ``data`` in place, creating missing mappings on the way.

    Raises
    ------
    KeyError
        A list index beyond the list, or a step through something that is not a mapping/list.
    """
    node: object = data
    for depth, part in enumerate(path[:-1]):
        nxt = path[depth + 1]
        if isinstance(part, int):
            if not isinstance(node, list) or part >= len(node):
                raise KeyError(format_path(path[: depth + 1]))
            node = node[part]
            continue
        if not isinstance(node, dict):
            raise KeyError(format_path(path[: depth + 1]))
        if part not in node or node[part] is None:
            if isinstance(nxt, int):
                raise KeyError(format_path(path[: depth + 1]))
            node[part] = {}
        node = node[part]
    last = path[-1]
    if isinstance(last, int):
        if not isinstance(node, list) or last >= len(node):
            raise KeyError(format_path(path))
        node[last] = value
    elif isinstance(node, dict):
        node[last] = value
    else:
        raise KeyError(format_path(path))


def variant_template(raw: dict, numbers: bool = False) -> dict:
    """The base case of the variants: ``raw`` without the batch blocks (deep copy).

    With ``numbers``, quantities written with a unit (``"16 in"``) become numbers in the case
    unit, once, so that the variants do not parse them again; nothing else changes (no defaults
    are filled in), so each variant is still validated and completed by ``resolve``.
    """
    template = copy.deepcopy(raw)
    template.pop("batch", None)
    analyses = template.get("analyses")
    if isinstance(analyses, dict):
        analyses.pop("monte_carlo", None)
    if numbers:
        from riser_cli.case.schema import _resolve, case_schema

        template = _units_to_numbers(template, _resolve(case_schema()))
    return template


@overload
def _units_to_numbers(value: dict, schema: dict) -> dict[str, Any]: ...
@overload
def _units_to_numbers(value: object, schema: dict) -> object: ...
def _units_to_numbers(value: object, schema: dict) -> object:
    """Copy of ``value`` with every unit string at a quantity converted (no defaults added)."""
    from riser_cli.case.schema import _properties, _resolve
    from riser_cli.case.units import UnitProblem, to_canonical

    schema = _resolve(schema)
    if "x-unit" in schema:
        if isinstance(value, str):
            try:
                return to_canonical(value, schema["x-unit"] or "dimensionless")
            except UnitProblem:
                return value
        return value
    if isinstance(value, dict):
        props = _properties(schema)
        return {k: _units_to_numbers(v, props[k]) if k in props else v for k, v in value.items()}
    if isinstance(value, list):
        prefix = schema.get("prefixItems", [])
        items = schema.get("items")
        out = []
        for index, item in enumerate(value):
            if index < len(prefix):
                out.append(_units_to_numbers(item, prefix[index]))
            elif isinstance(items, dict):
                out.append(_units_to_numbers(item, items))
            else:
                out.append(item)
        return out
    return value


def variant_raw(template: dict, overrides: Mapping[str, object]) -> dict:
    """A copy of ``template`` with every dotted key of ``overrides`` set."""
    raw = copy.deepcopy(template)
    for key, value in overrides.items():
        set_path(raw, parse_path(key), copy.deepcopy(value))
    return raw


def describe_overrides(overrides: Mapping[str, object], limit: int = 6) -> str:
    """``vessel.offset = 10, riser.top_tension = '200 kN'`` (the first ``limit`` keys)."""
    items = list(overrides.items())
    text = ", ".join(f"{k} = {_short(v)}" for k, v in items[:limit])
    if len(items) > limit:
        text += f", ... ({len(items)} keys)"
    return text or "the base case"


def _short(value: object) -> str:
    if isinstance(value, float):
        return f"{value:.6g}"
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def resolve_variant(
    template: dict,
    overrides: Mapping[str, object],
    index: int,
    marks: Marks | None = None,
    filename: str = "<case>",
):
    """Validate and build one variant through :func:`riser_cli.case.resolve`.

    Raises
    ------
    CaseError
        Every problem of the variant; each message starts with the variant and the keys it
        sets, so a bad value is traced to its variant and key.
    """
    from riser_cli.case.loader import resolve

    label = f"variant {index} ({describe_overrides(overrides)})"
    try:
        raw = variant_raw(template, overrides)
    except KeyError as exc:
        raise CaseError(
            [Problem(f"{label}: cannot set {exc.args[0]}", file=filename, hint="check the key")]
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
#: Validators of the schema at the keys the variants set: path -> validator.
_KEY_VALIDATORS: dict = {}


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
    from riser_cli.case.schema import _validator

    for key, value in overrides.items():
        if isinstance(value, bool) or not isinstance(value, int | float):
            return False
        try:
            path = parse_path(key)
            current = get_path(template, path)
        except (PathError, KeyError):
            return False
        if isinstance(current, bool) or not isinstance(current, int | float):
            return False
        validator = _KEY_VALIDATORS.get(path)
        if validator is None:
            schema = subschema_at(path)
            if schema is None:
                return False
            validator = _validator().evolve(schema=schema)
            _KEY_VALIDATORS[path] = validator
        if not validator.is_valid(value):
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
    from riser_cli.case.loader import read_case_text, resolve

    filename = os.fspath(path)
    raw, marks = load_yaml(read_case_text(path), filename)
    if not isinstance(raw, dict):
        raise CaseError([Problem("a case file is a mapping of keys", line=1, file=filename)])
    loaded = resolve(raw, marks, filename)
    return BatchSource(loaded=loaded, raw=raw, marks=marks, filename=filename)


# --------------------------------------------------------------------------- checks


def batch_problems(doc: dict, raw: dict, marks: Marks, filename: str) -> list[Problem]:
    """Problems of the ``batch:`` block and of ``analyses.monte_carlo`` (schema already passed).

    Checks what the schema cannot: that every varied key is a case key, that matrix and
    case-list values are valid values of their key, distribution parameters, expressions
    (syntax, names, cycles), responses and worker settings.
    """
    out: list[Problem] = []

    def add(message: str, path: Path, hint: str = "") -> None:
        out.append(Problem(message, path=path, line=marks.line(path), hint=hint, file=filename))

    batch = doc.get("batch")
    mc = (doc.get("analyses") or {}).get("monte_carlo")
    if batch is not None and mc is not None:
        add(
            "a case holds one batch: a batch: block or analyses.monte_carlo, not both",
            ("batch",),
            "split them into two case files",
        )
    # a batch above the size limit is refused alone: checking its values would take long
    if batch is not None and not _size_problem(_matrix_size(batch), ("batch", "matrix"), add):
        _batch_block_problems(batch, raw, marks, filename, add, out)
    where = ("analyses", "monte_carlo", "samples")
    if mc is not None and not _size_problem(_monte_carlo_size(mc), where, add):
        _monte_carlo_problems(mc, doc, raw, add)
    return out


def _matrix_size(batch: dict) -> tuple[int, str]:
    """Number of variants of a ``batch:`` block and how it comes about (``3 cases x 10 x 4``)."""
    lengths = [len(v) for v in (batch.get("matrix") or {}).values() if isinstance(v, list)]
    cases = len(batch.get("cases") or []) or 1
    parts = ([f"{cases} cases"] if batch.get("cases") else []) + [f"{n:,}" for n in lengths]
    return cases * math.prod(lengths), " x ".join(parts)


def _monte_carlo_size(mc: dict) -> tuple[int, str]:
    """Number of runs of ``analyses.monte_carlo``: N, or N (d + 2) for the Saltelli design."""
    samples = mc.get("samples", 1000)
    if isinstance(samples, float) and samples.is_integer():
        samples = int(samples)  # the schema's "integer" takes 1e7 written as a float
    if not isinstance(samples, int) or isinstance(samples, bool):
        return 0, ""
    if mc.get("sampler") != "saltelli":
        return samples, f"{samples:,} samples"
    columns = 0
    for spec in (mc.get("variables") or {}).values():
        if "distribution" in spec:
            columns += 1
        elif isinstance(spec.get("expression"), str):
            with contextlib.suppress(ExpressionError):
                columns += parse(spec["expression"]).noise_draws
    return samples * (columns + 2), f"{samples:,} base points x ({columns} inputs + 2)"


def _size_problem(size: tuple[int, str], where: Path, add) -> bool:
    """Report a batch above :func:`max_variants`; True when it is."""
    count, how = size
    limit = max_variants()
    if count > limit:
        add(
            f"the batch has {count:,} variants ({how}); at most {limit:,} run in one batch",
            where,
            "split it into several case files or use fewer values; a larger limit: riser batch "
            f"--max-variants N (or the environment variable {MAX_VARIANTS_ENV})",
        )
        return True
    return False


def _key_problem(key: str, raw: dict) -> tuple[str, str] | None:
    """(message, hint) when ``key`` is not a case key that a variant can set."""
    try:
        path = parse_path(key)
    except PathError as exc:
        return str(exc), ""
    for blocked in _NOT_VARIABLE:
        if path[: len(blocked)] == blocked:
            return f"{key!r} is part of the batch itself and cannot be varied", ""
    if subschema_at(path) is None:
        known = _known_paths()
        close = difflib.get_close_matches(key, known, n=1, cutoff=0.7)
        hint = f"did you mean {close[0]!r}?" if close else "see `riser schema` for the keys"
        return f"{key!r} is not a case key", hint
    # a list item must exist in the case (variants set items; they do not add them)
    for depth, part in enumerate(path):
        if isinstance(part, int):
            try:
                items = get_path(raw, path[:depth])
            except KeyError:
                items = None
            count = len(items) if isinstance(items, list) else 0
            if part >= count:
                return (
                    f"{key!r}: {format_path(path[:depth])} has {count} item"
                    f"{'' if count == 1 else 's'}, so index {part} does not exist",
                    "indices start at 0",
                )
    return None


def _known_paths() -> list[str]:
    """Dotted paths of the case keys (for did-you-mean hints)."""
    from riser_cli.case.schema import _properties, _resolve, case_schema

    found: list[str] = []

    def walk(schema: dict, prefix: str, depth: int) -> None:
        schema = _resolve(schema)
        if depth > 6:
            return
        for key, sub in _properties(schema).items():
            if prefix == "" and key == "batch":
                continue
            path = f"{prefix}.{key}" if prefix else key
            found.append(path)
            walk(sub, path, depth + 1)
        items = schema.get("items")
        if isinstance(items, dict):
            walk(items, f"{prefix}[0]", depth + 1)

    walk(case_schema(), "", 0)
    return found


def value_problems(
    raw: dict,
    overrides: Mapping[str, object],
    where: Mapping[str, Path],
    marks: Marks,
    filename: str,
) -> list[Problem]:
    """Schema problems of the values ``overrides`` would give their keys (one check per call).

    The values are set into a copy of the case, the copy is validated, and the problems under
    the set keys are reported at ``where[key]`` (the YAML path of the value in the batch block).
    """
    candidate = variant_template(raw)
    for key, value in overrides.items():
        try:
            set_path(candidate, parse_path(key), copy.deepcopy(value))
        except KeyError:
            return []  # reported by the key check
    found = schema_problems(candidate, Marks(), filename)
    found += range_problems(candidate, normalise(candidate), Marks(), filename)
    keys = [(k, parse_path(k)) for k in overrides]
    out = []
    for problem in found:
        for key, path in keys:
            if problem.path[: len(path)] == path:
                at = where[key]
                out.append(
                    Problem(
                        f"value {_short(overrides[key])} for {key}: {problem.message}",
                        path=at,
                        line=marks.line(at),
                        hint=problem.hint,
                        file=filename,
                    )
                )
                break
    return out


def _quick_check(raw: dict, key: str):
    """A fast test that a value is valid for ``key``, or None when only a full check can tell.

    For a quantity the case already gives as a number or a unit string, a new number or unit
    string changes nothing else in the document, so the key's own schema (and range, once the
    unit is converted) decides; a value it rejects still gets the full check for its message.
    This keeps a matrix of thousands of values quick to validate.
    """
    from riser_cli.case.schema import _validator
    from riser_cli.case.units import UnitProblem, to_canonical

    try:
        path = parse_path(key)
        current = get_path(raw, path)
    except (PathError, KeyError):
        return None
    schema = subschema_at(path)
    if schema is None or "x-unit" not in schema:
        return None
    if isinstance(current, bool) or not isinstance(current, int | float | str):
        return None
    validator = _validator().evolve(schema=schema)
    unit = schema["x-unit"] or "dimensionless"

    def valid(value: object) -> bool:
        if isinstance(value, bool) or not isinstance(value, int | float | str):
            return False
        if not validator.is_valid(value):
            return False
        if isinstance(value, str):
            try:
                return validator.is_valid(to_canonical(value, unit))
            except UnitProblem:
                return False
        return True

    return valid


def _batch_block_problems(batch, raw, marks, filename, add, out) -> None:
    raw_batch = raw.get("batch") or {}
    for key, values in (raw_batch.get("matrix") or {}).items():
        where = ("batch", "matrix", key)
        problem = _key_problem(key, raw)
        if problem:
            add(problem[0], where, problem[1])
            continue
        quick = _quick_check(raw, key)
        for index, value in enumerate(values):
            if quick is not None and quick(value):
                continue
            out.extend(value_problems(raw, {key: value}, {key: where + (index,)}, marks, filename))
    for index, entry in enumerate(raw_batch.get("cases") or []):
        where = ("batch", "cases", index)
        values = {k: v for k, v in entry.items() if k != "label"}
        if not values:
            add("a load case sets no key", where)
            continue
        bad = False
        for key in values:
            problem = _key_problem(key, raw)
            if problem:
                add(problem[0], where + (key,), problem[1])
                bad = True
        if not bad:
            locate = {key: where + (key,) for key in values}
            out.extend(value_problems(raw, values, locate, marks, filename))
    _analysis_names_problems(batch.get("analyses") or [], ("batch", "analyses"), add)
    _workers_problem(batch.get("workers"), ("batch", "workers"), add)


def _available_analyses() -> list[str]:
    from riser_cli.case.build import ANALYSIS_BUILDERS

    return [name for name in ANALYSIS_BUILDERS if name != MonteCarloSettings.name]


def _analysis_names_problems(names, where: Path, add) -> None:
    available = _available_analyses()
    for index, name in enumerate(names):
        if name not in available:
            add(
                f"unknown analysis {name!r}",
                where + (index,),
                "available in this version: " + ", ".join(available),
            )


def _workers_problem(value, where: Path, add) -> None:
    if value is None or value == "auto":
        return
    if isinstance(value, int) and not isinstance(value, bool):
        if value < 1:
            add(f"workers must be >= 1, got {value}", where)
        return
    if isinstance(value, str) and "://" in value:
        return
    add(
        f"workers {value!r} is neither a number, auto, nor a scheduler address",
        where,
        "e.g. 4, auto or tcp://scheduler:8786",
    )


def _monte_carlo_problems(mc: dict, doc: dict, raw: dict, add) -> None:
    base = ("analyses", "monte_carlo")
    analysis = mc.get("analysis", "frequency_domain")
    available = _available_analyses()
    if analysis not in available:
        add(
            f"analysis {analysis!r} is not available in this version",
            base + ("analysis",),
            "set analyses.monte_carlo.analysis to one of: " + ", ".join(available),
        )
    _workers_problem(mc.get("workers"), base + ("workers",), add)
    variables = mc.get("variables") or {}
    labels: dict[str, str] = {}
    for key, spec in variables.items():
        where = base + ("variables", key)
        problem = _key_problem(key, raw)
        if problem:
            add(problem[0], where, problem[1])
        label = spec.get("label")
        if label:
            if label in labels or label in variables:
                add(f"label {label!r} is used twice", where + ("label",))
            labels[label] = key
    graph: dict[str, list[str]] = {}
    for key, spec in variables.items():
        where = base + ("variables", key)
        has_dist, has_expr = "distribution" in spec, "expression" in spec
        if has_dist == has_expr:
            add(
                "give either a distribution or an expression",
                where,
                "e.g. {distribution: weibull, scale: 3.5, shape: 2} or "
                "{expression: '1.1 * environment.waves.height + normal(0, 1)'}",
            )
            continue
        bounds = spec.get("bounds")
        if bounds is not None and not bounds[0] < bounds[1]:
            add(f"bounds need low < high, got {bounds}", where + ("bounds",))
            bounds = None
        if has_dist:
            kind = spec["distribution"]
            params = {k: v for k, v in spec.items() if k in _PARAMETER_NAMES}
            message = parameter_problem(kind, params)
            if message:
                add(message, where)
                continue
            extra = sorted(set(params) - set(_parameters_of(kind)))
            if extra:
                add(
                    f"{', '.join(extra)} {'is' if len(extra) == 1 else 'are'} not a parameter "
                    f"of the {kind} distribution",
                    where,
                    f"{kind} takes {', '.join(_parameters_of(kind))}",
                )
            if bounds is not None:
                from riser_cli.numerics.sampling import truncation_mass

                if truncation_mass(kind, params, bounds) <= 0.0:
                    add(
                        f"the {kind} distribution has no probability inside the bounds {bounds}",
                        where + ("bounds",),
                    )
            continue
        try:
            expression = parse(spec["expression"])
        except ExpressionError as exc:
            column = f" (at character {exc.column + 1})" if exc.column is not None else ""
            add(f"{exc}{column}", where + ("expression",))
            continue
        deps = []
        for name in expression.names:
            target = labels.get(name, name)
            if target == key:
                add(f"the expression of {key} refers to itself", where + ("expression",))
            elif target in variables:
                deps.append(target)
            elif not _is_case_number(doc, name):
                add(
                    f"{name!r} in the expression is neither a variable nor a numeric case key",
                    where + ("expression",),
                    "variables: " + ", ".join(list(variables) + list(labels)),
                )
        graph[key] = deps
    cycle = _find_cycle(graph)
    if cycle:
        add(
            "the expressions depend on each other in a circle: " + " -> ".join(cycle),
            base + ("variables",),
        )
    for index, item in enumerate(mc.get("responses") or []):
        if isinstance(item, dict):
            limit = item.get("limit")
            if isinstance(limit, str) and limit != "criteria":
                add(
                    f"limit {limit!r} is neither a number nor criteria",
                    base + ("responses", index, "limit"),
                )
    if mc.get("sampler") == "saltelli":
        from riser_cli.numerics import sensitivity

        if not sensitivity.available():
            add(
                "the saltelli sampler needs SALib, which is not installed",
                base + ("sampler",),
                "pip install 'riser-cli[sensitivity]', or use lhs",
            )


_PARAMETER_NAMES = ("scale", "shape", "mean", "std", "mu", "sigma", "low", "high", "mode", "loc")


def _parameters_of(kind: str) -> tuple[str, ...]:
    from riser_cli.numerics.sampling import DISTRIBUTION_PARAMETERS

    return DISTRIBUTION_PARAMETERS[kind]


def _is_case_number(doc: dict, name: str) -> bool:
    try:
        value = get_path(doc, parse_path(name))
    except (KeyError, PathError):
        return False
    return isinstance(value, int | float) and not isinstance(value, bool)


def _find_cycle(graph: dict[str, list[str]]) -> list[str] | None:
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        stack.append(node)
        for nxt in graph.get(node, []):
            if state.get(nxt) == 1:
                return stack[stack.index(nxt) :] + [nxt]
            if nxt not in state:
                found = visit(nxt)
                if found:
                    return found
        stack.pop()
        state[node] = 2
        return None

    for node in graph:
        if node not in state:
            found = visit(node)
            if found:
                return found
    return None


# --------------------------------------------------------------------------- builders


def _execution(value) -> Execution:
    if isinstance(value, int) and not isinstance(value, bool):
        return Execution(workers=value)
    if isinstance(value, str) and "://" in value:
        return Execution(scheduler=value)
    return Execution()


def build_batch(doc: dict) -> BatchSettings | None:
    """The :class:`BatchSettings` of a resolved case, or None when it has no ``batch:``."""
    block = doc.get("batch")
    if block is None:
        return None
    cases = tuple(
        LoadCase(
            values=tuple((k, v) for k, v in entry.items() if k != "label"),
            label=str(entry.get("label", "")),
        )
        for entry in block.get("cases") or []
    )
    return BatchSettings(
        analyses=tuple(block["analyses"]) if block.get("analyses") else None,
        matrix=tuple((k, tuple(v)) for k, v in (block.get("matrix") or {}).items()),
        cases=cases,
        outputs=tuple(block.get("outputs") or ()),
        seed=int(block.get("seed", 1)),
        wave_seed=block.get("wave_seed", "case"),
        keep_results=bool(block.get("keep_results", False)),
        execution=_execution(block.get("workers")),
    )


def response_key(key: str, analysis: str) -> str:
    """Full summary key: ``analyses.<analysis>.<key>`` unless ``key`` starts with ``analyses.``."""
    return key if key.startswith("analyses.") else f"analyses.{analysis}.{key}"


def build_monte_carlo(options: dict) -> MonteCarloSettings:
    """:class:`MonteCarloSettings` from the resolved ``analyses.monte_carlo`` block."""
    analysis = options.get("analysis", "frequency_domain")
    variables = []
    for key, spec in (options.get("variables") or {}).items():
        bounds = tuple(float(b) for b in spec["bounds"]) if spec.get("bounds") else None
        distribution = None
        if "distribution" in spec:
            kind = spec["distribution"]
            distribution = Distribution(
                kind, tuple((p, float(spec[p])) for p in _parameters_of(kind) if p in spec)
            )
        variables.append(
            RandomVariable(
                path=key,
                distribution=distribution,
                expression=spec.get("expression"),
                bounds=bounds,  # type: ignore[arg-type]
                direction=bool(spec.get("direction", False)),
                label=spec.get("label", ""),
                sensitivity=bool(spec.get("sensitivity", True)),
            )
        )
    responses = []
    for item in options.get("responses") or []:
        if isinstance(item, str):
            item = {"key": item}
        limit = item.get("limit")
        responses.append(
            Response(
                key=response_key(item["key"], analysis),
                name=item.get("name", item["key"]),
                limit=float(limit) if isinstance(limit, int | float) else None,
                lower_limit=(
                    float(item["lower_limit"]) if item.get("lower_limit") is not None else None
                ),
                limit_from="criteria" if limit == "criteria" else None,
            )
        )
    return MonteCarloSettings(
        samples=int(options.get("samples", 1000)),
        seed=int(options.get("seed", 1)),
        sampler=options.get("sampler", "lhs"),
        analysis=analysis,
        variables=tuple(variables),
        responses=tuple(responses),
        fits=tuple(options.get("fits") or ("lognormal", "weibull", "gumbel")),
        confidence=float(options.get("confidence", 0.95)),
        wave_seed=options.get("wave_seed", "per_variant"),
        keep_results=bool(options.get("keep_results", False)),
        execution=_execution(options.get("workers")),
    )
