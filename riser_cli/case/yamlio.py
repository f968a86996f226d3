"""YAML with ``safe_load`` semantics that remembers where every key and value stood.

- Only plain YAML types are built (mappings, lists, strings, numbers, booleans, null): a tag
  that would build a Python object is an input error, as with ``yaml.safe_load``.
- Floats follow YAML 1.2 (``1e5`` is a number, not the string PyYAML 1.1 makes of it).
- A key repeated in one mapping is an error (PyYAML would silently keep the last one).
- Hostile documents end in an error in well under a second: control characters, nesting deeper
  than :data:`MAX_DEPTH`, more than :data:`MAX_ALIASES` aliases, or more than :data:`MAX_NODES`
  values once aliases are expanded (a "billion laughs" alias bomb), and numbers that are not
  finite (``.nan``, ``.inf``, ``1e999``) or whole numbers beyond :data:`MAX_INTEGER`.
- The C parser (libyaml) is used when PyYAML has it, the pure-Python one otherwise.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import yaml

from riser_cli.case.errors import CaseError, Path, Problem

#: Deepest nesting of mappings and lists a case file may have (the bundled cases use 6).
MAX_DEPTH = 64
#: Most aliases (``*name``) a case file may hold.
MAX_ALIASES = 1_000
#: Most values (scalars, mappings, lists) a case file may describe, aliases expanded.
MAX_NODES = 50_000
#: Largest whole number accepted (2**63 - 1: what NumPy integers hold).
MAX_INTEGER = 2**63 - 1

#: Characters YAML forbids in a stream (C0 controls but tab, line feed and carriage return;
#: DEL; C1 controls but NEL; surrogates; U+FFFE/U+FFFF): found first, to name their line.
_FORBIDDEN = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x84\x86-\x9f\ud800-\udfff\ufffe\uffff]")

_Base = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _Loader(_Base):  # type: ignore[misc,valid-type]
    """SafeLoader (the C one when available) with YAML 1.2 floats."""


# Replace the YAML 1.1 float resolver so that 1e5, 2E-3 and .5 are floats.
_Loader.yaml_implicit_resolvers = {
    key: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:float"]
    for key, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)


@dataclass
class Marks:
    """1-based line numbers of the values (and keys) of a loaded YAML document."""

    values: dict[Path, int] = field(default_factory=dict)
    keys: dict[Path, int] = field(default_factory=dict)

    def line(self, path: Path) -> int | None:
        """Line of ``path``, or of its nearest ancestor that has one."""
        probe = tuple(path)
        while True:
            if probe in self.keys:
                return self.keys[probe]
            if probe in self.values:
                return self.values[probe]
            if not probe:
                return None
            probe = probe[:-1]


def load_yaml(text: str, filename: str = "<case>") -> tuple[object, Marks]:
    """Parse ``text`` into plain Python data and the line of every path.

    Raises
    ------
    CaseError
        On a syntax error, a Python-object tag, a duplicate key, an empty document, a control
        character, a document beyond the size limits (:data:`MAX_DEPTH`, :data:`MAX_ALIASES`,
        :data:`MAX_NODES`) or a number that is not finite.
    """
    bad = _FORBIDDEN.search(text)
    if bad:
        line = text.count("\n", 0, bad.start()) + 1
        raise CaseError(
            [
                Problem(
                    f"control character U+{ord(bad.group()):04X} in the file",
                    line=line,
                    file=filename,
                    hint="case files are plain text; remove it (write \\t or \\n escapes "
                    "inside double quotes if they are meant)",
                )
            ]
        )
    try:
        _check_size(text, filename)
        loader = _Loader(text)
        try:
            node = loader.get_single_node()
            if node is None:
                raise CaseError([Problem("the file is empty", file=filename, hint="write a case")])
            data = loader.construct_document(node)
        finally:
            loader.dispose()
    except yaml.constructor.ConstructorError as exc:
        mark = exc.problem_mark or exc.context_mark
        raise CaseError(
            [
                Problem(
                    f"YAML tag not allowed: {exc.problem}",
                    line=mark.line + 1 if mark else None,
                    file=filename,
                    hint="case files hold plain data only; remove the '!!' tag",
                )
            ]
        ) from None
    except yaml.YAMLError as exc:
        raise CaseError([_syntax_problem(exc, filename)]) from None
    except (RecursionError, MemoryError):  # last line of defence: _check_size should prevent it
        raise CaseError(
            [Problem("the document is too large or too deeply nested", file=filename)]
        ) from None
    marks = Marks()
    problems: list[Problem] = []
    _walk(node, (), marks, problems, filename)
    problems += number_problems(data, marks, filename)
    if problems:
        raise CaseError(problems)
    return data, marks


def _syntax_problem(exc: yaml.YAMLError, filename: str) -> Problem:
    mark = getattr(exc, "problem_mark", None)
    problem = getattr(exc, "problem", None) or str(exc)
    return Problem(
        f"malformed YAML: {problem}",
        line=mark.line + 1 if mark else None,
        file=filename,
        hint="check indentation, colons and quotes near this line",
    )


def _check_size(text: str, filename: str) -> None:
    """Refuse deep nesting and alias bombs from the event stream, before anything is built.

    The events come one at a time (no recursion, constant memory); the size of every anchored
    value is recorded so that an alias adds the size of what it stands for, which is what
    building and walking the document would cost.
    """

    def refuse(message: str, event, hint: str) -> CaseError:
        line = event.start_mark.line + 1 if event.start_mark else None
        return CaseError([Problem(message, line=line, file=filename, hint=hint)])

    parser = _Loader(text)
    try:
        sizes: list[int] = []  # values inside each open mapping/list, aliases expanded
        anchors_open: list[str | None] = []
        anchored: dict[str, int] = {}
        total = aliases = 0
        while parser.check_event():
            event = parser.get_event()
            if isinstance(event, yaml.CollectionStartEvent):
                if len(sizes) >= MAX_DEPTH:
                    raise refuse(
                        f"mappings and lists nested deeper than {MAX_DEPTH} levels",
                        event,
                        "a case file nests a few levels; flatten the data",
                    )
                sizes.append(1)
                anchors_open.append(event.anchor)
                continue
            if isinstance(event, yaml.CollectionEndEvent):
                size = sizes.pop()
                anchor = anchors_open.pop()
            elif isinstance(event, yaml.ScalarEvent):
                size, anchor = 1, event.anchor
            elif isinstance(event, yaml.AliasEvent):
                aliases += 1
                if aliases > MAX_ALIASES:
                    raise refuse(
                        f"more than {MAX_ALIASES:,} aliases (*name)",
                        event,
                        "write the values out, or use fewer anchors and aliases",
                    )
                if event.anchor not in anchored:
                    raise refuse(
                        f"alias *{event.anchor} refers to an anchor that is not defined before "
                        "it (or to the value that contains it)",
                        event,
                        "define &name before using *name, outside the value itself",
                    )
                size, anchor = anchored[event.anchor], None
            else:
                continue
            if anchor is not None:
                anchored[anchor] = size
            total += size if not isinstance(event, yaml.CollectionEndEvent) else 1
            if sizes:
                sizes[-1] += size
            if total > MAX_NODES:
                raise refuse(
                    f"the document holds more than {MAX_NODES:,} values"
                    + (" once its aliases are expanded" if aliases else ""),
                    event,
                    "a case file needs far fewer; put long tables in CSV files and do not nest "
                    "aliases of aliases",
                )
    finally:
        parser.dispose()


def number_problems(data: object, marks: Marks | None, filename: str) -> list[Problem]:
    """Numbers that are not finite floats or whole numbers beyond :data:`MAX_INTEGER`.

    ``.nan``, ``.inf`` and ``1e999`` (which reads as infinity) pass every range check (NaN
    compares false with everything), so they are refused here, wherever they stand.
    """
    problems: list[Problem] = []
    stack: list[tuple[Path, object]] = [((), data)]
    while stack:
        path, value = stack.pop()
        if isinstance(value, dict):
            stack.extend((path + (k,), v) for k, v in value.items() if isinstance(k, str))
        elif isinstance(value, list):
            stack.extend((path + (i,), v) for i, v in enumerate(value))
        elif isinstance(value, float) and not math.isfinite(value):
            problems.append(
                Problem(
                    f"{value} is not a finite number",
                    path=path,
                    line=marks.line(path) if marks is not None else None,
                    file=filename,
                    hint="write a finite number (numbers above about 1.8e308 read as infinity)",
                )
            )
        elif isinstance(value, int) and not isinstance(value, bool) and abs(value) > MAX_INTEGER:
            problems.append(
                Problem(
                    f"the whole number {_short_int(value)} is too large",
                    path=path,
                    line=marks.line(path) if marks is not None else None,
                    file=filename,
                    hint=f"whole numbers are at most {MAX_INTEGER:,} in size",
                )
            )
    return problems


def _short_int(value: int) -> str:
    text = str(value)
    return text if len(text) <= 24 else f"{text[:10]}...({len(text)} digits)"


def _walk(node: yaml.Node, path: Path, marks: Marks, problems: list[Problem], filename: str):
    marks.values[path] = node.start_mark.line + 1
    if isinstance(node, yaml.MappingNode):
        seen: dict[object, int] = {}
        for key_node, value_node in node.value:
            key = key_node.value if isinstance(key_node, yaml.ScalarNode) else repr(key_node)
            line = key_node.start_mark.line + 1
            if key in seen:
                problems.append(
                    Problem(
                        f"key {key!r} appears twice in this mapping (first on line {seen[key]})",
                        path=path + (key,),
                        line=line,
                        file=filename,
                        hint="keep one of them",
                    )
                )
                continue
            seen[key] = line
            marks.keys[path + (key,)] = line
            _walk(value_node, path + (key,), marks, problems, filename)
    elif isinstance(node, yaml.SequenceNode):
        for index, item in enumerate(node.value):
            _walk(item, path + (index,), marks, problems, filename)
