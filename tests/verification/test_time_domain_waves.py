"""Waves and vessel motion in the time domain: the same sea as the frequency domain.

The time domain takes the wave components of the shared environment layer
(``physics.sea_state``), the Airy kinematics of ``numerics.waves`` and the vessel's RAO motion
of ``physics.vessel_motion``; here its step-by-step values are checked against the complex
amplitudes the frequency domain builds from the same case (same seed, same sea), and the RAO
heave against the tension laws it drives. Each test states its tolerance and why.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from riser_cli.case import resolve
from riser_cli.model.analyses import FrequencyDomainSettings, MeshSettings, TimeDomainSettings
from riser_cli.numerics.waves import harmonic_sum
from riser_cli.physics.dynamic_model import WaveKinematics, WaveTopMotion, mass_below
from riser_cli.physics.mesh import build_mesh
from riser_cli.physics.properties import discretise
from riser_cli.physics.sea_state import wave_components
from riser_cli.physics.vessel_motion import top_motion
from riser_cli.solvers.frequency_domain import solve_frequency_domain
from riser_cli.solvers.time_domain import solve_time_domain

RAOS = {
    "headings": [
        {
            "heading": 0,
            "periods": [4, 8, 12, 16, 20],
            "surge": {"amplitude": [0.05, 0.3, 0.7, 0.9, 1.0], "phase": [90, 90, 90, 90, 90]},
            "heave": {"amplitude": [0.02, 0.2, 0.6, 0.9, 1.0], "phase": [10, 10, 5, 0, 0]},
            "pitch": {"amplitude": [0.0, 0.2, 0.4, 0.3, 0.1]},
        }
    ]
}


def _case(bottom="pinned", tensioner=None, seed=3):
    doc = {
        "name": "waves",
        "environment": {
            "water_depth": 300.0,
            "water_density": 1025.0,
            "waves": {
                "type": "jonswap",
                "height": 4.0,
                "period": 9.0,
                "components": 60,
                "seed": seed,
            },
        },
        "vessel": {"motion": {"type": "rao", "hang_off": [3.0, 1.0, 10.0], "raos": RAOS}},
        "riser": {
            "top_tension": 1.5e6,
            "top": {"connection": "pinned", "elevation": 5.0},
            "bottom": {"connection": bottom},
            "contents_density": 1025.0,
            "sections": [
                {
                    "length": 305.0 if bottom != "free" else 250.0,
                    "outer_diameter": 0.5,
                    "inner_diameter": 0.45,
                    "youngs_modulus": 2.07e11,
                    "mass_per_length": 300.0,
                    "drag_coefficient": 1.0,
                    "added_mass_coefficient": 1.0,
                }
            ],
        },
    }
    if bottom == "free":
        doc["riser"].pop("top_tension")
        doc["riser"]["bottom_mass"] = 8000.0
        doc["riser"]["bottom_mass_volume"] = 1.0
    if tensioner:
        doc["vessel"]["tensioner"] = tensioner
    return resolve(doc).case


def test_wave_kinematics_and_top_motion_are_the_frequency_domains_sea():
    """Same seed, same sea: the time domain's fluid velocity and acceleration at the nodes and
    its top motion at five times equal ``Re[Z exp(i w t)]`` of the complex amplitudes the
    frequency domain builds from the same case (its DynamicProblem), to 1e-9 of their
    amplitude sums (round-off of the block recurrence); the kinematics cover the nodes down to
    where they fall below 1e-4 of the surface value and no further."""
    case = _case()
    fd = solve_frequency_domain(case, FrequencyDomainSettings(mesh=MeshSettings(elements=61)))
    problem = fd.problem
    comps = wave_components(case.environment.waves, case.environment)
    np.testing.assert_array_equal(comps.phase, problem.components.phase)
    line = discretise(
        case.riser, case.environment, build_mesh(case.riser, MeshSettings(elements=61))
    )
    kin = WaveKinematics(
        comps, case.environment.water_depth, line.elevation, (3.0, 1.0), time_step=0.05
    )
    top = WaveTopMotion(top_motion(case.vessel, comps, comps.omega), comps.omega, time_step=0.05)
    nodes = kin.nodes
    assert 0 < nodes.size < line.mesh.nodes.size
    omega = problem.omega
    vel = problem.fluid_velocity[nodes]  # (m, k, 2)
    acc = problem.fluid_acceleration[nodes]
    for t in (0.0, 12.35, 300.0, 1234.5, 4000.05):
        v, a = kin(t)
        ref_v = harmonic_sum(vel.transpose(0, 2, 1), omega, [t])[..., 0]
        ref_a = harmonic_sum(acc.transpose(0, 2, 1), omega, [t])[..., 0]
        np.testing.assert_allclose(v, ref_v, atol=1e-9 * np.abs(vel).sum(axis=1).max())
        np.testing.assert_allclose(a, ref_a, atol=1e-9 * np.abs(acc).sum(axis=1).max())
        d, dv, da = top(t)
        x = problem.top.translation  # (k, 3)
        np.testing.assert_allclose(
            d, harmonic_sum(x.T, omega, [t])[:, 0], atol=1e-9 * np.abs(x).sum()
        )
        np.testing.assert_allclose(
            dv,
            harmonic_sum((1j * omega * x.T), omega, [t])[:, 0],
            atol=1e-9 * np.abs(omega[:, None] * x).sum(),
        )
        np.testing.assert_allclose(
            da,
            harmonic_sum((-(omega**2) * x.T), omega, [t])[:, 0],
            atol=1e-9 * np.abs(omega[:, None] ** 2 * x).sum(),
        )
    # below the covered nodes the bound of the kinematics is under the tolerance
    below = problem.fluid_velocity[nodes[-1] + 1 :]
    assert (
        np.abs(below).sum(axis=(1, 2)).max()
        <= 1e-4 * np.abs(problem.fluid_velocity).sum(axis=(1, 2)).max()
    )


def _heave(case, times):
    comps = wave_components(case.environment.waves, case.environment)
    z = top_motion(case.vessel, comps, comps.omega).translation[:, 2]
    w = comps.omega
    return harmonic_sum(z[None], w, times)[0], harmonic_sum((-(w**2) * z)[None], w, times)[0]


def test_rao_heave_drives_the_compensator_tension():
    """A riser held at the sea bed with a linear tensioner in a random sea: the top tension is
    ``top_tension + f k z(t)`` with z the RAO heave of the hang-off point (vessel heave plus
    roll y - pitch x), after the ramp, to 1e-9 of the top tension (quasi-static by
    construction; z evaluated independently by the direct sum)."""
    k, f = 2.0e5, 0.8
    case = _case(tensioner={"type": "linear", "stiffness": k, "compensator_factor": f})
    settings = TimeDomainSettings(
        mesh=MeshSettings(elements=30), time_step=0.1, duration=120.0, ramp_duration=20.0
    )
    result = solve_time_domain(case, settings)
    t = result.history_times
    after = t >= 20.0
    z, _ = _heave(case, t[after])
    assert np.abs(z).max() > 0.3  # the vessel does heave
    top = result.histories["effective_tension"][after, 0]
    np.testing.assert_allclose(top, 1.5e6 + f * k * z, atol=1e-9 * 1.5e6)
    assert not [w for w in result.warnings if w.code == "time-domain-waves-not-applied"]


def test_rao_heave_acceleration_drives_the_hanging_string():
    """A hanging riser (free bottom with a buffer) in a random sea: the top tension changes by
    the heave acceleration of the hang-off point times the mass hanging below
    (``physics.dynamic_model.mass_below``), after the ramp, to 1e-9 of the static top tension."""
    case = _case(bottom="free")
    settings = TimeDomainSettings(
        mesh=MeshSettings(elements=25), time_step=0.1, duration=100.0, ramp_duration=20.0
    )
    result = solve_time_domain(case, settings)
    t = result.history_times
    after = t >= 20.0
    _, acc = _heave(case, t[after])
    below = mass_below(case.riser, case.environment, result.line)[0]
    static = result.line.effective_tension[0]
    top = result.histories["effective_tension"][after, 0]
    np.testing.assert_allclose(top, static + below * acc, atol=1e-9 * static)
    assert result.integration.parametric_treatment == "refactorise"


def test_waves_without_vessel_motion_move_the_riser_and_keep_the_matrix():
    """Waves alone on a hanging riser (no vessel motion, as in the mining case): the riser
    moves, the tension stays constant in time and the effective matrix is factorised once
    (no heave, so nothing to refactorise)."""
    case = _case(bottom="free")
    import dataclasses

    case = dataclasses.replace(case, vessel=dataclasses.replace(case.vessel, motion=None))
    result = solve_time_domain(
        case,
        TimeDomainSettings(
            mesh=MeshSettings(elements=25), time_step=0.1, duration=60.0, ramp_duration=20.0
        ),
    )
    assert result.integration.factorisations == 1
    assert result.envelopes["displacement_x"].std[1] > 1e-3
    tension = result.envelopes["effective_tension"]
    np.testing.assert_allclose(
        tension.maximum, tension.minimum, rtol=0, atol=1e-9 * tension.maximum.max()
    )
    assert math.isclose(result.statistics_start, 20.0)


def test_convergence_study_in_waves():
    """Wang et al. (2025) Tables 5-6 on a case with waves: the bundled API 2J case (regular
    20 ft, 9 s wave, current, surge) run with the time step and then the element length
    halved. From 40 elements and T / 50 every key maximum changes by less than 0.5 % (measured:
    bending stress 0.19 % for the step, 0.16 % for the mesh; von Mises 0.45 % for the mesh),
    and from 80 elements and T / 100 by less than 0.1 % (measured 0.009 % and 0.02 %; von
    Mises 0.09 %): the changes fall as the base is refined, as they must for a converging
    scheme (second order in time, the elements' h^2 in the moment at least)."""
    import yaml

    from riser_cli.solvers.time_domain import convergence_study
    from tests.conftest import CASES

    case = resolve(yaml.safe_load((CASES / "api2j-500-20-1.yaml").read_text())).case
    worst = []
    for elements, dt in ((40, 0.18), (80, 0.09)):
        settings = TimeDomainSettings(
            mesh=MeshSettings(elements=elements), time_step=dt, duration=162.0, ramp_duration=36.0
        )
        study = convergence_study(case, settings, solve_time_domain(case, settings))
        assert [r.label for r in study.runs] == [
            "base",
            "time step halved",
            "element length halved",
        ]
        assert (
            study.runs[1].time_step == dt / 2
            and study.runs[2].element_length < study.runs[0].element_length
        )
        changes = study.changes()[1:]
        worst.append(max(max(c.values()) for c in changes))
        bending = [c["max_bending_stress"] for c in changes]
        if elements == 40:
            coarse = bending
    assert worst[0] < 5e-3 and worst[1] < 1e-3
    assert all(fine < coarse_ for fine, coarse_ in zip(bending, coarse, strict=True))


def _pitching(connection: dict):
    """The API 2J riser under a vessel that only pitches (1 deg/m at 10 s) in a 2 m, 10 s wave
    (tests/consistency/test_frequency_domain.py uses the same case)."""
    import yaml

    from tests.conftest import CASES

    doc = yaml.safe_load((CASES / "api2j-500-20-1.yaml").read_text())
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
    doc["analyses"] = {"time_domain": {}}
    return resolve(doc).case


def _pitch_run(connection: dict, elements=60):
    settings = TimeDomainSettings(
        mesh=MeshSettings(elements=elements),
        time_step=0.1,
        duration=120.0,
        ramp_duration=40.0,
        history_every_station=True,
    )
    return solve_time_domain(_pitching(connection), settings)


def test_vessel_pitch_turns_a_fixed_top_and_springs_a_flex_joint():
    """Pitch about the hang-off point moves nothing but turns the vessel's vertical by -pitch:
    a fixed top follows it (top slope amplitude 1 deg/m x 1 m = 1 deg, to the sampling of the
    peak at T / 100, 5e-4), a flex joint of 1e12 N m/rad matches the fixed top (1e-3 on the
    largest bending stress: the spring is finite; measured 7e-6), one of zero stiffness the
    pinned top (1e-9), and the angle across the stiff joint stays near zero (measured 1.5e-7
    rad) while the design envelope of the soft one takes the angle across it."""
    from riser_cli.pipeline.analyses.time_domain import design_envelope

    fixed = _pitch_run({"connection": "fixed"})
    window = fixed.history_times >= fixed.statistics_start
    top_slope = fixed.histories["angle"][window, 0]
    assert top_slope.max() == pytest.approx(math.radians(1.0), rel=5e-4)
    assert not [w for w in fixed.warnings if w.code == "time-domain-vessel-rotation"]
    stiff = _pitch_run({"connection": "flex_joint", "rotational_stiffness": 1e12})
    assert stiff.key_maxima()["max_bending_stress"] == pytest.approx(
        fixed.key_maxima()["max_bending_stress"], rel=1e-3
    )
    assert stiff.top_joint_angle[1] < 1e-3 * math.radians(1.0)
    soft = _pitch_run({"connection": "flex_joint", "rotational_stiffness": 0.0})
    pinned = _pitch_run({"connection": "pinned"})
    assert soft.key_maxima()["max_bending_stress"] == pytest.approx(
        pinned.key_maxima()["max_bending_stress"], rel=1e-9
    )
    case = _pitching({"connection": "flex_joint", "rotational_stiffness": 0.0})
    env = design_envelope(case, soft)
    # across the soft joint: the riser's slope minus the vessel's (up to 1 deg apart)
    assert env.top_angle_max == pytest.approx(soft.top_joint_angle[1])
    assert abs(env.top_angle_max - soft.envelopes["angle"].maximum[0]) <= math.radians(1.0) + 1e-12


def test_fixed_top_under_vessel_pitch_matches_the_frequency_domain():
    """The fixed top turned by the vessel's pitch: the bending stress amplitude along the riser
    (half the range of the signed moment) against fe's complex solve of the same case, within
    10 % of the maximum (drag linearised in fe; module docstring of
    tests/consistency/test_time_domain_vs_frequency_domain.py). Measured: 3.0 % of the maximum
    along the riser, maximum 80.77 against 78.43 MPa (3.0 %)."""
    case = _pitching({"connection": "fixed"})
    fd = solve_frequency_domain(case, FrequencyDomainSettings(mesh=MeshSettings(elements=60)))
    td = _pitch_run({"connection": "fixed"})
    window = td.history_times >= td.statistics_start
    mx = td.histories["bending_moment_x"][window]
    amplitude = 0.5 * (mx.max(axis=0) - mx.min(axis=0)) * fd.stress_factor
    reference = fd.methods[0].envelope.dynamic["bending_stress"]
    assert np.max(np.abs(amplitude - reference)) <= 0.10 * reference.max()
    assert amplitude.max() == pytest.approx(reference.max(), rel=0.10)


def test_elements_and_finite_differences_agree_in_waves():
    """The bundled API 2J case (regular wave, current, surge) with the beam elements and with
    the finite differences: every key maximum within 0.2 % at 100 elements (measured 0.09 %,
    the top angle), and the largest gap falls about four times when the elements double
    (the differences are second order, the elements converge faster; measured 0.022 % at 200)."""
    import yaml

    from tests.conftest import CASES

    case = resolve(yaml.safe_load((CASES / "api2j-500-20-1.yaml").read_text())).case
    gaps = []
    for elements in (100, 200):
        maxima = [
            solve_time_domain(
                case, TimeDomainSettings(mesh=MeshSettings(elements=elements), spatial=spatial)
            ).key_maxima()
            for spatial in ("finite_element", "finite_difference")
        ]
        gaps.append(max(abs(maxima[1][k] / maxima[0][k] - 1) for k in maxima[0] if "arc" not in k))
    assert gaps[0] < 2e-3
    assert 3.0 < gaps[0] / gaps[1] < 5.0
