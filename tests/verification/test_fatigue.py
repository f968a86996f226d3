"""Fatigue damage: constant amplitude vs the S-N closed form, narrow band vs rainflow,
Dirlik vs narrow band, stresses around the wall, scatter-diagram scaling."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import trapezoid

from riser_cli.checks.fatigue import (
    SECONDS_PER_YEAR,
    SeaStateDamage,
    circumferential_stress,
    history_damage,
    long_term_damage,
    spectral_damage,
    station_damage,
)
from riser_cli.checks.sn_curves import sn_curve
from riser_cli.numerics.rainflow import rainflow
from riser_cli.numerics.spectral_fatigue import (
    dirlik_damage,
    dirlik_parameters,
    narrow_band_damage,
    narrow_band_damage_two_slope,
    rayleigh_damage,
    spectral_moments,
)

MPA = 1e6


def _sine(range_mpa: float, cycles: int, mean_mpa: float = 50.0) -> np.ndarray:
    t = np.linspace(0.0, cycles, 40 * cycles + 1)
    return (mean_mpa + 0.5 * range_mpa * np.cos(2 * np.pi * t)) * MPA


@pytest.mark.parametrize(
    ("range_mpa", "n_failure"),
    [
        # upper slope: 10^11.764 / 150^3 = 172 078 cycles (hand)
        (150.0, 172078.3),
        # lower slope: 10^15.606 / 40^5 = 3.94185e7 cycles (hand)
        (40.0, 3.94185e7),
    ],
)
def test_constant_amplitude_damage_equals_closed_form(range_mpa, n_failure):
    """1000 cycles of constant range S on the D curve with CP: D = 1000 / N(S), N by hand.
    Rainflow of a sampled cosine (peak to peak) finds 2000 half cycles of range S;
    tolerance 1e-5 (the hand values are rounded to 6 digits)."""
    curve = sn_curve("D", "seawater_cp")
    damage = history_damage(_sine(range_mpa, 1000), curve)
    assert damage == pytest.approx(1000.0 / n_failure, rel=1e-5)


def test_scf_and_thickness_scale_the_range():
    """SCF 1.2 and t = 40 mm (k = 0.2 for D: factor 1.6^0.2 = 1.09856) multiply the range:
    on the upper slope (m = 3) the damage grows by (1.2 * 1.09856)^3 = 2.29095."""
    curve = sn_curve("D", "seawater_cp")
    base = history_damage(_sine(150.0, 200), curve)
    scaled = history_damage(_sine(150.0, 200), curve, scf=1.2, thickness=0.040)
    assert scaled / base == pytest.approx((1.2 * 1.6**0.2) ** 3, rel=1e-9)
    assert (1.2 * 1.6**0.2) ** 3 == pytest.approx(2.29095, rel=1e-5)


def _narrow_band_history(seed: int, duration=400_000.0, dt=0.5, f0=0.1, bw=0.004, sigma=20.0):
    """A Gaussian process with a narrow Gaussian-bump spectrum, by random-phase FFT."""
    n = int(duration / dt)
    f = np.fft.rfftfreq(n, dt)
    spectrum = np.exp(-0.5 * ((f - f0) / bw) ** 2)
    spectrum *= sigma**2 / trapezoid(spectrum, f)
    phase = np.random.default_rng(seed).uniform(0.0, 2.0 * np.pi, f.size)
    coefficients = np.sqrt(2.0 * spectrum * f[1]) * np.exp(1j * phase) * n / 2.0
    return f, spectrum, np.fft.irfft(coefficients, n)


def test_narrow_band_closed_form_matches_rainflow_of_a_simulated_process():
    """sigma = 20 MPa, f0 = 0.1 Hz, bandwidth 0.004 Hz, 4e5 s (about 40 000 cycles), m = 3,
    log a = 12. The closed form nu0 T / a Gamma(1 + m/2) (2 sqrt(2) sigma)^m against rainflow
    of the simulated history, averaged over 3 seeds. Measured ratios 0.979-0.990. Tolerance
    5 %: the damage of about 40 000 correlated cycles (envelope correlation over about
    1/(bandwidth x period) = 25 cycles) scatters by about 2 % per seed, and rainflow of a
    process of finite bandwidth counts slightly less than the Rayleigh bound (about 1 %)."""
    ratios = []
    for seed in range(3):
        f, spectrum, x = _narrow_band_history(seed)
        moments = spectral_moments(f, spectrum)
        ranges, _, counts = rainflow(x)
        rainflow_damage = float(np.sum(counts * ranges**3) / 1e12)
        closed = narrow_band_damage(moments[0], moments[2], 400_000.0, 12.0, 3.0)
        ratios.append(rainflow_damage / closed)
    assert np.mean(ratios) == pytest.approx(1.0, abs=0.05)
    assert all(0.9 < r <= 1.02 for r in ratios)


def test_narrow_band_closed_form_by_hand():
    """sigma = 10, nu0 = 0.1 Hz, T = 1e6 s, m = 3, a = 1e12: D = 1e5 / 1e12 * Gamma(2.5)
    * (2 sqrt(2) 10)^3 = 1e-7 * 1.32934 * 22627.4 = 3.00795e-3 (hand)."""
    m0, m2 = 100.0, 100.0 * 0.1**2
    assert narrow_band_damage(m0, m2, 1e6, 12.0, 3.0) == pytest.approx(3.00795e-3, rel=1e-5)


def test_two_slope_narrow_band_reduces_to_one_slope_and_matches_integration():
    """With a knee far above every range the two-slope form is the m2 curve alone, far
    below it the m1 curve; in between it equals numerical integration of the Rayleigh range
    density against the curve (grid of 20 001 points, agreement 1e-6)."""
    m0, m2 = 400.0, 4.0
    one = narrow_band_damage(m0, m2, 1e6, 12.0, 3.0)
    low_knee = narrow_band_damage_two_slope(m0, m2, 1e6, 12.0, 3.0, 15.0, 5.0, 1e-9)
    assert low_knee == pytest.approx(one, rel=1e-9)
    curve = sn_curve("F1", "seawater_cp")
    closed = narrow_band_damage_two_slope(
        m0, m2, 1e6, curve.log_a1, curve.m1, curve.log_a2, curve.m2, curve.s_knee
    )
    numeric = rayleigh_damage({0: m0, 2: m2}, 1e6, curve.cycles)
    assert closed == pytest.approx(numeric, rel=1e-6)


def test_dirlik_tends_to_narrow_band_for_a_narrow_spectrum():
    """A Gaussian bump of relative width 0.5 % (irregularity factor 0.9999): Dirlik's
    damage equals the narrow-band closed form within 1 % (m = 3 and m = 5)."""
    f = np.linspace(0.05, 0.15, 4001)
    spectrum = np.exp(-0.5 * ((f - 0.1) / 0.0005) ** 2)
    moments = spectral_moments(f, spectrum * 400.0 / trapezoid(spectrum, f))
    assert dirlik_parameters(moments[0], moments[1], moments[2], moments[4])["gamma"] > 0.999
    for m in (3.0, 5.0):
        dirlik = dirlik_damage(moments, 1e6, lambda s, m=m: 1e12 * s**-m)
        closed = narrow_band_damage(moments[0], moments[2], 1e6, 12.0, m)
        assert dirlik == pytest.approx(closed, rel=0.01)


def test_dirlik_density_integrates_to_one_and_is_below_narrow_band_for_broad_spectra():
    """A broad two-peak spectrum: the Dirlik density integrates to 1 (within 1e-4) and its
    damage lies below the narrow-band bound (Rayleigh over-estimates broad-band damage)."""
    from riser_cli.numerics.spectral_fatigue import _range_grid, dirlik_range_pdf

    f = np.linspace(0.01, 1.0, 5001)
    spectrum = np.exp(-0.5 * ((f - 0.1) / 0.02) ** 2) + 0.5 * np.exp(-0.5 * ((f - 0.5) / 0.05) ** 2)
    moments = spectral_moments(f, spectrum)
    p = dirlik_parameters(moments[0], moments[1], moments[2], moments[4])
    grid = _range_grid(moments[0], p["Q"], p["R"])
    pdf = dirlik_range_pdf(grid, moments[0], moments[1], moments[2], moments[4])
    assert trapezoid(pdf, grid) == pytest.approx(1.0, abs=1e-4)
    dirlik = dirlik_damage(moments, 1e6, lambda s: 1e12 * s**-3.0)
    closed = narrow_band_damage(moments[0], moments[2], 1e6, 12.0, 3.0)
    assert dirlik < closed


def test_spectral_damage_on_an_sn_curve():
    """spectral_damage(narrow_band) equals the two-slope closed form with the SCF applied to
    sigma (SCF 1.3 multiplies sigma by 1.3)."""
    curve = sn_curve("E", "seawater_cp")
    f = np.linspace(0.05, 0.15, 2001)
    spectrum = np.exp(-0.5 * ((f - 0.1) / 0.002) ** 2)
    spectrum *= (30e6) ** 2 / trapezoid(spectrum, f)  # sigma = 30 MPa
    d = spectral_damage(f, spectrum, 1e6, curve, method="narrow_band", scf=1.3)
    moments = spectral_moments(f, spectrum * (1.3 / 1e6) ** 2)
    expected = narrow_band_damage_two_slope(
        moments[0], moments[2], 1e6, curve.log_a1, curve.m1, curve.log_a2, curve.m2, curve.s_knee
    )
    assert d == pytest.approx(expected, rel=1e-12)
    assert math.sqrt(moments[0]) == pytest.approx(39.0, rel=1e-3)


def test_circumferential_stress_of_biaxial_bending():
    """At 8 points, sigma = T/A + (Mx sin - My cos) r / I: with T/A = 100 MPa and
    Mx r / I = 30 MPa, My r / I = 40 MPa the extremes are 100 +- 50 MPa (resultant), reached
    between the sampled points only when the resultant direction is not sampled: here at
    theta = atan2(30, -40) = 143.13 deg, so the 8-point maximum is 100 + 50 cos(8.13 deg)."""
    area, inertia, diameter = 0.01, 1e-4, 0.5
    r = 0.25
    stress = circumferential_stress(
        100e6 * area, 30e6 * inertia / r, 40e6 * inertia / r, area, inertia, diameter, 8
    )
    assert stress.shape == (8,)
    assert stress.max() == pytest.approx(100e6 + 50e6 * math.cos(math.radians(8.1301)), rel=1e-6)
    assert stress.mean() == pytest.approx(100e6, rel=1e-12)


def test_station_damage_and_scatter_diagram():
    """Two stations, 8 points, 1000 s of a 10 s cosine: station 0 bends with 100 MPa range
    (about My), station 1 is unbent. Worst point of station 0 at theta = 0 or 180 deg, damage
    100 cycles / N(100) on the D curve with CP; station 1 none. Two sea states with
    probabilities 0.25 / 0.75, the second twice as damaging: damage per year
    = (0.25 + 1.5) x rate x seconds per year; life its inverse; utilisation DFF x 20 years x it."""
    curve = sn_curve("D", "seawater_cp")
    t = np.arange(0.0, 1000.0 + 0.125, 0.25)
    area, inertia, diameter = 0.01, 1e-4, 0.5
    moment = 50e6 * inertia / 0.25 * np.cos(2 * np.pi * t / 10.0)
    my = np.stack([moment, 0 * moment], axis=1)
    tension = np.full_like(my, 1e6)
    stress = circumferential_stress(tension, 0 * my, my, area, inertia, diameter, 8)
    result = station_damage(stress, 1000.0, curve)
    n100 = 10**11.764 / 100.0**3
    assert result.damage[0] == pytest.approx(100.0 / n100, rel=2e-3)
    assert result.damage[1] == 0.0
    assert math.degrees(result.worst_angle[0]) in (0.0, 180.0)
    rate = result.rate
    life = long_term_damage(
        [SeaStateDamage(2.0, 8.0, 0.25, rate), SeaStateDamage(4.0, 10.0, 0.75, 2 * rate)],
        design_fatigue_factor=3.0,
        design_life_years=20.0,
    )
    per_year = 1.75 * rate[0] * SECONDS_PER_YEAR
    assert life.damage_per_year[0] == pytest.approx(per_year, rel=1e-12)
    assert life.life[0] == pytest.approx(1.0 / per_year, rel=1e-12)
    assert life.utilisation[0] == pytest.approx(60.0 * per_year, rel=1e-12)
    assert np.isinf(life.life[1]) and life.governing_index == 0


def test_fatigue_from_histories_and_the_fatigue_table(minimal):
    """The hook the time-domain analysis will call: one sea state (probability 1) of 1000 s
    with a 100 MPa bending range at station 0 on the D curve with CP, SCF 1, thickness 20 mm
    (below 25 mm: no correction). Damage per year = 100 / N(100) / 1000 s x seconds per year;
    life its inverse; wrapped by assessment_from_lives and laid out by the fatigue section:
    fatigue.csv columns in 1/year and years, checks.fatigue with the governing analysis."""
    from riser_cli.case import resolve
    from riser_cli.checks.fatigue import SeaStateHistories, fatigue_from_histories
    from riser_cli.model.checks import FatigueSeaState
    from riser_cli.model.criteria import FatigueSettings
    from riser_cli.pipeline.assess_fatigue import assess_fatigue, assessment_from_lives
    from riser_cli.pipeline.fatigue import present_fatigue

    t = np.arange(0.0, 1000.0 + 0.125, 0.25)
    area, inertia, diameter = 0.01, 1e-4, 0.5
    moment = 50e6 * inertia / 0.25 * np.cos(2 * np.pi * t / 10.0)
    my = np.stack([moment, 0 * moment], axis=1)
    state = SeaStateHistories(2.0, 8.0, 1.0, np.full_like(my, 1e6), 0 * my, my, 1000.0)
    settings = FatigueSettings(sn_curve="D", design_fatigue_factor=3.0, design_life=20.0)
    life = fatigue_from_histories(settings, [state], area, inertia, diameter, 0.020)
    per_year = 100.0 / (10**11.764 / 100.0**3) / 1000.0 * SECONDS_PER_YEAR
    assert life.damage_per_year[0] == pytest.approx(per_year, rel=2e-3)
    assert math.degrees(life.worst_angle[0]) in (0.0, 180.0)
    assessment = assessment_from_lives(
        "time_domain",
        np.array([0.0, 10.0]),
        np.array([0.0, -10.0]),
        {"rainflow": life},
        settings,
        (FatigueSeaState(2.0, 8.0, 1.0),),
    )
    minimal["fatigue"] = {"sn_curve": "D", "design_fatigue_factor": 3, "design_life": 20}
    case = resolve(minimal).case
    check = assess_fatigue(case, [assessment], ["time_domain"])
    summary, section = check.summary, present_fatigue(case, check)
    table = section.tables[0]
    assert table.name == "fatigue"
    assert [c.header for c in table.columns] == [
        "arc_length_m",
        "elevation_m",
        "fatigue_damage_rate_rainflow_1_yr",
        "fatigue_life_rainflow_yr",
        "utilisation_rainflow",
        "wall_angle_rainflow_deg",
    ]
    assert summary["min_fatigue_life_yr"] == pytest.approx(1.0 / per_year, rel=2e-3)
    assert summary["governing_analysis"] == "time_domain" and summary["method"] == "rainflow"
    assert summary["pass"] is (60.0 * per_year <= 1.0)
    assert summary["rainflow"]["max_utilisation"] == pytest.approx(60.0 * per_year, rel=2e-3)
    states = section.tables[1]
    assert states.name == "fatigue_sea_states"
    assert states.column("fatigue_damage_share_rainflow_pct").values[0] == pytest.approx(1.0)
