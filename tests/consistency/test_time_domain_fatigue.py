"""Rainflow fatigue of the time domain against closed forms and the frequency domain.

The API 2J riser (60 elements, as in ``test_time_domain_vs_frequency_domain``):

- harmonic surge, drag off: the stress at every point around the wall is a sine, so the
  rainflow damage of the time domain is one cycle of the range ``2 SCF sigma_a`` per period on
  the S-N curve; ``sigma_a`` taken from the frequency domain's amplitude (an independent
  solver). Tolerance 3 %: the amplitudes of the two solvers agree within 0.4 % (that test's
  figure), i.e. 1.2 % in damage for m = 3 (5 below the knee: 2 %), and rainflow counts the
  whole cycles of a window of 40 periods (a half cycle at its ends: 1.3 %);
- the same, with the histories sampled T/40 instead of T/100: a sine sampled 40 times a cycle
  keeps its range within cos(pi / 40) = 0.3 % (the default sampling of fatigue runs), so the
  damage within 2 % of the finely sampled one (convergence in the sampling);
- a small JONSWAP sea (Hs 1 m) on the case's current: with the current well above the wave
  velocities the drag (U + u)|U + u| is nearly linear in u, so the response is close to
  Gaussian and the linearised frequency domain holds; the time domain's rainflow damage over
  a 30-minute record against the frequency domain's Dirlik damage of the same sea (the same
  components). Tolerance 30 %: the stresses are below the knee of the D curve (m = 5), so the
  2 % to 3 % between the two solvers' standard deviations is 10 % to 16 % in damage; Dirlik's
  fit to rainflow is within a few per cent for such spectra; a record of about 250 cycles
  scatters its damage by some 10 %. In larger seas without current the time domain's stress
  grows heavy-tailed (kurtosis 5 to 8 near the top at Hs 6 m) and gains drag harmonics, and
  its rainflow damage rises to 2 to 4 times the frequency domain's (docs/checks.md): that
  is what the time domain is for, not a tolerance;
- the pipeline: a scatter diagram gives one simulation per cell weighted by its probability,
  the case's own run is reused for a cell equal to its sea state when it recorded every node,
  and the run's fatigue section compares the time and frequency domains.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
import yaml

from riser_cli.case import load_case_text, resolve
from riser_cli.checks.envelope import governing_elements
from riser_cli.checks.fatigue import SECONDS_PER_YEAR
from riser_cli.checks.sn_curves import sn_curve
from riser_cli.model.analyses import FrequencyDomainSettings, MeshSettings, TimeDomainSettings
from riser_cli.pipeline import run_loaded
from riser_cli.pipeline.assess_fatigue import frequency_domain_fatigue, time_domain_fatigue
from riser_cli.solvers.frequency_domain import solve_frequency_domain
from riser_cli.solvers.time_domain import solve_time_domain
from tests.conftest import CASES

ELEMENTS = 60
FATIGUE = {
    "sn_curve": "D",
    "environment": "air",
    "scf": 1.3,
    "design_life": 20,
    "design_fatigue_factor": 1,
}


def _api2j(waves=None, fatigue=None, motion=True, period=12.0):
    doc = yaml.safe_load((CASES / "api2j-500-20-1.yaml").read_text())
    doc["environment"].pop("current")
    doc["riser"]["sections"][0]["drag_coefficient"] = 0.0
    if waves is None:
        doc["environment"].pop("waves", None)
    else:
        doc["environment"]["waves"] = waves
    if motion:
        doc["vessel"]["motion"]["period"] = period
    else:
        doc["vessel"].pop("motion")
    doc["fatigue"] = dict(FATIGUE if fatigue is None else fatigue)
    return resolve(doc).case


def _section(line):
    el = governing_elements(line)
    return line.outer_diameter[el], line.second_moment[el]


def _harmonic_damage(history_interval):
    period = 12.0
    case = _api2j()
    mesh = MeshSettings(elements=ELEMENTS)
    settings = TimeDomainSettings(
        mesh=mesh,
        time_step=period / 100,
        ramp_duration=200.0,
        duration=200.0 + 40 * period,
        spectral_radius=1.0,
        history_interval=history_interval,
    )
    td = solve_time_domain(case, settings)
    assessment, _ = time_domain_fatigue(case, settings, td)
    fd = solve_frequency_domain(case, FrequencyDomainSettings(mesh=mesh))
    return case, assessment, fd


def test_harmonic_motion_damage_is_the_sn_curve_at_the_frequency_domain_amplitude():
    """Surge 2 ft at 12 s, drag off: damage per year at every station within 3 % (module
    docstring) of ``(year / T) / N(2 SCF sigma_a)``, sigma_a = |M| D_o / (2 I) of fe (no
    dynamic tension: the tensioner is constant-tension and the bottom held). Measured: the
    governing station's damage 0.7 % above the closed form, every station within 0.7 %."""
    case, assessment, fd = _harmonic_damage(12.0 / 100)
    rainflow = assessment.method("rainflow")
    d_o, inertia = _section(fd.problem.line)
    amplitude = np.abs(fd.methods[0].moment[:, 0, 0]) * d_o / (2 * inertia)  # [Pa]
    curve = sn_curve("D", "air")
    closed = np.array([curve.damage(2 * 1.3 * a / 1e6, 1.0) for a in amplitude])
    closed *= SECONDS_PER_YEAR / 12.0
    per_year = rainflow.damage_rate * SECONDS_PER_YEAR
    significant = closed > 1e-3 * closed.max()  # leave the nodes of near-zero moment out
    assert significant.sum() > ELEMENTS // 2
    np.testing.assert_allclose(per_year[significant], closed[significant], rtol=0.03)
    i = int(np.argmax(closed))
    assert int(np.argmax(per_year)) == i
    assert rainflow.life[i] / SECONDS_PER_YEAR == pytest.approx(1.0 / closed[i], rel=0.03)
    # the worst point around the wall lies in the plane of the surge (0 or 180 degrees)
    assert math.isclose(abs(math.cos(rainflow.worst_angle[i])), 1.0, abs_tol=1e-9)


def test_fatigue_damage_converges_with_the_history_sampling():
    """T/40 against T/100 sampling of the same harmonic response: the governing damage within
    2 % (module docstring; measured 0.7 % lower)."""
    _, fine, _ = _harmonic_damage(12.0 / 100)
    _, coarse, _ = _harmonic_damage(12.0 / 40)
    a = fine.method("rainflow").damage_rate.max()
    b = coarse.method("rainflow").damage_rate.max()
    assert b == pytest.approx(a, rel=0.02)
    assert b <= a * (1 + 1e-9)  # coarser sampling can only miss peaks


def test_near_linear_random_sea_rainflow_agrees_with_frequency_domain_dirlik():
    """JONSWAP Hs 1 m, Tp 10 s (100 components, seed 4) on the case's current and offset, no
    vessel motion: the time domain's rainflow damage at the governing station over 30 minutes
    within 30 % of the frequency domain's Dirlik damage there (module docstring), the stress
    standard deviations within 5 %. Measured: rainflow / Dirlik 1.12 (seed 1: 1.06), standard
    deviations 0.7 % apart (seed 1: 2.9 %)."""
    doc = yaml.safe_load((CASES / "api2j-500-20-1.yaml").read_text())
    doc["environment"]["waves"] = {
        "type": "jonswap",
        "height": 1.0,
        "period": 10.0,
        "components": 100,
        "seed": 4,
    }
    doc["vessel"].pop("motion")
    doc["fatigue"] = dict(FATIGUE)
    case = resolve(doc).case
    mesh = MeshSettings(elements=ELEMENTS)
    fd_settings = FrequencyDomainSettings(mesh=mesh)
    fd = solve_frequency_domain(case, fd_settings)
    spectral, _ = frequency_domain_fatigue(case, fd_settings, fd)
    settings = TimeDomainSettings(mesh=mesh, time_step=0.1, duration=1820.0)
    td = solve_time_domain(case, settings)
    timed, _ = time_domain_fatigue(case, settings, td)
    dirlik = spectral.method("dirlik").damage_rate
    counted = timed.method("rainflow").damage_rate
    i = int(np.argmax(dirlik))
    assert abs(int(np.argmax(counted)) - i) <= 1
    assert counted[i] / dirlik[i] == pytest.approx(1.0, abs=0.30)
    (fd_state,), (td_state,) = spectral.sea_states, timed.sea_states
    assert td_state.stress_std[i] == pytest.approx(fd_state.stress_std[i], rel=0.05)
    assert td_state.zero_crossing_period[i] == pytest.approx(
        fd_state.zero_crossing_period[i], rel=0.15
    )


def test_scatter_diagram_runs_one_simulation_per_cell_weighted_by_probability():
    """Two cells (Hs 2 m and 4 m, Tp 10 s, 0.7 / 0.3; the first the case's own sea): the
    long-term damage is the probability-weighted sum of the two cells' damages, cell by cell
    as `fatigue_sea_states.csv` shows them, and with the drag off the 4 m cell's damage over
    the 2 m cell's is about 2^3 (one slope, m = 3, above the knee) to 2^5; the case's own run
    is reused when it recorded every node (the same answer as re-simulating it)."""
    waves = {"type": "jonswap", "height": 2.0, "period": 10.0, "components": 60, "seed": 2}
    fatigue = dict(FATIGUE, scatter_diagram=[[2.0, 10.0, 0.7], [4.0, 10.0, 0.3]])
    case = _api2j(waves=waves, fatigue=fatigue, motion=False)
    mesh = MeshSettings(elements=30)
    settings = TimeDomainSettings(mesh=mesh, time_step=0.1, duration=620.0)
    td = solve_time_domain(case, settings)
    assessment, _ = time_domain_fatigue(case, settings, td)
    m = assessment.method("rainflow")
    cells = m.sea_state_damage_rate  # p_i D_i at the worst point
    i = int(np.argmax(m.damage_rate))
    assert cells.shape == (2, m.damage_rate.size)
    np.testing.assert_allclose(cells.sum(axis=0), m.damage_rate, rtol=1e-12)
    ratio = (cells[1, i] / 0.3) / (cells[0, i] / 0.7)
    assert 2**3 * 0.8 < ratio < 2**5 * 1.2
    # the case's own run, recorded at every node, stands for the first cell
    every = replace(settings, history_every_station=True)
    reused, _ = time_domain_fatigue(case, every, solve_time_domain(case, every))
    np.testing.assert_allclose(reused.method("rainflow").damage_rate, m.damage_rate, rtol=1e-9)


def test_run_fatigue_section_compares_time_and_frequency_domain():
    """`riser run` on a case with both analyses and `fatigue:`: `checks.fatigue` names the
    governing analysis (the shorter life) and lists each analysis's methods; the time domain
    writes its own fatigue tables. Measured (Hs 4 m, Tp 9 s, the case's current): the time
    domain governs, 325 against 426 years (Dirlik)."""
    doc = yaml.safe_load((CASES / "api2j-500-20-1.yaml").read_text())
    doc["environment"]["waves"] = {
        "type": "jonswap",
        "height": 4.0,
        "period": 9.0,
        "components": 60,
        "seed": 3,
    }
    doc["vessel"].pop("motion")
    doc["fatigue"] = dict(FATIGUE)
    doc["analyses"] = {
        "frequency_domain": {"elements": 30},
        "time_domain": {"elements": 30, "duration": 620, "time_step": 0.1},
    }
    loaded = load_case_text(yaml.safe_dump(doc), "case.yaml")
    results = run_loaded(loaded)
    entry = results.checks["fatigue"]
    lives = {
        "frequency_domain": entry["frequency_domain"]["dirlik"]["min_fatigue_life_yr"],
        "time_domain": entry["time_domain"]["rainflow"]["min_fatigue_life_yr"],
    }
    assert entry["governing_analysis"] == min(lives, key=lives.get)
    assert entry["min_fatigue_life_yr"] == pytest.approx(min(lives.values()), rel=1e-12)
    td_output = next(o for o in results.outputs if o.name == "time_domain")
    assert td_output.fatigue and td_output.fatigue[0].analysis == "time_domain"
    # drag on, a moderate sea on the current: the two lives within a factor of 3 (the time
    # domain's drag harmonics and heavier tails shorten its life, module docstring)
    assert 1 / 3 < lives["time_domain"] / lives["frequency_domain"] < 3
