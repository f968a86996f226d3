"""The case JSON Schema: loading, validation with every error, unit conversion and defaults.

The schema (``schemas/case.schema.json``, shipped in the package) is the single source of the
case keys, their descriptions, their units (the ``x-unit`` keyword: the unit a plain number is
read in) and their constant defaults. Validation reports every problem with its YAML path; the
:func:`normalise` walk then converts unit strings to numbers in the ``x-unit`` and fills in the
schema defaults.
"""

from __future__ import annotations

import copy
import difflib
import functools
import json
import re
from collections.abc import Iterator
from importlib import resources
from typing import Any, overload

import jsonschema
import referencing
from jsonschema import Draft202012Validator

from riser_cli.case.errors import Path, Problem
from riser_cli.case.units import UnitProblem, dimension_name, to_canonical

SCHEMA_RESOURCE = "case.schema.json"
_NUMERIC_LIMITS = {"minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"}


@functools.cache
def case_schema() -> dict:
    """The case schema as a dict (from the package data)."""
    text = resources.files("riser_cli").joinpath("schemas", SCHEMA_RESOURCE).read_text("utf-8")
    return json.loads(text)


@functools.cache
def _registry() -> referencing.Registry:
    schema = case_schema()
    resource = referencing.Resource.from_contents(schema)
    return referencing.Registry().with_resource(schema["$id"], resource)


def _x_unit(validator, unit, instance, schema) -> Iterator[jsonschema.ValidationError]:
    """Custom keyword: a string quantity must parse as a number with a unit of this dimension."""
    if isinstance(instance, str):
        try:
            to_canonical(instance, unit or "dimensionless")
        except UnitProblem as exc:
            yield jsonschema.ValidationError(str(exc))


_Validator = jsonschema.validators.extend(Draft202012Validator, {"x-unit": _x_unit})


@functools.cache
def _validator() -> jsonschema.protocols.Validator:
    return _Validator(case_schema(), registry=_registry())


#: id(schema) -> (schema, merged): memo of :func:`resolve_refs` (the schema dicts never change;
#: keeping ``schema`` alive keeps its id from being reused).
_RESOLVED: dict[int, tuple[dict, dict]] = {}


def resolve_refs(schema: dict) -> dict:
    """``schema`` (a part of the case schema) with its ``$ref`` targets merged in (keywords
    beside ``$ref`` win); the same dict when it has no ``$ref``."""
    if "$ref" not in schema:
        return schema
    hit = _RESOLVED.get(id(schema))
    if hit is not None and hit[0] is schema:
        return hit[1]
    original = schema
    resolver = _registry().resolver(base_uri=case_schema()["$id"])
    while "$ref" in schema:
        target = resolver.lookup(schema["$ref"]).contents
        siblings = {k: v for k, v in schema.items() if k != "$ref"}
        schema = {**target, **siblings}
    if len(_RESOLVED) < 10000:
        _RESOLVED[id(original)] = (original, schema)
    return schema


def _properties(schema: dict) -> dict:
    return schema.get("properties", {})


def subschema_at(path: Path) -> dict | None:
    """Resolved schema of the value at instance ``path``, or None if the schema has none."""
    schema = resolve_refs(case_schema())
    for part in path:
        if isinstance(part, int):
            prefix = schema.get("prefixItems")
            if prefix is not None and part < len(prefix):
                schema = resolve_refs(prefix[part])
            elif isinstance(schema.get("items"), dict):
                schema = resolve_refs(schema["items"])
            else:
                return None
        else:
            props = _properties(schema)
            if part not in props:
                return None
            schema = resolve_refs(props[part])
    return schema


@functools.lru_cache(maxsize=4096)
def validator_at(path: Path) -> jsonschema.protocols.Validator | None:
    """A validator of the value at instance ``path`` alone (its part of the schema, with the
    case's ``x-unit`` keyword), or None when the schema has no key there.

    Cheaper than validating a whole case after setting one value: a batch checks thousands of
    matrix values or Monte Carlo samples of one key with it.
    """
    schema = subschema_at(path)
    return None if schema is None else _validator().evolve(schema=schema)


@functools.cache
def _key_paths() -> tuple[str, ...]:
    found: list[str] = []

    def walk(schema: dict, prefix: str, depth: int) -> None:
        schema = resolve_refs(schema)
        if depth > 6:
            return
        for key, sub in _properties(schema).items():
            path = f"{prefix}.{key}" if prefix else key
            found.append(path)
            walk(sub, path, depth + 1)
        items = schema.get("items")
        if isinstance(items, dict):
            walk(items, f"{prefix}[0]", depth + 1)

    walk(case_schema(), "", 0)
    return tuple(found)


def key_paths() -> tuple[str, ...]:
    """Dotted paths of the keys of the case schema, list items as ``[0]``
    (``riser.sections[0].length``), seven levels deep at most (for did-you-mean hints)."""
    return _key_paths()


def schema_problems(instance: object, marks, filename: str) -> list[Problem]:
    """Every schema violation of ``instance`` as a :class:`Problem` with path and line."""
    problems: dict[tuple, Problem] = {}
    unit_paths: set[Path] = set()
    for error in _validator().iter_errors(instance):
        for problem in _translate(error, marks, filename):
            if error.validator == "x-unit":
                unit_paths.add(problem.path)
            problems.setdefault((problem.path, problem.message), problem)
    # a bad unit string also fails the quantity's anyOf: keep the unit message only
    return [
        p
        for (path, _), p in problems.items()
        if not (path in unit_paths and p.message.startswith("expected "))
    ]


def range_problems(raw: object, normalised: object, marks, filename: str) -> list[Problem]:
    """Range violations that only show once unit strings are numbers (``"-5 ft"``)."""
    problems: list[Problem] = []
    if not _converted_strings(raw, normalised):
        return problems  # no unit string became a number: the first validation saw it all
    for error in _validator().iter_errors(normalised):
        if error.validator not in _NUMERIC_LIMITS:
            continue
        path = tuple(error.absolute_path)
        if isinstance(_get(raw, path), str):
            problems.extend(_translate(error, marks, filename, original=_get(raw, path)))
    return problems


def _converted_strings(raw: object, normalised: object) -> bool:
    """True when some string of ``raw`` is a number in ``normalised`` (a converted quantity)."""
    if isinstance(raw, str):
        return isinstance(normalised, int | float)
    if isinstance(raw, dict) and isinstance(normalised, dict):
        return any(_converted_strings(v, normalised.get(k)) for k, v in raw.items())
    if isinstance(raw, list) and isinstance(normalised, list):
        return any(_converted_strings(a, b) for a, b in zip(raw, normalised, strict=False))
    return False


def _get(data: object, path: Path) -> object:
    for part in path:
        try:
            data = data[part]  # type: ignore[index]
        except (KeyError, IndexError, TypeError):
            return None
    return data


def _describe(value: object) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"the boolean {value}"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, str):
        return f"the text {value!r}"
    return f"the number {value!r}"


_TYPE_WORDS = {
    "object": "a mapping of keys",
    "array": "a list",
    "string": "a text",
    "number": "a number",
    "integer": "a whole number",
    "boolean": "true or false",
    "null": "nothing",
}


def _unit_text(unit: str | None) -> str:
    return f" in {unit}" if unit else ""


def _translate(error, marks, filename: str, original: object = None) -> list[Problem]:
    path: Path = tuple(error.absolute_path)
    line = marks.line(path) if marks is not None else None
    kind = error.validator
    here = subschema_at(path) or {}
    unit = here.get("x-unit")

    def problem(message: str, hint: str = "", at: Path = path, at_line=line) -> Problem:
        return Problem(message, path=at, line=at_line, hint=hint, file=filename)

    if kind == "required":
        match = re.match(r"'(.+)' is a required property", error.message)
        key = match.group(1) if match else error.message
        sub = subschema_at(path + (key,)) or {}
        return [problem(f"missing required key {key!r}", sub.get("description", ""))]
    if kind == "additionalProperties":
        allowed = sorted(_properties(here))
        out = []
        for key in sorted(set(error.instance) - set(allowed), key=str):
            close = difflib.get_close_matches(str(key), allowed, n=1, cutoff=0.6)
            hint = f"did you mean {close[0]!r}? " if close else ""
            hint += "allowed here: " + ", ".join(allowed)
            key_path = path + (key,)
            out.append(problem(f"unknown key {key!r}", hint, key_path, marks.line(key_path)))
        return out
    if kind == "x-unit":
        return [
            problem(error.message, f"write a number{_unit_text(unit)} or e.g. {_example(unit)}")
        ]
    if kind == "anyOf" and unit is not None:
        what = dimension_name(unit) if unit else "a plain number"
        return [
            problem(
                f"expected {what}: a number{_unit_text(unit)} or a text with a unit, "
                f"got {_describe(error.instance)}",
                f"e.g. {_example(unit)}",
            )
        ]
    if kind == "anyOf" and unit is None and error.context:
        # a value of two forms (a quantity or a mapping): the reasons of the branch of its
        # kind (best_match picks it), not "is not valid under any of the given schemas"
        deeper = [e for e in error.context if len(e.absolute_path) > len(path)]
        best = jsonschema.exceptions.best_match(deeper or error.context)
        if best is not None:
            return _translate(best, marks, filename, original)
    if kind == "type":
        wanted = error.validator_value
        names: list[str] = wanted if isinstance(wanted, list) else [wanted]
        words = " or ".join(_TYPE_WORDS.get(w, w) for w in names)
        return [
            problem(
                f"expected {words}, got {_describe(error.instance)}", here.get("description", "")
            )
        ]
    if kind in _NUMERIC_LIMITS:
        bound = error.validator_value
        relation = {
            "minimum": ">=",
            "exclusiveMinimum": ">",
            "maximum": "<=",
            "exclusiveMaximum": "<",
        }[kind]
        got = (
            f"{original!r} = {error.instance:g}{_unit_text(unit or '')}"
            if original
            else f"{error.instance!r}"
        )
        return [
            problem(
                f"must be {relation} {bound:g}{_unit_text(unit or '')}, got {got}",
                here.get("description", ""),
            )
        ]
    if kind == "enum":
        options = [str(o) for o in error.validator_value]
        close = difflib.get_close_matches(str(error.instance), options, n=1, cutoff=0.6)
        hint = (f"did you mean {close[0]!r}? " if close else "") + "allowed: " + ", ".join(options)
        return [problem(f"{error.instance!r} is not allowed", hint)]
    if kind in ("minItems", "maxItems"):
        return [
            problem(
                f"{len(error.instance)} items: {error.message.split(' is ')[-1]}",
                here.get("description", ""),
            )
        ]
    if kind == "minLength":
        return [problem("must not be empty", here.get("description", ""))]
    return [problem(error.message, here.get("description", ""))]


_EXAMPLES = {
    "m": "'16 in'",
    "kg/m**3": "'64 lb/ft**3'",
    "m/s": "'0.84 ft/s'",
    "m/s**2": "'32.17 ft/s**2'",
    "degree": "'0.1 rad'",
    "s": "'9 s'",
    "N": "'1.927e5 lbf'",
    "Pa": "'30e6 psi'",
    "kg": "'20 te'",
    "kg/m": "'172.42 lb/ft'",
    "N*m/radian": "'100 kN*m/deg'",
}


def _example(unit: str | None) -> str:
    return _EXAMPLES.get(unit or "", "'1.5'")


@overload
def normalise(instance: dict) -> dict[str, Any]: ...
@overload
def normalise(instance: object) -> object: ...
def normalise(instance: object) -> object:
    """Copy of ``instance`` with unit strings converted and schema defaults filled in.

    Best effort: values of the wrong type are left as they are (validation reports them).
    Analysis blocks given as null become mappings so that their defaults fill in.
    """
    return _normalise(copy.deepcopy(instance), resolve_refs(case_schema()), defaults=True)


@overload
def convert_units(instance: dict) -> dict[str, Any]: ...
@overload
def convert_units(instance: object) -> object: ...
def convert_units(instance: object) -> object:
    """Copy of ``instance`` with every unit string at a quantity converted to its ``x-unit``;
    nothing else changes (no defaults are filled in, nulls stay)."""
    return _normalise(copy.deepcopy(instance), resolve_refs(case_schema()), defaults=False)


def _normalise(value: object, schema: dict, defaults: bool) -> object:
    """:func:`normalise` (``defaults``) or :func:`convert_units`, in place."""
    schema = resolve_refs(schema)
    if "x-unit" in schema:
        if isinstance(value, str):
            try:
                return to_canonical(value, schema["x-unit"] or "dimensionless")
            except UnitProblem:
                return value
        return value
    if "anyOf" in schema and "properties" not in schema:
        # a quantity or a mapping (a pressure, or {pressure, elevation}): the branch of the
        # value's kind converts it; a string that a string branch's pattern takes (an offset
        # "5 %" of the depth) is left for the builder: pint reads "%" as a plain number
        branches = [resolve_refs(branch) for branch in schema["anyOf"]]
        if isinstance(value, str) and any(
            b.get("type") == "string" and "pattern" in b and re.search(b["pattern"], value)
            for b in branches
        ):
            return value
        for branch in schema["anyOf"]:
            branch = resolve_refs(branch)
            if isinstance(value, dict) == ("properties" in branch):
                return _normalise(value, branch, defaults)
        return value
    types = schema.get("type")
    types = types if isinstance(types, list) else [types]
    if defaults and value is None and "object" in types and "null" in types:
        value = {}
    if isinstance(value, dict):
        props = _properties(schema)
        for key in list(value):
            if key in props:
                value[key] = _normalise(value[key], props[key], defaults)
        if defaults:
            for key, sub in props.items():
                sub = resolve_refs(sub)
                if key not in value and "default" in sub:
                    value[key] = copy.deepcopy(sub["default"])
        return value
    if isinstance(value, list):
        prefix = schema.get("prefixItems", [])
        items = schema.get("items")
        for index, item in enumerate(value):
            if index < len(prefix):
                value[index] = _normalise(item, prefix[index], defaults)
            elif isinstance(items, dict):
                value[index] = _normalise(item, items, defaults)
        return value
    return value
