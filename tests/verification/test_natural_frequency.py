"""Natural frequencies against closed forms (standards.md section 5 and classical beam results).

Every expected value is computed here from its formula (scipy Bessel functions and root
finding), never from the code under test. Tolerances: the issue asks 0.1 % (constant tension,
10 modes) and 0.5 % (taut string, 5 modes); the measured errors with the default mesh are
1e-7 to 1e-10, so the stated tolerances are met with a wide margin and any wrong term (mass,
geometric stiffness, end condition) moves the result by O(1) and fails.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.special import j0, j1, jn_zeros, y0, y1

from riser_cli.case import resolve
from riser_cli.model.analyses import MeshSettings, NaturalFrequencySettings
from riser_cli.solvers.natural_frequency import default_elements, solve_natural_frequency

G, RHO = 9.80665, 1025.0


def beam_case(ei=3.0e8, tension=1.5e6, length=400.0, top="pinned", bottom="pinned", **ends):
    """Uniform neutrally buoyant beam (w = 0, so T(s) = T), m = 201.06 kg/m, no added mass."""
    od = 0.5
    doc = {
        "name": "beam",
        "environment": {"water_depth": length, "water_density": RHO},
        "riser": {
            "top_tension": tension,
            "top": {"connection": top, **ends.get("top_end", {})},
            "bottom": {"connection": bottom, **ends.get("bottom_end", {})},
            "sections": [
                {
                    "length": length,
                    "outer_diameter": od,
                    "inner_diameter": 0.0,
                    "bending_stiffness": ei,
                    "mass_per_length": RHO * math.pi / 4 * od**2,
                    "added_mass_coefficient": 0.0,
                }
            ],
        },
    }
    return resolve(doc).case


def string_case(ei, bottom="pinned", t_bottom=20.0e3, m=100.0, w=500.0, length=500.0, **extra):
    """Solid line of mass m [kg/m] and effective weight w [N/m] (standards.md 5.3 data)."""
    area = (m - w / G) / RHO  # displaced area giving the effective weight w
    riser = {
        "top": {"connection": "pinned"},
        "bottom": {"connection": bottom},
        "sections": [
            {
                "length": length,
                "outer_diameter": math.sqrt(4 * area / math.pi),
                "inner_diameter": 0.0,
                "bending_stiffness": ei,
                "mass_per_length": m,
                "added_mass_coefficient": 0.0,
            }
        ],
        **extra,
    }
    if bottom != "free":
        riser["top_tension"] = t_bottom + w * length
    env = {"water_depth": length, "water_density": RHO}
    return resolve({"name": "string", "environment": env, "riser": riser}).case


def solve(case, methods=("fe",), modes=10, **options):
    settings = NaturalFrequencySettings(methods=tuple(methods), modes=modes, **options)
    return solve_natural_frequency(case, settings)


def _roots(f, count, upper, points=40000):
    grid = np.linspace(upper * 1e-4, upper, points)
    values = np.array([f(x) for x in grid])
    roots = []
    for a, b, fa, fb in zip(grid[:-1], grid[1:], values[:-1], values[1:], strict=True):
        if fa * fb < 0:
            roots.append(brentq(f, a, b, xtol=1e-15))
        if len(roots) == count:
            break
    assert len(roots) == count
    return np.array(roots)


def test_fe_constant_tension_pinned_matches_closed_form_10_modes():
    """standards.md 5.1: omega_n = sqrt((n pi/L)^4 EI/m + (n pi/L)^2 T/m); issue: 0.1 %.

    Measured with the default mesh (200 elements): 2.3e-7 (mode 10). Every sine-series method is
    exact here too (the sines are the true modes and the coupling vanishes) and the power
    series is exact: all agree to 1e-9.
    """
    case = beam_case()
    result = solve(
        case, methods=("fe", "kirk", "galerkin", "rayleigh_ritz", "power_series"), galerkin_terms=10
    )
    m = RHO * math.pi / 4 * 0.5**2
    k = np.arange(1, 11) * math.pi / 400.0
    exact = np.sqrt((k**4 * 3.0e8 + k**2 * 1.5e6) / m)
    fe = result.result("fe").omega
    assert np.max(np.abs(fe / exact - 1)) < 1e-3
    assert np.max(np.abs(fe / exact - 1)) < 1e-6  # what the default mesh actually gives
    for method in ("kirk", "galerkin", "rayleigh_ritz", "power_series"):
        omega = result.result(method).omega
        assert omega == pytest.approx(exact, rel=1e-9), method


def bessel_string(m, w, t_bottom, length, count):
    """Taut string, T = t_bottom + w z, both ends fixed: J0(x_b) Y0(x_t) - J0(x_t) Y0(x_b) = 0."""

    def f(omega):
        xb = 2 * omega * math.sqrt(m * t_bottom) / w
        xt = 2 * omega * math.sqrt(m * (t_bottom + w * length)) / w
        return j0(xb) * y0(xt) - j0(xt) * y0(xb)

    return _roots(f, count, 3.0)


def test_bessel_reference_values_of_standards_md():
    """The root finder reproduces the tabulated Bessel roots of standards.md 5.3 (5 digits)."""
    roots = bessel_string(100.0, 500.0, 20.0e3, 500.0, 5)
    assert roots == pytest.approx([0.20364, 0.41300, 0.62138, 0.82944, 1.03735], abs=6e-6)


@pytest.mark.parametrize("ei", [0.0, 1.0e-3, 1.0])
def test_fe_taut_string_linear_tension_bessel(ei):
    """standards.md 5.3: zero (or tiny) EI, tension linear in depth, pinned ends; issue: 0.5 %.

    Measured: 7e-11 (EI 0), 9e-11 (EI 1e-3 N*m^2), 1.9e-8 (EI 1 N*m^2, whose bending
    stiffening is real).
    """
    case = string_case(ei)
    exact = bessel_string(100.0, 500.0, 20.0e3, 500.0, 5)
    fe = solve(case, modes=5).result("fe").omega
    assert np.max(np.abs(fe / exact - 1)) < 5e-3
    assert np.max(np.abs(fe / exact - 1)) < 1e-7


def test_fe_free_hanging_chain():
    """standards.md 5.3: chain hanging from a pinned top, free bottom, T = w z (zero at the end).

    omega_n = (j_0n / 2) sqrt(w / (m L)). Measured: 2e-10 on 5 modes; tolerance 1e-6.
    """
    case = string_case(1.0e-3, bottom="free")
    exact = jn_zeros(0, 5) / 2 * math.sqrt(500.0 / (100.0 * 500.0))
    fe = solve(case, modes=5).result("fe").omega
    assert fe == pytest.approx(exact, rel=1e-6)


def test_fe_hanging_string_with_bottom_mass():
    """Hanging string with a lumped mass at its free end (bottom mass, buoyancy, added mass).

    Derived here: with T(z) = T_b + w z (z up from the mass, T_b its submerged weight) and
    x = 2 omega sqrt(m T) / w, u = A J0(x) + B Y0(x); the top is fixed, u(x_t) = 0, and the
    mass obeys -M_I omega^2 u = T_b du/dz = omega sqrt(m T_b) du/dx at x_b, where M_I is the
    mass plus its added mass. Tolerance 1e-5 (measured 5e-12): leaving out the added mass
    (0.5 t of 10.5 t) moves mode 1 by 1 %, a thousand times the tolerance.
    """
    mass, volume, ca = 10.0e3, 1.0, 0.5
    case = string_case(
        1.0e-3,
        bottom="free",
        bottom_mass=mass,
        bottom_mass_volume=volume,
        bottom_mass_added_mass_coefficient=ca,
    )
    m, w, length = 100.0, 500.0, 500.0
    t_b = G * (mass - RHO * volume)
    inertia = mass + ca * RHO * volume

    def f(omega):
        xb = 2 * omega * math.sqrt(m * t_b) / w
        xt = 2 * omega * math.sqrt(m * (t_b + w * length)) / w
        c = omega * math.sqrt(m * t_b)
        a11, a12 = j0(xt), y0(xt)
        a21 = inertia * omega**2 * j0(xb) - c * j1(xb)
        a22 = inertia * omega**2 * y0(xb) - c * y1(xb)
        return a11 * a22 - a12 * a21

    exact = _roots(f, 5, 2.0)
    fe = solve(case, modes=5).result("fe").omega
    assert fe == pytest.approx(exact, rel=1e-5)


#: beta_n L of the clamped-clamped and clamped-pinned beams (Blevins, Formulas for natural
#: frequency and mode shape, 1979, Table 8-1), roots of cos x cosh x = 1 and tan x = tanh x.
CLAMPED_CLAMPED = [4.73004074, 7.85320462, 10.9956078, 14.1371655, 17.2787597]
CLAMPED_PINNED = [3.92660231, 7.06858275, 10.2101761, 13.3517688, 16.4933614]


@pytest.mark.parametrize(
    "top, bottom, beta_l",
    [("fixed", "fixed", CLAMPED_CLAMPED), ("fixed", "pinned", CLAMPED_PINNED)],
)
def test_fe_fixed_ends_match_beam_theory(top, bottom, beta_l):
    """Fixed ends: omega = (beta L)^2 sqrt(EI / (m L^4)) for a beam without tension.

    The tension is 1e-3 N (T L^2 / EI = 5e-10), so the beam values hold; the beta L roots are
    checked here against their transcendental equations. Tolerance 1e-5 (measured 3.5e-8).
    """
    if bottom == "fixed":

        def equation(x):
            return np.cos(x) - 1 / np.cosh(x)  # cos x cosh x = 1, divided by cosh x
    else:

        def equation(x):
            return np.sin(x) - np.tanh(x) * np.cos(x)  # tan x = tanh x, times cos x

    x = np.array([brentq(equation, b - 0.01, b + 0.01, xtol=1e-14) for b in beta_l])
    assert x == pytest.approx(beta_l, abs=1e-7)
    case = beam_case(tension=1.0e-3, top=top, bottom=bottom)
    m = RHO * math.pi / 4 * 0.5**2
    exact = x**2 * math.sqrt(3.0e8 / (m * 400.0**4))
    fe = solve(case, modes=5).result("fe").omega
    assert fe == pytest.approx(exact, rel=1e-5)


def test_flex_joint_limits():
    """A flex joint of zero stiffness is a pin; a very stiff one (1e6 EI/L) is a fixed end."""
    pinned = solve(beam_case(), modes=5).result("fe").omega
    zero = (
        solve(
            beam_case(
                top="flex_joint",
                bottom="flex_joint",
                top_end={"rotational_stiffness": 0.0},
                bottom_end={"rotational_stiffness": 0.0},
            ),
            modes=5,
        )
        .result("fe")
        .omega
    )
    assert zero == pytest.approx(pinned, rel=1e-12)
    stiff = 1e6 * 3.0e8 / 400.0
    springs = (
        solve(
            beam_case(
                top="flex_joint",
                bottom="flex_joint",
                top_end={"rotational_stiffness": stiff},
                bottom_end={"rotational_stiffness": stiff},
            ),
            modes=5,
        )
        .result("fe")
        .omega
    )
    fixed = solve(beam_case(top="fixed", bottom="fixed"), modes=5).result("fe").omega
    assert springs == pytest.approx(fixed, rel=1e-5)
    assert np.all(springs > pinned)


def test_kirk_equals_eq8_closed_form_on_table1_riser():
    """kirk is Kirk et al. (1979) eq 8 exactly: omega_m^2 = [EI k^4 + k^2 T(d/2)] / mu_t.

    Hand calculation from Table 1 (US units converted here): mu_t = 172.42 lb/ft + mud in the
    bore + added mass (Ca = 1 on the 16 in pipe), the tension at mid-length T1 - w d / 2.
    Tolerance 1e-10 (the code integrates the sine modes numerically; measured 1e-14).
    """
    from riser_cli.case import load_case
    from tests.conftest import CASES

    ft, inch, lb, lbf = 0.3048, 0.0254, 0.45359237, 4.4482216152605
    d = 520 * ft
    a_i, a_o = math.pi / 4 * (14.75 * inch) ** 2, math.pi / 4 * (16 * inch) ** 2
    rho_w, rho_m = 64.0 * lb / ft**3, 89.8 * lb / ft**3
    mu_t = 172.42 * lb / ft + rho_m * a_i + rho_w * a_o
    w = G * (172.42 * lb / ft + rho_m * a_i - rho_w * a_o)
    ei = 30e6 * lbf / inch**2 * math.pi / 64 * ((16 * inch) ** 4 - (14.75 * inch) ** 4)
    k = np.arange(1, 11) * math.pi / d
    t_mid = 1.927e5 * lbf - w * d / 2
    eq8 = np.sqrt((ei * k**4 + k**2 * t_mid) / mu_t)
    case = load_case(CASES / "api2j-500-20-1.yaml").case
    kirk = solve(case, methods=("kirk",)).result("kirk").omega
    assert kirk == pytest.approx(eq8, rel=1e-10)
    # the paper's own statement for this riser: T1 = 9.13 s at T_r = 1.95 (eq 8 / Fig 2)
    assert 2 * math.pi / kirk[0] == pytest.approx(9.13, rel=0.01)


@pytest.mark.parametrize(
    "path",
    ["api2j-500-20-1", "drillship-1500m", "mining-riser-5000m"],
)
def test_fe_mesh_convergence_default_mesh(path):
    """Periods change by less than 0.1 % when the element count doubles from the default.

    Measured (10 modes): API 2J 3e-7, drill ship 5e-8, mining riser 7e-8 (Hermite elements
    converge as h^4); the default is 200 elements or 10 per mode, graded finer at stiff ends
    and changes of bending stiffness (docs/meshing.md), so it is at least as close to the
    doubled mesh as the uniform 200.
    """
    from riser_cli.case import load_case
    from tests.conftest import CASES

    case = load_case(CASES / f"{path}.yaml").case
    n = default_elements(10)
    coarse = solve(case, mesh=MeshSettings(elements=n)).result("fe").periods
    fine = solve(case, mesh=MeshSettings(elements=2 * n)).result("fe").periods
    default = solve(case, mesh=MeshSettings()).result("fe").periods
    assert np.max(np.abs(default / fine - 1)) <= np.max(np.abs(coarse / fine - 1)) + 1e-9
    assert np.max(np.abs(coarse / fine - 1)) < 1e-3
    assert np.max(np.abs(coarse / fine - 1)) < 1e-5  # what it actually is
