"""Values that used to crash instead of being refused (issue 14).

Non-finite numbers anywhere (written, from a unit string, in a matrix, from a Monte Carlo
expression), values beyond physical bounds, hostile text (NUL, deep nesting, 990 unary
minuses) and nonsense that used to pass are refused with exit 2 and the YAML path; a solver
that fails on a valid case is reported with exit 2 and what to change, not as a bug.
"""

from __future__ import annotations

import numpy as np
import pytest

from riser_cli.batch.runner import capped_workers
from tests.reliability.hostile import REPRO, invoke, refused, repro, write

#: Keys the audit found NaN / inf slipping through (YAML path, how to set it in the base case).
NON_FINITE_KEYS = {
    "environment.current.profile.surface_speed": lambda c, v: c["environment"].update(
        current={"profile": {"type": "uniform", "surface_speed": v}}
    ),
    "riser.top.elevation": lambda c, v: c["riser"]["top"].update(elevation=v),
    "riser.sections[0].outer_diameter": lambda c, v: c["riser"]["sections"][0].update(
        outer_diameter=v
    ),
    "riser.sections[0].inner_diameter": lambda c, v: c["riser"]["sections"][0].update(
        inner_diameter=v
    ),
    "environment.waves.period": lambda c, v: c["environment"].update(
        waves={"type": "regular", "height": 2.0, "period": v}
    ),
    "environment.waves.heading": lambda c, v: c["environment"].update(
        waves={"type": "regular", "height": 2.0, "period": 10.0, "heading": v}
    ),
    "vessel.offset_heading": lambda c, v: c.update(vessel={"offset_heading": v}),
    "environment.water_density": lambda c, v: c["environment"].update(water_density=v),
    "riser.contents_density": lambda c, v: c["riser"].update(contents_density=v),
    "riser.sections[0].drag_coefficient": lambda c, v: c["riser"]["sections"][0].update(
        drag_coefficient=v
    ),
    "riser.sections[0].youngs_modulus": lambda c, v: c["riser"]["sections"][0].update(
        youngs_modulus=v
    ),
    "riser.top_tension": lambda c, v: c["riser"].update(top_tension=v),
    "environment.water_depth": lambda c, v: c["environment"].update(water_depth=v),
}


@pytest.mark.parametrize("value", [".nan", ".inf", "-.inf", "1e999"])
@pytest.mark.parametrize("key", sorted(NON_FINITE_KEYS))
def test_non_finite_numbers_are_refused(tmp_path, key, value):
    case = repro()
    NON_FINITE_KEYS[key](case, "__VALUE__")
    text = write(tmp_path, case).read_text().replace("__VALUE__", value)
    refused(write(tmp_path, text), key, "not a finite number", commands=("validate",))


def test_non_finite_number_in_a_batch_matrix(tmp_path):
    case = repro()
    case["batch"] = {"matrix": {"riser.top_tension": [850e3, "__NAN__"]}}
    text = write(tmp_path, case).read_text().replace("__NAN__", ".nan")
    refused(
        write(tmp_path, text),
        "batch.matrix.riser.top_tension[1]",
        "not a finite number",
        commands=("validate", "batch"),
    )


def _monte_carlo(expression: str, samples: int = 4) -> dict:
    case = repro()
    case["analyses"]["monte_carlo"] = {
        "samples": samples,
        "analysis": "properties",
        "variables": {
            "riser.top_tension": {
                "distribution": "uniform",
                "low": 8e5,
                "high": 9e5,
                "label": "m",
            },
            "environment.water_density": {"expression": expression},
        },
    }
    return case


@pytest.mark.parametrize("expression", ["log(-m)", "m**m**m", "sqrt(-m) + 1025"])
def test_monte_carlo_expression_that_leaves_the_reals_is_refused(tmp_path, expression):
    """Found when the sample is drawn, before any variant runs or any file is written."""
    refused(
        write(tmp_path, _monte_carlo(expression)),
        "analyses.monte_carlo.variables.environment.water_density.expression",
        "every sampled value must be a finite number",
        commands=("batch",),
    )


@pytest.mark.parametrize(
    "expression, words",
    [
        ("1025 + normal(10, -5)", "std >= 0"),
        ("1025 + uniform(5, 1)", "low <= high"),
        ("-" * 990 + "m", "deeper than"),
    ],
    ids=["negative-std", "uniform-reversed", "990-unary-minus"],
)
def test_monte_carlo_expression_nonsense_is_refused_at_load_time(tmp_path, expression, words):
    refused(
        write(tmp_path, _monte_carlo(expression)),
        "analyses.monte_carlo.variables.environment.water_density.expression",
        words,
        commands=("validate", "batch"),
    )


@pytest.mark.parametrize(
    "key, value, words",
    [
        ("riser.sections[0].inner_diameter", 1e308, "must be <= 20"),
        ("riser.sections[0].outer_diameter", 25.0, "must be <= 20"),
        ("riser.sections[0].drag_diameter", 1e308, "must be <= 20"),
        ("riser.sections[0].youngs_modulus", 1e308, "must be <= 1e+13"),
        ("riser.top_tension", 1e308, "must be <= 1e+10"),
        ("environment.water_depth", "15 km", "must be <= 12000"),
        ("environment.water_depth", 1e-9, "must be >= 1"),
        ("riser.sections[0].length", 1e-9, "must be >= 0.01"),
        ("environment.water_density", 10**401, "too large"),
        # a strength of a few pascals is a unit slip; the checks would divide by it and
        # overflow (found by the mutation test)
        ("riser.sections[0].yield_strength", 5e-324, "must be >= 1e+06"),
        ("riser.sections[0].yield_strength", 999999.0, "must be >= 1e+06"),
    ],
)
def test_extreme_values_are_refused_by_physical_bounds(tmp_path, key, value, words):
    """Bounds a riser engineer would expect, checked before any solver runs (no overflow)."""
    case = repro()
    section = case["riser"]["sections"][0]
    if key.startswith("riser.sections[0]."):
        section[key.rsplit(".", 1)[1]] = value
    elif key == "riser.top_tension":
        case["riser"]["top_tension"] = value
    else:
        case["environment"][key.split(".")[1]] = value
    refused(write(tmp_path, case), key, words)


def test_nul_byte_is_refused_with_its_line(tmp_path):
    path = write(tmp_path, REPRO.replace("name: repro", "name: re\x00pro"))
    refused(path, f"{path.name}:1:", "control character U+0000")


def test_deeply_nested_flow_mappings_are_refused(tmp_path):
    path = write(tmp_path, REPRO + "description: " + "{a: " * 5000 + "1" + "}" * 5000 + "\n")
    refused(path, path.name, "nested deeper than")


def test_offset_beyond_physical_reach_is_refused(tmp_path):
    case = repro()
    case["vessel"] = {"offset": 1e6}
    refused(write(tmp_path, case), "vessel.offset", "must be <= 12000")
    case["vessel"] = {"offset": "600 m"}  # farther than the 158 m riser reaches
    refused(write(tmp_path, case), "vessel.offset", "as long as the riser")


def test_large_but_possible_offset_is_warned_about(tmp_path):
    case = repro()
    case["vessel"] = {"offset": 50.0}  # 32 % of the water depth
    result, _ = invoke(["validate", str(write(tmp_path, case))])
    assert result.exit_code == 0, result.output
    assert "% of the water depth" in result.output


def test_solver_failure_on_a_valid_case_exits_2_with_advice(tmp_path, monkeypatch):
    """A numerical failure (here a singular matrix) names the analysis and what to change."""
    from dataclasses import replace

    from riser_cli.pipeline import analyses

    def singular(case, settings, progress=None):
        raise np.linalg.LinAlgError("Singular matrix")

    entry = replace(analyses.ANALYSES["properties"], solve=singular)
    monkeypatch.setitem(analyses.ANALYSES, "properties", entry)
    path = write(tmp_path, REPRO)
    out_dir = tmp_path / "results"
    result, seconds = invoke(["run", str(path), "--out", str(out_dir)])
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output
    assert "analyses.properties: the analysis failed" in result.stderr
    assert "singular" in result.stderr and "check that the pipe properties" in result.stderr
    assert path.name in result.stderr
    assert not out_dir.exists()


def test_workers_above_the_cores_are_capped_with_a_warning():
    assert capped_workers(24, 2, oversubscribe=False)[0] == 2
    assert "24 workers asked for" in capped_workers(24, 2, oversubscribe=False)[1]
    assert capped_workers(24, 2, oversubscribe=True) == (24, None)
    assert capped_workers(2, 2, oversubscribe=False) == (2, None)


def test_workers_cap_warning_in_the_cli(tmp_path, monkeypatch):
    import riser_cli.batch.runner as runner_module

    monkeypatch.setattr(runner_module.os, "cpu_count", lambda: 1)
    case = repro()
    case["batch"] = {"matrix": {"riser.top_tension": [850e3, 860e3]}}
    path = write(tmp_path, case)
    result, _ = invoke(["batch", str(path), "--out", str(tmp_path / "out"), "--workers", "24"])
    assert result.exit_code == 0, result.output
    assert "warning: 24 workers asked for but this machine has 1 cores" in result.stderr
    assert "in-process x1" in result.stdout
