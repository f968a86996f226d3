"""One run of each bundled case, shared by the regression modules of this package.

The modules name the ``bundled`` xdist group, so under pytest-xdist they share a worker and
each case is solved once per test session rather than once per module. The runs go through
the public API (``riser.run``); test_api_summary.py shows that the command line gives the
same summary.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import riser_cli as riser


@cache
def bundled_api_run(path: Path) -> riser.RunResult:
    """``riser.run(path)`` (computed once; treat as read-only)."""
    return riser.run(path)


def bundled_run(path: Path):
    """The laid-out results of :func:`bundled_api_run` (what the report writers render)."""
    return bundled_api_run(path).laid_out
