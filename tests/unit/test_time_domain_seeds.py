"""Several seeds of the time domain: the case keys, the statistics, the checks' statistic.

One small random-sea case (20 elements, 100 s records, 3 seeds, about 1 s in all) run once
for the module.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

import riser_cli as riser
from riser_cli.case.errors import CaseError
from riser_cli.model.analyses import TimeDomainSettings
from riser_cli.numerics.extremes import gumbel_moments
from riser_cli.pipeline.analyses.time_domain import assess

CASE = {
    "name": "seeds",
    "environment": {
        "water_depth": 100.0,
        "waves": {"type": "jonswap", "height": 3.0, "period": 8.0, "components": 30, "seed": 5},
        "current": {"profile": {"type": "linear", "surface_speed": 0.5, "seabed_speed": 0.2}},
    },
    "riser": {
        "top_tension": 500.0e3,
        "sections": [
            {
                "name": "pipe",
                "length": 100.0,
                "outer_diameter": 0.5,
                "inner_diameter": 0.45,
                "yield_strength": 448.0e6,
            }
        ],
    },
    "analyses": {
        "time_domain": {
            "elements": 20,
            "duration": 110.0,
            "ramp_duration": 10.0,
            "time_step": 0.1,
            "seeds": 3,
            "workers": 1,
        }
    },
    "criteria": {"api_rp_2rd": {}, "extreme": "mpm"},
}


def _case(**changes) -> dict:
    doc = copy.deepcopy(CASE)
    for path, value in changes.items():
        *parents, key = path.split(".")
        node = doc
        for p in parents:
            node = node[p]
        node[key] = value
    return doc


@pytest.fixture(scope="module")
def run():
    return riser.run(_case())


def test_a_count_of_seeds_runs_the_case_seed_and_the_ones_after_it(run):
    """seeds: 3 with waves.seed 5 runs 5, 6, 7; the first seed is the analysis' own run, so
    its sample maxima are the summary's (and those of a run without seeds)."""
    ex = run.summary["analyses"]["time_domain"]["extremes"]
    assert ex["seeds"] == [5, 6, 7]
    assert run.assessments["time_domain"].extremes.seeds == (5, 6, 7)
    single = riser.run(_case(**{"analyses.time_domain.seeds": 1, "criteria.extreme": "sample_max"}))
    td = single.summary["analyses"]["time_domain"]
    assert "extremes" not in td
    assert (
        td["max_bending_stress_MPa"]
        == run.summary["analyses"]["time_domain"]["max_bending_stress_MPa"]
    )
    stress = ex["max_bending_stress"]
    own = single.results["time_domain"].envelopes["bending_stress"].maximum
    assert stress["seed_values_MPa"][0] == pytest.approx(own[stress["station"]] / 1e6)


def test_the_statistics_are_those_of_the_seed_maxima(run):
    """Per response: mean and std of the seed maxima, the Gumbel moments fit of them, its
    storm mode mu + beta ln(T_storm / T_record) and P90 = mode - beta ln(-ln 0.9); the
    minimum tension's statistics come back with the sign of a minimum (at most the maxima)."""
    ex = run.summary["analyses"]["time_domain"]["extremes"]
    n = ex["storm_duration_s"] / ex["record_duration_s"]
    assert ex["record_duration_s"] == pytest.approx(100.0, abs=0.2)
    stress = ex["max_bending_stress"]
    values = np.array(stress["seed_values_MPa"])
    fit = gumbel_moments(values)
    assert stress["mean_MPa"] == pytest.approx(values.mean())
    assert stress["std_MPa"] == pytest.approx(values.std(ddof=1))
    assert stress["gumbel_location_MPa"] == pytest.approx(fit.location)
    assert stress["mpm_MPa"] == pytest.approx(fit.location + fit.scale * math.log(n))
    assert stress["p90_MPa"] == pytest.approx(
        stress["mpm_MPa"] - fit.scale * math.log(-math.log(0.9))
    )
    assert stress["mpm_MPa"] > values.max()  # a 3-hour storm is 108 records long
    low = ex["min_effective_tension"]
    assert low["mpm_kN"] <= min(low["seed_values_kN"]) + 1e-9
    assert ex["max_top_angle"]["station"] == 0 and ex["max_bottom_angle"]["station"] == 20
    # the top is a history station: its angle has the Weibull estimate too
    assert ex["max_top_angle"]["weibull_mpm_deg"] > 0.0


def test_the_checks_use_the_chosen_statistic_and_say_so(run):
    """criteria.extreme: mpm checks the Gumbel MPM envelope (the von Mises maximum the check
    sees is the MPM's at the governing station) and names it in the summary."""
    entry = run.summary["checks"]["api_rp_2rd"]
    assert "most probable maximum of the maxima of 3 seeds" in entry["extreme_statistic"]
    (env,) = run.assessments["time_domain"].envelopes
    ex = run.assessments["time_domain"].extremes
    np.testing.assert_allclose(env.von_mises_max, ex.responses["max_von_mises_stress"].mpm)
    assert env.top_angle_max == pytest.approx(ex.responses["max_angle"].mpm[0])


def test_the_result_does_not_depend_on_how_the_seeds_are_mapped(run):
    """A map that runs the seeds in reverse order and hands them back reordered (as a pool
    would, finishing in any order) gives the same statistics as the run's own (serial) map,
    to the last bit."""
    loaded = riser.load_case(_case())
    case = loaded.case
    settings = case.analyses.get("time_domain")
    result = run.results["time_domain"]

    def reversed_map(function, items):
        return list(reversed([function(i) for i in reversed(list(items))]))

    shuffled = assess(case, settings, result, seed_map=reversed_map).summary["extremes"]
    assert shuffled == run.summary["analyses"]["time_domain"]["extremes"]


def test_a_list_of_seeds_runs_those(run):
    """seeds: [6, 7] runs seed 6 as the analysis' own run (not waves.seed 5): its maxima are
    the second seed's of seeds: 3."""
    two = riser.run(_case(**{"analyses.time_domain.seeds": [6, 7]}))
    ex2 = two.summary["analyses"]["time_domain"]["extremes"]
    ex3 = run.summary["analyses"]["time_domain"]["extremes"]
    assert ex2["seeds"] == [6, 7]
    assert ex2["max_top_angle"]["seed_values_deg"] == ex3["max_top_angle"]["seed_values_deg"][1:]


def test_a_list_of_seeds_runs_its_convergence_study_on_the_first_seed():
    """The convergence study (step and mesh halved) repeats the analysis' own run, seed 6 of
    seeds: [6, 7], whatever waves.seed says: the same study as the case whose waves.seed is 6
    (with waves.seed 5 the halved runs used to simulate another sea: 37 % "changes")."""
    study = {
        "analyses.time_domain.seeds": [6, 7],
        "analyses.time_domain.convergence_study": True,
        "analyses.time_domain.duration": 40.0,
    }
    a = riser.run(_case(**study)).summary["analyses"]["time_domain"]["convergence"]
    b = riser.run(_case(**study, **{"environment.waves.seed": 6}))
    assert a == b.summary["analyses"]["time_domain"]["convergence"]


@pytest.mark.parametrize(
    "waves",
    [
        {"type": "regular", "height": 3.0, "period": 8.0},
        None,
    ],
)
def test_seeds_are_refused_where_nothing_is_random(waves):
    """Regular waves, or no waves: more than one seed is an input error at the key."""
    doc = _case(**{"criteria.extreme": "sample_max"})
    if waves is None:
        del doc["environment"]["waves"]
    else:
        doc["environment"]["waves"] = waves
    with pytest.raises(CaseError) as err:
        riser.run(doc)
    assert err.value.problems[0].path == ("analyses", "time_domain", "seeds")


def test_mpm_needs_several_seeds():
    """criteria.extreme: p90 with one seed is an input error pointing at seeds."""
    with pytest.raises(CaseError, match="several seeds"):
        riser.run(_case(**{"analyses.time_domain.seeds": 1, "criteria.extreme": "p90"}))


def test_the_settings_read_counts_lists_and_auto():
    """seeds count or list, workers auto or a number; seed_list offsets a count from the
    case's waves.seed."""
    s = TimeDomainSettings.from_options({"seeds": [3, 9], "workers": "auto"})
    assert s.seeds == (3, 9) and s.workers is None and s.seed_list(1) == (3, 9)
    s = TimeDomainSettings.from_options({"seeds": 4, "workers": 2})
    assert s.seed_list(10) == (10, 11, 12, 13) and s.workers == 2
