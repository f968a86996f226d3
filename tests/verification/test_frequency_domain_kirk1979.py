"""``kirk`` frequency domain: the equivalent damping of eq 45 by hand, and the paper's numbers.

Kirk, Etok & Cooper (1979) eq 45 gives the equivalent linear damping ratio of sine mode m from
the imaginary part of the denominator of their eq 30,

    zeta_m = rho Cd D integral |u_r(x)| phi_m(x)^2 dx / (pi mu_t d omega_m),

(|u_r| = sqrt(a^2 + b^2), the amplitude of the relative velocity; the 1/pi is their
``|cos wt| -> 2/pi`` over the factor 2 of ``2 zeta omega_m omega``; the copy of the paper is
garbled here, the form follows from their eqs 26-30). With the drag coefficient per length
``c0 = rho Cd D / 2``, the mean linearisation ``G = (2/pi) |u_r|``, the modal mass
``M_mm = mu_t d / 2`` and the modal damping ``C_mm = integral c0 G phi_m^2`` this is
``zeta_m = C_mm / (2 M_mm omega_m)``, the form in ``riser_cli.solvers.frequency_domain.kirk``.

The riser of every test is the paper's Table 1 riser (``cases/api2j-500-20-1.yaml``); its
numbers are written out below in the paper's units, so the hand values do not come from the
code's section properties.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from riser_cli.case import load_case
from riser_cli.model.analyses import FrequencyDomainSettings, MeshSettings
from riser_cli.model.environment import Current, CurrentProfile
from riser_cli.model.vessel import HarmonicComponent
from riser_cli.solvers.frequency_domain import solve_frequency_domain
from tests.conftest import CASES

# --- Kirk et al. (1979) Table 1 by hand, SI ------------------------------------------------
FT, IN, LB = 0.3048, 0.0254, 0.45359237
G = 9.80665
LBF = LB * G
PSI = LBF / IN**2
LENGTH = 520.0 * FT  # d [m]
RHO_W = 64.0 * LB / FT**3  # 64.0 lb/ft^3 (the copy's 60.4 is an extraction error)
RHO_C = 89.8 * LB / FT**3  # mud
A_I = math.pi / 4 * (14.75 * IN) ** 2
A_O = math.pi / 4 * (16.0 * IN) ** 2
M_S = 172.42 * LB / FT  # riser in air [kg/m]
MU_T = M_S + RHO_C * A_I + 1.0 * RHO_W * A_O  # with contents and added mass (Ca = 1): 548.1 kg/m
W = G * (M_S + RHO_C * A_I - RHO_W * A_O)  # effective weight: 2767 N/m
E = 30.0e6 * PSI
EI = E * math.pi / 64 * ((16.0 * IN) ** 4 - (14.75 * IN) ** 4)
T_TOP = 1.927e5 * LBF
C_D, D_DRAG = 1.10, 26.0 * IN
C0 = 0.5 * RHO_W * C_D * D_DRAG  # 372.4 kg/m^2


def omega_eq8(n):
    """Kirk eq 8 for the uniform pinned riser, top at MWL: the tension at mid-length."""
    k = np.asarray(n) * math.pi / LENGTH
    return np.sqrt((EI * k**4 + k**2 * (T_TOP - W * LENGTH / 2)) / MU_T)


@pytest.fixture(scope="module")
def api2j():
    return load_case(CASES / "api2j-500-20-1.yaml").case


def _with(case, *, waves=None, current=None, period, surge_m, phase_deg, offset=None):
    env = dataclasses.replace(case.environment, waves=waves, current=current)
    motion = dataclasses.replace(
        case.vessel.motion,
        period=period,
        surge=HarmonicComponent(surge_m, math.radians(phase_deg)),
    )
    vessel = dataclasses.replace(case.vessel, motion=motion)
    if offset is not None:
        vessel = dataclasses.replace(vessel, offset=offset)
    return dataclasses.replace(case, environment=env, vessel=vessel)


def test_eq45_damping_ratio_by_hand_in_a_current(api2j):
    """Eq 45 by hand. A linear current V(x) = V_b + (V_s - V_b)(1 - x/d) of 0.6 m/s at MWL and
    0.3 m/s at the sea bed, and a 0.01 m surge at 9.13 s (dynamic relative speed below
    0.02 m/s, less than the current everywhere): the paper's mean linearisation is then
    exactly the current speed, <|V + v cos wt|> = V. With phi_m = sin(m pi x/d),
    integral (1 - x/d) sin^2 = d/4 and integral sin^2 = d/2 for every m, so

        zeta_m = c0 integral V phi_m^2 / (2 (mu_t d/2) omega_m) = c0 (V_s + V_b) / (4 mu_t omega_m),

    omega_m from eq 8 (above). Hand values: zeta = 22.09, 10.36, 6.31, 4.26 % for modes 1-4,
    periods 9.080, 4.260, 2.593, 1.752 s. Measured difference 1e-15; tolerance 1e-9 (the
    integrals are quadratures of smooth functions on 200 elements). A missing factor 2, the
    wrong modal mass or the wrong natural frequency moves it by O(1)."""
    v_s, v_b = 0.6, 0.3
    case = _with(
        api2j,
        current=Current(0.0, CurrentProfile("linear", v_s, v_b)),
        period=9.13,
        surge_m=0.01,
        phase_deg=0.0,
        offset=0.0,
    )
    settings = FrequencyDomainSettings(
        mesh=MeshSettings(elements=200), methods=("kirk",), modes=4, kirk_drag="mean"
    )
    kirk = solve_frequency_domain(case, settings).method("kirk")
    n = np.arange(1, 5)
    omega = omega_eq8(n)
    zeta = C0 * (v_s + v_b) / (4 * MU_T * omega)
    assert zeta[0] == pytest.approx(0.2209, abs=5e-5)  # the hand value quoted above
    assert kirk.natural_periods == pytest.approx(2 * math.pi / omega, rel=1e-9)
    assert kirk.damping_ratios == pytest.approx(zeta, rel=1e-9)
    # the premise: the relative speed stays below the current, so G is the current speed
    dynamic = np.abs(kirk.displacement[:, 0, 0]).max() * 2 * math.pi / 9.13
    assert dynamic < 0.1 * v_b


# --- the paper's first-mode resonance (Discussion of results, Figs 4 and 7a) -----------------
#
# T = 9.13 s, H/L = 1/15 (H = 28.5 ft), Cd = 1.10, no current (the paper's dynamic analysis
# leaves it out), four sine modes and the paper's drag (|cos wt| -> 2/pi). The TLP surge for
# Fig 4 is not legible in the copy (Fig 3 is a transfer function); Fig 5 gives +/-0.16 ft and
# +/-0.12 ft for the mode-2 resonance at H/L = 1/15 and 1/20, and the text says the surge there is
# about 1/16 of that at the first resonance: +/-2.56 ft here (1.92 ft at H/L = 1/20). The phase
# of the surge behind the wave velocity is Table 1's 75 deg (the text: about 90 deg).
PAPER_STRESS_PSI = 3066.0  # max dynamic bending stress, at 65 % of the water depth
PAPER_BOTTOM_ANGLE_DEG = 1.43  # dynamic bottom angle, mode 1
SURGE_FT = {28.5: 2.56, 21.4: 1.92}


def _paper_resonance(case, height_ft):
    waves = dataclasses.replace(case.environment.waves, height=height_ft * FT, period=9.13)
    return _with(case, waves=waves, period=9.13, surge_m=SURGE_FT[height_ft] * FT, phase_deg=75.0)


@pytest.fixture(scope="module")
def resonance(api2j):
    settings = FrequencyDomainSettings(
        mesh=MeshSettings(elements=200), methods=("kirk", "fe"), modes=4, kirk_drag="mean"
    )
    return {h: solve_frequency_domain(_paper_resonance(api2j, h), settings) for h in SURGE_FT}


def test_first_mode_resonance_against_the_paper(resonance):
    """Kirk et al.: +/-3066 lb/in^2 at 65 % of the depth, bottom angle 1.43 deg; for
    H/L = 1/15 the stress is about 15 % higher than for 1/20 although the surge is 33 % higher
    (nonlinear damping). Measured: kirk 2976 lb/in^2 (-2.9 %) at 72.5 % (its curve is flat, 2922
    at 65 %), bottom angle 1.54 deg (+7.8 %), 1/15 over 1/20: 1.175; fe 2834 lb/in^2 (-7.6 %)
    at 66 %, 1.36 deg (-4.7 %), 1.21. Tolerances: 15 % on stress and angle, 0.1 of the depth on
    the location, 1.10-1.25 on the ratio: the surge amplitude is inferred (above), a 90 deg
    phase instead of 75 deg lowers the stress by 8 %, and the added mass (Ca = 1, needed for the
    paper's periods) is not stated."""
    r = resonance[28.5]
    s = r.problem.nodes / r.problem.nodes[-1]
    for method in ("kirk", "fe"):
        m = r.method(method)
        stress = m.envelope.dynamic["bending_stress"]
        i = int(np.argmax(stress))
        assert stress[i] / PSI == pytest.approx(PAPER_STRESS_PSI, rel=0.15)
        assert abs(s[i] - 0.65) <= 0.10
        bottom = math.degrees(m.envelope.dynamic["angle"][-1])
        assert bottom == pytest.approx(PAPER_BOTTOM_ANGLE_DEG, rel=0.15)
        lower = resonance[21.4].method(method).envelope.dynamic["bending_stress"].max()
        assert 1.10 <= stress.max() / lower <= 1.25 < 2.56 / 1.92


def test_eq45_at_the_resonance_from_the_relative_velocity(resonance):
    """Eq 45 as the paper writes it, evaluated here from the converged response: |u_r| from the
    wave velocity and the riser velocity -i w v at the nodes, the trapezoidal rule for
    integral |u_r| sin^2(pi x/d), mu_t and omega_1 (eq 8) by hand. This checks the paper's
    2/pi mean linearisation and the normalisation in a drag-dominated, non-uniform case.
    Measured difference 7e-5; tolerance 1e-3 (trapezoid against kirk's Gauss quadrature of
    the nodal G interpolated linearly)."""
    r = resonance[28.5]
    kirk = r.method("kirk")
    p = r.problem
    omega = 2 * math.pi / 9.13
    u_r = p.fluid_velocity[:, 0, 0] - 1j * omega * kirk.displacement[:, 0, 0]
    x = p.nodes
    f = np.abs(u_r) * np.sin(math.pi * x / LENGTH) ** 2
    integral = float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(x)))
    zeta_1 = RHO_W * C_D * D_DRAG * integral / (math.pi * MU_T * LENGTH * omega_eq8(1))
    assert kirk.damping_ratios[0] == pytest.approx(zeta_1, rel=1e-3)


def test_mode_1_damping_against_the_papers_own_stress(resonance):
    """The paper's printed 6.2 % is not reproduced: kirk gives 19.2 % (mode 2: 7.5 %). The
    paper's own stress says why. At resonance one mode balances its load against its damping,
    a_1 = F_1 / (2 zeta_1 omega_1^2); the surge loads mode 1 through the rigid-body inertia and
    the tension gradient, F_1 / omega_1^2 = (2/pi) A (1 + 2 w / (mu_t d omega_1^2)) = 0.722 A, and
    3066 lb/in^2 = E (D_o/2) (pi/d)^2 a_1 gives a_1 = 1.28 m (4.2 ft). So
    zeta_1 = 0.722 A / (2 a_1) = 22 % for A = 2.56 ft; with 6.2 % the same balance gives
    a_1 = 4.5 m and 10,900 lb/in^2. kirk's 19.2 % is 13 % below the 22 %, which leaves out the
    wave-drag load (raising it) and the higher modes in the 3066 (lowering it). Tolerance 25 %
    for those and the inferred surge; the printed 6.2 % lies a factor 3.5 below."""
    kirk = resonance[28.5].method("kirk")
    omega = 2 * math.pi / 9.13
    load = (2 / math.pi) * SURGE_FT[28.5] * FT * (1 + 2 * W / (MU_T * LENGTH * omega**2))
    a_1 = PAPER_STRESS_PSI * PSI / (E * 8.0 * IN * (math.pi / LENGTH) ** 2)
    implied = load / (2 * a_1)
    assert a_1 / FT == pytest.approx(4.2, abs=0.05)
    assert implied == pytest.approx(0.22, abs=0.005)
    assert kirk.damping_ratios[0] == pytest.approx(implied, rel=0.25)
    assert kirk.damping_ratios[0] > kirk.damping_ratios[1]
