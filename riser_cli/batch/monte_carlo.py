"""Monte Carlo risk analysis (Wang, Zhou & Hu 2025): statistics of the stored responses.

From the batch store (one row per sample) and the sample design, per response:

- the failure probability with its Clopper-Pearson interval and the reliability index
  beta = -Phi^-1(Pf) (:mod:`riser_cli.numerics.reliability`), over the samples that gave an
  answer; the samples that did not (failed runs) are counted, and Pf with them counted as all
  safe and as all failing bounds the Pf of the complete sample (with a warning);
- mean, standard deviation, extremes and percentiles;
- lognormal, Weibull and Gumbel fits with KS and Anderson-Darling goodness of fit, and the
  failure probability of each fitted tail;
- Spearman rank correlations with p-values against every input, a direction as its cos and sin
  (Wang et al. 2025, section 3.5);
- with the ``saltelli`` sampler, Sobol' first-order and total indices against every design
  factor (independent variables and noise draws) through SALib.

The result is an :class:`AnalysisOutput` named ``monte_carlo``: ``summary.json`` keys,
``monte_carlo_samples.csv``, ``monte_carlo.csv``, ``monte_carlo_sensitivity.csv``, and the
figures (histograms with fitted densities and limits, scatter plots, sensitivity bars).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np

from riser_cli.batch.limits import criteria_limit
from riser_cli.batch.variants import SampleDesign
from riser_cli.model.batch import MonteCarloSettings, Response
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.results import (
    AnalysisOutput,
    Block,
    Code,
    Column,
    Figure,
    FigureRef,
    Paragraph,
    Series,
    Table,
    TableBlock,
)
from riser_cli.numerics import reliability, sensitivity

NAME = "monte_carlo"
TITLE = "Monte Carlo risk analysis"
CI_METHOD = "clopper-pearson"
#: Scatter plots drawn per response (the inputs with the largest |Spearman rho|).
SCATTER_PER_RESPONSE = 4


@dataclass(frozen=True)
class ResponseStatistics:
    """Statistics of one response over the samples."""

    response: Response
    limit: float | None
    values: np.ndarray
    samples: int
    failures: int | None
    pf: reliability.FailureProbability | None
    beta: float
    beta_low: float
    beta_high: float
    mean: float
    std: float
    minimum: float
    maximum: float
    percentiles: dict
    fits: dict
    best_fit: str | None
    fitted_pf: dict
    spearman: dict
    sobol: dict | None = None
    sobol_base_points: int = 0
    #: Samples of the statistics without a value of this response (failed or missing runs).
    unanswered: int = 0
    #: Pf with the unanswered samples counted as all safe / as all failing (bounds).
    pf_safe: reliability.FailureProbability | None = None
    pf_failing: reliability.FailureProbability | None = None


@dataclass(frozen=True)
class MonteCarloStatistics:
    """Everything the Monte Carlo output reports."""

    settings: MonteCarloSettings
    runs: int
    completed: int
    failed: int
    inputs: dict
    responses: tuple[ResponseStatistics, ...]
    notes: tuple[str, ...] = field(default=())


def default_responses(mc: MonteCarloSettings, rows) -> tuple[Response, ...]:
    """Every numeric summary value of the analysis, without limits (no ``responses`` given)."""
    prefix = f"analyses.{mc.analysis}."
    for row in rows:
        if row.status == "ok":
            keys = [
                k
                for k, v in row.outputs.items()
                if k.startswith(prefix) and isinstance(v, int | float) and not isinstance(v, bool)
            ]
            return tuple(Response(key=k, name=k[len(prefix) :]) for k in keys)
    return ()


def input_columns(design: SampleDesign) -> dict[str, np.ndarray]:
    """Inputs of the rank correlations: every variable (but those with ``sensitivity: false``),
    a direction as cos and sin."""
    columns: dict[str, np.ndarray] = {}
    for var in design.variables:
        if not var.sensitivity:
            continue
        values = design.values[var.path]
        if var.direction:
            radians = np.deg2rad(values)
            columns[f"cos({var.name})"] = np.cos(radians)
            columns[f"sin({var.name})"] = np.sin(radians)
        else:
            columns[var.name] = values
    return columns


def _values(rows, key: str, runs: int) -> np.ndarray:
    y = np.full(runs, np.nan)
    for row in rows:
        if row.status == "ok" and row.variant < runs:
            value = row.outputs.get(key)
            if isinstance(value, int | float) and not isinstance(value, bool):
                y[row.variant] = float(value)
    return y


def _beta_interval(pf: reliability.FailureProbability) -> tuple[float, float]:
    # beta falls as Pf rises: the upper Pf bound gives the lower beta bound
    return reliability.reliability_index(pf.high), reliability.reliability_index(pf.low)


def analyse(
    mc: MonteCarloSettings, design: SampleDesign, rows, loaded=None, filename: str = ""
) -> MonteCarloStatistics:
    """Statistics of every response from the stored rows."""
    rows = list(rows)
    runs = design.runs
    responses = mc.responses or default_responses(mc, rows)
    inputs = input_columns(design)
    stat_rows = design.statistics_rows
    completed = sum(1 for r in rows if r.status == "ok")
    failed = sum(1 for r in rows if r.status == "failed")
    results = []
    for response in responses:
        limit = response.limit
        if response.limit_from == "criteria":
            limit = criteria_limit(loaded, response.key, filename)
        y_all = _values(rows, response.key, runs)
        y = y_all[stat_rows]
        finite = np.isfinite(y)
        data = y[finite]
        n = int(data.size)
        unanswered = int(y.size - n)
        failures = None
        pf = pf_safe = pf_failing = None
        beta = beta_low = beta_high = math.nan
        limited = limit is not None or response.lower_limit is not None
        if limited and n:
            exceed = np.zeros(n, dtype=bool)
            if limit is not None:
                exceed |= data > limit
            if response.lower_limit is not None:
                exceed |= data < response.lower_limit
            failures = int(exceed.sum())
            pf = reliability.failure_probability(failures, n, mc.confidence)
            beta = reliability.reliability_index(pf.estimate)
            beta_low, beta_high = _beta_interval(pf)
        if limited and n + unanswered:
            pf_safe, pf_failing = reliability.failure_probability_bounds(
                failures or 0, n, unanswered, mc.confidence
            )
        fits = {}
        fitted_pf = {}
        for name in mc.fits:
            fitted = reliability.fit(name, data)
            if fitted is None:
                continue
            fits[name] = fitted
            if limit is not None or response.lower_limit is not None:
                p = 0.0
                if limit is not None:
                    p += fitted.exceedance(limit)
                if response.lower_limit is not None:
                    p += fitted.non_exceedance(response.lower_limit)
                fitted_pf[name] = p
        best = min(fits, key=lambda k: fits[k].ad_statistic) if fits else None
        spearman = {
            name: reliability.spearman(column[stat_rows], y) for name, column in inputs.items()
        }
        sobol = None
        if mc.sampler == "saltelli":
            indices = sensitivity.sobol_indices(y_all, len(design.factors), mc.seed, mc.confidence)
            sobol = {
                factor: (
                    float(indices.first[i]),
                    float(indices.first_conf[i]),
                    float(indices.total[i]),
                    float(indices.total_conf[i]),
                )
                for i, factor in enumerate(design.factors)
            }
        percentiles = (
            {f"p{q:g}": float(np.percentile(data, q)) for q in (5, 50, 95, 99)} if n else {}
        )
        results.append(
            ResponseStatistics(
                response=response,
                limit=limit,
                values=y,
                samples=n,
                failures=failures,
                pf=pf,
                beta=beta,
                beta_low=beta_low,
                beta_high=beta_high,
                mean=float(data.mean()) if n else math.nan,
                std=float(data.std(ddof=1)) if n > 1 else math.nan,
                minimum=float(data.min()) if n else math.nan,
                maximum=float(data.max()) if n else math.nan,
                percentiles=percentiles,
                fits=fits,
                best_fit=best,
                fitted_pf=fitted_pf,
                spearman=spearman,
                sobol=sobol,
                sobol_base_points=0 if sobol is None else indices.base_points,
                unanswered=unanswered,
                pf_safe=pf_safe,
                pf_failing=pf_failing,
            )
        )
    return MonteCarloStatistics(
        settings=mc,
        runs=runs,
        completed=completed,
        failed=failed,
        inputs=inputs,
        responses=tuple(results),
        notes=design.notes,
    )


# --------------------------------------------------------------------------- output


def _summary(stats: MonteCarloStatistics) -> dict:
    mc = stats.settings
    out: dict = {
        "samples": stats.runs,
        "completed": stats.completed,
        "failed": stats.failed,
        "sampler": mc.sampler,
        "seed": mc.seed,
        "analysis": mc.analysis,
        "confidence": mc.confidence,
        "ci_method": CI_METHOD,
        "inputs": list(stats.inputs),
        "responses": {},
    }
    for r in stats.responses:
        entry: dict = {
            "key": r.response.key,
            "samples": r.samples,
            "limit": r.limit,
            "lower_limit": r.response.lower_limit,
            "failures": r.failures,
            "failure_probability": r.pf.estimate if r.pf else None,
            "failure_probability_ci": [r.pf.low, r.pf.high] if r.pf else None,
            "failed_samples": r.unanswered,
            "failure_probability_bounds": (
                [r.pf_safe.estimate, r.pf_failing.estimate] if r.pf_safe and r.pf_failing else None
            ),
            "failure_probability_bounds_ci": (
                [r.pf_safe.low, r.pf_failing.high] if r.pf_safe and r.pf_failing else None
            ),
            "reliability_index": r.beta if r.pf else None,
            "reliability_index_ci": [r.beta_low, r.beta_high] if r.pf else None,
            "mean": r.mean,
            "std": r.std,
            "min": r.minimum,
            "max": r.maximum,
            **r.percentiles,
            "spearman": {k: v[0] for k, v in r.spearman.items()},
            "spearman_p_value": {k: v[1] for k, v in r.spearman.items()},
            "fits": {
                name: {
                    **fit.parameters,
                    "ks_statistic": fit.ks_statistic,
                    "ks_p_value": fit.ks_p_value,
                    "ad_statistic": fit.ad_statistic,
                    **({"failure_probability": r.fitted_pf[name]} if name in r.fitted_pf else {}),
                }
                for name, fit in r.fits.items()
            },
            "best_fit": r.best_fit,
        }
        if r.sobol is not None:
            entry["sobol_first"] = {k: v[0] for k, v in r.sobol.items()}
            entry["sobol_first_conf"] = {k: v[1] for k, v in r.sobol.items()}
            entry["sobol_total"] = {k: v[2] for k, v in r.sobol.items()}
            entry["sobol_total_conf"] = {k: v[3] for k, v in r.sobol.items()}
            entry["sobol_base_points"] = r.sobol_base_points
        out["responses"][r.response.name] = entry
    return out


def _num(name: str, values) -> Column:
    return Column("value", np.asarray(values, dtype=float), label=name)


def _text(name: str, values) -> Column:
    return Column("value", tuple(str(v) for v in values), label=name)


def _nan(value) -> float:
    return math.nan if value is None else float(value)


def samples_table(stats: MonteCarloStatistics, design: SampleDesign, rows) -> Table:
    """``monte_carlo_samples.csv``: inputs and responses per sample."""
    runs = design.runs
    status = ["missing"] * runs
    for row in rows:
        if row.variant < runs:
            status[row.variant] = row.status
    columns = [_num("sample", np.arange(runs)), _text("status", status)]
    for var in design.variables:
        columns.append(_num(var.name, design.values[var.path]))
    for r in stats.responses:
        columns.append(_num(r.response.name, _values(rows, r.response.key, runs)))
    return Table(
        name="monte_carlo_samples",
        title="Monte Carlo samples",
        description="One row per sample: the sampled inputs (case-file units) and the responses "
        "(units in their names).",
        columns=tuple(columns),
    )


def statistics_table(stats: MonteCarloStatistics) -> Table:
    """``monte_carlo.csv``: statistics per response."""
    rs = stats.responses
    columns = [
        _text("response", [r.response.name for r in rs]),
        _text("key", [r.response.key for r in rs]),
        _num("samples", [r.samples for r in rs]),
        _num("limit", [_nan(r.limit) for r in rs]),
        _num("lower_limit", [_nan(r.response.lower_limit) for r in rs]),
        _num("failures", [_nan(r.failures) for r in rs]),
        _num("failure_probability", [r.pf.estimate if r.pf else math.nan for r in rs]),
        _num("failure_probability_ci_low", [r.pf.low if r.pf else math.nan for r in rs]),
        _num("failure_probability_ci_high", [r.pf.high if r.pf else math.nan for r in rs]),
        _num("failed_samples", [r.unanswered for r in rs]),
        _num(
            "failure_probability_failed_safe",
            [r.pf_safe.estimate if r.pf_safe else math.nan for r in rs],
        ),
        _num(
            "failure_probability_failed_failing",
            [r.pf_failing.estimate if r.pf_failing else math.nan for r in rs],
        ),
        _num(
            "failure_probability_bounds_ci_low",
            [r.pf_safe.low if r.pf_safe else math.nan for r in rs],
        ),
        _num(
            "failure_probability_bounds_ci_high",
            [r.pf_failing.high if r.pf_failing else math.nan for r in rs],
        ),
        _num("reliability_index", [r.beta for r in rs]),
        _num("reliability_index_ci_low", [r.beta_low for r in rs]),
        _num("reliability_index_ci_high", [r.beta_high for r in rs]),
        _num("mean", [r.mean for r in rs]),
        _num("std", [r.std for r in rs]),
        _num("min", [r.minimum for r in rs]),
        _num("max", [r.maximum for r in rs]),
    ]
    for q in ("p5", "p50", "p95", "p99"):
        columns.append(_num(q, [r.percentiles.get(q, math.nan) for r in rs]))
    for name in stats.settings.fits:
        params = {
            "lognormal": ("mu", "sigma"),
            "weibull": ("scale", "shape"),
            "gumbel": ("loc", "scale"),
        }[name]
        for p in params:
            columns.append(
                _num(
                    f"{name}_{p}",
                    [r.fits[name].parameters[p] if name in r.fits else math.nan for r in rs],
                )
            )
        for attr in ("ks_statistic", "ks_p_value", "ad_statistic"):
            columns.append(
                _num(
                    f"{name}_{attr}",
                    [getattr(r.fits[name], attr) if name in r.fits else math.nan for r in rs],
                )
            )
        columns.append(
            _num(f"{name}_failure_probability", [r.fitted_pf.get(name, math.nan) for r in rs])
        )
    columns.append(_text("best_fit", [r.best_fit or "" for r in rs]))
    return Table(
        name="monte_carlo",
        title="Monte Carlo statistics per response",
        description=f"One row per response; failure-probability intervals are "
        f"{stats.settings.confidence:.0%} Clopper-Pearson intervals. failed_samples have no "
        "value (their run failed); failure_probability_failed_safe and _failed_failing count "
        "them as all safe and as all failing (bounds on the Pf of the complete sample), and "
        "the bounds_ci columns widen those bounds by the sampling interval.",
        columns=tuple(columns),
    )


def sensitivity_table(stats: MonteCarloStatistics, design: SampleDesign) -> Table:
    """``monte_carlo_sensitivity.csv``: rank correlations and Sobol' indices per input."""
    names: list[str] = []
    for r in stats.responses:
        for name in [*r.spearman, *(r.sobol or {})]:
            if name not in names:
                names.append(name)
    resp, inp, rho, p, s1, s1c, st, stc = [], [], [], [], [], [], [], []
    for r in stats.responses:
        for name in names:
            if name not in r.spearman and not (r.sobol and name in r.sobol):
                continue
            resp.append(r.response.name)
            inp.append(name)
            a, b = r.spearman.get(name, (math.nan, math.nan))
            rho.append(a)
            p.append(b)
            q = (r.sobol or {}).get(name, (math.nan,) * 4)
            s1.append(q[0])
            s1c.append(q[1])
            st.append(q[2])
            stc.append(q[3])
    return Table(
        name="monte_carlo_sensitivity",
        title="Sensitivity of the responses to the inputs",
        description="Spearman rank correlation with its two-sided p-value; Sobol' first-order "
        "and total indices with their confidence half-widths (saltelli sampler only).",
        columns=(
            _text("response", resp),
            _text("input", inp),
            _num("spearman", rho),
            _num("spearman_p_value", p),
            _num("sobol_first", s1),
            _num("sobol_first_conf", s1c),
            _num("sobol_total", st),
            _num("sobol_total_conf", stc),
        ),
    )


def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "_", text).strip("_").lower() or "x"


def figures(stats: MonteCarloStatistics, design: SampleDesign) -> tuple[Figure, ...]:
    """Histograms with fitted densities and limits, scatter plots, sensitivity bars."""
    out: list[Figure] = []
    inputs = stats.inputs
    for r in stats.responses:
        data = r.values[np.isfinite(r.values)]
        if data.size < 2:
            continue
        slug = _slug(r.response.name)
        lo, hi = float(data.min()), float(data.max())
        pad = 0.05 * (hi - lo or abs(hi) or 1.0)
        grid = np.linspace(lo - pad, hi + pad, 200)
        series = [Series("samples", data, np.empty(0), kind="histogram")]
        for name, fitted in r.fits.items():
            series.append(Series(f"{name} fit", grid, fitted.pdf(grid)))
        lines = []
        if r.limit is not None:
            lines.append((r.limit, "limit"))
        if r.response.lower_limit is not None:
            lines.append((r.response.lower_limit, "lower limit"))
        out.append(
            Figure(
                name=f"monte_carlo_hist_{slug}",
                title=f"Distribution of {r.response.name}",
                x_quantity="value",
                y_quantity="probability_density",
                x_label=r.response.name,
                y_label="probability density",
                series=tuple(series),
                vertical_lines=tuple(lines),
            )
        )
        ranked = sorted(
            (name for name in r.spearman if np.isfinite(r.spearman[name][0])),
            key=lambda n: -abs(r.spearman[n][0]),
        )
        for name in ranked[:SCATTER_PER_RESPONSE]:
            x = inputs[name][design.statistics_rows]
            out.append(
                Figure(
                    name=f"monte_carlo_scatter_{slug}_{_slug(name)}",
                    title=f"{r.response.name} against {name} (Spearman {r.spearman[name][0]:.3f})",
                    x_quantity="value",
                    y_quantity="value",
                    x_label=name,
                    y_label=r.response.name,
                    series=(Series("samples", x, r.values, kind="scatter"),),
                    horizontal_lines=tuple(lines),
                )
            )
        names = list(r.spearman)
        bars = [
            Series(
                "Spearman rho",
                np.arange(len(names)),
                np.array([r.spearman[n][0] for n in names]),
                kind="bar",
            )
        ]
        if r.sobol is not None:
            names = list(dict.fromkeys([*names, *r.sobol]))
            bars = [
                Series(
                    "Spearman rho",
                    np.arange(len(names)),
                    np.array([r.spearman.get(n, (np.nan,))[0] for n in names]),
                    kind="bar",
                ),
                Series(
                    "Sobol' first order",
                    np.arange(len(names)),
                    np.array([r.sobol.get(n, (np.nan,))[0] for n in names]),
                    kind="bar",
                ),
                Series(
                    "Sobol' total",
                    np.arange(len(names)),
                    np.array([r.sobol.get(n, (np.nan,) * 3)[2] for n in names]),
                    kind="bar",
                ),
            ]
        out.append(
            Figure(
                name=f"monte_carlo_sensitivity_{slug}",
                title=f"Sensitivity of {r.response.name}",
                x_quantity="value",
                y_quantity="sensitivity_index",
                x_label="input",
                y_label="index",
                series=tuple(bars),
                x_tick_labels=tuple(names),
                horizontal_lines=((0.0, ""),),
            )
        )
    return tuple(out)


_REPORT_COLUMNS = (
    "response",
    "samples",
    "limit",
    "failures",
    "failure_probability",
    "failure_probability_ci_low",
    "failure_probability_ci_high",
    "reliability_index",
    "mean",
    "std",
    "best_fit",
)


#: Added to the report's columns when some samples gave no answer.
_REPORT_FAILED_COLUMNS = (
    "failed_samples",
    "failure_probability_failed_safe",
    "failure_probability_failed_failing",
)


def _narrow(table: Table, failed: bool = False) -> Table:
    """The report's view of the statistics table (every column is in the CSV); the columns of
    the failed samples when some failed."""
    shown = _REPORT_COLUMNS + (_REPORT_FAILED_COLUMNS if failed else ())
    keep = tuple(c for c in table.columns if c.header in shown)
    return Table(table.name, table.title, keep, table.description)


def failed_samples_warning(stats: MonteCarloStatistics) -> Diagnostic | None:
    """The warning of samples without an answer, with their effect on every Pf; None if all
    samples answered."""
    unanswered = max((r.unanswered for r in stats.responses), default=0)
    if not unanswered:
        return None
    bounds = "; ".join(
        f"{r.response.name} Pf {r.pf.estimate:.4g} without them, "
        f"{r.pf_safe.estimate:.4g} to {r.pf_failing.estimate:.4g} with them"
        if r.pf is not None
        else f"{r.response.name} Pf {r.pf_safe.estimate:.4g} to {r.pf_failing.estimate:.4g}"
        for r in stats.responses
        if r.pf_safe is not None and r.pf_failing is not None
    )
    total = stats.responses[0].values.size
    return Diagnostic(
        "monte-carlo-failed-samples",
        f"{unanswered} of {total} Monte Carlo samples gave no answer (their runs failed; the "
        "errors are in batch.csv)" + (f": {bounds}" if bounds else ""),
        "This warning appears because the failure probabilities count only the samples that "
        "gave an answer; a failed sample could have been safe or failing, so the Pf of the "
        "complete sample lies between the two bounds (failed samples all safe, all failing). "
        "Fix or rerun the failed samples (riser batch --retry-failed) to close the bounds.",
        source=NAME,
    )


def monte_carlo_output(stats: MonteCarloStatistics, design: SampleDesign, rows) -> AnalysisOutput:
    """The ``monte_carlo`` section: summary, tables, figures and report."""
    rows = list(rows)
    mc = stats.settings
    stats_table = statistics_table(stats)
    sens_table = sensitivity_table(stats, design)
    figs = figures(stats, design)
    sampler_text = {
        "lhs": "a Latin hypercube (scipy.stats.qmc.LatinHypercube)",
        "sobol": "a scrambled Sobol' sequence (scipy.stats.qmc.Sobol)",
        "random": "pseudo-random numbers (NumPy default_rng)",
        "saltelli": "a Saltelli design (SALib), N (d + 2) runs for Sobol' indices",
    }[mc.sampler]
    report: list[Block] = [
        Paragraph(
            (
                f"{stats.runs} runs of the ",
                Code(mc.analysis),
                f" analysis ({stats.completed} completed, {stats.failed} failed), sampled "
                f"with {sampler_text}, seed {mc.seed}. Distributions with bounds are truncated "
                "(inverse CDF on the truncated probability range); expressions are clipped to "
                "their bounds. Failure probabilities are counts of samples beyond the limit "
                f"with {mc.confidence:.0%} Clopper-Pearson intervals; reliability index "
                "beta = -Phi^-1(Pf). Spearman rank correlations use a direction's cos and sin "
                "(Wang, Zhou & Hu 2025, section 3.5).",
            )
        ),
        *[Paragraph(f"Note: {note}.") for note in stats.notes],
        *_failed_paragraphs(stats),
        TableBlock(_narrow(stats_table, failed=any(r.unanswered for r in stats.responses))),
        TableBlock(sens_table, max_rows=40),
        *[FigureRef(f.name) for f in figs],
    ]
    warning = failed_samples_warning(stats)
    return AnalysisOutput(
        name=NAME,
        title=TITLE,
        summary=_summary(stats),
        tables=(samples_table(stats, design, rows), stats_table, sens_table),
        figures=figs,
        report=tuple(report),
        warnings=() if warning is None else (warning,),
    )


def _failed_paragraphs(stats: MonteCarloStatistics) -> list[Paragraph]:
    unanswered = max((r.unanswered for r in stats.responses), default=0)
    if not unanswered:
        return []
    return [
        Paragraph(
            f"{unanswered} samples gave no answer (failed runs; their errors are in the batch "
            "section and batch.csv). The failure probabilities, statistics and fits use the "
            "samples that answered; failure_probability_failed_safe and "
            "failure_probability_failed_failing count the failed samples as all safe and as "
            "all failing, bounds on the Pf of the complete sample."
        )
    ]
