"""What the time domain hands to the design checks and to fatigue."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from riser_cli.case import resolve
from riser_cli.checks.fatigue import circumferential_stress
from riser_cli.model.analyses import MeshSettings, TimeDomainSettings
from riser_cli.pipeline.analyses.time_domain import assess, design_envelope
from riser_cli.pipeline.assess_fatigue import stress_histories
from riser_cli.solvers.time_domain import solve_time_domain
from tests.conftest import CASES


@pytest.fixture(scope="module")
def run():
    doc = yaml.safe_load((CASES / "api2j-500-20-1.yaml").read_text())
    case = resolve(doc).case
    settings = TimeDomainSettings(
        mesh=MeshSettings(elements=40),
        time_step=0.09,
        duration=60.0,
        ramp_duration=18.0,
        history_every_station=True,
    )
    return case, settings, solve_time_domain(case, settings)


def test_the_design_checks_see_the_statistics_window(run):
    """The envelope of the checks is the time domain's own over the statistics window:
    tension min/max, moment max, von Mises max per station, top and bottom angle mean/max."""
    case, settings, result = run
    out = assess(case, settings, result)
    (env,) = out.envelopes
    e = result.envelopes
    assert env.analysis == "time_domain"
    np.testing.assert_array_equal(env.effective_tension_min, e["effective_tension"].minimum)
    np.testing.assert_array_equal(env.effective_tension_max, e["effective_tension"].maximum)
    np.testing.assert_array_equal(env.bending_moment_max, e["bending_moment"].maximum)
    np.testing.assert_array_equal(env.von_mises_max, e["von_mises_stress"].maximum)
    assert env.top_angle_max == e["angle"].maximum[0]
    # the mean angle is that of the slope vector: here, in one plane with the slope keeping its
    # sign at the bottom, the mean of the signed slope, not above the mean magnitude
    window = result.history_times >= result.statistics_start - 1e-9
    slope = np.gradient(result.histories["displacement_x"][window], result.line.mesh.nodes, axis=1)
    assert env.bottom_angle_mean == pytest.approx(abs(slope[:, -1].mean()), rel=0.02)
    assert env.bottom_angle_mean <= e["angle"].mean[-1] + 1e-12
    # the wall tension differs from the effective by the fixed pressure terms
    shift = result.line.wall_tension - result.line.effective_tension
    np.testing.assert_allclose(env.wall_tension_max - env.effective_tension_max, shift)
    assert design_envelope(case, result).arc_length.size == result.line.mesh.nodes.size


def test_stress_histories_give_the_bending_stress_around_the_wall(run):
    """stress_histories: every station, the statistics window only; the circumferential
    stress of checks.fatigue at theta = 0 minus the axial part is the signed bending stress
    EI v_x'' D_o / (2 I) of the in-plane case (1e-9), and its largest value around the wall
    (8 points, the plane of bending among them) is the bending stress magnitude history."""
    case, settings, result = run
    h = stress_histories(result)
    assert h.arc_length.size == result.line.mesh.nodes.size
    assert h.times.min() >= result.statistics_start - 1e-9
    assert h.duration == pytest.approx(result.statistics_end - result.statistics_start, abs=0.2)
    sigma = circumferential_stress(
        h.wall_tension, h.moment_x, h.moment_y, h.steel_area, h.second_moment, h.outer_diameter, 8
    )
    axial = h.wall_tension / h.steel_area
    window = result.history_times >= result.statistics_start - 1e-9
    factor = h.outer_diameter / (2 * h.second_moment)
    signed = result.histories["bending_moment_x"][window] * factor
    np.testing.assert_allclose(sigma[..., 0] - axial, signed, atol=1e-9 * np.abs(signed).max())
    magnitude = result.histories["bending_stress"][window]
    np.testing.assert_allclose(
        (sigma - axial[..., None]).max(axis=-1), magnitude, atol=1e-6 * magnitude.max()
    )
    cell = h.sea_state(6.0, 9.0, 0.5)
    assert cell.probability == 0.5 and cell.moment_x is h.moment_x


def test_too_many_history_values_are_refused():
    """Histories at every node of a 3-hour run at 0.1 s are refused with a clear error
    instead of running out of memory."""
    from riser_cli.solvers.time_domain import HistoryTooLargeError

    doc = yaml.safe_load((CASES / "mining-riser-5000m.yaml").read_text())
    case = resolve(doc).case
    settings = TimeDomainSettings(
        mesh=MeshSettings(element_length=2.5),
        time_step=0.1,
        duration=10800.0,
        history_every_station=True,
    )
    with pytest.raises(HistoryTooLargeError, match="15.6 GB"):
        solve_time_domain(case, settings)


def test_spectrum_figure_keeps_the_response_band_and_drops_the_dead_tail():
    """The plotted band holds at least 99.9 % of every station's variance, stops well short of
    the Nyquist frequency for a narrow-band response, and keeps everything of a flat one."""
    from riser_cli.pipeline.analyses.time_domain import _plotted_band

    f = np.linspace(0.0, 5.0, 2001)
    narrow = np.exp(-0.5 * ((f - 0.1) / 0.01) ** 2)
    wider = np.exp(-0.5 * ((f - 0.3) / 0.05) ** 2)
    density = np.column_stack([narrow, wider, np.zeros_like(f)])
    keep = _plotted_band(f, density)
    assert f[keep - 1] < 1.0
    for column in density.T[:2]:
        assert column[:keep].sum() >= 0.999 * column.sum()
    assert _plotted_band(f, np.ones((f.size, 1))) == f.size
    assert _plotted_band(f, np.full((f.size, 1), np.nan)) == f.size
