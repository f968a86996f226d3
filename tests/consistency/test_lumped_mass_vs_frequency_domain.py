"""Lumped-mass dynamics against the frequency-domain analysis on the same riser and sea.

The API 2J riser (Kirk et al. 1979 Table 1) with its current and 15 ft offset, driven (a) by
the case's harmonic surge of 2 ft at 9 s alone and (b) by its regular 20 ft, 9 s wave alone
(stretching ``none``: kinematics to MWL, as the frequency domain). The frequency-domain
``fe`` method (riser_cli.solvers.frequency_domain, drag linearised by energy equivalence and
iterated) gives complex amplitudes per node; the lumped-mass solver integrates the nonlinear
equations (Morison drag on the relative velocity, 3-D geometry) for 150 s and the first
harmonic at the forcing frequency is fitted to the last six periods of every node's in-line
position and in-plane bending moment. Issue 8 asks for the dynamic results within 10 % of the
beam-column solvers; here the comparison is with the frequency domain (the maxima against the
beam-column time domain: tests/regression/test_bundled_cases.py). The two models differ in the drag (linearised vs
nonlinear: the nonlinear drag with current also makes higher harmonics and a mean drift that
the first harmonic leaves out, and which raise the lumped-mass maximum stress above the
frequency-domain total) and in the discretisation (lumped chain vs Hermite beam).

Also the RAO example (docs/examples/rao-example.yaml: JONSWAP sea, 100 components with seed
1, RAO vessel with a lever arm): the same components and phases drive both analyses, so the
time histories themselves can be compared with the frequency-domain amplitudes summed in time.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from riser_cli.case import load_case, resolve
from riser_cli.case.yamlio import load_yaml
from riser_cli.model.analyses import FrequencyDomainSettings, LumpedMassSettings, MeshSettings
from riser_cli.numerics.waves import harmonic_sum
from riser_cli.physics.lumped_line import build_lumped_line
from riser_cli.solvers.frequency_domain import solve_frequency_domain
from riser_cli.solvers.lumped_mass import solve_lumped_mass
from tests.conftest import CASES, ROOT

SEGMENTS = 100
PERIOD = 9.0


def _api2j(drive: str):
    raw, _ = load_yaml((CASES / "api2j-500-20-1.yaml").read_text(), "api2j")
    doc = copy.deepcopy(raw)
    doc["analyses"] = {"frequency_domain": {"methods": ["fe"], "elements": 200}}
    if drive == "surge":
        del doc["environment"]["waves"]
    else:
        del doc["vessel"]["motion"]
    return resolve(doc).case


def _in_plane_moment(line, position):
    """Signed bending moment in the x-z plane at every node and time (hinge stiffness times the
    signed angle between successive segments), from recorded positions (k, n, 3)."""
    d = np.diff(position, axis=1)
    t = d / np.linalg.norm(d, axis=2)[..., None]
    a, b = t[:, :-1], t[:, 1:]
    cross_y = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    angle = np.arctan2(cross_y, np.einsum("kni,kni->kn", a, b))
    moment = np.zeros(position.shape[:2])
    moment[:, 1:-1] = angle * line.arrays.hinge_stiffness[1:-1]
    return moment


def _first_harmonic(t, y, omega):
    """|Z| of ``y ~ c + Re(Z exp(i w t))`` by least squares, per column of y (k, n)."""
    basis = np.column_stack([np.ones_like(t), np.cos(omega * t), np.sin(omega * t)])
    coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
    return np.hypot(coef[1], coef[2])


@pytest.fixture(scope="module", params=["surge", "wave"])
def pair(request):
    case = _api2j(request.param)
    fd = solve_frequency_domain(
        case, FrequencyDomainSettings(methods=("fe",), mesh=MeshSettings(elements=200))
    )
    line = build_lumped_line(case, MeshSettings(elements=SEGMENTS))
    settings = LumpedMassSettings(
        mesh=MeshSettings(elements=SEGMENTS),
        duration=150.0,
        time_step=0.1,
        ramp_duration=4 * PERIOD,
        stretching="none",
        history_arc_lengths=tuple(line.arc_length),
    )
    lm = solve_lumped_mass(case, settings)
    h = lm.history
    window = h.time >= h.time[-1] - 6 * PERIOD - 1e-9
    omega = 2 * math.pi / PERIOD
    moment = _first_harmonic(h.time[window], _in_plane_moment(lm.line, h.position[window]), omega)
    disp = _first_harmonic(h.time[window], h.position[window][:, :, 0], omega)
    return request.param, fd, lm, moment, disp


def test_bending_stress_amplitude_matches_frequency_domain(pair):
    """Largest first-harmonic bending stress amplitude within 10 % (issue 8; measured: surge
    +1.7 %, regular wave -1.5 %), and the amplitude along the riser within 10 % of the
    largest (measured 2.2 % and 2.1 %)."""
    drive, fd, lm, moment, _ = pair
    m = fd.methods[0]
    line = lm.line
    stress = moment * line.outer_diameter / (2 * line.second_moment)
    fd_stress = m.envelope.dynamic["bending_stress"]
    assert stress.max() == pytest.approx(fd_stress.max(), rel=0.10)
    profile = np.interp(line.arc_length, fd.problem.nodes, fd_stress)
    assert np.max(np.abs(stress - profile)) < 0.10 * fd_stress.max()


def test_displacement_amplitude_matches_frequency_domain(pair):
    """Largest first-harmonic in-line displacement amplitude within 10 % (measured: surge
    +0.14 %, regular wave -2.0 %) and the profile within 10 % of it (0.8 %, 2.0 %)."""
    drive, fd, lm, _, disp = pair
    fd_disp = np.abs(fd.methods[0].displacement[:, 0, 0])
    assert disp.max() == pytest.approx(fd_disp.max(), rel=0.10)
    profile = np.interp(lm.line.arc_length, fd.problem.nodes, fd_disp)
    assert np.max(np.abs(disp - profile)) < 0.10 * fd_disp.max()


def test_random_sea_with_rao_vessel_follows_the_frequency_domain_in_time():
    """RAO example (JONSWAP, 100 components, RAOs with a 30 m lever arm): the hang-off point's
    horizontal motion is the frequency-domain one summed in time (1e-9 m: the same RAO
    interpolation, lever arm and phases; the tensioner takes the heave); down the riser the in-line motion correlates with the
    frequency-domain history better than 0.95 (measured 0.998 at 16 m, 0.984 at 119 m) and
    its standard deviation over t = 100-300 s agrees within 5 % (measured at most 0.9 %).
    The remaining difference is the nonlinear drag, which the frequency domain linearises
    statistically: over shorter windows the ratio swings with the wave groups (100-200 s: up
    to +10 %, 200-300 s: down to -3.4 %), so the window is long."""
    case = load_case(ROOT / "docs" / "examples" / "rao-example.yaml").case
    fd = solve_frequency_domain(
        case, FrequencyDomainSettings(methods=("fe",), mesh=MeshSettings(elements=200))
    )
    line = build_lumped_line(case, MeshSettings(elements=SEGMENTS))
    lm = solve_lumped_mass(
        case,
        LumpedMassSettings(
            mesh=MeshSettings(elements=SEGMENTS),
            duration=300.0,
            time_step=0.1,
            ramp_duration=30.0,
            stretching="none",
            history_arc_lengths=tuple(line.arc_length[[0, 10, 25, 50, 75]]),
        ),
    )
    h = lm.history
    window = h.time >= 100.0
    t = h.time[window]
    m = fd.methods[0]
    omega = fd.problem.omega
    top = harmonic_sum(fd.problem.top.translation.T, omega, t).T + lm.line.top_position
    # horizontally: the tensioner takes the heave (the top node is free vertically)
    assert np.max(np.abs(h.top_position[window][:, :2] - top[:, :2])) < 1e-9
    nodes = fd.problem.nodes
    for k, node in enumerate(h.nodes[1:], start=1):
        i = int(np.argmin(np.abs(nodes - lm.line.arc_length[node])))
        x_fd = harmonic_sum(m.displacement[i, :, 0], omega, t)
        x_lm = h.position[window][:, k, 0]
        assert np.corrcoef(x_fd, x_lm)[0, 1] > 0.95
        assert x_lm.std() == pytest.approx(x_fd.std(), rel=0.05)


@pytest.mark.parametrize(
    "top",
    [{"connection": "fixed"}, {"connection": "flex_joint", "rotational_stiffness": 2.0e7}],
    ids=["fixed", "flex-joint"],
)
def test_clamped_top_turns_with_the_vessel(top):
    """The RAO example's riser with a fixed or flex-joint top in a regular 2 m, 12 s wave: the
    vessel pitches 0.75 deg and the clamp (the fictitious end element) turns with it. The
    first harmonic of the top moment is within 2 % of the frequency-domain amplitude (where
    the fixed top follows the vessel's slope -pitch; measured -0.16 % fixed, -0.37 % flex
    joint) and so is the moment 1.6 m below (measured -0.13 %, +0.03 %). A clamp that did
    not turn would see only the bending of the riser below it, not the imposed rotation."""
    raw, _ = load_yaml((ROOT / "docs" / "examples" / "rao-example.yaml").read_text(), "rao")
    doc = copy.deepcopy(raw)
    doc["environment"]["waves"] = {"type": "regular", "height": 2.0, "period": 12.0}
    doc["riser"]["top"].update(top)
    doc["analyses"] = {"frequency_domain": {"methods": ["fe"], "elements": 200}}
    case = resolve(doc, filename=str(ROOT / "docs" / "examples" / "rao-example.yaml")).case
    fd = solve_frequency_domain(
        case, FrequencyDomainSettings(methods=("fe",), mesh=MeshSettings(elements=200))
    )
    line = build_lumped_line(case, MeshSettings(elements=SEGMENTS))
    lm = solve_lumped_mass(
        case,
        LumpedMassSettings(
            mesh=MeshSettings(elements=SEGMENTS),
            duration=150.0,
            time_step=0.1,
            ramp_duration=36.0,
            stretching="none",
            history_arc_lengths=tuple(line.arc_length[:3]),
        ),
    )
    h = lm.history
    window = h.time >= h.time[-1] - 72.0 - 1e-9
    omega = 2 * math.pi / 12.0
    # the static top moment (171 kN*m) exceeds the dynamic one: the magnitude keeps its sign
    amp = _first_harmonic(h.time[window], h.bending_moment[window][:, :2], omega)
    fd_amp = np.abs(fd.methods[0].moment[:, 0, 0])
    below = np.interp(lm.line.arc_length[1], fd.problem.nodes, fd_amp)
    assert amp[0] == pytest.approx(fd_amp[0], rel=0.02)
    assert amp[1] == pytest.approx(below, rel=0.02)


def test_wave_response_converges_in_the_time_step():
    """The regular-wave response (50 segments) at time steps 0.3, 0.15, 0.075 s against
    0.0375 s: the first-harmonic bending moment at three nodes converges at second order
    (generalized-alpha): each halving divides the difference by more than 3 (measured 3.9 and
    3.7; the differences 1.9 %, 0.49 %, 0.13 % of the largest amplitude), and 0.15 s is
    within 1 %."""
    case = _api2j("wave")
    line = build_lumped_line(case, MeshSettings(elements=50))
    amps = {}
    for dt in (0.3, 0.15, 0.075, 0.0375):
        result = solve_lumped_mass(
            case,
            LumpedMassSettings(
                mesh=MeshSettings(elements=50),
                duration=90.0,
                time_step=dt,
                ramp_duration=36.0,
                stretching="none",
                history_arc_lengths=tuple(line.arc_length[[5, 12, 25]]),
                output_interval=max(dt, 0.15),
            ),
        )
        h = result.history
        window = h.time >= 36.0 - 1e-9
        amps[dt] = _first_harmonic(h.time[window], h.bending_moment[window], 2 * math.pi / PERIOD)
    ref = amps[0.0375]
    errors = [np.abs(amps[dt] - ref).max() / ref.max() for dt in (0.3, 0.15, 0.075)]
    assert errors[0] / errors[1] > 3.0 and errors[1] / errors[2] > 3.0, errors
    assert errors[1] < 0.01
