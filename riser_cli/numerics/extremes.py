"""Extreme statistics of random responses: peaks, Gumbel and Weibull fits (kernel).

Used for several realisations (seeds) of one sea state in the time domain
(docs/extreme-statistics.md, standards.md 3.8):

- :func:`global_peaks`: the largest value of each cycle between two up-crossings of the mean;
- :func:`gumbel_moments` (method of moments, Gumbel 1958 sec. 6.2.3) and :func:`gumbel_ml`
  (maximum likelihood) fit the distribution of the largest value of a record to the maxima of
  several records; :meth:`GumbelFit.scaled` carries it from the record's duration to a
  storm's (the maximum of ``n`` independent records: location + scale ln n);
- :func:`weibull_over_threshold` fits the peaks of a record above a threshold (a Weibull
  tail, maximum likelihood) and gives the most probable storm maximum as a second estimate;
- :func:`rayleigh_mpm`: the closed form sigma sqrt(2 ln N) of a narrow-band Gaussian
  response (standards.md 3.4), the check of both.

Arrays in, numbers out: nothing of the package is imported.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: Euler-Mascheroni constant: the mean of the standard Gumbel distribution.
EULER_GAMMA = 0.5772156649015329
#: Default peaks-over-threshold level, in standard deviations above the mean.
POT_THRESHOLD_SIGMAS = 1.4


@dataclass(frozen=True)
class GumbelFit:
    """Gumbel (type I, largest value) distribution F(x) = exp(-exp(-(x - mu) / beta)).

    Attributes
    ----------
    location : float
        mu, the mode (most probable value) [unit of the data].
    scale : float
        beta > 0 (0 for data without scatter) [unit of the data].
    """

    location: float
    scale: float

    @property
    def mode(self) -> float:
        """Most probable value: the location mu."""
        return self.location

    @property
    def mean(self) -> float:
        """Mean mu + gamma beta (gamma = 0.5772, Euler's constant)."""
        return self.location + EULER_GAMMA * self.scale

    def quantile(self, p: float) -> float:
        """Value not exceeded with probability ``p``: mu - beta ln(-ln p).

        >>> round(GumbelFit(10.0, 2.0).quantile(0.9), 4)
        14.5007
        """
        if not 0.0 < p < 1.0:
            raise ValueError(f"probability must lie in (0, 1), not {p}")
        return self.location - self.scale * math.log(-math.log(p))

    def scaled(self, n: float) -> GumbelFit:
        """The distribution of the largest of ``n`` independent values of this one.

        F^n(x) = exp(-n exp(-(x - mu)/beta)) = exp(-exp(-(x - mu - beta ln n)/beta)): the
        same scale, the location moved by beta ln n (Gumbel 1958 sec. 5.2.1, the stability
        of the type I distribution). ``n`` need not be whole (a storm 2.5 records long).

        >>> GumbelFit(1.0, 0.5).scaled(math.e).location
        1.5
        """
        if n <= 0.0:
            raise ValueError(f"n must be positive, not {n}")
        return GumbelFit(self.location + self.scale * math.log(n), self.scale)


def gumbel_moments(samples) -> GumbelFit:
    """Gumbel fit by the method of moments (Gumbel 1958 sec. 6.2.3).

    beta = sqrt(6) s / pi and mu = m - gamma beta, with m the mean and s the standard
    deviation (n - 1 in the denominator) of the samples, gamma = 0.5772. Unbiased enough for
    the few seeds of a design run, and it needs no iteration (maximum likelihood,
    :func:`gumbel_ml`, has a smaller variance for many samples).

    Parameters
    ----------
    samples : array_like, shape (n,)
        Maxima of ``n >= 2`` independent records of the same process.
    """
    x = np.asarray(samples, dtype=float).ravel()
    if x.size < 2:
        raise ValueError("a Gumbel fit needs the maxima of at least two records")
    scale = math.sqrt(6.0) * float(np.std(x, ddof=1)) / math.pi
    return GumbelFit(float(np.mean(x)) - EULER_GAMMA * scale, scale)


def gumbel_ml(samples) -> GumbelFit:
    """Gumbel fit by maximum likelihood (Gumbel 1958 sec. 6.2.4).

    The likelihood equations reduce to one in beta,
    ``beta = mean(x) - sum(x e^{-x/beta}) / sum(e^{-x/beta})``, solved by bracketing
    (``scipy.optimize.brentq``); then ``mu = -beta ln(mean(e^{-x/beta}))``. Samples without
    scatter give beta = 0.
    """
    from scipy.optimize import brentq

    x = np.asarray(samples, dtype=float).ravel()
    if x.size < 2:
        raise ValueError("a Gumbel fit needs the maxima of at least two records")
    spread = float(np.std(x, ddof=1))
    if spread == 0.0:
        return GumbelFit(float(x[0]), 0.0)
    centre = float(np.mean(x))
    y = x - centre  # shifted for the exponentials; the fit moves with the data

    low = float(y.min())

    def weights(beta: float) -> np.ndarray:
        # e^{-y/beta} scaled by e^{low/beta} so that none overflows (all <= 1)
        return np.exp(-(y - low) / beta)

    def equation(beta: float) -> float:
        w = weights(beta)
        return beta + float(np.sum(y * w) / np.sum(w))  # mean(y) = 0

    beta = float(brentq(equation, 1e-6 * spread, 10.0 * spread, xtol=1e-12 * spread))
    # mu = -beta ln mean(e^{-x/beta}), with x = centre + y and the scaling undone
    location = centre + low - beta * math.log(float(np.mean(weights(beta))))
    return GumbelFit(location, beta)


def global_peaks(x, mean: float | None = None) -> np.ndarray:
    """The largest value of each cycle of a record: its global maxima.

    A cycle runs from one up-crossing of the mean to the next; the value before the first and
    after the last up-crossing (incomplete cycles) is left out. For a narrow-band Gaussian
    process the global maxima above the mean are Rayleigh distributed (standards.md 3.4).

    Parameters
    ----------
    x : array_like, shape (n,)
        Uniformly sampled record.
    mean : float, optional
        Level of the crossings; default the record's mean.

    Returns
    -------
    ndarray
        One peak per complete cycle, in time order.

    >>> global_peaks([0.0, 1.0, -1.0, 2.0, 3.0, -1.0, 0.5, -0.5], mean=0.0).tolist()
    [1.0, 3.0]
    """
    v = np.asarray(x, dtype=float).ravel()
    level = float(np.mean(v)) if mean is None else float(mean)
    above = v > level
    ups = np.flatnonzero(~above[:-1] & above[1:]) + 1
    if ups.size < 2:
        return np.empty(0)
    return np.maximum.reduceat(v[ups[0] : ups[-1]], ups[:-1] - ups[0])


@dataclass(frozen=True)
class WeibullTail:
    """Weibull tail of the peaks above a threshold u (fitted by :func:`weibull_over_threshold`).

    P(X > x | X > u) = exp(-((x - x0)^k - (u - x0)^k) / lambda^k) for x >= u, the Weibull
    distribution of the peaks about the reference x0 (the record's mean), truncated at u.

    Attributes
    ----------
    reference : float
        x0, the level the peaks are measured from [unit of the data].
    threshold : float
        u [unit of the data].
    scale : float
        lambda > 0 [unit of the data].
    shape : float
        k > 0 [-] (2 for the Rayleigh peaks of a narrow-band Gaussian response).
    rate : float
        Peaks above u per unit time [1/s].
    count : int
        Peaks above u the fit used.
    """

    reference: float
    threshold: float
    scale: float
    shape: float
    rate: float
    count: int

    def most_probable_maximum(self, duration: float) -> float:
        """Most probable largest peak over ``duration`` [s].

        With N = rate x duration peaks above u, the value exceeded by one of them on average,
        P(X > x | X > u) = 1/N: (x - x0)^k = (u - x0)^k + lambda^k ln N. For the Rayleigh
        peaks of a Gaussian response (k = 2, lambda = sigma sqrt 2) it is sigma sqrt(2 ln N_all)
        whatever u (standards.md 3.4). Below one expected exceedance it is u.
        """
        n = self.rate * duration
        h = (self.threshold - self.reference) ** self.shape
        if n > 1.0:
            h += self.scale**self.shape * math.log(n)
        return self.reference + h ** (1.0 / self.shape)


def weibull_over_threshold(
    peaks, reference: float, threshold: float, duration: float
) -> WeibullTail:
    """Maximum-likelihood Weibull tail of the peaks above a threshold.

    For a fixed shape k the quantities ``(x - x0)^k - (u - x0)^k`` of the peaks above u are
    exponential with mean lambda^k, so the likelihood is maximised over k alone (bounded
    scalar search on ln k) with ``lambda^k`` their mean (profile likelihood; the Weibull
    peaks-over-threshold practice of DNV-RP-C205 (2019) ch. 3 and DNV-OS-F201 App. on
    extremes from simulations, standards.md 3.8).

    Parameters
    ----------
    peaks : array_like
        Global maxima of the records (:func:`global_peaks`), all records of one sea state
        pooled.
    reference : float
        x0: the level the peaks are measured from (the mean of the response).
    threshold : float
        u > x0, e.g. mean + 1.4 sigma (:data:`POT_THRESHOLD_SIGMAS`).
    duration : float
        Total duration of the records the peaks come from [s] (the rate of exceedances).

    Raises
    ------
    ValueError
        Fewer than 3 peaks above the threshold, or the threshold not above the reference.
    """
    from scipy.optimize import minimize_scalar

    if not threshold > reference:
        raise ValueError("the threshold must lie above the reference level")
    x = np.asarray(peaks, dtype=float).ravel()
    h = x[x > threshold] - reference
    d = threshold - reference
    if h.size < 3:
        raise ValueError(f"{h.size} peaks above the threshold; a Weibull fit needs 3")
    logs = np.log(h)

    def negative_log_likelihood(log_k: float) -> float:
        k = math.exp(log_k)
        theta = float(np.mean(h**k - d**k))
        if theta <= 0.0:
            return math.inf
        # log f(h) - log S(d) = log k + (k - 1) log h - log theta - (h^k - d^k)/theta
        return -(h.size * (math.log(k) - math.log(theta) - 1.0) + (k - 1.0) * float(logs.sum()))

    best = minimize_scalar(
        negative_log_likelihood, bounds=(math.log(0.2), math.log(20.0)), method="bounded"
    )
    k = math.exp(float(best.x))
    theta = float(np.mean(h**k - d**k))
    return WeibullTail(
        reference=float(reference),
        threshold=float(threshold),
        scale=theta ** (1.0 / k),
        shape=k,
        rate=h.size / duration,
        count=int(h.size),
    )


def rayleigh_mpm(sigma: float, cycles: float) -> float:
    """Most probable maximum of ``cycles`` Rayleigh amplitudes: sigma sqrt(2 ln N).

    The closed form for a narrow-band Gaussian response of standard deviation sigma
    (standards.md 3.4).

    >>> round(rayleigh_mpm(1.0, 1000.0), 4)
    3.7169
    """
    return sigma * math.sqrt(2.0 * math.log(cycles))
