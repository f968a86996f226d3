"""Operability envelope: the watch circle against a direct search, superposition, symmetry.

The drill-ship riser of cases/drillship-1500m.yaml (API RP 16Q drilling limits of its criteria
block) in its JONSWAP sea, on a coarser mesh and sea (100 elements, 50 components) to keep the
tests quick; the operability analysis runs on the same settings as the direct solves it is
checked against.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pandas as pd
import pytest
from scipy.optimize import brentq

from riser_cli.case import load_case
from riser_cli.checks.api_rp_16q import check as api_rp_16q_check
from riser_cli.checks.operability import OFFSET_CRITERIA
from riser_cli.model.analyses import MeshSettings, OperabilitySettings
from riser_cli.pipeline import run_loaded, write_results
from riser_cli.pipeline.run import run_analysis
from riser_cli.solvers.operability import offset_case, scaled_current, solve_operability
from tests.conftest import CASES

MESH = MeshSettings(elements=100)
SETTINGS = OperabilitySettings(
    mesh=MESH, max_offset=0.06, offset_points=13, current_speeds=(0.0, 0.6)
)


@pytest.fixture(scope="module")
def drillship():
    case = load_case(CASES / "drillship-1500m.yaml").case
    env = case.environment
    waves = dataclasses.replace(env.waves, components=50)
    return dataclasses.replace(case, environment=dataclasses.replace(env, waves=waves))


@pytest.fixture(scope="module")
def envelope(drillship):
    return run_analysis(drillship, "operability", SETTINGS, present=False)


def _utilisation(case, offset: float, speed: float) -> float:
    """Governing offset-dependent API RP 16Q utilisation of one direct run: the frequency-domain
    analysis (its own static mean state at this offset and current, its dynamics, its check
    envelope), checked with the case's criteria."""
    point = offset_case(scaled_current(case, speed), offset)
    settings = dataclasses.replace(case.analyses.get("frequency_domain"), mesh=MESH)
    env = run_analysis(point, "frequency_domain", settings, present=False).envelopes[0]
    result = api_rp_16q_check(env, case.criteria.api_rp_16q, point.riser, point.environment)
    return max(c.max_utilisation for c in result.criteria if c.name in OFFSET_CRITERIA)


def test_watch_circle_agrees_with_a_direct_search(drillship, envelope):
    """At 0.6 m/s the allowable offsets of the envelope (13 offsets 15 m apart, superposed
    static states, one dynamic solve, each criterion's crossing interpolated linearly) equal
    the roots of ``utilisation(offset) = 1`` found by Brent's method on direct
    frequency-domain runs at each trial offset (xtol 1e-7 m) to 1e-5 m: the ends are set by
    flex-joint angles, which are linear in the offset away from their zero, so the linear
    interpolation is exact (measured 1e-14 m here, 3e-7 m with the bundled 25-offset grid
    against a bisection to 1e-6 m)."""
    row = envelope.summary["watch_circle"][1]
    assert row["current_speed_m_s"] == 0.6
    for side in ("down", "up"):
        x0 = row[f"{side}_current_offset_m"]
        assert row[f"{side}_current_criterion"].endswith("angle")
        root = brentq(
            lambda d: _utilisation(drillship, d, 0.6) - 1.0, x0 - 5.0, x0 + 5.0, xtol=1e-7
        )
        assert abs(root - x0) < 1e-5, (side, root, x0)


def test_zero_current_gives_a_symmetric_circle(envelope):
    """Still water (the waves alone): the riser is axisymmetric and the sea acts the same on
    either side, so the allowable offsets are symmetric, -up = down, to 1e-9 relative."""
    row = envelope.summary["watch_circle"][0]
    assert row["current_speed_m_s"] == 0.0
    assert row["down_current_offset_m"] > 1.0
    assert math.isclose(-row["up_current_offset_m"], row["down_current_offset_m"], rel_tol=1e-9)


def test_a_mirrored_case_gives_the_same_circle(drillship, envelope):
    """The case turned by 180 deg (current and waves heading 180 deg): offsets are measured along
    the current, so the watch circle is the same (1e-9 relative), and at 0.6 m/s it is not
    symmetric (the current pushes the operable window up-current)."""
    env = drillship.environment
    turned = dataclasses.replace(
        drillship,
        environment=dataclasses.replace(
            env,
            current=dataclasses.replace(env.current, heading=env.current.heading + math.pi),
            waves=dataclasses.replace(env.waves, heading=env.waves.heading + math.pi),
        ),
    )
    mirrored = run_analysis(turned, "operability", SETTINGS, present=False).summary["watch_circle"]
    for a, b in zip(envelope.summary["watch_circle"], mirrored, strict=True):
        for key in ("up_current_offset_m", "down_current_offset_m"):
            assert math.isclose(a[key], b[key], rel_tol=1e-9, abs_tol=1e-9)
    row = envelope.summary["watch_circle"][1]
    assert -row["up_current_offset_m"] > row["down_current_offset_m"] + 5.0


def test_superposition_equals_a_solve_per_point(drillship):
    """The static model is linear in the offset (linear flex joints): superposing the unit-offset
    state on each current's state gives the same grid as solving every point (1e-9 of the
    largest value)."""
    settings = dataclasses.replace(SETTINGS, offset_points=5)
    a = solve_operability(drillship, settings)
    b = solve_operability(drillship, dataclasses.replace(settings, method="direct"))
    assert a.method == "superposition" and b.method == "direct"
    for name in ("top_angle_mean", "top_angle_max", "bottom_angle_mean", "bottom_angle_max"):
        x, y = getattr(a, name), getattr(b, name)
        assert np.abs(x - y).max() <= 1e-9 * np.abs(y).max(), name
    assert (
        np.abs(a.bending_moment_max - b.bending_moment_max).max()
        <= 1e-9 * np.abs(b.bending_moment_max).max()
    )


def test_a_nonlinear_joint_is_solved_point_by_point(drillship):
    """A moment_angle law at the lower flex joint equal to its linear stiffness: ``auto`` solves
    each point (``direct``) and finds the grid of the linear joint (1e-6 relative: the Newton
    tolerance of the joint iteration)."""
    k = drillship.riser.bottom.rotational_stiffness
    table = ((0.0, 0.0), (0.2, 0.2 * k))
    bottom = dataclasses.replace(drillship.riser.bottom, moment_angle=table)
    nonlinear = dataclasses.replace(
        drillship, riser=dataclasses.replace(drillship.riser, bottom=bottom)
    )
    settings = dataclasses.replace(SETTINGS, offset_points=5, current_speeds=(0.6,))
    a = solve_operability(nonlinear, settings)
    b = solve_operability(drillship, settings)
    assert a.method == "direct"
    assert np.allclose(a.bottom_angle_mean, b.bottom_angle_mean, rtol=1e-6, atol=0.0)
    assert np.allclose(a.top_angle_max, b.top_angle_max, rtol=1e-6, atol=0.0)


def test_static_only_envelope(drillship):
    """Without dynamics the maximum angles are the static ones."""
    grid = solve_operability(drillship, dataclasses.replace(SETTINGS, dynamics=False))
    assert not grid.dynamics
    assert np.array_equal(grid.top_angle_max, grid.top_angle_mean)
    assert np.array_equal(grid.bottom_angle_max, grid.bottom_angle_mean)


def test_files_and_summary(tmp_path):
    """The bundled drill-ship case (its operability block): the three CSV tables, both plots,
    the watch circle per current in summary.json; the grid table holds every point."""
    loaded = load_case(CASES / "drillship-1500m.yaml")
    results = run_loaded(loaded, ["operability"])
    files = {p.name for p in write_results(results, tmp_path)}
    assert {
        "operability.csv",
        "operability_watch_circle.csv",
        "operability_iso_angles.csv",
        "operability_utilisation.png",
        "operability_angles.png",
    } <= files
    summary = results.output("operability").summary
    settings = loaded.case.analyses.get("operability")
    assert len(summary["watch_circle"]) == len(settings.current_speeds)
    grid = pd.read_csv(tmp_path / "operability.csv", comment="#")
    assert len(grid) == settings.offset_points * len(settings.current_speeds)
    assert {"angle_upper_max_deg", "utilisation_governing", "governing_criterion"} <= set(grid)
    iso = pd.read_csv(tmp_path / "operability_iso_angles.csv", comment="#")
    assert set(iso["angle_level_deg"]) <= {1.0, 2.0, 3.0, 4.0}
    # the operable grid points lie inside the watch circle
    for row in summary["watch_circle"]:
        at = grid[grid["current_speed_m_s"] == row["current_speed_m_s"]]
        ok = at[at["operable"] == "yes"]["vessel_offset_m"]
        assert ok.min() >= row["up_current_offset_m"] - 1e-9
        assert ok.max() <= row["down_current_offset_m"] + 1e-9
