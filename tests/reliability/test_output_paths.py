"""Bad output paths are refused before anything is solved (issue 14, "Paths and files").

Every unusable ``--out`` of ``riser run``, ``riser check`` and ``riser batch``, every unusable
``riser export --xlsx`` and ``riser report --out``: exit 2 in well under 2 s, one error line
naming the path and the option, no traceback, nothing solved, nothing written. Results stay
inside the directory asked for and never replace an input.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from tests.conftest import ROOT
from tests.reliability.helpers import REPRO, invoke, leftovers, snapshot

ROOT_USER = hasattr(os, "geteuid") and os.geteuid() == 0


@pytest.fixture
def no_solving(monkeypatch):
    """Make any solve fail the test: the path must be refused before the analysis runs."""

    def boom(*_args, **_kwargs):
        raise AssertionError("the case was solved before its output path was checked")

    for target in ("riser_cli.cli.run.run_loaded", "riser_cli.cli.check.run_loaded"):
        monkeypatch.setattr(target, boom)


def _bad_paths(tmp_path: Path) -> dict[str, tuple[Path, str]]:
    """Name -> (path, a fragment of its refusal)."""
    afile = tmp_path / "afile.txt"
    afile.write_text("not a directory\n")
    (tmp_path / "loop_a").symlink_to(tmp_path / "loop_b")
    (tmp_path / "loop_b").symlink_to(tmp_path / "loop_a")
    (tmp_path / "dangling").symlink_to(tmp_path / "nowhere" / "at-all")
    other = tmp_path / "notes"
    other.mkdir()
    (other / "thesis.tex").write_text("months of work\n")
    return {
        "existing file": (afile, "not a directory"),
        "/proc": (Path("/proc"), "holds other files"),
        "inside /proc": (Path("/proc/riser-results"), "cannot write in /proc"),
        "/dev/null": (Path("/dev/null"), "not a directory"),
        "symlink loop": (tmp_path / "loop_a", "symbolic link loop"),
        "dangling symlink": (tmp_path / "dangling", "symbolic link to nothing"),
        "path through a file": (afile / "results", "is a file, not a directory"),
        "directory of other files": (other, "holds other files"),
    }


BAD = [
    "existing file",
    "/proc",
    "inside /proc",
    "/dev/null",
    "symlink loop",
    "dangling symlink",
    "path through a file",
    "directory of other files",
]


@pytest.mark.parametrize("name", BAD)
@pytest.mark.parametrize("command", ["run", "check"])
def test_bad_out_is_refused_before_solving(command, name, repro, tmp_path, no_solving):
    path, fragment = _bad_paths(tmp_path)[name]
    before = snapshot(tmp_path)
    extra = ["--update"] if command == "check" else []
    invoke(command, repro, "--out", path, *extra).refused(str(path), "--out", fragment)
    assert snapshot(tmp_path) == before
    assert not leftovers(tmp_path) and not (tmp_path / "expected").exists()


@pytest.mark.parametrize("name", BAD)
def test_bad_batch_out_is_refused_before_the_store(name, batch_case, tmp_path):
    path, fragment = _bad_paths(tmp_path)[name]
    before = snapshot(tmp_path)
    invoke("batch", batch_case, "--out", path).refused(str(path), "--out", fragment)
    assert snapshot(tmp_path) == before and not leftovers(tmp_path)


@pytest.mark.skipif(ROOT_USER, reason="root writes into read-only directories")
@pytest.mark.parametrize("inside", [False, True])
def test_read_only_directory(repro, tmp_path, no_solving, inside):
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o555)
    try:
        target = locked / "results" if inside else locked
        invoke("run", repro, "--out", target).refused(str(target), "--out", "cannot write")
        assert list(locked.iterdir()) == []
    finally:
        locked.chmod(0o755)


_AS_NOBODY = """
import json, sys
from tests.reliability.helpers import invoke
found = []
for target in sys.argv[2:]:
    r = invoke("run", sys.argv[1], "--out", target)
    found.append([r.code, r.stderr, r.seconds])
print(json.dumps(found))
"""


@pytest.mark.skipif(
    not ROOT_USER or shutil.which("setpriv") is None, reason="needs root and setpriv"
)
def test_read_only_directory_for_another_user():
    """As root, the read-only directories are tried by the user ``nobody``: an existing one,
    whose parent ``nobody`` cannot write either, and a new one inside it."""
    base = Path(tempfile.mkdtemp(prefix="riser-ro-"))
    try:
        base.chmod(0o755)
        (base / "repro.yaml").write_text(REPRO)
        locked = base / "locked"
        locked.mkdir(mode=0o555)
        locked.chmod(0o555)
        targets = [locked, locked / "results"]
        command = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"]
        command += [sys.executable, "-c", _AS_NOBODY, str(base / "repro.yaml")]
        env = {**os.environ, "PYTHONPATH": str(ROOT), "MPLCONFIGDIR": str(base / "mpl")}
        done = subprocess.run(
            command + [str(t) for t in targets],
            capture_output=True,
            text=True,
            cwd=ROOT,
            env=env,
            timeout=60,
            check=False,
        )
        assert done.returncode == 0, done.stderr
        # the results are staged beside the directory: its parent must be writable too
        where = [base, locked]
        found = json.loads(done.stdout)
        for target, folder, (code, stderr, seconds) in zip(targets, where, found, strict=True):
            assert code == 2 and "Traceback" not in stderr, stderr
            assert f"error: {target}: --out: cannot write in {folder}: " in stderr, stderr
            assert seconds < 2.0
        assert list(locked.iterdir()) == []
    finally:
        shutil.rmtree(base, ignore_errors=True)


def test_new_nested_and_empty_directories_are_fine(repro, tmp_path):
    empty = tmp_path / "empty"
    empty.mkdir()
    for target in (tmp_path / "a" / "b" / "c", empty):
        result = invoke("run", repro, "--out", target, "--no-plots")
        assert result.code == 0, result.stderr
        assert (target / "summary.json").is_file()
    assert not leftovers(tmp_path) and not leftovers(tmp_path / "a" / "b")


def test_case_named_dotdot_yaml_stays_inside_results(tmp_path, monkeypatch, no_solving):
    """``...yaml`` has the stem ``..``: results/../ is the working directory itself."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "...yaml").write_text(REPRO)
    (tmp_path / "ok.yaml").write_text(REPRO)
    before = snapshot(tmp_path)
    invoke("run", "...yaml").refused("...yaml", "results directory name '..'", "rename")
    invoke("run", "ok.yaml", "...yaml", "--out", "many").refused("...yaml", "'..'")
    invoke("check", "...yaml", "--update").refused("...yaml", "'..'")
    invoke("batch", "...yaml").refused("...yaml", "'..'")
    assert snapshot(tmp_path) == before and not (tmp_path / "results").exists()


def test_dotdot_yaml_with_its_own_out_is_written_there(tmp_path):
    (tmp_path / "...yaml").write_text(REPRO)
    result = invoke("run", tmp_path / "...yaml", "--out", tmp_path / "mine", "--no-plots")
    assert result.code == 0, result.stderr
    assert (tmp_path / "mine" / "summary.json").is_file()


def test_case_named_summary_json_is_never_overwritten(tmp_path, no_solving):
    own = tmp_path / "own"
    own.mkdir()
    case = own / "summary.json"
    case.write_text(REPRO)
    invoke("run", case, "--out", own).refused(str(own), "--out", "input file", str(case))
    assert case.read_text() == REPRO and sorted(os.listdir(own)) == ["summary.json"]


@pytest.mark.parametrize("where", ["case directory", "its parent"])
def test_out_holding_the_case_is_refused(repro, tmp_path, no_solving, where):
    """Replacing a directory that holds the case (or its RAO files) would delete them."""
    target = repro.parent if where == "case directory" else repro.parent.parent
    invoke("run", repro, "--out", target).refused(str(target), "--out")
    assert repro.read_text() == REPRO


def test_out_holding_an_old_run_and_the_case_is_refused(repro, tmp_path, no_solving):
    """A results directory (summary.json in it) that also holds the case is still refused."""
    (tmp_path / "summary.json").write_text("{}")
    invoke("run", repro, "--out", tmp_path).refused("input file", str(repro))
    assert repro.read_text() == REPRO


# --------------------------------------------------------------------------- riser export


@pytest.fixture(scope="module")
def results(tmp_path_factory) -> Path:
    """One results directory of the base case (no plots)."""
    tmp = tmp_path_factory.mktemp("export")
    (tmp / "repro.yaml").write_text(REPRO)
    result = invoke("run", tmp / "repro.yaml", "--out", tmp / "r", "--no-plots")
    assert result.code == 0, result.stderr
    return tmp / "r"


@pytest.mark.parametrize(
    "name", ["/dev/null", "inside /proc", "symlink loop", "path through a file", "dangling symlink"]
)
def test_bad_xlsx_target_is_refused(results, tmp_path, name):
    path, fragment = _bad_paths(tmp_path)[name]
    fragment = "not a regular file" if name == "/dev/null" else fragment
    before = snapshot(tmp_path)
    invoke("export", results, "--xlsx", path).refused(str(path), "--xlsx", fragment)
    assert snapshot(tmp_path) == before and not leftovers(tmp_path)


def test_xlsx_refuses_a_directory_an_input_and_a_file_of_another_kind(results, tmp_path):
    case = tmp_path / "repro.yaml"
    case.write_text(REPRO)
    invoke("export", results, "--xlsx", tmp_path).refused(str(tmp_path), "is a directory")
    invoke("export", results, "--xlsx", case).refused(str(case), "not an xlsx workbook")
    assert case.read_text() == REPRO
    inputs = [results / "summary.json", results / "properties.csv"]
    before = snapshot(results)
    for item in inputs:
        invoke("export", results, "--xlsx", item).refused(str(item), "is an input")
    assert snapshot(results) == before


def test_xlsx_replaces_an_earlier_workbook(results, tmp_path):
    target = tmp_path / "book.xlsx"
    for _ in range(2):
        result = invoke("export", results, "--xlsx", target)
        assert result.code == 0, result.stderr
    assert target.read_bytes()[:4] == b"PK\x03\x04" and not leftovers(tmp_path)


# --------------------------------------------------------------------------- riser report


@pytest.mark.parametrize(
    "name",
    [
        "existing file",
        "/proc",
        "/dev/null",
        "symlink loop",
        "path through a file",
        "directory of other files",
    ],
)
def test_bad_report_out_is_refused(results, tmp_path, name):
    path, fragment = _bad_paths(tmp_path)[name]
    before = snapshot(tmp_path)
    invoke("report", results, results, "--out", path).refused(str(path), "--out", fragment)
    assert snapshot(tmp_path) == before and not leftovers(tmp_path)


def test_report_never_replaces_a_results_directory_it_reads(results, tmp_path):
    copy = tmp_path / "r"
    shutil.copytree(results, copy)
    before = snapshot(copy)
    invoke("report", copy, results, "--out", copy).refused(str(copy), "--out")
    assert snapshot(copy) == before


def test_report_replaces_its_own_comparison(results, tmp_path):
    target = tmp_path / "cmp"
    for _ in range(2):
        result = invoke("report", results, results, "--out", target)
        assert result.code == 0, result.stderr
    assert sorted(os.listdir(target)) == ["comparison.csv", "comparison.md"]
