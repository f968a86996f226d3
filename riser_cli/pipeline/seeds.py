"""Several seeds of one random sea in the time domain, and their extreme statistics.

``analyses.time_domain.seeds`` runs the same sea state with other wave seeds
(docs/extreme-statistics.md). The analysis' own run (:func:`riser_cli.pipeline.analyses.
time_domain.solve`) is the first seed; :func:`seed_records` runs the others and keeps of each
what the statistics need (:class:`SeedRecord`: the per-station maxima and the peaks of the
recorded histories), and :func:`extreme_statistics` fits them:

- per station and response, the maxima per seed, their mean and standard deviation, a Gumbel
  fit by the method of moments (:func:`riser_cli.numerics.extremes.gumbel_moments`) carried
  from the simulated window to the storm duration (location + scale ln(T_storm / T_record)),
  its most probable maximum (mode) and 90 % non-exceedance value;
- at the history stations, a Weibull fit of the peaks over mean + ``pot_threshold`` sigma of
  all seeds pooled (:func:`riser_cli.numerics.extremes.weibull_over_threshold`), whose most
  probable storm maximum is the second estimate.

Parallel runs. The seeds are independent simulations, mapped over by a ``SeedMap``
(``seed_map(function, seeds) -> list``, the order of ``seeds`` kept): :func:`serial_map` in the
process, or :func:`process_map` (a ``spawn`` process pool, ``concurrent.futures``, one process per
core by default). :func:`seed_map_for` picks one from ``settings.workers``: a process that is
itself a pool worker (a batch variant, a dask worker) runs its seeds in turn, since the batch
already fills the cores. Each seed's run is the same deterministic computation wherever it runs,
so the statistics do not depend on the number of workers.
"""

from __future__ import annotations

import math
import multiprocessing
import os
import sys
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, replace
from functools import partial
from typing import TypeVar

import numpy as np

from riser_cli.model.analyses import TimeDomainSettings
from riser_cli.model.case import Case
from riser_cli.numerics.extremes import (
    GumbelFit,
    global_peaks,
    gumbel_moments,
    weibull_over_threshold,
)
from riser_cli.solvers.time_domain import Progress as StepProgress
from riser_cli.solvers.time_domain import TimeDomainResult, solve_time_domain

T = TypeVar("T")
R = TypeVar("R")
#: ``seed_map(function, items) -> [function(item) for item in items]``, in any process.
SeedMap = Callable[[Callable[[T], R], Sequence[T]], list[R]]

#: Non-exceedance probability of the second design value.
P90 = 0.9


@dataclass(frozen=True)
class Response:
    """A response whose extremes the statistics fit.

    Attributes
    ----------
    name : str
        Key in the summary (``max_bending_stress``...).
    quantity : str
        Quantity of :mod:`riser_cli.model.quantities` (its unit).
    envelope : str
        Quantity of the time domain's envelopes.
    sense : float
        +1 for a maximum, -1 for a minimum (fitted as the maximum of the negated response).
    history : str or None
        Quantity of the time histories whose peaks the Weibull fit takes; None = not recorded.
    ends : bool
        Only at the top and bottom stations (the flex-joint angles).
    """

    name: str
    quantity: str
    envelope: str
    sense: float
    history: str | None
    ends: bool = False


#: The responses of the design-check envelope, in table order.
RESPONSES = (
    Response(
        "max_effective_tension", "effective_tension", "effective_tension", 1.0, "effective_tension"
    ),
    Response(
        "min_effective_tension", "effective_tension", "effective_tension", -1.0, "effective_tension"
    ),
    Response("max_bending_moment", "bending_moment", "bending_moment", 1.0, "bending_moment"),
    Response("max_bending_stress", "bending_stress", "bending_stress", 1.0, "bending_stress"),
    Response("max_von_mises_stress", "von_mises_stress", "von_mises_stress", 1.0, None),
    Response("max_angle", "angle", "angle", 1.0, "angle", ends=True),
)


@dataclass(frozen=True)
class SeedRecord:
    """What the statistics keep of one seed's run (SI units).

    Attributes
    ----------
    seed : int
        Wave seed.
    maxima : dict of str -> ndarray (n_nodes,)
        Per response name, the largest value of ``sense x response`` over the statistics
        window at every node (a minimum comes negated).
    peaks : dict of str -> tuple of ndarray
        Per response name with a history, the global maxima of ``sense x history`` at each
        history station (in the order of ``history_nodes``).
    means, stds : dict of str -> ndarray (n_st,)
        Mean and standard deviation of ``sense x history`` at the history stations.
    history_nodes : ndarray of int
    record_duration : float
        Length of the statistics window [s].
    """

    seed: int
    maxima: dict[str, np.ndarray]
    peaks: dict[str, tuple[np.ndarray, ...]]
    means: dict[str, np.ndarray]
    stds: dict[str, np.ndarray]
    history_nodes: np.ndarray
    record_duration: float


def record_of(seed: int, result: TimeDomainResult) -> SeedRecord:
    """The :class:`SeedRecord` of a finished run."""
    env = result.envelopes
    maxima: dict[str, np.ndarray] = {}
    for r in RESPONSES:
        e = env[r.envelope]
        values = np.array(e.maximum if r.sense > 0 else -e.minimum, dtype=float)
        if r.name == "max_angle" and result.top_joint_angle is not None:
            values[0] = result.top_joint_angle[1]  # the angle across a joint the vessel turns
        maxima[r.name] = values
    window = result.history_times >= result.statistics_start
    peaks: dict[str, tuple[np.ndarray, ...]] = {}
    means: dict[str, np.ndarray] = {}
    stds: dict[str, np.ndarray] = {}
    for r in RESPONSES:
        if r.history is None:
            continue
        h = r.sense * result.histories[r.history][window]
        means[r.name] = h.mean(axis=0) if h.size else np.full(h.shape[1], np.nan)
        stds[r.name] = h.std(axis=0) if h.size else np.full(h.shape[1], np.nan)
        peaks[r.name] = tuple(global_peaks(h[:, j]) for j in range(h.shape[1]))
    return SeedRecord(
        seed=seed,
        maxima=maxima,
        peaks=peaks,
        means=means,
        stds=stds,
        history_nodes=np.asarray(result.history_nodes),
        record_duration=float(result.statistics_end - result.statistics_start),
    )


def with_seed(case: Case, seed: int) -> Case:
    """The case with another wave seed (nothing else changes); a combined sea's partitions
    all take it (their phases are independent streams of it, physics/sea_state.py)."""
    waves = case.environment.waves
    if waves is None:
        return case
    partitions = tuple(replace(p, seed=seed) for p in waves.partitions)
    seeded = replace(waves, seed=seed, partitions=partitions)
    return replace(case, environment=replace(case.environment, waves=seeded))


def run_seed(
    case: Case, settings: TimeDomainSettings, seed: int, progress: StepProgress | None = None
) -> SeedRecord:
    """Simulate ``case`` with wave seed ``seed`` and keep its :class:`SeedRecord` (a module
    function, so that a process pool can pickle it)."""
    single = replace(settings, convergence_study=False, seeds=1)
    return record_of(seed, solve_time_domain(with_seed(case, seed), single, progress=progress))


def serial_map(function: Callable[[T], R], items: Sequence[T]) -> list[R]:
    """``[function(item) for item in items]`` in this process."""
    return [function(item) for item in items]


def process_map(workers: int) -> SeedMap:
    """A map over a ``spawn`` process pool of ``workers`` processes (results in input order)."""

    def mapped(function: Callable[[T], R], items: Sequence[T]) -> list[R]:
        if workers <= 1 or len(items) <= 1:
            return serial_map(function, items)
        context = multiprocessing.get_context("spawn")
        with ProcessPoolExecutor(max_workers=workers, mp_context=context) as pool:
            return list(pool.map(function, items))

    return mapped


def _spawnable_main() -> bool:
    """False when a ``spawn``-started worker could not import the main module again: a script
    read from standard input (its ``__file__`` is ``<stdin>``); an interactive session has no
    ``__file__`` and spawns fine."""
    main_file = getattr(sys.modules.get("__main__"), "__file__", None)
    return main_file is None or os.path.exists(main_file)


def seed_map_for(settings: TimeDomainSettings, count: int) -> SeedMap:
    """The map ``settings.workers`` asks for, for ``count`` further seeds: serial for one
    worker, one seed, inside a process that is itself a worker, or under a main module that a
    worker could not import (a script on standard input); else a process pool of ``workers``
    (default the cores, at most ``count``) processes."""
    if multiprocessing.parent_process() is not None or not _spawnable_main():
        return serial_map
    workers = settings.workers or (os.cpu_count() or 1)
    workers = min(workers, count)
    return serial_map if workers <= 1 else process_map(workers)


def seed_records(
    case: Case,
    settings: TimeDomainSettings,
    seeds: Sequence[int],
    first: TimeDomainResult,
    seed_map: SeedMap | None = None,
    progress: StepProgress | None = None,
) -> tuple[SeedRecord, ...]:
    """The records of every seed: the first from the analysis' own run ``first``, the others
    run through ``seed_map`` (default :func:`seed_map_for` the settings)."""
    rest = list(seeds[1:])
    mapper = seed_map or seed_map_for(settings, len(rest))
    hook = progress if mapper is serial_map else None
    runs = mapper(partial(run_seed, case, settings, progress=hook), rest) if rest else []
    return (record_of(seeds[0], first), *runs)


@dataclass(frozen=True)
class ResponseExtremes:
    """Extreme statistics of one response at every station (SI, in the response's sense:
    a minimum's values are those of the negated response, see :meth:`signed`).

    Attributes
    ----------
    response : Response
    stations : ndarray of int
        Nodes the statistics cover (every node; the top and bottom for the end angles).
    seed_maxima : ndarray (n_seeds, n_stations)
    mean, std : ndarray (n_stations,)
        Of the seed maxima (std with n - 1).
    gumbel_location, gumbel_scale : ndarray (n_stations,)
        Gumbel fit of the seed maxima (method of moments), for the record duration.
    mpm, p90 : ndarray (n_stations,)
        The Gumbel mode and 90 % value for the storm duration.
    weibull_stations : ndarray of int
        History stations of the Weibull fits (empty without a history of the response).
    weibull_mpm, weibull_shape, weibull_scale : ndarray (n_weibull,)
        Most probable storm maximum of the Weibull fit of the pooled peaks, and the fit's
        shape k and scale lambda (NaN where fewer than 3 peaks exceed the threshold).
    governing : int
        Index into ``stations`` of the largest ``mpm``.
    """

    response: Response
    stations: np.ndarray
    seed_maxima: np.ndarray
    mean: np.ndarray
    std: np.ndarray
    gumbel_location: np.ndarray
    gumbel_scale: np.ndarray
    mpm: np.ndarray
    p90: np.ndarray
    weibull_stations: np.ndarray
    weibull_mpm: np.ndarray
    weibull_shape: np.ndarray
    weibull_scale: np.ndarray
    governing: int

    def signed(self, values):
        """Values in the response's own sign (a minimum's back from the negated fit)."""
        return self.response.sense * np.asarray(values, dtype=float)

    def weibull_at(self, station: int) -> int | None:
        """Index into ``weibull_stations`` of a station, or None when it has no history."""
        hits = np.flatnonzero(self.weibull_stations == station)
        return int(hits[0]) if hits.size else None


@dataclass(frozen=True)
class ExtremeStatistics:
    """Extreme statistics of several seeds of one sea state.

    Attributes
    ----------
    seeds : tuple of int
    record_duration : float
        Statistics window of each record [s].
    storm_duration : float
        [s].
    pot_threshold : float
        Weibull threshold in standard deviations above the mean [-].
    responses : dict of str -> ResponseExtremes
    arc_lengths : ndarray
        Arc length of every node [m].
    """

    seeds: tuple[int, ...]
    record_duration: float
    storm_duration: float
    pot_threshold: float
    responses: dict[str, ResponseExtremes]
    arc_lengths: np.ndarray

    @property
    def records_per_storm(self) -> float:
        """n = T_storm / T_record, the N-scaling of the Gumbel location."""
        return self.storm_duration / self.record_duration

    def envelope_values(self, name: str, statistic: str) -> np.ndarray:
        """Per node, ``mpm`` or ``p90`` of a response in its own sign [SI]."""
        r = self.responses[name]
        return r.signed(getattr(r, statistic))


def _gumbel(samples: np.ndarray) -> GumbelFit:
    return gumbel_moments(samples)


def extreme_statistics(
    records: Sequence[SeedRecord], storm_duration: float, pot_threshold: float, arc_lengths
) -> ExtremeStatistics:
    """Gumbel and Weibull statistics of the seeds' records (see the module text) on the
    nodes at ``arc_lengths`` [m]."""
    duration = records[0].record_duration
    n_storm = storm_duration / duration
    responses: dict[str, ResponseExtremes] = {}
    for r in RESPONSES:
        all_max = np.stack([rec.maxima[r.name] for rec in records])
        n_nodes = all_max.shape[1]
        stations = np.array([0, n_nodes - 1]) if r.ends else np.arange(n_nodes)
        m = all_max[:, stations]
        fits = [_gumbel(m[:, j]) for j in range(stations.size)]
        storm = [f.scaled(n_storm) for f in fits]
        mpm = np.array([f.mode for f in storm])
        nodes = records[0].history_nodes
        w_stations = nodes if r.history is not None else np.empty(0, dtype=int)
        if r.ends:
            w_stations = w_stations[np.isin(w_stations, stations)]
        w_mpm, w_shape, w_scale = (np.full(w_stations.size, np.nan) for _ in range(3))
        for i, node in enumerate(w_stations):
            j = int(np.flatnonzero(nodes == node)[0])
            mean = float(np.mean([rec.means[r.name][j] for rec in records]))
            # pooled sigma: the mean of the records' variances about their own means
            sigma = math.sqrt(float(np.mean([rec.stds[r.name][j] ** 2 for rec in records])))
            if not sigma > 0.0:
                continue
            peaks = np.concatenate([rec.peaks[r.name][j] for rec in records])
            try:
                tail = weibull_over_threshold(
                    peaks, mean, mean + pot_threshold * sigma, duration * len(records)
                )
            except ValueError:
                continue
            w_mpm[i] = tail.most_probable_maximum(storm_duration)
            w_shape[i], w_scale[i] = tail.shape, tail.scale
        responses[r.name] = ResponseExtremes(
            response=r,
            stations=stations,
            seed_maxima=m,
            mean=m.mean(axis=0),
            std=m.std(axis=0, ddof=1),
            gumbel_location=np.array([f.location for f in fits]),
            gumbel_scale=np.array([f.scale for f in fits]),
            mpm=mpm,
            p90=np.array([f.quantile(P90) for f in storm]),
            weibull_stations=w_stations,
            weibull_mpm=w_mpm,
            weibull_shape=w_shape,
            weibull_scale=w_scale,
            governing=int(np.nanargmax(mpm)),
        )
    return ExtremeStatistics(
        seeds=tuple(rec.seed for rec in records),
        record_duration=duration,
        storm_duration=storm_duration,
        pot_threshold=pot_threshold,
        responses=responses,
        arc_lengths=np.asarray(arc_lengths, dtype=float),
    )
