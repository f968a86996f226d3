"""Dotted case paths: ``riser.sections[2].drag_coefficient`` read and set in a case dict.

A path names a key of the case file the way batches, Monte Carlo variables and
:func:`riser_cli.vary` write it: mapping keys joined by dots, list items by ``[i]`` (0-based).
The functions work on plain nested dicts and lists (a raw or a resolved case); copying the
document first is the caller's business.
"""

from __future__ import annotations

import re

from riser_cli.case.errors import CaseError, Path, Problem, format_path

_PART = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)((?:\[[0-9]+\])*)")
_INDEX = re.compile(r"\[([0-9]+)\]")
#: At most this many keys are listed in the hint of a missing key.
_HINT_KEYS = 12


class PathError(CaseError):
    """A dotted path that cannot be parsed, or that names a key or item the case lacks.

    A :class:`~riser_cli.case.errors.CaseError` with one problem: caught as one, it prints like
    any other bad input (the path, what is wrong, what is allowed).

    Attributes
    ----------
    key : str
        The path as the caller wrote it.
    at : tuple
        The leading part of the path that exists no more (the missing key or item); the whole
        path when it does not parse.
    message, hint : str
        What is wrong and what is allowed (also the problem's).
    """

    def __init__(self, key: str, at: Path, message: str, hint: str = ""):
        self.key = key
        self.at = at
        self.message = message
        self.hint = hint
        super().__init__([Problem(message, path=at, hint=hint)])


def _text(path: str | Path) -> str:
    return path if isinstance(path, str) else format_path(path)


def parse_path(text: str | Path) -> Path:
    """``"riser.sections[2].drag_coefficient"`` -> ``("riser", "sections", 2, "drag_coefficient")``.

    A path already parsed (a tuple) is returned as it is.

    Raises
    ------
    PathError
        The text is empty or not a dotted case path.
    """
    if isinstance(text, tuple):
        return text
    if not isinstance(text, str) or not text:
        raise PathError(str(text), (), "an empty key", "e.g. riser.sections[0].length")
    parts: list[str | int] = []
    for chunk in text.split("."):
        match = _PART.fullmatch(chunk)
        if not match:
            raise PathError(
                text, (), f"{text!r} is not a dotted case path (e.g. riser.sections[0].length)"
            )
        parts.append(match.group(1))
        parts.extend(int(i) for i in _INDEX.findall(match.group(2)))
    return tuple(parts)


def _missing_item(key: str, path: Path, depth: int, node: object) -> PathError:
    """The error for step ``path[depth]`` that ``node`` (the value at ``path[:depth]``) lacks."""
    part = path[depth]
    where = format_path(path[:depth]) if depth else "the case"
    at = path[: depth + 1]
    if isinstance(part, int):
        if not isinstance(node, list):
            return PathError(key, at, f"{where} is not a list, so it has no item [{part}]")
        count = len(node)
        return PathError(
            key,
            at,
            f"{where} has {count} item{'' if count == 1 else 's'}, so index {part} does not exist",
            "indices start at 0",
        )
    if not isinstance(node, dict):
        return PathError(key, at, f"{where} is not a mapping, so it has no key {part!r}")
    keys = sorted(str(k) for k in node)
    hint = (
        "keys here: " + ", ".join(keys[:_HINT_KEYS]) + (", ..." if len(keys) > _HINT_KEYS else "")
    )
    return PathError(key, at, f"{where} has no key {part!r}", hint if keys else "")


def get_path(doc: object, path: str | Path) -> object:
    """The value at ``path`` (dotted text or parsed) in nested dicts and lists.

    Raises
    ------
    PathError
        The path does not parse, or a key or list item on the way is missing (the error names
        the missing part and what is there instead).
    """
    key = _text(path)
    parts = parse_path(path)
    node = doc
    for depth, part in enumerate(parts):
        if isinstance(part, int):
            if not isinstance(node, list) or part >= len(node):
                raise _missing_item(key, parts, depth, node)
        elif not isinstance(node, dict) or part not in node:
            raise _missing_item(key, parts, depth, node)
        node = node[part]  # type: ignore[index]
    return node


def set_path(doc: dict, path: str | Path, value: object) -> None:
    """Set the value at ``path`` (dotted text or parsed) in ``doc``, in place.

    Missing mappings on the way are created (``vessel.offset`` in a case without ``vessel``);
    list items are not (a case's list keeps its length).

    Raises
    ------
    PathError
        The path does not parse, an index is beyond its list, or a step goes through a value
        that is not a mapping or list.
    """
    key = _text(path)
    parts = parse_path(path)
    node: object = doc
    for depth, part in enumerate(parts[:-1]):
        if isinstance(part, int):
            if not isinstance(node, list) or part >= len(node):
                raise _missing_item(key, parts, depth, node)
            node = node[part]
            continue
        if not isinstance(node, dict):
            raise _missing_item(key, parts, depth, node)
        if node.get(part) is None:
            if isinstance(parts[depth + 1], int):
                # a list is not created: the case's lists keep their length
                if part not in node:
                    raise _missing_item(key, parts, depth, node)
                raise _missing_item(key, parts, depth + 1, None)
            node[part] = {}
        node = node[part]
    last = parts[-1]
    if isinstance(last, int):
        if not isinstance(node, list) or last >= len(node):
            raise _missing_item(key, parts, len(parts) - 1, node)
        node[last] = value
    elif isinstance(node, dict):
        node[last] = value
    else:
        raise _missing_item(key, parts, len(parts) - 1, node)
