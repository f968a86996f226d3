"""Spread and multi-directional seas in case files: ``environment.waves.spreading`` and
``environment.waves`` as a list of spectra (wind sea + swell).

The model holds angles in radians; a list becomes one ``combined`` Waves whose Hs is the root
sum of squares and whose Tp and heading are the largest partition's; mistakes (spreading a
regular wave, a record among the partitions, the other function's exponent) are CaseErrors
with the YAML path.
"""

from __future__ import annotations

import math

import pytest

from riser_cli.case import CaseError, load_case
from riser_cli.model.environment import Spreading
from riser_cli.pipeline import run_case
from riser_cli.pipeline.case_data import environment_rows

WIND = {"type": "jonswap", "height": 4.0, "period": 9.0, "heading": 30, "components": 20}
SWELL = {
    "type": "pierson_moskowitz",
    "height": 2.0,
    "period": 15.0,
    "heading": 120,
    "components": 10,
}


def _load(minimal, write_case, waves, analyses=None):
    minimal["environment"]["waves"] = waves
    if analyses is not None:
        minimal["analyses"] = analyses
    return load_case(write_case(minimal))


def test_spreading_block_builds_the_model_with_defaults(minimal, write_case):
    """cos-2s with s only: 9 equal-energy directions, the sea's seed, the natural width;
    max_angle is given in degrees."""
    case = _load(minimal, write_case, dict(WIND, spreading={"type": "cos2s", "s": 4})).case
    assert case.environment.waves.spreading == Spreading(type="cos2s", exponent=4.0)
    case = _load(
        minimal,
        write_case,
        dict(WIND, spreading={"type": "cosn", "n": 2, "max_angle": 60, "directions": 5}),
    ).case
    spread = case.environment.waves.spreading
    assert spread.max_angle == pytest.approx(math.radians(60))
    assert (spread.type, spread.exponent, spread.directions) == ("cosn", 2.0, 5)


def test_a_list_of_spectra_is_a_combined_sea(minimal, write_case):
    """Hs = sqrt(4^2 + 2^2), Tp and heading of the wind sea (the larger Hs), two partitions
    with their own headings in radians; the case data show each partition."""
    case = _load(minimal, write_case, [WIND, dict(SWELL, spreading={"type": "cosn", "n": 8})]).case
    waves = case.environment.waves
    assert waves.type == "combined" and len(waves.partitions) == 2
    assert waves.height == pytest.approx(math.hypot(4.0, 2.0))
    assert (waves.period, waves.heading) == (9.0, pytest.approx(math.radians(30)))
    assert waves.partitions[1].heading == pytest.approx(math.radians(120))
    assert waves.is_short_crested
    rows = dict(environment_rows(case))
    assert "multi-directional sea of 2 partitions" in rows["waves"]
    assert "cos^n spreading n = 8" in rows["waves, partition 2"]


@pytest.mark.parametrize(
    ("waves", "path", "message"),
    [
        (
            {"type": "regular", "height": 2, "period": 8, "spreading": {"type": "cos2s", "s": 2}},
            "environment.waves.spreading",
            "cannot be spread",
        ),
        (
            [WIND, {"type": "regular", "height": 2, "period": 8}],
            "environment.waves[1].type",
            "cannot be one of its partitions",
        ),
        (dict(WIND, spreading={"type": "cos2s", "s": 2, "n": 3}), "spreading.n", "does not belong"),
        (
            dict(WIND, spreading={"type": "cos2s", "s": 2, "seed": 3}),
            "spreading.seed",
            "only by discretisation: random",
        ),
        (dict(WIND, spreading={"type": "cosn"}), "spreading", "n"),
    ],
)
def test_mistakes_are_case_errors_with_the_path(minimal, write_case, waves, path, message):
    with pytest.raises(CaseError) as info:
        _load(minimal, write_case, waves)
    text = str(info.value)
    assert message in text
    assert path.split(".")[-1] in text


def test_frequency_domain_report_of_a_combined_sea(minimal, write_case):
    """A combined, spread sea runs through the frequency-domain analysis and its report (the
    response spectra per distinct frequency: with the wind sea's directions sharing its 20
    frequencies, the table has one row per frequency and station, 30 frequencies for 190
    components)."""
    shared = {"type": "cos2s", "s": 3, "frequencies": "shared"}
    minimal["environment"]["waves"] = [dict(WIND, spreading=shared), SWELL]
    minimal["analyses"] = {"frequency_domain": {"elements": 20, "methods": ["fe"]}}
    results = run_case(write_case(minimal))
    run = next(o for o in results.outputs if o.name == "frequency_domain")
    spectra = next(t for t in run.tables if t.name.endswith("_spectra"))
    column = next(c for c in spectra.columns if c.quantity == "angular_frequency")
    frequencies = set(column.values.tolist())
    assert len(frequencies) == 20 + 10  # the 9 directions of each wind-sea frequency summed
    assert len(column.values) % len(frequencies) == 0  # the same frequencies at every station
    text = " ".join(str(b) for b in run.report)
    assert "Multi-directional sea of 2 independent partitions" in text


def test_another_seed_of_a_combined_sea_redraws_every_partition(minimal, write_case):
    """Seeds of the time domain and per-variant batch seeds reach every partition: a combined
    sea of the same partitions with another seed has other phases in each partition (and the
    same seed gives the same components), and a batch variant of a list sea sets the seed of
    each list entry."""
    import numpy as np

    from riser_cli.batch.variants import Variant
    from riser_cli.physics.sea_state import partition_rows, wave_components
    from riser_cli.pipeline.seeds import with_seed

    case = _load(minimal, write_case, [WIND, SWELL]).case
    env = case.environment
    rows = partition_rows(env.waves)
    base = wave_components(env.waves, env)
    again = wave_components(with_seed(case, env.waves.seed).environment.waves, env)
    other = wave_components(with_seed(case, env.waves.seed + 1).environment.waves, env)
    np.testing.assert_array_equal(base.phase, again.phase)
    start = 0
    for count in rows:
        part = slice(start, start + count)
        assert not np.allclose(base.phase[part], other.phase[part])
        np.testing.assert_array_equal(base.amplitude[part], other.amplitude[part])
        start += count
    variant = Variant(0, {}, 7, set_wave_seed=True, wave_partitions=2)
    assert variant.overrides() == {"environment.waves[0].seed": 7, "environment.waves[1].seed": 7}
    assert Variant(0, {}, 7, set_wave_seed=True).overrides() == {"environment.waves.seed": 7}
