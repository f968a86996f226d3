"""Design-case regression: every bundled case runs and matches its baseline in cases/expected/.

Baseline values with an independent source (hand calculation, paper) are also recomputed here
from first principles, so that a baseline cannot drift into agreeing with a wrong code.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from riser_cli.case import load_case
from riser_cli.pipeline.regression import (
    FROZEN,
    baseline_path,
    compare,
    compared_leaves,
    load_baseline,
)
from riser_cli.reports.summary_json import summary_dict
from tests.conftest import BUNDLED, BUNDLED_RUNS, CASES
from tests.regression.bundled import bundled_run

G = 9.80665
FT, INCH, LB, LBF = 0.3048, 0.0254, 0.45359237, 4.4482216152605


#: Shares the bundled runs with the other regression module on one worker.
pytestmark = pytest.mark.xdist_group("bundled")


@pytest.fixture(scope="module", params=BUNDLED_RUNS, ids=lambda p: p.stem)
def case_run(request):
    path = request.param
    return path, summary_dict(bundled_run(path))


def test_matches_baseline(case_run):
    path, summary = case_run
    baseline = load_baseline(baseline_path(CASES / "expected", path))
    diffs = compare(baseline, summary, rtol=1e-6, atol=1e-9)
    failures = [d for d in diffs if d.fails]
    assert not failures, "\n".join(d.message for d in failures)


@pytest.mark.parametrize("path", BUNDLED, ids=lambda p: p.stem)
def test_every_baseline_value_has_a_source(path):
    baseline = load_baseline(baseline_path(CASES / "expected", path))
    provenance = baseline.get("_provenance", {})
    missing = sorted(set(compared_leaves(baseline)) - set(provenance))
    assert not missing, f"values without provenance: {missing}"
    for key, source in provenance.items():
        assert source.startswith(FROZEN) or source.startswith(
            ("hand calculation", "paper", "closed form")
        ), (key, source)


def _baseline(stem: str) -> dict:
    return load_baseline(CASES / "expected" / stem / "summary.json")["analyses"]


def test_api2j_hand_calculation():
    """Kirk et al. (1979) Table 1 by hand (independent of the code and of pint)."""
    top = 1.927e5 * LBF
    w = G * (
        172.42 * LB / FT
        + 89.8 * LB / FT**3 * math.pi / 4 * (14.75 * INCH) ** 2
        - 64.0 * LB / FT**3 * math.pi / 4 * (16 * INCH) ** 2
    )
    props = _baseline("api2j-500-20-1")["properties"]
    length = 520 * FT
    a_i, a_o = math.pi / 4 * (14.75 * INCH) ** 2, math.pi / 4 * (16 * INCH) ** 2
    p_i = 89.8 * LB / FT**3 * G * length
    p_o = 64.0 * LB / FT**3 * G * length
    bottom = top - w * length
    assert props["bottom_wall_tension_kN"] == pytest.approx(
        (bottom + p_i * a_i - p_o * a_o) / 1e3, rel=1e-9
    )
    assert props["top_wall_tension_kN"] == pytest.approx(top / 1e3, rel=1e-12)
    assert props["riser_weight_kN"] == pytest.approx(w * length / 1e3, rel=1e-9)
    assert props["min_effective_tension_kN"] == props["bottom_effective_tension_kN"]
    assert props["riser_length_m"] == pytest.approx(length, rel=1e-12)
    assert props["bottom_mass_weight_kN"] == 0.0
    assert props["top_effective_tension_kN"] == pytest.approx(857.2, abs=0.05)
    assert props["top_effective_tension_kN"] == pytest.approx(top / 1e3, rel=1e-9)
    assert props["bottom_effective_tension_kN"] == pytest.approx(
        (top - w * 520 * FT) / 1e3, rel=1e-9
    )
    assert props["tension_ratio"] == pytest.approx(1.95, abs=0.005)  # Kirk et al.: T_r = 1.95


def test_drillship_hand_calculation():
    """Effective tension chain of docs/cases.md section by section (14 ppg)."""
    rho_m, rho_w = 14 * LB / 0.003785411784, 1025.0
    a_i = math.pi / 4 * 0.48895**2
    rows = [  # (length, mass, buoyancy diameter, length in air)
        (14.0, 450.0, 0.5334, 14.0),
        (12.84, 3400.0, 0.750, 3.0),
        (7.62, 703.5, 0.6228, 0.0),
        (68.58, 703.5, 0.6228, 0.0),
        (548.64, 1046.3, 1.2051, 0.0),
        (708.66, 1087.9, 1.2051, 0.0),
        (137.16, 703.5, 0.6228, 0.0),
        (2.0, 2700.0, 0.8228, 0.0),
    ]
    weight = 0.0
    for length, mass, d_b, dry in rows:
        in_air = mass + rho_m * a_i
        weight += G * (in_air * dry + (in_air - rho_w * math.pi / 4 * d_b**2) * (length - dry))
    props = _baseline("drillship-1500m")["properties"]
    top = 7000.0
    assert props["top_effective_tension_kN"] == pytest.approx(top, rel=1e-12)
    assert props["riser_weight_kN"] == pytest.approx(weight / 1e3, rel=1e-9)
    assert props["riser_length_m"] == pytest.approx(1499.5, rel=1e-12)
    assert props["bottom_mass_weight_kN"] == 0.0
    assert props["top_wall_tension_kN"] == pytest.approx(top, rel=1e-12)
    assert props["bottom_effective_tension_kN"] == pytest.approx(top - weight / 1e3, rel=1e-9)
    # docs/cases.md chain: 1991.9 kN at the lower flex joint for 6705 kN at the top
    assert props["bottom_effective_tension_kN"] == pytest.approx(1991.9 + top - 6705.0, abs=1.0)


def test_mining_hand_calculation():
    """Wang et al. (2025) pipe: 112.5 kg/m in water, 5 m in air, 20 t / 2.5 m3 buffer."""
    a_o = math.pi / 4 * 0.244**2
    a_i = math.pi / 4 * 0.204**2
    in_air = 127.0 + 1030.0 * a_i
    submerged = in_air - 1030.0 * a_o
    assert submerged == pytest.approx(112.5, abs=0.1)  # Table 4 "weight in water"
    buffer = G * (20000.0 - 1030.0 * 2.5)
    top = G * (5.0 * in_air + 4995.0 * submerged) + buffer
    for stem in ("mining-riser-5000m", "mining-riser-5000m-risk"):  # the same riser
        props = _baseline(stem)["properties"]
        assert props["bottom_mass_weight_kN"] == pytest.approx(buffer / 1e3, rel=1e-12)
        assert props["min_effective_tension_kN"] == pytest.approx(buffer / 1e3, rel=1e-9)
        assert props["riser_length_m"] == pytest.approx(5000.0, rel=1e-12)
        assert props["top_effective_tension_kN"] == pytest.approx(top / 1e3, rel=1e-9)
        assert props["bottom_effective_tension_kN"] == pytest.approx(buffer / 1e3, rel=1e-9)


@pytest.mark.parametrize("stem", ["mining-riser-5000m", "mining-riser-5000m-risk"])
def test_mining_api_rp_2rd_limits_are_wang_table_9(stem):
    """Wang et al. (2025) Table 9 from the Table 4 pipe (OD 244, ID 204 mm, 758 MPa, C_f 1):
    by hand 505.33 MPa, 7112.2 kN, 368.55 kN m (the paper prints 505 MPa, 7112 kN, 368 kN m).
    Near the top the utilisation is about T_top / A / sigma_allow = 5689.65 / 0.0140743 /
    505.333 = 0.8000 (axial stress dominates); the waves add a little bending. When the
    frequency domain governs at MWL (s = 5 m), its utilisation by hand: effective tension
    T_5 = T_top - g (m_s + rho_c A_i) 5 m (no buoyancy above MWL), contents pressure
    p_i = rho_c g 5 m, wall tension T_5 + p_i A_i, axial stress T_wall / A plus the total
    bending stress (mean + most probable maximum), Lame hoop stress 2 p_i r_i^2 / (r_o^2 - r_i^2)
    at the outer fibre (p_o = 0), von Mises over 2/3 x 758 MPa; when the time domain governs,
    its von Mises maximum over the allowable."""
    baseline = load_baseline(CASES / "expected" / stem / "summary.json")
    entry = baseline["checks"]["api_rp_2rd"]
    area = math.pi / 4 * (0.244**2 - 0.204**2)
    z = math.pi * (0.244**4 - 0.204**4) / (32 * 0.244)
    sigma = 2.0 / 3.0 * 758e6
    assert entry["allowable_stress_MPa"] == pytest.approx(sigma / 1e6, rel=1e-12)
    assert entry["tension_limit_kN"] == pytest.approx(area * sigma / 1e3, rel=1e-12)
    assert entry["moment_limit_kNm"] == pytest.approx(z * sigma / 1e3, rel=1e-12)
    assert entry["design_factor"] == 1.0  # operating design case, C_f = 1.0 (API RP 2RD)
    assert abs(entry["tension_limit_kN"] - 7112.0) < 0.5
    assert abs(entry["moment_limit_kNm"] - 368.0) < 1.0
    analyses = baseline["analyses"]
    top = analyses["properties"]["top_effective_tension_kN"] * 1e3
    fd = analyses["frequency_domain"]
    assert top / area / sigma * (1 - 1e-9) <= entry["max_utilisation"]
    if stem == "mining-riser-5000m-risk":
        # its base sea is rougher: the frequency-domain totals govern near the top, about
        # (T_max / A + M_max / Z) / sigma_allow (0.5 %: the von Mises stress also holds the small
        # hoop and radial stresses, and the maxima need not sit at the same station)
        axial = fd["max_effective_tension_kN"] * 1e3 / area
        by_hand = (axial + fd["max_bending_moment_kNm"] * 1e3 / z) / sigma
        assert entry["governing_analysis"] == "frequency_domain"
        assert entry["max_utilisation"] == pytest.approx(by_hand, rel=5e-3)
        assert entry["pass"] is (entry["max_utilisation"] <= 1.0) is True
        return
    assert entry["max_utilisation"] == pytest.approx(top / area / sigma, rel=2e-2)
    if entry["governing_analysis"] == "frequency_domain":
        assert entry["governing_arc_length_m"] == 5.0 == fd["max_bending_stress_arc_length_m"]
        a_i = math.pi / 4 * 0.204**2
        t_5 = top - G * (127.0 + 1030.0 * a_i) * 5.0
        p_i = 1030.0 * G * 5.0
        axial = (t_5 + p_i * a_i) / area + fd["max_bending_stress_MPa"] * 1e6
        hoop = 2 * p_i * 0.102**2 / (0.122**2 - 0.102**2)
        vm = math.sqrt(0.5 * ((axial - hoop) ** 2 + hoop**2 + axial**2))
        assert entry["max_utilisation"] == pytest.approx(vm / sigma, rel=1e-9)
    else:
        assert entry["governing_analysis"] == "time_domain"
        assert entry["max_utilisation"] == pytest.approx(
            analyses["time_domain"]["max_von_mises_stress_MPa"] * 1e6 / sigma, rel=1e-9
        )
    assert entry["pass"] is True and entry["governing_arc_length_m"] < 10.0


def test_drillship_fatigue_settings_by_hand():
    """The drill ship's fatigue: the case's DFF 3 and 20-year design life, required life
    3 x 20 = 60 years, five sea states, rainflow as asked (fatigue.method; the frequency
    domain's Dirlik stands for it); the shortest life and its utilisation agree: utilisation
    = 60 years / life, and it is the shorter of the two analyses' lives."""
    entry = load_baseline(CASES / "expected" / "drillship-1500m" / "summary.json")["checks"][
        "fatigue"
    ]
    assert entry["design_fatigue_factor"] == 3.0 and entry["design_life_yr"] == 20.0
    assert entry["required_life_yr"] == 60.0 and entry["sea_states"] == 5
    assert entry["method"] == "rainflow" and entry["governing_analysis"] == "time_domain"
    assert entry["max_utilisation"] == pytest.approx(60.0 / entry["min_fatigue_life_yr"], rel=1e-9)
    fd, td = entry["frequency_domain"], entry["time_domain"]
    assert td["rainflow"]["min_fatigue_life_yr"] == entry["min_fatigue_life_yr"]
    assert entry["min_fatigue_life_yr"] < fd["dirlik"]["min_fatigue_life_yr"]
    # both at the same station, the termination pup below the outer barrel
    assert (
        td["rainflow"]["min_fatigue_life_arc_length_m"]
        == fd["dirlik"]["min_fatigue_life_arc_length_m"]
    )
    # narrow band bounds Dirlik from above on damage (below on life)
    assert fd["narrow_band"]["min_fatigue_life_yr"] < fd["dirlik"]["min_fatigue_life_yr"]


def test_static_tensions_are_those_of_the_properties_analysis():
    """The static analysis reports the effective tension of the vertical riser (hand-checked
    in the tests above through analyses.properties), for every method."""
    for path in BUNDLED:
        analyses = _baseline(path.stem)
        if "static" not in analyses:
            continue  # lines between two points (lumped-mass cases)
        props, static = analyses["properties"], analyses["static"]
        for block in [static] + [v for v in static.values() if isinstance(v, dict)]:
            for key in ("top_effective_tension_kN", "bottom_effective_tension_kN"):
                assert block[key] == pytest.approx(props[key], rel=1e-9), (path.stem, key)


def test_api2j_static_against_the_paper():
    """Kirk et al. (1979), static analysis of their Table 1 riser: "the maximum value being
    +/-1000 lb/in^2 at 77% water depth" (T_r = 1.95, 15 ft offset, 0.84 ft/s linear current),
    for their method (kirk, N = 4, E(m, n) omitted). Tolerances follow the precision of the
    statement: 5 % on the stress, 3 % of the water depth on its place."""
    static = _baseline("api2j-500-20-1")["static"]
    kirk = static["kirk"]
    assert kirk["max_bending_stress_MPa"] == pytest.approx(1000 * 6894.757293168 / 1e6, rel=0.05)
    assert kirk["max_bending_stress_arc_length_m"] / (520 * FT) == pytest.approx(0.77, abs=0.03)
    for block in (static, static["fe"], kirk):
        # the top carries the 15 ft offset; the rest of the riser lies between it and the bed
        assert block["max_displacement_m"] == pytest.approx(15 * FT, rel=1e-12)
    assert static["max_bending_stress_MPa"] == static["fe"]["max_bending_stress_MPa"]


def test_drillship_api_rp_16q_minimum_tension_by_hand():
    """API RP 16Q T_SRmin and T_min of the bundled drill-ship case by hand, from its sections
    below the tension ring (z = +3 m): buoyant joints displace the bare 0.6228 m joint plus
    their modules (foam 413 kg/m3, f_bt 0.96), bores flooded below MWL for W_s (f_wt 1.05),
    mud term over the main bore, N = 6, n = 1, R_f = 0.96; compared with the effective
    tension at the ring, 7000 kN less the 14 m inner barrel in air."""
    rho_w, rho_f, rho_m = 1025.0, 413.0, 14 * LB / 0.003785411784
    a_i = math.pi / 4 * 0.48895**2
    a_bare = math.pi / 4 * 0.6228**2
    rows = [  # (length, mass, buoyancy diameter, length in air, buoyant) below the ring
        (12.84, 3400.0, 0.750, 3.0, False),
        (7.62, 703.5, 0.6228, 0.0, False),
        (68.58, 703.5, 0.6228, 0.0, False),
        (548.64, 1046.3, 1.2051, 0.0, True),
        (708.66, 1087.9, 1.2051, 0.0, True),
        (137.16, 703.5, 0.6228, 0.0, False),
        (2.0, 2700.0, 0.8228, 0.0, False),
    ]
    w_s = b_n = 0.0
    for length, mass, d_b, dry, buoyant in rows:
        wet = length - dry
        a_b = math.pi / 4 * d_b**2
        if buoyant:
            a_f = a_b - a_bare
            w_s += G * (mass + rho_w * a_i - rho_w * a_bare - rho_f * a_f) * wet
            b_n += G * (rho_w - rho_f) * a_f * wet
        else:
            w_s += G * (mass + rho_w * a_i - rho_w * a_b) * wet
        w_s += G * mass * dry
    mud = a_i * G * (rho_m * 1499.5 - rho_w * 1482.5)
    tsr = 1.05 * w_s - 0.96 * b_n + mud
    t_min = tsr * 6 / (0.96 * 5)
    ring = 7000e3 - G * (450.0 + rho_m * a_i) * 14.0
    check = load_baseline(CASES / "expected" / "drillship-1500m" / "summary.json")["checks"][
        "api_rp_16q"
    ]
    assert check["submerged_weight_kN"] == pytest.approx(w_s / 1e3, rel=1e-9)
    assert check["buoyancy_lift_kN"] == pytest.approx(b_n / 1e3, rel=1e-9)
    assert check["minimum_slip_ring_tension_kN"] == pytest.approx(tsr / 1e3, rel=1e-9)
    assert check["minimum_top_tension_kN"] == pytest.approx(t_min / 1e3, rel=1e-9)
    assert check["slip_ring_tension_kN"] == pytest.approx(ring / 1e3, rel=1e-9)


def _api_eq8_periods(tension_ratio=None, modes=10):
    """Kirk et al. (1979) eq 8 by hand from Table 1: T_m = 2 pi / sqrt((EI k^4 + k^2 T_mid) / mu_t)."""
    d = 520 * FT
    a_i, a_o = math.pi / 4 * (14.75 * INCH) ** 2, math.pi / 4 * (16 * INCH) ** 2
    rho_w, rho_m = 64.0 * LB / FT**3, 89.8 * LB / FT**3
    mu_t = 172.42 * LB / FT + rho_m * a_i + 1.0 * rho_w * a_o  # Ca = 1 on the 16 in pipe
    w = G * (172.42 * LB / FT + rho_m * a_i - rho_w * a_o)
    ei = 30e6 * LBF / INCH**2 * math.pi / 64 * ((16 * INCH) ** 4 - (14.75 * INCH) ** 4)
    top = 1.927e5 * LBF if tension_ratio is None else tension_ratio * w * d
    periods = []
    for m in range(1, modes + 1):
        k = m * math.pi / d
        periods.append(2 * math.pi / math.sqrt((ei * k**4 + k**2 * (top - w * d / 2)) / mu_t))
    return periods


def test_api2j_natural_frequency_against_kirk_1979():
    """Kirk et al. (1979) Table 2 (T_r = 1, 520 ft) and eq 8, independent of the code.

    Exact (Frobenius) column within 0.35 % (fe and power_series), eqn B9 column within 0.15 %
    (rayleigh_ritz); eq 8 by hand to 1e-9; the periods the paper quotes at T_r = 1.95 (9.13 s,
    4.3 s) within 1 %. See tests/verification/test_kirk_table2.py for the other depths and for
    why the printed eqn 8 column is not eq 8.
    """
    nf = _baseline("api2j-500-20-1")["natural_frequency"]
    refs = nf["references"]
    for method in ("fe", "power_series"):
        periods = refs["table2_frobenius"][method]["periods_s"]
        assert periods == pytest.approx([16.1, 6.5, 3.56, 2.22], rel=0.0035)
    b9 = refs["table2_eq_b9"]["rayleigh_ritz"]["periods_s"]
    assert b9 == pytest.approx([16.0, 6.6, 3.6, 2.24], rel=0.0015)
    assert refs["table2_eq_8"]["kirk"]["periods_s"] == pytest.approx(
        _api_eq8_periods(1.0, 4), rel=1e-9
    )
    eq8 = refs["table2_eq_8"]["kirk"]["periods_s"]
    eq8_vs_print = [100 * (p / q - 1) for p, q in zip(eq8, [14.45, 6.35, 3.53, 2.21], strict=True)]
    assert 2.7 < eq8_vs_print[0] < 2.9 and all(abs(x) < 0.2 for x in eq8_vs_print[1:])
    for ref in ("table2_frobenius", "table2_eq_b9", "table2_eq_8"):
        assert refs[ref]["tension_ratio"] == pytest.approx(1.0, rel=1e-12)
    for method in ("fe", "kirk"):
        assert refs["resonance_periods"][method]["periods_s"] == pytest.approx(
            [9.13, 4.3], rel=0.01
        )
    assert refs["resonance_periods"]["tension_ratio"] == pytest.approx(1.95, abs=0.005)
    assert nf["kirk"]["periods_s"] == pytest.approx(_api_eq8_periods(), rel=1e-9)
    assert nf["kirk"]["frequencies_hz"] == pytest.approx(
        [1 / p for p in _api_eq8_periods()], rel=1e-9
    )
    assert nf["tension_ratio"] == pytest.approx(1.95, abs=0.005)
    assert nf["top_tension_kN"] == pytest.approx(1.927e5 * LBF / 1e3, rel=1e-9)
    sweep = nf["sweep"]
    assert sweep["tension_ratios"] == [1.0, 1.2, 1.4, 1.6, 1.8, 1.95, 2.0]
    weight = _baseline("api2j-500-20-1")["properties"]["riser_weight_kN"]
    assert sweep["top_tensions_kN"] == pytest.approx([r * weight for r in sweep["tension_ratios"]])
    for ratio, row in zip(sweep["tension_ratios"], sweep["kirk"]["periods_s"], strict=True):
        assert row == pytest.approx(_api_eq8_periods(ratio), rel=1e-9)
    for method in ("fe", "power_series"):
        assert sweep[method]["periods_s"][0][:4] == pytest.approx(
            [16.1, 6.5, 3.56, 2.22], rel=0.0035
        )


def test_api2j_frequency_domain_sources():
    """Kirk et al. (1979) for T_r = 1.95: first-mode resonance at 9.13 s and second at 4.3 s
    (kirk's uncoupled periods, 2 %); the top moves by the 15 ft offset plus the 2 ft surge;
    a constant-tension tensioner on a pinned riser has no dynamic tension."""
    fd = _baseline("api2j-500-20-1")["frequency_domain"]
    periods = fd["kirk"]["natural_periods_s"]
    assert periods[0] == pytest.approx(9.13, rel=0.02)
    assert periods[1] == pytest.approx(4.3, rel=0.02)
    assert fd["kirk"]["modes"] == 4 == len(periods)
    props = _baseline("api2j-500-20-1")["properties"]
    for method in ("fe", "kirk"):
        m = fd[method]
        assert m["max_displacement_m"] == pytest.approx(17 * FT, rel=1e-9)
        assert m["max_effective_tension_amplitude_kN"] == 0.0
        assert m["max_effective_tension_kN"] == pytest.approx(
            props["top_effective_tension_kN"], rel=1e-12
        )
        assert m["min_effective_tension_kN"] == pytest.approx(
            props["bottom_effective_tension_kN"], rel=1e-12
        )
    assert fd["method"] == "fe" and fd["wave_components"] == 1
    assert fd["max_displacement_m"] == fd["fe"]["max_displacement_m"]


@pytest.mark.parametrize("stem", ["drillship-1500m", "mining-riser-5000m"])
def test_random_sea_frequency_domain_sources(stem):
    """No vessel motion: no heave, no dynamic tension; the totals are the static tensions."""
    fd = _baseline(stem)["frequency_domain"]
    props = _baseline(stem)["properties"]
    assert fd["max_effective_tension_amplitude_kN"] == 0.0
    assert fd["max_effective_tension_kN"] == pytest.approx(
        props["top_effective_tension_kN"], rel=1e-12
    )
    assert fd["min_effective_tension_kN"] == pytest.approx(
        props["min_effective_tension_kN"], rel=1e-9
    )
    assert fd["wave_components"] == 200 and fd["method"] == "fe"
    assert fd["storm_duration_s"] == 10800.0


def test_mining_risk_frequency_domain_settings():
    """The Monte Carlo case's per-sample settings: 40 components, fe, the default 3 h storm; the
    vessel heaves (Capytaine RAOs of the box, issue 18), so the hanging riser's top tension
    varies (issue 9)."""
    fd = _baseline("mining-riser-5000m-risk")["frequency_domain"]
    props = _baseline("mining-riser-5000m-risk")["properties"]
    assert fd["wave_components"] == 40 and fd["method"] == "fe"
    assert fd["storm_duration_s"] == 10800.0
    assert fd["max_effective_tension_kN"] > props["top_effective_tension_kN"]


def test_mining_capytaine_raos_are_the_scripts_hull():
    """cases/mining-riser-5000m-raos.nc holds the hull of cases/capytaine_mining_raos.py (Wang
    et al. Table 2: 227 x 40 x 13.2 m, 68,000 t; radii 0.34 B, 0.25 L, 0.26 L) and, by hand:
    heave stiffness rho g L B; roll stiffness rho g (I_wp + V z_B) - m g z_G of the box
    (V = L B T, z_B = -T/2, z_G = KG - T), where Capytaine's one-point (centroid) rule over the
    10 panels across the beam gives I_wp = L B^3 / 12 (1 - 1/10^2), 1 % below the exact
    waterplane inertia (2 % of the roll stiffness); the mass matrix m, m (k_xx^2 + z_G^2) in roll; in 40 s waves (lambda = 11 L) the
    box heaves with the sea, 1 m/m within 5 %; the case reads the file."""
    from scipy.io import netcdf_file

    with netcdf_file(CASES / "mining-riser-5000m-raos.nc", "r", mmap=False) as f:
        attrs = {k: v.decode() if isinstance(v, bytes) else v for k, v in f._attributes.items()}
        stiffness = np.array(f.variables["hydrostatic_stiffness"].data, dtype=float)
        inertia = np.array(f.variables["inertia_matrix"].data, dtype=float)
        omega = np.array(f.variables["omega"].data, dtype=float)
        rao = np.array(f.variables["RAO"].data, dtype=float)
    assert float(attrs["mass_kg"]) == 68_000e3 and float(attrs["kg_m"]) == 11.0
    assert attrs["radii_of_gyration_m"].split() == ["13.6", "56.75", "59.02"]
    rho, g, length, beam, draught, mass = 1030.0, 9.80665, 227.0, 40.0, 13.2, 68_000e3
    z_g = 11.0 - draught
    assert stiffness[2, 2] == pytest.approx(rho * g * length * beam, rel=1e-6)
    volume = length * beam * draught
    waterplane = length * beam**3 / 12 * (1 - 1 / 10**2)
    roll = rho * g * (waterplane - volume * draught / 2) - mass * g * z_g
    assert stiffness[3, 3] == pytest.approx(roll, rel=1e-6)
    assert inertia[0, 0] == mass
    assert inertia[3, 3] == pytest.approx(mass * (13.6**2 + z_g**2), rel=1e-12)
    longest = int(np.argmin(omega))
    assert 2 * math.pi / omega[longest] == 40.0
    heave = np.hypot(rao[0, longest, :, 2], rao[1, longest, :, 2])
    assert np.all(np.abs(heave - 1.0) < 0.05)
    raos = load_case(CASES / "mining-riser-5000m-risk.yaml").case.vessel.motion.raos
    assert raos.source == "mining-riser-5000m-raos.nc" and raos.headings.size == 24


def test_catenary_mooring_closed_form():
    """The chain's static baseline values against the elastic catenary with a grounded length
    (Irvine 1981; Jonkman 2007), from the case data by hand: 0.5 % (issue 8)."""
    from riser_cli.numerics.catenary import solve_catenary

    d = 0.076
    mass = 19.9e3 * d**2
    w = G * (mass - 1025.0 * math.pi / 4 * (1.8 * d) ** 2)
    ea = (5.40 - 0.0040 * 76) * 1e10 * 2 * math.pi / 4 * d**2
    sol = solve_catenary(1000.0, 280.0, 1100.0, w, ea)
    lm = _baseline("catenary-mooring")["lumped_mass"]
    assert lm["static_top_tension_kN"] == pytest.approx(sol.fairlead_tension / 1e3, rel=5e-3)
    assert lm["static_horizontal_tension_kN"] == pytest.approx(
        sol.horizontal_tension / 1e3, rel=5e-3
    )
    assert lm["touchdown_arc_length_m"] == pytest.approx(sol.suspended_length, rel=5e-3)
    assert lm["static_bottom_effective_tension_kN"] == pytest.approx(
        sol.horizontal_tension / 1e3, rel=5e-3
    )


def test_lazy_wave_published_statics():
    """The lazy-wave cable's static hang-off tension 9.32 kN and horizontal tension 1.33 kN
    (Lozon et al. 2025 cable as solved by CableDyn, which agrees with OrcaFlex; quoted to 3
    digits): within the rounding plus 0.5 %."""
    lm = _baseline("lazy-wave-flexible")["lumped_mass"]
    assert lm["static_top_tension_kN"] == pytest.approx(9.32, rel=5e-3)
    assert lm["static_horizontal_tension_kN"] == pytest.approx(1.33, rel=8e-3)


def test_api2j_time_domain_hand_calculation():
    """Time-domain values of the API 2J case that follow from the data and the documented
    defaults (docs/time_domain.md), independent of the solver."""
    td = _baseline("api2j-500-20-1")["time_domain"]
    props = _baseline("api2j-500-20-1")["properties"]
    # constant tensioner: the effective tension keeps its static extremes
    assert td["max_effective_tension_kN"] == pytest.approx(1.927e5 * LBF / 1e3, rel=1e-9)
    assert td["min_effective_tension_kN"] == pytest.approx(
        props["bottom_effective_tension_kN"], rel=1e-12
    )
    # the top moves to the 15 ft offset plus the 2 ft surge amplitude (sampled every 0.1 s of
    # a 9 s period: the sampled peak is low by at most 2 ft (1 - cos(pi 0.1 / 9)) = 0.4 mm)
    assert td["max_displacement_m"] == pytest.approx(17 * FT, abs=4e-4)
    assert td["ramp_duration_s"] == pytest.approx(2 * 9.0)
    # the default window starts after the ramp and the estimated decay of the start-up
    # vibration (at most 50 periods) and lasts 10 periods (to the step)
    assert td["ramp_duration_s"] < td["statistics_start_s"] <= td["ramp_duration_s"] + 50 * 9.0
    assert td["duration_s"] == pytest.approx(td["statistics_start_s"] + 10 * 9.0, abs=0.1)
    assert td["statistics_end_s"] == td["duration_s"]
    assert td["time_step_s"] == pytest.approx(min(0.1, 9.0 / 50))
    assert td["steps"] == round(td["duration_s"] / td["time_step_s"])
    assert (td["scheme"], td["spatial"]) == ("implicit", "finite_element")


def test_api2j_lumped_mass_sources():
    """The lumped-mass analysis of the API 2J case against the case's other analyses and by
    hand: static maximum bending stress within 0.3 % of analyses.static (issue 8 asks 3 %) and
    its end angles within 0.5 %; the static top force is the tensioner's 1.927e5 lbf combined
    with the horizontal tension; the statistics window is the default ramp of two 9 s periods
    to the 120 s duration; the API RP 16Q utilisation is the mean lower angle over 2 deg."""
    base = load_baseline(CASES / "expected" / "api2j-500-20-1" / "summary.json")
    lm, static = base["analyses"]["lumped_mass"], base["analyses"]["static"]
    assert lm["static_max_bending_stress_MPa"] == pytest.approx(
        static["max_bending_stress_MPa"], rel=3e-3
    )
    assert lm["static_top_angle_deg"] == pytest.approx(static["top_angle_deg"], rel=5e-3)
    assert lm["static_bottom_angle_deg"] == pytest.approx(static["bottom_angle_deg"], rel=5e-3)
    top = 1.927e5 * LBF / 1e3
    assert lm["static_top_tension_kN"] == pytest.approx(
        math.hypot(top, lm["static_horizontal_tension_kN"]), rel=1e-6
    )
    assert lm["statistics_start_time_s"] == pytest.approx(18.0)
    assert lm["statistics_end_time_s"] == pytest.approx(120.0)
    check = base["checks"]["api_rp_16q"]
    # the mean lower angle over 2 deg governs: at least the static angle (static,
    # frequency-domain and lumped-mass statics agree within mesh noise, 0.1 %); the time
    # domain's mean over its window may be larger (the mean drift of quadratic drag)
    assert check["governing_criterion"] == "lower_mean_angle"
    assert check["max_utilisation"] >= lm["static_bottom_angle_deg"] / 2.0 * (1 - 1e-3)
    if check["governing_analysis"] != "time_domain":
        assert check["max_utilisation"] == pytest.approx(
            lm["static_bottom_angle_deg"] / 2.0, rel=1e-3
        )
    assert lm["wave_components"] == 1  # a regular wave
    for stem in ("catenary-mooring", "lazy-wave-flexible"):
        assert _baseline(stem)["lumped_mass"]["wave_components"] == 0  # no waves


def _time_domain_defaults(td, duration, wave_period):
    """The timing of a time-domain run in a random sea from the documented defaults."""
    assert td["duration_s"] == pytest.approx(duration)
    assert td["ramp_duration_s"] == pytest.approx(2 * wave_period)
    assert td["statistics_start_s"] == td["ramp_duration_s"]
    assert td["statistics_end_s"] == td["duration_s"]
    assert td["time_step_s"] == pytest.approx(min(0.1, wave_period / 2 / 50))
    assert td["steps"] == round(td["duration_s"] / td["time_step_s"])
    assert (td["scheme"], td["spatial"]) == ("implicit", "finite_element")


def test_drillship_time_domain_hand_calculation():
    """The drillship riser in its JONSWAP sea (Tp 10 s), no vessel motion: no heave, so the
    linear tensioner holds the top tension (7000 kN) and the bottom keeps its static tension;
    the largest displacement is the 5 m offset at the top; timing from the defaults."""
    td = _baseline("drillship-1500m")["time_domain"]
    props = _baseline("drillship-1500m")["properties"]
    _time_domain_defaults(td, 620.0, 10.0)
    assert td["max_effective_tension_kN"] == pytest.approx(7000.0, rel=1e-9)
    assert td["min_effective_tension_kN"] == pytest.approx(
        props["min_effective_tension_kN"], rel=1e-9
    )
    assert td["max_displacement_m"] == pytest.approx(5.0, rel=1e-9)


def test_mining_time_domain_hand_calculation():
    """The mining riser in its JONSWAP sea (Tp 10 s), no vessel motion: the hanging string's
    tension does not change (no heave acceleration), so its extremes are the static top and
    bottom tensions of the properties analysis (the buffer's weight in water at the bottom)."""
    td = _baseline("mining-riser-5000m")["time_domain"]
    props = _baseline("mining-riser-5000m")["properties"]
    _time_domain_defaults(td, 320.0, 10.0)
    assert td["max_effective_tension_kN"] == pytest.approx(
        props["top_effective_tension_kN"], rel=1e-9
    )
    assert td["min_effective_tension_kN"] == pytest.approx(
        props["bottom_effective_tension_kN"], rel=1e-9
    )


def test_api2j_lumped_mass_and_time_domain_agree_within_10_percent():
    """Issue 8: the 3-D lumped-mass model against the beam-column time domain on the bundled
    API 2J case (regular 20 ft wave, 2 ft surge, current, 15 ft offset). Both integrate the
    nonlinear drag of the relative velocity in time, so unlike the linearised frequency domain
    both carry its higher harmonics and the maxima are comparable: within 10 % (issue 8's
    tolerance; the models differ in bending (segments with rotational springs against Hermite
    elements), in axial stiffness (elastic against inextensible) and in the top's flex joint).
    Measured: bending stress 26.09 / 24.94 MPa (4.6 %), bottom angle 3.583 / 3.566 deg
    (0.5 %), top angle 1.663 / 1.545 deg (7.6 %), von Mises 54.9 / 58.5 MPa (6.3 %), minimum
    tension 417.5 / 418.6 kN (0.3 %) (the lumped-mass model also takes the vertical wave
    kinematics, the beam model the horizontal ones only). The values are the baseline's, which `riser check`
    recomputes in CI (test_matches_baseline)."""
    analyses = _baseline("api2j-500-20-1")
    lm, td = analyses["lumped_mass"], analyses["time_domain"]
    for key in (
        "max_bending_stress_MPa",
        "max_bottom_angle_deg",
        "max_top_angle_deg",
        "max_von_mises_stress_MPa",
        "min_effective_tension_kN",
        "max_effective_tension_kN",
    ):
        assert lm[key] == pytest.approx(td[key], rel=0.10), key


def test_drillship_api_rp_16q_tensions_by_hand():
    """The drill ship's API RP 16Q entry: the top tension compared is the case's 7000 kN, and
    with no vessel heave the frequency domain's maximum tension is that static top tension."""
    base = load_baseline(CASES / "expected" / "drillship-1500m" / "summary.json")
    assert base["checks"]["api_rp_16q"]["top_tension_kN"] == pytest.approx(7000.0, rel=1e-12)
    fd = base["analyses"]["frequency_domain"]
    assert fd["max_effective_tension_kN"] == pytest.approx(7000.0, rel=1e-9)


def test_production_riser_viv_by_hand():
    """The production riser's VIV inputs and its wave + VIV fatigue (Miner's sum)."""
    import numpy as np

    from tests.regression.bundled import bundled_api_run

    base = load_baseline(CASES / "expected" / "production-riser-1500m-viv" / "summary.json")
    # effective weight: steel + oil - displaced water, 10.75 x 9.25 in and the 12.75 in stress
    # joint, 15 m of the straked joints in air
    rho_s, rho_o, rho_w = 7850.0, 800.0, 1025.0
    od, od_sj, bore = 10.75 * INCH, 12.75 * INCH, 9.25 * INCH

    def area(d: float) -> float:
        return math.pi / 4.0 * d**2

    air = G * (rho_s * (area(od) - area(bore)) + rho_o * area(bore))
    wet = air - G * rho_w * area(od)
    joint = G * (rho_s * (area(od_sj) - area(bore)) + rho_o * area(bore) - rho_w * area(od_sj))
    weight = 15.0 * air + 1485.0 * wet + 15.0 * joint
    props = base["analyses"]["properties"]
    assert props["riser_weight_kN"] == pytest.approx(weight / 1e3, rel=1e-6)
    assert props["tension_ratio"] == pytest.approx(2000e3 / weight, rel=1e-6)
    viv = base["analyses"]["viv"]
    assert viv["method"] == "modal"
    assert viv["modes"] == 100
    assert viv["elements"] == 10 * 100  # the default 10 elements per mode
    assert viv["surface_speed_m_s"] == pytest.approx(1.0)  # the table at depth 0
    assert viv["current_distribution"] == 4
    assert viv["drag_amplification_applied_to"] == ["static", "frequency_domain"]
    assert [row["surface_speed_m_s"] for row in viv["sweep"]] == pytest.approx(
        [0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.5]
    )
    fatigue = base["checks"]["fatigue"]
    assert fatigue["viv_damage_included"] is True
    assert fatigue["governing_analysis"] == "combined"
    # Miner: the damage rates of the wave (frequency domain, dirlik) and the VIV (modal)
    # assessments add at the governing station
    run = bundled_api_run(CASES / "production-riser-1500m-viv.yaml")
    check = run.checks.fatigue
    by_name = {a.analysis: a for a in check.assessments}
    wave, vivs = by_name["frequency_domain"], by_name["viv"]
    s = fatigue["governing_arc_length_m"]
    rate = np.interp(s, wave.arc_length, wave.method("dirlik").damage_rate) + np.interp(
        s, vivs.arc_length, vivs.method("modal").damage_rate
    )
    assert fatigue["min_fatigue_life_yr"] == pytest.approx(
        1.0 / (rate * 365.25 * 86400.0), rel=1e-6
    )
    # the strakes' drag on the straked section: 0.1 x 1.0 + 0.9 x 1.6; the properties run
    # before the VIV, the static analysis after it with the amplified drag (at least Cd0)
    plain = run.results["properties"].line
    straked = plain.mesh.midpoints < 315.0
    assert plain.drag_coefficient[straked] == pytest.approx(1.54)
    assert plain.drag_coefficient[~straked] == pytest.approx(1.0)
    amplified = run.results["static"].first.line
    mids = amplified.mesh.midpoints
    factor = amplified.drag_coefficient / np.where(mids < 315.0, 1.54, 1.0)
    assert factor.min() >= 1.0 - 1e-12
    # the VIV's Cd/Cd0 profile (on its own stations) read at the static elements' midpoints
    assert factor.max() == pytest.approx(viv["max_drag_amplification"], rel=0.02)


def test_ttr_tlp_by_hand():
    """The TLP production riser by hand: weight, the tensioner-restrained thermal and end-cap
    tension change, wall tension from the pressures, Lame hoop stress, set-down, DNV burst."""
    import numpy as np

    from tests.regression.bundled import bundled_api_run

    base = load_baseline(CASES / "expected" / "ttr-tlp-1000m" / "summary.json")
    props = base["analyses"]["properties"]
    rho_s, rho_o, rho_w, e_mod = 7850.0, 800.0, 1025.0, 207e9
    bore = 9.25 * INCH  # the same bore in every joint (10.75 - 2 x 0.75, 11.75 - 2 x 1.25)
    od_tj, od_pj, od_sj = 11.75 * INCH, 10.75 * INCH, 14.75 * INCH
    a_i = math.pi / 4.0 * bore**2

    def area(d: float) -> float:
        return math.pi / 4.0 * d**2

    # stress joint: OD linear from 10.75 to 14.75 in over 20 m; the mean of D^2 of a linear D
    # is (D1^2 + D1 D2 + D2^2) / 3
    mean_ao_sj = math.pi / 4.0 * (od_pj**2 + od_pj * od_sj + od_sj**2) / 3.0
    air_tj = G * (rho_s * (area(od_tj) - a_i) + rho_o * a_i)
    wet_tj = air_tj - G * rho_w * area(od_tj)
    wet_pj = G * (rho_s * (area(od_pj) - a_i) + rho_o * a_i - rho_w * area(od_pj))
    wet_sj = G * (rho_s * (mean_ao_sj - a_i) + rho_o * a_i - rho_w * mean_ao_sj)
    # the top 15 m (tensioner ring at +15 m to MWL) in air
    weight = 15.0 * air_tj + 15.0 * wet_tj + 965.0 * wet_pj + 20.0 * wet_sj
    assert props["riser_weight_kN"] == pytest.approx(weight / 1e3, rel=1e-6)
    assert props["riser_length_m"] == pytest.approx(1015.0)
    assert props["bottom_mass_weight_kN"] == 0.0

    # compliance integral ds / EA: uniform joints L / (E A_s); along the taper
    # A_s = pi/4 (D^2 - d^2) with D linear, integral dD / (D^2 - d^2) = ln((D-d)/(D+d)) / 2d
    def taper_integral(d1: float, d2: float) -> float:
        def f(d: float) -> float:
            return math.log((d - bore) / (d + bore)) / (2.0 * bore)

        return 20.0 / (d2 - d1) * (f(d2) - f(d1)) / (math.pi / 4.0)

    compliance = (
        30.0 / (e_mod * (area(od_tj) - a_i))
        + 965.0 / (e_mod * (area(od_pj) - a_i))
        + taper_integral(od_pj, od_sj) / e_mod
    )
    k_tensioner = 100e3
    k_series = 1.0 / (compliance + 1.0 / k_tensioner)
    # free strain: thermal (70 - 4 degC) on all 1015 m, and the Poisson / end-cap term of the
    # 20 MPa surface pressure, (1 - 2 nu) p A_i / EA, with the bore area the same everywhere
    p_op, alpha, d_temp, nu = 20e6, 1.17e-5, 66.0, 0.3
    free = alpha * d_temp * 1015.0 + (1.0 - 2.0 * nu) * p_op * a_i * compliance
    change = -k_series * free
    assert props["operating_tension_change_kN"] == pytest.approx(change / 1e3, rel=1e-6)
    top = 1500e3 + change
    bottom = top - weight
    assert props["top_effective_tension_kN"] == pytest.approx(top / 1e3, rel=1e-6)
    assert props["bottom_effective_tension_kN"] == pytest.approx(bottom / 1e3, rel=1e-6)
    assert props["min_effective_tension_kN"] == pytest.approx(bottom / 1e3, rel=1e-6)
    assert props["tension_ratio"] == pytest.approx(top / weight, rel=1e-6)
    # T_wall = T_eff + p_i A_i - p_o A_o: 20 MPa and no sea at the top (+15 m); at the
    # wellhead the oil's head over 1015 m and the sea's over 1000 m, on the stress joint's OD
    assert props["top_wall_tension_kN"] == pytest.approx((top + p_op * a_i) / 1e3, rel=1e-6)
    p_i_bottom = p_op + rho_o * G * 1015.0
    p_o_bottom = rho_w * G * 1000.0
    assert props["bottom_wall_tension_kN"] == pytest.approx(
        (bottom + p_i_bottom * a_i - p_o_bottom * area(od_sj)) / 1e3, rel=1e-6
    )
    analyses = base["analyses"]
    for label in ("near", "far", "cross"):
        static = analyses[f"static_{label}"]
        assert static["top_effective_tension_kN"] == pytest.approx(top / 1e3, rel=1e-6)
        assert static["bottom_effective_tension_kN"] == pytest.approx(bottom / 1e3, rel=1e-6)
    assert analyses["natural_frequency"]["top_tension_kN"] == pytest.approx(top / 1e3, rel=1e-6)
    assert analyses["natural_frequency"]["tension_ratio"] == pytest.approx(top / weight, rel=1e-6)

    # near, far and cross: 6 % of 1000 m; far with the current (heading 0), near against it,
    # cross 90 deg to its left; the TLP on 960 m tendons sets down by l - sqrt(l^2 - x^2)
    offsets = analyses["load_cases"]
    assert {k: v["offset_m"] for k, v in offsets.items()} == pytest.approx(
        {"near": 60.0, "far": 60.0, "cross": 60.0}
    )
    assert {k: v["heading_deg"] for k, v in offsets.items()} == pytest.approx(
        {"near": 180.0, "far": 0.0, "cross": 90.0}
    )
    set_down = 960.0 - math.sqrt(960.0**2 - 60.0**2)
    for label in ("near", "far", "cross"):
        for name in ("frequency_domain", "time_domain"):
            assert analyses[f"{name}_{label}"]["set_down_m"] == pytest.approx(set_down, rel=1e-9)

    # design pressure 5000 psi, incidental 1.1 x; API RP 2RD extreme: C_f 1.2 x 2/3 x SMYS
    checks = base["checks"]
    psi = LBF / INCH**2
    assert checks["dnv_st_f201"]["design_pressure_MPa"] == pytest.approx(5000 * psi / 1e6)
    assert checks["dnv_st_f201"]["incidental_pressure_MPa"] == pytest.approx(5500 * psi / 1e6)
    assert checks["dnv_st_f201"]["safety_class_factor"] == pytest.approx(1.26)
    assert checks["api_rp_2rd"]["design_factor"] == pytest.approx(1.2)
    assert checks["api_rp_2rd"]["allowable_stress_MPa"] == pytest.approx(1.2 * 2 / 3 * 555.0)

    run = bundled_api_run(CASES / "ttr-tlp-1000m.yaml")
    # Lame hoop stress at the inner fibre at the top, 20 MPa inside, none outside:
    # p (r_o^2 + r_i^2) / (r_o^2 - r_i^2); the analyses' stresses take the nominal wall
    stresses = run.results["static_far"].first.stresses
    ro2, ri2 = (od_tj / 2.0) ** 2, (bore / 2.0) ** 2
    assert stresses.hoop_inner[0] == pytest.approx(p_op * (ro2 + ri2) / (ro2 - ri2), rel=1e-9)
    # DNV-ST-F201 burst at the top on t1 = t (1 - 0.125) - 3 mm, the incidental pressure and
    # no sea: p_b = 2/sqrt(3) 2 t1 / (D - t1) min(f_y, f_u / 1.15), f = (SMYS - 12 MPa) 0.96
    t1 = 1.25 * INCH * (1.0 - 0.125) - 0.003
    f_y, f_u = (555e6 - 12e6) * 0.96, (625e6 - 12e6) * 0.96
    p_b = 2.0 / math.sqrt(3.0) * 2.0 * t1 / (od_tj - t1) * min(f_y, f_u / 1.15)
    (dnv,) = [code for code in run.checks.codes if code.code == "dnv_st_f201"]
    properties = next(r for r in dnv.results if r.analysis == "properties")
    burst = next(c for c in properties.criteria if c.name == "burst")
    assert properties.arc_length[0] == 0.0
    assert burst.utilisation[0] == pytest.approx(5500 * psi / (p_b / (1.15 * 1.26)), rel=1e-9)

    # the production joints' wall (t1 = 0.75 in x 0.875 - 3 mm) at s = 30 m, 15 m below MWL:
    # the oil's head (800 kg/m3 from +15 m) grows slower with depth than the sea's, so the
    # burst load p_li - p_e is largest at the top of the joints, which governs the check
    def burst_at(s_m: float, od: float, wall: float) -> float:
        t1_ = wall * (1.0 - 0.125) - 0.003
        z = 15.0 - s_m
        load = 5500 * psi + rho_o * G * (15.0 - z) - rho_w * G * max(0.0, -z)
        resistance = 2.0 / math.sqrt(3.0) * 2.0 * t1_ / (od - t1_) * min(f_y, f_u / 1.15)
        return load / (resistance / (1.15 * 1.26))

    expected = burst_at(30.0, od_pj, 0.75 * INCH)
    assert checks["dnv_st_f201"]["max_utilisation"] == pytest.approx(expected, rel=1e-9)
    assert checks["dnv_st_f201"]["governing_arc_length_m"] == pytest.approx(30.0)
    assert checks["dnv_st_f201"]["governing_criterion"] == "burst"
    # at the stress joint's top (s = 995 m) its local wall, 0.75 in, and 12.5 % of that wall
    top_of_joint = int(np.argmin(np.abs(np.asarray(properties.arc_length) - 995.0)))
    assert properties.arc_length[top_of_joint] == pytest.approx(995.0)
    assert burst.utilisation[top_of_joint] == pytest.approx(
        burst_at(995.0, od_pj, 0.75 * INCH), rel=1e-9
    )


def _scr_semi_hand():
    """The SCR case's pipe and its elastic catenary at the 12 deg hang-off angle, by hand.

    One uniform pipe (the four sections differ in their S-N curve only), 10.75 x 0.875 in
    steel with 700 kg/m3 oil, hung 20 m below MWL in 1500 m of water. With V = H / tan(angle)
    at the top and V = 0 at the touch-down point, the elastic catenary (Irvine 1981 eqs
    2.7-2.8, integrated over the suspended length V / w) has the drop
    Z = H / w (1 / sin(angle) - 1) + H^2 / (2 EA w tan(angle)^2): a quadratic in H.
    """
    d_o, t = 10.75 * INCH, 0.875 * INCH
    d_i = d_o - 2 * t
    a_o, a_i = math.pi / 4 * d_o**2, math.pi / 4 * d_i**2
    a_s = a_o - a_i
    w = G * (7850.0 * a_s + 700.0 * a_i - 1025.0 * a_o)  # effective weight [N/m]
    ea = 207e9 * a_s
    angle = math.radians(12.0)
    height = 1500.0 - 20.0
    qa = 1.0 / (2.0 * ea * w * math.tan(angle) ** 2)
    qb = (1.0 / math.sin(angle) - 1.0) / w
    h = (-qb + math.sqrt(qb**2 + 4.0 * qa * height)) / (2.0 * qa)
    v = h / math.tan(angle)
    suspended = v / w  # unstretched arc length to the touch-down point
    layback = h / w * math.asinh(v / h) + h * suspended / ea + (2150.0 - suspended) * (1 + h / ea)
    # the drop of the solution, integrated directly: it must be the height of the top
    drop = h / w * (math.sqrt(1.0 + (v / h) ** 2) - 1.0) + v * suspended / (2.0 * ea)
    assert drop == pytest.approx(height, rel=1e-12)
    return {
        "d_o": d_o, "t": t, "a_i": a_i, "a_o": a_o, "w": w, "h": h, "v": v,
        "top_tension": math.hypot(h, v), "suspended": suspended, "layback": layback,
    }  # fmt: skip


def test_scr_semi_catenary_closed_form():
    """The hang-off angle's top tension, layback, horizontal tension and touch-down point
    against the closed-form elastic catenary (_scr_semi_hand): the case layer's catenary
    (properties top tension, layback) to 1e-6; the lumped-mass statics, which add the pipe's
    bending stiffness and the sea-bed springs, give the top tension within 0.1 % (measured
    8e-5), the horizontal tension within 0.1 % (measured 3e-4), the angle within 0.01 deg
    (measured 0.003 deg) and the touch-down point within 10 m (measured 3.6 m beyond the
    catenary's 1827.1 m: EI shifts it by about the boundary-layer length sqrt(EI / H) = 8.4 m,
    docs/lumped_mass.md)."""
    hand = _scr_semi_hand()
    base = _baseline("scr-semi-1500m")
    props, lm = base["properties"], base["lumped_mass"]
    assert props["top_effective_tension_kN"] == pytest.approx(hand["top_tension"] / 1e3, rel=1e-6)
    assert lm["layback_m"] == pytest.approx(hand["layback"], rel=1e-6)
    assert lm["static_top_tension_kN"] == pytest.approx(hand["top_tension"] / 1e3, rel=1e-3)
    assert lm["static_horizontal_tension_kN"] == pytest.approx(hand["h"] / 1e3, rel=1e-3)
    assert lm["static_bottom_effective_tension_kN"] == pytest.approx(hand["h"] / 1e3, rel=1e-3)
    assert lm["top_angle_deg"] == pytest.approx(12.0, abs=0.01)
    assert lm["touchdown_arc_length_m"] == pytest.approx(hand["suspended"], abs=10.0)
    # the shortest fatigue life is in the touch-down zone (the D-curve section, 1600-2050 m)
    assert 1600.0 < lm["min_fatigue_life_arc_length_m"] < 2050.0
    assert abs(lm["min_fatigue_life_arc_length_m"] - hand["suspended"]) < 30.0


def test_scr_semi_weight_and_wall_tension_by_hand():
    """Effective weight per length g (steel + oil - displaced water) = 1041.4 N/m over the
    2150 m (properties.riser_weight_kN), and the wall tension at the hang-off from the
    effective tension and the pressures, T_wall = T_eff + p_i A_i - p_o A_o with p_i the
    15 MPa operating pressure and p_o the sea's at 20 m (1e-6)."""
    hand = _scr_semi_hand()
    props = _baseline("scr-semi-1500m")["properties"]
    assert hand["w"] == pytest.approx(1041.35, abs=0.01)
    assert props["riser_length_m"] == pytest.approx(5 + 1595 + 450 + 100)
    assert props["riser_weight_kN"] == pytest.approx(hand["w"] * 2150.0 / 1e3, rel=1e-6)
    p_o = 1025.0 * G * 20.0
    wall = hand["top_tension"] + 15e6 * hand["a_i"] - p_o * hand["a_o"]
    assert props["top_wall_tension_kN"] == pytest.approx(wall / 1e3, rel=1e-6)
    assert props["bottom_mass_weight_kN"] == 0.0


def test_scr_semi_design_checks_by_hand():
    """DNV-ST-F201 burst at the hang-off, where the net bursting pressure is largest (the oil
    is lighter than the sea, so p_i - p_e falls with depth): (p_li - p_e) gamma_m gamma_SC /
    p_b(t1), p_li = 1.1 x 25 MPa, t1 = t (1 - 0.125) - 3 mm, p_b = 2/sqrt(3) 2 t1 / (D - t1)
    min(f_y, f_u / 1.15) with f = 0.96 x (448, 531) MPa, gamma_m 1.15, gamma_SC 1.26 (safety
    class high); it governs the check. API RP 2RD operating limits on the corroded wall
    (bore side): sigma_a = 2/3 x 448 MPa, T_lim = A sigma_a, M_lim = Z sigma_a. Fatigue: the
    required life DFF x design life = 10 x 25 years (1e-9)."""
    hand = _scr_semi_hand()
    checks = load_baseline(CASES / "expected" / "scr-semi-1500m" / "summary.json")["checks"]
    d_o, t = hand["d_o"], hand["t"]
    t1 = t * (1 - 0.125) - 3e-3
    f_y, f_u = 0.96 * 448e6, 0.96 * 531e6
    p_b = 2 / math.sqrt(3) * 2 * t1 / (d_o - t1) * min(f_y, f_u / 1.15)
    p_e = 1025.0 * G * 20.0
    burst = (1.1 * 25e6 - p_e) * 1.15 * 1.26 / p_b
    dnv = checks["dnv_st_f201"]
    assert dnv["max_utilisation"] == pytest.approx(burst, rel=1e-6)
    assert (dnv["governing_criterion"], dnv["governing_arc_length_m"]) == ("burst", 0.0)
    assert dnv["safety_class_factor"] == pytest.approx(1.26)
    assert dnv["design_pressure_MPa"] == pytest.approx(25.0)
    assert dnv["incidental_pressure_MPa"] == pytest.approx(27.5)
    api = checks["api_rp_2rd"]
    sigma_a = 2 / 3 * 448e6
    d_c = d_o - 2 * (t - 3e-3)
    area = math.pi / 4 * (d_o**2 - d_c**2)
    modulus = math.pi / 32 * (d_o**4 - d_c**4) / d_o
    assert api["allowable_stress_MPa"] == pytest.approx(sigma_a / 1e6, rel=1e-9)
    assert api["tension_limit_kN"] == pytest.approx(area * sigma_a / 1e3, rel=1e-9)
    assert api["moment_limit_kNm"] == pytest.approx(modulus * sigma_a / 1e3, rel=1e-9)
    assert api["design_factor"] == 1.0
    fatigue = checks["fatigue"]
    assert fatigue["required_life_yr"] == pytest.approx(250.0, rel=1e-9)
    assert (fatigue["design_fatigue_factor"], fatigue["design_life_yr"]) == (10.0, 25.0)
    assert fatigue["sea_states"] == 4
    assert fatigue["max_utilisation"] == pytest.approx(250.0 / fatigue["min_fatigue_life_yr"])


def test_scr_semi_lumped_mass_settings_by_hand():
    """The window and loading of the case: 600 s after a 60 s ramp, 60 wave components."""
    lm = _baseline("scr-semi-1500m")["lumped_mass"]
    assert (lm["statistics_start_time_s"], lm["statistics_end_time_s"]) == (60.0, 600.0)
    assert lm["wave_components"] == 60


def test_illustrative_semi_raos_are_the_scripts_output():
    """The CSV is what cases/illustrative_semi_raos.py writes; in long waves (200 s) the semi
    follows the sea (heave 1 m/m, surge the particle orbit -i, 1 %); the heave natural period
    of the chosen hull, 2 pi sqrt((V + Ca V_p) / (g A_w)), is 20.0 s by hand; near the
    cancellation period, 2 pi sqrt((1 + Ca) V_p / (g A_w)) = 17.8 s in long-wave terms, the
    heave RAO has its minimum between 10 s and the resonance."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("semi", CASES / "illustrative_semi_raos.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert (CASES / "scr-semi-1500m-raos.csv").read_text() == module.table_text()
    volume = 4 * 16.0**2 * 21.0 + 9.0 * 16.0 * 4 * 70.0
    assert 2 * math.pi * math.sqrt((volume + 40320.0) / (G * 1024.0)) == pytest.approx(
        20.04, abs=0.01
    )
    assert module.HEAVE_PERIOD == pytest.approx(20.04, abs=0.01)
    r = module.raos(180.0, np.array([200.0]))[0]
    assert abs(r[2]) == pytest.approx(1.0, rel=1e-2)
    assert r[0] == pytest.approx(1j, rel=1e-2)  # heading 180: the orbit along -x
    assert np.abs(r[3:]).max() == 0.0
    cancellation = 2 * math.pi * math.sqrt(2 * 40320.0 / (G * 1024.0))
    periods = np.linspace(10.0, 19.0, 91)
    heave = np.abs(module.raos(180.0, periods)[:, 2])
    assert abs(periods[np.argmin(heave)] - cancellation) < 1.0


def _grounded_catenary(span: float, height: float, length: float, w: float, ea: float):
    """(H, V at the top, suspended length) of an elastic catenary with its end resting on a
    flat bed, top ``span`` from the anchor horizontally and ``height`` above the bed (Irvine
    1981 eqs 2.7-2.8 as in _scr_semi_hand, with the top's V = w l_s unknown). For a given H
    the drop fixes l_s (the drop grows with l_s); then the horizontal span grows with H: two
    nested bisections."""

    def drop(h, ls):
        v = w * ls
        return h / w * (math.sqrt(1.0 + (v / h) ** 2) - 1.0) + v * ls / (2.0 * ea)

    def suspended(h):
        lo, hi = 0.0, length
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if drop(h, mid) < height else (lo, mid)
        return 0.5 * (lo + hi)

    def reach(h):
        ls = suspended(h)
        v = w * ls
        return h / w * math.asinh(v / h) + h * ls / ea + (length - ls) * (1.0 + h / ea)

    lo, hi = 1.0, 1e8
    for _ in range(200):
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if reach(mid) < span else (lo, mid)
    h = math.sqrt(lo * hi)
    ls = suspended(h)
    return h, w * ls, ls


def test_scr_semi_offsets_by_hand():
    """The offsets case: 5 % of the 1500 m depth is 75 m; near toward the anchor (+x, heading
    0), far away from it (180 deg), cross 90 deg to the left of far (270 deg); the layback is
    the mean-position catenary's 1198.07 m (_scr_semi_hand) less and plus 75 m, and
    sqrt(1198.07^2 + 75^2) across. The static top tension at each offset against the
    elastic catenary between the hang-off and the anchor (_grounded_catenary): within 0.1 %
    (measured -1.2e-4 near, where the pipe's EI carries most in the tighter sag bend, -4e-5
    far, -7e-5 across); the touch-down point within 10 m (measured 5 to 7 m further down; the
    bending boundary layer sqrt(EI / H) is 7 to 10 m)."""
    hand = _scr_semi_hand()
    base = _baseline("scr-semi-1500m-offsets")
    sets = base["load_cases"]
    assert {k: (v["offset_m"], v["heading_deg"]) for k, v in sets.items()} == {
        "near": (75.0, 0.0),
        "far": (75.0, 180.0),
        "cross": (75.0, 270.0),
    }
    d_o, t = hand["d_o"], hand["t"]
    ea = 207e9 * math.pi / 4 * (d_o**2 - (d_o - 2 * t) ** 2)
    spans = {
        "near": hand["layback"] - 75.0,
        "far": hand["layback"] + 75.0,
        "cross": math.hypot(hand["layback"], 75.0),
    }
    for label, span in spans.items():
        lm = base[f"lumped_mass_{label}"]
        assert lm["layback_m"] == pytest.approx(span, rel=1e-9)
        h, v, ls = _grounded_catenary(span, 1480.0, 2150.0, hand["w"], ea)
        top = math.hypot(h, v) / 1e3
        assert lm["static_top_tension_kN"] == pytest.approx(top, rel=1e-3), label
        assert lm["touchdown_arc_length_m"] == pytest.approx(ls, abs=10.0), label
    # the mean position's own catenary comes back from the two-point solution
    h, v, ls = _grounded_catenary(hand["layback"], 1480.0, 2150.0, hand["w"], ea)
    assert (h, ls) == pytest.approx((hand["h"], hand["suspended"]), rel=1e-9)


def test_scr_semi_offsets_design_checks_by_hand():
    """The offsets case has the pipe and pressures of scr-semi-1500m: the same DNV-ST-F201
    burst utilisation at the hang-off (the bore and sea pressures there do not depend on the
    offset) and the same API RP 2RD limits (1e-9)."""
    mean = load_baseline(CASES / "expected" / "scr-semi-1500m" / "summary.json")["checks"]
    sets = load_baseline(CASES / "expected" / "scr-semi-1500m-offsets" / "summary.json")
    sets = sets["checks"]
    assert sets["dnv_st_f201"]["max_utilisation"] == pytest.approx(
        mean["dnv_st_f201"]["max_utilisation"], rel=1e-9
    )
    for key in ("governing_criterion", "governing_arc_length_m", "safety_class_factor"):
        assert sets["dnv_st_f201"][key] == mean["dnv_st_f201"][key]
    for key in ("design_pressure_MPa", "incidental_pressure_MPa"):
        assert sets["dnv_st_f201"][key] == pytest.approx(mean["dnv_st_f201"][key])
    for key in ("allowable_stress_MPa", "tension_limit_kN", "moment_limit_kNm", "design_factor"):
        assert sets["api_rp_2rd"][key] == pytest.approx(mean["api_rp_2rd"][key], rel=1e-9)
