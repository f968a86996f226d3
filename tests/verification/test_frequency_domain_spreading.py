"""The frequency-domain response to a spread sea (the Done-when property of issue 18).

The riser is the API 2J 500 ft riser hanging from a vessel whose only motion is surge, with a
surge RAO proportional to |cos(heading)|: head seas (0 deg) move the top most, beam seas
(90 deg) not at all. The response statistic is the standard deviation of the in-plane (x)
displacement at a quarter and at half of the riser's length.

Why the response must lie between the long-crested extremes: in a linear problem whose
coefficients do not depend on the sea (drag off, no current), each wave component gives its
own response and the variances of independent components add (incoherent superposition). A
spread sea of M equal-energy directions therefore has the variance ``(1/M) sum_j var_j``,
with var_j the variance of a long-crested sea at heading beta_j (over the same frequencies
with ``frequencies: shared``, exactly; over every M-th bin of the spectrum with the default
``distinct``): a weighted mean of long-crested variances at headings inside the spread. When
var(beta) is monotonic over the spread (asserted below: the top's surge and the x-component
of the wave kinematics both fall from 0 to 90 deg) the mean lies between the values at the
two extreme headings. With drag the linearised damping depends on the sea, so this is a
property of this riser (whose response follows the top motion), checked with drag on. As the
spreading exponent grows, D concentrates on the mean heading and the response tends to the
long-crested one there.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from riser_cli.case import resolve
from riser_cli.model.analyses import FrequencyDomainSettings, MeshSettings
from riser_cli.solvers.frequency_domain import solve_frequency_domain
from tests.conftest import CASES

SETTINGS = FrequencyDomainSettings(mesh=MeshSettings(elements=30), methods=("fe",))
M = 9
SEA = {"type": "jonswap", "height": 6.0, "period": 11.0, "components": 12, "seed": 3}
#: The long-crested sea with the spread sea's frequencies (12 x 9 bins: ``frequencies:
#: distinct`` cuts the spectrum into components x directions bins).
FINE = dict(SEA, components=12 * M)


def rao_case(waves, drag: bool = False, current: bool = False):
    """API 2J 500 ft riser, no current (or the case's), surge RAO |cos(heading)| x a period
    ramp."""
    doc = yaml.safe_load((CASES / "api2j-500-20-1.yaml").read_text())
    doc["environment"]["waves"] = waves
    if not current:
        doc["environment"].pop("current")
    if not drag:
        doc["riser"]["sections"][0]["drag_coefficient"] = 0.0
    headings = []
    for h in (0, 90, 180, 270):
        c = math.cos(math.radians(h))
        headings.append(
            {
                "heading": h,
                "periods": [3, 8, 12, 20, 30],
                "surge": {
                    "amplitude": [abs(c) * v for v in (0.05, 0.3, 0.6, 0.9, 1.0)],
                    "phase": [90 if c >= 0 else -90] * 5,
                },
            }
        )
    doc["vessel"]["motion"] = {"type": "rao", "raos": {"headings": headings}}
    return resolve(doc).case


def statistics(waves, drag: bool = True) -> np.ndarray:
    """Std of the in-plane (x) displacement at the quarter and mid-depth nodes [m]."""
    result = solve_frequency_domain(rao_case(waves, drag), SETTINGS)
    env = result.methods[0].envelope
    n = result.problem.nodes.size
    return env.dynamic["displacement_x"][[n // 4, n // 2]]


@pytest.fixture(scope="module")
def long_crested() -> dict[int, np.ndarray]:
    return {h: statistics(dict(FINE, heading=h)) for h in (0, 30, 45, 60, 90)}


def test_spread_response_lies_between_the_extreme_headings(long_crested):
    """cos-2s s = 2 truncated to +/-45 deg about 45 deg (so the spread covers 0 to 90 deg),
    9 equal-energy directions, drag on: the x displacement std at both stations lies strictly
    between the long-crested ones at 0 and 90 deg (the same 108 frequency bins), which fall
    monotonically between (the premise, module docstring; the largest bending stress is not
    monotonic here, the wave loads along the riser add to it at every heading). With drag the linearised damping differs between the seas,
    so this is checked as a property of this riser, whose response follows the top motion;
    the drag linearisation takes the relative-velocity covariance of every direction."""
    values = np.array([long_crested[h] for h in sorted(long_crested)])
    assert np.all(np.diff(values, axis=0) < 0.0)  # the premise: monotonic in heading
    spreading = {"type": "cos2s", "s": 2, "max_angle": 45, "directions": M}
    spread = statistics(dict(SEA, heading=45, spreading=spreading))
    assert np.all(spread < long_crested[0]) and np.all(spread > long_crested[90])


def test_spread_variance_is_the_mean_of_the_long_crested_variances():
    """Drag off (a linear problem whose coefficients do not depend on the sea), directions
    sharing the frequencies (``frequencies: shared``): the spread sea's variance is the mean
    of the long-crested variances at its M directions over the same frequencies (incoherent
    superposition: variances add), to 1e-9."""
    from riser_cli.numerics.spreading import discretise_directions

    spreading = {"type": "cos2s", "s": 2, "directions": 5, "frequencies": "shared"}
    spread = statistics(dict(SEA, heading=45, spreading=spreading), drag=False)
    offsets = np.degrees(discretise_directions("cos2s", 2.0, 5))
    each = np.array([statistics(dict(SEA, heading=45 + o), drag=False)[0] for o in offsets])
    assert spread[0] == pytest.approx(math.sqrt(np.mean(each**2)), rel=1e-9)


def test_spread_response_tends_to_the_long_crested_one(long_crested):
    """As s grows (cos-2s about 45 deg, 9 directions, drag on), the x-displacement std
    approaches the long-crested one at 45 deg over the same frequency bins: the gap shrinks
    with s and is below 1 % at s = 400 (the directions' spread is about 2 sqrt(2 / s) rad ~
    8 deg there, and the response varies by about 30 % over 45 deg)."""
    target = long_crested[45][0]
    gaps = []
    for s in (1, 20, 400):
        value = statistics(dict(SEA, heading=45, spreading={"type": "cos2s", "s": s}))[0]
        gaps.append(abs(value / target - 1.0))
    assert gaps == sorted(gaps, reverse=True)
    assert gaps[-1] < 0.01


def test_response_spectra_of_distinct_directions_are_the_spread_sea_per_frequency():
    """With directions at distinct frequencies each bin holds one direction, so the reported
    spectra average M neighbouring bins. Drag on (off, a lightly damped mode makes the spectra
    spiky at one frequency whatever the folding), mid-depth displacement: one value per group
    of M bins (12), the variance kept (sum of density x group width = the components' own, to
    1e-9), the same variance and mean frequency m1/m0 as the sea whose directions share 12
    frequencies (the directions summed at each: within 3 %, the two discretise the same D over
    108 and 12 bins), and neighbouring values no longer jumping with the direction (largest
    ratio of neighbours around the peak below 2.5; up to 10 with one direction per value)."""
    spreading = {"type": "cos2s", "s": 2, "directions": M}
    moments = []
    for frequencies in ("distinct", "shared"):
        sea = dict(SEA, heading=45, spreading=dict(spreading, frequencies=frequencies))
        result = solve_frequency_domain(rao_case(sea, drag=True), SETTINGS)
        spectra = result.methods[0].spectra
        station = len(spectra["stations"]) // 2
        comps = result.problem.components
        order = np.argsort(comps.omega, kind="stable")
        own = spectra["displacement"][station][order]
        bins = comps.bin_width[order]
        w = spectra["angular_frequency"]
        folded = spectra["displacement_by_frequency"][station]
        assert w.size == SEA["components"]
        step = M if frequencies == "distinct" else 1
        width = np.add.reduceat(bins, np.arange(0, bins.size, step)) if step > 1 else bins[::M]
        variance = float(np.sum(folded * width))
        assert variance == pytest.approx(float(np.sum(own * bins)), rel=1e-9)
        moments.append((variance, float(np.sum(folded * width * w)) / variance))
        if frequencies == "distinct":
            peak = int(np.argmax(folded))
            window = folded[max(peak - 3, 0) : peak + 4]
            ratios = window[1:] / window[:-1]
            assert np.all(ratios < 2.5) and np.all(ratios > 1 / 2.5)
    (v_d, w_d), (v_s, w_s) = moments
    assert v_d == pytest.approx(v_s, rel=0.03)
    assert w_d == pytest.approx(w_s, rel=0.03)
