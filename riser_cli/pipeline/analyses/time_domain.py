"""The ``time_domain`` analysis: solve (the simulation), assess (summary, envelope, convergence
study, rainflow fatigue) and present (envelopes, time histories, snapshots, spectra)."""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, replace

import numpy as np

from riser_cli.case.errors import CaseError, Problem
from riser_cli.checks.envelope import response_envelope
from riser_cli.model.analyses import TimeDomainSettings
from riser_cli.model.case import Case
from riser_cli.model.checks import FatigueAssessment
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.quantities import to_output, unit_of
from riser_cli.model.results import (
    Assessment,
    Block,
    Column,
    Figure,
    FigureRef,
    KeyFigures,
    Paragraph,
    Presentation,
    Series,
    Table,
    TableBlock,
    TextTable,
)
from riser_cli.pipeline.assess_fatigue import time_domain_fatigue
from riser_cli.pipeline.case_data import spreading_text
from riser_cli.pipeline.layout import along_riser, with_unit
from riser_cli.pipeline.registry import Analysis, StepProgress
from riser_cli.pipeline.seeds import (
    ExtremeStatistics,
    ResponseExtremes,
    SeedMap,
    extreme_statistics,
    seed_records,
    with_seed,
)
from riser_cli.solvers.time_domain import (
    ENVELOPE_QUANTITIES,
    HISTORY_QUANTITIES,
    ConvergenceStudy,
    HistoryTooLargeError,
    TimeDomainResult,
    UnstableTimeStepError,
    convergence_study,
    solve_time_domain,
)

NAME = "time_domain"
TITLE = "Time-domain dynamics"
_PATH = ("analyses", NAME)
_SCHEME_TEXT = {
    "implicit": "implicit generalized-alpha (Chung & Hulbert 1993)",
    "rk4": "explicit classical Runge-Kutta (RK4)",
    "rk45": "adaptive Dormand-Prince RK45 (scipy)",
}
_SPATIAL_TEXT = {
    "finite_element": "Hermite beam-column elements",
    "finite_difference": "finite differences (Moghiseh et al.)",
}


@dataclass(frozen=True)
class TimeDomainAssessment(Assessment):
    """The time domain's assessment: summary, envelope, fatigue, warnings, and its
    convergence study (the run repeated with the time step and the element length halved in
    turn) when ``convergence_study: true``.

    Attributes
    ----------
    convergence : ConvergenceStudy or None
    extremes : ExtremeStatistics or None
        The extreme statistics of ``seeds`` (two or more seeds of a random sea,
        :mod:`riser_cli.pipeline.seeds`); None for one seed.
    """

    convergence: ConvergenceStudy | None = None
    extremes: ExtremeStatistics | None = None


@contextmanager
def _input_problems() -> Iterator[None]:
    """The solver's refusals of a case as input problems pointing at the key to change."""
    try:
        yield
    except HistoryTooLargeError as exc:
        raise CaseError(
            [
                Problem(
                    str(exc),
                    path=_PATH + ("history_interval",),
                    hint="sample the histories less often (history_interval), record fewer stations "
                    "or shorten the run",
                )
            ]
        ) from None
    except UnstableTimeStepError as exc:
        raise CaseError(
            [
                Problem(
                    str(exc),
                    path=_PATH + ("time_step",),
                    hint=f"use time_step <= {exc.stable_step:.4g} s, remove time_step (rk4 then "
                    "takes 0.9 x the stable step), or use scheme: implicit",
                )
            ]
        ) from None
    except ValueError as exc:
        if "vessel.motion has no period" in str(exc):
            raise CaseError(
                [
                    Problem(
                        str(exc),
                        path=("vessel", "motion", "period"),
                        hint="give vessel.motion.period [s]",
                    )
                ]
            ) from None
        raise


def seeds_of(case: Case, settings: TimeDomainSettings) -> tuple[int, ...]:
    """The wave seeds of the run (``settings.seeds`` about ``waves.seed``); more than one is
    refused where nothing is random (regular waves, a wave record, no waves), and
    ``criteria.extreme: mpm | p90`` needs two or more."""
    waves = case.environment.waves
    base = waves.seed if waves is not None else 1
    seeds = settings.seed_list(base)
    random_sea = waves is not None and waves.type not in ("regular", "record")
    if len(seeds) > 1 and not random_sea:
        what = "no waves" if waves is None else f"{waves.type} waves"
        raise CaseError(
            [
                Problem(
                    f"seeds asks for {len(seeds)} realisations, but a case with {what} has "
                    "nothing random: every seed gives the same run",
                    path=_PATH + ("seeds",),
                    hint="leave seeds out (one run), or give a random sea (jonswap, "
                    "pierson_moskowitz, spectrum_table)",
                )
            ]
        )
    if len(seeds) < 2 and case.criteria.extreme != "sample_max":
        raise CaseError(
            [
                Problem(
                    f"criteria.extreme: {case.criteria.extreme} fits the maxima of several seeds, "
                    "but the time domain runs one",
                    path=_PATH + ("seeds",),
                    hint="give seeds: 10 (or more) in a random sea, or criteria.extreme: "
                    "sample_max",
                )
            ]
        )
    return seeds


def solve(
    case: Case, settings: TimeDomainSettings, progress: StepProgress | None = None
) -> TimeDomainResult:
    """Simulate the case (``progress(t, t_end)`` as it steps) with the first of its seeds; a
    case the solver refuses (a history too large, an unstable explicit step, a vessel motion
    without period, seeds without a random sea) is reported as an input problem
    (:class:`~riser_cli.case.errors.CaseError`)."""
    with _input_problems():
        return solve_time_domain(_first_seed(case, settings), settings, progress=progress)


def _first_seed(case: Case, settings: TimeDomainSettings) -> Case:
    """The case of the analysis' own run: a list of seeds puts its first in ``waves.seed``,
    so the run, its convergence study and its fatigue sea state are the same sea."""
    first = seeds_of(case, settings)[0]
    waves = case.environment.waves
    return case if waves is None or waves.seed == first else with_seed(case, first)


def assess(
    case: Case,
    settings: TimeDomainSettings,
    result: TimeDomainResult,
    progress: StepProgress | None = None,
    seed_map: SeedMap | None = None,
) -> TimeDomainAssessment:
    """Summary, the design-check envelope over the statistics window, the convergence study
    when asked, the extreme statistics of the further seeds (run through ``seed_map``,
    default :func:`riser_cli.pipeline.seeds.seed_map_for` the settings), and with
    ``fatigue:`` one simulation per sea state
    (:func:`riser_cli.pipeline.assess_fatigue.time_domain_fatigue`); ``progress`` follows
    each further simulation run in this process."""
    seeds = seeds_of(case, settings)
    case = _first_seed(case, settings)
    extremes: ExtremeStatistics | None = None
    with _input_problems():
        if len(seeds) > 1:
            records = seed_records(case, settings, seeds, result, seed_map, progress)
            extremes = extreme_statistics(
                records, settings.storm_duration, settings.pot_threshold, result.line.mesh.nodes
            )
        study = (
            convergence_study(case, settings, result, progress=progress)
            if settings.convergence_study
            else None
        )
        fatigue: FatigueAssessment | None = None
        fatigue_warnings: tuple[Diagnostic, ...] = ()
        if case.fatigue is not None:
            fatigue, fatigue_warnings = time_domain_fatigue(case, settings, result, progress)
    summary = _summary(result, study)
    if extremes is not None:
        summary["extremes"] = extremes_summary(extremes, case.criteria.extreme)
    return TimeDomainAssessment(
        summary=summary,
        envelopes=(design_envelope(case, result, extremes),),
        fatigue=() if fatigue is None else (fatigue,),
        warnings=tuple(result.warnings) + tuple(fatigue_warnings),
        convergence=study,
        extremes=extremes,
    )


def _station_labels(n: int) -> tuple[str, ...]:
    return tuple(str(i) for i in range(n))


def _summary(result: TimeDomainResult, study: ConvergenceStudy | None) -> dict:
    k = result.key_maxima()
    summary = {
        "max_bending_stress_MPa": float(to_output(k["max_bending_stress"], "bending_stress")),
        "max_bending_stress_arc_length_m": k["max_bending_stress_arc_length"],
        "max_bottom_angle_deg": float(to_output(k["max_bottom_angle"], "angle")),
        "max_top_angle_deg": float(to_output(k["max_top_angle"], "angle")),
        "max_effective_tension_kN": float(
            to_output(k["max_effective_tension"], "effective_tension")
        ),
        "min_effective_tension_kN": float(
            to_output(k["min_effective_tension"], "effective_tension")
        ),
        "max_von_mises_stress_MPa": float(to_output(k["max_von_mises_stress"], "von_mises_stress")),
        "max_displacement_m": k["max_displacement"],
        "wall_time_s": result.wall_time,
        "time_step_s": result.time_step,
        "scheme": result.scheme,
        "spatial": result.spatial,
        "duration_s": result.duration,
        "ramp_duration_s": result.ramp_duration,
        "statistics_start_s": result.statistics_start,
        "statistics_end_s": result.statistics_end,
        "steps": result.integration.steps,
    }
    if result.stable_time_step is not None:
        summary["stable_time_step_s"] = result.stable_time_step
    if study is not None:
        changes = study.changes()
        summary["convergence"] = {
            run.label.replace(" ", "_"): {
                "time_step_s": run.time_step,
                "element_length_m": run.element_length,
                "max_bending_stress_change_pct": 100.0 * change["max_bending_stress"],
                "max_top_angle_change_pct": 100.0 * change["max_top_angle"],
                "max_bottom_angle_change_pct": 100.0 * change["max_bottom_angle"],
                "max_effective_tension_change_pct": 100.0 * change["max_effective_tension"],
            }
            for run, change in zip(study.runs[1:], changes[1:], strict=True)
        }
    return summary


#: Words of the responses of the extreme statistics, for the report.
_RESPONSE_TEXT = {
    "max_effective_tension": "Maximum effective tension",
    "min_effective_tension": "Minimum effective tension",
    "max_bending_moment": "Maximum bending moment",
    "max_bending_stress": "Maximum bending stress",
    "max_von_mises_stress": "Maximum von Mises stress",
    "max_top_angle": "Maximum top angle",
    "max_bottom_angle": "Maximum bottom angle",
}


def _extreme_rows(extremes: ExtremeStatistics) -> list[tuple[str, ResponseExtremes, int]]:
    """(summary name, response statistics, index of the station reported) of each response:
    the governing station (largest Gumbel MPM), and the top and bottom for the angles."""
    rows = []
    for name, r in extremes.responses.items():
        if r.response.ends:
            rows += [("max_top_angle", r, 0), ("max_bottom_angle", r, 1)]
        else:
            rows.append((name, r, r.governing))
    return rows


def extremes_summary(extremes: ExtremeStatistics, chosen: str) -> dict:
    """``analyses.time_domain.extremes`` of summary.json (docs/extreme-statistics.md): the
    seeds, the durations, and per response at its governing station the maxima per seed, their
    mean and standard deviation, the Gumbel fit (record duration), the storm's most probable
    maximum and 90 % value, and the Weibull estimate at that station when it has histories."""
    out: dict = {
        "seeds": list(extremes.seeds),
        "record_duration_s": extremes.record_duration,
        "storm_duration_s": extremes.storm_duration,
        "records_per_storm": extremes.records_per_storm,
        "gumbel_fit": "moments",
        "pot_threshold_sigmas": extremes.pot_threshold,
        "design_statistic": chosen,
    }
    for name, r, j in _extreme_rows(extremes):
        q = r.response.quantity
        unit = unit_of(q).suffix

        def value(v: float, signed: bool = True, r: ResponseExtremes = r) -> float | None:
            return _output(r, v, signed)

        station = int(r.stations[j])
        w = r.weibull_at(station)
        out[name] = {
            "station": station,
            "arc_length_m": float(extremes_arc_length(extremes, r, j)),
            f"seed_values_{unit}": [value(v) for v in r.seed_maxima[:, j]],
            f"mean_{unit}": value(r.mean[j]),
            f"std_{unit}": value(r.std[j], signed=False),
            f"gumbel_location_{unit}": value(r.gumbel_location[j]),
            f"gumbel_scale_{unit}": value(r.gumbel_scale[j], signed=False),
            f"mpm_{unit}": value(r.mpm[j]),
            f"p90_{unit}": value(r.p90[j]),
            f"weibull_mpm_{unit}": None if w is None else value(r.weibull_mpm[w]),
            "weibull_shape": None
            if w is None or not math.isfinite(r.weibull_shape[w])
            else float(r.weibull_shape[w]),
        }
    return out


def _output(r: ResponseExtremes, v: float, signed: bool = True) -> float | None:
    """A statistic of a response in its output unit (signed back for a minimum); None when
    not finite (a Weibull fit without enough peaks)."""
    x = float(r.signed(v)) if signed else float(v)
    return float(to_output(x, r.response.quantity)) if math.isfinite(x) else None


def extremes_arc_length(extremes: ExtremeStatistics, r: ResponseExtremes, j: int) -> float:
    """Arc length [m] of station ``j`` of a response's statistics."""
    return float(extremes.arc_lengths[int(r.stations[j])])


def _extremes_table(result: TimeDomainResult, extremes: ExtremeStatistics) -> Table:
    """``time_domain_extremes.csv``: one row per station, the statistics of every response."""
    mesh = result.line.mesh
    n = mesh.nodes.size
    columns = [
        Column("station", _station_labels(n)),
        Column("arc_length", mesh.nodes),
        Column("elevation", result.line.elevation),
    ]
    for name, r in extremes.responses.items():
        q = r.response.quantity
        prefix = name.split("_", 1)[0]  # max or min

        def full(values, signed: bool = True, r: ResponseExtremes = r) -> np.ndarray:
            out = np.full(n, np.nan)
            out[r.stations] = r.signed(values) if signed else values
            return out

        weibull = np.full(n, np.nan)
        weibull[r.weibull_stations] = r.signed(r.weibull_mpm)
        columns += [
            Column(q, full(r.mean), f"{prefix}_seed_mean"),
            Column(q, full(r.std, signed=False), f"{prefix}_seed_std"),
            Column(q, full(r.gumbel_location), f"{prefix}_gumbel_location"),
            Column(q, full(r.gumbel_scale, signed=False), f"{prefix}_gumbel_scale"),
            Column(q, full(r.mpm), f"{prefix}_mpm"),
            Column(q, full(r.p90), f"{prefix}_p90"),
            Column(q, weibull, f"{prefix}_weibull_mpm"),
        ]
    return Table(
        name=f"{NAME}_extremes",
        title="Extreme statistics of the seeds along the riser",
        description=f"One row per station; {len(extremes.seeds)} seeds, records of "
        f"{extremes.record_duration:g} s, storm of {extremes.storm_duration:g} s. seed_mean and "
        "seed_std: the maxima (minima for min_) per seed; gumbel_location and _scale: the Gumbel "
        "fit of them (method of moments) for one record; mpm and p90: the storm's most probable "
        "and 90 % values; weibull_mpm: the storm's most probable value from the Weibull fit of "
        "the peaks over the threshold, at the history stations only (empty elsewhere). Angles "
        "at the top and bottom only.",
        columns=tuple(columns),
    )


def _seeds_table(extremes: ExtremeStatistics) -> Table:
    """``time_domain_seeds.csv``: each seed's extremes at the governing stations."""
    rows = _extreme_rows(extremes)
    columns = [Column("seed", tuple(str(s) for s in extremes.seeds))]
    for name, r, j in rows:
        stat = (
            "top_max"
            if name == "max_top_angle"
            else "bottom_max"
            if name == "max_bottom_angle"
            else name.split("_", 1)[0]
        )
        columns.append(Column(r.response.quantity, r.signed(r.seed_maxima[:, j]), stat))
    return Table(
        name=f"{NAME}_seeds",
        title="Extremes of each seed at the governing stations",
        description="One row per wave seed: the sample extreme of each response over the "
        "seed's statistics window, at the station of the response's largest Gumbel most probable "
        "maximum (the table of the report).",
        columns=tuple(columns),
    )


def _extremes_report(extremes: ExtremeStatistics) -> list[Block]:
    """The extreme statistics in the report: the method, and one row per response."""
    n = len(extremes.seeds)
    text = (
        f"Extreme statistics of {n} seeds of the sea state (wave seeds "
        f"{', '.join(str(s) for s in extremes.seeds)}), records of {extremes.record_duration:g} s "
        f"after the start-up. Per station, the maxima of the {n} records are fitted by a Gumbel "
        "distribution (method of moments), carried to the storm of "
        f"{extremes.storm_duration:g} s by the N-scaling of its location (n = "
        f"{extremes.records_per_storm:.4g} records per storm); the most probable maximum (MPM) "
        "and the 90 % non-exceedance value (P90) are the storm's. The second estimate is the "
        "most probable storm maximum of a Weibull fit of the peaks above the mean + "
        f"{extremes.pot_threshold:g} sigma of all seeds pooled, at the history stations "
        "(docs/extreme-statistics.md)."
    )
    rows = []
    for name, r, j in _extreme_rows(extremes):
        q = r.response.quantity
        w = r.weibull_at(int(r.stations[j]))
        rows.append(
            (
                _RESPONSE_TEXT[name],
                with_unit(extremes_arc_length(extremes, r, j), "arc_length"),
                with_unit(float(r.signed(r.mean[j])), q),
                with_unit(float(r.std[j]), q),
                with_unit(float(r.signed(r.gumbel_location[j])), q),
                with_unit(float(r.gumbel_scale[j]), q),
                with_unit(float(r.signed(r.mpm[j])), q),
                with_unit(float(r.signed(r.p90[j])), q),
                "–" if w is None else with_unit(float(r.signed(r.weibull_mpm[w])), q),
            )
        )
    table = TextTable(
        headers=(
            "response",
            "governing s",
            "mean of seeds",
            "std of seeds",
            "Gumbel mu (record)",
            "Gumbel beta",
            "storm MPM",
            "storm P90",
            "Weibull storm MPM",
        ),
        rows=tuple(rows),
        title="Extremes of the seeds at the governing stations",
    )
    return [Paragraph(text), table]


def _envelope_table(case: Case, result: TimeDomainResult) -> Table:
    line = result.line
    mesh = line.mesh
    names = tuple(s.name for s in case.riser.sections)
    node_elem = np.minimum(np.arange(mesh.nodes.size), mesh.n_elements - 1)
    columns = [
        Column("station", _station_labels(mesh.nodes.size)),
        Column("arc_length", mesh.nodes),
        Column("elevation", line.elevation),
        Column("section", tuple(names[i] for i in mesh.element_section[node_elem])),
    ]
    for q in ENVELOPE_QUANTITIES:
        env = result.envelopes[q]
        columns += [
            Column(q, env.minimum, "min"),
            Column(q, env.maximum, "max"),
            Column(q, env.mean, "mean"),
            Column(q, env.std, "std"),
        ]
    return Table(
        name=NAME,
        title="Time-domain envelopes along the riser",
        description=f"One row per station; statistics over t = {result.statistics_start:g} s to "
        f"{result.statistics_end:g} s (the ramp excluded). Angle, bending moment and stresses are "
        "magnitudes over the two directions.",
        columns=tuple(columns),
    )


def _history_table(result: TimeDomainResult) -> Table:
    nodes = result.history_nodes
    n_t, n_st = result.history_times.size, nodes.size
    s = result.line.mesh.nodes[nodes]
    columns = [
        Column("time", np.repeat(result.history_times, n_st)),
        Column("station", tuple(str(i) for i in np.tile(nodes, n_t))),
        Column("arc_length", np.tile(s, n_t)),
    ]
    columns += [Column(q, result.histories[q].reshape(-1)) for q in HISTORY_QUANTITIES]
    columns += [
        Column("bending_moment", result.histories["bending_moment_x"].reshape(-1), "x"),
        Column("bending_moment", result.histories["bending_moment_y"].reshape(-1), "y"),
        Column("wall_tension", result.histories["wall_tension"].reshape(-1)),
    ]
    return Table(
        name=f"{NAME}_history",
        title="Time histories at the stations",
        description="One row per time and station (the top station 0 and the bottom station are "
        "always there: their angle is the top and bottom angle, the top's effective tension the "
        "top tension); the ramp is included. bending_moment_x and _y are the signed moments "
        "EI v'' of the deflections in x and in y (the stress resultants for fatigue).",
        columns=tuple(columns),
    )


def _snapshot_table(result: TimeDomainResult) -> Table:
    nodes = result.line.mesh.nodes
    n_s, n_n = result.snapshot_times.size, nodes.size
    columns = [
        Column("time", np.repeat(result.snapshot_times, n_n)),
        Column("station", tuple(str(i) for i in np.tile(np.arange(n_n), n_s))),
        Column("arc_length", np.tile(nodes, n_s)),
        Column("elevation", np.tile(result.line.elevation, n_s)),
    ]
    columns += [Column(q, result.snapshots[q].reshape(-1)) for q in HISTORY_QUANTITIES]
    return Table(
        name=f"{NAME}_snapshots",
        title="The whole riser at the snapshot times",
        description="One row per snapshot time and station (Moghiseh et al. Fig 2).",
        columns=tuple(columns),
    )


def _spectrum_table(result: TimeDomainResult) -> Table:
    nodes = result.history_nodes
    f = result.spectrum_frequencies
    n_f, n_st = f.size, nodes.size
    spec = result.spectra
    # per rad/s, as the frequency-domain spectra: S(w) = S(f) / (2 pi)
    per_rad = 1.0 / (2.0 * np.pi)
    columns = (
        Column("station", tuple(str(i) for i in np.repeat(nodes, n_f))),
        Column("arc_length", np.repeat(result.line.mesh.nodes[nodes], n_f)),
        Column("angular_frequency", np.tile(2.0 * np.pi * f, n_st)),
        Column(
            "displacement_spectral_density", per_rad * spec["displacement_x"].T.reshape(-1), "x"
        ),
        Column(
            "displacement_spectral_density", per_rad * spec["displacement_y"].T.reshape(-1), "y"
        ),
        Column("bending_stress_spectral_density", per_rad * spec["bending_stress"].T.reshape(-1)),
    )
    return Table(
        name=f"{NAME}_spectra",
        title="Response spectra at the stations",
        description="One-sided power spectral densities per rad/s (Welch, Hann window, 50 % overlap) of the "
        "displacements and the bending stress over the statistics window.",
        columns=columns,
    )


def _statistics_table(result: TimeDomainResult) -> Table:
    nodes = result.history_nodes
    env = result.envelopes
    return Table(
        name=f"{NAME}_statistics",
        title="Statistics at the history stations",
        description="Over the statistics window; one row per history station.",
        columns=(
            Column("station", tuple(str(i) for i in nodes)),
            Column("arc_length", result.line.mesh.nodes[nodes]),
            Column("displacement_x", env["displacement_x"].mean[nodes], "mean"),
            Column("displacement_x", env["displacement_x"].std[nodes], "std"),
            Column("displacement_y", env["displacement_y"].std[nodes], "std"),
            Column("angle", env["angle"].maximum[nodes], "max"),
            Column("bending_stress", env["bending_stress"].maximum[nodes], "max"),
            Column("bending_stress", env["bending_stress"].std[nodes], "std"),
            Column("effective_tension", env["effective_tension"].minimum[nodes], "min"),
            Column("effective_tension", env["effective_tension"].maximum[nodes], "max"),
        ),
    )


def _convergence_table(study: ConvergenceStudy) -> Table:
    runs = study.runs
    changes = study.changes()
    # (key of the maxima, quantity, statistic of the column)
    keys = (
        ("max_bending_stress", "bending_stress", "max"),
        ("max_top_angle", "angle", "top_max"),
        ("max_bottom_angle", "angle", "bottom_max"),
        ("max_effective_tension", "effective_tension", "max"),
    )
    columns = [
        Column("method", tuple(r.label for r in runs)),
        Column("time_step", np.array([r.time_step for r in runs])),
        Column("element_length", np.array([r.element_length for r in runs])),
    ]
    for key, quantity, statistic in keys:
        columns.append(Column(quantity, np.array([r.maxima[key] for r in runs]), statistic))
        columns.append(
            Column(
                "relative_change", np.array([c[key] for c in changes]), f"{quantity}_{statistic}"
            )
        )
    return Table(
        name=f"{NAME}_convergence",
        title="Convergence study: time step and element length halved in turn",
        description="Key maxima of the base run and of the runs with the time step halved and with "
        "the element length halved (Wang et al. 2025, Tables 5-6), with the change from the base.",
        columns=tuple(columns),
    )


def _figures(result: TimeDomainResult) -> tuple[Figure, ...]:
    z = result.line.elevation
    env = result.envelopes
    figs = [
        along_riser(
            f"{NAME}_displacement",
            "Displacement envelope",
            "displacement_x",
            [
                ("x min", env["displacement_x"].minimum, z, "--"),
                ("x mean", env["displacement_x"].mean, z, "-"),
                ("x max", env["displacement_x"].maximum, z, "--"),
                ("y min", env["displacement_y"].minimum, z, ":"),
                ("y max", env["displacement_y"].maximum, z, ":"),
            ],
            label="Displacement",
        ),
        along_riser(
            f"{NAME}_bending_stress",
            "Bending stress envelope",
            "bending_stress",
            [
                ("max", env["bending_stress"].maximum, z, "-"),
                ("mean", env["bending_stress"].mean, z, "--"),
            ],
        ),
        along_riser(
            f"{NAME}_tension",
            "Effective tension envelope",
            "effective_tension",
            [
                ("min", env["effective_tension"].minimum, z, "--"),
                ("max", env["effective_tension"].maximum, z, "-"),
            ],
            limits=((0.0, "zero tension"),),
        ),
    ]
    t = result.history_times
    if t.size:
        angle = result.histories["angle"]
        tension = result.histories["effective_tension"]
        stats = ((result.statistics_start, "statistics start"),)
        figs += [
            Figure(
                name=f"{NAME}_angles",
                title="Top and bottom angles",
                x_quantity="time",
                y_quantity="angle",
                series=(Series("top", t, angle[:, 0]), Series("bottom", t, angle[:, -1], "--")),
                vertical_lines=stats,
            ),
            Figure(
                name=f"{NAME}_top_tension",
                title="Top effective tension",
                x_quantity="time",
                y_quantity="effective_tension",
                series=(Series("top", t, tension[:, 0]),),
                vertical_lines=stats,
            ),
        ]
    if result.spectrum_frequencies.size:
        density = result.spectra["displacement_x"]
        # the figure stops where the spectra have died out (the CSV keeps every frequency):
        # up to the Nyquist frequency the response band is a spike at the left edge
        keep = _plotted_band(result.spectrum_frequencies, density)
        f = result.spectrum_frequencies[:keep]
        density = density[:keep]
        s = result.line.mesh.nodes[result.history_nodes]
        figs.append(
            Figure(
                name=f"{NAME}_spectra",
                title="Displacement spectra (x)",
                x_quantity="angular_frequency",
                y_quantity="displacement_spectral_density",
                series=tuple(
                    Series(
                        f"s = {s[i]:.1f} m",
                        2.0 * np.pi * f,
                        density[:, i] / (2.0 * np.pi),
                    )
                    for i in range(s.size)
                ),
            )
        )
    if result.snapshot_times.size:
        figs.append(
            along_riser(
                f"{NAME}_snapshots",
                "The riser at the snapshot times",
                "displacement_x",
                [
                    (f"t = {t:.1f} s", result.snapshots["displacement_x"][i], z, "-")
                    for i, t in enumerate(result.snapshot_times)
                ],
                label="Displacement x",
            )
        )
    return tuple(figs)


def _loading_text(case: Case) -> str:
    """What moves the riser, in words, for the report."""
    env, motion = case.environment, case.vessel.motion
    parts = []
    waves = env.waves
    if waves is not None:
        if waves.type == "regular":
            parts.append(
                f"a regular wave of {waves.height:g} m and {waves.period:g} s (Airy kinematics)"
            )
        elif waves.type == "record":
            parts.append("the Fourier components of the wave elevation record")
        elif waves.type == "combined":
            parts.append(
                f"a multi-directional sea of {len(waves.partitions)} partitions, Hs {waves.height:g} m "
                "in all (each partition's components at their own headings: the frequency "
                "domain's sea)"
            )
        else:
            parts.append(
                f"a {waves.type.replace('_', '-')} sea of Hs {waves.height:g} m and Tp {waves.period:g} s "
                f"({waves.components} components, seed {waves.seed}"
                f"{spreading_text(waves.spreading)}: the frequency domain's sea)"
            )
    if env.current is not None:
        parts.append("the current")
    if motion is not None:
        if motion.type == "rao":
            parts.append(
                "the vessel's RAO motion at the hang-off point in the same sea"
                if waves is not None
                else "no vessel motion (RAOs without waves)"
            )
        else:
            parts.append("the harmonic vessel motion")
    if not parts:
        return "Nothing moves the riser but its initial state."
    return "Loading: " + ", ".join(parts) + "."


def present(
    case: Case,
    settings: TimeDomainSettings,
    result: TimeDomainResult,
    assessment: TimeDomainAssessment,
) -> Presentation:
    """Tables, figures and report blocks of a time-domain run (layout only)."""
    study = assessment.convergence
    k = result.key_maxima()
    envelope = _envelope_table(case, result)
    statistics = _statistics_table(result)
    tables = [
        envelope,
        _history_table(result),
        _snapshot_table(result),
        _spectrum_table(result),
        statistics,
    ]
    convergence = None if study is None else _convergence_table(study)
    if convergence is not None:
        tables.append(convergence)
    extremes = assessment.extremes
    if extremes is not None:
        tables += [_extremes_table(result, extremes), _seeds_table(extremes)]
    figures = _figures(result)
    steps = result.integration
    text = (
        f"Two horizontal directions (in-line and cross-flow, Moghiseh et al. eqs 1-2) on "
        f"{result.line.mesh.n_elements} {_SPATIAL_TEXT[result.spatial]}, stepped by the "
        f"{_SCHEME_TEXT[result.scheme]} at dt = {result.time_step:.4g} s for {result.duration:g} s "
        f"({steps.steps} steps, {result.wall_time:.2f} s of stepping). The loading is ramped in "
        f"over {result.ramp_duration:g} s; statistics and envelopes cover t = "
        f"{result.statistics_start:g} s to {result.statistics_end:g} s. Morison drag acts on the "
        "relative velocity of both directions together; the effective tension follows the top "
        "heave (tensioner spring or the inertia of a hanging string, quasi-static: axial dynamics "
        "neglected), and its geometric stiffness changes in time (parametric excitation)."
    )
    text += " " + _loading_text(case)
    decay = result.decay
    if decay is not None and decay.natural_periods.size:
        i = int(np.argmax(decay.decay_times))
        source = (
            "the frequency domain's drag linearisation"
            if decay.drag == "frequency_domain"
            else "the drag linearised about the current"
        )
        text += (
            f" The start-up vibration is estimated to decay to 1 % in {decay.time:.4g} s after the "
            f"ramp (mode of period {decay.natural_periods[i]:.4g} s, damping ratio "
            f"{decay.damping_ratios[i]:.3g} from {source} and the structural damping)"
            + (f", capped at {decay.cap:.4g} s" if decay.capped else "")
            + "."
        )
    if result.stable_time_step is not None:
        text += (
            f" The rk4 stable step of this mesh is {result.stable_time_step:.4g} s (highest natural "
            f"frequency {result.highest_angular_frequency:.4g} rad/s)."
        )
    rows = (
        ("Maximum bending stress", k["max_bending_stress"], "bending_stress"),
        ("at arc length", k["max_bending_stress_arc_length"], "arc_length"),
        ("Maximum von Mises stress", k["max_von_mises_stress"], "von_mises_stress"),
        ("Maximum top angle", k["max_top_angle"], "angle"),
        ("Maximum bottom angle", k["max_bottom_angle"], "angle"),
        ("Maximum effective tension", k["max_effective_tension"], "effective_tension"),
        ("Minimum effective tension", k["min_effective_tension"], "effective_tension"),
        ("Maximum horizontal displacement", k["max_displacement"], "displacement"),
        ("Time step", result.time_step, "time"),
    )
    report: list[Block] = [Paragraph(text), KeyFigures(rows=rows), TableBlock(statistics)]
    report += [FigureRef(f.name) for f in figures]
    if convergence is not None:
        report += [
            Paragraph(
                "Convergence study: the run repeated with the time step halved and with the "
                "element length halved; the change of each maximum from the base run says how "
                "far the base step and mesh are from converged."
            ),
            TableBlock(convergence),
        ]
    if extremes is not None:
        report += _extremes_report(extremes)
    return Presentation(tables=tuple(tables), figures=figures, report=tuple(report))


def design_envelope(
    case: Case, result: TimeDomainResult, extremes: ExtremeStatistics | None = None
):
    """The station envelope the design checks see (``riser_cli.checks``), over the statistics
    window: effective tension min/max, bending moment max, von Mises max, and the top and
    bottom angles' mean and max (the flex-joint angles; the vessel and the wellhead are taken
    vertical, as in the static analysis, unless the vessel turns a flex-joint top: then the
    angle across the joint; the mean is that of the angle vector, the maximum that of its
    magnitude). The wall tension follows from the effective one (the pressure
    terms do not change in time).

    The extremes are those of the record of the first seed (``criteria.extreme:
    sample_max``), or per station the Gumbel most probable maximum (``mpm``) or 90 % value
    (``p90``) of the seed maxima for the storm duration (``extremes`` needed); the mean
    angles stay those of the first seed's record."""
    env = result.envelopes
    angle = env["angle"]
    top_mean, top_max = result.mean_end_angles[0], float(angle.maximum[0])
    if result.top_joint_angle is not None:  # a flex joint turned by the vessel
        top_mean, top_max = result.top_joint_angle
    t_min, t_max = env["effective_tension"].minimum, env["effective_tension"].maximum
    moment, von_mises = env["bending_moment"].maximum, env["von_mises_stress"].maximum
    bottom_max = float(angle.maximum[-1])
    chosen = case.criteria.extreme
    statistic = ""
    if extremes is not None and chosen != "sample_max":
        t_min = extremes.envelope_values("min_effective_tension", chosen)
        t_max = extremes.envelope_values("max_effective_tension", chosen)
        moment = extremes.envelope_values("max_bending_moment", chosen)
        von_mises = extremes.envelope_values("max_von_mises_stress", chosen)
        top_max, bottom_max = (float(v) for v in extremes.envelope_values("max_angle", chosen))
        statistic = statistic_text(extremes, chosen)
    envelope = response_envelope(
        NAME,
        result.line,
        case.riser,
        effective_tension_min=t_min,
        effective_tension_max=t_max,
        bending_moment_max=moment,
        von_mises_max=von_mises,
        top_angle_mean=top_mean,
        top_angle_max=top_max,
        bottom_angle_mean=result.mean_end_angles[1],
        bottom_angle_max=bottom_max,
    )
    return replace(envelope, statistic=statistic) if statistic else envelope


def statistic_text(extremes: ExtremeStatistics, chosen: str) -> str:
    """``criteria.extreme`` in words: which Gumbel value of how many seeds, for what storm."""
    what = "most probable maximum" if chosen == "mpm" else "90 % non-exceedance value"
    return (
        f"the Gumbel {what} of the maxima of {len(extremes.seeds)} seeds per station, for a "
        f"{extremes.storm_duration:g} s storm (criteria.extreme: {chosen})"
    )


def _plotted_band(frequencies: np.ndarray, density: np.ndarray, fraction: float = 0.999) -> int:
    """Number of leading frequencies a spectrum figure shows.

    Enough to hold ``fraction`` of every station's variance (the sum of its one-sided density
    over equally spaced frequencies), with half as much again for the tail, and at least 20
    points; all of them when nothing is finite or non-zero.
    """
    n = frequencies.size
    finite = np.where(np.isfinite(density), np.abs(density), 0.0)
    total = finite.sum(axis=0)
    if n < 20 or not np.any(total > 0.0):
        return n
    cumulative = np.cumsum(finite[:, total > 0.0], axis=0) / total[total > 0.0]
    edge = int(max(np.searchsorted(col, fraction) for col in cumulative.T))
    top = 1.5 * frequencies[min(edge, n - 1)]
    return int(min(n, max(20, np.searchsorted(frequencies, top, side="right"))))


ANALYSIS = Analysis(
    name=NAME,
    title=TITLE,
    settings=TimeDomainSettings,
    solve=solve,
    assess=assess,
    present=present,
    reports_progress=True,
)
