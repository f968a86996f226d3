"""Report writers, one module per format, dispatched by name; no physics here.

Each writer module exports ``NAME`` and ``write(results, out, **options)``. :data:`WRITERS` is
the order they run in: figures before the report that links them, the summary last so that it
can list every file.
"""

from __future__ import annotations

from pathlib import Path
from types import ModuleType

from riser_cli.model.results import CaseResults
from riser_cli.reports import (
    csv_tables,
    markdown,
    plots,
    resolved_yaml,
    shear7_mds,
    summary_json,
    xlsx,
)
from riser_cli.reports.atomic import StagedDirectory

WRITERS: dict[str, ModuleType] = {
    module.NAME: module
    for module in (plots, csv_tables, shear7_mds, resolved_yaml, markdown, xlsx, summary_json)
}


def write_all(
    results: CaseResults,
    directory: Path,
    plots: bool = True,
    extra: dict[str, bytes] | None = None,
    keep: tuple[str, ...] = (),
    markers: tuple[str, ...] = ("summary.json",),
    **options,
) -> list[Path]:
    """Run every writer into ``directory`` as a whole (see :class:`StagedDirectory`): the
    directory then holds this run's files and nothing of an earlier run but the ``keep``
    entries. ``extra`` files (name -> bytes) are written first. Returns the files written.
    """
    with StagedDirectory(directory, markers=markers, keep=keep) as out:
        for name, data in (extra or {}).items():
            out.write_bytes(name, data)
        for writer in WRITERS.values():
            writer.write(results, out, plots=plots, **options)
    return list(out.written)
