"""Shared pieces of the hostile-input tests: the issue's small base case and the checks.

Every refusal is checked the way a user sees it: exit code 2, an ``error:`` line naming the
YAML path (or the file), no traceback, well under 2 s, and no result directory.
"""

from __future__ import annotations

import time
from pathlib import Path

import yaml

from riser_cli.cli.app import app
from tests.reliability.helpers import REPRO, Outcome, runner

#: Longest a refusal may take [s] (the issue asks for under 2 s; in-process it is ~0.1 s).
MAX_SECONDS = 2.0


def repro() -> dict:
    """The base case as a dict."""
    return yaml.safe_load(REPRO)


def write(tmp_path: Path, case: dict | str, name: str = "case.yaml") -> Path:
    """Write a case (dict or text) into ``tmp_path``."""
    path = tmp_path / name
    text = case if isinstance(case, str) else yaml.safe_dump(case, sort_keys=False)
    path.write_text(text, encoding="utf-8")
    return path


def invoke(args: list[str], env: dict | None = None):
    """Run the CLI in this process; return (result, seconds)."""
    start = time.perf_counter()
    result = runner.invoke(app, args, env=env)
    return result, time.perf_counter() - start


def refused(
    case_path: Path | str,
    where: str,
    *words: str,
    commands: tuple[str, ...] = ("validate", "run"),
    extra: tuple[str, ...] = (),
    env: dict | None = None,
) -> str:
    """Assert that every command refuses the case cleanly; return the error lines.

    ``where`` (the YAML path, or the file name for problems of the file) and every one of
    ``words`` must be in one ``error:`` line.
    """
    case_path = Path(case_path)
    out_dir = Path(str(case_path) + ".results")
    texts = []
    for command in commands:
        args = [command, str(case_path)]
        if command in ("run", "batch"):
            args += ["--out", str(out_dir), *extra]
        result, seconds = invoke(args, env)
        outcome = Outcome(result.exit_code, result.stdout, result.stderr, seconds)
        outcome.refused(where, *words, seconds=MAX_SECONDS)
        assert not out_dir.exists(), "no result files may be written for bad input"
        errors = [line for line in result.stderr.splitlines() if line.startswith("error:")]
        texts.append("\n".join(errors))
    return "\n".join(texts)
