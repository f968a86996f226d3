"""Directional spreading: closed forms of D, the directions' energy, mean and spread, and the
variance of a spread or multi-directional sea.

References are independent of the kernel's own grid quadrature: the integrals below are by
``scipy.integrate.quad`` of the textbook forms (DNV-RP-C205 3.5.8; Mitsuyasu et al. 1975),
and the sea's variance is m0 of the spectrum.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from riser_cli.model.environment import Environment, Spreading, Waves
from riser_cli.numerics.spreading import (
    direction_moments,
    discretise_directions,
    spreading_constant,
    spreading_function,
)
from riser_cli.physics.sea_state import partition_rows, wave_components

ENV = Environment(water_depth=500.0)


def _textbook(kind: str, exponent: float):
    """D of the textbook form, without the kernel's constant: normalised here by quad."""
    if kind == "cos2s":
        half = math.pi

        def shape(t):
            return math.cos(t / 2.0) ** (2.0 * exponent)
    else:
        half = math.pi / 2.0

        def shape(t):
            return math.cos(t) ** exponent

    area = quad(shape, -half, half, limit=200)[0]
    return (lambda t: shape(t) / area), half, area


@pytest.mark.parametrize(
    ("kind", "exponent"),
    [("cos2s", 1.0), ("cos2s", 2.5), ("cos2s", 15.0), ("cos2s", 100.0)]
    + [("cosn", 1.0), ("cosn", 2.0), ("cosn", 4.0), ("cosn", 10.0)],
)
def test_spreading_functions_have_unit_integral(kind, exponent):
    """The closed-form C(s), C(n) equal 1 / integral of the shape (quad, 1e-10), so D has unit
    integral over its spread; cos^2 has C = 2/pi (DNV-RP-C205 3.5.8.5 with n = 2)."""
    _, half, area = _textbook(kind, exponent)
    assert spreading_constant(kind, exponent) == pytest.approx(1.0 / area, rel=1e-10)
    total = quad(lambda t: float(spreading_function(kind, exponent, t)), -half, half, limit=200)[0]
    assert total == pytest.approx(1.0, rel=1e-9)
    assert spreading_constant("cosn", 2.0) == pytest.approx(2.0 / math.pi, rel=1e-14)


@pytest.mark.parametrize(("kind", "exponent"), [("cos2s", 4.0), ("cosn", 2.0)])
def test_equal_energy_directions_converge_to_the_spread(kind, exponent):
    """Equal-energy directions: symmetric (mean exactly the heading), and their standard
    deviation approaches D's own (quad) from below as M grows, the shortfall being the
    variance within the sectors: below 1 % at M = 31, and decreasing with M."""
    density, half, _ = _textbook(kind, exponent)
    sigma = math.sqrt(quad(lambda t: t * t * density(t), -half, half, limit=200)[0])
    assert direction_moments(kind, exponent)[1] == pytest.approx(sigma, rel=1e-6)
    errors = []
    for m in (3, 5, 9, 15, 31):
        t = discretise_directions(kind, exponent, m)
        assert t.shape == (m,)
        assert abs(float(np.mean(t))) < 1e-12
        spread = math.sqrt(float(np.mean(t**2)))
        assert spread < sigma
        errors.append(1.0 - spread / sigma)
    assert errors == sorted(errors, reverse=True)
    assert errors[-1] < 0.01


def test_each_equal_energy_sector_holds_one_mth_of_the_energy():
    """The sector edges are D's quantiles: the energy (quad) between the midpoints of the
    distribution function around each direction is 1/M; checked as the distribution function
    at each direction being inside its sector ((j, j+1)/M) for M = 7, cos-2s s = 3."""
    density, half, _ = _textbook("cos2s", 3.0)
    m = 7
    t = discretise_directions("cos2s", 3.0, m)
    cdf = np.array([quad(density, -half, float(x), limit=200)[0] for x in t])
    j = np.arange(m)
    assert np.all(cdf > j / m) and np.all(cdf < (j + 1) / m)


def test_random_directions_follow_the_spreading_function():
    """Random directions (20000 draws) have D's mean 0 and standard deviation within 3
    standard errors; the same seed gives the same draws, another seed others; a narrower
    max_angle keeps every draw inside it."""
    kind, exponent = "cosn", 2.0
    draws = discretise_directions(kind, exponent, 10, "random", seed=5, draws=2000)
    assert draws.shape == (2000, 10)
    sample = draws.ravel()
    _, sigma = direction_moments(kind, exponent)
    assert abs(sample.mean()) < 3.0 * sigma / math.sqrt(sample.size)
    assert sample.std() == pytest.approx(sigma, rel=3.0 * math.sqrt(0.5 / sample.size) * 2)
    again = discretise_directions(kind, exponent, 10, "random", seed=5, draws=2000)
    assert np.array_equal(draws, again)
    assert not np.array_equal(
        draws, discretise_directions(kind, exponent, 10, "random", seed=6, draws=2000)
    )
    narrow = discretise_directions(kind, exponent, 10, "random", max_angle=0.3, seed=5, draws=100)
    assert np.all(np.abs(narrow) <= 0.3)


def _jonswap(**kw) -> Waves:
    return Waves(type="jonswap", height=4.0, period=10.0, components=50, seed=3, **kw)


def test_spread_sea_keeps_the_variance_over_distinct_frequencies():
    """A spread sea (M = 9, ``frequencies: distinct``) has 9 x 50 components at distinct
    frequencies whose variance equals the long-crested sea's (m0 of the spectrum less the
    tails left out, within 0.2 % of Hs^2 / 16); each direction carries 1/9 of it; the
    directions' energy-weighted mean heading is the sea's heading."""
    heading = math.radians(30.0)
    long = wave_components(_jonswap(heading=heading), ENV)
    spread = wave_components(
        _jonswap(heading=heading, spreading=Spreading(type="cos2s", exponent=4.0)), ENV
    )
    assert spread.omega.size == 9 * long.omega.size
    assert np.unique(spread.omega).size == spread.omega.size
    assert spread.variance == pytest.approx(long.variance, rel=1e-12)
    assert spread.variance == pytest.approx(4.0**2 / 16.0, rel=2e-3)
    weights = spread.amplitude**2
    for direction in np.unique(spread.heading):
        share = weights[spread.heading == direction].sum() / weights.sum()
        assert share == pytest.approx(1.0 / 9.0, rel=1e-9)
    mean = float(np.sum(weights * spread.heading) / np.sum(weights))
    assert mean == pytest.approx(heading, abs=1e-12)


def test_shared_frequencies_split_every_component():
    """``frequencies: shared``: each of the 50 frequency components becomes 9 of its frequency
    and bin with amplitude a / 3, the variance exactly the long-crested sea's; with one
    direction the components are the long-crested sea's, phases included."""
    long = wave_components(_jonswap(), ENV)
    spread = wave_components(
        _jonswap(spreading=Spreading(type="cos2s", exponent=4.0, frequencies="shared")), ENV
    )
    assert spread.variance == pytest.approx(long.variance, rel=1e-12)
    assert np.array_equal(spread.omega.reshape(-1, 9)[:, 0], long.omega)
    assert np.array_equal(spread.bin_width.reshape(-1, 9)[:, 4], long.bin_width)
    assert np.allclose(spread.amplitude.reshape(-1, 9)[:, 2], long.amplitude / 3.0, rtol=1e-14)
    one = wave_components(_jonswap(spreading=Spreading("cosn", 2.0, directions=1)), ENV)
    assert np.array_equal(one.phase, long.phase) and np.array_equal(one.amplitude, long.amplitude)


def test_combined_sea_adds_the_partitions():
    """Wind sea + swell: the combined sea's variance is the sum of the partitions' (their Hs
    add in squares), each partition keeps its heading, the first partition's phases are its
    own long-crested phases and the second's differ although both have seed 3."""
    wind = _jonswap(heading=0.0)
    swell = Waves(
        type="pierson_moskowitz",
        height=2.0,
        period=16.0,
        heading=math.pi / 2,
        components=50,
        seed=3,
        spreading=Spreading(type="cosn", exponent=8.0, directions=5),
    )
    sea = Waves(
        type="combined",
        height=math.hypot(4.0, 2.0),
        period=10.0,
        partitions=(wind, swell),
        components=100,
    )
    parts = [wave_components(p, ENV) for p in (wind, swell)]
    both = wave_components(sea, ENV)
    assert partition_rows(sea) == (50, 250)
    assert both.omega.size == 300
    assert both.variance == pytest.approx(parts[0].variance + parts[1].variance, rel=1e-12)
    assert np.all(both.heading[:50] == 0.0)
    assert np.allclose(np.mean(both.heading[50:]), math.pi / 2, atol=1e-12)
    assert np.array_equal(both.phase[:50], parts[0].phase)
    assert not np.allclose(both.phase[50:], parts[1].phase)


@pytest.mark.parametrize("frequencies", ["shared", "distinct"])
def test_random_directions_are_independent_of_the_phases(frequencies):
    """Random directions and random phases come from different streams of the sea's seed: the
    rank correlation of the components' phases with their directions is that of independent
    samples (|r| < 4 / sqrt(N), N = 50 x 15 = 750: a chance failure below 1e-4), where one
    stream for both made it exactly 1 with shared frequencies; and the two partitions of a
    combined sea with one seed draw different directions."""
    from scipy.stats import spearmanr

    spread = Spreading(
        type="cos2s", exponent=2.0, directions=15, discretisation="random", frequencies=frequencies
    )
    env = Environment(water_depth=1000.0)
    c = wave_components(_jonswap(spreading=spread), env)
    r = spearmanr(c.phase, c.heading).statistic
    assert abs(r) < 4.0 / math.sqrt(c.phase.size)
    part = _jonswap(spreading=spread)
    both = Waves(type="combined", height=part.height, period=10.0, seed=3, partitions=(part, part))
    rows = partition_rows(both)
    assert rows is not None
    c2 = wave_components(both, env)
    first, second = c2.heading[: rows[0]], c2.heading[rows[0] :]
    assert not np.allclose(first, second)
