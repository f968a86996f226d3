"""Internal pressure: bore pressures, wall and effective tension, Lame stresses at both fibres,
the corroded wall and DNV-ST-F201 burst and collapse, against hand calculations.

Each hand calculation is written out in the test (its own arithmetic, not the function under
test); the tolerances are those of floating-point arithmetic unless a docstring says otherwise.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from riser_cli.case.loader import load_case_text
from riser_cli.checks import api_rp_2rd, dnv_st_f201
from riser_cli.model.checks import StationEnvelope
from riser_cli.model.criteria import DnvStF201Criteria
from riser_cli.physics.stress import lame_stresses, pipe_stresses
from riser_cli.pipeline.analyses import ANALYSES

G = 9.80665
RHO_W = 1025.0
OD, WALL = 0.273, 0.020  # 10.75 in production riser
ID = OD - 2 * WALL
A_I, A_O = math.pi / 4 * ID**2, math.pi / 4 * OD**2
A_S = A_O - A_I
RHO_C = 800.0  # oil


def _case(extra_riser: str = "", extra: str = "", section: str = "") -> str:
    """A 1000 m vertical production riser, pinned at both ends (closed: the bore pressure
    acts on the end caps of the wellhead and the surface tree)."""
    return f"""
name: pressurised production riser
environment: {{water_depth: 1000}}
riser:
  top_tension: 2.0e6
  contents_density: {RHO_C}
{extra_riser}
  sections:
    - {{length: 1000, outer_diameter: {OD}, wall_thickness: {WALL}, yield_strength: 552 MPa{section}}}
{extra}
"""


def _properties(text: str):
    """The case, its discretised line and the properties analysis' assessment."""
    case = load_case_text(text).case
    entry = ANALYSES["properties"]
    settings = case.analyses.get("properties") or entry.default_settings()
    result = entry.solve(case, settings, None)
    return case, result.line, entry.assess(case, settings, result, None)


def test_surface_pressure_changes_the_wall_tension_not_the_effective_tension():
    """A closed riser with 30 MPa at the top and oil below (Sparks 1984): the effective
    tension is the same as without pressure (T_top - w s: the pressure adds no weight), the
    wall tension is T_eff + p_i A_i - p_o A_o with p_i = p_s + rho_c g (0 - z), and along the
    riser the wall tension falls by the steel's weight in air alone,
    dT_wall/ds = -m_s g (the pressures act normal to a straight wall: a free body of the
    steel between two cuts has no pressure force along it)."""
    _, bare, _ = _properties(_case())
    _, line, assessment = _properties(_case("  internal_pressure: 30 MPa"))
    np.testing.assert_array_equal(line.effective_tension, bare.effective_tension)
    z = line.elevation
    p_i = 30e6 + RHO_C * G * (0.0 - z)
    p_o = RHO_W * G * np.maximum(0.0, -z)
    np.testing.assert_allclose(line.internal_pressure, p_i, rtol=1e-12)
    np.testing.assert_allclose(
        line.wall_tension, line.effective_tension + p_i * A_I - p_o * A_O, rtol=1e-12
    )
    m_s = 7850.0 * A_S
    s = line.mesh.nodes
    np.testing.assert_allclose(
        line.wall_tension, line.wall_tension[0] - m_s * G * s, rtol=1e-10, atol=1e-6
    )
    # the top: 2000 kN effective, plus 30 MPa on the bore area
    top_wall = 2.0e6 + 30e6 * A_I
    assert assessment.summary["top_wall_tension_kN"] == pytest.approx(top_wall / 1e3, rel=1e-12)
    assert assessment.summary["top_effective_tension_kN"] == pytest.approx(2000.0, rel=1e-12)


def test_top_wall_tension_is_converted_once_to_the_effective_tension():
    """``top_tension_kind: wall``: the given 2000 kN is the wall tension at the top (in air,
    p_o = 0), so T_eff = 2000 kN - p_i A_i with p_i the top's operating pressure, here
    30 MPa at -900 m less the oil column above it: 30 MPa - 800 g 900."""
    case, line, assessment = _properties(
        _case("  top_tension_kind: wall\n  internal_pressure: {pressure: 30 MPa, elevation: -900}")
    )
    p_top = 30e6 - RHO_C * G * 900.0
    assert case.riser.top_tension == pytest.approx(2.0e6 - p_top * A_I, rel=1e-12)
    assert line.wall_tension[0] == pytest.approx(2.0e6, rel=1e-12)
    assert assessment.summary["top_wall_tension_kN"] == pytest.approx(2000.0, rel=1e-12)


def test_pressure_at_a_reference_elevation_with_the_contents_head():
    """30 MPa at z = -900: p_i = 30 MPa + rho_c g (-900 - z), more below, less above; a
    small pressure far below the top leaves the bore above it empty (never below zero)."""
    _, line, _ = _properties(_case("  internal_pressure: {pressure: 30 MPa, elevation: -900}"))
    z = line.elevation
    np.testing.assert_allclose(line.internal_pressure, 30e6 + RHO_C * G * (-900.0 - z), rtol=1e-12)
    at = int(np.argmin(np.abs(z + 900.0)))
    if abs(z[at] + 900.0) < 1e-9:
        assert line.internal_pressure[at] == pytest.approx(30e6, rel=1e-12)
    _, low, _ = _properties(_case("  internal_pressure: {pressure: 1 MPa, elevation: -900}"))
    head = 1e6 + RHO_C * G * (-900.0 - low.elevation)
    np.testing.assert_allclose(low.internal_pressure, np.maximum(0.0, head), rtol=1e-12)
    assert low.internal_pressure[0] == 0.0 and (head < 0).any()


def test_design_pressure_enters_the_checks_at_the_reference_elevation():
    """The envelope's design-case bore pressure is p_d + rho_c g (z_ref - z); the DNV check
    reports p_d and the incidental 1.1 p_d (DNV-ST-F201 default); the API RP 2RD check takes
    p_d too (a note says so), so its utilisation exceeds that at the operating pressure."""
    riser = (
        "  internal_pressure: {pressure: 30 MPa, elevation: -900}\n"
        "  design_pressure: {pressure: 34.5 MPa, elevation: -900}"
    )
    criteria = "criteria: {api_rp_2rd: {}, dnv_st_f201: {}}"
    case, line, assessment = _properties(_case(riser, criteria))
    env = assessment.envelopes[0]
    np.testing.assert_allclose(
        env.bore_pressure(env.design_pressure),
        34.5e6 + RHO_C * G * (-900.0 - line.elevation),
        rtol=1e-12,
    )
    dnv = dnv_st_f201.check(env, case.criteria.dnv_st_f201)
    assert dnv.figures["design_pressure_MPa"] == pytest.approx(34.5)
    assert dnv.figures["incidental_pressure_MPa"] == pytest.approx(1.1 * 34.5)
    api = api_rp_2rd.check(env, case.criteria.api_rp_2rd)
    operating = api_rp_2rd.check(
        StationEnvelope(**{**env.__dict__, "design_pressure": None}), case.criteria.api_rp_2rd
    )
    assert api.criteria[0].max_utilisation > operating.criteria[0].max_utilisation
    assert any("design pressure" in n for n in api.notes)


# --- Lame stresses ---------------------------------------------------------------------


def test_lame_stresses_at_both_fibres_against_the_closed_form():
    """Internal pressure p alone on a thick tube (Timoshenko & Goodier 1970 sec. 30):
    sigma_h(r_i) = p (r_o^2 + r_i^2) / (r_o^2 - r_i^2), sigma_h(r_o) = 2 p r_i^2 / (r_o^2 - r_i^2),
    sigma_r = -p at r_i and 0 at r_o; external q alone: sigma_h(r_o) = -q (r_o^2 + r_i^2) /
    (r_o^2 - r_i^2), sigma_h(r_i) = -2 q r_o^2 / (r_o^2 - r_i^2). Equilibrium of half the tube:
    integral of sigma_h over the wall = p r_i - q r_o (Simpson, 1e-9)."""
    ro, ri, p, q = OD / 2, ID / 2, 30e6, 10e6
    d = ro**2 - ri**2
    h_in, r_in = lame_stresses(p, 0.0, OD, ID, radius=ri)
    h_out, r_out = lame_stresses(p, 0.0, OD, ID)
    assert h_in == pytest.approx(p * (ro**2 + ri**2) / d, rel=1e-12)
    assert h_out == pytest.approx(2 * p * ri**2 / d, rel=1e-12)
    assert r_in == pytest.approx(-p, rel=1e-12) and r_out == pytest.approx(0.0, abs=1e-6)
    h_in, _ = lame_stresses(0.0, q, OD, ID, radius=ri)
    h_out, r_out = lame_stresses(0.0, q, OD, ID)
    assert h_out == pytest.approx(-q * (ro**2 + ri**2) / d, rel=1e-12)
    assert h_in == pytest.approx(-2 * q * ro**2 / d, rel=1e-12)
    assert r_out == pytest.approx(-q, rel=1e-12)
    r = np.linspace(ri, ro, 2001)
    hoop, _ = lame_stresses(p, q, OD, ID, radius=r)
    step = r[1] - r[0]
    simpson = step / 3 * (hoop[0] + hoop[-1] + 4 * hoop[1:-1:2].sum() + 2 * hoop[2:-1:2].sum())
    assert simpson == pytest.approx(p * ri - q * ro, rel=1e-9)


def test_hoop_stress_tends_to_the_thin_wall_formula():
    """Barlow's thin-wall hoop stress p D / (2 t) (D the mean diameter): the Lame stresses at
    both fibres approach it as t / D -> 0, their difference falling like t / D."""
    p = 10e6
    errors = []
    for ratio in (20.0, 200.0, 2000.0):
        t = 1.0 / ratio
        d_o, d_i = 1.0 + t, 1.0 - t  # mean diameter 1 m
        barlow = p * 1.0 / (2 * t)
        inner, _ = lame_stresses(p, 0.0, d_o, d_i, radius=d_i / 2)
        outer, _ = lame_stresses(p, 0.0, d_o, d_i)
        errors.append(max(abs(inner / barlow - 1), abs(outer / barlow - 1)))
        assert outer < barlow < inner
    assert errors[2] < 1e-3
    assert errors[0] / errors[1] == pytest.approx(10.0, rel=0.1)


def test_inner_fibre_governs_under_internal_pressure_without_bending():
    """A pipe with internal pressure and tension, no bending: the inner fibre's hoop stress
    is the larger, and so is its von Mises stress (sqrt(((a-h)^2 + (h-r)^2 + (r-a)^2)/2),
    by hand); with a large moment the outer fibre's bending governs."""
    p, tension = 40e6, 1.0e6
    ro, ri = OD / 2, ID / 2
    inertia = math.pi / 64 * (OD**4 - ID**4)
    stresses = pipe_stresses(tension, 0.0, p, 0.0, OD, ID, A_S, inertia)
    d = ro**2 - ri**2
    a = tension / A_S
    h, r = p * (ro**2 + ri**2) / d, -p
    by_hand = math.sqrt(((a - h) ** 2 + (h - r) ** 2 + (r - a) ** 2) / 2)
    assert stresses.von_mises_inner == pytest.approx(by_hand, rel=1e-12)
    assert stresses.von_mises == pytest.approx(by_hand, rel=1e-12)
    assert stresses.von_mises_inner > stresses.von_mises_outer
    bent = pipe_stresses(tension, 300e3, p, 0.0, OD, ID, A_S, inertia)
    assert bent.von_mises == pytest.approx(float(bent.von_mises_outer), rel=1e-12)


# --- the corroded wall -------------------------------------------------------------------


def _one_station(**values) -> StationEnvelope:
    keys = (
        "arc_length outer_diameter inner_diameter yield_strength effective_tension_min "
        "effective_tension_max wall_tension_min wall_tension_max bending_moment_max "
        "internal_pressure external_pressure"
    ).split()
    values.pop("analysis", None)
    arrays = {k: np.atleast_1d(np.asarray(values.pop(k, 0.0), dtype=float)) for k in keys}
    return StationEnvelope(analysis="test", **arrays, **values)


def test_hoop_stress_and_von_mises_of_a_corroded_wall():
    """3 mm corrosion off the bore of the 10.75 in x 20 mm pipe at 30 MPa, 1000 kN effective:
    the API RP 2RD von Mises stress is that of the 17 mm wall, ID' = 0.239 m, with
    T_wall = T_eff + p_i A_i' (in air), by hand at the inner fibre (where it governs)."""
    p, t_eff, corrosion = 30e6, 1.0e6, 0.003
    env = _one_station(
        outer_diameter=OD,
        inner_diameter=ID,
        yield_strength=552e6,
        effective_tension_min=t_eff,
        effective_tension_max=t_eff,
        wall_tension_min=t_eff + p * A_I,
        wall_tension_max=t_eff + p * A_I,
        internal_pressure=p,
        corrosion_allowance=np.array([corrosion]),
    )
    ri, ro = ID / 2 + corrosion, OD / 2
    area = math.pi * (ro**2 - ri**2)
    axial = (t_eff + p * math.pi * ri**2) / area
    hoop = p * (ro**2 + ri**2) / (ro**2 - ri**2)
    radial = -p
    by_hand = math.sqrt(((axial - hoop) ** 2 + (hoop - radial) ** 2 + (radial - axial) ** 2) / 2)
    assert api_rp_2rd.von_mises_envelope(env)[0] == pytest.approx(by_hand, rel=1e-12)
    nominal = api_rp_2rd.von_mises_envelope(
        _one_station(**{**env.__dict__, "corrosion_allowance": None})
    )
    assert by_hand > nominal[0] * 1.1  # 15 % less wall, about 15 % more hoop stress


# --- DNV-ST-F201 burst and collapse ------------------------------------------------------


def test_dnv_burst_with_the_incidental_pressure_on_t1_by_hand():
    """The 10.75 in x 20 mm pipe, X65 (SMYS 448 MPa, SMTS 531 MPa, alpha_U 0.96), design
    pressure 34.5 MPa at the top (the station), incidental 1.1 x 34.5 = 37.95 MPa, p_e = 0;
    fabrication tolerance 0.125 of the wall (2.5 mm) and 3 mm corrosion: t1 = 14.5 mm.
    By hand: f_y = 430.08 MPa, f_u = 509.76 MPa, min(f_y, f_u / 1.15 = 443.27) = 430.08;
    p_b(t1) = 2/sqrt(3) x 2 x 0.0145 / (0.273 - 0.0145) x 430.08 = 55.712 MPa;
    utilisation = 37.95 x 1.15 x 1.14 / 55.712 = 0.89304 (5 digits)."""
    env = _one_station(
        outer_diameter=OD,
        inner_diameter=ID,
        yield_strength=448e6,
        design_pressure=34.5e6,
        corrosion_allowance=np.array([0.003]),
        fabrication_tolerance=np.array([0.125 * WALL]),
    )
    result = dnv_st_f201.check(env, DnvStF201Criteria(tensile_strength=531e6))
    burst = {c.name: c for c in result.criteria}["burst"]
    p_b = 2 / math.sqrt(3) * 2 * 0.0145 / (0.273 - 0.0145) * 430.08e6
    assert p_b == pytest.approx(55.712e6, rel=1e-4)
    assert burst.max_utilisation == pytest.approx(37.95e6 * 1.15 * 1.14 / p_b, rel=1e-9)
    assert burst.max_utilisation == pytest.approx(0.89304, rel=1e-4)


def test_dnv_collapse_of_an_empty_pipe_by_hand():
    """Empty 10.75 in x 20 mm pipe at 1500 m (p_e = 1025 g 1500 = 15.082 MPa, p_min = 0),
    t1 = 20 - 1 mm fabrication tolerance = 19 mm, X65: f_y = 430.08 MPa. p_el = 2 E (t/D)^3 /
    (1 - nu^2), p_p = f_y 2 t / D (alpha_fab 1), p_c the smallest positive root of
    (p - p_el)(p^2 - p_p^2) = p p_el p_p f0 D / t (numpy.roots of the cubic); utilisation
    (p_e - p_min) gamma_m gamma_SC / p_c (DNV-ST-F201 sec. 5 D 400)."""
    p_e = RHO_W * G * 1500.0
    env = _one_station(
        outer_diameter=OD,
        inner_diameter=ID,
        yield_strength=448e6,
        external_pressure=p_e,
        fabrication_tolerance=np.array([0.001]),
    )
    result = dnv_st_f201.check(env, DnvStF201Criteria(tensile_strength=531e6))
    collapse = {c.name: c for c in result.criteria}["collapse"]
    t, d, e, nu, fy, f0 = 0.019, OD, 2.07e11, 0.3, 448e6 * 0.96, 0.005
    p_el = 2 * e * (t / d) ** 3 / (1 - nu**2)
    p_p = fy * 2 * t / d
    roots = np.roots([1.0, -p_el, -(p_p**2 + p_el * p_p * f0 * d / t), p_el * p_p**2])
    p_c = min(r.real for r in roots if abs(r.imag) < 1e-6 * abs(r) and r.real > 0)
    assert collapse.max_utilisation == pytest.approx(p_e * 1.15 * 1.14 / p_c, rel=1e-9)
    assert 0.0 < collapse.max_utilisation < 1.0 and collapse.passed
    # a contents column heavier than the sea even when depressurised: nothing to collapse
    pressurised = _one_station(**{**env.__dict__, "contents_column": np.array([2 * p_e])})
    p_result = dnv_st_f201.check(pressurised, DnvStF201Criteria(tensile_strength=531e6))
    assert {c.name: c for c in p_result.criteria}["collapse"].max_utilisation == 0.0


def test_the_sections_allowances_reach_the_envelope_and_dnv_t1():
    """fabrication_tolerance 0.125 of the 20 mm wall and 3 mm corrosion: every station's
    envelope takes off t_fab = 2.5 mm and t_corr = 3 mm, so the DNV burst utilisation is that
    of t1 = 14.5 mm (the hand value of the burst test above, here with the contents column:
    the envelope's own p_li - p_e at the governing station over p_b(t1) / (gamma_m gamma_SC))."""
    section = ", corrosion_allowance: 3 mm, fabrication_tolerance: 0.125"
    criteria = "criteria: {dnv_st_f201: {tensile_strength: 531 MPa}}"
    case, _, assessment = _properties(
        _case("  design_pressure: 34.5 MPa", criteria, section).replace("552 MPa", "448 MPa")
    )
    env = assessment.envelopes[0]
    np.testing.assert_allclose(env.fabrication_tolerance, 0.0025, rtol=1e-12)
    np.testing.assert_allclose(env.corrosion_allowance, 0.003, rtol=1e-12)
    burst = {c.name: c for c in dnv_st_f201.check(env, case.criteria.dnv_st_f201).criteria}["burst"]
    i = burst.governing_index
    p_li = 1.1 * 34.5e6 + RHO_C * G * (0.0 - env.station_elevation(0.0)[i])
    p_b = 2 / math.sqrt(3) * 2 * 0.0145 / (0.273 - 0.0145) * 430.08e6
    expected = (p_li - env.external_pressure[i]) * 1.15 * 1.14 / p_b
    assert burst.max_utilisation == pytest.approx(expected, rel=1e-9)


def test_lame_at_the_inner_fibre_of_a_pin_hole_bore_is_finite_and_the_limit():
    """A bore that shrinks to nothing (down to a sub-normal 5e-324 m, where r_i^2 underflows):
    the inner fibre's hoop stress tends to the pin-hole limit p_i - 2 p_o and the radial one to
    -p_i (the Lame closed form as r_i -> 0, independent arithmetic), never NaN."""
    from riser_cli.physics.stress import lame_stresses

    p_i, p_o, od = 1.0e6, 2.0e6, 0.3
    for d_i in (1e-3, 1e-100, 5e-324):
        hoop, radial = lame_stresses(
            np.array([p_i]), np.array([p_o]), np.array([od]), np.array([d_i]), np.array([d_i / 2])
        )
        assert hoop[0] == pytest.approx(p_i - 2 * p_o, rel=1e-4)
        assert radial[0] == pytest.approx(-p_i, rel=1e-9)
