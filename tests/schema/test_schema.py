"""The case schema: valid as JSON Schema 2020-12, documents every quantity, and mutation tests
(delete one required key, break one type) fail at the right path (after windIO)."""

from __future__ import annotations

import copy
import json

import pytest
import yaml
from jsonschema import Draft202012Validator

from riser_cli.case import CaseError, load_case, resolve
from riser_cli.case.schema import case_schema, resolve_refs
from tests.conftest import BUNDLED, ROOT


def test_schema_is_valid_2020_12():
    Draft202012Validator.check_schema(case_schema())
    assert case_schema()["$schema"].endswith("2020-12/schema")


def test_top_level_file_is_the_shipped_one():
    on_disk = json.loads((ROOT / "schemas" / "case.schema.json").read_text())
    assert on_disk == case_schema()


def _walk(raw, path=""):
    schema = resolve_refs(raw)
    yield path, raw, schema
    for key, sub in schema.get("properties", {}).items():
        yield from _walk(sub, f"{path}.{key}")
    for index, sub in enumerate(schema.get("prefixItems", [])):
        yield from _walk(sub, f"{path}[{index}]")
    if isinstance(schema.get("items"), dict):
        yield from _walk(schema["items"], f"{path}[]")


def test_every_quantity_has_a_description_and_unit():
    problems = []
    for path, raw, schema in _walk(case_schema()):
        if not path:
            continue
        if "description" not in schema:
            problems.append(f"{path}: no description")
        if raw.get("$ref") == "#/$defs/quantity":
            if "x-unit" not in raw:
                problems.append(f"{path}: quantity without x-unit")
            elif raw["x-unit"] and "[" not in schema.get("description", ""):
                problems.append(f"{path}: description lacks the unit in brackets")
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("case_file", BUNDLED, ids=lambda p: p.name)
def test_bundled_cases_validate(case_file):
    load_case(case_file)


def _required_paths(schema, instance, path=()):
    """(path, key) of every required key present in ``instance``."""
    schema = resolve_refs(schema)
    if isinstance(instance, dict):
        for key in schema.get("required", []):
            if key in instance:
                yield path, key
        for key, value in instance.items():
            sub = schema.get("properties", {}).get(key)
            if sub is not None:
                yield from _required_paths(sub, value, path + (key,))
    elif isinstance(instance, list) and isinstance(schema.get("items"), dict):
        for index, item in enumerate(instance):
            yield from _required_paths(schema["items"], item, path + (index,))


def _get(tree, path):
    for part in path:
        tree = tree[part]
    return tree


BASE = yaml.safe_load((ROOT / "cases" / "api2j-500-20-1.yaml").read_text())


@pytest.mark.parametrize(
    "path, key", list(_required_paths(case_schema(), BASE)), ids=lambda x: str(x)
)
def test_deleting_a_required_key_fails_at_its_path(path, key):
    doc = copy.deepcopy(BASE)
    del _get(doc, path)[key]
    with pytest.raises(CaseError) as info:
        resolve(doc)
    problems = [p for p in info.value.problems if p.path == path]
    assert any(f"missing required key {key!r}" in p.message for p in problems), info.value


def _numeric_leaves(tree, path=()):
    if isinstance(tree, dict):
        for key, value in tree.items():
            yield from _numeric_leaves(value, path + (key,))
    elif isinstance(tree, list):
        for index, value in enumerate(tree):
            yield from _numeric_leaves(value, path + (index,))
    elif (
        isinstance(tree, int | float | str)
        and not isinstance(tree, bool)
        and path[-1] != "name"
        and path[-1] != "type"
        and path[-1] != "connection"
        and path[-1] != "description"
    ):
        yield path


@pytest.mark.parametrize("path", list(_numeric_leaves(BASE)), ids=lambda x: ".".join(map(str, x)))
def test_breaking_a_type_fails_at_its_path(path):
    doc = copy.deepcopy(BASE)
    parent = _get(doc, path[:-1])
    parent[path[-1]] = {"not": "a number"}
    with pytest.raises(CaseError) as info:
        resolve(doc)
    assert any(p.path == path for p in info.value.problems), info.value
