"""Design checks of the static and frequency-domain envelopes against hand calculations.

- A riser whose dynamic response governs: the frequency-domain envelope (mean +/- the dynamic
  amplitude) is what the checks see, and ``checks.*.governing_analysis`` names it.
- API RP 16Q flex-joint angle limits from a static case by hand: a weightless riser pinned at
  both ends with a top offset and no current is a straight line, angle = atan(offset / L).
- DNV-ST-F201 combined loading from the drill ship's frequency-domain envelope, recomputed by
  hand at the governing station from the envelope's tension and moment.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
import yaml

from riser_cli.case import resolve
from riser_cli.checks import api_rp_2rd, api_rp_16q, dnv_st_f201
from riser_cli.model.criteria import ApiRp16qCriteria, DnvStF201Criteria
from riser_cli.pipeline import run_loaded
from riser_cli.pipeline.run import run_analysis
from tests.conftest import CASES

G = 9.80665
L, OD, ID, T, E, RHO = 100.0, 0.5, 0.45, 500.0e3, 207.0e9, 1025.0
M_S = RHO * math.pi / 4 * OD**2  # neutrally buoyant: the tension is T everywhere
A_S = math.pi / 4 * (OD**2 - ID**2)
I_S = math.pi / 64 * (OD**4 - ID**4)
YIELD = 552e6


def _surging(amplitude: float, period: float = 8.0) -> dict:
    return {
        "name": "surging",
        "environment": {"water_depth": L},
        "vessel": {
            "motion": {"type": "harmonic", "period": period, "surge": {"amplitude": amplitude}}
        },
        "riser": {
            "top_tension": T,
            "sections": [
                {
                    "length": L,
                    "outer_diameter": OD,
                    "inner_diameter": ID,
                    "mass_per_length": M_S,
                    "yield_strength": YIELD,
                }
            ],
        },
        "analyses": {
            "static": {"elements": 200},
            "frequency_domain": {"elements": 200, "drag": False},
        },
        "criteria": {"api_rp_2rd": None, "api_rp_16q": None, "dnv_st_f201": None},
    }


def _vm_by_hand(wall: float, bending: float, p_o: float) -> float:
    """Outer-fibre von Mises by hand: Lame hoop and radial stress of an empty pipe at r_o."""
    ro, ri = OD / 2, ID / 2
    hoop = -p_o * ro**2 / (ro**2 - ri**2) - p_o * ri**2 / (ro**2 - ri**2)
    radial = -p_o
    out = 0.0
    for axial in (wall / A_S + bending, wall / A_S - bending):
        out = max(
            out,
            math.sqrt(0.5 * ((axial - hoop) ** 2 + (hoop - radial) ** 2 + (radial - axial) ** 2)),
        )
    return out


def test_dynamic_response_governs_the_checks():
    """Still water, no current, no offset: the static state has no bending, and a 2 m
    harmonic surge of the top at 8 s bends the riser. The frequency-domain envelope is the
    mean (T = 500 kN, no moment) plus the dynamic amplitude, so every code's governing
    analysis is frequency_domain, but for DNV-ST-F201's collapse of the empty pipe (net external
    pressure alone, the same in every analysis: the first analysis, properties, governs it) and
    then the dynamic response governs DNV's combined loading. At the governing station the API RP 2RD utilisation equals
    the von Mises stress of T_wall/A_s (T_wall = T - p_o A_o) +/- the bending-stress amplitude
    of frequency_domain.csv, with the Lame stresses of the hydrostatic pressure p_o = rho g z,
    over 2/3 x 552 MPa (hand formula,
    1e-9: the same arithmetic); the 16Q maximum top angle is the top inclination amplitude
    (harmonic surge turns no vessel axis), its mean 0 (the static angle)."""
    loaded = resolve(_surging(2.0))
    results = run_loaded(loaded)
    checks = results.checks
    for code in ("api_rp_2rd", "api_rp_16q"):
        assert checks[code]["governing_analysis"] == "frequency_domain", code
    fd = results.output("frequency_domain")
    static = results.output("static")
    (env,) = fd.envelopes
    (static_env,) = static.envelopes
    dnv = checks["dnv_st_f201"]
    if dnv["governing_analysis"] != "frequency_domain":
        assert dnv["governing_criterion"] == "collapse"
        criteria = loaded.case.criteria.dnv_st_f201
        assert isinstance(criteria, DnvStF201Criteria)
        by_analysis = {
            e.analysis: {c.name: c for c in dnv_st_f201.check(e, criteria).criteria}
            for e in (env, static_env)
        }
        fd_dnv, static_dnv = by_analysis["frequency_domain"], by_analysis["static"]
        assert fd_dnv["collapse"].max_utilisation == pytest.approx(
            static_dnv["collapse"].max_utilisation, rel=1e-12
        )
        assert (
            fd_dnv["combined_loading"].max_utilisation
            > static_dnv["combined_loading"].max_utilisation
        )
    assert np.allclose(env.effective_tension_min, T) and np.allclose(env.effective_tension_max, T)
    table = fd.tables[0]
    amplitude = np.asarray(table.column("bending_stress_amplitude_MPa").values)
    assert np.allclose(env.bending_stress_max, amplitude, rtol=1e-9, atol=1e-3)
    i = int(np.argmax(env.von_mises_max))
    s = checks["api_rp_2rd"]["governing_arc_length_m"]
    assert s == pytest.approx(float(env.arc_length[i]))
    p_o = RHO * G * s  # top at MWL: depth = arc length
    wall = T - p_o * math.pi / 4 * OD**2  # T_wall = T_eff + p_i A_i - p_o A_o, empty bore
    expected = _vm_by_hand(wall, float(amplitude[i]), p_o) / (2.0 / 3.0 * YIELD)
    assert checks["api_rp_2rd"]["max_utilisation"] == pytest.approx(expected, rel=1e-9)
    assert static_env.bending_moment_max.max() < 1e-6
    angle = np.asarray(table.column("angle_amplitude_deg").values)
    assert env.top_angle_max == pytest.approx(float(angle[0]), rel=1e-12)
    assert env.top_angle_mean == pytest.approx(0.0, abs=1e-12)
    assert env.bottom_angle_max == pytest.approx(float(angle[-1]), rel=1e-12)


def test_api_rp_16q_angles_of_a_straight_static_riser_by_hand():
    """Weightless (m_s = rho_w pi/4 D^2), pinned at both ends, no current, top offset
    d = L tan(3 deg) = 5.2408 m: (EI v'')'' - T v'' = 0 with zero end moments is solved by the
    straight line, so both angles are atan(d / L) = 3 deg exactly. Drilling limits 2 / 4 deg:
    mean utilisation 1.5 (FAIL), maximum 0.75 (PASS); non-drilling: no mean limit, maximum
    0.9 x 10 deg = 9 deg, utilisation 1/3. Tolerance 1e-6 (the fe straight line is exact to
    round-off; tan and atan in the test)."""
    doc = _surging(0.0)
    doc["vessel"] = {"offset": L * math.tan(math.radians(3.0))}
    doc["analyses"] = {"static": {"elements": 50}}
    doc["criteria"] = {"api_rp_16q": {"mode": "drilling"}}
    results = run_loaded(resolve(doc))
    (env,) = results.output("static").envelopes
    assert math.degrees(env.top_angle_mean) == pytest.approx(3.0, rel=1e-6)
    assert math.degrees(env.bottom_angle_max) == pytest.approx(3.0, rel=1e-6)
    case = resolve(doc).case
    drilling = api_rp_16q.check(env, ApiRp16qCriteria(), case.riser, case.environment)
    by_name = {c.name: c for c in drilling.criteria}
    for where in ("upper", "lower"):
        assert by_name[f"{where}_mean_angle"].utilisation == pytest.approx(1.5, rel=1e-6)
        assert by_name[f"{where}_mean_angle"].passed is False
        assert by_name[f"{where}_max_angle"].utilisation == pytest.approx(0.75, rel=1e-6)
        assert by_name[f"{where}_max_angle"].passed is True
    assert results.checks["api_rp_16q"]["governing_criterion"] in (
        "upper_mean_angle",
        "lower_mean_angle",
    )
    assert results.checks["api_rp_16q"]["pass"] is False
    doc["criteria"] = {"api_rp_16q": {"mode": "non_drilling"}}
    case = resolve(doc).case
    q = case.criteria.api_rp_16q
    assert q.upper_mean_angle is None and math.degrees(q.upper_max_angle) == pytest.approx(9.0)
    other = api_rp_16q.check(env, q, case.riser, case.environment)
    names = {c.name: c for c in other.criteria}
    assert "upper_mean_angle" not in names
    assert names["upper_max_angle"].utilisation == pytest.approx(1.0 / 3.0, rel=1e-6)


@pytest.fixture(scope="module")
def drillship_fd():
    raw = yaml.safe_load((CASES / "drillship-1500m.yaml").read_text())
    doc = copy.deepcopy(raw)
    doc.pop("fatigue", None)
    loaded = resolve(doc)
    case = loaded.case
    output = run_analysis(case, "frequency_domain")
    return case, output


def test_dnv_st_f201_of_the_frequency_domain_envelope_by_hand(drillship_fd):
    """Drill ship, JONSWAP Hs 4 m: the frequency-domain envelope carries T_mean -/+ the most
    probable maximum of the dynamic tension and |M_mean| + MPM(M). At the governing station of
    the combined-loading criterion the utilisation is recomputed by hand from those numbers:
    t2 = t, f_y = 0.96 x 552 MPa, f_u = 0.96 x 621 MPa, p_b = 2/sqrt(3) 2 t2/(D - t2)
    min(f_y, f_u/1.15), q = (p_i - p_e)/p_b, q_h = 2/sqrt(3) q, beta = (0.4 + q_h)(60 - D/t2)/45
    (15 <= D/t2 <= 60), alpha_c = (1 - beta) + beta f_u/f_y, M_k = f_y alpha_c (D - t2)^2 t2,
    T_k = f_y alpha_c pi (D - t2) t2, M_d = 1.3 M (all environmental), T_ed = 1.1 T_F + 1.3
    (T - T_F) with T_F the still-water tension, LHS = gamma_SC gamma_m (M_d/M_k sqrt(1 - q^2)
    + (T_ed/T_k)^2) + q^2 (net internal overpressure). Tolerance 1e-9 (the same formula typed
    again); the bending moment is checked against frequency_domain.csv (total bending stress
    over D/(2I))."""
    case, output = drillship_fd
    (env,) = output.envelopes
    criteria = case.criteria.dnv_st_f201
    assert isinstance(criteria, DnvStF201Criteria)
    result = dnv_st_f201.check(env, criteria)
    combined = {c.name: c for c in result.criteria}["combined_loading"]
    j = combined.governing_index
    d = float(env.outer_diameter[j])
    t2 = 0.5 * (d - float(env.inner_diameter[j]))
    fy, fu = 0.96 * 552e6, 0.96 * 621e6
    p_i, p_e = float(env.internal_pressure[j]), float(env.external_pressure[j])
    assert p_i > p_e  # net internal overpressure: the criterion's first form
    p_b = 2 / math.sqrt(3) * 2 * t2 / (d - t2) * min(fy, fu / 1.15)
    q = (p_i - p_e) / p_b
    q_h = q * 2 / math.sqrt(3)
    d_t = d / t2
    assert 15.0 <= d_t <= 60.0
    beta = (0.4 + q_h) * (60.0 - d_t) / 45.0
    alpha = (1 - beta) + beta * fu / fy
    m_k = fy * alpha * (d - t2) ** 2 * t2
    t_k = fy * alpha * math.pi * (d - t2) * t2
    moment = float(env.bending_moment_max[j])
    t_f = float(env.functional_effective_tension[j])
    t_ed = max(
        abs(1.1 * t_f + 1.3 * (float(env.effective_tension_max[j]) - t_f)),
        abs(1.1 * t_f + 1.3 * (float(env.effective_tension_min[j]) - t_f)),
    )
    lhs = 1.14 * 1.15 * (1.3 * moment / m_k * math.sqrt(1 - q**2) + (t_ed / t_k) ** 2) + q**2
    assert combined.max_utilisation == pytest.approx(lhs, rel=1e-9)
    stress = np.asarray(output.tables[0].column("bending_stress_max_MPa").values)[j]
    inertia = math.pi / 64 * (d**4 - (d - 2 * t2) ** 4)
    assert moment * d / (2 * inertia) == pytest.approx(stress, rel=1e-9)
    # the dynamic part raises the utilisation above the still-water (properties) value
    from riser_cli.checks.envelope import properties_envelope
    from riser_cli.physics.mesh import build_mesh
    from riser_cli.physics.properties import discretise

    settings = case.analyses.get("frequency_domain")
    line = discretise(case.riser, case.environment, build_mesh(case.riser, settings.mesh))
    still = dnv_st_f201.check(properties_envelope(line, case.riser), criteria)
    assert (
        combined.utilisation[j]
        > {c.name: c for c in still.criteria}["combined_loading"].utilisation[j]
    )


def test_frequency_domain_envelope_of_a_random_sea(drillship_fd):
    """The drill ship's envelope in its JONSWAP sea: effective tension mean -/+ MPM (a linear
    tensioner and no heave: no dynamic tension, min = max = the static tension), bending
    moment |M_mean| + MPM, flex-joint angle mean = the static fe angle on the same mesh and
    maximum = static + MPM of the angle across the joint (no vessel rotation here: the top
    inclination), all against frequency_domain.csv (rel 1e-9)."""
    _, output = drillship_fd
    (env,) = output.envelopes
    table = output.tables[0]

    def column(name):
        return np.asarray(table.column(name).values, dtype=float)

    assert np.allclose(env.effective_tension_max, column("effective_tension_max_kN"), rtol=1e-12)
    assert np.allclose(env.effective_tension_min, column("effective_tension_min_kN"), rtol=1e-12)
    assert np.allclose(env.bending_stress_max, column("bending_stress_max_MPa"), rtol=1e-12)
    mean, peak = column("angle_mean_deg"), column("angle_most_probable_max_deg")
    assert env.top_angle_mean == pytest.approx(mean[0], rel=1e-9)
    assert env.top_angle_max == pytest.approx(mean[0] + peak[0], rel=1e-9)
    assert env.bottom_angle_max == pytest.approx(mean[-1] + peak[-1], rel=1e-9)
    vm = api_rp_2rd.von_mises_envelope(env)
    assert np.all(vm >= np.asarray(column("bending_stress_max_MPa")) - 1e-6)
