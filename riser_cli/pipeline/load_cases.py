"""Near, far and cross offsets as one load-case set (``vessel.offsets``).

A case with ``vessel.offsets`` is expanded here, inside the pipeline, into one case per offset
(``vessel.offset`` and ``offset_heading`` replaced, the rest unchanged); every analysis of the
case runs on each. The set is one run: its analyses appear as ``<analysis>_<load case>``
(``static_far``, ``time_domain_near``) in summary.json and the report, the design checks run
on all their envelopes together, so the governing analysis of each check names the offset that
governs (``checks.<code>.governing_load_case``), and :func:`present_load_cases` lays the
offsets' key figures and envelopes side by side. The analyses of :data:`OFFSET_FREE` do not
depend on the offset: they run once, under their own name.

Directions: far is along the reference heading (``vessel.offsets.heading``; by default away
from the bottom end of a line given by end positions, so that the line straightens, else
with the current, else with the waves, else +x), near against it (toward the anchor or the
touch-down, or up-current) and cross perpendicular to it (+90 deg).

Why not the batch engine: a batch keeps summary values per variant in a store, for many
variants; a load-case set is a handful of offsets of one design whose checks need every
envelope at once, and whose report shows each analysis' figures.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

from riser_cli.model.case import Case
from riser_cli.model.checks import StationEnvelope
from riser_cli.model.results import (
    AnalysisOutput,
    Block,
    FigureRef,
    Paragraph,
    Presentation,
    TableBlock,
    TextTable,
)
from riser_cli.pipeline.layout import along_riser, with_unit

NAME = "load_cases"
TITLE = "Load-case set: near, far and cross offsets"
#: The load cases in the order they run.
LABELS = ("near", "far", "cross")
#: Analyses that do not depend on the offset: run once, under their own name (the natural
#: frequencies of the small-deflection beam do not see the offset; operability sweeps its own).
OFFSET_FREE = ("properties", "natural_frequency", "operability")


@dataclass(frozen=True)
class OffsetLoadCase:
    """One offset of the set.

    Attributes
    ----------
    label : str
        ``near``, ``far`` or ``cross``.
    offset : float
        Magnitude [m].
    heading : float
        Direction of the offset [rad], from +x toward +y.
    """

    label: str
    offset: float
    heading: float


def reference_heading(case: Case) -> float:
    """The far direction [rad]: ``vessel.offsets.heading``, else away from the bottom end of a
    line given by end positions, else the current's heading, else the waves', else 0."""
    offsets = case.vessel.offsets
    if offsets is not None and offsets.heading is not None:
        return offsets.heading
    top, bottom = case.riser.top.position, case.riser.bottom.position
    if top is not None and bottom is not None:
        dx, dy = top[0] - bottom[0], top[1] - bottom[1]
        if math.hypot(dx, dy) > 1e-9 * max(1.0, case.environment.water_depth):
            return math.atan2(dy, dx)
    environment = case.environment
    if environment.current is not None:
        return environment.current.heading
    if environment.waves is not None:
        return environment.waves.heading
    return 0.0


def offset_load_cases(case: Case) -> tuple[OffsetLoadCase, ...]:
    """The offsets of ``vessel.offsets`` in the order near, far, cross (empty without it)."""
    offsets = case.vessel.offsets
    if offsets is None:
        return ()
    far = reference_heading(case)
    directions = {"near": far + math.pi, "far": far, "cross": far + 0.5 * math.pi}
    out = []
    for label in LABELS:
        value = getattr(offsets, label)
        if value is not None:
            heading = math.remainder(directions[label], 2.0 * math.pi) % (2.0 * math.pi)
            out.append(OffsetLoadCase(label, float(value), heading))
    return tuple(out)


def case_of(case: Case, load_case: OffsetLoadCase) -> Case:
    """The case of one load case: its offset and heading, no load-case set."""
    vessel = replace(
        case.vessel, offset=load_case.offset, offset_heading=load_case.heading, offsets=None
    )
    return replace(case, vessel=vessel)


def run_name(name: str, label: str) -> str:
    """The name of analysis ``name`` in load case ``label`` (``static_far``)."""
    return f"{name}_{label}"


def renamed_envelope(envelope: StationEnvelope, label: str) -> StationEnvelope:
    """An envelope named for its load case, so the checks' governing analysis names it."""
    return replace(envelope, analysis=run_name(envelope.analysis, label))


def renamed_presentation(shown: Presentation, label: str) -> Presentation:
    """A presentation whose tables, figures and mode files carry the load case in their names
    (the three offsets' files side by side in one results directory)."""

    def name(stem: str) -> str:
        return f"{stem}_{label}"

    def block(b: Block) -> Block:
        if isinstance(b, FigureRef):
            return replace(b, name=name(b.name))
        if isinstance(b, TableBlock):
            return replace(b, table=replace(b.table, name=name(b.table.name)))
        return b

    return Presentation(
        tables=tuple(replace(t, name=name(t.name)) for t in shown.tables),
        figures=tuple(replace(f, name=name(f.name)) for f in shown.figures),
        report=tuple(block(b) for b in shown.report),
        mode_files=tuple(replace(m, name=name(m.name)) for m in shown.mode_files),
    )


def governing_load_case(analysis: str | None, load_cases: Sequence[OffsetLoadCase]) -> str | None:
    """The load case of a (renamed) analysis name, None for one outside the set."""
    if not analysis:
        return None
    for lc in load_cases:
        if analysis.endswith("_" + lc.label):
            return lc.label
    return None


def with_governing_load_cases(
    summary: dict[str, Any], load_cases: Sequence[OffsetLoadCase]
) -> dict[str, Any]:
    """``checks.<code>.governing_load_case`` added to each check entry that names a governing
    analysis of the set."""
    out = {}
    for code, entry in summary.items():
        if isinstance(entry, dict):
            label = governing_load_case(entry.get("governing_analysis"), load_cases)
            if label is not None:
                entry = {**entry, "governing_load_case": label}
        out[code] = entry
    return out


def load_case_summary(load_cases: Sequence[OffsetLoadCase]) -> dict[str, Any]:
    """``analyses.load_cases`` of summary.json: each offset and its heading."""
    return {
        lc.label: {"offset_m": lc.offset, "heading_deg": math.degrees(lc.heading)}
        for lc in load_cases
    }


def _number(value: Any) -> str:
    if isinstance(value, bool) or not isinstance(value, int | float):
        return "–"
    return f"{value:.4g}" if math.isfinite(value) else "–"


def present_load_cases(
    case: Case,
    load_cases: Sequence[OffsetLoadCase],
    outputs: Sequence[AnalysisOutput],
    checks: dict[str, Any],
    full: bool = True,
) -> AnalysisOutput:
    """The set's own section: the offsets, each analysis' key figures side by side (one column
    per load case), the governing load case of each check, and the envelopes of bending moment
    and effective tension of every analysis and offset in one figure each."""
    summary = load_case_summary(load_cases)
    if not full:
        return AnalysisOutput(name=NAME, title=TITLE, summary=summary)
    labels = [lc.label for lc in load_cases]
    report: list[Block] = [
        Paragraph(
            "Every analysis ran once per offset of vessel.offsets (far along the reference "
            "heading, near against it, cross perpendicular); the design checks take the "
            "envelopes of all of them, and the governing analysis names the offset."
        ),
        TextTable(
            headers=("load case", "offset", "heading"),
            rows=tuple(
                (lc.label, with_unit(lc.offset, "vessel_offset"), with_unit(lc.heading, "heading"))
                for lc in load_cases
            ),
            title="Offsets",
        ),
    ]
    by_name = {o.name: o for o in outputs}
    bases = list(
        dict.fromkeys(
            o.name[: -len(lc.label) - 1]
            for o in outputs
            for lc in load_cases
            if o.name.endswith("_" + lc.label)
        )
    )
    rows = []
    for base in bases:
        runs = [by_name.get(run_name(base, label)) for label in labels]
        keys = list(
            dict.fromkeys(
                key
                for run in runs
                if run is not None
                for key, value in run.summary.items()
                if isinstance(value, int | float) and not isinstance(value, bool)
                if key.startswith(("max_", "min_", "mean_"))
            )
        )
        for key in keys:
            rows.append(
                (base, key, *(_number(run.summary.get(key)) if run else "–" for run in runs))
            )
    if rows:
        report.append(
            TextTable(
                headers=("analysis", "summary key", *labels),
                rows=tuple(rows),
                title="Key figures per offset",
            )
        )
    governing = [
        (code, str(entry.get("governing_load_case", "–")), str(entry.get("status", "–")))
        for code, entry in checks.items()
        if isinstance(entry, dict)
    ]
    if governing:
        report.append(
            TextTable(
                headers=("check", "governing load case", "result"),
                rows=tuple(governing),
                title="Governing offset of each check",
            )
        )
    figures = []
    top = case.riser.top.elevation
    envelopes = [env for o in outputs for env in o.envelopes if o.name not in OFFSET_FREE]
    for quantity, attribute, title in (
        ("bending_moment", "bending_moment_max", "Largest bending moment per offset"),
        ("effective_tension", "effective_tension_max", "Largest effective tension per offset"),
    ):
        lines = [
            (env.analysis, getattr(env, attribute), env.station_elevation(top)) for env in envelopes
        ]
        if lines:
            figure = along_riser(f"{NAME}_{attribute}", title, quantity, lines)
            figures.append(figure)
            report.append(FigureRef(figure.name))
    return AnalysisOutput(
        name=NAME,
        title=TITLE,
        summary=summary,
        figures=tuple(figures),
        report=tuple(report),
    )
