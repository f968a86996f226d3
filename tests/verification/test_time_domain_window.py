"""The default statistics window of the time domain measures the response, not the start.

Reproducer (issue 13): the API 2J riser (Kirk et al. 1979 Table 1) in still water, no offset,
0.5 m surge at 12 s, implicit scheme, default duration and statistics start. The free vibration
excited at the start is damped by the drag alone (damping ratio about 0.14 in mode 1) and has
not decayed at the end of the 24 s ramp, where the old default window began: its maximum
bending stress was 19 % above the steady state.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from riser_cli.case import resolve
from riser_cli.model.analyses import (
    FrequencyDomainSettings,
    MeshSettings,
    NaturalFrequencySettings,
    StructuralDamping,
    TimeDomainSettings,
)
from riser_cli.solvers.frequency_domain import solve_frequency_domain
from riser_cli.solvers.natural_frequency import solve_natural_frequency
from riser_cli.solvers.time_domain import solve_time_domain
from riser_cli.solvers.time_domain_window import decay_estimate, transient_check
from tests.conftest import CASES

#: Coarse mesh and the largest step that keeps T / 60 (the test is about the window, not the
#: discretisation: the reference runs on the same mesh and step).
MESH = MeshSettings(elements=40)
STEP = 0.2
PERIOD = 12.0


def still_water_surge(drag: bool = True):
    """API 2J without current, waves and offset; 0.5 m surge at 12 s."""
    doc = yaml.safe_load((CASES / "api2j-500-20-1.yaml").read_text())
    doc["environment"].pop("waves")
    doc["environment"].pop("current")
    doc["vessel"]["offset"] = 0.0
    doc["vessel"]["motion"] = {"type": "harmonic", "period": PERIOD, "surge": {"amplitude": 0.5}}
    if not drag:
        doc["riser"]["sections"][0]["drag_coefficient"] = 0.0
    return resolve(doc).case


@pytest.fixture(scope="module")
def default_run():
    case = still_water_surge()
    return case, solve_time_domain(case, TimeDomainSettings(mesh=MESH, time_step=STEP))


def stress(result) -> float:
    return result.key_maxima()["max_bending_stress"]


def test_default_window_gives_the_steady_state_maximum(default_run):
    """The default window's maximum bending stress is within 1 % of the steady state: the same
    model, mesh and step over 216-336 s (18 periods in, where successive periods' maxima agree
    to 1e-6: the free vibration has decayed by a factor of about 1e-5). On main the default
    window (24-144 s) gave 9.64 MPa against 8.10 MPa (19 % high). Measured: 8.0958 against
    8.0944 MPa (1.7e-4).

    Second check, the frequency domain's ``fe`` on the same mesh (an independent solver):
    within 5 %. Looser, because ``fe`` linearises the drag (Lorentz: the energy of the first
    harmonic per cycle) while the time domain keeps it quadratic, whose higher harmonics add
    a few per cent to the moment maxima (docs/time_domain.md: 7 % near resonance). Measured
    7.839 MPa, 3.3 % below."""
    case, result = default_run
    reference = solve_time_domain(
        case, TimeDomainSettings(mesh=MESH, time_step=STEP, duration=336.0, statistics_start=216.0)
    )
    assert result.statistics_start > result.ramp_duration
    np.testing.assert_allclose(stress(result), stress(reference), rtol=0.01)
    fd = solve_frequency_domain(case, FrequencyDomainSettings(mesh=MESH))
    fd_stress = fd.methods[0].envelope.dynamic["bending_stress"].max()
    np.testing.assert_allclose(stress(result), fd_stress, rtol=0.05)


def test_transient_warning_for_a_short_explicit_window_only(default_run):
    """An explicit duration of 144 s (the old default: statistics from the end of the ramp)
    keeps its window and is warned about (the bottom angle's range differs by 11 % between
    the first and the last third of the window); the default window draws no warning (its
    thirds agree to 3e-4)."""
    case, result = default_run
    assert not [w for w in result.warnings if w.code.startswith("time-domain-")]
    assert result.transient is not None and not result.transient.transient
    short = solve_time_domain(case, TimeDomainSettings(mesh=MESH, time_step=STEP, duration=144.0))
    assert short.statistics_start == pytest.approx(2.0 * PERIOD)  # as given: the ramp
    assert short.duration == pytest.approx(144.0)
    codes = [w.code for w in short.warnings]
    assert "time-domain-transient" in codes
    text = next(w for w in short.warnings if w.code == "time-domain-transient")
    assert text.reason.startswith("This warning appears because")


def test_decay_estimate_recovers_rayleigh_damping_at_the_natural_periods():
    """Drag off, Rayleigh damping of 5 % at the first two natural periods of the natural
    frequency analysis (fe, another solver of the project): the estimate's modes have those
    periods (within 0.1 %: a 100-element mesh against the natural frequency analysis's) and
    damping ratios of 5 % (Rayleigh's closed form, a M + b K on mass-normalised modes, is
    exact there), and the decay time is ln(100) / (zeta w_1) of mode 1 for a surge at 12 s
    (between the two modes, the band counts both; mode 1 decays slower)."""
    case = still_water_surge(drag=False)
    nf = solve_natural_frequency(case, NaturalFrequencySettings(modes=2))
    periods = tuple(float(p) for p in nf.result("fe").periods[:2])
    settings = TimeDomainSettings(damping=StructuralDamping(ratio=0.05, periods=periods))
    from riser_cli.physics.dynamic_model import rayleigh_coefficients

    rayleigh = rayleigh_coefficients(0.05, periods)
    estimate = decay_estimate(case, settings, rayleigh, [PERIOD, 6.0])
    np.testing.assert_allclose(estimate.natural_periods[:2], periods, rtol=1e-3)
    np.testing.assert_allclose(estimate.damping_ratios[:2], 0.05, rtol=1e-3)
    expected = math.log(100.0) / (0.05 * 2.0 * math.pi / periods[0])
    np.testing.assert_allclose(estimate.time, expected, rtol=1e-3)
    assert not estimate.capped


def test_undamped_riser_binds_the_cap_and_warns():
    """No drag and no structural damping: nothing damps the free vibration, the decay time is
    infinite, the default start waits the cap (50 periods of the load) and says so."""
    case = still_water_surge(drag=False)
    result = solve_time_domain(
        case, TimeDomainSettings(mesh=MeshSettings(elements=20), time_step=0.6)
    )
    assert result.decay is not None and math.isinf(result.decay.time)
    assert result.statistics_start == pytest.approx(2.0 * PERIOD + 50.0 * PERIOD)
    assert result.duration == pytest.approx(result.statistics_start + 10.0 * PERIOD, abs=0.6)
    assert "time-domain-decay-cap" in [w.code for w in result.warnings]


def test_transient_check_on_synthetic_records():
    """A steady sine passes; the same sine with a free vibration decaying at 2 %/s (still
    1e-2 of its start a third into the window) fails; a random-phase record with a constant
    spectrum passes with the random tolerance, and fails when its last third is 30 % weaker."""
    t = np.arange(0.0, 300.0, 0.05)
    steady = np.sin(2 * np.pi * t / 12.0)
    free = 0.3 * np.exp(-0.02 * t) * np.sin(2 * np.pi * t / 9.0)
    stations = np.array([0.0])

    def check(x, random=False):
        return transient_check(t, {"angle": x[:, None]}, stations, 0.0, 300.0, random)

    assert not check(steady).transient
    assert check(steady + free).transient
    rng = np.random.default_rng(1)
    w = np.linspace(0.4, 0.8, 60)
    phases = rng.uniform(0, 2 * np.pi, w.size)
    sea = np.cos(np.outer(t, w) + phases).sum(axis=1)
    t_long = np.arange(0.0, 3600.0, 0.5)
    sea = np.cos(np.outer(t_long, w) + phases).sum(axis=1)

    def check_random(x):
        return transient_check(t_long, {"angle": x[:, None]}, stations, 0.0, 3600.0, True)

    assert not check_random(sea).transient
    weaker = sea * np.where(t_long > 2400.0, 0.7, 1.0)
    assert check_random(weaker).transient
