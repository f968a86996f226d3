"""The fatigue section of a run: ``fatigue.csv``, ``fatigue_sea_states.csv``, the plots and
the report text of a :class:`~riser_cli.model.checks.FatigueCheck` (layout only; the numbers
come from :mod:`riser_cli.pipeline.assess_fatigue`)."""

from __future__ import annotations

import numpy as np

from riser_cli.checks.fatigue import SECONDS_PER_YEAR
from riser_cli.model.case import Case
from riser_cli.model.checks import FatigueAssessment, FatigueCheck
from riser_cli.model.quantities import to_output, unit_of
from riser_cli.model.results import (
    Block,
    Column,
    Figure,
    FigureRef,
    KeyFigures,
    Notes,
    Paragraph,
    Presentation,
    Series,
    Strong,
    Table,
    TableBlock,
)
from riser_cli.pipeline.assess_fatigue import ENVIRONMENT_LABELS, METHOD_LABELS, NAME, TITLE
from riser_cli.pipeline.layout import STYLES, Line, along_riser

__all__ = ["NAME", "TITLE", "present_fatigue"]

#: Line styles of the methods of one analysis in turn.


def _curves_text(case: Case, default: str) -> str:
    """The S-N curve, or each section's where sections give their own (``sn_curve``)."""
    sections = case.riser.sections
    if all(s.sn_curve in (None, default) for s in sections):
        return default
    return ", ".join(f"{s.sn_curve or default} ({s.name})" for s in sections)


def present_fatigue(case: Case, check: FatigueCheck) -> Presentation:
    """Tables, figures and report blocks of the fatigue verdict."""
    settings = case.fatigue
    summary = check.summary
    governing = check.governing
    assessments = check.assessments
    if governing is None or settings is None:
        return Presentation(
            report=(Paragraph(("Fatigue is ", Strong("NOT EVALUATED"), f": {summary['reason']}.")),)
        )
    required_years = governing.design_fatigue_factor * governing.design_life_years
    tables: list[Table] = []
    blocks: list[Block] = [
        Paragraph(
            f"DNV-RP-C203 (2016) S-N curve {_curves_text(case, settings.sn_curve)} "
            f"({ENVIRONMENT_LABELS[settings.environment]}), "
            f"SCF {settings.scf:g}, thickness effect (t / 25 mm)^k on "
            + (
                "each section's nominal wall"
                if settings.thickness is None
                else f"t = {to_output(settings.thickness, 'wall_thickness'):g} {unit_of('wall_thickness').label}"
            )
            + f", stress at {settings.circumferential_points} points around the wall, "
            "Palmgren-Miner damage of the worst point summed over the sea states. Spectral "
            "methods: narrow band (Rayleigh ranges at the mean up-crossing rate, closed form "
            "with the curve's two slopes) and Dirlik (1985, rainflow ranges of a broad-band "
            "process at the rate of peaks, closed form). Utilisation = DFF x design life x "
            f"damage per year with DFF {governing.design_fatigue_factor:g} and design life "
            f"{governing.design_life_years:g} years: the life must reach "
            f"{required_years:g} years. The sea-state solves count in the wall time of the "
            "analysis that made them."
        )
    ]
    figures: list[Figure] = []
    life_lines: list[Line] = []
    for k, a in enumerate(assessments):
        suffix = "" if k == 0 else f"_{a.analysis}"
        tables.append(_station_table(a, f"{NAME}{suffix}"))
        blocks.append(_key_figures(a))
        if a.sea_states:
            states = _sea_state_table(a, f"{NAME}{suffix}_sea_states")
            tables.append(states)
            blocks.append(TableBlock(states))
        if a.notes:
            blocks.append(Notes(a.notes))
        for j, m in enumerate(a.methods):
            label = METHOD_LABELS.get(m.method, m.method)
            if len(assessments) > 1:
                label = f"{a.analysis} {label}"
            life = _finite(m.life)
            life = np.where(life > 0, life, np.nan)
            life_lines.append((label, life, a.elevation, STYLES[j % len(STYLES)]))
    figures.append(
        along_riser(
            f"{NAME}_life",
            "Fatigue life along the riser",
            "fatigue_life",
            life_lines,
            label="Fatigue life",
            limits=(
                (
                    required_years * SECONDS_PER_YEAR,
                    f"DFF x design life = {required_years:g} years",
                ),
            ),
            log=True,
        )
    )
    bars = []
    for m in governing.methods:
        if m.sea_state_damage_rate is None or not governing.sea_states:
            continue
        part = m.sea_state_damage_rate[:, m.governing_index]
        total = m.damage_rate[m.governing_index]
        share = part / total if total > 0 else np.zeros_like(part)
        x = np.arange(len(governing.sea_states), dtype=float)
        bars.append(Series(METHOD_LABELS.get(m.method, m.method), x, share, kind="bar"))
    if bars:
        figures.append(
            Figure(
                name=f"{NAME}_sea_states",
                title=f"Share of the damage per sea state at the governing station ({governing.analysis})",
                x_quantity="value",
                y_quantity="fatigue_damage_share",
                x_label="Sea state",
                y_label="Share of the damage",
                series=tuple(bars),
                x_tick_labels=tuple(f"Hs {s.hs:g} m, Tp {s.tp:g} s" for s in governing.sea_states),
            )
        )
    blocks += [FigureRef(f.name) for f in figures]
    return Presentation(tables=tuple(tables), figures=tuple(figures), report=tuple(blocks))


def _finite(values: np.ndarray) -> np.ndarray:
    v = np.asarray(values, dtype=float)
    return np.where(np.isfinite(v), v, np.nan)


def _station_table(a: FatigueAssessment, name: str) -> Table:
    columns = [Column("arc_length", a.arc_length), Column("elevation", a.elevation)]
    for m in a.methods:
        columns += [
            Column("fatigue_damage_rate", m.damage_rate, m.method),
            Column("fatigue_life", _finite(m.life), m.method),
            Column("utilisation", m.utilisation, m.method),
        ]
    head = a.governing
    if head.worst_angle is not None:
        columns.append(Column("wall_angle", head.worst_angle, head.method))
    return Table(
        name=name,
        title=f"Fatigue damage and life along the riser ({a.analysis})",
        description="One row per station: damage per year, life and utilisation (DFF x design "
        "life x damage per year) of the worst point around the wall, per method; empty life = "
        "no damage.",
        columns=tuple(columns),
    )


def _sea_state_table(a: FatigueAssessment, name: str) -> Table:
    states = a.sea_states
    n = len(states)
    columns = [
        Column("sea_state", tuple(str(i + 1) for i in range(n))),
        Column("significant_wave_height", np.array([s.hs for s in states])),
        Column("peak_period", np.array([s.tp for s in states])),
        Column("probability", np.array([s.probability for s in states])),
        Column("wave_heading", np.array([s.heading for s in states])),
    ]
    stds = [s.stress_std for s in states if s.stress_std is not None]
    tzs = [s.zero_crossing_period for s in states if s.zero_crossing_period is not None]
    if len(stds) == n and len(tzs) == n:  # (a sea state has both or neither)
        where = [int(np.argmax(std)) for std in stds]
        columns += [
            Column(
                "fatigue_stress",
                np.array([std[j] for std, j in zip(stds, where, strict=True)]),
                "std_max",
            ),
            Column("arc_length", a.arc_length[np.array(where, dtype=int)]),
            Column(
                "zero_crossing_period",
                np.array([tz[j] for tz, j in zip(tzs, where, strict=True)]),
            ),
        ]
    for m in a.methods:
        if m.sea_state_damage_rate is None:
            continue
        i = m.governing_index
        part = m.sea_state_damage_rate[:, i]
        total = m.damage_rate[i]
        share = part / total if total > 0 else np.zeros_like(part)
        columns += [
            Column("fatigue_damage_rate", part, m.method),
            Column("fatigue_damage_share", share, m.method),
        ]
    return Table(
        name=name,
        title=f"Fatigue sea states ({a.analysis})",
        description="One row per scatter-diagram sea state: its largest stress standard deviation "
        "along the riser (SCF not applied), where, and its zero-up-crossing period; per method "
        "the part of the damage per year at that method's governing station (probability x "
        "damage rate) and its share.",
        columns=tuple(columns),
    )


def _key_figures(a: FatigueAssessment) -> KeyFigures:
    rows = []
    for m in a.methods:
        i = m.governing_index
        label = METHOD_LABELS.get(m.method, m.method)
        rows += [
            (f"Shortest life, {label}", float(m.life[i]), "fatigue_life"),
            ("  at arc length", float(a.arc_length[i]), "arc_length"),
            ("  utilisation", float(m.utilisation[i]), "utilisation"),
        ]
    required = a.design_fatigue_factor * a.design_life_years * SECONDS_PER_YEAR
    rows.append(("Required life DFF x design life", required, "fatigue_life"))
    return KeyFigures(rows=tuple(rows), title=f"Key figures ({a.analysis})")
