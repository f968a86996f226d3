"""Settings of batches: load-case matrices (``batch:``) and Monte Carlo (``analyses.monte_carlo``).

A batch runs one case many times with case keys varied. Keys are dotted case paths
(``vessel.offset``, ``riser.sections[2].drag_coefficient``); values are in the case-file units
(SI numbers, angles in degrees) or, for matrix and case-list values, strings with a unit.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar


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


@dataclass(frozen=True)
class LoadCase:
    """One entry of an explicit case list.

    Attributes
    ----------
    values : tuple of (path, value)
        The keys this entry sets, as written (a value may be a string with a unit).
    label : str
        Optional name of the entry (``"100-year storm"``).
    """

    values: tuple[tuple[str, object], ...]
    label: str = ""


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
    """

    analyses: tuple[str, ...] | None = None
    matrix: tuple[tuple[str, tuple[object, ...]], ...] = ()
    cases: tuple[LoadCase, ...] = ()
    outputs: tuple[str, ...] = ()
    seed: int = 1
    wave_seed: str = "case"
    keep_results: bool = False
    execution: Execution = Execution()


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
