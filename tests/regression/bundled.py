"""One run of each bundled case, shared by the regression modules of this package.

Both modules name the ``bundled`` xdist group, so under pytest-xdist they share a worker and
each case is solved once per test session rather than once per module.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

from riser_cli.pipeline import run_case


@cache
def bundled_run(path: Path):
    """The results of ``run_case(path)`` (computed once; treat as read-only)."""
    return run_case(path)
