"""One adapter module per analysis: run its solver and lay out tables, summary and report.

Each module exports ``NAME``, ``TITLE`` and ``run(case, settings) -> AnalysisOutput``.
:data:`ANALYSES` lists them in the order they run when a case asks for several.
"""

from __future__ import annotations

from types import ModuleType

from riser_cli.pipeline.analyses import (
    frequency_domain,
    lumped_mass,
    natural_frequency,
    operability,
    properties,
    static,
    time_domain,
)

ANALYSES: dict[str, ModuleType] = {
    module.NAME: module
    for module in (
        properties,
        natural_frequency,
        static,
        frequency_domain,
        time_domain,
        lumped_mass,
        operability,
    )
}
