"""Sea-bed friction of the lumped-mass model against closed forms.

The kernel (``riser_cli.numerics.lumped_mass._friction``) applies on every node in contact a
regularised Coulomb force, along the horizontal tangent t_h and across it, each with its own
coefficient (case keys ``seabed.axial_friction`` and ``seabed.friction``) and the regularisation
speed v_c (``seabed.friction_velocity``):

    F_a = -mu_a N g(v_a) t_h,   g(v) = v / sqrt(v^2 + v_c^2),
    F_l = -mu_l N v_l / sqrt(|v_l|^2 + v_c^2),

N being the node's vertical sea-bed reaction. The regularisation sets the tolerances here:

- sliding at a steady speed V the friction is mu N V / sqrt(V^2 + v_c^2), short of Coulomb's
  mu N by (v_c / V)^2 / 2 (0.5 % at V = 10 v_c): the closed forms below carry that factor
  exactly, so what is left is time integration and the geometry of the first segment;
- the law has no sticking: under a load F below the break-out force mu N a line creeps at the
  speed where mu N g(v) = F, about v_c r / sqrt(1 - r^2) for r = F / (mu N) (0.58 v_c at
  r = 0.5). "Nothing slides" therefore reads "the line creeps at that speed, a fraction of v_c,
  and the friction balances the load"; a smaller v_c makes the creep proportionally slower.

Cases: a 100 m line resting straight on the sea bed (top 1 mm above it, free end), pulled along
its axis by a top moving at constant speed through the solver; and the same line with every
node free under a uniform current across it (the drag per metre is then the same at every
node, so the line translates as a whole), integrated with the kernel and the solver's
generalized-alpha Newton step. Axial and lateral coefficients differ (0.3 and 0.8) so that a
swap of the two fails every test. Last, the bundled catenary mooring line with friction and
sway: a near-Coulomb v_c converges (it did not before ``limit_friction_step``) and the answer
converges as v_c falls.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
import yaml
from scipy.optimize import brentq

from riser_cli.case import resolve
from riser_cli.model.analyses import LumpedMassSettings, MeshSettings
from riser_cli.numerics.lumped_mass import (
    BandedMatrix,
    GeneralizedAlpha,
    evaluate,
    limit_friction_step,
)
from riser_cli.physics.lumped_line import RampedTop
from riser_cli.solvers.lumped_mass import solve_lumped_mass
from tests.conftest import CASES

RHO, G = 1025.0, 9.80665
DEPTH, LENGTH, DIAMETER = 100.0, 100.0, 0.1
AREA = math.pi / 4 * DIAMETER**2
MU_AXIAL, MU_LATERAL = 0.3, 0.8
SEGMENTS = 20
L0 = LENGTH / SEGMENTS
TOP = np.array([0.0, 0.0, -DEPTH + 1e-3])


def _case(
    friction: float = MU_LATERAL,
    axial_friction: float = MU_AXIAL,
    friction_velocity: float = 0.01,
    mass: float = 100.0,
    drag: float = 0.0,
    tangential_added_mass: float = 0.0,
):
    """A straight line along -x on the sea bed, top 1 mm above the bed, free end.

    Stiff bed (1e6 N/m/m, critically damped) so that the line sinks by about 1.4 mm and the
    first segment, from the top to the bed, is nearly level; EA 1e8 N with axial damping
    1e7 N*s (the first axial mode about critically damped); a small EI keeps the segments from
    going slack at zero strain (a chain's slack switch with axial damping stalls Newton).
    """
    k_bed = 1.0e6
    doc = {
        "name": "friction test",
        "environment": {
            "water_depth": DEPTH,
            "water_density": RHO,
            "gravity": G,
            "seabed": {
                "stiffness": k_bed,
                "damping": 2.0 * math.sqrt(k_bed * mass),
                "friction": friction,
                "axial_friction": axial_friction,
                "friction_velocity": friction_velocity,
            },
        },
        "riser": {
            "top": {"position": TOP.tolist(), "connection": "pinned"},
            "bottom": {"position": [-LENGTH, 0.0, -DEPTH], "connection": "free"},
            "sections": [
                {
                    "length": LENGTH,
                    "outer_diameter": DIAMETER,
                    "inner_diameter": 0.0,
                    "mass_per_length": mass,
                    "axial_stiffness": 1.0e8,
                    "axial_damping": 1.0e7,
                    "bending_stiffness": 1.0e3,
                    "added_mass_coefficient": 1.0,
                    "tangential_added_mass_coefficient": tangential_added_mass,
                    "drag_coefficient": drag,
                    "tangential_drag_coefficient": 0.0,
                }
            ],
        },
    }
    return resolve(doc).case


def _submerged_weight(mass: float) -> float:
    """Submerged weight per metre [N/m]."""
    return (mass - RHO * AREA) * G


class _Pull:
    """The top moving at a constant velocity (the solver ramps it in)."""

    def __init__(self, velocity):
        self.v = np.asarray(velocity, dtype=float)

    def position(self, t):
        return TOP + self.v * t

    def velocity(self, t):
        return self.v.copy()

    def acceleration(self, t):
        return np.zeros(3)

    def rotation(self, t):
        return np.eye(3)


def _regularised(v: float, vc: float) -> float:
    return v / math.hypot(v, vc)


def _pull(case, speed: float, duration: float, time_step: float, ramp: float):
    settings = LumpedMassSettings(
        mesh=MeshSettings(elements=SEGMENTS),
        duration=duration,
        time_step=time_step,
        ramp_duration=ramp,
        history_arc_lengths=(0.0, LENGTH),
    )
    return solve_lumped_mass(case, settings, top_motion=_Pull([speed, 0.0, 0.0]))


# ----------------------------------------------------------------------------- the force law


def test_friction_force_law_and_its_jacobian():
    """At rest on the bed (the solver's statics) every node but the held top carries its
    submerged weight, N = w_s l_j (2e-5: the first segment's 0.03 deg slope puts a 0.04 N
    bending shear on nodes 1 and 2, elsewhere 1e-9); a rigid horizontal translation at 3 v_c,
    30 deg off the line, adds on each node exactly the two-coefficient law of the module
    docstring (1e-9 of mu N: round-off). The kernel's dF/dv of a sliding node, and its dF/dz
    (the friction through N), equal their central finite differences (1e-6: truncation)."""
    vc = 0.01
    case = _case(friction_velocity=vc)
    static = solve_lumped_mass(
        case, LumpedMassSettings(mesh=MeshSettings(elements=SEGMENTS), duration=0.0)
    )
    arrays = static.line.arrays
    x = static.static.position
    ws = _submerged_weight(100.0)
    rest = evaluate(arrays, x, np.zeros_like(x))
    node_length = arrays.node_length
    assert rest.seabed_force[0] == 0.0
    assert rest.seabed_force[1:] == pytest.approx(ws * node_length[1:], rel=2e-5)
    assert rest.seabed_force[3:] == pytest.approx(ws * node_length[3:], rel=1e-9)

    speed, angle = 3.0 * vc, math.radians(30.0)
    # the line points along -x from the top: its tangent (increasing s) is -x
    axial, lateral = speed * math.cos(angle), speed * math.sin(angle)
    v = np.tile([-axial, lateral, 0.0], (x.shape[0], 1))
    moving = evaluate(arrays, x, v)
    friction = moving.force - rest.force
    n = rest.seabed_force  # N of each node (checked against the weight above)
    expected = np.zeros_like(friction)
    expected[:, 0] = MU_AXIAL * n * _regularised(axial, vc)
    expected[:, 1] = -MU_LATERAL * n * _regularised(lateral, vc)
    expected[0] = 0.0  # the top is not in contact
    assert np.abs(friction - expected).max() < 1e-9 * MU_LATERAL * n.max()

    # a node sinking at 1 mm/s, so that the bed's damping enters N too
    v[:, 2] = -1e-3
    ev = evaluate(arrays, x, v)
    jac_v, jac_x = ev.dfdv[arrays.reach], ev.dfdx[arrays.reach]
    h = 1e-7
    for j in (1, 7, SEGMENTS):
        numeric = np.zeros((3, 3))
        for c in range(3):
            d = np.zeros_like(v)
            d[j, c] = h
            fp = evaluate(arrays, x, v + d, jacobian=False).force[j]
            fm = evaluate(arrays, x, v - d, jacobian=False).force[j]
            numeric[:, c] = (fp - fm) / (2 * h)
        assert np.abs(jac_v[j] - numeric).max() < 1e-6 * np.abs(numeric).max()
        d = np.zeros_like(x)
        d[j, 2] = h
        fp = evaluate(arrays, x + d, v, jacobian=False).force[j]
        fm = evaluate(arrays, x - d, v, jacobian=False).force[j]
        numeric_z = (fp - fm) / (2 * h)
        assert np.abs(jac_x[j][:, 2] - numeric_z).max() < 1e-6 * np.abs(numeric_z).max()


# ----------------------------------------------------------------------------- axial pull


@pytest.mark.parametrize("speed_over_vc", [10.0, 1.0])
def test_axial_pull_transmits_mu_times_the_grounded_weight(speed_over_vc):
    """The top dragging the line along its axis at V: once the whole line slides at V the top
    segment carries the friction of the nodes in contact, mu_a w_s (L - L0/2) g(V) (the half
    segment at the top hangs from the support). Closed form with the first segment's slope
    theta (top 1 mm above the bed, the nodes sunk by the bed's spring law): its tension T lifts
    node 1 by T sin(theta), so T = mu_a g W / (1 + mu_a g sin(theta)) (a 1.4e-4 correction).

    V = 10 v_c is the Coulomb regime (g = 0.995: the regularisation is 0.5 % of the answer,
    measured 0.51 % below mu_a W), V = v_c the viscous one (g = 1/sqrt(2); a tanh(V / v_c) law
    would give 0.762, 8 % off). Mean of the last 2 s against the closed form: measured 8e-8 and
    3e-8, asserted 1e-4 (time integration; the line's stretch has long settled); the free end
    slides at V (2e-12 and 5e-7, asserted 1e-3)."""
    vc = 0.01
    speed = speed_over_vc * vc
    case = _case(friction_velocity=vc)
    result = _pull(case, speed, duration=10.0, time_step=0.05, ramp=2.0)
    hist = result.history
    x = result.static.position
    sin_theta = (x[0, 2] - x[1, 2]) / np.linalg.norm(x[1] - x[0])
    mu_g = MU_AXIAL * _regularised(speed, vc)
    weight = _submerged_weight(100.0) * (LENGTH - 0.5 * L0)
    expected = mu_g * weight / (1.0 + mu_g * sin_theta)
    late = hist.time > hist.time[-1] - 2.0
    measured = float(np.mean(hist.effective_tension[late, 0]))
    assert measured == pytest.approx(expected, rel=1e-4)
    # the free end slides at the top's speed
    end_speed = np.gradient(hist.position[:, -1, 0], hist.time)[late]
    assert end_speed == pytest.approx(speed, rel=1e-3)
    # against pure Coulomb: short by the regularisation, (v_c / V)^2 / 2 to leading order
    coulomb = MU_AXIAL * weight
    if speed_over_vc >= 10.0:
        assert 1.0 - measured / coulomb == pytest.approx(0.5 / speed_over_vc**2, rel=0.05)


def test_frictionless_pull_transmits_only_the_momentum_of_the_line():
    """Friction 0: the top force only accelerates the line. Over the 4 s ramp to 0.1 m/s the
    impulse of the top segment tension equals the momentum of the nodes it drags, (m + rho
    Ca_t A) (L - L0/2) V (measured 2e-7, asserted 1e-4: the trapezoidal sum of 0.02 s samples);
    after the ramp the tension falls to nothing (1 mN: 4e-8 of the friction of the same pull
    with mu_a = 0.3, asserted 1e-4); during it
    T(t) follows the rigid-line inertia M a(t) within 8 % of its peak (measured 6 %: the lag
    of the axial dynamics, first mode 15 rad/s about critically damped, about 2 zeta / omega =
    0.1 s, largest where the ramp's acceleration has its kink at the end)."""
    speed, ramp = 0.1, 4.0
    ca_t = 0.5
    case = _case(friction=0.0, axial_friction=0.0, tangential_added_mass=ca_t)
    result = _pull(case, speed, duration=8.0, time_step=0.02, ramp=ramp)
    hist = result.history
    tension = hist.effective_tension[:, 0]
    mass = (100.0 + RHO * ca_t * AREA) * (LENGTH - 0.5 * L0)
    impulse = float(np.trapezoid(tension, hist.time))
    assert impulse == pytest.approx(mass * speed, rel=1e-4)
    friction_force = MU_AXIAL * _submerged_weight(100.0) * (LENGTH - 0.5 * L0)
    assert np.abs(tension[hist.time > ramp + 1.0]).max() < 1e-4 * friction_force
    motion = RampedTop(_Pull([speed, 0.0, 0.0]), TOP, ramp)
    inertia = mass * np.array([motion.acceleration(t)[0] for t in hist.time])
    assert np.abs(tension - inertia).max() < 0.08 * np.abs(inertia).max()


# ----------------------------------------------------------------------------- lateral load


def _drift(case, current: float, duration: float, time_step: float = 0.02):
    """Every node free (no support) under a uniform current across the line, integrated by the
    kernel with generalized-alpha (rho_inf 0.8) and the solver's Newton step (with its friction
    step limit) from rest on the bed. Returns the times and the nodes' lateral (y) velocities
    (steps, nodes)."""
    static = solve_lumped_mass(
        case, LumpedMassSettings(mesh=MeshSettings(elements=SEGMENTS), duration=0.0)
    )
    arrays = static.line.arrays
    x = static.static.position.copy()
    x[:, 2] = x[-1, 2]  # the top node rests on the bed like the others
    n = x.shape[0]
    uf = np.tile([0.0, current, 0.0], (n, 1))
    free = np.zeros((n, 3), dtype=bool)
    bm = BandedMatrix(n, arrays.reach, free)
    zeros = np.zeros_like(x)
    ev = evaluate(arrays, x, zeros, uf, jacobian=False)
    qdd = np.linalg.solve(ev.mass, ev.force[..., None])[..., 0]
    stepper = GeneralizedAlpha(time_step, 0.8, x, zeros, qdd)
    times, vy = [0.0], [np.zeros(n)]
    for step in range(1, int(round(duration / time_step)) + 1):
        q = stepper.predict()
        for _ in range(30):
            v, a = stepper.rates(q)
            ev = evaluate(arrays, q, v, uf, jacobian=False, newton=(stepper.c_a, stepper.c_v))
            r = ev.force - np.einsum("nij,nj->ni", ev.mass, a)
            bm.factor(ev.matrix)
            dq = limit_friction_step(arrays, q, v, bm.solve(r), stepper.c_v)
            q = q + dq
            if np.abs(dq).max() < 1e-11:
                break
        else:
            raise AssertionError(f"Newton did not converge at step {step}")
        v, a = stepper.rates(q)
        stepper.commit(q, v, a)
        times.append(step * time_step)
        vy.append(v[:, 1].copy())
    return np.array(times), np.array(vy)


# a light line, so that the break-out current is moderate: m 20 kg/m, D 0.1 m, Cd 1.2
LIGHT, CD = 20.0, 1.2
DRAG_PER_U2 = 0.5 * RHO * CD * DIAMETER  # c in f = c (U - v)^2 [N*s^2/m^3]
BREAK_OUT = math.sqrt(MU_LATERAL * _submerged_weight(LIGHT) / DRAG_PER_U2)  # 1.24 m/s


def _steady_speed(current: float, vc: float) -> float:
    """Sliding speed where the drag on the relative velocity balances the regularised friction
    per metre: c (U - v)^2 = mu_l w_s g(v)."""
    ws = _submerged_weight(LIGHT)
    return brentq(
        lambda v: DRAG_PER_U2 * (current - v) ** 2 - MU_LATERAL * ws * _regularised(v, vc),
        0.0,
        current,
        xtol=1e-14,
    )


@pytest.mark.parametrize("vc", [0.01, 0.001])
def test_below_break_out_the_line_creeps_and_friction_balances_the_drag(vc):
    """Current drag of half the break-out force (U = 0.71 U_b): the whole line creeps across at
    the speed of the force balance c (U - v)^2 = mu_l w_s g(v), 0.57 v_c (5.7 and 0.58 mm/s,
    against U = 0.88 m/s for a frictionless line; the root is within 2 % of v_c r /
    sqrt(1 - r^2) at r = 1/2, the drag falling by (1 - v/U)^2 as the line creeps): measured
    1e-12 at 4 s, asserted 0.5 % (the approach to it, with time constant m / (mu_l w_s / v_c)
    below 5 ms, and the bed's settling are over), every node alike (3e-14, asserted 1e-6).
    In 4 s the line creeps 22.7 and 2.3 mm (a frictionless line drifts 2.5 m). The creep is
    the regularisation's, proportional to v_c."""
    current = BREAK_OUT / math.sqrt(2.0)
    case = _case(
        friction_velocity=vc, mass=LIGHT, drag=CD, axial_friction=MU_AXIAL, friction=MU_LATERAL
    )
    t, vy = _drift(case, current, duration=4.0)
    expected = _steady_speed(current, vc)
    assert expected == pytest.approx(vc * 0.5 / math.sqrt(0.75), rel=2e-2)
    assert vy[-1] == pytest.approx(expected, rel=5e-3)
    assert np.ptp(vy[-1]) < 1e-6 * expected
    # the distance crept in 4 s: the creep speed's, plus the start (the first step leaves
    # rest with the frictionless acceleration, g(0) = 0): measured 0.01 and 0.03 mm more
    crept = float(np.trapezoid(vy[:, -1], t))
    assert expected * t[-1] < crept < expected * t[-1] + 1e-3


def test_above_break_out_the_line_slides_at_the_drag_friction_balance():
    """Current drag of twice the break-out force (U = sqrt(2) U_b = 1.75 m/s): the line slides
    across at the balance speed of the regularised law, 0.5115 m/s (Coulomb: U - U_b, 0.02 %
    lower): measured 3e-13 after 8 s, asserted 0.1 % (the approach has time constant
    m_eff / (2 c (U - v)), 0.2 s), every node alike."""
    vc = 0.01
    current = math.sqrt(2.0) * BREAK_OUT
    case = _case(friction_velocity=vc, mass=LIGHT, drag=CD)
    t, vy = _drift(case, current, duration=8.0, time_step=0.05)
    expected = _steady_speed(current, vc)
    assert expected == pytest.approx(current - BREAK_OUT, rel=2e-3)
    assert vy[-1] == pytest.approx(expected, rel=1e-3)


def test_without_friction_the_line_drifts_with_the_current_in_closed_form():
    """Friction 0 (both coefficients): only drag acts across the line, m_eff dv/dt = c (U -
    v)^2 with m_eff = m + rho Ca A, so from rest 1 / (U - v) = 1 / U + c t / m_eff. With
    U = 1.75 m/s (above break-out: with friction the line would slide at 0.51 m/s) the
    velocity follows it within 0.2 % of U at every step (measured 0.04 %: second-order time
    integration at 0.02 s against a time constant m_eff / (c U) of 0.26 s)."""
    current = math.sqrt(2.0) * BREAK_OUT
    case = _case(friction=0.0, axial_friction=0.0, mass=LIGHT, drag=CD)
    t, vy = _drift(case, current, duration=3.0)
    m_eff = LIGHT + RHO * 1.0 * AREA
    exact = current - 1.0 / (1.0 / current + DRAG_PER_U2 * t / m_eff)
    assert np.abs(vy - exact[:, None]).max() < 2e-3 * current


# ----------------------------------------------------------------------------- robustness


def _mooring_with_friction(friction_velocity: float):
    """The bundled catenary chain (1100 m, 110 segments, 550 m on the bed) with friction
    0.8 across and 0.5 along, and 4 m of sway added to its fairlead motion (the grounded
    chain is dragged sideways and back every 12 s)."""
    doc = yaml.safe_load((CASES / "catenary-mooring.yaml").read_text())
    doc["environment"]["seabed"].update(
        friction=0.8, axial_friction=0.5, friction_velocity=friction_velocity
    )
    doc["vessel"]["motion"]["sway"] = {"amplitude": 4.0, "phase": 0}
    case = resolve(doc).case
    return case, replace(case.analyses.get("lumped_mass"), duration=48.0)


def test_small_regularisation_speed_converges_and_tends_to_coulomb():
    """A near-Coulomb law (v_c 1 and 0.1 mm/s) on a mooring line whose grounded part slides
    back and forth: every time step converges (before the friction step limit of
    ``limit_friction_step`` the Newton iteration cycled from t = 14 s, whatever the time step),
    and the top tension maximum converges as v_c falls: 905.36 and 905.96 kN (0.07 %;
    901.27 kN at the default 10 mm/s), asserted within 0.2 %."""
    maxima = {}
    for vc in (1e-3, 1e-4):
        case, settings = _mooring_with_friction(vc)
        maxima[vc] = solve_lumped_mass(case, settings).dynamic.top_tension_max
    assert maxima[1e-3] == pytest.approx(maxima[1e-4], rel=2e-3)
