"""Helpers of the hostile-input and fault tests (issue 14): the issue's small base case, and a
command-line runner that checks what every refusal must look like."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

from typer.testing import CliRunner

# The command line imports the case layer, the pipeline and the batch engine only when a
# command needs them (a fast start); imported here, so that the timed refusals measure the
# refusal and not the first import in this process.
import riser_cli.batch  # noqa: F401
import riser_cli.pipeline  # noqa: F401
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

#: A batch of three variants of a small riser (runs in a fraction of a second).
BATCH = """\
name: three tensions
environment: {water_depth: 100}
riser:
  top_tension: 500000
  sections:
    - {name: pipe, length: 100, outer_diameter: 0.5, inner_diameter: 0.45, mass_per_length: 250}
analyses:
  properties: {elements: 10}
batch:
  matrix:
    riser.top_tension: [400000, 500000, 600000]
"""

runner = CliRunner()


@dataclass
class Outcome:
    """What a command did: exit code, stdout, stderr and wall time [s]."""

    code: int
    stdout: str
    stderr: str
    seconds: float

    def refused(self, *fragments: str, seconds: float = 2.0) -> Outcome:
        """Assert a clean refusal: exit 2, an ``error:`` line holding every fragment, no
        traceback, no internal error, in under ``seconds``."""
        assert self.code == 2, (self.code, self.stdout, self.stderr)
        lines = [line for line in self.stderr.splitlines() if line.startswith("error:")]
        assert any(all(f in line for f in fragments) for line in lines), (fragments, self.stderr)
        for text in (self.stdout, self.stderr):
            assert "Traceback" not in text and "internal error" not in text, text
        assert self.seconds < seconds, f"took {self.seconds:.2f} s"
        return self


def invoke(*args) -> Outcome:
    """Run ``riser ARGS`` in this process."""
    start = time.perf_counter()
    result = runner.invoke(app, [str(a) for a in args])
    seconds = time.perf_counter() - start
    return Outcome(result.exit_code, result.stdout, result.stderr, seconds)


def snapshot(directory: Path) -> dict[str, bytes]:
    """Every file below ``directory`` (relative name -> content), hidden ones included."""
    return {
        str(p.relative_to(directory)): p.read_bytes()
        for p in sorted(Path(directory).rglob("*"))
        if p.is_file()
    }


def leftovers(directory: Path) -> list[str]:
    """Staging, old or probe directories of riser left in ``directory``."""
    return sorted(p.name for p in Path(directory).iterdir() if ".riser-" in p.name)
