"""``summary.json``: key figures of every analysis (the file design-case regression compares)."""

from __future__ import annotations

import json
import math

from riser_cli.model.results import CaseResults
from riser_cli.reports.atomic import OutputDirectory

NAME = "summary_json"


def _clean(value):
    """JSON-safe copy: NaN and infinities become null, numpy scalars plain numbers."""
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_clean(v) for v in value]
    if hasattr(value, "item") and not isinstance(value, str):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def summary_dict(results: CaseResults, files: list[str] | None = None) -> dict:
    """The summary as a dict (layout of ``docs/results.md``)."""
    return _clean(
        {
            "case": results.case_name,
            "riser_cli_version": results.version,
            "case_hash": results.case_hash,
            "case_file": results.source,
            "created": results.created,
            "analyses": {o.name: o.summary for o in results.outputs},
            **({"checks": results.checks} if results.checks else {}),
            "wall_time_s": {o.name: o.wall_time_s for o in results.outputs},
            "warnings": [
                {"code": w.code, "source": w.source, "message": w.message, "reason": w.reason}
                for w in results.all_warnings()
            ],
            "files": sorted(files or []),
        }
    )


def summary_text(results: CaseResults, files: list[str] | None = None) -> str:
    """Pretty-printed JSON text."""
    return json.dumps(summary_dict(results, files), indent=2, allow_nan=False) + "\n"


def write(results: CaseResults, out: OutputDirectory, **_options) -> None:
    """Write ``summary.json`` (listing every file of the run, itself included)."""
    files = [p.name for p in out.written] + ["summary.json"]
    out.write_text("summary.json", summary_text(results, files))
