"""The batch block and the Monte Carlo block: checks, variants, seeds, the sample design."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from scipy.special import ndtri

from riser_cli.batch.spec import plan_batch
from riser_cli.batch.variants import variant_seed
from riser_cli.case import CaseError, load_case_text
from riser_cli.case.batch import load_batch_case, resolve_variant, variant_template
from riser_cli.case.paths import parse_path
from riser_cli.pipeline import run_loaded
from tests.batch_cases import matrix_case, monte_carlo_case


def _problems(case: dict) -> list[str]:
    with pytest.raises(CaseError) as info:
        load_case_text(yaml.safe_dump(case, sort_keys=False), "case.yaml")
    return [p.text() for p in info.value.problems]


def _plan(tmp_path, case: dict):
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    return plan_batch(load_batch_case(path))


def test_parse_path():
    assert parse_path("riser.sections[2].drag_coefficient") == (
        "riser",
        "sections",
        2,
        "drag_coefficient",
    )
    assert parse_path("vessel.offset") == ("vessel", "offset")


def test_matrix_times_cases_order_labels_and_seeds(tmp_path):
    """2 case entries x (3 x 2) matrix = 12 variants; entries outer, last matrix key fastest;
    a matrix key overrides the entry; seeds depend on the batch seed and index only."""
    case = matrix_case(
        matrix={"vessel.offset": [0, 5, "10 ft"], "riser.top_tension": [400e3, "600 kN"]},
        cases=[
            {"label": "light", "riser.sections[0].mass_per_length": 200, "vessel.offset": 99},
            {"label": "heavy", "riser.sections[0].mass_per_length": 300},
        ],
        seed=4,
    )
    plan = _plan(tmp_path, case)
    assert len(plan.variants) == 12
    v = plan.variants
    assert [x.label for x in v[:6]] == ["light"] * 6 and v[6].label == "heavy"
    assert v[0].inputs == {
        "riser.sections[0].mass_per_length": 200,
        "vessel.offset": 0,
        "riser.top_tension": 400e3,
    }
    assert v[1].inputs["riser.top_tension"] == "600 kN"
    assert v[2].inputs["vessel.offset"] == 5
    assert [x.seed for x in v] == [variant_seed(4, i) for i in range(12)]
    assert len({x.seed for x in v}) == 12
    assert variant_seed(4, 3) != variant_seed(5, 3)
    assert plan.analyses == ("properties",)


def test_definition_hash_ignores_workers_but_not_values(tmp_path):
    a = _plan(tmp_path, matrix_case(matrix={"vessel.offset": [0, 5]}, workers=1))
    b = _plan(tmp_path, matrix_case(matrix={"vessel.offset": [0, 5]}, workers=4))
    c = _plan(tmp_path, matrix_case(matrix={"vessel.offset": [0, 6]}))
    assert a.definition_hash == b.definition_hash != c.definition_hash


@pytest.mark.parametrize(
    "batch, words",
    [
        (
            {"matrix": {"vessel.ofset": [1]}},
            ["batch.matrix.vessel.ofset", "is not a case key", "did you mean 'vessel.offset'"],
        ),
        (
            {"matrix": {"riser.sections[5].length": [1]}},
            ["riser.sections has 2 items, so index 5 does not exist"],
        ),
        (
            {"matrix": {"vessel.offset": [0, "5 kg"]}},
            ["batch.matrix.vessel.offset[1]", "value '5 kg' for vessel.offset", "a mass"],
        ),
        (
            {"matrix": {"environment.water_depth": [100, -3]}},
            ["batch.matrix.environment.water_depth[1]", "must be >= 1"],
        ),
        (
            {"cases": [{"riser.top_tension": "lots"}]},
            ["batch.cases[0].riser.top_tension", "value 'lots'"],
        ),
        ({"matrix": {"batch.seed": [1]}}, ["part of the batch itself"]),
        (
            {"matrix": {"vessel.offset": [1]}, "analyses": ["statics"]},
            ["unknown analysis 'statics'"],
        ),
        ({"matrix": {"vessel.offset": [1]}, "workers": "many"}, ["neither a number"]),
    ],
)
def test_batch_block_problems_name_key_and_line(batch, words):
    text = " | ".join(_problems(matrix_case(**batch)))
    for word in words:
        assert word in text, text
    assert "case.yaml:" in text


@pytest.mark.parametrize(
    "mc, words",
    [
        (
            {"variables": {"riser.top_tension": {"distribution": "weibull", "scale": 1}}},
            ["needs shape"],
        ),
        (
            {
                "variables": {
                    "riser.top_tension": {"distribution": "normal", "mean": 1, "std": 1, "scale": 2}
                }
            },
            ["scale is not a parameter of the normal distribution"],
        ),
        (
            {"variables": {"riser.top_tension": {"expression": "2 * nothing.here"}}},
            ["'nothing.here' in the expression is neither a variable nor a numeric case key"],
        ),
        (
            {
                "variables": {
                    "vessel.offset": {"expression": "riser.top_tension + 1"},
                    "riser.top_tension": {"expression": "vessel.offset * 2"},
                }
            },
            ["in a circle"],
        ),
        ({"variables": {"vessel.offset": {"expression": "open('f')"}}}, ["is not allowed"]),
        (
            {
                "variables": {
                    "vessel.offset": {
                        "distribution": "uniform",
                        "low": 0,
                        "high": 1,
                        "bounds": [5, 6],
                    }
                }
            },
            ["no probability inside"],
        ),
        (
            {
                "variables": {
                    "vessel.offset": {
                        "distribution": "uniform",
                        "low": 0,
                        "high": 1,
                        "expression": "1",
                    }
                }
            },
            ["either a distribution or an expression"],
        ),
        (
            {
                "analysis": "warp_drive",
                "variables": {"vessel.offset": {"distribution": "uniform", "low": 0, "high": 1}},
            },
            ["warp_drive"],
        ),
    ],
)
def test_monte_carlo_problems(mc, words):
    text = " | ".join(_problems(monte_carlo_case(**mc)))
    for word in words:
        assert word in text, text


def test_a_case_holds_one_batch():
    case = monte_carlo_case(
        variables={"vessel.offset": {"distribution": "uniform", "low": 0, "high": 1}}
    )
    case["batch"] = {"matrix": {"vessel.offset": [1]}}
    assert "one batch" in " ".join(_problems(case))


def test_bad_variant_names_variant_and_key():
    """A value that only fails with the rest of the case (inner diameter above the outer one)
    fails its variant, naming the variant index, the varied keys and the key's path."""
    loaded = load_case_text(yaml.safe_dump(matrix_case(matrix={"vessel.offset": [1]})), "c.yaml")
    template = variant_template(loaded.resolved)
    with pytest.raises(CaseError) as info:
        resolve_variant(template, {"riser.sections[0].inner_diameter": 0.6}, 7, None, "c.yaml")
    text = info.value.problems[0].text()
    assert text.startswith(
        "c.yaml: riser.sections[0].inner_diameter: variant 7 "
        "(riser.sections[0].inner_diameter = 0.6) (a varied key): inner"
    )


def test_run_skips_the_monte_carlo_block():
    """`riser run` of a Monte Carlo case runs the per-case analyses only."""
    case = monte_carlo_case(
        variables={"vessel.offset": {"distribution": "uniform", "low": 0, "high": 1}}
    )
    loaded = load_case_text(yaml.safe_dump(case), "c.yaml")
    assert "monte_carlo" in loaded.case.analyses.names()
    assert [o.name for o in run_loaded(loaded).outputs] == ["properties"]


def test_wang_sample_design(tmp_path):
    """Table 7 of Wang et al. (2025): Hs ~ Weibull(3.5, 2) on [0.5, 15], Tp = 1.1 Hs + N(0, 1)
    clipped to [4, 18], heading uniform. Tp equals the formula on its own noise column exactly;
    the design is the same for the same seed and another for another seed."""
    mc = {
        "samples": 200,
        "seed": 9,
        "variables": {
            "environment.waves.height": {
                "distribution": "weibull",
                "scale": 3.5,
                "shape": 2.0,
                "bounds": [0.5, 15],
                "label": "Hs",
            },
            "environment.waves.period": {
                "expression": "1.1 * Hs + normal(0, 1)",
                "bounds": [4, 18],
            },
            "environment.waves.heading": {
                "distribution": "uniform",
                "low": 0,
                "high": 360,
                "direction": True,
            },
        },
    }
    case = monte_carlo_case(**mc)
    case["environment"]["waves"] = {"type": "jonswap", "height": 6, "period": 10}
    plan = _plan(tmp_path, case)
    d = plan.design
    hs, tp = d.values["environment.waves.height"], d.values["environment.waves.period"]
    assert d.factors == ("Hs", "environment.waves.heading", "environment.waves.period noise")
    np.testing.assert_array_equal(tp, np.clip(1.1 * hs + ndtri(d.design[:, 2]), 4, 18))
    assert hs.min() >= 0.5 and hs.max() <= 15 and (tp == 4).any()
    # wave seed per sample by default for Monte Carlo
    assert plan.variants[3].overrides()["environment.waves.seed"] == plan.variants[3].seed
    again = _plan(tmp_path, case)
    assert again.definition_hash == plan.definition_hash
    np.testing.assert_array_equal(again.design.design, d.design)
    case["analyses"]["monte_carlo"]["seed"] = 10
    assert _plan(tmp_path, case).definition_hash != plan.definition_hash


def test_scatter_diagram_batch_plans_one_variant_per_sea_state(tmp_path):
    """Inline rows [Hs, Tp, probability(, heading)]: one variant per row (times the matrix),
    Hs, Tp and heading set on the case's waves, the probability an input of the results that
    is not set in the case; a batch cannot take both a case list and a scatter diagram."""
    case = matrix_case(
        scatter_diagram=[[1.0, 6.0, 0.25], [2.0, 8.0, 0.75, 90.0]],
        matrix={"vessel.offset": [0, 5]},
    )
    case["environment"]["waves"] = {"type": "jonswap", "height": 2.0, "period": 8.0}
    plan = _plan(tmp_path, case)
    v = plan.variants
    assert len(v) == 4
    assert v[3].inputs == {
        "environment.waves.height": 2.0,
        "environment.waves.period": 8.0,
        "environment.waves.heading": 90.0,
        "scatter_diagram.probability": 0.75,
        "vessel.offset": 5,
    }
    assert "scatter_diagram.probability" not in v[3].overrides()
    assert v[0].label == "sea state 1: Hs 1 m, Tp 6 s"
    case["batch"]["cases"] = [{"vessel.offset": 1}]
    assert any("not both" in p for p in _problems(case))
