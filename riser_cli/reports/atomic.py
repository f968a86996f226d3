"""Atomic output: every result file is written whole or not at all, and a results directory is
replaced as a whole.

Two writers:

- :class:`OutputDirectory` writes each file to a temporary name beside it, then renames it
  (POSIX ``rename`` replaces the target in one step): a reader sees the old file or the new one,
  never half of one. For single files (a workbook, a baseline).
- :class:`StagedDirectory` writes a whole run into a fresh hidden sibling directory
  (``.<name>.riser-new-<pid>-<random>``) and, once every file is written and flushed, swaps it
  with the results directory: ``renameat2(RENAME_EXCHANGE)`` on Linux (one step), else two
  renames (the old directory moved aside to ``.<name>.riser-old-...``, the new one moved in).
  The old directory is then removed, stale files of an earlier run included. A run killed at
  any moment leaves the old complete directory or the new complete one; what it leaves beside
  them (a half-written staging directory, or both directories between the two renames) is put
  right by :func:`recover_directory`, which every staged write and every output check calls.

Files and directories are created with the permissions the umask allows (0666 and 0777 masked),
as ``open`` would, not the private 0600 / 0700 of :mod:`tempfile`.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import re
import shutil
import tempfile
from pathlib import Path

#: Marker of the hidden sibling directories of a staged write.
_STAGE = ".riser-new-"
_OLD = ".riser-old-"
_STAGE_PATTERN = re.compile(r"^\.(?P<name>.+)\.riser-(?P<kind>new|old)-(?P<pid>\d+)-(?P<tag>\w+)$")


class UnsafeOutput(Exception):
    """A results directory that cannot be replaced without losing files that are not results."""


# --------------------------------------------------------------------------- permissions


def current_umask() -> int:
    """The process umask (read from ``/proc`` where possible: setting it is not thread-safe)."""
    try:
        with open("/proc/self/status", encoding="ascii") as handle:
            for line in handle:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _chmod_default(path: str | os.PathLike, directory: bool = False) -> None:
    """Give ``path`` the mode ``open``/``mkdir`` would have given it under the umask."""
    os.chmod(path, (0o777 if directory else 0o666) & ~current_umask())


# --------------------------------------------------------------------------- single files


class OutputDirectory:
    """A directory whose files are each written to a temporary name, then renamed.

    An interrupted write never leaves a half-written file; it may leave the previous complete
    file in place.
    """

    def __init__(self, path: Path):
        self.path = Path(path)
        self.written: list[Path] = []

    def _ensure(self) -> None:
        self.path.mkdir(parents=True, exist_ok=True)

    def _folder(self) -> Path:
        """Where the files are written now (the staging directory of a staged write)."""
        return self.path

    def write_bytes(self, name: str, data: bytes) -> Path:
        """Write ``data`` to ``name`` atomically; returns its final path."""
        self._ensure()
        folder = self._folder()
        handle, temp = tempfile.mkstemp(dir=folder, prefix=f".{name}.", suffix=".tmp")
        try:
            with os.fdopen(handle, "wb") as stream:
                stream.write(data)
                stream.flush()
                os.fsync(stream.fileno())
            _chmod_default(temp)
            os.replace(temp, folder / name)
        except BaseException:
            if os.path.exists(temp):
                os.unlink(temp)
            raise
        target = self.path / name
        if target not in self.written:
            self.written.append(target)
        return target

    def write_text(self, name: str, text: str) -> Path:
        """Write UTF-8 ``text`` to ``name`` atomically."""
        return self.write_bytes(name, text.encode("utf-8"))


def write_atomic(path: Path, data: bytes) -> Path:
    """Write one file atomically (for files outside a results directory, e.g. baselines)."""
    return OutputDirectory(Path(path).parent).write_bytes(Path(path).name, data)


# --------------------------------------------------------------------------- whole directories


def is_replaceable(path: Path, markers: tuple[str, ...]) -> bool:
    """True when ``path`` is absent, an empty directory, or holds one of the ``markers`` files
    (a results directory written before): replacing it loses nothing that is not results."""
    if not os.path.lexists(path):
        return True
    if not path.is_dir():
        return False
    names = set(os.listdir(path))
    return not names or any(marker in names for marker in markers)


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:
        return True  # exists, owned by someone else
    return True


def recover_directory(target: Path) -> None:
    """Put right what a killed staged write left beside ``target``.

    Killed between the two renames of a swap (no ``target``, its old and complete new
    directories beside it): the new one is moved in. Otherwise the leftovers of writers that
    are no longer running are removed: half-written staging directories and old directories
    whose removal was cut short. Leftovers of a writer still running are left alone.
    """
    target = Path(target)
    parent = target.parent
    try:
        names = os.listdir(parent)
    except OSError:
        return
    leftovers = []
    for entry in names:
        match = _STAGE_PATTERN.match(entry)
        if match and match["name"] == target.name and not _alive(int(match["pid"])):
            leftovers.append((match["kind"], f"{match['pid']}-{match['tag']}", parent / entry))
    if not os.path.lexists(target):
        for kind, token, path in leftovers:
            if kind != "old":
                continue
            twin = parent / f".{target.name}{_STAGE}{token}"
            # cut between the two renames of a swap: the new run is complete, move it in; with
            # no new run beside it, the old one is the last complete run
            os.rename(twin if twin.is_dir() else path, target)
            break
    for _kind, _token, path in leftovers:
        if os.path.lexists(path):
            shutil.rmtree(path, ignore_errors=True)


_RENAME_EXCHANGE = 2
_AT_FDCWD = -100


def _exchange(a: Path, b: Path) -> bool:
    """Swap two directories in one step (Linux ``renameat2``); False where unsupported."""
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or None, use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError):
        return False
    renameat2.argtypes = [
        ctypes.c_int,
        ctypes.c_char_p,
        ctypes.c_int,
        ctypes.c_char_p,
        ctypes.c_uint,
    ]
    renameat2.restype = ctypes.c_int
    result = renameat2(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE)
    return result == 0


def _link_tree(source: Path, target: Path) -> None:
    """Hard-link (copy where links are refused) the file tree ``source`` to ``target``."""
    if source.is_dir() and not source.is_symlink():
        target.mkdir(exist_ok=True)
        for child in source.iterdir():
            _link_tree(child, target / child.name)
        return
    try:
        os.link(source, target, follow_symlinks=False)
    except OSError:
        shutil.copy2(source, target, follow_symlinks=False)


def _fsync_directory(path: Path) -> None:
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


#: Test hook: called with the file name before each file of a staged write (a test makes it
#: kill the process mid-write).
BEFORE_WRITE = None


class StagedDirectory(OutputDirectory):
    """A results directory written as a whole: files go to a hidden sibling directory, which
    :meth:`commit` swaps in (see the module docstring).

    Parameters
    ----------
    path : Path
        The results directory.
    markers : tuple of str
        File names that mark a directory as one this writer may replace (``summary.json``);
        any other non-empty directory is refused with :class:`UnsafeOutput`.
    keep : tuple of str
        Entries of the old directory carried over into the new one (hard-linked), e.g. the
        store of a batch, which lives in the results directory.
    """

    def __init__(self, path: Path, markers: tuple[str, ...] = ("summary.json",), keep=()):
        super().__init__(path)
        self.markers = tuple(markers)
        self.keep = tuple(keep)
        self.stage: Path | None = None

    def _ensure(self) -> None:
        if self.stage is not None:
            return
        if os.path.islink(self.path) and self.path.is_dir():
            self.path = Path(os.path.realpath(self.path))  # replace what the link points to
        if not is_replaceable(self.path, self.markers):
            raise UnsafeOutput(
                f"{self.path} exists and is not a results directory; it is not replaced"
            )
        self.path.parent.mkdir(parents=True, exist_ok=True)
        recover_directory(self.path)
        stage = tempfile.mkdtemp(
            dir=self.path.parent, prefix=f".{self.path.name}{_STAGE}{os.getpid()}-"
        )
        _chmod_default(stage, directory=True)
        self.stage = Path(stage)

    def _folder(self) -> Path:
        return self.stage  # type: ignore[return-value]

    def write_bytes(self, name: str, data: bytes) -> Path:
        """Write ``data`` to ``name`` in the staging directory; returns its final path."""
        if BEFORE_WRITE is not None:
            BEFORE_WRITE(name)
        return super().write_bytes(name, data)

    def __enter__(self) -> StagedDirectory:
        return self

    def __exit__(self, exc_type, *_exc) -> None:
        if exc_type is None:
            self.commit()
        else:
            self.abort()

    def abort(self) -> None:
        """Drop the staging directory; the results directory stays as it was."""
        if self.stage is not None:
            shutil.rmtree(self.stage, ignore_errors=True)
            self.stage = None

    def commit(self) -> list[Path]:
        """Swap the staged run in and remove the old one; returns the files written."""
        self._ensure()  # a run that wrote nothing still replaces the directory
        stage = self.stage
        assert stage is not None
        target = self.path
        if target.is_dir():
            for name in self.keep:
                if os.path.lexists(target / name):
                    _link_tree(target / name, stage / name)
        _fsync_directory(stage)
        token = stage.name.rsplit(_STAGE, 1)[1]
        old = target.parent / f".{target.name}{_OLD}{token}"
        if not os.path.lexists(target):
            os.rename(stage, target)
        elif _exchange(stage, target):
            os.rename(stage, old)  # ``stage`` now names the old run
        else:
            os.rename(target, old)
            os.rename(stage, target)
        _fsync_directory(target.parent)
        self.stage = None
        if os.path.lexists(old):
            shutil.rmtree(old, ignore_errors=True)
        return list(self.written)
