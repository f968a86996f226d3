"""The response-envelope section: every analysis' envelope against elevation, with the limits.

From the :class:`~riser_cli.model.checks.StationEnvelope` of each analysis (the same the design
checks use): bending stress, von Mises stress with the allowable stresses of the case's
``criteria:`` drawn in (API RP 2RD ``C_f C_a sigma_y``, API RP 16Q fraction of yield, per
station), effective tension with zero tension, and the flex-joint angles (mean and maximum,
upper and lower) against the API RP 16Q limits. ``envelopes.csv`` holds the curves (one block
of rows per analysis), ``flex_joint_angles.csv`` the angles.
"""

from __future__ import annotations

import numpy as np

from riser_cli.checks.api_rp_2rd import allowable_stress, von_mises_envelope
from riser_cli.checks.envelope import bending_stress_of
from riser_cli.model.case import Case
from riser_cli.model.checks import StationEnvelope
from riser_cli.model.results import (
    AnalysisOutput,
    Column,
    Figure,
    FigureRef,
    Paragraph,
    Series,
    Table,
    TableBlock,
)
from riser_cli.pipeline.layout import STYLES, along_riser, with_unit

NAME = "envelopes"
TITLE = "Response envelopes and limits"
#: Line style of each analysis in turn (its min and max curves share it).
#: Categories of the flex-joint angle chart.
ANGLE_CATEGORIES = ("upper mean", "upper max", "lower mean", "lower max")


def _elevation(case: Case, env: StationEnvelope) -> np.ndarray:
    """True z of the stations: the solved static shape of a catenary, or top z - s."""
    return env.station_elevation(case.riser.top.elevation)


def along_arc_length(case: Case, envelopes) -> bool:
    """True when some envelope's line is far from vertical (a catenary, a lazy wave): its
    curves against z double back or bunch up, so they are drawn against arc length too."""
    return any(not env.is_near_vertical(case.riser.top.elevation) for env in envelopes)


def _curve_figures(
    case: Case,
    name: str,
    title: str,
    quantity: str,
    label: str,
    curves: list[tuple[str, np.ndarray, StationEnvelope, str]],
    limits: tuple[tuple[float, str], ...] = (),
    by_arc_length: bool = False,
) -> list[Figure]:
    """The envelope figure of ``curves`` (label, values, envelope, style) against the true
    elevation of the stations, and with ``by_arc_length`` the same curves against arc length
    from the top (the quantity on the y axis, as in a line's tension plot)."""
    figures = [
        along_riser(
            name,
            title,
            quantity,
            [(t, v, _elevation(case, e), st) for t, v, e, st in curves],
            label=label,
            limits=limits,
        )
    ]
    if by_arc_length:
        figures.append(
            along_riser(
                f"{name}_arc_length",
                f"{title}, along the line",
                quantity,
                [(t, v, np.asarray(e.arc_length, dtype=float), st) for t, v, e, st in curves],
                against="arc_length",
                label=label,
                limits=limits,
            )
        )
    return figures


def allowable_series(case: Case, env: StationEnvelope) -> list[tuple[str, np.ndarray]]:
    """(label, allowable von Mises per station [Pa]) of the codes in ``criteria:``."""
    out: list[tuple[str, np.ndarray]] = []
    yield_strength = np.asarray(env.yield_strength, dtype=float)
    if not np.isfinite(yield_strength).any():
        return out
    c = case.criteria
    if c.api_rp_2rd is not None:
        q = c.api_rp_2rd
        out.append(
            (
                f"API RP 2RD allowable ({q.cf:g} x {q.allowable_factor:.3g} yield)",
                allowable_stress(yield_strength, q.cf, q.allowable_factor),
            )
        )
    if c.api_rp_16q is not None:
        p = c.api_rp_16q
        out.append(
            (
                f"API RP 16Q allowable ({p.stress_fraction:g} yield)",
                p.stress_fraction * yield_strength,
            )
        )
    return out


def angle_values(env: StationEnvelope) -> np.ndarray:
    """Upper mean, upper max, lower mean, lower max [rad] (NaN where the analysis has none)."""
    values = (env.top_angle_mean, env.top_angle_max, env.bottom_angle_mean, env.bottom_angle_max)
    return np.array([np.nan if v is None else float(v) for v in values])


def _angle_limits(case: Case) -> tuple[tuple[float, str], ...]:
    q = case.criteria.api_rp_16q
    if q is None:
        return ()
    lines: dict[float, list[str]] = {}
    for label, value in (
        ("upper mean", q.upper_mean_angle),
        ("upper max", q.upper_max_angle),
        ("lower mean", q.lower_mean_angle),
        ("lower max", q.lower_max_angle),
    ):
        if value is not None:
            lines.setdefault(round(float(value), 12), []).append(label)
    return tuple(
        (value, f"API RP 16Q limit {with_unit(value, 'angle', 3)} ({', '.join(labels)})")
        for value, labels in sorted(lines.items())
    )


def present_envelopes(case: Case, outputs) -> AnalysisOutput | None:
    """The envelope section, or None when no analysis but ``properties`` gives an envelope."""
    envelopes = [env for output in outputs for env in output.envelopes]
    if not any(env.analysis != "properties" for env in envelopes):
        return None
    response = [env for env in envelopes if env.analysis != "properties"]
    # a catenary's z folds its stations onto the water depth: the same curves by s too
    by_s = along_arc_length(case, envelopes)
    figures = _curve_figures(
        case,
        f"{NAME}_bending_stress",
        "Bending stress envelope",
        "bending_stress",
        "Largest bending stress",
        [
            (e.analysis, bending_stress_of(e), e, STYLES[i % len(STYLES)])
            for i, e in enumerate(response)
        ],
        by_arc_length=by_s,
    )
    von_mises = [
        (e.analysis, von_mises_envelope(e), e, STYLES[i % len(STYLES)])
        for i, e in enumerate(envelopes)
    ]
    reference = max(envelopes, key=lambda e: e.n_stations)
    for label, allowable in allowable_series(case, reference):
        von_mises.append((label, allowable, reference, ":"))
    figures += _curve_figures(
        case,
        f"{NAME}_von_mises",
        "Von Mises stress envelope and allowable stresses",
        "von_mises_stress",
        "Largest von Mises stress",
        von_mises,
        by_arc_length=by_s,
    )
    tension = []
    for i, env in enumerate(envelopes):
        t_min = np.asarray(env.effective_tension_min, dtype=float)
        t_max = np.asarray(env.effective_tension_max, dtype=float)
        if np.allclose(t_min, t_max):
            tension.append((env.analysis, t_min, env, STYLES[i % len(STYLES)]))
        else:
            tension.append((f"{env.analysis} min", t_min, env, STYLES[i % len(STYLES)]))
            tension.append((f"{env.analysis} max", t_max, env, STYLES[i % len(STYLES)]))
    figures += _curve_figures(
        case,
        f"{NAME}_tension",
        "Effective tension envelope",
        "effective_tension",
        "Effective tension",
        tension,
        limits=((0.0, "zero tension"),),
        by_arc_length=by_s,
    )
    blocks: list = [
        Paragraph(
            "Envelopes of every analysis against elevation, as the design checks see them: "
            "extremes over time per station (dynamic analyses: mean +/- the dynamic extreme, "
            "i.e. the amplitude in a regular wave or the most probable maximum in a random "
            "sea); the von Mises stress combines the tension extremes with the largest bending "
            "moment. Allowable stresses of the case's criteria are drawn per station (they "
            "follow the yield strength of each section). Elevation is the true z of each "
            "station in the static position; lines far from vertical (catenaries, lazy waves) "
            "are also drawn against arc length from the top."
        )
    ]
    tables = [_envelope_table(case, envelopes)]
    with_angles = [env for env in envelopes if np.isfinite(angle_values(env)).any()]
    if with_angles:
        angles = Table(
            name="flex_joint_angles",
            title="Flex-joint (end) angles per analysis",
            description="One row per analysis: the angle across the upper and lower joint, mean "
            "(static) and maximum (static + dynamic extreme).",
            columns=(
                Column("analysis", tuple(env.analysis for env in with_angles)),
                *(
                    Column(
                        "angle",
                        np.array([angle_values(env)[k] for env in with_angles]),
                        ANGLE_CATEGORIES[k].replace(" ", "_"),
                    )
                    for k in range(4)
                ),
            ),
        )
        tables.append(angles)
        blocks.append(TableBlock(angles))
        x = np.arange(len(ANGLE_CATEGORIES), dtype=float)
        figures.append(
            Figure(
                name=f"{NAME}_flex_joint_angles",
                title="Flex-joint angles and the API RP 16Q limits",
                x_quantity="value",
                y_quantity="angle",
                x_label="Joint and statistic",
                y_label="Angle across the joint",
                series=tuple(
                    Series(env.analysis, x, angle_values(env), kind="bar") for env in with_angles
                ),
                horizontal_lines=_angle_limits(case),
                x_tick_labels=ANGLE_CATEGORIES,
            )
        )
    blocks += [FigureRef(f.name) for f in figures]
    return AnalysisOutput(
        name=NAME,
        title=TITLE,
        summary={},
        tables=tuple(tables),
        figures=tuple(figures),
        report=tuple(blocks),
    )


def _envelope_table(case: Case, envelopes) -> Table:
    analysis, arc, elevation, t_min, t_max, bending, vm = [], [], [], [], [], [], []
    for env in envelopes:
        n = env.n_stations
        analysis += [env.analysis] * n
        arc.append(np.asarray(env.arc_length, float))
        elevation.append(_elevation(case, env))
        t_min.append(np.asarray(env.effective_tension_min, float))
        t_max.append(np.asarray(env.effective_tension_max, float))
        bending.append(bending_stress_of(env))
        vm.append(von_mises_envelope(env))
    return Table(
        name="envelopes",
        title="Envelopes of every analysis",
        description="One block of rows per analysis, one row per station: effective tension "
        "min and max, largest bending and von Mises stress.",
        columns=(
            Column("analysis", tuple(analysis)),
            Column("arc_length", np.concatenate(arc)),
            Column("elevation", np.concatenate(elevation)),
            Column("effective_tension", np.concatenate(t_min), "min"),
            Column("effective_tension", np.concatenate(t_max), "max"),
            Column("bending_stress", np.concatenate(bending), "max"),
            Column("von_mises_stress", np.concatenate(vm), "max"),
        ),
    )
