"""Kirk, Etok & Cooper (1979) Table 2: natural periods of the Table 1 riser at T_r = 1.

The riser (16 x 14.75 in, 172.42 lb/ft in air, mud 89.8 lb/ft3, water 64.0 lb/ft3) stands in
520, 600, 700 and 800 ft of water with the top tension equal to its effective weight, so the
effective tension falls linearly to zero at the bottom ball joint. The cases are in
``tests/cases/kirk1979-table2-<depth>ft.yaml`` (520 ft also in the bundled API 2J case).

Which mass per length Kirk et al. used: the paper does not state the added mass. With the
mass of the pipe (172.42 lb/ft), the mud in the bore and an added mass of Ca = 1.0 on the 16 in
outer diameter, the two-term Rayleigh-Ritz method reproduces all 16 values of the paper's eq B9
column within 0.15 % (printed to 2-4 digits), and the exact solution (fe and power_series)
reproduces 14 of the 15 usable exact (Frobenius) values within 0.35 %. Ca = 0 or 0.5 would put
every value 13 % or 6 % low (docs/natural_frequency.md), so the assumption is pinned down.

Published numbers that are not matched, and why:

- 700 ft mode 3 of the Frobenius column, 5.90 s: a misprint (out of sequence; the exact value
  is 5.13 s); not compared (docs/standards.md 4.2).
- 800 ft mode 2 of the Frobenius column, 10.08 s: the exact solution of this model is 9.90 s
  (fe, power_series and a 50-term Galerkin agree to 1e-5), 1.76 % below the printed value,
  while every other exact value agrees within 0.35 %. The ratio Frobenius / eq 8 of the paper
  for mode 2 (1.024, 1.044, 1.065, 1.106 over the four depths) breaks its own trend at 800 ft;
  the computed ratios run 1.025, 1.040, 1.060, 1.081. Taken as an error of the paper; the test
  asserts the 1.76 % (within 2 %) so that any change shows.
- The "eqn 8" column is not eq 8: eq 8 (kirk, checked exactly against its closed form in
  test_natural_frequency.py) gives mode 1 periods 2.8 to 4.0 % longer. The column is what
  Kirk's eq 13 gives with the E(m, n) term left out, as the paper says it did (4 coupled sine
  terms, ``galerkin_coupling: kirk``): all 16 values within 0.3 %.

Tolerances: the issue's 1.5 % for the exact column; for the approximate columns the rounding
of the printed value (half a unit of its last digit) plus 0.3 %.
"""

from __future__ import annotations

import numpy as np
import pytest

from riser_cli.case import load_case
from riser_cli.solvers.natural_frequency import solve_natural_frequency
from tests.conftest import ROOT

#: Kirk et al. (1979) Table 2 as printed: (exact Frobenius, eqn 8, eqn B9) per depth [s]
TABLE2 = {
    520: ([16.1, 6.5, 3.56, 2.22], [14.45, 6.35, 3.53, 2.21], [16.0, 6.6, 3.6, 2.24]),
    600: ([18.06, 7.60, 4.29, 2.75], [15.81, 7.28, 4.22, 2.73], [17.83, 7.71, 4.36, 2.78]),
    700: ([20.29, 8.81, 5.90, 3.38], [17.26, 8.27, 5.00, 3.34], [19.86, 8.95, 5.26, 3.45]),
    800: ([22.32, 10.08, 5.90, 3.97], [18.55, 9.11, 5.65, 3.89], [21.65, 10.04, 6.08, 4.09]),
}
PRINTED_DECIMALS = {
    520: ([1, 1, 2, 2], [2, 2, 2, 2], [1, 1, 1, 2]),
    600: ([2] * 4, [2] * 4, [2] * 4),
    700: ([2] * 4, [2] * 4, [2] * 4),
    800: ([2] * 4, [2] * 4, [2] * 4),
}
MISPRINT = {(700, 3)}  # Frobenius column, docs/standards.md 4.2
PAPER_ERROR = {(800, 2): 0.0176}  # Frobenius column, see the module docstring


def _run(depth):
    loaded = load_case(ROOT / "tests" / "cases" / f"kirk1979-table2-{depth}ft.yaml")
    settings = loaded.case.analyses.get("natural_frequency")
    result = solve_natural_frequency(loaded.case, settings)
    return settings, {r.reference.name: r for r in result.references}


def _periods(reference_result, method):
    found = next(r for r in reference_result.results if r.method == method)
    assert not found.skipped, found.skipped
    return found.periods


@pytest.fixture(scope="module", params=sorted(TABLE2))
def depth_run(request):
    return request.param, *_run(request.param)


def test_case_files_carry_the_printed_table(depth_run):
    """The test cases hold Table 2 as printed (the misprint as null), at T_r = 1."""
    depth, settings, refs = depth_run
    exact, eq8, b9 = TABLE2[depth]
    expected_exact = [None if (depth, k + 1) in MISPRINT else v for k, v in enumerate(exact)]
    assert list(refs["frobenius"].reference.periods) == expected_exact
    assert list(refs["eq_8"].reference.periods) == eq8
    assert list(refs["eq_b9"].reference.periods) == b9
    for ref in refs.values():
        assert ref.tension_ratio == pytest.approx(1.0, rel=1e-12)
    assert settings.galerkin_terms == 4 and settings.galerkin_coupling == "kirk"


@pytest.mark.parametrize("method", ["fe", "power_series"])
def test_exact_column_within_1_5_percent(depth_run, method):
    """fe and power_series reproduce the exact (Frobenius) column to 1.5 % (issue).

    Measured: |difference| <= 0.33 % on 14 values; 800 ft mode 2 -1.76 % (paper error, see the
    module docstring); 700 ft mode 3 not compared (misprint).
    """
    depth, _, refs = depth_run
    computed = _periods(refs["frobenius"], method)
    for k, printed in enumerate(TABLE2[depth][0]):
        mode = k + 1
        if (depth, mode) in MISPRINT:
            continue
        relative = computed[k] / printed - 1
        if (depth, mode) in PAPER_ERROR:
            assert relative == pytest.approx(-PAPER_ERROR[(depth, mode)], abs=0.001)
            assert abs(relative) < 0.02
            continue
        assert abs(relative) < 0.015, (depth, mode, computed[k], printed)
        assert abs(relative) < 0.0035, (depth, mode, computed[k], printed)  # measured


def test_fe_and_power_series_agree(depth_run):
    """Two independent exact solutions of the same equation: 1e-6 on the 4 periods.

    FE (200 Hermite elements, converged to 1e-7) against the power series (exact to rounding).
    """
    _, _, refs = depth_run
    fe = _periods(refs["frobenius"], "fe")
    series = _periods(refs["frobenius"], "power_series")
    assert fe == pytest.approx(series, rel=1e-6)


def _tolerance(value, decimals):
    return 0.5 * 10.0 ** (-decimals) / value + 0.003


def test_rayleigh_ritz_reproduces_eq_b9_column(depth_run):
    """Kirk Appendix B pairs (r, r + 1) against the eqn B9 column: measured <= 0.15 %."""
    depth, _, refs = depth_run
    computed = _periods(refs["eq_b9"], "rayleigh_ritz")
    printed, decimals = TABLE2[depth][2], PRINTED_DECIMALS[depth][2]
    for k, value in enumerate(printed):
        assert computed[k] == pytest.approx(value, rel=_tolerance(value, decimals[k]))


def test_kirk_eq13_without_e_term_reproduces_eq_8_column(depth_run):
    """The published "eqn 8" column is Kirk's eq 13 without E(m, n): measured <= 0.3 %."""
    depth, _, refs = depth_run
    computed = _periods(refs["eq_8"], "galerkin")
    printed, decimals = TABLE2[depth][1], PRINTED_DECIMALS[depth][1]
    for k, value in enumerate(printed):
        assert computed[k] == pytest.approx(value, rel=_tolerance(value, decimals[k]))


def test_eq8_itself_differs_from_the_eq_8_column_in_mode_1(depth_run):
    """Eq 8 (kirk) matches modes 2-4 of the "eqn 8" column (0.6 %) but not mode 1 (+2.8-4.0 %).

    This documents that the column was not computed with eq 8 alone; see the module docstring.
    """
    depth, _, refs = depth_run
    computed = _periods(refs["eq_8"], "kirk")
    printed = np.array(TABLE2[depth][1])
    relative = computed / printed - 1
    assert 0.027 < relative[0] < 0.041
    assert np.all(np.abs(relative[1:]) < 0.006)


def test_kirk_is_eq_8_exactly_at_every_depth(depth_run):
    """Kirk's method at T_r = 1 is eq 8 exactly at every depth of Table 2:
    omega_m^2 = [EI k^4 + k^2 T(d/2)] / mu_t with k = m pi / d and, at T_r = 1, the tension at
    mid-length half the effective weight w d (hand calculation from the Table 1 pipe in US
    units, as in test_natural_frequency.py for the case's own tension). Tolerance 1e-10 (the
    code integrates the sine modes numerically)."""
    import math

    depth, _, refs = depth_run
    ft, inch, lb, lbf = 0.3048, 0.0254, 0.45359237, 4.4482216152605
    g = 9.80665
    d = depth * ft
    a_i, a_o = math.pi / 4 * (14.75 * inch) ** 2, math.pi / 4 * (16 * inch) ** 2
    rho_w, rho_m = 64.0 * lb / ft**3, 89.8 * lb / ft**3
    mu_t = 172.42 * lb / ft + rho_m * a_i + rho_w * a_o
    w = g * (172.42 * lb / ft + rho_m * a_i - rho_w * a_o)
    ei = 30e6 * lbf / inch**2 * math.pi / 64 * ((16 * inch) ** 4 - (14.75 * inch) ** 4)
    k = np.arange(1, 5) * math.pi / d
    eq8 = 2 * math.pi / np.sqrt((ei * k**4 + k**2 * w * d / 2) / mu_t)
    computed = np.asarray(_periods(refs["eq_8"], "kirk"))
    np.testing.assert_allclose(computed, eq8, rtol=1e-10)
