"""How results are written (issue 14, "Paths and files").

- Control characters in any string that reaches a file are escaped: a newline in ``name:``
  cannot end the CSV provenance comment or forge the header, and
  ``pandas.read_csv(..., comment="#")`` reads every table.
- A results directory is replaced as a whole: a run killed at any point while writing leaves
  the previous run complete and untouched (or, once swapped in, the new one), never a mix;
  files of an earlier run that this run does not write are gone.
- Files and directories get the permissions the umask allows, not a private 0600.
"""

from __future__ import annotations

import csv
import io
import json
import os
import stat
from pathlib import Path

import pandas as pd
import pytest
from openpyxl import load_workbook

from riser_cli.case import CaseError
from riser_cli.pipeline import run_case, write_results
from riser_cli.reports import atomic
from tests.reliability.helpers import REPRO, invoke, leftovers, snapshot

HOSTILE = "repro\\nvariable,value\\n# forged,1\\r\\x1b[31mred\\x00\\u2028end | x"
NAME = "repro\nvariable,value\n# forged,1\r\x1b[31mred\x00\u2028end | x"


def _hostile_case(tmp_path: Path) -> Path:
    text = REPRO.replace("name: repro", f'name: "{HOSTILE}"')
    text = text.replace("{name: joints,", '{name: "joints\\n#,1",')
    path = tmp_path / "hostile.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def test_control_characters_cannot_forge_a_csv_header(tmp_path):
    out = tmp_path / "r"
    result = invoke("run", _hostile_case(tmp_path), "--out", out, "--no-plots")
    assert result.code == 0, result.stderr
    tables = sorted(out.glob("*.csv"))
    assert tables
    for path in tables:
        text = path.read_text(encoding="utf-8")
        lines = text.split("\n")
        assert lines[0].startswith("# ") and lines[-1] == ""
        assert not any(ch in text for ch in "\r\x1b\x00\u2028"), path.name
        rows = list(csv.reader(io.StringIO("\n".join(lines[1:]))))
        header, body = rows[0], rows[1 : -0 or None]
        assert "variable" not in header and all(not h.startswith("#") for h in header)
        assert all("\n" not in cell for row in body for cell in row)  # one row per line
        frame = pd.read_csv(path, comment="#")
        assert list(frame.columns) == header and len(frame) == len(rows) - 1, path.name
    sections = pd.read_csv(out / "properties_sections.csv", comment="#")
    assert sections["section"].tolist() == ["joints\\n#,1"]
    # the name itself is kept exactly where a format can hold it
    assert json.loads((out / "summary.json").read_text())["case"] == NAME
    first = (out / "report.md").read_text(encoding="utf-8").split("\n")[0]
    assert first.startswith("# repro\\nvariable") and "\x1b" not in first


def test_control_characters_in_the_workbook_and_on_the_terminal(tmp_path):
    out = tmp_path / "r"
    case = _hostile_case(tmp_path)
    result = invoke("run", case, "--out", out, "--no-plots")
    assert "\x1b" not in result.stderr and "\x00" not in result.stderr
    exported = invoke("export", out, "--xlsx", tmp_path / "r.xlsx")
    assert exported.code == 0, exported.stderr
    book = load_workbook(tmp_path / "r.xlsx")
    values = [c.value for ws in book for row in ws.iter_rows() for c in row]
    assert any(isinstance(v, str) and "red" in v for v in values)
    assert not any(isinstance(v, str) and ("\x1b" in v or "\x00" in v) for v in values)


# --------------------------------------------------------------------------- whole directories

TWO = REPRO.replace(
    "  properties: {elements: 50}\n", "  properties: {elements: 50}\n  static: {elements: 50}\n"
)


def test_stale_files_of_an_earlier_run_vanish(tmp_path):
    case = tmp_path / "two.yaml"
    case.write_text(TWO)
    out = tmp_path / "r"
    assert invoke("run", case, "--out", out, "--no-plots").code == 0
    assert (out / "static.csv").exists()
    (out / "notes.txt").write_text("an engineer's note in a results directory\n")
    second = invoke("run", case, "--out", out, "--no-plots", "--only", "properties")
    assert second.code == 0, second.stderr
    listed = json.loads((out / "summary.json").read_text())["files"]
    assert sorted(os.listdir(out)) == sorted(listed)
    assert not (out / "static.csv").exists() and not leftovers(tmp_path)
    assert invoke("export", out, "--xlsx", tmp_path / "r.xlsx").code == 0
    sheets = load_workbook(tmp_path / "r.xlsx").sheetnames
    assert not any(name.startswith("static") for name in sheets)


def test_export_reads_only_the_tables_of_the_run(tmp_path):
    """A CSV dropped into a results directory by hand is not the run's: summary.json lists the
    run's files and the workbook holds those."""
    out = tmp_path / "r"
    (tmp_path / "c.yaml").write_text(REPRO)
    assert invoke("run", tmp_path / "c.yaml", "--out", out, "--no-plots").code == 0
    (out / "static.csv").write_text("# old\nx\n1\n")
    assert invoke("export", out, "--xlsx", tmp_path / "r.xlsx").code == 0
    assert "static" not in load_workbook(tmp_path / "r.xlsx").sheetnames


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    """The results of the case with two analyses, and those of the properties alone."""
    tmp = tmp_path_factory.mktemp("runs")
    case = tmp / "two.yaml"
    case.write_text(TWO)
    return run_case(case), run_case(case, only=["properties"])


def _killed_write(directory: Path, results, kill) -> int:
    """Write ``results`` in a forked child that ``kill`` ends with ``os._exit`` (no clean-up
    of any kind, as kill -9); returns the child's exit status."""
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        try:
            kill()
            write_results(results, directory, plots=False)
        finally:
            os._exit(0)
    _, status = os.waitpid(pid, 0)
    return os.waitstatus_to_exitcode(status)


def _die_at(n: int):
    seen = []

    def hook(_name: str) -> None:
        seen.append(_name)
        if len(seen) > n:
            os._exit(9)

    return hook


def test_a_run_killed_while_writing_leaves_the_old_run_whole(tmp_path, two_runs):
    """Killed before each file in turn: the directory is the old run, byte for byte; the next
    run clears what the killed one left and writes the new run whole."""
    old, new = two_runs
    out = tmp_path / "r"
    write_results(old, out, plots=False)
    before = snapshot(out)
    count = len(write_results(new, tmp_path / "scratch", plots=False))
    for n in range(count + 1):  # the last: every file written, killed before the swap

        def kill(n=n):
            atomic.BEFORE_WRITE = _die_at(n)
            if n == count:
                _kill_on(atomic, "_exchange")

        assert _killed_write(out, new, kill) == 9
        assert snapshot(out) == before, f"killed before file {n + 1}"
        if n:
            assert leftovers(tmp_path), "the killed run's staging directory is left"
    write_results(new, out, plots=False)
    assert not leftovers(tmp_path)
    assert sorted(os.listdir(out)) == sorted(
        json.loads((out / "summary.json").read_text())["files"]
    )


def _kill_on(module, name: str, after: int = 0):
    """Patch ``module.name`` so that its call number ``after`` + 1 kills the process."""
    original = getattr(module, name)
    calls = []

    def patched(*args, **kwargs):
        calls.append(args)
        if len(calls) > after:
            os._exit(9)
        return original(*args, **kwargs)

    setattr(module, name, patched)


@pytest.mark.parametrize("where", ["after the swap", "between the two renames"])
def test_a_run_killed_while_swapping_leaves_one_whole_run(tmp_path, two_runs, where):
    """Killed after the new run is swapped in (old one not yet removed), or, where renameat2
    is missing, between moving the old run aside and moving the new one in: the next reader
    (a run, an export, an output check) finds the new run whole and nothing else."""
    old, new = two_runs
    out = tmp_path / "r"
    write_results(old, out, plots=False)

    def kill():
        if where == "after the swap":
            _kill_on(atomic.shutil, "rmtree")
        else:
            atomic._exchange = lambda _a, _b: False
            _kill_on(atomic.os, "rename", after=1)

    assert _killed_write(out, new, kill) == 9
    assert leftovers(tmp_path)
    assert invoke("export", out, "--xlsx", tmp_path / "r.xlsx").code == 0
    assert not leftovers(tmp_path)
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary["analyses"]) == {"properties"}
    assert sorted(os.listdir(out)) == sorted(summary["files"])


def test_a_failed_write_keeps_the_old_run(tmp_path, two_runs, monkeypatch):
    old, new = two_runs
    out = tmp_path / "r"
    write_results(old, out, plots=False)
    before = snapshot(out)

    def full(name):
        if name == "summary.json":
            raise OSError(28, "No space left on device")

    monkeypatch.setattr(atomic, "BEFORE_WRITE", full)
    with pytest.raises(CaseError, match="No space left on device"):
        write_results(new, out, plots=False)
    assert snapshot(out) == before and not leftovers(tmp_path)


# --------------------------------------------------------------------------- permissions


@pytest.mark.parametrize("umask", [0o002, 0o022, 0o077])
def test_result_files_respect_the_umask(tmp_path, umask):
    case = tmp_path / "c.yaml"
    case.write_text(REPRO)
    previous = os.umask(umask)
    try:
        assert invoke("run", case, "--out", tmp_path / "r", "--no-plots").code == 0
        assert invoke("export", tmp_path / "r", "--xlsx", tmp_path / "r.xlsx").code == 0
        assert invoke("check", case, "--update", "--out", tmp_path / "r").code == 0
    finally:
        os.umask(previous)
    files = [*(tmp_path / "r").iterdir(), tmp_path / "r.xlsx"]
    files.append(tmp_path / "expected" / "c" / "summary.json")
    for path in files:
        assert stat.S_IMODE(path.stat().st_mode) == 0o666 & ~umask, path.name
    assert stat.S_IMODE((tmp_path / "r").stat().st_mode) == 0o777 & ~umask
