"""Temperature (issue 17): the thermal force of a restrained riser and the Euler buckling of a
compressed length, against hand calculations and a second method.

- a fixed-fixed pipe heated by dT carries ``-E A_s alpha dT`` more effective tension at every
  station (hand calculation, with the wall area written ``pi t (OD - t)``);
- a linear tensioner of stiffness k in series with the pipe restrains part of the growth:
  ``dT = -sum(alpha dT L_i) / (sum L_i / EA_i + 1 / k)`` (springs in series);
- a riser free to grow (a constant-tension tensioner, a free bottom end) keeps its tension: the
  lumped-mass line, which lengthens its segments by ``alpha dT`` and finds the tension by its
  own statics, agrees, and its free end drops by ``alpha dT L``;
- the Euler load of a compressed pinned column ``pi^2 EI / L^2`` (closed form), and, as a second
  method, the fe natural frequency of the same column, whose square falls linearly to zero as
  the compression approaches it: ``omega^2 ~ 1 - P / P_cr``.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

import riser_cli as riser
from riser_cli.checks.euler_buckling import compressed_stretches, euler_load
from riser_cli.model.analyses import (
    LumpedMassSettings,
    NaturalFrequencySettings,
    PropertiesSettings,
)
from riser_cli.physics.properties import operating_tension_change
from riser_cli.pipeline.run import run_analysis
from riser_cli.solvers.lumped_mass import solve_lumped_mass
from riser_cli.solvers.natural_frequency import solve_natural_frequency
from riser_cli.solvers.properties import solve_properties

E, ALPHA = 207e9, 1.17e-5
OD, T = 0.2731, 0.0159
#: Wall area of a tube from its thickness, pi t (OD - t): the same area as pi/4 (OD^2 - ID^2)
#: written another way [m^2].
A_S = math.pi * T * (OD - T)

PIPE = {
    "name": "hot pipe",
    "environment": {"water_depth": 100.0, "sea_temperature": "4 degC"},
    "riser": {
        "top_tension": 2.0e5,
        "sections": [{"name": "pipe", "length": 100.0, "outer_diameter": OD, "wall_thickness": T}],
    },
}


def _case(temperature=None, **riser_keys):
    doc = copy.deepcopy(PIPE)
    if temperature is not None:
        doc["riser"]["contents_temperature"] = temperature
    for key, value in riser_keys.items():
        if key == "vessel":
            doc["vessel"] = value
        else:
            doc["riser"][key] = value
    return riser.load_case(doc).case


def _tension(case) -> np.ndarray:
    return solve_properties(case, PropertiesSettings()).line.effective_tension


def test_a_fixed_fixed_pipe_heated_carries_e_a_alpha_dt_of_compression():
    """Hand calculation ``dT_eff = -E A_s alpha dT`` with dT = 90 - 4 K (relative 1e-9: the
    wall area's two forms agree to round-off). The wall tension changes as much (no pressure
    changes)."""
    cold = _case(axial_restraint="fixed")
    hot = _case("90 degC", axial_restraint="fixed")
    expected = -E * A_S * ALPHA * 86.0
    assert hot.riser.contents_temperature == pytest.approx(363.15)
    change = _tension(hot) - _tension(cold)
    np.testing.assert_allclose(change, expected, rtol=1e-9)
    line_hot = solve_properties(hot, PropertiesSettings()).line
    line_cold = solve_properties(cold, PropertiesSettings()).line
    np.testing.assert_allclose(line_hot.wall_tension - line_cold.wall_tension, expected, rtol=1e-9)


def test_a_cooled_fixed_pipe_gains_tension():
    """Contents colder than the sea (dT = -4 K) pull a fixed pipe: +E A_s alpha 4."""
    change = _tension(_case("0 degC", axial_restraint="fixed")) - _tension(
        _case(axial_restraint="fixed")
    )
    np.testing.assert_allclose(change, E * A_S * ALPHA * 4.0, rtol=1e-9)


def test_a_tensioner_spring_restrains_part_of_the_growth_in_series_with_the_pipe():
    """Two sections of different walls (EA_1, EA_2) and a linear tensioner k with compensator
    factor f: ``dT = -alpha dT (L_1 + L_2) / (L_1 / EA_1 + L_2 / EA_2 + 1 / (f k))``, hand
    calculation of springs in series (relative 1e-9)."""
    doc = copy.deepcopy(PIPE)
    doc["riser"]["sections"] = [
        {"length": 40.0, "outer_diameter": OD, "wall_thickness": T},
        {"length": 60.0, "outer_diameter": OD, "wall_thickness": 2 * T},
    ]
    doc["riser"]["contents_temperature"] = "50 degC"
    k, f = 3.0e7, 0.5
    doc["vessel"] = {"tensioner": {"type": "linear", "stiffness": k, "compensator_factor": f}}
    case = riser.load_case(doc).case
    ea1 = E * math.pi * T * (OD - T)
    ea2 = E * math.pi * 2 * T * (OD - 2 * T)
    expected = -ALPHA * 46.0 * 100.0 / (40.0 / ea1 + 60.0 / ea2 + 1.0 / (f * k))
    assert operating_tension_change(case.riser, case.environment) == pytest.approx(expected, 1e-9)
    cold = copy.deepcopy(doc)
    del cold["riser"]["contents_temperature"]
    change = _tension(case) - _tension(riser.load_case(cold).case)
    np.testing.assert_allclose(change, expected, rtol=1e-9)
    # fixed ends are the limit of a stiff tensioner: the pipe alone
    fixed = riser.load_case({**doc, "riser": {**doc["riser"], "axial_restraint": "fixed"}}).case
    assert operating_tension_change(fixed.riser, fixed.environment) == pytest.approx(
        -ALPHA * 46.0 * 100.0 / (40.0 / ea1 + 60.0 / ea2), 1e-9
    )


def test_a_constant_tension_riser_is_not_loaded_by_a_uniform_temperature_rise():
    """The default tensioner holds a constant tension: every tension and pressure of the
    properties analysis is the same hot or cold (exactly)."""
    hot, cold = _case("120 degC"), _case()
    assert hot.riser.axial_restraint_stiffness == 0.0
    a = solve_properties(hot, PropertiesSettings()).line
    b = solve_properties(cold, PropertiesSettings()).line
    np.testing.assert_array_equal(a.effective_tension, b.effective_tension)
    np.testing.assert_array_equal(a.wall_tension, b.wall_tension)


def test_a_free_hanging_line_grows_without_tension_in_the_lumped_mass_statics():
    """Second model, with no thermal tension term of its own: the lumped-mass line lengthens
    every segment by alpha dT and solves its statics. Hanging from a fixed top, it carries
    the same tension hot and cold (relative 1e-6: the Newton tolerance) and its free end sits
    alpha dT L lower (to 1 %: the elastic stretch under the tension is the same in both)."""
    doc = copy.deepcopy(PIPE)
    doc["riser"].pop("top_tension")
    doc["riser"]["bottom"] = {"connection": "free"}
    doc["environment"]["water_depth"] = 200.0  # the end hangs clear of the sea bed
    settings = LumpedMassSettings.from_options({"segments": 20, "duration": 0.0})
    results = []
    for temperature in (None, "90 degC"):
        d = copy.deepcopy(doc)
        if temperature:
            d["riser"]["contents_temperature"] = temperature
        results.append(solve_lumped_mass(riser.load_case(d).case, settings))
    cold, hot = (r.static for r in results)
    np.testing.assert_allclose(
        hot.effective_tension, cold.effective_tension, rtol=1e-6, atol=1e-6 * cold.top_tension
    )
    drop = cold.position[-1, 2] - hot.position[-1, 2]
    assert drop == pytest.approx(ALPHA * 86.0 * 100.0, rel=1e-2)


def test_a_taut_line_between_fixed_points_loses_e_a_alpha_dt_in_the_lumped_mass_statics():
    """Fixed-fixed by the second model: a vertical line 99.9 m long between points 100 m apart
    (pretensioned), heated by 30 K. The lumped-mass segments grow by alpha dT and the line's
    own statics give the tension drop ``EA (l / L0) (1 / (1 + alpha dT) - 1)`` (its strain
    measure ``(l - L0) / L0``; -E A_s alpha dT to first order), uniform along the line
    (relative 1e-6: the Newton tolerance)."""
    doc = copy.deepcopy(PIPE)
    doc["riser"].pop("top_tension")
    doc["riser"]["top"] = {"position": [0.0, 0.0, 0.0]}
    doc["riser"]["bottom"] = {"position": [0.0, 0.0, -100.0]}
    doc["riser"]["sections"][0]["length"] = 99.9
    settings = LumpedMassSettings.from_options({"segments": 20, "duration": 0.0})
    tension = []
    for temperature in (None, "34 degC"):
        d = copy.deepcopy(doc)
        if temperature:
            d["riser"]["contents_temperature"] = temperature
        tension.append(
            solve_lumped_mass(riser.load_case(d).case, settings).static.effective_tension
        )
    d_eps = ALPHA * 30.0
    expected = E * A_S * (100.0 / 99.9) * (1.0 / (1.0 + d_eps) - 1.0)
    assert expected == pytest.approx(-E * A_S * d_eps, rel=2e-3)
    np.testing.assert_allclose(tension[1] - tension[0], expected, rtol=1e-6)


def test_every_analysis_sees_the_thermal_change_of_a_fixed_riser():
    """The tension the analyses start from: the static fe, the natural frequencies and the
    lumped-mass tensioner (a vertical riser: its top force) all carry the operating top
    tension ``top_tension - E A_s alpha dT`` of the properties (relative 1e-9; the lumped
    line's statics to 1e-6)."""
    case = _case("40 degC", axial_restraint="fixed", top_tension=1.5e6)
    expected = 1.5e6 - E * A_S * ALPHA * 36.0
    line = solve_properties(case, PropertiesSettings()).line
    assert line.top_tension == pytest.approx(expected, rel=1e-9)
    static = run_analysis(case, "static", present=False)
    assert static.summary["top_effective_tension_kN"] == pytest.approx(expected / 1e3, rel=1e-9)
    modes = solve_natural_frequency(case, NaturalFrequencySettings.from_options({"modes": 1}))
    assert modes.top_tension == pytest.approx(expected, rel=1e-9)
    settings = LumpedMassSettings.from_options({"segments": 20, "duration": 0.0})
    lumped = solve_lumped_mass(case, settings).static
    assert lumped.top_tension == pytest.approx(expected, rel=1e-6)


# ----------------------------------------------------------------------------- Euler


def _column(compression: float, elements: int = 200):
    """A weightless pinned-pinned pipe (buoyancy equal to its mass), fixed against growth,
    put into a uniform effective compression ``compression`` [N] by heating it."""
    doc = copy.deepcopy(PIPE)
    rho_w, db = 1025.0, 0.36
    pipe = doc["riser"]["sections"][0]
    pipe.update(buoyancy_diameter=db, mass_per_length=rho_w * math.pi / 4 * db**2)
    top = doc["riser"]["top_tension"]
    ea = E * A_S
    doc["riser"].update(
        axial_restraint="fixed",
        contents_temperature=277.15 + (top + compression) / (ea * ALPHA),
    )
    doc["analyses"] = {
        "natural_frequency": {"modes": 2, "elements": elements},
        "static": {},
    }
    doc["criteria"] = {"euler_buckling": {}}
    return riser.load_case(doc)


def _p_cr() -> float:
    ei = E * math.pi / 64 * (OD**4 - (OD - 2 * T) ** 4)
    return math.pi**2 * ei / 100.0**2


def test_the_euler_check_of_a_uniformly_compressed_pinned_column_is_the_closed_form():
    """Compression 0.6 P_cr over the whole 100 m: utilisation 0.6, L_c = L, P_cr = pi^2 EI / L^2
    (relative 1e-6: the weight is zero to round-off)."""
    p_cr = _p_cr()
    run = riser.run(_column(0.6 * p_cr), only=["properties"])
    entry = run.checks.summary["euler_buckling"]
    assert entry["pass"] is True
    assert entry["max_utilisation"] == pytest.approx(0.6, rel=1e-6)
    assert entry["compressed_length_m"] == pytest.approx(100.0, rel=1e-9)
    assert entry["critical_load_kN"] == pytest.approx(p_cr / 1e3, rel=1e-9)
    failed = riser.run(_column(1.2 * p_cr), only=["properties"]).checks.summary["euler_buckling"]
    assert failed["pass"] is False
    assert failed["max_utilisation"] == pytest.approx(1.2, rel=1e-6)


def test_the_fe_natural_frequency_goes_to_zero_at_the_euler_load():
    """Second method: a pinned beam under compression P has omega_1^2 proportional to
    ``1 - P / P_cr`` (tensioned-beam modes, Kirk et al. 1979 with T = -P); from the fe
    frequencies at 0.5 and 0.9 P_cr the ratio of squares is 0.2 (relative 1e-3: 200
    elements), and beyond P_cr the fe finds no mode (the stiffness is no longer positive)."""
    p_cr = _p_cr()
    settings = NaturalFrequencySettings.from_options({"modes": 2, "elements": 200})

    def omega1(fraction: float) -> float:
        result = solve_natural_frequency(_column(fraction * p_cr).case, settings)
        (fe,) = (r for r in result.results if r.method == "fe")
        return float(fe.omega[0])

    ratio = omega1(0.9) ** 2 / omega1(0.5) ** 2
    assert ratio == pytest.approx(0.2, rel=1e-3)
    beyond = solve_natural_frequency(_column(1.05 * p_cr).case, settings)
    (fe,) = (r for r in beyond.results if r.method == "fe")
    assert fe.skipped and "buckles" in fe.skipped


def test_compressed_stretches_end_at_the_zero_crossings():
    """A tension falling linearly through zero at s = 75 m: one stretch from 75 m to the end,
    its worst station the last; none for a tension that stays positive."""
    s = np.linspace(0.0, 100.0, 11)
    tension = 3.0e5 - 4.0e3 * s
    ((start, end, worst),) = compressed_stretches(s, tension)
    assert (start, end, worst) == (pytest.approx(75.0), 100.0, 10)
    assert compressed_stretches(s, tension + 1.0e6) == []
    assert euler_load(2.0, 3.0, 0.5) == pytest.approx(math.pi**2 * 2.0 / 1.5**2)


def test_the_pressure_part_is_the_poisson_end_cap_force_of_a_fixed_pipe():
    """With a change of internal pressure dp_i (uniform, given at the nodes), a fully fixed
    uniform pipe at constant temperature gets ``-(1 - 2 nu) dp_i A_i`` (hand calculation of the
    Poisson / end-cap term, relative 1e-9); a pressure linear along the pipe gives the same with
    its mean (the element integral is exact for it)."""
    from riser_cli.model.analyses import MeshSettings
    from riser_cli.physics.mesh import build_mesh

    case = _case(axial_restraint="fixed")
    mesh = build_mesh(case.riser, MeshSettings(elements=10))
    a_i = math.pi / 4 * (OD - 2 * T) ** 2
    dp = 30.0e6
    uniform = operating_tension_change(case.riser, case.environment, mesh, np.full(11, dp))
    assert uniform == pytest.approx(-(1 - 2 * 0.3) * dp * a_i, rel=1e-9)
    linear = operating_tension_change(
        case.riser, case.environment, mesh, np.linspace(0.0, 2 * dp, 11)
    )
    assert linear == pytest.approx(uniform, rel=1e-9)
    with pytest.raises(ValueError, match="mesh"):
        operating_tension_change(case.riser, case.environment, None, np.full(11, dp))


def test_a_fixed_pipe_with_an_operating_pressure_gets_the_end_cap_force_in_every_station():
    """The case's own `internal_pressure` (30 MPa at the top, over the contents column) enters
    the restrained pipe's tension: the change from installation is the surface pressure alone
    (the column was there when the ends were made up), so a fixed uniform pipe gets
    ``-(1 - 2 nu) p A_i`` at every station (hand calculation, relative 1e-6: the trapezoid
    integral of the pressure is exact for a uniform change, the tolerance is for round-off);
    with the pressure and 86 K of heating the two parts add (superposition, linear pipe)."""
    a_i = math.pi / 4 * (OD - 2 * T) ** 2
    p = 30.0e6
    cold = _tension(_case(axial_restraint="fixed"))
    pressurised = _tension(_case(axial_restraint="fixed", internal_pressure="30 MPa"))
    np.testing.assert_allclose(pressurised - cold, -(1 - 2 * 0.3) * p * a_i, rtol=1e-6)
    both = _tension(_case("90 degC", axial_restraint="fixed", internal_pressure="30 MPa"))
    expected = -(1 - 2 * 0.3) * p * a_i - E * A_S * ALPHA * 86.0
    np.testing.assert_allclose(both - cold, expected, rtol=1e-6)
    # a tensioner that holds a constant tension lets the pipe grow: no change
    free = _tension(_case(internal_pressure="30 MPa"))
    np.testing.assert_allclose(free, cold, rtol=0, atol=1e-6)


def test_a_fixed_tapered_pipe_is_restrained_by_its_local_axial_stiffness():
    """A fixed-fixed pipe that tapers from 0.2731 m x 15.9 mm to 0.36 m x 40 mm, heated by 86 K:
    ``dT = -alpha dT L / integral ds / EA(s)`` with EA(s) = E pi t (OD - t) of the local tube
    (hand integral by a 20001-point trapezoid rule in the test; relative 1e-6)."""
    doc = copy.deepcopy(PIPE)
    doc["riser"]["sections"][0]["taper"] = {"outer_diameter": 0.36, "wall_thickness": 0.040}
    doc["riser"]["axial_restraint"] = "fixed"
    cold = riser.load_case(copy.deepcopy(doc)).case
    doc["riser"]["contents_temperature"] = "90 degC"
    hot = riser.load_case(doc).case
    s = np.linspace(0.0, 100.0, 20001)
    od = OD + (0.36 - OD) * s / 100.0
    t = T + (0.040 - T) * s / 100.0
    inverse = 1.0 / (E * math.pi * t * (od - t))
    compliance = float(np.sum(0.5 * (inverse[1:] + inverse[:-1]) * np.diff(s)))
    expected = -ALPHA * 86.0 * 100.0 / compliance
    np.testing.assert_allclose(_tension(hot) - _tension(cold), expected, rtol=1e-6)


def test_a_tapered_joint_restrains_with_its_local_wall():
    """A pipe whose wall thickens linearly (a stress joint, same bore) against a linear
    tensioner k: the compliance of the taper is ``integral ds / (E A_s(s))`` with
    ``A_s = pi/4 (D^2 - d^2)``, D linear in s, in closed form
    ``L / (D_2 - D_1) [ln((D - d)/(D + d)) / 2d]_{D_1}^{D_2} / (E pi/4)``, and its end-cap
    growth ``(1 - 2 nu) p A_i`` times that; a second method is the same pipe cut into 400
    uniform steps of the local wall (relative 1e-5). The wall at the taper's top alone (a
    larger compliance) would give a 6 % larger force here."""
    bore, d1, d2, length = OD - 2 * T, OD, OD + 0.1, 30.0
    k, p, d_temp = 5.0e6, 20.0e6, 66.0

    def f(d: float) -> float:
        return math.log((d - bore) / (d + bore)) / (2.0 * bore)

    compliance = length / (d2 - d1) * (f(d2) - f(d1)) / (E * math.pi / 4.0)
    a_i = math.pi / 4.0 * bore**2
    free = ALPHA * d_temp * length + (1.0 - 2.0 * 0.3) * p * a_i * compliance
    expected = -free / (compliance + 1.0 / k)
    tensioner = {"tensioner": {"type": "linear", "stiffness": k}}
    doc = copy.deepcopy(PIPE)
    doc["environment"]["water_depth"] = length
    doc["riser"].update(
        contents_temperature="70 degC",
        internal_pressure="20 MPa",
        sections=[
            {
                "length": length,
                "outer_diameter": d1,
                "inner_diameter": bore,
                "taper": {"outer_diameter": d2, "inner_diameter": bore},
            }
        ],
    )
    doc["vessel"] = tensioner
    case = riser.load_case(doc).case
    # relative 1e-6: the trapezoid rule of the pressure part along the taper
    assert operating_tension_change(case.riser, case.environment) == pytest.approx(expected, 1e-6)
    steps = 400
    step = length / steps
    doc["riser"]["sections"] = [
        {
            "length": step,
            "outer_diameter": d1 + (d2 - d1) * (i + 0.5) / steps,
            "inner_diameter": bore,
        }
        for i in range(steps)
    ]
    stepped = riser.load_case(doc).case
    assert operating_tension_change(stepped.riser, stepped.environment) == pytest.approx(
        expected, rel=1e-5
    )
