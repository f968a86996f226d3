"""Shared pieces of the hostile-input tests: the issue's small base case and the checks.

Every refusal is checked the way a user sees it: exit code 2, an ``error:`` line naming the
YAML path (or the file), no traceback, well under 2 s, and no result directory.
"""

from __future__ import annotations

import time
from pathlib import Path

import yaml
from typer.testing import CliRunner

from riser_cli.cli.app import app

#: The base case of the audit's reproducers (issue 14), each test changes one thing.
REPRO = """\
name: repro
environment: {water_depth: 520 ft, water_density: 1025}
riser:
  top_tension: 850 kN
  top: {connection: pinned}
  bottom: {connection: pinned}
  sections:
    - {name: joints, length: 520 ft, outer_diameter: 16 in, inner_diameter: 14.75 in, mass_per_length: 256}
analyses:
  properties: {elements: 50}
"""

#: Longest a refusal may take [s] (the issue asks for under 2 s; in-process it is ~0.1 s).
MAX_SECONDS = 2.0

runner = CliRunner()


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
        assert result.exit_code == 2, (command, result.output)
        assert "Traceback" not in result.output, result.output
        assert "internal error" not in result.output, result.output
        assert seconds < MAX_SECONDS, f"{command} took {seconds:.2f} s"
        assert not out_dir.exists(), "no result files may be written for bad input"
        errors = [line for line in result.stderr.splitlines() if line.startswith("error:")]
        hits = [line for line in errors if where in line and all(w in line for w in words)]
        assert hits, f"no error line with {where!r} and {words} in:\n{result.stderr}"
        texts.append("\n".join(errors))
    return "\n".join(texts)
