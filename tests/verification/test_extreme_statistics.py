"""Extreme statistics (riser_cli.numerics.extremes) against closed forms of Gaussian responses.

The synthetic response is a stationary narrow-band Gaussian process: white noise through the
second-order filter x_t = phi1 x_(t-1) + phi2 x_(t-2) + e_t (a sampled damped oscillator),
whose variance gamma0 = (1 - phi2) / ((1 + phi2) ((1 - phi2)^2 - phi1^2)) and lag-one
correlation rho1 = phi1 / (1 - phi2) are exact (Box & Jenkins, AR(2)); the records are scaled
to unit variance. Its mean up-crossings per sample, arccos(rho1) / (2 pi) (Rice's formula for
a sampled Gaussian sequence: P(sign change between two samples) = arccos(rho1) / pi), give the
number of cycles N of a record, so every reference below is independent of the code.
"""

from __future__ import annotations

import doctest
import math

import numpy as np
import pytest
from scipy.signal import lfilter

from riser_cli.numerics import extremes
from riser_cli.numerics.extremes import (
    EULER_GAMMA,
    GumbelFit,
    global_peaks,
    gumbel_ml,
    gumbel_moments,
    rayleigh_mpm,
    weibull_over_threshold,
)

#: Filter pole radius and samples per cycle: a narrow band (damping about 0.3 %).
RADIUS, SAMPLES_PER_CYCLE = 0.98, 20
PHI1 = 2.0 * RADIUS * math.cos(2.0 * math.pi / SAMPLES_PER_CYCLE)
PHI2 = -(RADIUS**2)
GAMMA0 = (1.0 - PHI2) / ((1.0 + PHI2) * ((1.0 - PHI2) ** 2 - PHI1**2))
UPCROSSINGS_PER_SAMPLE = math.acos(PHI1 / (1.0 - PHI2)) / (2.0 * math.pi)


def gaussian_records(count: int, length: int, seed: int) -> np.ndarray:
    """``count`` independent unit-variance narrow-band records of ``length`` samples."""
    rng = np.random.default_rng(seed)
    warm = 2000  # the filter's start-up forgotten (r^2000 ~ 1e-18)
    e = rng.standard_normal((count, length + warm))
    x = lfilter([1.0], [1.0, -PHI1, -PHI2], e, axis=1)[:, warm:]
    return x / math.sqrt(GAMMA0)


@pytest.fixture(scope="module")
def records() -> np.ndarray:
    """300 records of about 1000 cycles each (6e6 samples, 0.5 s)."""
    return gaussian_records(300, 20_000, seed=18)


def test_the_records_have_the_known_sigma_and_cycles(records):
    """The synthetic process is what the references assume: unit sigma (1 %) and the
    closed-form rate of up-crossings (2 %, about 300 000 cycles counted)."""
    assert records.std() == pytest.approx(1.0, rel=0.01)
    cycles = np.mean([global_peaks(r).size + 1 for r in records[:20]])
    assert cycles == pytest.approx(UPCROSSINGS_PER_SAMPLE * records.shape[1], rel=0.02)


def test_the_gumbel_mode_of_the_maxima_is_sigma_sqrt_2_ln_n(records):
    """MPM of the largest of N Rayleigh cycles = sigma sqrt(2 ln N) (standards.md 3.4).

    The Gumbel fit of the 300 record maxima (both fits) has its mode within 3 % of the closed
    form: the sampling error of the mode is about 1.3 beta / sqrt(300) = 0.6 %, and the
    finite bandwidth clusters the largest peaks (fewer independent cycles than N), which puts
    the simulated mode about 1.5 % below the narrow-band limit; the Gumbel scale is the
    asymptotic sigma / sqrt(2 ln N) within 15 %.
    """
    n = UPCROSSINGS_PER_SAMPLE * records.shape[1]
    maxima = records.max(axis=1)
    for fit in (gumbel_moments(maxima), gumbel_ml(maxima)):
        assert fit.mode == pytest.approx(rayleigh_mpm(1.0, n), rel=0.03)
        assert fit.scale == pytest.approx(1.0 / math.sqrt(2.0 * math.log(n)), rel=0.15)


def test_the_weibull_tail_of_the_peaks_gives_the_same_mpm(records):
    """The peaks above 1.4 sigma of 20 records (about 7 500), fitted by the Weibull tail:
    shape near the Rayleigh 2 and the most probable maximum of one record near
    sigma sqrt(2 ln N) (the threshold's own position cancels in the closed form).

    Tolerances from 60 repetitions with 5 records each (spread 6 % of the shape and 2.6 % of
    the MPM, mean bias -0.6 %), halved for 20 records: 13 % and 5.5 %, four spreads and more,
    which chance exceeds with a probability below 1e-4.
    """
    peaks = np.concatenate([global_peaks(r, mean=0.0) for r in records[:20]])
    length = records.shape[1]
    tail = weibull_over_threshold(peaks, 0.0, 1.4, 20 * length)
    assert tail.shape == pytest.approx(2.0, rel=0.13)
    n = UPCROSSINGS_PER_SAMPLE * length
    assert tail.most_probable_maximum(length) == pytest.approx(rayleigh_mpm(1.0, n), rel=0.055)


def test_exact_rayleigh_peaks_recover_k_2_and_the_closed_form():
    """Independent Rayleigh peaks (inverse CDF, sigma 2): the fit recovers k = 2 and
    lambda = sigma sqrt 2, and its MPM for the 20 000 peaks is 2 sqrt(2 ln 20 000).

    Tolerances from 200 repetitions (spread 2.8 % of k, 1.3 % of the MPM, no bias): 12 % and
    5.5 %, four spreads (chance below 1e-4); lambda 8 % (its spread is below k's).
    """
    rng = np.random.default_rng(3)
    sigma, n = 2.0, 20_000
    peaks = sigma * np.sqrt(-2.0 * np.log(rng.uniform(size=n)))
    tail = weibull_over_threshold(peaks, 0.0, 1.4 * sigma, float(n))
    assert tail.shape == pytest.approx(2.0, rel=0.12)
    assert tail.scale == pytest.approx(sigma * math.sqrt(2.0), rel=0.08)
    mpm = tail.most_probable_maximum(float(n))
    assert mpm == pytest.approx(rayleigh_mpm(sigma, n), rel=0.055)


@pytest.mark.parametrize("fit", [gumbel_moments, gumbel_ml])
def test_a_gumbel_fit_recovers_known_parameters(fit):
    """20 000 Gumbel(mu 5, beta 2) samples: both fits recover mu and beta within 2 %
    (standard errors about 0.5 % and 0.6 %: four of them)."""
    samples = np.random.default_rng(7).gumbel(5.0, 2.0, size=20_000)
    g = fit(samples)
    assert g.location == pytest.approx(5.0, rel=0.02)
    assert g.scale == pytest.approx(2.0, rel=0.02)


def test_gumbel_quantiles_and_n_scaling_are_those_of_the_distribution():
    """P90 solves F(x) = 0.9; the largest of n Gumbel values is Gumbel with the location moved
    by beta ln n: checked by simulation (the mean of the largest of 10 of 40 000 groups,
    against mu + beta (ln 10 + gamma), 1 %)."""
    g = GumbelFit(3.0, 0.5)
    x = g.quantile(0.9)
    assert math.exp(-math.exp(-(x - 3.0) / 0.5)) == pytest.approx(0.9, rel=1e-12)
    samples = np.random.default_rng(11).gumbel(3.0, 0.5, size=(40_000, 10)).max(axis=1)
    scaled = g.scaled(10.0)
    assert samples.mean() == pytest.approx(scaled.mean, rel=0.01)
    assert scaled.mean == pytest.approx(3.0 + 0.5 * (math.log(10.0) + EULER_GAMMA))


def test_the_scatter_of_the_mean_of_seed_maxima_shrinks_as_one_over_sqrt_seeds(records):
    """The mean of the maxima of n seeds scatters from one group of n to the next with a
    standard deviation s_1 / sqrt(n) (independent seeds).

    From the 300 records: groups of n = 1, 4 and 25 seeds. The ratio of the group standard
    deviations, s_n sqrt(n) / s_1, is 1 in expectation; with m groups the sample standard
    deviation's relative error is about 1 / sqrt(2 (m - 1)) (0.04, 0.08, 0.2 for m = 300,
    75, 12), so the ratio for n = 25 has a relative spread of about 0.22 (the two errors
    combined) and the band 1 +- 0.85 is four spreads wide: chance exceeds it with
    probability below 1e-4 (the normal tail beyond 3.9 sigma; the chi distribution of 11
    degrees of freedom has a lighter upper tail and a bounded lower one). The n = 4 ratio has
    a spread of 0.09 and the band 1 +- 0.4 (4.4 spreads).
    """
    maxima = records.max(axis=1)
    s1 = maxima.std(ddof=1)
    for n, band in ((4, 0.4), (25, 0.85)):
        groups = maxima[: (maxima.size // n) * n].reshape(-1, n).mean(axis=1)
        ratio = groups.std(ddof=1) * math.sqrt(n) / s1
        assert abs(ratio - 1.0) < band, (n, ratio)


def test_the_docstring_examples_hold():
    """The examples in riser_cli.numerics.extremes (a quantile, the N-scaling by e, the
    peaks of a short record, sigma sqrt(2 ln 1000) = 3.7169) are true."""
    failed, attempted = doctest.testmod(extremes)
    assert attempted >= 4 and failed == 0
