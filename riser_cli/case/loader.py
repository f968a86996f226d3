"""Load a case file: YAML -> schema -> units and defaults -> cross-field checks -> model.

This is the only module that turns raw file data into the model; after it, nothing sees dicts
from YAML. Every problem found is reported together in one :class:`CaseError`.
"""

from __future__ import annotations

import hashlib
import json
import os
import stat
from dataclasses import dataclass, field

from riser_cli.case.batch_checks import batch_problems
from riser_cli.case.build import (
    build_case,
    complete_defaults,
    set_free_hanging_tension,
    set_hang_off,
    set_line_top_tension,
)
from riser_cli.case.checks import (
    load_warnings,
    mesh_problems,
    structural_problems,
    tension_problems,
    vessel_problems,
)
from riser_cli.case.criteria import criteria_problems
from riser_cli.case.errors import CaseError, Problem
from riser_cli.case.pressure import pressure_problems
from riser_cli.case.scatter import expand_scatter_files
from riser_cli.case.schema import normalise, range_problems, schema_problems
from riser_cli.case.sea import (
    consistency_warnings,
    expand_rao_file,
    expand_wave_record,
    sea_problems,
)
from riser_cli.case.yamlio import Marks, load_yaml, number_problems
from riser_cli.model.case import Case
from riser_cli.model.diagnostics import Diagnostic

#: Case files larger than this are refused unread [bytes]: the YAML parse, the schema
#: validation and the checks of a file this size take well under a second
#: (``docs/reliability.md``); long tables belong in CSV files.
MAX_FILE_BYTES = 1_000_000


@dataclass(frozen=True)
class LoadedCase:
    """A validated case.

    Attributes
    ----------
    case : Case
        The typed model the solvers see.
    resolved : dict
        The resolved case: SI numbers (angles in degrees), every default filled in.
    case_hash : str
        SHA-256 of the resolved case (canonical JSON), stamped on every output.
    source : str
        The file it came from.
    warnings : tuple of Diagnostic
        Doubts found while loading.
    raw : dict
        The case as written (unit strings kept): what :func:`riser_cli.vary` changes and loads
        again. Not to be changed in place.
    marks : Marks or None
        Line numbers of ``raw`` in the file, for the messages of a varied case.
    """

    case: Case
    resolved: dict
    case_hash: str
    source: str
    warnings: tuple[Diagnostic, ...] = ()
    raw: dict = field(default_factory=dict, repr=False, compare=False)
    marks: Marks | None = field(default=None, repr=False, compare=False)


def case_hash(resolved: dict) -> str:
    """SHA-256 hex digest of the canonical JSON form of a resolved case."""
    text = json.dumps(resolved, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def read_case_text(path: str | os.PathLike) -> str:
    """Text of a case file, or a :class:`CaseError` saying why it cannot be read.

    Only regular files are read (a FIFO would block, ``/dev/zero`` never ends), and never more
    than :data:`MAX_FILE_BYTES` (+1 to tell that the file is longer).
    """
    name = os.fspath(path)
    try:
        # O_NONBLOCK: opening a FIFO must not wait for a writer; the fstat below refuses it
        fd = os.open(name, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except FileNotFoundError:
        raise CaseError([Problem("no such file", file=name, hint="check the path")]) from None
    except IsADirectoryError:
        raise CaseError([Problem("is a directory, not a case file", file=name)]) from None
    except OSError as exc:
        raise CaseError([Problem(f"cannot read: {exc.strerror}", file=name)]) from None
    try:
        info = os.fstat(fd)
        if stat.S_ISDIR(info.st_mode):
            raise CaseError([Problem("is a directory, not a case file", file=name)])
        if not stat.S_ISREG(info.st_mode):
            raise CaseError(
                [
                    Problem(
                        "is not a regular file (a pipe, device or socket)",
                        file=name,
                        hint="save the case to a file and give its path",
                    )
                ]
            )
        if info.st_size > MAX_FILE_BYTES:
            raise CaseError([_too_large(name, info.st_size)])
        with os.fdopen(fd, "rb", closefd=False) as handle:
            data = handle.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise CaseError([Problem(f"cannot read: {exc.strerror}", file=name)]) from None
    finally:
        os.close(fd)
    if len(data) > MAX_FILE_BYTES:  # grew since the stat
        raise CaseError([_too_large(name, len(data))])
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise CaseError([Problem("not a UTF-8 text file", file=name)]) from None


def _too_large(name: str, size: int) -> Problem:
    return Problem(
        f"the file is {size:,} bytes or more; case files are at most {MAX_FILE_BYTES:,}",
        file=name,
        hint="put long tables (RAOs, wave records) in CSV files beside the case",
    )


def load_case(path: str | os.PathLike) -> LoadedCase:
    """Load and validate the case file at ``path``.

    Raises
    ------
    CaseError
        With every problem found (file, line, YAML path, what is allowed).
    """
    return load_case_text(read_case_text(path), os.fspath(path))


def load_case_text(text: str, filename: str = "<case>") -> LoadedCase:
    """Load and validate a case from YAML text (see :func:`load_case`)."""
    raw, marks = load_yaml(text, filename)
    if not isinstance(raw, dict):
        kind = "a list" if isinstance(raw, list) else f"a single value ({raw!r})"
        raise CaseError(
            [
                Problem(
                    f"a case file is a mapping of keys, but this file holds {kind}",
                    line=1,
                    file=filename,
                    hint="start with 'name:', 'environment:' and 'riser:'",
                )
            ]
        )
    return resolve(raw, marks, filename)


def resolve(
    raw: dict, marks: Marks | None = None, filename: str = "<case>", schema_checked: bool = False
) -> LoadedCase:
    """Validate a raw case dict and build the model (also used by batches and tests).

    ``schema_checked``: the caller has shown that ``raw`` passes the JSON Schema (a batch
    variant that differs from a valid base case only in numbers valid for their keys), so the
    schema pass is skipped; every other check runs.
    """
    marks = marks or Marks()
    # NaN and infinities pass every range check; a batch variant's values are new here
    problems = number_problems(raw, marks, filename)
    problems += [] if schema_checked else schema_problems(raw, marks, filename)
    doc = normalise(raw)
    problems += range_problems(raw, doc, marks, filename)
    if problems:
        raise CaseError(problems)
    problems = expand_rao_file(doc, marks, filename)
    problems += expand_wave_record(doc, marks, filename)
    problems += expand_scatter_files(doc, marks, filename)
    problems += sea_problems(doc, marks, filename)
    if problems:
        raise CaseError(problems)
    complete_defaults(doc)
    problems = structural_problems(doc, marks, filename)
    problems += criteria_problems(doc, marks, filename)
    problems += pressure_problems(doc, marks, filename)
    problems += batch_problems(doc, raw, marks, filename)
    if problems:
        raise CaseError(problems)
    set_free_hanging_tension(doc)
    problems = [
        Problem(message, path=path, line=marks.line(path), hint=hint, file=filename)
        for message, path, hint in set_hang_off(doc)
    ]
    if problems:
        raise CaseError(problems)
    set_line_top_tension(doc)
    case = build_case(doc)
    problems = mesh_problems(case, doc, marks, filename)
    problems += tension_problems(case, doc, marks, filename)
    problems += vessel_problems(case, doc, marks, filename)
    if problems:
        raise CaseError(problems)
    warnings = tuple(load_warnings(doc, raw)) + tuple(consistency_warnings(case, doc))
    return LoadedCase(
        case=case,
        resolved=doc,
        case_hash=case_hash(doc),
        source=filename,
        warnings=warnings,
        raw=raw,
        marks=marks,
    )
