"""Fatigue assessment of a run: the sea-state runs and the verdict, typed, no layout.

- :func:`frequency_domain_fatigue`: one frequency-domain solve per sea state of the case's
  ``fatigue:`` scatter diagram (the solver of the analysis, the same mesh, settings and static
  mean state), the complex wall-tension and bending-moment amplitudes of each solve turned into
  stress spectra at points around the wall and into narrow-band and Dirlik damage rates
  (:func:`riser_cli.checks.fatigue.fatigue_from_spectra`), summed over the diagram.
- :func:`time_domain_fatigue`: one time-domain simulation per sea state, the stress histories
  at every node rainflow-counted around the wall
  (:func:`riser_cli.checks.fatigue.fatigue_from_histories`).
- :func:`assess_fatigue`: gathers the :class:`~riser_cli.model.checks.FatigueAssessment` of
  every analysis of the run, names the governing one (shortest life of its headline method)
  and gives ``checks.fatigue`` of summary.json (``max_utilisation``,
  ``governing_arc_length_m``, ``governing_analysis``, ``pass``, ``min_fatigue_life_yr``...).

The layout (``fatigue.csv``, plots, report section) is :mod:`riser_cli.pipeline.fatigue`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from riser_cli.case.errors import CaseError, Problem
from riser_cli.checks.envelope import governing_elements
from riser_cli.checks.fatigue import (
    HISTORY_BLOCK_VALUES,
    SECONDS_PER_YEAR,
    FatigueLife,
    SeaStateHistories,
    SeaStateSpectra,
    circumferential_stress,
    fatigue_from_histories,
    fatigue_from_spectra,
)
from riser_cli.model.analyses import (
    FrequencyDomainSettings,
    LumpedMassSettings,
    TimeDomainSettings,
)
from riser_cli.model.case import Case
from riser_cli.model.checks import (
    NOT_EVALUATED,
    FatigueAssessment,
    FatigueCheck,
    FatigueMethodResult,
    FatigueSeaState,
    status_of,
)
from riser_cli.model.criteria import FatigueSettings, SeaState
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.environment import Waves
from riser_cli.physics.current import bin_current
from riser_cli.solvers.frequency_domain import (
    FrequencyDomainError,
    FrequencyDomainResult,
    solve_frequency_domain,
)
from riser_cli.solvers.lumped_mass import LumpedMassResult, solve_lumped_mass
from riser_cli.solvers.time_domain import TimeDomainResult, solve_time_domain

NAME = "fatigue"
TITLE = "Fatigue"

#: S-N environments in the report.
ENVIRONMENT_LABELS = {
    "air": "in air",
    "seawater_cp": "seawater with cathodic protection",
    "free_corrosion": "free corrosion",
}

#: Method labels in the report.
METHOD_LABELS = {
    "narrow_band": "narrow band (Rayleigh)",
    "dirlik": "Dirlik (1985)",
    "rainflow": "rainflow (ASTM E1049)",
}


def fatigue_sea_states(case: Case) -> tuple[SeaState, ...]:
    """The sea states of the fatigue assessment: the scatter diagram, or the case's sea state.

    Without a ``scatter_diagram`` the case's own waves count as one sea state of probability 1
    (an empty tuple when the case has no waves).
    """
    settings = case.fatigue
    if settings is not None and settings.scatter_diagram:
        return with_currents(settings.scatter_diagram, settings)
    waves = case.environment.waves
    if waves is None:
        return ()
    return with_currents((SeaState(waves.height, waves.period, 1.0, waves.heading),), settings)


def with_currents(
    cells: tuple[SeaState, ...], settings: FatigueSettings | None
) -> tuple[SeaState, ...]:
    """Every sea state with every long-term current profile of ``fatigue.current_profiles``
    (the sea states, sea state by sea state, when there are none).

    The joint probability is the product ``p_sea p_current``: the current is taken independent
    of the waves (a joint wave-current table is not read; a correlated current would need one).
    """
    if settings is None or not settings.current_profiles:
        return cells
    return tuple(
        replace(cell, probability=cell.probability * b.probability, current=b)
        for cell in cells
        for b in settings.current_profiles
    )


def _cell_path(fatigue: FatigueSettings, index: int) -> tuple:
    """YAML path of fatigue cell ``index`` of :func:`with_currents` (sea state major, current
    profile minor): its scatter-diagram row, else its current profile, else the case's waves."""
    profiles = len(fatigue.current_profiles)
    if fatigue.scatter_diagram:
        return ("fatigue", "scatter_diagram", index // profiles if profiles else index)
    if profiles:
        return ("fatigue", "current_profiles", index % profiles)
    return ("environment", "waves")


def source_notes(fatigue: FatigueSettings) -> list[str]:
    """Report notes on where the sea states came from: a scatter file, current profiles."""
    notes = [fatigue.scatter_source] if fatigue.scatter_source else []
    if fatigue.current_profiles:
        notes.append(
            f"Every sea state runs with each of the {len(fatigue.current_profiles)} long-term "
            "current profiles (fatigue.current_profiles), the joint probability the product of "
            "the two (current and waves taken independent); the damage is the probability-"
            "weighted sum over the pairs."
        )
    return notes


def cell_case(case: Case, cell: SeaState, waves: Waves | None) -> Case:
    """The case of one fatigue sea state: ``waves``, and the cell's current profile
    (:func:`riser_cli.physics.current.bin_current`) when it has one."""
    environment = replace(case.environment, waves=waves)
    if cell.current is not None:
        try:
            current = bin_current(case.environment.current, cell.current, environment.water_depth)
        except ValueError as exc:
            raise CaseError(
                [Problem(str(exc), path=("fatigue", "current_profiles"), hint="give scale")]
            ) from None
        environment = replace(environment, current=current)
    return replace(case, environment=environment)


def cell_waves(case: Case, cell: SeaState) -> Waves:
    """The waves of one scatter-diagram cell.

    The case's spectrum type (JONSWAP or Pierson-Moskowitz) with the cell's Hs, Tp and heading
    (and the case's directional spreading); JONSWAP when the case's waves are regular, a table
    or absent. A multi-directional sea is its own sea state without a scatter diagram; a
    scatter cell takes its largest partition's spectrum and spreading. Components, seed,
    discretisation and period range are the case's (JONSWAP gamma too when the case gives one;
    otherwise DNV-RP-C205 3.5.5.5 from each cell's Hs and Tp).
    """
    waves = case.environment.waves
    heading = cell.heading
    if heading is None:
        heading = waves.heading if waves is not None else 0.0
    if waves is not None and waves.type == "combined":
        if (cell.hs, cell.tp, heading) == (waves.height, waves.period, waves.heading):
            return waves  # the case's own sea state (no scatter diagram)
        # a scatter cell is one spectrum: the largest partition's, with its spreading
        waves = max(waves.partitions, key=lambda p: p.height)
    if waves is not None and waves.type in ("jonswap", "pierson_moskowitz"):
        return replace(waves, height=cell.hs, period=cell.tp, heading=heading)
    template = waves or Waves(type="jonswap", height=cell.hs, period=cell.tp)
    return Waves(
        type="jonswap",
        height=cell.hs,
        period=cell.tp,
        heading=heading,
        components=template.components if template.type != "regular" else 200,
        seed=template.seed,
        discretisation=template.discretisation,
    )


def headline_method(settings: FatigueSettings, available: tuple[str, ...]) -> tuple[str, str]:
    """The method the summary uses, and a note on the choice.

    ``fatigue.method: rainflow`` (the default) names the counting of time histories; a
    frequency-domain assessment has none, and Dirlik's distribution of rainflow ranges
    stands for it.
    """
    if settings.method in available:
        return settings.method, ""
    if settings.method == "rainflow" and "dirlik" in available:
        return "dirlik", (
            "fatigue.method is rainflow (time histories); in the frequency domain Dirlik's "
            "rainflow-range distribution stands for it"
        )
    return available[0], f"fatigue.method {settings.method} is not available here"


def _section_arrays(line):
    """A_s, I, D_o and wall thickness per node, of the element that governs the stress."""
    el = governing_elements(line)
    d_o, d_i, area, inertia = line.node_tube(el)  # the local tube (a taper's)
    return (area, inertia, d_o, 0.5 * (d_o - d_i))


def section_curves(case: Case, line) -> list[str | None]:
    """Per node of a beam line, the S-N curve of the section whose element governs its stress
    (``sections[i].sn_curve``; None = the fatigue settings')."""
    sections = case.riser.sections
    element_section = line.mesh.element_section[governing_elements(line)]
    return [sections[int(i)].sn_curve for i in element_section]


def assessment_from_lives(
    analysis: str,
    arc_length,
    elevation,
    lives: dict[str, FatigueLife],
    settings: FatigueSettings,
    sea_states: tuple[FatigueSeaState, ...],
    notes: tuple[str, ...] = (),
) -> FatigueAssessment:
    """A :class:`FatigueAssessment` from the :class:`FatigueLife` of each method (SI inside).

    The hook the time-domain analysis calls with ``{"rainflow": fatigue_from_histories(...)}``.
    """
    methods = []
    for name, life in lives.items():
        cells = life.sea_state_damage_per_year
        methods.append(
            FatigueMethodResult(
                method=name,
                damage_rate=np.asarray(life.damage_per_year, float) / SECONDS_PER_YEAR,
                life=np.asarray(life.life, float) * SECONDS_PER_YEAR,
                utilisation=np.asarray(life.utilisation, float),
                worst_angle=life.worst_angle,
                sea_state_damage_rate=None if cells is None else cells / SECONDS_PER_YEAR,
            )
        )
    headline, note = headline_method(settings, tuple(lives))
    return FatigueAssessment(
        analysis=analysis,
        arc_length=np.asarray(arc_length, float),
        elevation=np.asarray(elevation, float),
        methods=tuple(methods),
        headline=headline,
        sea_states=tuple(sea_states),
        design_fatigue_factor=float(settings.design_fatigue_factor),
        design_life_years=float(settings.design_life),
        notes=tuple(notes) + ((note,) if note else ()),
    )


def _on_stations(values: np.ndarray, nodes: np.ndarray, stations: np.ndarray) -> np.ndarray:
    """Complex per-node amplitudes (axis 0 = nodes) at other stations, linear in arc length."""
    if nodes.shape == stations.shape and np.array_equal(nodes, stations):
        return values
    flat = np.asarray(values).reshape(nodes.size, -1)
    out = np.empty((stations.size, flat.shape[1]), dtype=flat.dtype)
    for j in range(flat.shape[1]):
        column = flat[:, j]
        real = np.interp(stations, nodes, column.real)
        out[:, j] = (
            real + 1j * np.interp(stations, nodes, column.imag) if np.iscomplexobj(column) else real
        )
    return out.reshape((stations.size,) + np.asarray(values).shape[1:])


def frequency_domain_fatigue(
    case: Case, settings: FrequencyDomainSettings, result: FrequencyDomainResult
) -> tuple[FatigueAssessment | None, tuple[Diagnostic, ...]]:
    """Spectral fatigue of the frequency-domain analysis over the case's sea states.

    Parameters
    ----------
    case : Case
        With ``case.fatigue`` set.
    settings : FrequencyDomainSettings
        The analysis settings; every sea state is solved with them (first method that ran).
    result : FrequencyDomainResult
        The analysis of the case's own sea state (also the answer for a cell equal to it).

    Returns
    -------
    assessment : FatigueAssessment or None
        None when fatigue cannot be assessed (a regular wave and no scatter diagram, or no
        method ran).
    warnings : tuple of Diagnostic
    """
    fatigue = case.fatigue
    if fatigue is None:
        raise ValueError("the fatigue assessment needs case.fatigue")
    waves = case.environment.waves
    if not result.methods:
        return None, ()
    if not fatigue.scatter_diagram and (waves is None or waves.is_regular):
        return None, (
            Diagnostic(
                "fatigue-needs-random-sea",
                "fatigue is not assessed by the frequency domain: the case's sea is "
                + ("still water" if waves is None else "a regular wave")
                + " and fatigue: has no scatter_diagram",
                "This warning appears because spectral fatigue (narrow band, Dirlik) needs a "
                "random sea; give fatigue.scatter_diagram (Hs, Tp, probability) or an "
                "irregular environment.waves.",
                source=NAME,
            ),
        )
    method = result.methods[0].method
    cell_settings = replace(settings, methods=(method,), spectrum_stations=())
    cells = fatigue_sea_states(case)
    problem = result.problem
    spectra = []
    stats = []
    seen = {(w.code, w.message) for w in result.warnings}
    warnings: list[Diagnostic] = []
    for index, cell in enumerate(cells):
        cell_case_waves = cell_waves(case, cell) if fatigue.scatter_diagram else waves
        if cell_case_waves is None:  # still water without a scatter diagram returned above
            raise ValueError("a fatigue sea state needs waves")
        this_case = cell_case(case, cell, cell_case_waves)
        if this_case.environment == case.environment:
            solved = result
        else:
            try:
                solved = solve_frequency_domain(this_case, cell_settings)
            except FrequencyDomainError as exc:
                path = _cell_path(fatigue, index)
                raise CaseError(
                    [
                        Problem(
                            f"fatigue sea state {index + 1} (Hs {cell.hs:g} m, Tp {cell.tp:g} s): "
                            f"{exc}",
                            path=path,
                            hint=exc.hint,
                        )
                    ]
                ) from None
            for w in solved.warnings:
                if (w.code, w.message) not in seen:
                    seen.add((w.code, w.message))
                    warnings.append(
                        replace(w, message=f"fatigue sea state {index + 1}: {w.message}")
                    )
        m = solved.method(method)
        # the automatic mesh refines the wave zone for each sea state's own period: the
        # amplitudes go to the case solve's stations (linear in arc length, where they vary
        # smoothly; the stations at section ends and MWL are common to both meshes)
        nodes = solved.problem.line.mesh.nodes
        spectra.append(
            SeaStateSpectra(
                hs=cell.hs,
                tp=cell.tp,
                probability=cell.probability,
                frequency=solved.problem.omega / (2.0 * math.pi),
                wall_tension=_on_stations(m.tension, nodes, problem.line.mesh.nodes),
                moment=_on_stations(m.moment, nodes, problem.line.mesh.nodes),
            )
        )
        stats.append(float(cell_case_waves.heading))
    area, inertia, d_o, wall = _section_arrays(problem.line)
    lives, rates = fatigue_from_spectra(
        fatigue, spectra, area, inertia, d_o, wall, section_curves(case, problem.line)
    )
    sea_states = []
    for cell, heading, r in zip(cells, stats, rates, strict=True):
        worst = np.argmax(r.stress_std, axis=1)
        stations = np.arange(worst.size)
        sea_states.append(
            FatigueSeaState(
                hs=cell.hs,
                tp=cell.tp,
                probability=cell.probability,
                heading=heading,
                stress_std=r.stress_std[stations, worst],
                zero_crossing_period=r.zero_crossing_period[stations, worst],
            )
        )
    gamma_note = (
        "the case's JONSWAP gamma"
        if waves is not None and waves.type == "jonswap" and waves.gamma is not None
        else "gamma from DNV-RP-C205 3.5.5.5 per cell"
    )
    kind = (
        "Pierson-Moskowitz"
        if waves is not None and waves.type == "pierson_moskowitz"
        else f"JONSWAP ({gamma_note})"
    )
    notes = [
        f"One frequency-domain solve ({method}) per sea state about the static mean state, with "
        "the drag linearised for that sea state; current, offset and vessel motion as in the case.",
        "Stress at each point around the wall: dynamic wall tension / A_s plus the bending "
        "stress of the two planes' moments, (M^x cos theta + M^y sin theta) D_o / (2 I), with "
        "the section that carries the larger bending stress at a change of section; spectral "
        "moments summed over the wave components.",
    ]
    if fatigue.scatter_diagram:
        notes.append(
            f"Scatter-diagram sea states: {kind} spectra with each cell's Hs, Tp (and heading), "
            "the case's components, seed and discretisation."
        )
    else:
        notes.append("No scatter diagram: the case's sea state with probability 1.")
    notes += source_notes(fatigue)
    assessment = assessment_from_lives(
        "frequency_domain",
        problem.nodes,
        problem.line.elevation,
        lives,
        fatigue,
        tuple(sea_states),
        tuple(notes),
    )
    return assessment, tuple(warnings)


#: Samples per peak period of the stress histories a fatigue simulation records by default: a
#: sine sampled 40 times a cycle keeps its range within 0.3 % (cos(pi / 40)), its damage
#: within 1 % for S-N slopes up to 5.
FATIGUE_SAMPLES_PER_PERIOD = 40


def _fatigue_settings(settings, period: float):
    """The time-domain settings of a fatigue simulation: stress histories at every node
    (``history_every_station``), sampled ``history_interval`` or Tp / 40 (at most 0.1 s), no
    convergence study."""
    interval = settings.history_interval
    if interval is None and math.isfinite(period) and period > 0.0:
        interval = min(0.1, period / FATIGUE_SAMPLES_PER_PERIOD)
    return replace(
        settings,
        history_every_station=True,
        history_stations=(),
        history_interval=interval,
        convergence_study=False,
    )


def _case_period(case: Case) -> float:
    """Peak (or wave / motion) period of the case's own loading [s]; nan without one."""
    waves = case.environment.waves
    if waves is not None and math.isfinite(waves.period):
        return float(waves.period)
    period = getattr(case.vessel.motion, "period", None)
    return float(period) if period else math.nan


def _history_statistics(states, area, inertia, d_o, n_points):
    """Per cell, the largest standard deviation of the stress around the wall at each station
    and its zero-up-crossing period (counted about the mean) [Pa], [s]."""
    out = []
    for state in states:
        n_t, n_s = np.shape(state.wall_tension)
        std = np.zeros(n_s)
        period = np.full(n_s, np.nan)
        block = max(1, HISTORY_BLOCK_VALUES // max(1, n_t))
        for j0 in range(0, n_s, block):
            j = slice(j0, min(n_s, j0 + block))
            stress = circumferential_stress(
                state.wall_tension[:, j],
                state.moment_x[:, j],
                state.moment_y[:, j],
                area[j],
                inertia[j],
                d_o[j],
                n_points,
            )
            deviation = stress - stress.mean(axis=0)
            sigma = deviation.std(axis=0)
            worst = np.argmax(sigma, axis=1)
            rows = np.arange(worst.size)
            std[j] = sigma[rows, worst]
            x = deviation[:, rows, worst]
            crossings = np.count_nonzero((x[:-1] < 0.0) & (x[1:] >= 0.0), axis=0)
            with np.errstate(divide="ignore", invalid="ignore"):
                period[j] = np.where(crossings > 0, state.duration / crossings, np.nan)
        out.append((std, period))
    return out


def _new_warnings(
    found: Sequence[Diagnostic], seen: set[tuple[str, str]], label: str
) -> list[Diagnostic]:
    """The warnings of a fatigue simulation not seen before (``seen`` updated), each message
    prefixed with the run's ``label``."""
    out = []
    for w in found:
        if (w.code, w.message) not in seen:
            seen.add((w.code, w.message))
            out.append(replace(w, message=f"{label}: {w.message}"))
    return out


def _simulated_cells(case: Case) -> tuple[tuple[SeaState, ...], list[Case], list[float]]:
    """The sea states a simulation-based fatigue runs (the scatter diagram's cells, or the
    case's own sea state with probability 1), the case of each and its period [s]."""
    fatigue = case.fatigue
    waves = case.environment.waves
    if fatigue is not None and fatigue.scatter_diagram:
        cells = with_currents(tuple(fatigue.scatter_diagram), fatigue)
        cell_cases = [cell_case(case, c, cell_waves(case, c)) for c in cells]
        return cells, cell_cases, [c.tp for c in cells]
    hs = waves.height if waves is not None else 0.0
    period = _case_period(case)
    own = SeaState(hs, period, 1.0, waves.heading if waves is not None else None)
    cells = with_currents((own,), fatigue)
    return cells, [cell_case(case, c, waves) for c in cells], [period] * len(cells)


def time_domain_fatigue(
    case: Case,
    settings: TimeDomainSettings,
    result: TimeDomainResult,
    progress: Callable[[float, float], None] | None = None,
) -> tuple[FatigueAssessment | None, tuple[Diagnostic, ...]]:
    """Rainflow fatigue of the time-domain analysis over the case's sea states.

    One simulation per sea state of :func:`fatigue_sea_states` (the analysis's settings, with
    the stress histories recorded at every node, see :func:`_fatigue_settings`); the case's own
    run stands for a cell equal to its sea state when it recorded every node. Per cell, the
    statistics window's wall tension and the moments of the two planes become the axial stress
    at ``fatigue.circumferential_points`` around the wall, rainflow-counted (ASTM E1049) and
    summed with Miner's rule on the S-N curve (DNV-RP-C203), then weighted by the cells'
    probabilities (:func:`riser_cli.checks.fatigue.fatigue_from_histories`). Without a scatter
    diagram the case's own loading (waves, vessel motion, vortex lift) is one state of
    probability 1, so a regular wave or a harmonic vessel motion also gives a fatigue life.

    Parameters
    ----------
    case : Case
        With ``case.fatigue`` set.
    settings : TimeDomainSettings
    result : TimeDomainResult
        The analysis of the case's own loading.
    progress : callable or None
        ``progress(t, t_end)`` of each simulation.

    Returns
    -------
    assessment : FatigueAssessment or None
    warnings : tuple of Diagnostic
        Of the fatigue simulations (their sea state named), not already in ``result``.
    """
    fatigue = case.fatigue
    if fatigue is None:
        raise ValueError("the fatigue assessment needs case.fatigue")
    seen = {(w.code, w.message) for w in result.warnings}
    warnings: list[Diagnostic] = []
    cells, cell_cases, periods = _simulated_cells(case)
    states, headings = [], []
    for index, (cell, cell_case, period) in enumerate(zip(cells, cell_cases, periods, strict=True)):
        own = cell_case.environment == case.environment
        if own and settings.history_every_station:
            solved = result
        else:
            solved = solve_time_domain(
                cell_case, _fatigue_settings(settings, period), progress=progress
            )
            label = (
                f"fatigue sea state {index + 1}"
                if len(cells) > 1 or fatigue.scatter_diagram
                else "fatigue run"
            )
            warnings += _new_warnings(solved.warnings, seen, label)
        histories = stress_histories(solved)
        states.append(histories.sea_state(cell.hs, cell.tp, cell.probability))
        cell_waves_ = cell_case.environment.waves
        headings.append(float(cell_waves_.heading) if cell_waves_ is not None else 0.0)
    line = result.line
    area, inertia, d_o = histories.steel_area, histories.second_moment, histories.outer_diameter
    wall = histories.wall_thickness
    node_curves = section_curves(case, solved.line)
    curves = [node_curves[int(j)] for j in solved.history_nodes]
    life = fatigue_from_histories(fatigue, states, area, inertia, d_o, wall, curves)
    statistics = _history_statistics(states, area, inertia, d_o, fatigue.circumferential_points)
    sea_states = tuple(
        FatigueSeaState(
            hs=cell.hs,
            tp=cell.tp,
            probability=cell.probability,
            heading=heading,
            stress_std=std,
            zero_crossing_period=tz,
        )
        for cell, heading, (std, tz) in zip(cells, headings, statistics, strict=True)
    )
    window = states[0].duration
    notes = [
        "One time-domain simulation per sea state (the analysis's scheme, time step, mesh, "
        "duration and ramp), the stress histories of the statistics window at every node: "
        f"{window:.0f} s per sea state"
        + (" (the case's own run)." if len(cells) == 1 and settings.history_every_station else "."),
        "Stress at each point around the wall: wall tension / A_s plus the bending stress of the "
        "two planes' moments, (M^x cos theta + M^y sin theta) D_o / (2 I), with the section that "
        "carries the larger bending stress at a change of section; rainflow counting (ASTM "
        "E1049) of each point's history, Miner's sum on the S-N curve.",
    ]
    if fatigue.scatter_diagram:
        notes.append(
            "Scatter-diagram sea states: each cell's Hs, Tp (and heading) with the case's "
            "spectrum type, components, seed and discretisation; current, offset and vessel "
            "motion as in the case. A short window under-counts the rare large cycles: compare "
            "the damage of two durations (or seeds) before relying on it."
        )
    else:
        notes.append("No scatter diagram: the case's own loading with probability 1.")
    notes += source_notes(fatigue)
    assessment = assessment_from_lives(
        "time_domain",
        line.mesh.nodes,
        line.elevation,
        {"rainflow": life},
        fatigue,
        sea_states,
        tuple(notes),
    )
    return assessment, tuple(warnings)


def _lumped_fatigue_settings(settings: LumpedMassSettings, period: float) -> LumpedMassSettings:
    """The lumped-mass settings of a fatigue simulation: the histories sampled every
    ``output_interval`` or Tp / 40 (at most 0.1 s; every step when the step is longer)."""
    interval = settings.output_interval
    if interval is None and math.isfinite(period) and period > 0.0:
        interval = min(0.1, period / FATIGUE_SAMPLES_PER_PERIOD)
    return replace(settings, output_interval=interval, history_arc_lengths=())


def _lumped_sections(line) -> tuple[np.ndarray, ...]:
    """A_s, I, D_o, wall thickness and section index per node of a lumped line: at a change of
    section those of the segment with the larger outer-fibre factor ``D_o / (2 I)`` (the
    thinner wall carries the larger bending stress, as :func:`governing_elements`)."""
    n = line.arc_length.size
    # node k carries the section of segment k (the bottom node that of the last segment)
    seg = np.minimum(np.arange(n - 1), n - 2)
    below = np.minimum(np.arange(n), n - 2)
    above = np.maximum(np.arange(n) - 1, 0)
    factor = line.outer_diameter[seg] / (2.0 * line.second_moment[seg])
    use = np.where(factor[above] > factor[below], above, below)
    wall = 0.5 * (line.outer_diameter - line.inner_diameter)
    return (
        line.steel_area[use],
        line.second_moment[use],
        line.outer_diameter[use],
        wall[use],
        line.segment_section[use],
    )


def lumped_mass_fatigue(
    case: Case,
    settings: LumpedMassSettings,
    result: LumpedMassResult,
) -> tuple[FatigueAssessment | None, tuple[Diagnostic, ...]]:
    """Rainflow fatigue of the lumped-mass line (the touch-down zone of a catenary) over the
    case's sea states.

    As :func:`time_domain_fatigue`: one lumped-mass simulation per sea state of
    :func:`fatigue_sea_states` (the analysis's settings, the histories sampled as
    :func:`_lumped_fatigue_settings`; the case's own run stands for a cell equal to its sea
    state), the wall tension and the two bending moments at every node
    (:class:`riser_cli.solvers.lumped_mass.StressHistory`) turned into the axial stress at
    ``fatigue.circumferential_points`` around the wall, rainflow-counted (ASTM E1049), Miner's
    sum on each node's section's S-N curve (DNV-RP-C203), weighted by the cells' probabilities
    (:func:`riser_cli.checks.fatigue.fatigue_from_histories`). None when the analysis has no
    dynamics (``duration: 0``).
    """
    fatigue = case.fatigue
    if fatigue is None:
        raise ValueError("the fatigue assessment needs case.fatigue")
    if settings.duration <= 0.0:
        return None, ()
    seen = {(w.code, w.message) for w in result.warnings}
    warnings: list[Diagnostic] = []
    cells, cell_cases, periods = _simulated_cells(case)
    states, headings = [], []
    for index, (cell, cell_case, period) in enumerate(zip(cells, cell_cases, periods, strict=True)):
        own = cell_case.environment == case.environment
        if own and result.stress is not None:
            solved = result
        else:
            solved = solve_lumped_mass(
                cell_case, _lumped_fatigue_settings(settings, period), stress_histories=True
            )
            label = (
                f"fatigue sea state {index + 1}"
                if len(cells) > 1 or fatigue.scatter_diagram
                else "fatigue run"
            )
            warnings += _new_warnings(solved.warnings, seen, label)
        history = solved.stress
        if history is None:
            raise AssertionError("solve_lumped_mass(stress_histories=True) records the stresses")
        states.append(
            SeaStateHistories(
                cell.hs,
                cell.tp,
                cell.probability,
                history.wall_tension,
                history.moment_x,
                history.moment_y,
                history.duration,
            )
        )
        cell_waves_ = cell_case.environment.waves
        headings.append(float(cell_waves_.heading) if cell_waves_ is not None else 0.0)
    line = result.line
    area, inertia, d_o, wall, section = _lumped_sections(line)
    curves = [case.riser.sections[int(i)].sn_curve for i in section]
    life = fatigue_from_histories(fatigue, states, area, inertia, d_o, wall, curves)
    statistics = _history_statistics(states, area, inertia, d_o, fatigue.circumferential_points)
    sea_states = tuple(
        FatigueSeaState(
            hs=cell.hs,
            tp=cell.tp,
            probability=cell.probability,
            heading=heading,
            stress_std=std,
            zero_crossing_period=tz,
        )
        for cell, heading, (std, tz) in zip(cells, headings, statistics, strict=True)
    )
    notes = [
        "One lumped-mass simulation per sea state (the analysis's scheme, time step, segments, "
        f"duration and ramp), the stress histories of the statistics window at every node: "
        f"{states[0].duration:.0f} s per sea state.",
        "Stress at each point around the wall: wall tension / A_s plus the bending stress of the "
        "hinge moment's two components on axes normal to the static line, with the segment that "
        "carries the larger bending stress at a change of section; rainflow counting (ASTM "
        "E1049) of each point's history, Miner's sum on the node's section's S-N curve.",
    ]
    if fatigue.scatter_diagram:
        notes.append(
            "Scatter-diagram sea states: each cell's Hs, Tp (and heading) with the case's "
            "spectrum type, components, seed and discretisation; current, offset and vessel "
            "motion as in the case. One 600 s window of a random sea scatters its damage by "
            "some 25 % between seeds (docs/lumped_mass.md): give 1800 s or more, or compare "
            "seeds, before relying on it."
        )
    else:
        notes.append("No scatter diagram: the case's own loading with probability 1.")
    notes += source_notes(fatigue)
    assessment = assessment_from_lives(
        "lumped_mass",
        line.arc_length,
        result.static.position[:, 2],
        {"rainflow": life},
        fatigue,
        sea_states,
        tuple(notes),
    )
    return assessment, tuple(warnings)


@dataclass(frozen=True)
class StressHistories:
    """Stress resultants of a time-domain run at its history stations, for fatigue.

    :func:`time_domain_fatigue` runs one simulation per scatter-diagram cell, then
    ``stress_histories(result).sea_state(hs, tp, probability)`` gives its
    :class:`~riser_cli.checks.fatigue.SeaStateHistories` for
    :func:`riser_cli.checks.fatigue.fatigue_from_histories`. Over the statistics window only (the ramp left out), every
    ``history_interval`` (default every step, at most 0.1 s apart), at the history stations
    (the top, ``history_stations``, the bottom; every node with ``history_every_station:
    true``).

    Attributes
    ----------
    arc_length : ndarray (n_s,)
        Stations [m].
    times : ndarray (n_t,)
        [s].
    wall_tension : ndarray (n_t, n_s)
        True wall tension [N] (static plus the heave-driven change).
    moment_x, moment_y : ndarray (n_t, n_s)
        Bending moments about the x and y axes [N*m], as ``fatigue.circumferential_stress``
        takes them: about x = the moment of the deflection in y (EI v_y''), about y = minus
        that of the deflection in x (-EI v_x''), so that the stress at the angle theta from x
        is ``T / A + (EI v_x'' cos(theta) + EI v_y'' sin(theta)) r_o / I``.
    duration : float
        Time the window covers [s] (samples times the interval).
    steel_area, second_moment, outer_diameter, wall_thickness : ndarray (n_s,)
        Section of each station [m^2], [m^4], [m], [m]: at a change of section the one that
        carries the larger bending stress, as in the frequency-domain fatigue.
    """

    arc_length: np.ndarray
    times: np.ndarray
    wall_tension: np.ndarray
    moment_x: np.ndarray
    moment_y: np.ndarray
    duration: float
    steel_area: np.ndarray
    second_moment: np.ndarray
    outer_diameter: np.ndarray
    wall_thickness: np.ndarray

    def sea_state(self, hs: float, tp: float, probability: float) -> SeaStateHistories:
        """The histories as one scatter-diagram cell (Hs [m], Tp [s], probability [-])."""
        return SeaStateHistories(
            hs, tp, probability, self.wall_tension, self.moment_x, self.moment_y, self.duration
        )


def stress_histories(result: TimeDomainResult) -> StressHistories:
    """The per-station stress resultants of ``result`` for fatigue (see :class:`StressHistories`)."""
    nodes = result.history_nodes
    times = result.history_times
    window = times >= result.statistics_start - 1e-9
    t = times[window]
    interval = float(np.median(np.diff(times))) if times.size > 1 else result.time_step
    line = result.line
    area, inertia, d_o, wall = (a[nodes] for a in _section_arrays(line))
    h = result.histories
    return StressHistories(
        arc_length=line.mesh.nodes[nodes],
        times=t,
        wall_tension=h["wall_tension"][window],
        moment_x=h["bending_moment_y"][window],
        moment_y=-h["bending_moment_x"][window],
        duration=float(t.size * interval),
        steel_area=area,
        second_moment=inertia,
        outer_diameter=d_o,
        wall_thickness=wall,
    )


#: Name of the VIV analysis' fatigue assessment, and of the wave + VIV sum.
VIV_ANALYSIS = "viv"
COMBINED_ANALYSIS = "combined"


def combined_assessment(wave: FatigueAssessment, viv: FatigueAssessment) -> FatigueAssessment:
    """Wave and VIV damage summed at each station (DNV-RP-F204: the damage of all cyclic loads
    adds), on the wave analysis' stations.

    The headline methods' damage rates add (the VIV rate interpolated linearly in arc length
    onto the wave stations); each is the worst point around the wall of its own load, so the
    sum is an upper bound of the damage at any one point.
    """
    w, v = wave.governing, viv.governing
    rate = np.asarray(w.damage_rate, float) + np.interp(
        wave.arc_length, viv.arc_length, np.asarray(v.damage_rate, float)
    )
    with np.errstate(divide="ignore"):
        life = np.where(rate > 0.0, 1.0 / np.where(rate > 0.0, rate, 1.0), np.inf)
    years = wave.design_fatigue_factor * wave.design_life_years
    method = FatigueMethodResult(
        method=f"{w.method}+{v.method}",
        damage_rate=rate,
        life=life,
        utilisation=rate * SECONDS_PER_YEAR * years,
        worst_angle=None,
    )
    return FatigueAssessment(
        analysis=COMBINED_ANALYSIS,
        arc_length=np.asarray(wave.arc_length, float),
        elevation=np.asarray(wave.elevation, float),
        methods=(method,),
        headline=method.method,
        sea_states=(),
        design_fatigue_factor=wave.design_fatigue_factor,
        design_life_years=wave.design_life_years,
        notes=(
            f"Wave ({wave.analysis}, {w.method}) and VIV ({v.method}) damage summed at each "
            "station; the worst points around the wall of the two may differ, so the sum is "
            "conservative.",
        ),
    )


# --- the section of the run ----------------------------------------------------------------


def _life_years(seconds: float) -> float | None:
    return None if not math.isfinite(seconds) else float(seconds / SECONDS_PER_YEAR)


def _entry(a: FatigueAssessment, m: FatigueMethodResult) -> dict:
    i = m.governing_index
    return {
        "min_fatigue_life_yr": _life_years(float(m.life[i])),
        "min_fatigue_life_arc_length_m": float(a.arc_length[i]),
        "max_utilisation": float(m.utilisation[i]),
    }


def assess_fatigue(
    case: Case, assessments: Sequence[FatigueAssessment], ran: Sequence[str]
) -> FatigueCheck | None:
    """The fatigue verdict of a run from the analyses' ``assessments`` (``ran``: the names of
    the analyses run); None without a ``fatigue:`` block."""
    settings = case.fatigue
    if settings is None:
        return None
    assessments = tuple(assessments)
    if not assessments:
        # nothing was computed: not a pass (pass null, status "not evaluated")
        if set(ran) & {"frequency_domain", "time_domain"}:
            reason = (
                "the frequency_domain or time_domain analysis of this case gives no stress "
                "ranges for fatigue (see its warnings)"
            )
        else:
            reason = (
                "no analysis of this case gives stress ranges for fatigue: add "
                "frequency_domain or time_domain (or give lumped_mass a duration)"
            )
        summary: dict[str, Any] = {
            "max_utilisation": None,
            "pass": None,
            "status": NOT_EVALUATED,
            "reason": reason,
        }
        warning = Diagnostic(
            "fatigue-not-assessed",
            f"the case has a fatigue: block but fatigue is not evaluated: {reason}",
            "This warning appears because fatigue needs the stress spectra of "
            "analyses.frequency_domain in a random sea (or with a scatter diagram) or the "
            "stress histories of analyses.time_domain or analyses.lumped_mass (with a "
            "duration); static and the other analyses give none.",
            source=NAME,
        )
        return FatigueCheck(assessments, None, summary, (warning,))

    def shortest(a: FatigueAssessment) -> float:
        g = a.governing
        return float(g.life[g.governing_index])

    viv = [a for a in assessments if a.analysis == VIV_ANALYSIS]
    waves = [a for a in assessments if a.analysis != VIV_ANALYSIS]
    if viv and waves:
        assessments += (combined_assessment(min(waves, key=shortest), viv[0]),)
    governing = min(assessments, key=shortest)
    head = governing.governing
    i = head.governing_index
    required_years = governing.design_fatigue_factor * governing.design_life_years
    passed = bool(all(float(np.max(a.governing.utilisation)) <= 1.0 for a in assessments))
    summary = {
        "max_utilisation": float(head.utilisation[i]),
        "governing_arc_length_m": float(governing.arc_length[i]),
        "governing_analysis": governing.analysis,
        "pass": passed,
        "status": status_of(passed),
        "method": governing.headline,
        "min_fatigue_life_yr": _life_years(float(head.life[i])),
        "min_fatigue_life_arc_length_m": float(governing.arc_length[i]),
        "required_life_yr": required_years,
        "design_fatigue_factor": governing.design_fatigue_factor,
        "design_life_yr": governing.design_life_years,
        "sea_states": max(len(a.sea_states) for a in assessments),
    }
    if viv:
        summary["viv_damage_included"] = True
    for a in assessments:
        target = summary if len(assessments) == 1 else summary.setdefault(a.analysis, {})
        for m in a.methods:
            target[m.method] = _entry(a, m)

    warnings: tuple[Diagnostic, ...] = ()
    if not passed:
        warnings = (
            Diagnostic(
                "design-check-failed",
                f"fatigue fails: the shortest life {summary['min_fatigue_life_yr']:.3g} years "
                f"is below DFF x design life = {required_years:g} years",
                "This warning appears because the fatigue utilisation exceeds 1; see the "
                "fatigue section of report.md.",
                source=NAME,
            ),
        )
    return FatigueCheck(assessments, governing, summary, warnings)
