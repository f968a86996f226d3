"""The time domain against the frequency-domain ``fe`` solver on the API 2J riser.

Both discretise the riser with the same Hermite beam elements about the same static state; the
time domain integrates the nonlinear equations step by step (generalized-alpha), the frequency
domain solves the complex harmonic response with the drag linearised (Lorentz). So:

- drag off (linear, harmonic top motion): the steady state of one must be the other's answer;
  the only differences are the time step's period error ((w dt)^2 / 12 = 3e-4 at T / 100) and
  what is left of the start-up transient, which nothing damps (a 200 s smooth ramp leaves less
  than 0.3 %): tolerance 2 %;
- drag on: the equivalent linearisation keeps the energy dissipated per cycle of the first
  harmonic but not the higher harmonics of the quadratic drag (Borgman; typically a few per
  cent of the response): tolerance 10 %.

Amplitudes of the time domain are half the peak-to-peak range of the signed histories over
the statistics window (after the ramp).
"""

from __future__ import annotations

import numpy as np
import yaml

from riser_cli.case import resolve
from riser_cli.model.analyses import FrequencyDomainSettings, MeshSettings, TimeDomainSettings
from riser_cli.solvers.frequency_domain import solve_frequency_domain
from riser_cli.solvers.time_domain import solve_time_domain
from tests.conftest import CASES

ELEMENTS = 60


def api2j(waves=True, current=True, drag=True, period=None):
    """The bundled API 2J case 500-20-1 with parts of its loading switched off."""
    doc = yaml.safe_load((CASES / "api2j-500-20-1.yaml").read_text())
    if not waves:
        doc["environment"].pop("waves")
    if not current:
        doc["environment"].pop("current")
    if not drag:
        doc["riser"]["sections"][0]["drag_coefficient"] = 0.0
    if period is not None:
        doc["vessel"]["motion"]["period"] = period
    return resolve(doc).case


def steady_amplitudes(case, period, ramp, cycles=10, spectral_radius=0.9):
    """(frequency-domain result, TD displacement-x amplitude, TD moment-x amplitude) per node."""
    mesh = MeshSettings(elements=ELEMENTS)
    fd = solve_frequency_domain(case, FrequencyDomainSettings(mesh=mesh))
    nodes = fd.problem.nodes
    td = solve_time_domain(
        case,
        TimeDomainSettings(
            mesh=mesh,
            time_step=period / 100,
            ramp_duration=ramp,
            duration=ramp + cycles * period,
            history_stations=tuple(nodes[1:-1]),
            spectral_radius=spectral_radius,
        ),
    )
    assert np.array_equal(td.history_nodes, np.arange(nodes.size))
    window = td.history_times >= td.statistics_start

    def half_range(q):
        h = td.histories[q][window]
        return 0.5 * (h.max(axis=0) - h.min(axis=0))

    return fd, td, half_range("displacement_x"), half_range("bending_moment_x")


def test_without_drag_the_steady_state_is_the_frequency_domain_answer():
    """Drag off (Cd = 0, no current, no waves), harmonic surge 2 ft at 12 s (away from the
    first natural period, 9.1 s, so that the undamped response is well defined): the
    displacement and bending-moment amplitudes along the riser and the maximum bending stress
    amplitude agree with fe within 2 % (module docstring). Measured (60 elements): displacement
    0.23 % and moment 0.38 % of their maxima, maximum bending stress amplitude 10.385 against
    10.346 MPa (0.38 %)."""
    case = api2j(waves=False, current=False, drag=False, period=12.0)
    fd, td, disp, moment = steady_amplitudes(case, 12.0, ramp=200.0, spectral_radius=1.0)
    m = fd.methods[0]
    fd_disp = np.abs(m.displacement[:, 0, 0])
    fd_moment = np.abs(m.moment[:, 0, 0])
    assert np.max(np.abs(disp - fd_disp)) <= 0.02 * fd_disp.max()
    assert np.max(np.abs(moment - fd_moment)) <= 0.02 * fd_moment.max()
    stress = (moment * fd.stress_factor).max()
    np.testing.assert_allclose(stress, m.envelope.dynamic["bending_stress"].max(), rtol=0.02)


def test_with_drag_the_steady_state_is_within_10_percent():
    """Drag on (Cd 1.1 on 26 in, the linear current and the 15 ft offset of the case, no
    waves), surge 2 ft at 9 s, close to the first natural period so that the drag is the
    damping: the displacement amplitudes along the riser and the maximum bending stress
    amplitude agree with fe's equivalent linearisation within 10 % (module docstring).
    Measured (60 elements): displacement 1.5 % of the maximum, maximum bending stress amplitude
    18.82 against 17.58 MPa (7.1 %; the moment is where the higher harmonics of the drag show)."""
    case = api2j(waves=False)
    fd, td, disp, moment = steady_amplitudes(case, 9.0, ramp=40.0)
    m = fd.methods[0]
    fd_disp = np.abs(m.displacement[:, 0, 0])
    assert np.max(np.abs(disp - fd_disp)) <= 0.10 * fd_disp.max()
    np.testing.assert_allclose(
        (moment * fd.stress_factor).max(), m.envelope.dynamic["bending_stress"].max(), rtol=0.10
    )


def test_random_sea_standard_deviations_match_the_frequency_domain():
    """A JONSWAP sea (Hs 6 m, Tp 10 s, 100 components, seed 4; the same components in both)
    with the current and the offset, no vessel motion: the standard deviations of the
    displacement and of the bending moment along the riser over 30 minutes agree with fe's
    (Borgman's statistical linearisation of the drag) within 10 % of their maxima. The
    tolerance adds the linearisation (as with drag above) and the sampling of a finite record
    (for a record of T the cross terms of components dw apart average to about 1 / (dw T), a
    few per cent here). Measured: displacement 1.1 %, moment 7.0 % (3.9 % over an hour)."""
    doc = yaml.safe_load((CASES / "api2j-500-20-1.yaml").read_text())
    doc["environment"]["waves"] = {
        "type": "jonswap",
        "height": 6.0,
        "period": 10.0,
        "components": 100,
        "seed": 4,
    }
    doc["vessel"].pop("motion")
    case = resolve(doc).case
    mesh = MeshSettings(elements=ELEMENTS)
    fd = solve_frequency_domain(case, FrequencyDomainSettings(mesh=mesh))
    nodes = fd.problem.nodes
    td = solve_time_domain(
        case,
        TimeDomainSettings(
            mesh=mesh, time_step=0.1, duration=1800.0, history_stations=tuple(nodes[1:-1])
        ),
    )
    window = td.history_times >= td.statistics_start
    dynamic = fd.methods[0].envelope.dynamic
    for td_name, fd_name in (
        ("displacement_x", "displacement"),
        ("bending_moment_x", "bending_moment"),
    ):
        sd = td.histories[td_name][window].std(axis=0)
        assert np.max(np.abs(sd - dynamic[fd_name])) <= 0.10 * dynamic[fd_name].max(), td_name
