"""Frequency-domain analysis against itself: frames, solver paths, superposition, statistics,
the pipeline, and the time-domain solver on the bundled regular case."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from riser_cli.case import load_case
from riser_cli.cli.app import app
from riser_cli.model.analyses import FrequencyDomainSettings, MeshSettings
from riser_cli.model.environment import Waves
from riser_cli.model.vessel import HarmonicComponent
from riser_cli.solvers.frequency_domain import fe as fe_module
from riser_cli.solvers.frequency_domain import solve_frequency_domain
from riser_cli.solvers.frequency_domain.response import most_probable_maximum
from tests.conftest import CASES

API = CASES / "api2j-500-20-1.yaml"
SETTINGS = FrequencyDomainSettings(mesh=MeshSettings(elements=120), methods=("fe",))


@pytest.fixture(scope="module")
def api2j():
    return load_case(API).case


def _rotated(case, degrees: float):
    """The whole case turned by ``degrees`` about z: waves, current, offset and surge."""
    r = math.radians(degrees)
    env = case.environment
    waves = dataclasses.replace(env.waves, heading=env.waves.heading + r)
    current = dataclasses.replace(env.current, heading=env.current.heading + r)
    surge = case.vessel.motion.surge
    motion = dataclasses.replace(
        case.vessel.motion,
        surge=HarmonicComponent(surge.amplitude * math.cos(r), surge.phase),
        sway=HarmonicComponent(surge.amplitude * math.sin(r), surge.phase),
    )
    vessel = dataclasses.replace(
        case.vessel, motion=motion, offset_heading=case.vessel.offset_heading + r
    )
    return dataclasses.replace(
        case, environment=dataclasses.replace(env, waves=waves, current=current), vessel=vessel
    )


def _keys(result):
    e = result.methods[0].envelope
    return np.array(
        [
            e.dynamic["bending_stress"].max(),
            e.dynamic["displacement"].max(),
            e.dynamic["angle"][0],
            e.dynamic["angle"][-1],
            e.total["bending_stress_max"].max(),
        ]
    )


def test_a_rotated_case_gives_the_same_response(api2j):
    """Waves, current, offset and surge all turned by 30 deg about the vertical: every
    amplitude and total is unchanged (1e-9): the two horizontal planes and the rotated
    solution frame are consistent."""
    base = _keys(solve_frequency_domain(api2j, SETTINGS))
    turned = solve_frequency_domain(_rotated(api2j, 30.0), SETTINGS)
    assert _keys(turned) == pytest.approx(base, rel=1e-9)
    d = turned.methods[0].displacement[:, 0]
    assert np.abs(d[:, 1]).max() == pytest.approx(
        math.tan(math.radians(30)) * np.abs(d[:, 0]).max(), rel=1e-9
    )


def test_coupled_and_decoupled_solves_agree(api2j, monkeypatch):
    """The in-line case solved with the two planes apart (half-bandwidth 3) and forced through
    the coupled banded solve (half-bandwidth 7): the same answer to 1e-9."""
    apart = solve_frequency_domain(api2j, SETTINGS).methods[0]
    monkeypatch.setattr(fe_module, "DECOUPLED", -1.0)
    monkeypatch.setattr(fe_module, "SPLIT_COUPLING", -1.0)  # not the split solve either
    together = solve_frequency_domain(api2j, SETTINGS).methods[0]
    scale = np.abs(apart.moment).max()
    assert np.abs(apart.moment - together.moment).max() <= 1e-9 * scale
    assert together.iterations == apart.iterations


def test_a_current_across_the_waves_mirrors(api2j):
    """A current at 45 deg to the waves (+45 or -45) couples the planes through the drag
    tensor (the coupled solve); the two cases mirror each other: the same in-line response and
    opposite cross-flow response (1e-9). (At 90 deg there is no coupling: by symmetry over the
    cycle the tensor stays diagonal.)"""
    out = []
    for heading in (45.0, -45.0):
        env = dataclasses.replace(
            api2j.environment,
            current=dataclasses.replace(api2j.environment.current, heading=math.radians(heading)),
        )
        out.append(
            solve_frequency_domain(dataclasses.replace(api2j, environment=env), SETTINGS).methods[0]
        )
    a, b = out[0].displacement[:, 0], out[1].displacement[:, 0]
    assert np.abs(a[:, 0] - b[:, 0]).max() <= 1e-9 * np.abs(a).max()
    assert np.abs(a[:, 1] + b[:, 1]).max() <= 1e-9 * np.abs(a).max()
    assert np.abs(a[:, 1]).max() > 1e-4 * np.abs(a[:, 0]).max()  # the drag does couple them


def test_random_sea_without_drag_is_the_sum_of_regular_responses(api2j):
    """Linear superposition: for a 12-component JONSWAP sea without drag, the bending-moment
    standard deviation at every node equals sqrt(sum a_j^2 |H_j|^2 / 2) with H_j from twelve
    separate regular-wave runs of amplitude 1 m at the component frequencies (1e-9)."""
    env = dataclasses.replace(
        api2j.environment, current=None, waves=Waves("jonswap", 6.0, 10.0, components=12, seed=3)
    )
    vessel = dataclasses.replace(api2j.vessel, motion=None)
    case = dataclasses.replace(api2j, environment=env, vessel=vessel)
    settings = dataclasses.replace(SETTINGS, drag=False)
    random = solve_frequency_domain(case, settings)
    comps = random.problem.components
    variance = np.zeros(random.problem.nodes.size)
    for w, a in zip(comps.omega, comps.amplitude, strict=True):
        regular = dataclasses.replace(env, waves=Waves("regular", 2.0, 2 * math.pi / w))
        m = solve_frequency_domain(
            dataclasses.replace(case, environment=regular), settings
        ).methods[0]
        variance += 0.5 * a**2 * np.abs(m.moment[:, 0, 0]) ** 2
    sigma = random.methods[0].envelope.dynamic["bending_moment"]
    assert sigma == pytest.approx(np.sqrt(variance), rel=1e-9, abs=1e-9 * sigma.max())


def test_response_spectrum_integrates_to_the_variance(api2j):
    """The written response spectrum times the bin widths sums to the displacement variance
    along the major axis at its station (1e-12)."""
    env = dataclasses.replace(
        api2j.environment, waves=Waves("jonswap", 6.0, 10.0, components=40, seed=5)
    )
    case = dataclasses.replace(
        api2j, environment=env, vessel=dataclasses.replace(api2j.vessel, motion=None)
    )
    result = solve_frequency_domain(case, SETTINGS)
    m = result.methods[0]
    station = int(np.argmin(np.abs(result.problem.nodes - m.spectra["stations"][0])))
    total = np.sum(m.spectra["displacement"][0] * result.problem.components.bin_width)
    assert total == pytest.approx(m.envelope.dynamic["displacement"][station] ** 2, rel=1e-12)


def test_rayleigh_most_probable_maximum():
    """standards.md 3.4: N = 1000 cycles give a most probable maximum amplitude of
    sigma sqrt(2 ln 1000) = 3.717 sigma, i.e. Hmax / Hs = sqrt(ln(1000) / 2) = 1.8585 (H = 2 a,
    Hs = 4 sigma; standards.md rounds it to 1.859); a 3 h storm at Tz = 10 s (N = 1080) gives
    1.869."""
    m0, m2 = np.array([1.0]), np.array([(2 * math.pi / 10.0) ** 2])
    mpm, tz = most_probable_maximum(np.sqrt(m0), m0, m2, 10000.0)
    assert tz[0] == pytest.approx(10.0)
    assert 2 * mpm[0] / 4 == pytest.approx(math.sqrt(math.log(1000) / 2), rel=1e-12)
    assert 2 * mpm[0] / 4 == pytest.approx(1.859, abs=1e-3)  # standards.md, three digits
    mpm, _ = most_probable_maximum(np.sqrt(m0), m0, m2, 10800.0)
    assert 2 * mpm[0] / 4 == pytest.approx(1.869, abs=1e-3)


def test_non_convergence_is_an_input_error_not_a_traceback(tmp_path):
    """One iteration cannot converge the drag: `riser run` exits 2 with the solver's message,
    the file name, the YAML path and a hint."""
    doc = yaml.safe_load(API.read_text())
    doc["analyses"]["frequency_domain"] = {"max_iterations": 1, "elements": 50}
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(doc))
    result = CliRunner().invoke(app, ["run", str(path), "--out", str(tmp_path / "out")])
    assert result.exit_code == 2, result.output
    assert "did not converge in 1 iterations" in result.output
    assert "analyses.frequency_domain" in result.output and str(path) in result.output
    assert "Traceback" not in result.output


def test_fe_matches_time_domain_steady_state():
    """Issue 6 hook: the bundled regular case (api2j-500-20-1: 20 ft, 9 s wave, current,
    15 ft offset, surge 2 ft at 9 s) in the time domain; over the steady cycles after the ramp
    the maximum bending stress amplitude (half the range of the signed moment times D_o / 2I)
    is within 10 % of fe's, and so is the displacement amplitude envelope along the riser (of
    its maximum). Tolerance: the drag linearisation of fe (see
    tests/consistency/test_time_domain_vs_frequency_domain.py). Measured (60 elements): maximum
    bending stress amplitude 16.52 against 16.15 MPa (2.3 %), displacement 1.4 % of the maximum."""
    from tests.consistency.test_time_domain_vs_frequency_domain import api2j, steady_amplitudes

    fd, td, disp, moment = steady_amplitudes(api2j(), 9.0, ramp=40.0)
    m = fd.methods[0]
    fd_disp = np.abs(m.displacement[:, 0, 0])
    assert np.max(np.abs(disp - fd_disp)) <= 0.10 * fd_disp.max()
    stress = (moment * fd.stress_factor).max()
    assert stress == pytest.approx(m.envelope.dynamic["bending_stress"].max(), rel=0.10)


def _pitching_case(tmp_path, connection: dict):
    """The API 2J riser under a vessel that only pitches (1 deg/m at 10 s) in a 2 m wave."""
    doc = yaml.safe_load(API.read_text())
    doc["environment"].pop("current")
    doc["environment"]["waves"] = {"type": "regular", "height": 2.0, "period": 10.0}
    doc["vessel"] = {
        "motion": {
            "type": "rao",
            "hang_off": [0.0, 0.0, 0.0],
            "raos": {
                "headings": [{"heading": 0, "periods": [5, 20], "pitch": {"amplitude": [1.0, 1.0]}}]
            },
        }
    }
    doc["riser"]["top"] = {"elevation": 0.0, **connection}
    doc["analyses"] = {"frequency_domain": {"elements": 100}}
    path = tmp_path / f"pitch-{connection['connection']}.yaml"
    path.write_text(yaml.safe_dump(doc))
    return load_case(path).case


def test_flex_joint_spans_pinned_to_fixed_under_vessel_pitch(tmp_path):
    """Pitch about the hang-off point moves nothing but turns the vessel's vertical by
    -pitch: a fixed top follows it (top slope amplitude = 1 deg/m x 1 m = 1 deg exactly), a
    flex joint of 1e12 N m/rad matches the fixed top within 1e-4, one of zero stiffness matches
    the pinned top within 1e-9, and the pinned top's response comes from the waves alone."""
    settings = dataclasses.replace(SETTINGS, mesh=MeshSettings(elements=100))
    fixed = solve_frequency_domain(
        _pitching_case(tmp_path, {"connection": "fixed"}), settings
    ).methods[0]
    assert abs(fixed.slope[0, 0, 0]) == pytest.approx(math.radians(1.0), rel=1e-12)
    assert np.abs(fixed.displacement[0, 0]).max() == 0.0
    stiff = solve_frequency_domain(
        _pitching_case(tmp_path, {"connection": "flex_joint", "rotational_stiffness": 1e12}),
        settings,
    ).methods[0]
    assert _keys_of(stiff) == pytest.approx(_keys_of(fixed), rel=1e-4)
    soft = solve_frequency_domain(
        _pitching_case(tmp_path, {"connection": "flex_joint", "rotational_stiffness": 0.0}),
        settings,
    ).methods[0]
    pinned = solve_frequency_domain(
        _pitching_case(tmp_path, {"connection": "pinned"}), settings
    ).methods[0]
    assert _keys_of(soft) == pytest.approx(_keys_of(pinned), rel=1e-9)
    assert _keys_of(fixed)[0] > 2 * _keys_of(pinned)[0]  # the imposed rotation bends the top


def _keys_of(method):
    e = method.envelope
    return np.array(
        [e.dynamic["bending_stress"].max(), e.dynamic["displacement"].max(), e.dynamic["angle"][-1]]
    )


# ------------------------------------------------------------ the faster paths (issue 9)

RISK = CASES / "mining-riser-5000m-risk.yaml"


@pytest.fixture(scope="module")
def risk_sea():
    """The Monte Carlo mining case in an oblique sea: its vessel's RAOs move the top in two
    directions (table interpolation between headings), so the drag couples the planes weakly."""
    case = load_case(RISK).case
    env = case.environment
    heading = math.radians(40.0)
    waves = dataclasses.replace(env.waves, height=7.0, period=11.0, heading=heading)
    current = dataclasses.replace(env.current, heading=heading)
    return dataclasses.replace(
        case, environment=dataclasses.replace(env, waves=waves, current=current)
    )


def test_split_solve_agrees_with_the_coupled_solve(risk_sea, monkeypatch):
    """Weak coupling (|g12| / sqrt(g11 g22) below SPLIT_COUPLING): the planes solved apart with
    the off-diagonal drag lagged by one iteration converge to the coupled solution. With the
    drag tolerance 1e-6 the totals agree to 1e-5 relative (the lag and the drag iteration stop
    together; measured 1.2e-7 on the moment, 2e-9 on the angle) and at least one split solve
    ran."""
    settings = dataclasses.replace(risk_sea.analyses.get("frequency_domain"), tolerance=1e-6)
    split = solve_frequency_domain(risk_sea, settings)
    monkeypatch.setattr(fe_module, "SPLIT_COUPLING", -1.0)
    coupled = solve_frequency_domain(risk_sea, settings)
    for key in ("bending_moment_max", "angle_max", "displacement_max"):
        a = split.methods[0].envelope.total[key]
        b = coupled.methods[0].envelope.total[key]
        assert np.abs(a - b).max() <= 1e-5 * np.abs(b).max(), key


def test_split_solve_is_used_in_the_monte_carlo_sea(risk_sea):
    """The oblique sea of the risk case goes through the split path, not the coupled one."""
    from riser_cli.solvers.frequency_domain.linearisation import iterate
    from riser_cli.solvers.frequency_domain.problem import build_problem

    settings = risk_sea.analyses.get("frequency_domain")
    problem, _ = build_problem(risk_sea, settings)
    solver = fe_module.FeSolver(problem)
    iterate(problem, solver, "equivalent", 100, settings.tolerance, settings.relaxation)
    assert solver.split_solves > 0 and solver.coupled_solves == 0


def test_stacked_components_match_one_solve_per_component(api2j, monkeypatch):
    """All components in one block-diagonal banded LU against one LU per component (chunks of
    one component): the same answer bit for bit (the arithmetic of each block is unchanged)."""
    case = dataclasses.replace(
        api2j,
        environment=dataclasses.replace(
            api2j.environment, waves=Waves("jonswap", 6.0, 10.0, components=20, seed=3)
        ),
        vessel=dataclasses.replace(api2j.vessel, motion=None),
    )
    together = solve_frequency_domain(case, SETTINGS).methods[0]
    monkeypatch.setattr(fe_module, "CHUNK_BYTES", 1.0)
    apart = solve_frequency_domain(case, SETTINGS).methods[0]
    assert np.array_equal(together.moment, apart.moment)


def test_summary_only_run_gives_the_same_summary():
    """The batch path (assessed, not laid out: no tables, figures or report) gives the summary
    and the design-check envelope of the full run of the pipeline, and a summary-only run of
    the case the same design-check verdicts as the full run."""
    from riser_cli.pipeline import run_loaded
    from riser_cli.pipeline.run import run_analysis

    loaded = load_case(RISK)
    full = run_loaded(loaded, ["frequency_domain"])
    shown = full.output("frequency_domain")
    short = run_analysis(loaded.case, "frequency_domain", present=False)
    assert short.summary == shown.summary
    assert not short.tables and not short.figures and not short.report
    assert shown.tables and shown.figures and shown.report
    (alone,), (within,) = short.envelopes, shown.envelopes
    np.testing.assert_array_equal(alone.von_mises_max, within.von_mises_max)
    np.testing.assert_array_equal(alone.effective_tension_min, within.effective_tension_min)
    batch = run_loaded(loaded, ["frequency_domain"], summary_only=True)
    assert batch.checks == full.checks
    assert not batch.output("frequency_domain").tables


def test_envelope_feeds_the_design_checks():
    """The analysis hands its totals to the checks: the API RP 2RD von Mises check of the risk
    case is governed by the frequency domain, and its von Mises maximum equals the summary's
    max_von_mises_stress_MPa; max_bending_moment_kNm is the largest total moment."""
    from riser_cli.pipeline import run_loaded

    results = run_loaded(load_case(RISK), ["frequency_domain"])
    summary = results.output("frequency_domain").summary
    check = results.checks["api_rp_2rd"]
    assert check["governing_analysis"] == "frequency_domain"
    assert math.isclose(
        check["max_utilisation"] * check["allowable_stress_MPa"],
        summary["max_von_mises_stress_MPa"],
        rel_tol=1e-12,
    )
    assert summary["max_bending_moment_kNm"] >= summary["max_bending_moment_amplitude_kNm"]


def test_top_joint_angle_is_relative_to_the_vessel(api2j):
    """A fixed top follows the vessel's pitch: the riser's slope at the top equals the vessel
    vertical's (-pitch), so the angle across the connection is zero while the riser's own
    inclination amplitude is the pitch amplitude (regular wave, no offset, no current)."""
    from riser_cli.model.vessel import RaoMotion, RaoTable

    pitch = math.radians(2.0)  # rad per m of wave amplitude
    amplitudes = np.zeros((1, 2, 6))
    amplitudes[0, :, 4] = pitch
    table = RaoTable(np.zeros(1), np.array([5.0, 20.0]), amplitudes, np.zeros((1, 2, 6)))
    riser = dataclasses.replace(
        api2j.riser, top=dataclasses.replace(api2j.riser.top, connection="fixed")
    )
    case = dataclasses.replace(
        api2j,
        riser=riser,
        vessel=dataclasses.replace(
            api2j.vessel, offset=0.0, motion=RaoMotion(raos=table, hang_off=(0.0, 0.0, 0.0))
        ),
        environment=dataclasses.replace(
            api2j.environment, current=None, waves=Waves("regular", 2.0, 9.0)
        ),
    )
    m = solve_frequency_domain(case, SETTINGS).methods[0]
    assert m.joint_angles["top_max"] <= 1e-9 * pitch
    assert math.isclose(m.envelope.extreme["angle"][0], pitch * 1.0, rel_tol=1e-9)
