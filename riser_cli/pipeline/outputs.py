"""Where results go, checked before anything is solved.

A command checks its output path first (:func:`check_output_directory`,
:func:`check_output_file`) so that a path it cannot write, or one whose writing would destroy
something that is not a result, is refused in a second with exit code 2 instead of after the
whole analysis. The checks touch nothing: at most a probe directory is made and removed again
where the results would be staged.
"""

from __future__ import annotations

import errno
import os
import stat
import tempfile
from collections.abc import Iterable
from pathlib import Path

from riser_cli.case import LoadedCase
from riser_cli.case.errors import CaseError, Problem
from riser_cli.reports.atomic import is_replaceable, recover_directory

#: Files that mark a directory as a results directory ``riser run`` may replace.
RESULT_MARKERS = ("summary.json",)


def _problem(path: Path | str, option: str, message: str, hint: str = "") -> CaseError:
    return CaseError([Problem(message, path=(option,), hint=hint, file=str(path))])


def case_inputs(loaded: LoadedCase) -> list[Path]:
    """The files a case reads: the case file and the RAO and wave-record files it names."""
    source = loaded.source
    if not source or source.startswith("<"):
        return []
    base = Path(source).parent
    found = [Path(source)]

    def walk(value) -> None:
        if isinstance(value, dict):
            for key, item in value.items():
                if key == "from_file" and isinstance(item, str):
                    found.append(base / item)
                else:
                    walk(item)
        elif isinstance(value, list):
            for item in value:
                walk(item)

    walk(loaded.resolved)
    return found


def _inside(path: Path, directory: Path) -> bool:
    """True when ``path`` is ``directory`` or lies below it (symbolic links resolved)."""
    real, folder = os.path.realpath(path), os.path.realpath(directory)
    return real == folder or real.startswith(folder.rstrip(os.sep) + os.sep)


def _stat(path: Path, option: str):
    """``os.stat`` of ``path``, None when it does not exist, a CaseError when unusable."""
    try:
        return os.stat(path)
    except FileNotFoundError:
        if os.path.islink(path):
            raise _problem(
                path, option, "is a symbolic link to nothing", "remove it or give another path"
            ) from None
        return None
    except NotADirectoryError:
        raise _problem(
            path, option, "a part of this path is a file, not a directory", "give another path"
        ) from None
    except OSError as exc:
        why = "is a symbolic link loop" if exc.errno == errno.ELOOP else f"unusable: {exc.strerror}"
        raise _problem(path, option, why, "give another path") from None


def _probe(directory: Path, target: Path, option: str) -> None:
    """Make and remove a directory in the nearest existing ancestor of ``directory``."""
    folder = Path(directory)
    while True:
        info = _stat(folder, option)
        if info is not None:
            break
        if folder.parent == folder:
            raise _problem(target, option, "no existing directory on this path")
        folder = folder.parent
    if not stat.S_ISDIR(info.st_mode):
        raise _problem(target, option, f"{folder} is a file, not a directory", "give another path")
    try:
        os.rmdir(tempfile.mkdtemp(dir=folder, prefix=".riser-probe-"))
    except OSError as exc:
        raise _problem(
            target,
            option,
            f"cannot write in {folder}: {exc.strerror}",
            "give a directory you can write to",
        ) from None


def check_output_directory(
    directory: str | os.PathLike,
    inputs: Iterable[str | os.PathLike] = (),
    markers: tuple[str, ...] = RESULT_MARKERS,
    option: str = "--out",
) -> Path:
    """Refuse a results directory that cannot be written, or whose replacement would lose
    files that are not results (``inputs`` in it, or any directory riser did not write).

    Returns the directory; raises :class:`CaseError` (exit 2) naming it.
    """
    path = Path(directory)
    info = _stat(path, option)
    if info is not None:
        if not stat.S_ISDIR(info.st_mode):
            raise _problem(
                path, option, "exists and is not a directory", "give a new or empty directory"
            )
        recover_directory(path)
        if not is_replaceable(path, markers):
            raise _problem(
                path,
                option,
                "exists and holds other files than the results of this command; a results "
                "directory is replaced as a whole",
                "give a new or empty directory, or one written by riser",
            )
    for item in inputs:
        if _inside(Path(item), path):
            raise _problem(
                path,
                option,
                f"holds the input file {item}, which writing the results would replace",
                "give a results directory that holds no input",
            )
    _probe(path.parent, path, option)
    if info is not None:
        _probe(path, path, option)
    return path


#: First bytes of a workbook (an xlsx file is a zip archive).
XLSX_SIGNATURE = b"PK\x03\x04"


def _starts_with(path: Path, signature: bytes) -> bool:
    try:
        with open(path, "rb") as handle:
            head = handle.read(len(signature))
    except OSError:
        return False
    return head == signature or not head


def check_output_file(
    target: str | os.PathLike,
    inputs: Iterable[str | os.PathLike] = (),
    option: str = "--xlsx",
    signature: bytes | None = None,
    kind: str = "",
) -> Path:
    """Refuse an output file that cannot be written or that is one of the ``inputs``.

    With a ``signature`` (the first bytes of files of that ``kind``, e.g. :data:`XLSX_SIGNATURE`
    of "an xlsx workbook"), an existing non-empty file that does not start with it is refused
    too: replacing it would destroy a file of another kind (a case file given by mistake, say).
    """
    path = Path(target)
    info = _stat(path, option)
    if info is not None and not stat.S_ISREG(info.st_mode):
        kind = "a directory" if stat.S_ISDIR(info.st_mode) else "not a regular file"
        raise _problem(path, option, f"exists and is {kind}", "give a file name")
    for item in inputs:
        if os.path.lexists(item) and os.path.realpath(item) == os.path.realpath(path):
            raise _problem(path, option, "is an input of this command", "give another file name")
    if info is not None and signature is not None and not _starts_with(path, signature):
        raise _problem(
            path,
            option,
            f"exists and is not {kind or 'a file of this kind'}; it is not replaced",
            "give a new file name, or remove the file first",
        )
    _probe(path.parent, path, option)
    return path


def output_directory(
    case_path: str | os.PathLike, out: str | os.PathLike | None, many: bool
) -> Path:
    """Where a case's results go: ``results/<stem>/``, ``OUT/`` or ``OUT/<stem>/`` for several.

    A case file whose name gives no directory name inside ``results/`` or ``OUT/`` (``...yaml``
    has the stem ``..``) is refused when its stem is used.
    """
    stem = Path(case_path).stem
    if out is not None and not many:
        return Path(out)
    if stem in ("", ".", "..") or os.sep in stem or (os.altsep and os.altsep in stem):
        raise CaseError(
            [
                Problem(
                    f"the file name gives the results directory name {stem!r}, which is not "
                    "a directory inside the results folder",
                    file=str(case_path),
                    hint="rename the case file" + ("" if many else ", or give --out"),
                )
            ]
        )
    if out is None:
        return Path("results") / stem
    return Path(out) / stem
