"""The ``kirk`` static method against Kirk, Etok & Cooper (1979): its equations and its result.

The implementation integrates the Galerkin terms numerically (so that it covers any riser);
here they are checked against the paper's closed forms for its uniform riser, written out
independently from the paper's Appendix A integrals:

- ``int_0^d sin(m pi x/d) cos(n pi x/d) dx = (d/pi) m [1 - (-1)^(m+n)] / (m^2 - n^2)`` (m != n,
  0 for m = n): F(m, n);
- ``int_0^d x sin(m pi x/d) sin(n pi x/d) dx = (d^2 / (2 pi^2)) [1 - (-1)^(m+n)]
  [1/(m+n)^2 - 1/(m-n)^2]`` (m != n, d^2/4 for m = n): E(m, n);
- eq 40: ``G_m = {EI (m pi/d)^4 + T_0 (m pi/d)^2} d/2 - (m pi/2)^2 g mu_s``;
- eq 41: ``C_m = rho Cd D V_0^2 (d / (2 m pi)) [1 + (2/(m pi)^2)((-1)^m - 1)]
  - g mu_s (v_0 / (m pi)) [(-1)^m - 1]``;
- eq 42: ``K_mn = delta_mn G_m + g mu_s (pi/d) n F(m, n)`` (E(m, n) omitted), and with the E
  terms ``- g mu_s (n pi/d)^2 E(m, n)`` added off the diagonal.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from riser_cli.case import load_case
from riser_cli.model.analyses import MeshSettings, StaticSettings
from riser_cli.physics.mesh import build_mesh
from riser_cli.physics.properties import discretise
from riser_cli.solvers.static import galerkin_system, solve_static
from tests.conftest import CASES
from tests.verification.test_static import EI, K, L, Q, T, static, uniform_doc

PSI = 6894.757293168  # Pa per lb/in^2


@pytest.fixture(scope="module")
def api():
    return load_case(CASES / "api2j-500-20-1.yaml").case


def paper_matrix(case, terms: int, e_terms: bool):
    """Eqs 40-42 of Kirk et al. (1979) for a uniform riser, top at MWL, linear current."""
    riser, env = case.riser, case.environment
    line = discretise(riser, env, build_mesh(riser, MeshSettings(elements=1)))
    d, ei, w = riser.length, line.bending_stiffness[0], line.effective_weight[0]
    t0 = riser.top_tension
    sec = riser.sections[0]
    v0 = env.current.profile.surface_speed
    offset = case.vessel.offset
    k = np.zeros((terms, terms))
    c = np.zeros(terms)
    for i in range(terms):
        m = i + 1
        k[i, i] = (ei * (m * math.pi / d) ** 4 + t0 * (m * math.pi / d) ** 2) * d / 2 - (
            m * math.pi / 2
        ) ** 2 * w
        c[i] = env.water_density * sec.drag_coefficient * sec.drag_diameter * v0**2 * (
            d / (2 * m * math.pi)
        ) * (1 + 2 / (m * math.pi) ** 2 * ((-1) ** m - 1)) - w * (offset / (m * math.pi)) * (
            (-1) ** m - 1
        )
        for j in range(terms):
            n = j + 1
            if n == m:
                continue
            sign = 1 - (-1) ** (m + n)
            f_mn = d / math.pi * m * sign / (m**2 - n**2)
            k[i, j] += w * (math.pi / d) * n * f_mn
            if e_terms:
                e_mn = d**2 / (2 * math.pi**2) * sign * (1 / (m + n) ** 2 - 1 / (m - n) ** 2)
                k[i, j] -= w * (n * math.pi / d) ** 2 * e_mn
    return k, c


@pytest.mark.parametrize("terms", [4, 12])
@pytest.mark.parametrize("e_terms", [False, True])
def test_galerkin_matrix_is_the_papers(api, terms, e_terms):
    """The numerically integrated K and C equal the closed forms of eqs 40-42 (1e-9)."""
    line = discretise(api.riser, api.environment, build_mesh(api.riser, MeshSettings(elements=37)))
    k, c = galerkin_system(api, line, terms, e_terms)
    k_paper, c_paper = paper_matrix(api, terms, e_terms)
    assert k == pytest.approx(k_paper, rel=1e-9, abs=1e-9 * np.abs(k_paper).max())
    assert c[:, 0] == pytest.approx(c_paper, rel=1e-9, abs=1e-9 * np.abs(c_paper).max())
    assert np.abs(c[:, 1]).max() == 0.0


def test_reproduces_the_papers_static_result(api):
    """Kirk et al. (1979), static analysis: "the maximum value being +/-1000 lb/in^2 at 77%
    water depth" (T_r = 1.95, 15 ft offset, 0.84 ft/s linear current, Cd 1.1 on 26 in), with
    N = 4 and E(m, n) omitted as in the paper.

    Tolerances follow the precision of the statement ("about 1000", "77 %", read off the
    paper's plot): 5 % on the stress and 3 % of the water depth on the place. Measured:
    986.5 lb/in^2 (-1.3 %) at 74.5 % of the water depth.
    """
    r = solve_static(api, StaticSettings(methods=("kirk",)))
    assert r.method == "kirk"
    assert r.max_bending_stress / PSI == pytest.approx(1000.0, rel=0.05)
    depth = api.environment.water_depth
    assert (r.max_bending_stress_arc_length - api.riser.top.elevation) / depth == pytest.approx(
        0.77, abs=0.03
    )


def test_kirk_series_converges_to_the_closed_form_with_e_terms():
    """Constant tension (w = 0: no E or F terms), uniform load, pinned ends: the sine series is
    the Fourier series of the exact solution (standards.md 5.4); with N = 40 its midspan
    deflection is exact to 1e-6 and its peak moment to 0.1 % (the moment series converges as
    1/n^3)."""
    from riser_cli.case import resolve

    case = resolve(uniform_doc()).case
    r = solve_static(case, StaticSettings(methods=("kirk",), kirk_terms=40))
    x = r.arc_length
    ratio = np.cosh(K * (x - L / 2)) / np.cosh(K * L / 2)
    y = Q * x * (L - x) / (2 * T) + Q / (T * K**2) * (ratio - 1)
    m = -(Q / K**2) * (1 - ratio)
    assert r.displacement[len(x) // 2, 0] == pytest.approx(y[len(x) // 2], rel=1e-6)
    assert np.abs(r.bending_moment[:, 0]).max() == pytest.approx(np.abs(m).max(), rel=1e-3)
    assert EI > 0


def test_kirk_xy_symmetry():
    """The kirk series in y for a current and offset at 90 deg equals the x answer at 0 deg."""
    a = static(uniform_doc(offset=2.0), elements=80, methods=("kirk",))
    b = static(
        uniform_doc(heading=90.0, offset=2.0, offset_heading=90.0), elements=80, methods=("kirk",)
    )
    assert b.displacement[:, 1] == pytest.approx(a.displacement[:, 0], rel=1e-9, abs=1e-12)
    assert np.abs(b.displacement[:, 0]).max() < 1e-12


@pytest.mark.parametrize(
    ("end", "connection"),
    [
        ("top", {"connection": "flex_joint", "rotational_stiffness": 1e6}),
        ("bottom", {"connection": "fixed"}),
    ],
)
def test_kirk_outside_its_assumptions_gives_no_numbers(minimal, end, connection):
    """The sine terms carry no end moment: with a flex joint or a fixed end the kirk method
    gives no numbers (the natural-frequency behaviour), not an input error: the case loads, a
    method-outside-assumptions warning gives the reason, fe still runs and gives the summary
    keys and the envelope, and the summary holds static.kirk = {skipped: reason}. With kirk
    alone the analysis gives only the reason."""
    from riser_cli.case import resolve
    from riser_cli.pipeline.analyses import static as adapter
    from riser_cli.pipeline.run import run_analysis
    from riser_cli.solvers.static import run_static

    minimal["riser"][end] = connection
    minimal["vessel"] = {"offset": 2.0}
    minimal["analyses"] = {"static": {"methods": ["fe", "kirk"]}}
    case = resolve(minimal).case
    settings = case.analyses.get("static")
    analysis = run_static(case, settings)
    assert list(analysis.results) == ["fe"]
    reason = analysis.skipped["kirk"]
    assert "pinned" in reason and connection["connection"] in reason
    warnings = [w for w in analysis.warnings if w.code == "method-outside-assumptions"]
    assert len(warnings) == 1 and warnings[0].message.startswith("kirk gives no static answer")
    assessment = adapter.assess(case, settings, analysis, None)
    shown = adapter.present(case, settings, analysis, assessment)
    assert assessment.summary["kirk"] == {"skipped": reason}
    fe = assessment.summary["fe"]
    assert fe["max_bending_stress_MPa"] == assessment.summary["max_bending_stress_MPa"] > 0.0
    assert [e.analysis for e in assessment.envelopes] == ["static"]
    assert {t.name for t in shown.tables} == {"static"}

    minimal["analyses"] = {"static": {"methods": ["kirk"]}}
    case = resolve(minimal).case
    alone = run_analysis(case, "static")
    assert alone.summary == {"skipped": reason, "kirk": {"skipped": reason}}
    assert not alone.tables and not alone.envelopes
    assert any(w.code == "method-outside-assumptions" for w in alone.warnings)
