"""Checks of the batch blocks (``batch:`` and ``analyses.monte_carlo``) and the batch size limit.

The case loader calls :func:`batch_problems` once the schema has passed: it checks what the
schema cannot (that every varied key is a case key a variant can set, that matrix and case-list
values are valid values of their key, distribution parameters, expressions, responses, worker
settings, the number of variants). Nothing here builds or resolves a case: a value is checked
against its key's part of the schema, or by validating a copy of the raw case with the value set.
"""

from __future__ import annotations

import contextlib
import contextvars
import copy
import difflib
import math
import os
from collections.abc import Callable, Iterator, Mapping

from riser_cli.case.errors import CaseError, Path, Problem, format_path
from riser_cli.case.paths import PathError, get_path, parse_path, set_path
from riser_cli.case.schema import (
    convert_units,
    key_paths,
    normalise,
    range_problems,
    schema_problems,
    subschema_at,
    validator_at,
)
from riser_cli.case.units import UnitProblem, to_canonical
from riser_cli.case.yamlio import Marks
from riser_cli.model.analyses import SETTINGS_CLASSES
from riser_cli.model.batch import DISTRIBUTION_PARAMETER_NAMES, MonteCarloSettings
from riser_cli.numerics.expressions import ExpressionError, parse
from riser_cli.numerics.sampling import (
    DISTRIBUTION_PARAMETERS,
    parameter_problem,
    truncation_mass,
)

#: Blocks a variant cannot vary (the batch itself).
_NOT_VARIABLE = (("batch",), ("analyses", "monte_carlo"))

#: Most variants one batch may have (matrix combinations times case-list entries, or Monte
#: Carlo runs): above it the batch is refused at load time, before anything is built or run.
MAX_VARIANTS = 100_000
#: Environment variable that overrides :data:`MAX_VARIANTS` (a positive whole number).
MAX_VARIANTS_ENV = "RISER_MAX_VARIANTS"
_VARIANT_LIMIT: contextvars.ContextVar[int | None] = contextvars.ContextVar(
    "riser_variant_limit", default=None
)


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
    return convert_units(template) if numbers else template


def describe_value(value: object) -> str:
    """A value as the batch messages show it (floats to 6 digits, long texts cut)."""
    if isinstance(value, float):
        return f"{value:.6g}"
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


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
    scatter = batch.get("scatter_diagram")
    if isinstance(scatter, list):
        cases = len(scatter)
        parts = [f"{cases} sea states"] + [f"{n:,}" for n in lengths]
        return cases * math.prod(lengths), " x ".join(parts)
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
        return exc.message, ""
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
            except PathError:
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
    """Dotted paths of the case keys a variant can set (for did-you-mean hints)."""
    return [p for p in key_paths() if p != "batch" and not p.startswith(("batch.", "batch["))]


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
            set_path(candidate, key, copy.deepcopy(value))
        except PathError:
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
                        f"value {describe_value(overrides[key])} for {key}: {problem.message}",
                        path=at,
                        line=marks.line(at),
                        hint=problem.hint,
                        file=filename,
                    )
                )
                break
    return out


def _quick_check(raw: dict, key: str) -> Callable[[object], bool] | None:
    """A fast test that a value is valid for ``key``, or None when only a full check can tell.

    For a quantity the case already gives as a number or a unit string, a new number or unit
    string changes nothing else in the document, so the key's own schema (and range, once the
    unit is converted) decides; a value it rejects still gets the full check for its message.
    This keeps a matrix of thousands of values quick to validate.
    """
    try:
        path = parse_path(key)
        current = get_path(raw, path)
    except PathError:
        return None
    schema = subschema_at(path)
    validator = validator_at(path)
    if schema is None or validator is None or "x-unit" not in schema:
        return None
    if isinstance(current, bool) or not isinstance(current, int | float | str):
        return None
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
    if batch.get("scatter_diagram") is not None:
        if batch.get("cases"):
            add(
                "give batch.cases or batch.scatter_diagram, not both",
                ("batch", "scatter_diagram"),
                "the scatter diagram's sea states are the batch's load cases",
            )
        waves = (raw.get("environment") or {}).get("waves")
        if not isinstance(waves, dict) or waves.get("type") not in ("jonswap", "pierson_moskowitz"):
            add(
                "a batch over a scatter diagram sets Hs and Tp of the case's waves, which must "
                "be a jonswap or pierson_moskowitz spectrum",
                ("batch", "scatter_diagram"),
                "give environment.waves: {type: jonswap, height: ..., period: ...}",
            )


def _available_analyses() -> list[str]:
    """The analyses a batch variant or a Monte Carlo sample can run."""
    return [name for name in SETTINGS_CLASSES if name != MonteCarloSettings.name]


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
            params = {k: v for k, v in spec.items() if k in DISTRIBUTION_PARAMETER_NAMES}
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


def _parameters_of(kind: str) -> tuple[str, ...]:
    return DISTRIBUTION_PARAMETERS[kind]


def _is_case_number(doc: dict, name: str) -> bool:
    try:
        value = get_path(doc, name)
    except PathError:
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
