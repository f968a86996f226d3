"""Sampling designs on the unit hypercube and inverse-CDF transforms of truncated distributions.

A Monte Carlo sample is built in two steps, so that it is reproducible from the seed alone
whatever machine or worker count runs the analyses:

1. a design U of shape (n, d) of numbers in (0, 1): Latin hypercube (McKay, Beckman & Conover
   1979), scrambled Sobol' (Owen scrambling) or plain pseudo-random, from
   :mod:`scipy.stats.qmc` seeded with the batch seed;
2. each column transformed by the inverse CDF of its variable's distribution,
   x = F^-1(u). With bounds [a, b] the distribution is *truncated*: x = F^-1(F(a) + u (F(b) -
   F(a))), which samples the density f(x) / (F(b) - F(a)) on [a, b] exactly and keeps the
   stratification of the design (Devroye 1986, section II.2.2). In the far upper tail
   (F(a) > 1/2) the same map is written with the survival function to keep its precision.
"""

from __future__ import annotations

import inspect
import math
import warnings
from collections.abc import Mapping

import numpy as np

# scipy.stats and scipy.signal are imported where they are used: together they take most of a
# second, which every command of the CLI (riser validate among them) would pay at start-up.

#: Parameters of each distribution, in the case-file spelling.
DISTRIBUTION_PARAMETERS: dict[str, tuple[str, ...]] = {
    "weibull": ("scale", "shape"),
    "normal": ("mean", "std"),
    "lognormal": ("mu", "sigma"),
    "uniform": ("low", "high"),
    "triangular": ("low", "mode", "high"),
    "gumbel": ("loc", "scale"),
}

#: Samplers that draw from the joint distribution (one row per sample).
SAMPLERS = ("lhs", "sobol", "random")

# keep u strictly inside (0, 1): an unbounded distribution has F^-1(0) = -inf
_U_EPS = 1.0e-12


def parameter_problem(kind: str, params: Mapping[str, float]) -> str | None:
    """Why ``params`` do not define a ``kind`` distribution, or None when they do."""
    if kind not in DISTRIBUTION_PARAMETERS:
        return f"unknown distribution {kind!r} (allowed: {', '.join(DISTRIBUTION_PARAMETERS)})"
    missing = [p for p in DISTRIBUTION_PARAMETERS[kind] if p not in params]
    if missing:
        return f"a {kind} distribution needs {', '.join(missing)}"
    p = params
    positive = {
        "weibull": ("scale", "shape"),
        "normal": ("std",),
        "lognormal": ("sigma",),
        "gumbel": ("scale",),
    }.get(kind, ())
    for name in positive:
        if not p[name] > 0:
            return f"{kind} {name} must be > 0, got {p[name]!r}"
    if kind in ("uniform", "triangular") and not p["high"] > p["low"]:
        return f"{kind} needs high > low, got low {p['low']!r} and high {p['high']!r}"
    if kind == "triangular" and not p["low"] <= p["mode"] <= p["high"]:
        return f"triangular mode must lie in [low, high], got {p['mode']!r}"
    return None


def distribution(kind: str, params: Mapping[str, float]):
    """The :mod:`scipy.stats` frozen distribution of a case-file distribution.

    - weibull {scale lambda, shape k}: F = 1 - exp(-(x/lambda)^k) (``weibull_min``);
    - normal {mean, std};
    - lognormal {mu, sigma}: ln x ~ N(mu, sigma^2) (``lognorm(s=sigma, scale=exp(mu))``);
    - uniform {low, high};
    - triangular {low, mode, high};
    - gumbel {loc, scale}: the largest-value Gumbel, F = exp(-exp(-(x - loc)/scale))
      (``gumbel_r``).
    """
    from scipy import stats

    problem = parameter_problem(kind, params)
    if problem:
        raise ValueError(problem)
    p = params
    if kind == "weibull":
        return stats.weibull_min(c=p["shape"], scale=p["scale"])
    if kind == "normal":
        return stats.norm(loc=p["mean"], scale=p["std"])
    if kind == "lognormal":
        return stats.lognorm(s=p["sigma"], scale=math.exp(p["mu"]))
    if kind == "uniform":
        return stats.uniform(loc=p["low"], scale=p["high"] - p["low"])
    if kind == "triangular":
        width = p["high"] - p["low"]
        return stats.triang(c=(p["mode"] - p["low"]) / width, loc=p["low"], scale=width)
    return stats.gumbel_r(loc=p["loc"], scale=p["scale"])


def truncation_mass(kind: str, params: Mapping[str, float], bounds) -> float:
    """Probability F(b) - F(a) that the untruncated variable falls inside ``bounds``."""
    dist = distribution(kind, params)
    low, high = bounds
    return float(dist.cdf(high) - dist.cdf(low))


def inverse_cdf(
    kind: str,
    params: Mapping[str, float],
    u: np.ndarray,
    bounds: tuple[float, float] | None = None,
) -> np.ndarray:
    """x = F^-1(u) of a (truncated) distribution, for uniform numbers ``u`` in (0, 1).

    Parameters
    ----------
    kind, params
        Distribution name and parameters (see :func:`distribution`).
    u : ndarray
        Uniform numbers.
    bounds : (low, high) or None
        Truncation bounds in the variable's unit; the result lies in [low, high].

    Raises
    ------
    ValueError
        Bad parameters, or bounds that hold no probability.
    """
    dist = distribution(kind, params)
    u = np.clip(np.asarray(u, dtype=float), _U_EPS, 1.0 - _U_EPS)
    if bounds is None:
        return np.asarray(dist.ppf(u), dtype=float)
    low, high = float(bounds[0]), float(bounds[1])
    if not high > low:
        raise ValueError(f"bounds need low < high, got [{low:g}, {high:g}]")
    f_low, f_high = float(dist.cdf(low)), float(dist.cdf(high))
    if not f_high > f_low:
        raise ValueError(
            f"the {kind} distribution has no probability inside the bounds [{low:g}, {high:g}]"
        )
    if f_low > 0.5:
        # upper tail: work with survival probabilities, which keep their digits there
        s_low, s_high = float(dist.sf(low)), float(dist.sf(high))
        x = dist.isf(s_low - u * (s_low - s_high))
    else:
        x = dist.ppf(f_low + u * (f_high - f_low))
    return np.clip(np.asarray(x, dtype=float), low, high)


def _generator_keyword(cls) -> str:
    """``rng`` (SciPy >= 1.15) or ``seed`` (older), the keyword that takes a Generator."""
    return "rng" if "rng" in inspect.signature(cls.__init__).parameters else "seed"


def unit_design(sampler: str, n: int, d: int, seed: int) -> np.ndarray:
    """A design of ``n`` points in (0, 1)^d.

    Parameters
    ----------
    sampler : {"lhs", "sobol", "random"}
        Latin hypercube (``qmc.LatinHypercube``, random positions inside the strata), scrambled
        Sobol' sequence (``qmc.Sobol``; balanced for n a power of 2) or pseudo-random.
    n, d : int
        Points and dimensions.
    seed : int
        Seed of a NumPy ``default_rng`` handed to the sampler: the same seed gives the same
        design.
    """
    from scipy.stats import qmc

    if d == 0:
        return np.empty((n, 0))
    rng = np.random.default_rng(seed)
    if sampler == "lhs":
        engine = qmc.LatinHypercube(d, **{_generator_keyword(qmc.LatinHypercube): rng})
        return engine.random(n)
    if sampler == "sobol":
        engine = qmc.Sobol(d, scramble=True, **{_generator_keyword(qmc.Sobol): rng})
        with warnings.catch_warnings():
            # the balance warning for n not a power of 2 is reported by the caller
            warnings.simplefilter("ignore", UserWarning)
            return engine.random(n)
    if sampler == "random":
        return rng.random((n, d))
    raise ValueError(f"unknown sampler {sampler!r} (allowed: {', '.join(SAMPLERS)})")
