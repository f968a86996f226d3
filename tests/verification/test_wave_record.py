"""Wave kinematics from an elevation record by linear filtering (OTC 5531 eqs 12-13).

Reference: a record synthesised from known Airy components (a JONSWAP sea, Hs 4 m, Tp 10 s,
100 equal-energy components with seeded phases, in 200 m of water), sampled every 0.25 s for
1200 s. The kinematics filtered from that record must give back the Airy kinematics of the
known components, computed directly. A record is not periodic, so the FFT form of the filter
(periodic extension) is wrong near both ends of the record; the tolerances below state the
accuracy inside and the size of the edge zone (measured values in each docstring).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from riser_cli.model.environment import Environment, Waves
from riser_cli.numerics import spectra, wave_record
from riser_cli.numerics.waves import AiryField, depth_factors, wave_number
from riser_cli.physics.sea_state import wave_components

DEPTH = 200.0
DT = 0.25
DURATION = 1200.0


@pytest.fixture(scope="module")
def sea():
    grid = np.linspace(0.2, 3.0, 4000)
    omega, amplitude, _ = spectra.discretise(grid, spectra.jonswap(grid, 4.0, 10.0), 100)
    phase = spectra.random_phases(100, 7)
    exact = AiryField(
        amplitude, omega, wave_number(omega, DEPTH), phase, 0.0, DEPTH, stretching="none"
    )
    t = np.arange(int(DURATION / DT)) * DT
    # the record, summed directly (independent of the FFT)
    zeta = (amplitude[None, :] * np.cos(omega[None, :] * t[:, None] + phase[None, :])).sum(axis=1)
    waves = Waves(
        type="record", height=4.0, period=10.0, record_time=tuple(t), record_elevation=tuple(zeta)
    )
    comps = wave_components(waves, Environment(water_depth=DEPTH))
    filtered = AiryField(
        comps.amplitude, comps.omega, comps.k, comps.phase, comps.heading, DEPTH, stretching="none"
    )
    return exact, filtered, t, zeta


def _series(field, point, times):
    p = np.array([point], dtype=float)
    return np.array([field.evaluate(p, tt)[0][0] for tt in times])


@pytest.mark.parametrize(
    "point, tol, edge",
    [
        ((0, 0, 0), 1e-3, 60.0),
        ((0, 0, -10), 1e-3, 60.0),
        ((50, 0, -10), 1e-3, 60.0),
        ((200, 0, -5), 2e-3, 150.0),
    ],
    ids=["surface", "10m-deep", "50m-downwave", "200m-downwave"],
)
def test_record_gives_back_the_airy_kinematics(sea, point, tol, edge):
    """Inside the record (``edge`` seconds from each end) the horizontal velocity filtered from
    the record matches the Airy sum of the known components to ``tol`` of its standard
    deviation (measured: 0.002 % at MWL, 0.004 % at 10 m depth and 50 m down-wave, 0.003 %
    200 m down-wave beyond 150 s). Within 10 s of the ends the error reaches 0.7 to 3.3
    times the standard deviation (the record is tapered to zero there, and the filter reaches
    past both ends into the periodic extension): the edge zone
    is a few peak periods at the reference point (60 s) and grows by the group delay x / c_g
    of the shortest waves away from it (200 m / 1.6 m/s = 120 s for w = 3 rad/s)."""
    exact, filtered, t, _ = sea
    times = t[::2]
    u_exact = _series(exact, point, times)[:, 0]
    u_filt = _series(filtered, point, times)[:, 0]
    sd = u_exact.std()
    inside = (times >= edge) & (times <= DURATION - edge)
    error = np.abs(u_filt - u_exact)
    assert error[inside].max() < tol * sd
    ends = (times < 10.0) | (times > DURATION - 10.0)
    assert error[ends].max() > 0.1 * sd


def test_fft_filter_is_the_fourier_series_of_the_record(sea):
    """The FFT form of eq 12 (``filter_record``: FFT, times H(w), inverse FFT) applied to the
    tapered record equals the record's Fourier components summed with the Airy transfer
    function at the sample times (what the solver evaluates at any time and point), to
    round-off; the components reproduce the tapered record exactly (but for its mean, a level
    of 0.5 mm that carries no kinematics), and so the record itself between the tapers (two
    mean periods, 20 s, at each end)."""
    _, filtered, t, zeta = sea
    x, z = 40.0, -12.0

    def transfer(omega):
        k = wave_number(omega, DEPTH)
        ch, _ = depth_factors(k, DEPTH, np.full(omega.shape, z))
        return omega * ch * np.exp(-1j * k * x)

    tapered = wave_record.taper(zeta, DT, 20.0)
    u_fft = wave_record.filter_record(tapered, DT, transfer)
    times = t[:400]
    u_series = _series(filtered, (x, 0.0, z), times)[:, 0]
    assert u_series == pytest.approx(u_fft[:400], abs=1e-10 * np.abs(u_fft).max())
    # the components leave out the mean of the tapered record (a level, no kinematics)
    eta = np.array([filtered.elevation(np.zeros((1, 3)), tt)[0] for tt in times])
    level = tapered.mean()
    assert abs(level) < 1e-3
    assert eta == pytest.approx(tapered[:400] - level, abs=1e-10)
    inside = times >= 20.0
    assert eta[inside] == pytest.approx(zeta[:400][inside] - zeta.mean() - level, abs=1e-10)


def test_vertical_velocity_at_mwl_is_the_rate_of_rise_of_the_record(sea):
    """Kinematic free-surface condition on a record: the vertical velocity at MWL of the
    waves built from the record equals d(zeta)/dt of the (tapered) record, here the FFT filter
    of eq 12 with the transfer function of a time derivative, H = i w (numpy's FFT convention
    ``x = sum X exp(+i w t)``: no wave formula involved), at the first 400 sample times, to
    1e-9 of its largest value (round-off). The horizontal velocity 50 m down-wave and 10 m deep
    and the vertical one at MWL also match the Airy sum of the known components inside the
    record (1e-3 of their standard deviations, as the horizontal velocity above)."""
    exact, filtered, t, zeta = sea
    tapered = wave_record.taper(zeta, DT, 20.0)
    rate = wave_record.filter_record(tapered, DT, lambda omega: 1j * omega)
    times = t[:400]
    w_mwl = _series(filtered, (0.0, 0.0, 0.0), times)[:, 2]
    assert np.abs(w_mwl - rate[:400]).max() < 1e-9 * np.abs(rate).max()
    times = t[::8]
    inside = (times >= 60.0) & (times <= DURATION - 60.0)
    for point in ((0.0, 0.0, 0.0), (50.0, 0.0, -10.0)):
        w_exact = _series(exact, point, times)[:, 2]
        w_filt = _series(filtered, point, times)[:, 2]
        assert np.abs(w_filt - w_exact)[inside].max() < 1e-3 * w_exact.std()


def test_taper_removes_the_leakage_at_the_surface(sea):
    """Without the taper the jump between the record's end and start leaks energy up to the
    Nyquist frequency; at MWL, where short components do not decay, the horizontal
    acceleration then errs by 14 % of its standard deviation inside the record; with the
    default taper by less than 1e-4 (measured 3e-6)."""
    exact, filtered, t, zeta = sea
    times = t[::2]
    inside = (times >= 60.0) & (times <= DURATION - 60.0)
    raw = Waves(
        type="record",
        height=4.0,
        period=10.0,
        record_time=tuple(t),
        record_elevation=tuple(zeta),
        record_taper=0.0,
    )
    comps = wave_components(raw, Environment(water_depth=DEPTH))
    untapered = AiryField(
        comps.amplitude, comps.omega, comps.k, comps.phase, 0.0, DEPTH, stretching="none"
    )
    p = np.zeros((1, 3))
    a_exact = np.array([exact.evaluate(p, tt)[1][0, 0] for tt in times])
    a_raw = np.array([untapered.evaluate(p, tt)[1][0, 0] for tt in times])
    a_tap = np.array([filtered.evaluate(p, tt)[1][0, 0] for tt in times])
    sd = a_exact.std()
    assert np.abs(a_raw - a_exact)[inside].max() > 0.05 * sd
    assert np.abs(a_tap - a_exact)[inside].max() < 1e-4 * sd


def test_impulse_response_convolution_matches_the_fft_filter(sea):
    """Eqs 12-13 in the time domain: the impulse response h(tau) of the horizontal velocity
    10 m below MWL at the reference point (eq 13, by inverse FFT of H) is concentrated within
    +/- 30 s (beyond, below 1e-4 of its peak; measured 6e-5, and 0.6 % beyond 10 s: the
    filter reaches about three peak periods each way, past and future), and the truncated
    convolution ``sum h(tau) zeta(t - tau) dt`` (eq 12) matches the FFT filter inside the record
    to 1e-3 of the velocity's standard deviation (measured 2e-4)."""
    _, _, t, zeta = sea
    z = -10.0

    def transfer(omega):
        ch, _ = depth_factors(wave_number(omega, DEPTH), DEPTH, np.full(omega.shape, z))
        return omega * ch

    tau, h = wave_record.impulse_response(transfer, DT, t.size)
    window = np.abs(tau) <= 30.0
    assert np.abs(h[~window]).max() < 1e-4 * np.abs(h).max()
    kernel = h[window]
    direct = np.convolve(zeta - zeta.mean(), kernel, mode="same") * DT
    u_fft = wave_record.filter_record(zeta, DT, transfer)
    inside = (t >= 60.0) & (t <= DURATION - 60.0)
    assert np.abs(direct - u_fft)[inside].max() < 1e-3 * u_fft.std()


def test_a_periodic_record_of_a_regular_wave_is_exact():
    """A regular wave whose period divides the record length: one Fourier component with the
    wave's amplitude and phase, and without the taper (``record_taper: 0``) the kinematics
    everywhere, at every time, to round-off (no edge effect: the record is truly periodic)."""
    period, amp, phase = 10.0, 1.5, 0.7
    dt, n = 0.2, 1000  # 200 s = 20 periods
    t = np.arange(n) * dt
    zeta = amp * np.cos(2 * math.pi / period * t + phase)
    omega, a, eps, mean = wave_record.record_components(zeta, dt)
    j = int(np.argmax(a))
    assert omega[j] == pytest.approx(2 * math.pi / period, rel=1e-12)
    assert a[j] == pytest.approx(amp, rel=1e-12) and eps[j] == pytest.approx(phase, abs=1e-12)
    assert np.delete(a, j).max() < 1e-12 and abs(mean) < 1e-12
    w = 2 * math.pi / period
    k = float(wave_number(w, DEPTH))
    waves = Waves(
        type="record",
        height=1,
        period=1,
        record_time=tuple(t + 5.0),
        record_elevation=tuple(zeta),
        record_taper=0.0,
    )
    comps = wave_components(waves, Environment(water_depth=DEPTH))
    field = AiryField(
        comps.amplitude, comps.omega, comps.k, comps.phase, 0.0, DEPTH, stretching="none"
    )
    exact = AiryField([amp], [w], [k], [phase], [0.0], DEPTH, stretching="none")
    pts = np.array([[0.0, 0.0, -3.0], [33.0, 4.0, -25.0]])
    for tt in (0.0, 1.23, 199.9, 350.0):
        u, acc, _ = field.evaluate(pts, tt)
        u0, a0, _ = exact.evaluate(pts, tt)
        assert u == pytest.approx(u0, abs=1e-10) and acc == pytest.approx(a0, abs=1e-10)


def test_uniform_step_refuses_uneven_records():
    """Records must be sampled uniformly (rounded times are accepted)."""
    assert wave_record.uniform_step(np.array([0.0, 0.1, 0.2, 0.30000001])) == pytest.approx(0.1)
    with pytest.raises(ValueError, match="not sampled uniformly"):
        wave_record.uniform_step(np.array([0.0, 0.1, 0.25, 0.3]))
    with pytest.raises(ValueError, match="increase"):
        wave_record.uniform_step(np.array([0.0, 0.1, 0.1, 0.3]))
