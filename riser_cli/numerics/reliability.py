"""Reliability statistics of Monte Carlo responses: failure probability, reliability index,
distribution fits with goodness of fit, rank correlations.

- Failure probability Pf = k / n, with the exact (Clopper & Pearson 1934) binomial confidence
  interval, which never undercovers, also for k = 0 (upper bound 1 - (alpha/2)^(1/n), about
  3.7 / n at 95 %). It assumes independent samples: for a Latin hypercube design it is
  conservative for monotone responses, whose LHS variance is at most the Monte Carlo one
  (McKay, Beckman & Conover 1979, theorem 2).
- Samples without an answer (a run that failed) cannot be counted either way: Pf with them
  counted as all safe and as all failing bounds the Pf of the complete sample
  (:func:`failure_probability_bounds`).
- Reliability index beta = -Phi^-1(Pf) (Madsen, Krenk & Lind 1986, eq 5.8); Wang, Zhou & Hu
  (2025, Table 10) report the same beta for their Pf.
- Fits by maximum likelihood: lognormal and two-parameter Weibull with location 0, Gumbel (largest
  value) with location and scale; goodness of fit by the Kolmogorov-Smirnov statistic and
  p-value, and the Anderson-Darling statistic A^2 (Anderson & Darling 1954; D'Agostino &
  Stephens 1986, eq 4.2). The parameters come from the same data, so the KS p-value is
  optimistic (Lilliefors 1967): read it as a ranking, not as a test at its nominal level.
- Spearman rank correlation rho_s with its two-sided p-value (scipy.stats.spearmanr).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np

# scipy.stats and scipy.signal are imported where they are used: together they take most of a
# second, which every command of the CLI (riser validate among them) would pay at start-up.

#: Distributions :func:`fit` knows.
FITS = ("lognormal", "weibull", "gumbel")


@dataclass(frozen=True)
class FailureProbability:
    """An estimated failure probability.

    Attributes
    ----------
    failures, samples : int
        k failures out of n samples.
    estimate : float
        k / n.
    low, high : float
        Bounds of the two-sided Clopper-Pearson interval at ``confidence``.
    confidence : float
    """

    failures: int
    samples: int
    estimate: float
    low: float
    high: float
    confidence: float = 0.95


def failure_probability(
    failures: int, samples: int, confidence: float = 0.95
) -> FailureProbability:
    """k / n with the exact Clopper-Pearson interval (Clopper & Pearson 1934).

    low = B^-1(alpha/2; k, n - k + 1), high = B^-1(1 - alpha/2; k + 1, n - k), with B^-1 the
    inverse beta CDF and alpha = 1 - confidence; low = 0 for k = 0, high = 1 for k = n.
    """
    from scipy import stats

    if samples <= 0:
        return FailureProbability(failures, samples, math.nan, math.nan, math.nan, confidence)
    if not 0 <= failures <= samples:
        raise ValueError(f"failures {failures} outside [0, {samples}]")
    alpha = 1.0 - confidence
    k, n = failures, samples
    low = 0.0 if k == 0 else float(stats.beta.ppf(alpha / 2, k, n - k + 1))
    high = 1.0 if k == n else float(stats.beta.ppf(1 - alpha / 2, k + 1, n - k))
    return FailureProbability(k, n, k / n, low, high, confidence)


def failure_probability_bounds(
    failures: int, samples: int, unanswered: int, confidence: float = 0.95
) -> tuple[FailureProbability, FailureProbability]:
    """Pf over all ``samples + unanswered`` samples, those without an answer (a failed run)
    counted as all safe and as all failing: the lower and upper bounds of the Pf the complete
    sample would give, whatever the unanswered samples would have shown.

    Returns
    -------
    (FailureProbability, FailureProbability)
        k / (n + m) and (k + m) / (n + m), each with its Clopper-Pearson interval; the low end
        of the first and the high end of the second bound the Pf with the sampling
        uncertainty and the unanswered samples together.
    """
    total = samples + unanswered
    return (
        failure_probability(failures, total, confidence),
        failure_probability(failures + unanswered, total, confidence),
    )


def reliability_index(pf: float) -> float:
    """beta = -Phi^-1(Pf): +inf for Pf = 0, -inf for Pf = 1, NaN for NaN."""
    from scipy import stats

    if math.isnan(pf):
        return math.nan
    return float(-stats.norm.ppf(pf))


@dataclass(frozen=True)
class Fit:
    """A distribution fitted to a sample.

    Attributes
    ----------
    distribution : str
        ``lognormal``, ``weibull`` or ``gumbel``.
    parameters : dict
        In the case-file spelling: lognormal {mu, sigma} of ln x, weibull {scale, shape},
        gumbel {loc, scale}.
    ks_statistic, ks_p_value : float
        Kolmogorov-Smirnov distance to the fitted CDF and its p-value.
    ad_statistic : float
        Anderson-Darling A^2 against the fitted CDF.
    """

    distribution: str
    parameters: dict[str, float]
    ks_statistic: float
    ks_p_value: float
    ad_statistic: float
    _frozen: Any  # a frozen scipy.stats distribution (scipy is untyped)

    def pdf(self, x: np.ndarray) -> np.ndarray:
        """Fitted density."""
        return np.asarray(self._frozen.pdf(x), dtype=float)

    def exceedance(self, limit: float) -> float:
        """P(X > limit) of the fitted distribution."""
        return float(self._frozen.sf(limit))

    def non_exceedance(self, limit: float) -> float:
        """P(X < limit) of the fitted distribution."""
        return float(self._frozen.cdf(limit))


def anderson_darling(sorted_cdf: np.ndarray) -> float:
    """A^2 = -n - (1/n) sum (2i - 1) [ln z_i + ln(1 - z_(n+1-i))] of sorted fitted CDF values."""
    z = np.clip(np.asarray(sorted_cdf, dtype=float), 1e-300, 1.0 - 1e-16)
    n = z.size
    i = np.arange(1, n + 1)
    return float(-n - np.mean((2 * i - 1) * (np.log(z) + np.log1p(-z[::-1]))))


def fit(name: str, data: np.ndarray) -> Fit | None:
    """Maximum-likelihood fit of ``name`` to ``data``; None when it does not apply.

    Lognormal and Weibull need positive data (location fixed at 0); every fit needs at least 3
    distinct values.
    """
    from scipy import stats

    x = np.asarray(data, dtype=float)
    x = x[np.isfinite(x)]
    if x.size < 3 or np.ptp(x) == 0.0:
        return None
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)
        if name == "lognormal":
            if np.any(x <= 0):
                return None
            logs = np.log(x)
            # the MLE of a lognormal with location 0 is the mean and (biased) std of ln x
            mu, sigma = float(logs.mean()), float(logs.std())
            frozen = stats.lognorm(s=sigma, scale=math.exp(mu))
            params = {"mu": mu, "sigma": sigma}
        elif name == "weibull":
            if np.any(x <= 0):
                return None
            shape, _, scale = stats.weibull_min.fit(x, floc=0.0)
            frozen = stats.weibull_min(c=shape, scale=scale)
            params = {"scale": float(scale), "shape": float(shape)}
        elif name == "gumbel":
            loc, scale = stats.gumbel_r.fit(x)
            frozen = stats.gumbel_r(loc=loc, scale=scale)
            params = {"loc": float(loc), "scale": float(scale)}
        else:
            raise ValueError(f"unknown fit {name!r} (allowed: {', '.join(FITS)})")
        ks = stats.kstest(x, frozen.cdf)
        ad = anderson_darling(frozen.cdf(np.sort(x)))
    return Fit(name, params, float(ks.statistic), float(ks.pvalue), ad, frozen)


def spearman(x: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """Spearman rank correlation of ``x`` and ``y`` and its two-sided p-value.

    NaN pairs are dropped; a constant input or fewer than 3 pairs gives (NaN, NaN).
    """
    from scipy import stats

    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    keep = np.isfinite(x) & np.isfinite(y)
    x, y = x[keep], y[keep]
    if x.size < 3 or np.ptp(x) == 0.0 or np.ptp(y) == 0.0:
        return math.nan, math.nan
    result = stats.spearmanr(x, y)
    return float(result.statistic), float(result.pvalue)
