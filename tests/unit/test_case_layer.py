"""The case layer's shared pieces: dotted case paths, the public schema functions, and its
import graph (no module of ``riser_cli/case`` reaches itself back, at any import depth)."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from riser_cli.case import CaseError, load_case_text
from riser_cli.case.paths import PathError, get_path, parse_path, set_path
from riser_cli.case.schema import convert_units, key_paths, normalise, validator_at

CASE_DIR = Path(__file__).resolve().parents[2] / "riser_cli" / "case"


def _doc() -> dict:
    return {
        "vessel": {"offset": 10.0},
        "riser": {"sections": [{"length": 50.0}, {"length": 60.0, "outer_diameter": "16 in"}]},
    }


def test_parse_path_reads_keys_and_indices():
    assert parse_path("riser.sections[1].length") == ("riser", "sections", 1, "length")
    assert parse_path("a[0][2]") == ("a", 0, 2)
    assert parse_path(("vessel", "offset")) == ("vessel", "offset")
    for bad in ("", "riser..x", "riser.sections[-1]", "1riser", "riser.sections[a]"):
        with pytest.raises(PathError):
            parse_path(bad)


def test_get_path_and_its_errors_name_the_missing_part():
    doc = _doc()
    assert get_path(doc, "riser.sections[1].length") == 60.0
    assert get_path(doc, ("vessel", "offset")) == 10.0
    with pytest.raises(PathError) as index:
        get_path(doc, "riser.sections[2].length")
    assert index.value.message == "riser.sections has 2 items, so index 2 does not exist"
    assert index.value.at == ("riser", "sections", 2)
    with pytest.raises(CaseError) as key:  # a PathError is a CaseError: one except for scripts
        get_path(doc, "vessel.offset_heading")
    assert "vessel has no key 'offset_heading'" in str(key.value)
    assert "keys here: offset" in str(key.value)
    with pytest.raises(PathError, match="vessel.offset is not a mapping"):
        get_path(doc, "vessel.offset.x")


def test_set_path_creates_mappings_but_not_list_items():
    doc = _doc()
    set_path(doc, "riser.sections[0].length", 55.0)
    set_path(doc, "environment.current.heading", 30.0)
    assert doc["riser"]["sections"][0]["length"] == 55.0
    assert doc["environment"] == {"current": {"heading": 30.0}}
    before = repr(doc)
    for bad in ("riser.sections[2].length", "riser.attachments[0].mass", "vessel.offset.x"):
        with pytest.raises(PathError):
            set_path(doc, bad, 1.0)
    assert repr(doc) == before


def test_a_batch_key_beyond_a_list_keeps_its_message():
    """The batch check reports a missing list item with the path's own words."""
    text = """
name: t
environment: {water_depth: 100}
riser:
  top_tension: 5.0e5
  sections: [{length: 100, outer_diameter: 0.5, inner_diameter: 0.45}]
batch:
  matrix: {"riser.sections[3].length": [90, 100]}
"""
    with pytest.raises(CaseError) as info:
        load_case_text(text, "case.yaml")
    assert "riser.sections has 1 item, so index 3 does not exist" in str(info.value)


def test_convert_units_converts_and_adds_nothing():
    doc = _doc()
    doc["analyses"] = {"static": None}
    converted = convert_units(doc)
    assert converted["riser"]["sections"][1]["outer_diameter"] == pytest.approx(16 * 0.0254)
    assert converted["analyses"] == {"static": None}  # no defaults, the null stays
    assert "methods" in normalise(doc)["analyses"]["static"]  # as normalise would add
    assert doc["riser"]["sections"][1]["outer_diameter"] == "16 in"  # the input is not changed


def test_validator_at_checks_one_key():
    offset = validator_at(("riser", "sections", 0, "outer_diameter"))
    assert offset is not None
    assert offset.is_valid(0.5) and offset.is_valid("16 in")
    assert not offset.is_valid(-1.0) and not offset.is_valid("16 kg")
    assert validator_at(("riser", "no_such_key")) is None


def test_key_paths_list_the_case_keys():
    paths = set(key_paths())
    assert {"vessel.offset", "riser.sections[0].outer_diameter", "analyses.static.methods"} <= paths
    assert all(p.count(".") + p.count("[") <= 7 for p in paths)


def _case_imports() -> dict[str, set[str]]:
    """Module -> case modules it imports, at module level or inside functions."""
    names = {p.stem for p in CASE_DIR.glob("*.py")}
    graph: dict[str, set[str]] = {}
    for path in CASE_DIR.glob("*.py"):
        found: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text())):
            targets: list[str] = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module:
                # ``from riser_cli.case import loader`` imports the module and the package
                targets = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
            for target in targets:
                if target == "riser_cli.case":
                    found.add("__init__")
                elif target.startswith("riser_cli.case."):
                    module = target.split(".")[2]
                    if module in names:
                        found.add(module)
        found.discard(path.stem)
        graph[path.stem] = found
    return graph


def test_the_case_modules_import_each_other_without_cycles():
    graph = _case_imports()
    state: dict[str, int] = {}
    cycles: list[list[str]] = []

    def visit(node: str, stack: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(graph[node]):
            if state.get(nxt) == 1:
                cycles.append(stack[stack.index(nxt) :] + [nxt])
            elif nxt not in state:
                visit(nxt, stack + [nxt])
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node, [node])
    assert not cycles, "\n".join(" -> ".join(c) for c in cycles)


def test_no_case_module_imports_a_private_name_of_another():
    bad = []
    for path in CASE_DIR.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("riser_cli."):
                bad += [f"{path.name}: {a.name}" for a in node.names if a.name.startswith("_")]
    assert not bad, "\n".join(bad)
