"""Settings of batches: load-case matrices (``batch:``) and Monte Carlo (``analyses.monte_carlo``).

A batch runs one case many times with case keys varied. Keys are dotted case paths
(``vessel.offset``, ``riser.sections[2].drag_coefficient``); values are in the case-file units
(SI numbers, angles in degrees) or, for matrix and case-list values, strings with a unit.

Each settings class builds itself from its block of the normalised case (``from_options``); a
key the block does not give takes the dataclass default (``tests/unit/test_settings_defaults.py``
shows that the case schema's defaults equal them).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar, Self

#: Parameter keys of the distributions of the case format (which ones a distribution takes:
#: :data:`riser_cli.numerics.sampling.DISTRIBUTION_PARAMETERS`).
DISTRIBUTION_PARAMETER_NAMES = (
    "scale",
    "shape",
    "mean",
    "std",
    "mu",
    "sigma",
    "low",
    "high",
    "mode",
    "loc",
)


def response_key(key: str, analysis: str) -> str:
    """Full summary key: ``analyses.<analysis>.<key>`` unless ``key`` starts with ``analyses.``."""
    return key if key.startswith("analyses.") else f"analyses.{analysis}.{key}"


@dataclass(frozen=True)
class Execution:
    """Where the variants run.

    Attributes
    ----------
    workers : int or None
        Worker processes; None = automatic (every core, in-process for small batches).
    scheduler : str or None
        Address of a dask.distributed scheduler (``tcp://host:8786``); None = this machine.
    """

    workers: int | None = None
    scheduler: str | None = None

    @classmethod
    def from_workers(cls, value: object) -> Self:
        """From the case key ``workers``: a count, ``auto`` (or absent), or a scheduler address."""
        if isinstance(value, int) and not isinstance(value, bool):
            return cls(workers=value)
        if isinstance(value, str) and "://" in value:
            return cls(scheduler=value)
        return cls()


@dataclass(frozen=True)
class LoadCase:
    """One entry of an explicit case list.

    Attributes
    ----------
    values : tuple of (path, value)
        The keys this entry sets, as written (a value may be a string with a unit).
    label : str
        Optional name of the entry (``"100-year storm"``).
    probability : float or None
        Probability of occurrence of a scatter-diagram sea state (``batch.scatter_diagram``);
        None for a load case.
    """

    values: tuple[tuple[str, object], ...]
    label: str = ""
    probability: float | None = None


@dataclass(frozen=True)
class BatchSettings:
    """A load-case batch: the ``batch:`` block.

    Variants are every entry of ``cases`` (or one empty entry) combined with every combination
    of the ``matrix`` lists (full factorial, the last key varying fastest); a matrix key that a
    case entry also sets takes the matrix value.

    Attributes
    ----------
    analyses : tuple of str or None
        Analyses run per variant (``properties`` always runs); None = those the case lists.
    matrix : tuple of (path, values)
        Lists of values per key.
    cases : tuple of LoadCase
    outputs : tuple of str
        Summary keys kept per variant, as glob patterns on ``analyses.<analysis>.<key>``;
        empty = every summary value.
    seed : int
        Batch seed: each variant's seed derives from it and the variant index.
    wave_seed : str
        ``case``: every variant keeps the case's wave seed; ``per_variant``: the wave seed is
        the variant's seed (a new random sea per variant).
    keep_results : bool
        Write each variant's full result directory under ``variants/``.
    execution : Execution
    scatter : tuple of LoadCase
        ``batch.scatter_diagram``: one entry per sea state (Hs, Tp and heading of
        ``environment.waves`` set, its probability recorded); they take the place of the case
        list.
    """

    analyses: tuple[str, ...] | None = None
    matrix: tuple[tuple[str, tuple[object, ...]], ...] = ()
    cases: tuple[LoadCase, ...] = ()
    outputs: tuple[str, ...] = ()
    seed: int = 1
    wave_seed: str = "case"
    keep_results: bool = False
    execution: Execution = Execution()
    scatter: tuple[LoadCase, ...] = ()

    @classmethod
    def from_options(cls, block: Mapping[str, Any]) -> Self:
        """Settings of the normalised ``batch:`` block (a scatter diagram's file already read
        into rows ``[Hs, Tp, probability(, heading)]`` in the case-file units)."""
        d = cls()
        cases = tuple(
            LoadCase(
                values=tuple((k, v) for k, v in entry.items() if k != "label"),
                label=str(entry.get("label", "")),
            )
            for entry in block.get("cases") or []
        )
        return cls(
            analyses=tuple(block["analyses"]) if block.get("analyses") else d.analyses,
            matrix=tuple((k, tuple(v)) for k, v in (block.get("matrix") or {}).items()),
            cases=cases,
            outputs=tuple(block.get("outputs") or d.outputs),
            seed=int(block.get("seed", d.seed)),
            wave_seed=block.get("wave_seed", d.wave_seed),
            keep_results=bool(block.get("keep_results", d.keep_results)),
            execution=Execution.from_workers(block.get("workers")),
            scatter=tuple(
                _scatter_entry(index, row)
                for index, row in enumerate(block.get("scatter_diagram") or [])
            ),
        )


def _scatter_entry(index: int, row) -> LoadCase:
    """The load case of sea state ``index`` of ``batch.scatter_diagram``: its Hs, Tp (and
    heading) set on ``environment.waves``."""
    values: list[tuple[str, object]] = [
        ("environment.waves.height", float(row[0])),
        ("environment.waves.period", float(row[1])),
    ]
    if len(row) > 3:
        values.append(("environment.waves.heading", float(row[3])))
    label = f"sea state {index + 1}: Hs {row[0]:g} m, Tp {row[1]:g} s" + (
        f", {row[3]:g} deg" if len(row) > 3 else ""
    )
    return LoadCase(values=tuple(values), label=label, probability=float(row[2]))


@dataclass(frozen=True)
class Distribution:
    """A probability distribution of the case format.

    Attributes
    ----------
    kind : str
        ``weibull`` {scale, shape}, ``normal`` {mean, std}, ``lognormal`` {mu, sigma} (of ln x),
        ``uniform`` {low, high}, ``triangular`` {low, mode, high}, ``gumbel`` {loc, scale}.
    parameters : tuple of (name, value)
        In the unit of the variable (the case-file unit of its key).
    """

    kind: str
    parameters: tuple[tuple[str, float], ...]

    def as_dict(self) -> dict[str, float]:
        """Parameters by name."""
        return dict(self.parameters)

    @classmethod
    def from_options(cls, spec: Mapping[str, Any]) -> Self:
        """From a variable of ``analyses.monte_carlo.variables`` (``distribution`` and its
        parameters; the case checks refuse parameters the distribution does not take)."""
        parameters = tuple((p, float(spec[p])) for p in DISTRIBUTION_PARAMETER_NAMES if p in spec)
        return cls(spec["distribution"], parameters)


@dataclass(frozen=True)
class RandomVariable:
    """A case key sampled by the Monte Carlo analysis.

    Exactly one of ``distribution`` and ``expression`` is set.

    Attributes
    ----------
    path : str
        Dotted case path of the key it sets.
    distribution : Distribution or None
        Independent variable: sampled from it (truncated to ``bounds``).
    expression : str or None
        Dependent variable: an expression of other variables plus noise (clipped to
        ``bounds``), e.g. ``1.1 * environment.waves.height + normal(0, 1)``.
    bounds : (low, high) or None
        Truncation (distributions) or clipping (expressions) bounds.
    direction : bool
        A direction in degrees: its rank correlations use cos and sin (Wang et al. 2025,
        section 3.5).
    label : str
        Short name for tables, plots and expressions (``Hs``); default the path.
    sensitivity : bool
        False: left out of the rank correlations (a variable that only copies another).
    """

    path: str
    distribution: Distribution | None = None
    expression: str | None = None
    bounds: tuple[float, float] | None = None
    direction: bool = False
    label: str = ""
    sensitivity: bool = True

    @property
    def name(self) -> str:
        """Label, or the path when there is none."""
        return self.label or self.path

    @classmethod
    def from_options(cls, path: str, spec: Mapping[str, Any]) -> Self:
        """The variable of key ``path`` of ``analyses.monte_carlo.variables``."""
        bounds = spec.get("bounds")
        return cls(
            path=path,
            distribution=Distribution.from_options(spec) if "distribution" in spec else None,
            expression=spec.get("expression", cls.expression),
            bounds=(float(bounds[0]), float(bounds[1])) if bounds else cls.bounds,
            direction=bool(spec.get("direction", cls.direction)),
            label=spec.get("label", cls.label),
            sensitivity=bool(spec.get("sensitivity", cls.sensitivity)),
        )


@dataclass(frozen=True)
class Response:
    """A summary value whose statistics the Monte Carlo analysis reports.

    Attributes
    ----------
    key : str
        Full summary key, ``analyses.<analysis>.<key>`` (output unit in its name).
    name : str
        Label in tables and in ``summary.json``.
    limit : float or None
        Failure when the response exceeds it [output unit of the key].
    lower_limit : float or None
        Failure when the response falls below it (a minimum tension, for instance).
    limit_from : str or None
        ``criteria``: take ``limit`` from the case's design-code criteria (see
        :mod:`riser_cli.batch.limits`).
    """

    key: str
    name: str
    limit: float | None = None
    lower_limit: float | None = None
    limit_from: str | None = None

    @classmethod
    def from_options(cls, item: str | Mapping[str, Any], analysis: str) -> Self:
        """An item of ``analyses.monte_carlo.responses`` (a key, or a mapping with ``key``,
        ``name``, ``limit`` (a number or ``criteria``) and ``lower_limit``)."""
        if isinstance(item, str):
            item = {"key": item}
        limit = item.get("limit")
        lower = item.get("lower_limit")
        return cls(
            key=response_key(item["key"], analysis),
            name=item.get("name", item["key"]),
            limit=float(limit) if isinstance(limit, int | float) else cls.limit,
            lower_limit=float(lower) if lower is not None else cls.lower_limit,
            limit_from="criteria" if limit == "criteria" else cls.limit_from,
        )


@dataclass(frozen=True)
class MonteCarloSettings:
    """Monte Carlo risk analysis (Wang, Zhou & Hu 2025): ``analyses.monte_carlo``.

    Attributes
    ----------
    samples : int
        Number of samples; with the ``saltelli`` sampler, the number of base points N
        (N (d + 2) runs for d independent inputs).
    seed : int
        Seed of the sampling design and of the per-sample seeds.
    sampler : str
        ``lhs``, ``sobol`` (scrambled Sobol' sequence), ``random`` or ``saltelli`` (for Sobol'
        indices, needs SALib).
    analysis : str
        The analysis run for each sample.
    variables : tuple of RandomVariable
        In the order written; expressions may refer to any other variable.
    responses : tuple of Response
        Empty = every numeric summary value of ``analysis``, without limits.
    fits : tuple of str
        Distributions fitted to each response.
    confidence : float
        Level of the confidence intervals.
    wave_seed : str
        ``per_variant`` (a new random sea per sample) or ``case``.
    keep_results : bool
        Write each sample's full result directory.
    execution : Execution
    """

    name: ClassVar[str] = "monte_carlo"
    samples: int = 1000
    seed: int = 1
    sampler: str = "lhs"
    analysis: str = "frequency_domain"
    variables: tuple[RandomVariable, ...] = ()
    responses: tuple[Response, ...] = ()
    fits: tuple[str, ...] = ("lognormal", "weibull", "gumbel")
    confidence: float = 0.95
    wave_seed: str = "per_variant"
    keep_results: bool = False
    execution: Execution = Execution()

    @classmethod
    def from_options(cls, options: Mapping[str, Any]) -> Self:
        """Settings of a normalised ``analyses.monte_carlo`` block (``workers`` gives
        :attr:`execution`)."""
        d = cls()
        analysis = options.get("analysis", d.analysis)
        variables = options.get("variables") or {}
        return cls(
            samples=int(options.get("samples", d.samples)),
            seed=int(options.get("seed", d.seed)),
            sampler=options.get("sampler", d.sampler),
            analysis=analysis,
            variables=tuple(RandomVariable.from_options(k, v) for k, v in variables.items()),
            responses=tuple(
                Response.from_options(item, analysis) for item in options.get("responses") or []
            ),
            fits=tuple(options.get("fits") or d.fits),
            confidence=float(options.get("confidence", d.confidence)),
            wave_seed=options.get("wave_seed", d.wave_seed),
            keep_results=bool(options.get("keep_results", d.keep_results)),
            execution=Execution.from_workers(options.get("workers")),
        )
