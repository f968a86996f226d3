"""Wave elevation records in the time domain and the frequency domain.

- Time domain: a record sampled from a regular wave over a whole number of periods, without a
  taper, is that wave exactly (its one Fourier component has the wave's frequency, amplitude
  and phase), so the time-domain response to the record equals the response to the regular
  wave: the same sea.
- Frequency domain: a record is analysed through its Welch spectrum estimate; for a long
  record of a JONSWAP realisation the response RMS is the JONSWAP run's within the estimate's
  statistical scatter.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from riser_cli.case import resolve
from riser_cli.model.environment import Waves
from riser_cli.numerics import wave_record
from riser_cli.physics.sea_state import wave_components
from riser_cli.solvers.frequency_domain import solve_frequency_domain
from riser_cli.solvers.time_domain import solve_time_domain

PERIOD, HEIGHT = 10.0, 3.0


def _case(minimal, waves, analyses):
    doc = copy.deepcopy(minimal)
    doc["environment"]["waves"] = waves
    doc["vessel"] = {"offset": 2.0}
    doc["analyses"] = analyses
    return resolve(doc).case


def _regular_record(periods: int, samples_per_period: int = 20) -> dict:
    dt = PERIOD / samples_per_period
    t = np.arange(periods * samples_per_period) * dt
    e = 0.5 * HEIGHT * np.cos(2 * math.pi * t / PERIOD)
    return {"time": t.tolist(), "elevation": e.tolist()}


def test_time_domain_under_a_regular_wave_record_is_the_regular_wave_run(minimal):
    """The record (12 periods at 20 samples a period, taper 0) against the regular wave (H 3 m,
    T 10 s): the same time step, ramp, duration (140 s) and window, so the bending-moment and tension
    envelopes agree to 1e-6 of their range (the two seas' components are equal to round-off of
    the FFT; the solver's arithmetic is otherwise the same). The simulation (140 s) outlasts
    the record (120 s), so the shared record-repeats warning is given; for a periodic record
    the repetition is exact."""
    settings = {
        "time_domain": {
            "elements": 10,
            "time_step": 0.2,
            "ramp_duration": 20.0,
            "duration": 140.0,
            "statistics_start": 100.0,
        }
    }
    regular = _case(minimal, {"type": "regular", "height": HEIGHT, "period": PERIOD}, settings)
    record = _case(
        minimal, {"type": "record", "record": _regular_record(12), "taper": 0.0}, settings
    )
    components = wave_components(record.environment.waves, record.environment)
    big = np.argmax(components.amplitude)
    assert components.omega[big] == pytest.approx(2 * math.pi / PERIOD, rel=1e-12)
    assert components.amplitude[big] == pytest.approx(HEIGHT / 2, rel=1e-9)
    assert np.sum(components.amplitude**2) - components.amplitude[big] ** 2 < 1e-20
    s = regular.analyses.get("time_domain")
    a = solve_time_domain(regular, s)
    b = solve_time_domain(record, s)
    for quantity in ("bending_moment", "effective_tension", "displacement_x"):
        for stat in ("maximum", "minimum", "std"):
            x = getattr(a.envelopes[quantity], stat)
            y = getattr(b.envelopes[quantity], stat)
            scale = float(np.max(np.abs(x)))
            assert np.max(np.abs(x - y)) <= 1e-6 * scale, (quantity, stat)
    assert "wave-record-repeats" in [w.code for w in b.warnings]
    assert "wave-record-repeats" not in [w.code for w in a.warnings]


def test_welch_estimate_keeps_the_variance_of_a_random_record():
    """The Welch estimate integrates to the record's variance within 2 %: it is an unbiased
    estimate of a stationary process's variance, not an identity for one sample (the Hann
    windows weight the samples unevenly: 0.8 % found for 20 000 samples)."""
    rng = np.random.default_rng(5)
    z = np.convolve(rng.standard_normal(20000), np.ones(8) / 8, mode="same")
    w, s = wave_record.welch_spectrum(z, 0.5)
    assert np.sum(s) * (w[1] - w[0]) == pytest.approx(np.var(z), rel=0.02)


def test_frequency_domain_of_a_long_jonswap_record_gives_the_jonswap_rms(minimal):
    """A 3-hour realisation (0.5 s step, the JONSWAP sea's 200 components with its seeded
    phases, Hs 3 m, Tp 10 s) as a record: the frequency domain analyses its Welch spectrum and
    warns that it does so; the largest bending-moment standard deviation along the riser is the
    JONSWAP run's within 5 %. Why 5 %: the record's sample variance differs from the spectrum's
    m0 by the finite length (about 1 / sqrt(duration / correlation time), some 2 % for 3 h of a
    sea of Tp 10 s), the response by about as much; Welch's 8 segments smooth the peak a little
    (resolution 2 pi / 2400 s) and leave the peak's height within a few per cent."""
    waves = {"type": "jonswap", "height": 3.0, "period": 10.0}
    fd = {"frequency_domain": {"methods": ["fe"], "elements": 20}}
    spectral = _case(minimal, waves, fd)
    sea = spectral.environment.waves
    assert isinstance(sea, Waves)
    c = wave_components(sea, spectral.environment)
    t = np.arange(0.0, 3 * 3600.0, 0.5)
    elevation = np.sum(
        c.amplitude[:, None] * np.cos(c.omega[:, None] * t[None, :] + c.phase[:, None]), axis=0
    )
    record = _case(
        minimal,
        {"type": "record", "record": {"time": t.tolist(), "elevation": elevation.tolist()}},
        fd,
    )
    settings = spectral.analyses.get("frequency_domain")
    a = solve_frequency_domain(spectral, settings)
    b = solve_frequency_domain(record, settings)
    assert "wave-record-as-spectrum" in [w.code for w in b.warnings]
    sa = np.max(a.methods[0].envelope.dynamic["bending_moment"])
    sb = np.max(b.methods[0].envelope.dynamic["bending_moment"])
    assert sb == pytest.approx(sa, rel=0.05)


def test_a_record_runs_through_the_frequency_domain_report(minimal, write_case):
    """End to end (solve, assess, present): a record in the frequency-domain analysis gives its
    report text (the Welch estimate named, its Hs = 4 sqrt(m0) of the components), the
    record-as-spectrum warning in the run's warnings, and finite summary numbers."""
    import math

    from riser_cli.pipeline import run_case

    t = np.arange(0.0, 1200.0, 0.5)
    elevation = 1.0 * np.cos(2 * np.pi * t / 10.0) + 0.5 * np.cos(2 * np.pi * t / 7.0 + 1.0)
    doc = copy.deepcopy(minimal)
    doc["environment"]["waves"] = {
        "type": "record",
        "record": {"time": t.tolist(), "elevation": elevation.tolist()},
    }
    doc["vessel"] = {"offset": 2.0}
    doc["analyses"] = {"frequency_domain": {"methods": ["fe"], "elements": 20}}
    results = run_case(write_case(doc))
    output = results.output("frequency_domain")
    text = " ".join(str(block) for block in output.report)
    assert "Welch spectrum estimate" in text
    assert "wave-record-as-spectrum" in [w.code for w in output.warnings]
    # the record's variance 1^2/2 + 0.5^2/2 survives the estimate (Hs within 5 %)
    hs = 4.0 * math.sqrt(0.5 + 0.125)
    assert "Hs = 4 sqrt(m0) = " in text
    value = float(text.split("Hs = 4 sqrt(m0) = ")[1].split(" m")[0])
    assert value == pytest.approx(hs, rel=0.05)
    assert all(math.isfinite(v) for v in output.summary.values() if isinstance(v, float))
