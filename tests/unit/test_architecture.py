"""Layering: imports point one way; solvers and kernels read no files and print nothing.

Also: no import cycles between the modules of one layer, no private name (``_name``) used
from another module, one layer diagram in every document that draws it, and ``riser --help``
and ``riser validate`` start without the numerical libraries.
"""

from __future__ import annotations

import ast
import json
import os
import re
import subprocess
import sys
from collections.abc import Iterator
from functools import cache
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "riser_cli"
FORBIDDEN_IN_SOLVERS = {"typer", "yaml", "matplotlib", "rich", "pandas", "click", "openpyxl"}
LAYER_DEPENDENCIES = {
    # layer: packages of riser_cli it may import
    # kernels may share kernels, nothing else of the package
    "numerics": {"numerics"},
    "model": {"model"},
    "physics": {"model", "numerics", "physics"},
    "solvers": {"model", "numerics", "physics", "solvers"},
    "checks": {"model", "numerics", "physics", "checks"},
    "case": {"case", "model", "physics", "numerics"},
    "reports": {"reports", "model"},
    "batch": {
        "batch",
        "pipeline",
        "case",
        "reports",
        "model",
        "physics",
        "numerics",
        "_version",
    },
    "pipeline": {
        "pipeline",
        "case",
        "solvers",
        "checks",
        "reports",
        "model",
        "physics",
        "numerics",
        "_version",
    },
    # a thin shell over the Python API: it parses arguments, calls the API (and the layers
    # under it), prints; it computes nothing itself, so it needs no solver, physics, numerics
    # or checks of its own
    "cli": {"cli", "api", "batch", "pipeline", "case", "reports", "model", "_version"},
    # the public Python API (one module): what scripts call and the command line shells over
    "api": {"api", "batch", "pipeline", "case", "reports", "model", "_version"},
}

#: Private module names that any module may import.
PUBLIC_PRIVATE_MODULES = {"_version"}


@cache
def _parsed(path: Path) -> ast.Module:
    """The syntax tree of a file (parsed once for all the tests here)."""
    return ast.parse(path.read_text())


@cache
def _nodes(path: Path) -> dict[type, list[ast.AST]]:
    """The import, attribute and call nodes of a file, by type (one walk of its tree)."""
    kinds: dict[type, list[ast.AST]] = {ast.Import: [], ast.ImportFrom: [], ast.Attribute: []}
    kinds[ast.Call] = []
    for node in ast.walk(_parsed(path)):
        if type(node) in kinds:
            kinds[type(node)].append(node)
    return kinds


def _imports(path: Path) -> set[str]:
    names = set()
    for node in [*_nodes(path)[ast.Import], *_nodes(path)[ast.ImportFrom]]:
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
    return names


def _modules(layer: str):
    single = PACKAGE / f"{layer}.py"  # a layer of one module (api.py)
    return [single] if single.exists() else sorted((PACKAGE / layer).rglob("*.py"))


@pytest.mark.parametrize("layer", sorted(LAYER_DEPENDENCIES))
def test_layer_imports_point_one_way(layer):
    allowed = LAYER_DEPENDENCIES[layer]
    bad = []
    for path in _modules(layer):
        for name in _imports(path):
            parts = name.split(".")
            if parts[0] == "riser_cli" and len(parts) > 1 and parts[1] not in allowed:
                bad.append(f"{path.relative_to(PACKAGE)} imports {name}")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("layer", ["numerics", "physics", "solvers", "checks", "model"])
def test_solvers_do_no_io(layer):
    bad = []
    for path in _modules(layer):
        for name in _imports(path):
            if name.split(".")[0] in FORBIDDEN_IN_SOLVERS:
                bad.append(f"{path.name} imports {name}")
        for node in _nodes(path)[ast.Call]:
            if (
                isinstance(node, ast.Call)
                and isinstance(node.func, ast.Name)
                and node.func.id in {"print", "open"}
            ):
                bad.append(f"{path.name} calls {node.func.id}()")
    assert not bad, "\n".join(bad)


# --- the module import graph -------------------------------------------------------------


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


@cache
def _package_modules() -> dict[str, Path]:
    """Every module of the package by dotted name (a package by its ``__init__.py``)."""
    return {_module_name(path): path for path in sorted(PACKAGE.rglob("*.py"))}


def _module_nodes(module: str, kind: type[ast.AST]) -> list:
    return _nodes(_package_modules()[module])[kind]


def _absolute(module: str, node: ast.ImportFrom) -> str:
    """The absolute module of ``from ... import`` (relative imports resolved)."""
    if node.level == 0:
        return node.module or ""
    is_package = _package_modules()[module].name == "__init__.py"
    base = module.split(".")
    base = base[: len(base) - node.level + (1 if is_package else 0)]
    return ".".join(base + ([node.module] if node.module else []))


def _imported_modules(module: str) -> Iterator[tuple[str, ast.stmt]]:
    """The package's modules that ``module`` imports, anywhere in it (in functions too, and
    under ``if TYPE_CHECKING``: a dependency all the same), with the import statement.

    ``import a.b`` and ``from a import b`` name ``a.b`` when it is a module, else ``a``; a
    package's ``__init__`` is not counted as imported by importing one of its modules.
    """
    known = _package_modules()
    for node in _module_nodes(module, ast.Import):
        for alias in node.names:
            if alias.name in known:
                yield alias.name, node
    for node in _module_nodes(module, ast.ImportFrom):
        source = _absolute(module, node)
        for alias in node.names:
            target = f"{source}.{alias.name}"
            if target in known:
                yield target, node
            elif source in known:
                yield source, node


def _layer(module: str) -> str:
    """``riser_cli.case.loader`` -> ``case``; a top-level module is a layer of its own."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else parts[0]


def _cycles_within_layers() -> list[tuple[list[str], list[str]]]:
    """Strongly connected sets of modules (more than one, or one importing itself) among the
    imports between modules of the same layer (Tarjan's algorithm): each set, and one cycle
    through it."""
    graph: dict[str, set[str]] = {}
    for module in _package_modules():
        graph[module] = {
            target for target, _ in _imported_modules(module) if _layer(target) == _layer(module)
        }
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    components: list[set[str]] = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for nxt in sorted(graph[node]):
            if nxt not in index:
                visit(nxt)
                low[node] = min(low[node], low[nxt])
            elif nxt in on_stack:
                low[node] = min(low[node], index[nxt])
        if low[node] == index[node]:
            component = set()
            while True:
                top = stack.pop()
                on_stack.discard(top)
                component.add(top)
                if top == node:
                    break
            if len(component) > 1 or node in graph[node]:
                components.append(component)

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return [(sorted(component), _one_cycle(component, graph)) for component in components]


def _one_cycle(component: set[str], graph: dict[str, set[str]]) -> list[str]:
    """The shortest cycle through the first module (by name) of a strongly connected
    ``component``, from it back to it (breadth first)."""
    start = min(component)
    came: dict[str, str] = {}
    frontier = [start]
    while start not in came:
        frontier_next = []
        for node in frontier:
            for nxt in sorted(graph[node] & component):
                if nxt not in came:
                    came[nxt] = node
                    frontier_next.append(nxt)
        frontier = frontier_next
    cycle = [start]
    while len(cycle) == 1 or cycle[-1] != start:
        cycle.append(came[cycle[-1]])
    return cycle[::-1]


def test_no_import_cycles_within_a_layer():
    """Modules of one layer import each other one way too (a cycle is found with the imports
    inside functions, which only hide it from Python)."""
    bad = []
    for modules, cycle in _cycles_within_layers():
        short = [name.removeprefix("riser_cli.") for name in modules]
        bad.append(
            f"{', '.join(short)} import each other, e.g. "
            + " -> ".join(name.removeprefix("riser_cli.") for name in cycle)
        )
    assert not bad, "import cycles:\n" + "\n".join(bad)


def test_the_cycle_finder_finds_a_cycle():
    """The finder itself, on a made-up graph: a -> b -> c -> a and d -> d are cycles."""
    graph = {"a": {"b"}, "b": {"c", "a2"}, "a2": {"a"}, "c": {"a", "d"}, "d": {"d"}}
    assert _one_cycle({"a", "b", "a2", "c"}, graph) == ["a", "b", "a2", "a"]
    assert _one_cycle({"d"}, graph) == ["d", "d"]


# --- private names -----------------------------------------------------------------------


def _is_private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__") and name not in PUBLIC_PRIVATE_MODULES


def _private_module(importer: str, target: str) -> str | None:
    """The first private part of the module path ``target`` that ``importer`` is outside of
    (``riser_cli.x._impl`` is private to ``riser_cli.x``), else None."""
    parts = target.split(".")
    for depth, part in enumerate(parts):
        if _is_private(part) and not importer.startswith(".".join(parts[:depth]) + "."):
            return part
    return None


def _private_uses(module: str) -> Iterator[tuple[str, str, int]]:
    """``(defining module, private name, line)`` for each private name of another module of
    the package that ``module`` uses: ``from riser_cli.x import _name``, a private module
    (``riser_cli.x._impl``) from outside its package, and ``x._name`` on a module bound by an
    import (``import riser_cli.x as x``, ``from riser_cli import x``)."""
    known = _package_modules()
    bound: dict[str, str] = {}  # local name -> package module it is bound to
    for node in _module_nodes(module, ast.Import):
        for alias in node.names:
            if not alias.name.startswith("riser_cli"):
                continue
            if (private := _private_module(module, alias.name)) is not None:
                yield alias.name, private, node.lineno
            target = alias.name if alias.asname else alias.name.split(".")[0]
            bound[alias.asname or target] = target
    for node in _module_nodes(module, ast.ImportFrom):
        source = _absolute(module, node)
        if not source.startswith("riser_cli"):
            continue
        if (private := _private_module(module, source)) is not None:
            yield source, private, node.lineno
        for alias in node.names:
            target = f"{source}.{alias.name}"
            if target in known:
                # a module: private only to those outside its package
                bound[alias.asname or alias.name] = target
                if _private_module(module, target) == alias.name:
                    yield source, alias.name, node.lineno
            elif _is_private(alias.name) and source != module:
                yield source, alias.name, node.lineno
    for node in _module_nodes(module, ast.Attribute):
        chain = []
        value: ast.expr = node
        while isinstance(value, ast.Attribute):
            chain.append(value.attr)
            value = value.value
        if not isinstance(value, ast.Name) or value.id not in bound:
            continue
        target = bound[value.id]
        for attr in reversed(chain):
            if f"{target}.{attr}" in known:
                if _private_module(module, f"{target}.{attr}") == attr:
                    yield target, attr, node.lineno
                target = f"{target}.{attr}"
                continue
            if _is_private(attr) and target != module:
                yield target, attr, node.lineno
            break


def test_no_private_name_is_used_from_another_module():
    """A leading underscore means "this module only"; a name another module needs is public
    (named without the underscore, with a docstring)."""
    bad = []
    for module in _package_modules():
        for source, name, line in sorted(set(_private_uses(module))):
            where = _package_modules()[module].relative_to(ROOT)
            bad.append(f"{where}:{line} uses {source}.{name}")
    assert not bad, "\n".join(bad)


def test_the_private_name_finder_sees_each_spelling(tmp_path, monkeypatch):
    """The finder on made-up modules: each of the three spellings is found, a private module
    used inside its own package is not."""
    package = tmp_path / "riser_cli"
    (package / "x").mkdir(parents=True)
    for name in ("__init__.py", "x/__init__.py", "x/_impl.py"):
        (package / name).write_text("")
    (package / "x" / "a.py").write_text(
        "from riser_cli.x import _impl\nfrom riser_cli.x._impl import f\ndef _helper():\n    pass\n"
    )
    (package / "b.py").write_text(
        "import riser_cli.x.a\n"
        "from riser_cli.x import a as alias\n"
        "from riser_cli.x.a import _helper\n"
        "from riser_cli.x._impl import anything\n"
        "def f():\n"
        "    return riser_cli.x.a._helper, alias._helper, alias.__name__\n"
    )
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    monkeypatch.setattr(sys.modules[__name__], "PACKAGE", package)
    _package_modules.cache_clear()
    try:
        found = set(_private_uses("riser_cli.b"))
        assert not list(_private_uses("riser_cli.x.a")), "a private module used in its package"
    finally:
        _package_modules.cache_clear()
    assert found == {
        ("riser_cli.x._impl", "_impl", 4),
        ("riser_cli.x.a", "_helper", 3),
        ("riser_cli.x.a", "_helper", 6),
    }


# --- one layer diagram -------------------------------------------------------------------

#: A drawing of the layers: ``cli -> ... -> numerics``, on one line or wrapped, inside one
#: paragraph or code span.
_DIAGRAM = re.compile(r"\bcli\s*->[^`]*?\bnumerics\b")


def _diagram_sources() -> dict[str, str]:
    """Document -> its layer diagram, from the package docstring and every Markdown page that
    draws one (README, DEVELOPERS, CONTRIBUTING, docs/)."""
    texts = {"riser_cli/__init__.py": ast.get_docstring(_parsed(PACKAGE / "__init__.py")) or ""}
    pages = [ROOT / name for name in ("README.md", "DEVELOPERS.md", "CONTRIBUTING.md")]
    pages += sorted((ROOT / "docs").rglob("*.md"))
    for page in pages:
        if page.exists():
            texts[page.relative_to(ROOT).as_posix()] = page.read_text()
    found = {}
    for name, text in texts.items():
        drawings = [m.group(0) for m in _DIAGRAM.finditer(text) if "\n\n" not in m.group(0)]
        if drawings or name in {"riser_cli/__init__.py", "README.md"}:
            assert len(drawings) == 1, f"{name}: {len(drawings)} layer diagrams, want one"
            found[name] = " ".join(drawings[0].split())
    return found


def _layers_of(diagram: str) -> list[frozenset[str]]:
    """``cli -> batch -> {case, solvers} -> model, physics`` -> one set of layers per step."""
    return [
        frozenset(name.strip() for name in step.strip().strip("{}").split(","))
        for step in diagram.split("->")
    ]


def test_every_document_draws_the_same_layer_diagram():
    diagrams = _diagram_sources()
    steps = {name: _layers_of(text) for name, text in diagrams.items()}
    assert len(set(map(tuple, steps.values()))) == 1, "the layer diagrams differ:\n" + "\n".join(
        f"{name}: {text}" for name, text in diagrams.items()
    )


def test_the_layer_diagram_is_the_layering_this_file_checks():
    """Every layer checked here is drawn, every layer drawn exists, and no layer may import
    one drawn before it (upstream)."""
    steps = _layers_of(_diagram_sources()["riser_cli/__init__.py"])
    drawn = {layer: position for position, step in enumerate(steps) for layer in step}
    assert set(LAYER_DEPENDENCIES) <= set(drawn), set(LAYER_DEPENDENCIES) - set(drawn)
    missing = [
        layer
        for layer in drawn
        if not (PACKAGE / layer / "__init__.py").exists() and not (PACKAGE / f"{layer}.py").exists()
    ]
    assert not missing, f"drawn but not in riser_cli: {missing}"
    upstream = [
        f"{layer} may import {other}"
        for layer, allowed in LAYER_DEPENDENCIES.items()
        for other in allowed
        if other in drawn and drawn[other] < drawn[layer]
    ]
    assert not upstream, "\n".join(upstream)


def test_the_diagram_reader_reads_a_wrapped_diagram():
    text = "Imports point one way (`cli -> batch -> {case,\n  solvers} -> model, physics ->\nnumerics`)."
    (drawing,) = (" ".join(m.group(0).split()) for m in _DIAGRAM.finditer(text))
    assert _layers_of(drawing) == [
        {"cli"},
        {"batch"},
        {"case", "solvers"},
        {"model", "physics"},
        {"numerics"},
    ]


# --- a light start -----------------------------------------------------------------------

#: Run in a child Python: the console entry point with ``riser --help``, then ``riser
#: validate CASE``; the modules loaded after each are written to the file ``argv[1]`` as JSON.
_START_PROBE = """
import json, sys
from riser_cli.cli.app import main
target, case = sys.argv[1:3]
record = {}
for name, args in (("help", ["--help"]), ("validate", ["validate", case])):
    sys.argv = ["riser", *args]
    try:
        main()
    except SystemExit as stop:
        record[name + " exit"] = stop.code
    record[name] = sorted(sys.modules)
with open(target, "w") as out:
    json.dump(record, out)
"""


def _heavy(modules: list[str]) -> list[str]:
    """The modules of scipy (its sub-packages: pint imports the bare package, which loads
    none), matplotlib, pandas and the solvers among ``modules``."""
    heavy = []
    for name in modules:
        top, _, rest = name.partition(".")
        if top in {"matplotlib", "pandas"} and not rest:
            heavy.append(name)
        elif top == "scipy" and rest and not rest.startswith("_") and rest != "version":
            heavy.append(name)
        elif name == "riser_cli.solvers" or name.startswith("riser_cli.solvers."):
            heavy.append(name)
    return heavy


def test_help_and_validate_load_no_numerical_library(tmp_path):
    """``riser --help`` and ``riser validate`` (the commands a user waits for) load no scipy
    sub-package, matplotlib, pandas or solver: what a command loads, not how long it takes,
    so that a loaded CI machine gives the same answer (benchmarks/cli_start.py times them)."""
    record = tmp_path / "modules.json"
    case = ROOT / "cases" / "api2j-500-20-1.yaml"
    path = [str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(path))
    subprocess.run(
        [sys.executable, "-c", _START_PROBE, str(record), str(case)],
        check=True,
        capture_output=True,
        env=env,
        cwd=tmp_path,
        timeout=120,
    )
    loaded = json.loads(record.read_text())
    assert loaded["help exit"] == 0 and loaded["validate exit"] == 0, loaded
    for command in ("help", "validate"):
        heavy = _heavy(loaded[command])
        assert not heavy, f"riser {command} loads {', '.join(heavy[:10])}"
    # --help lists the commands without reading any case: no case layer, pipeline or numpy
    light = [
        name
        for name in loaded["help"]
        if name.split(".")[0] in {"numpy", "pint", "jsonschema", "yaml"}
        or name.startswith(("riser_cli.case", "riser_cli.pipeline", "riser_cli.batch"))
    ]
    assert not light, f"riser --help loads {', '.join(light[:10])}"


def test_the_heavy_module_filter():
    assert _heavy(["scipy", "scipy._lib._ccallback", "scipy.version", "numpy", "riser_cli"]) == []
    assert _heavy(["scipy.linalg", "pandas", "matplotlib.pyplot", "riser_cli.solvers.static"]) == [
        "scipy.linalg",
        "pandas",
        "riser_cli.solvers.static",
    ]
