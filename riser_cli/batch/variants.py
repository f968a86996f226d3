"""The variants of a batch: load-case matrices, case lists and Monte Carlo samples.

Every variant is fixed before anything runs, in the main process, from the batch definition
alone: its index, the values it gives the varied keys and its seed. Workers only compute, so the
results do not depend on how many workers there are or which one ran what.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import overload

import numpy as np

from riser_cli.case.paths import get_path, parse_path
from riser_cli.model.batch import BatchSettings, LoadCase, MonteCarloSettings, RandomVariable
from riser_cli.numerics import sensitivity
from riser_cli.numerics.expressions import ExpressionError, parse
from riser_cli.numerics.sampling import inverse_cdf, unit_design

#: Key of the wave seed, set per variant when ``wave_seed: per_variant``.
WAVE_SEED_KEY = "environment.waves.seed"
#: Input recorded (not set in the case) for a variant of a ``batch.scatter_diagram`` sea state:
#: its probability of occurrence, a column of the batch results.
PROBABILITY_KEY = "scatter_diagram.probability"


@dataclass(frozen=True)
class Variant:
    """One run of the batch.

    Attributes
    ----------
    index : int
        0-based position in the batch (the row of the store).
    inputs : dict
        Dotted case key -> value, the keys this variant varies.
    seed : int
        Seed derived from the batch seed and the index (:func:`variant_seed`).
    label : str
        Name of the load case, when the case list gives one.
    set_wave_seed : bool
        Also set ``environment.waves.seed`` to :attr:`seed`.
    wave_partitions : int
        Number of spectra when the case's waves are a list (a combined sea: the seed is set on
        each, ``environment.waves[i].seed``; their phases are independent streams of it); 0 for
        one wave block.
    """

    index: int
    inputs: dict
    seed: int
    label: str = ""
    set_wave_seed: bool = False
    wave_partitions: int = 0

    def overrides(self) -> dict:
        """Every key this variant sets in the case (inputs but the scatter diagram's
        probability, and the wave seed if asked)."""
        out = {k: v for k, v in self.inputs.items() if k != PROBABILITY_KEY}
        if self.set_wave_seed and not self.wave_partitions and WAVE_SEED_KEY not in self.inputs:
            out[WAVE_SEED_KEY] = self.seed
        for i in range(self.wave_partitions if self.set_wave_seed else 0):
            out.setdefault(f"environment.waves[{i}].seed", self.seed)
        return out


def variant_seed(batch_seed: int, index: int) -> int:
    """Seed of variant ``index``: NumPy ``SeedSequence(batch_seed, spawn_key=(index,))``.

    Independent streams per variant (O'Neill 2015, PCG), from the batch seed and the index only.
    """
    state = np.random.SeedSequence(batch_seed, spawn_key=(index,)).generate_state(1)
    return int(state[0] & 0x7FFFFFFF)


def _wants_wave_seed(mode: str, base_doc: dict) -> bool:
    return mode == "per_variant" and "waves" in base_doc.get("environment", {})


def _wave_partitions(base_doc: dict) -> int:
    """Number of spectra of a list of wave blocks (a combined sea), 0 for one block."""
    waves = base_doc.get("environment", {}).get("waves")
    return len(waves) if isinstance(waves, list) else 0


class MatrixVariants(Sequence[Variant]):
    """The variants of a ``batch:`` block, each built when it is asked for.

    Variant ``i`` is decoded from its index (case-list entry, then the matrix combination as a
    mixed-radix number, the last key fastest), so nothing proportional to the batch size is
    held in memory.
    """

    def __init__(self, settings: BatchSettings, base_doc: dict):
        self._seed = settings.seed
        self._entries = settings.scatter or settings.cases or (LoadCase(values=()),)
        self._keys = [key for key, _ in settings.matrix]
        self._lists = [list(values) for _, values in settings.matrix]
        self._per_entry = math.prod(len(values) for values in self._lists)
        self._wave = _wants_wave_seed(settings.wave_seed, base_doc)
        self._partitions = _wave_partitions(base_doc)

    def __len__(self) -> int:
        return len(self._entries) * self._per_entry

    @overload
    def __getitem__(self, index: int) -> Variant: ...

    @overload
    def __getitem__(self, index: slice) -> list[Variant]: ...

    def __getitem__(self, index: int | slice) -> Variant | list[Variant]:
        if isinstance(index, slice):
            return [self._variant(i) for i in range(*index.indices(len(self)))]
        if index < 0:
            index += len(self)
        if not 0 <= index < len(self):
            raise IndexError(index)
        return self._variant(index)

    def _variant(self, index: int) -> Variant:
        entry = self._entries[index // self._per_entry]
        rest = index % self._per_entry
        combo = []
        for values in reversed(self._lists):
            rest, position = divmod(rest, len(values))
            combo.append(values[position])
        inputs = dict(entry.values)
        inputs.update(zip(self._keys, reversed(combo), strict=True))
        if entry.probability is not None:
            inputs[PROBABILITY_KEY] = entry.probability
        return Variant(
            index,
            inputs,
            variant_seed(self._seed, index),
            entry.label,
            self._wave,
            self._partitions,
        )


def matrix_variants(settings: BatchSettings, base_doc: dict) -> MatrixVariants:
    """Variants of a ``batch:`` block: each case-list entry times the full-factorial matrix.

    A ``scatter_diagram`` gives one entry per sea state in place of the case list (its
    probability recorded as the input :data:`PROBABILITY_KEY`). The order is that of the case
    list, then of the matrix with its last key varying fastest
    (``itertools.product``); a matrix key also set by the entry takes the matrix value. The
    variants are built lazily (:class:`MatrixVariants`); the case loader has already refused
    batches above the size limit (:func:`riser_cli.case.batch.max_variants`).
    """
    return MatrixVariants(settings, base_doc)


class SampleError(ValueError):
    """A Monte Carlo variable whose samples cannot be used (not finite, bad noise parameters).

    Attributes
    ----------
    path : str
        The variable (its dotted case key).
    key : str
        ``expression`` or ``distribution``: the part of the variable at fault.
    """

    def __init__(self, message: str, path: str, key: str):
        super().__init__(message)
        self.path = path
        self.key = key


def _check_finite(var: RandomVariable, values: np.ndarray, key: str, env: dict) -> None:
    """Refuse samples that are NaN or infinite (``log(-x)``, ``x**x``), naming the first."""
    bad = np.flatnonzero(~np.isfinite(values))
    if bad.size == 0:
        return
    first = int(bad[0])
    inputs = ", ".join(
        f"{name} = {float(np.broadcast_to(value, values.shape)[first]):.6g}"
        for name, value in env.items()
    )
    raise SampleError(
        f"gives {values[first]} for {bad.size} of {values.size} samples (first: sample {first}"
        + (f", {inputs}" if inputs else "")
        + "); every sampled value must be a finite number",
        var.path,
        key,
    )


@dataclass(frozen=True)
class SampleDesign:
    """The Monte Carlo sample, fixed by the settings and the seed.

    Attributes
    ----------
    variables : tuple of RandomVariable
    values : dict
        Path -> array of the variable's value in every run.
    design : ndarray, shape (runs, d)
        The unit-hypercube design: one column per independent variable, then one per noise
        draw of the expressions.
    factors : tuple of str
        Names of the design columns (the inputs of the Sobol' indices).
    statistics_rows : ndarray of int
        Runs used for failure probabilities, fits and rank correlations: all of them, or the
        A and B matrices of a Saltelli design (independent draws of the joint distribution).
    base_points : int
        Saltelli: N; otherwise the number of runs.
    notes : tuple of str
        What the user should know about the design (Sobol' balance).
    """

    variables: tuple[RandomVariable, ...]
    values: dict
    design: np.ndarray
    factors: tuple[str, ...]
    statistics_rows: np.ndarray
    base_points: int
    notes: tuple[str, ...] = field(default=())

    @property
    def runs(self) -> int:
        """Number of analysis runs."""
        return self.design.shape[0]


def _order(variables: tuple[RandomVariable, ...]) -> list[RandomVariable]:
    """Independent variables in the order written, then expressions after their inputs."""
    by_name = {v.path: v for v in variables} | {v.label: v for v in variables if v.label}
    done: list[RandomVariable] = []
    seen: set[str] = set()

    def visit(var: RandomVariable) -> None:
        if var.path in seen:
            return
        seen.add(var.path)
        if var.expression is not None:
            for name in parse(var.expression).names:
                if name in by_name:
                    visit(by_name[name])
        done.append(var)

    for var in variables:
        if var.distribution is not None:
            visit(var)
    for var in variables:
        visit(var)
    return done


def sample_design(mc: MonteCarloSettings, base_doc: dict) -> SampleDesign:
    """Draw the sample of a Monte Carlo analysis.

    Design columns: the independent variables in the order written, then the noise draws of
    each expression (variables in the order written, draws in evaluation order). Each
    independent column goes through its variable's (truncated) inverse CDF; each expression is
    then evaluated on the values it refers to and its noise columns, and clipped to its bounds.
    Names an expression reads that are not variables are taken from the base case.

    Raises
    ------
    SampleError
        A variable gives a value that is not finite for some sample, or an expression's noise
        has a negative standard deviation (or low above high) for some sample.
    """
    variables = mc.variables
    independent = [v for v in variables if v.distribution is not None]
    expressions = {v.path: parse(v.expression) for v in variables if v.expression is not None}
    factors = [v.name for v in independent]
    noise_columns: dict[str, slice] = {}
    column = len(independent)
    for var in variables:
        if var.path in expressions:
            count = expressions[var.path].noise_draws
            noise_columns[var.path] = slice(column, column + count)
            factors += [
                f"{var.name} noise" + (f" {k + 1}" if count > 1 else "") for k in range(count)
            ]
            column += count
    d = column
    notes: list[str] = []
    if mc.sampler == "saltelli":
        design = sensitivity.saltelli_design(mc.samples, d, mc.seed)
        rows = sensitivity.base_rows(mc.samples, d)
        base_points = mc.samples
    else:
        design = unit_design(mc.sampler, mc.samples, d, mc.seed)
        rows = np.arange(mc.samples)
        base_points = mc.samples
    if mc.sampler in ("sobol", "saltelli") and mc.samples & (mc.samples - 1):
        power = 2 ** math.ceil(math.log2(mc.samples))
        notes.append(
            f"{mc.samples} samples is not a power of 2: the Sobol' sequence keeps its balance "
            f"properties with 2^m points (e.g. {power})"
        )
    values: dict[str, np.ndarray] = {}
    for i, var in enumerate(independent):
        dist = var.distribution
        assert dist is not None
        values[var.path] = inverse_cdf(dist.kind, dist.as_dict(), design[:, i], var.bounds)
        _check_finite(var, values[var.path], "distribution", {})
    for var in _order(variables):
        if var.path in expressions:
            expr = expressions[var.path]
            env: dict[str, np.ndarray | float] = {}
            for name in expr.names:
                target = next((v.path for v in variables if name in (v.path, v.label)), None)
                if target is not None:
                    env[name] = values[target]
                else:
                    env[name] = float(get_path(base_doc, parse_path(name)))  # type: ignore[arg-type]
            try:
                result = expr.evaluate(env, design[:, noise_columns[var.path]])
            except ExpressionError as exc:
                raise SampleError(str(exc), var.path, "expression") from None
            result = np.broadcast_to(result, (design.shape[0],)).astype(float)
            # NaN survives the clip, and an infinity clipped to a bound hides the mistake
            _check_finite(var, result, "expression", env)
            if var.bounds is not None:
                result = np.clip(result, var.bounds[0], var.bounds[1])
            values[var.path] = result
    return SampleDesign(
        variables=variables,
        values=values,
        design=design,
        factors=tuple(factors),
        statistics_rows=rows,
        base_points=base_points,
        notes=tuple(notes),
    )


def monte_carlo_variants(
    mc: MonteCarloSettings, base_doc: dict, design: SampleDesign
) -> list[Variant]:
    """One variant per run of the design, inputs in the order the variables are written."""
    wave = _wants_wave_seed(mc.wave_seed, base_doc)
    paths = [v.path for v in mc.variables]
    return [
        Variant(
            index,
            {path: float(design.values[path][index]) for path in paths},
            variant_seed(mc.seed, index),
            "",
            wave,
            _wave_partitions(base_doc),
        )
        for index in range(design.runs)
    ]
