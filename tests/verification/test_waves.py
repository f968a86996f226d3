"""Linear waves: dispersion relation and Airy kinematics against limits and independent answers."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from riser_cli.numerics.waves import (
    AiryField,
    airy_kinematics,
    deep_water_wave_number,
    depth_factors,
    harmonic_sum,
    shallow_water_wave_number,
    wave_number,
)

G = 9.80665


def test_dispersion_matches_an_independent_root_finder_to_machine_precision():
    """Brent's method on w^2 - g k tanh(k h) (bracketed, xtol 1e-15) over 0.02-6 rad/s and
    1-5000 m: relative difference below 1e-13 (machine precision of k, a few ulp)."""
    omegas = np.geomspace(0.02, 6.0, 37)
    depths = np.array([1.0, 10.0, 158.496, 1500.0, 5000.0])
    w, h = np.meshgrid(omegas, depths)
    k = wave_number(w, h, G)
    worst = 0.0
    for wi, hi, ki in zip(w.ravel(), h.ravel(), k.ravel(), strict=True):
        ref = brentq(
            lambda x, wi=wi, hi=hi: wi**2 - G * x * math.tanh(x * hi),
            1e-12,
            10.0 * wi**2 / G + 10.0 / hi,
            xtol=1e-300,
            rtol=4 * np.finfo(float).eps,
        )
        worst = max(worst, abs(ki - ref) / ref)
    assert worst < 1e-13
    residual = np.abs(w**2 - G * k * np.tanh(k * h)) / w**2
    assert residual.max() < 1e-14


def test_dispersion_deep_and_shallow_limits():
    """Deep water (k h > 20): k = w^2/g to 1e-15 (tanh(20) = 1 - 8e-18). Shallow water:
    k = w / sqrt(g h) (1 + (k h)^2 / 6 + ...); at k h ~ 1e-3 the two differ by 1.7e-7, and
    the second-order form agrees to 1e-12."""
    w = np.array([0.8, 1.5, 3.0])
    h = 20.0 * G / w**2 * 2.0  # k h = 40
    assert np.allclose(wave_number(w, h, G), deep_water_wave_number(w, G), rtol=1e-15, atol=0)
    assert np.allclose(wave_number(w, np.inf, G), w**2 / G, rtol=0, atol=0)
    h = 1.0
    w = 1e-3 * math.sqrt(G / h)  # k h ~ 1e-3
    k = wave_number(w, h, G)
    k0 = shallow_water_wave_number(w, h, G)
    assert k == pytest.approx(k0, rel=3e-7)
    assert k == pytest.approx(k0 * (1 + (k0 * h) ** 2 / 6), rel=1e-12)
    assert wave_number(np.array([0.0]), 100.0, G)[0] == 0.0


def test_depth_factors_do_not_overflow_and_match_hyperbolic_forms():
    """cosh(k(z+h))/sinh(kh) and sinh(...)/sinh(kh) against numpy's hyperbolics where they do
    not overflow (1e-13), and e^(kz) in deep water (k h = 2000, where cosh overflows)."""
    k, h = 0.05, 30.0
    z = np.linspace(-h, 0.0, 7)
    c, s = depth_factors(k, h, z)
    assert np.allclose(c, np.cosh(k * (z + h)) / np.sinh(k * h), rtol=1e-13)
    assert np.allclose(s, np.sinh(k * (z + h)) / np.sinh(k * h), rtol=1e-13, atol=1e-15)
    c, s = depth_factors(2.0, 1000.0, np.array([0.0, -1.0, -3.0]))
    assert np.all(np.isfinite(c)) and np.allclose(
        c, np.exp(2.0 * np.array([0, -1, -3])), rtol=1e-14
    )
    c, s = depth_factors(0.1, 50.0, np.array([0.5, 3.0]))
    assert np.all(c == 0) and np.all(s == 0), "no kinematics above MWL"


# ----------------------------------------------------------------------------- Airy kinematics
#
# The kinematics are checked by properties of linear potential flow that hold whatever sign
# convention a formula is written in (the elevation's definition, eta = a cos(w t + eps - k x)
# along the heading, is the case format's and the only convention used here):
#
# - continuity du/dx + dv/dy + dw/dz = 0 and irrotationality du/dz = dw/dx, dv/dz = dw/dy;
# - the kinematic free-surface condition w = d(eta)/dt at MWL;
# - the combined free-surface condition d2(phi)/dt2 + g d(phi)/dz = 0 at MWL, differentiated
#   horizontally: d2u/dt2 + g dw/dx = 0 (this is the dispersion relation linking u and w);
# - the orbit direction: under a crest a particle moves with the wave, it rises before the
#   crest arrives, and so turns clockwise for waves travelling +x seen with +y into the page;
# - acceleration = d(velocity)/dt.
#
# Every derivative is a central finite difference of the evaluated field (steps 1e-3 m and
# 1e-3 s: truncation (k dx)^2 / 6 and (w dt)^2 / 12 below 1e-7, round-off below 1e-10 of the
# derivatives), so the checks do not restate a formula. Each property is checked on the complex
# amplitudes of ``airy_kinematics`` and on ``AiryField`` with every stretching, in deep water,
# in 300 m (one component in the finite-depth block of AiryField, one in its deep block) and in
# 30 m (k h about 1), on single waves at three headings and on a three-heading sea.
#
# The amplitudes are 1e-5 m: linear theory's properties hold at any amplitude for the complex
# amplitudes and for ``none``, while the ``vertical`` and ``wheeler`` stretchings (which move the
# Airy profile by the local elevation) depart from them by O(k a) = 3e-6 at most here; below
# MWL at vanishing steepness every stretching is Airy's. The tolerances (1e-5 of the size of
# the compared terms) cover that and the differencing; a sign error gives residuals of order 1
# (continuity: du/dx + dw/dz = 2 du/dx).

AMP = 1.0e-5
DX = 1.0e-3
DT = 1.0e-3
TOL = 1.0e-5
SEAS = {
    # name: depth, [(period [s], heading [deg], phase [rad])]
    "head-0-deep": (math.inf, [(9.0, 0.0, 0.4)]),
    "head-30-300m": (300.0, [(9.0, 30.0, 0.4)]),
    "head-200-30m": (30.0, [(7.0, 200.0, -1.1)]),
    "three-headings-300m": (300.0, [(20.0, 0.0, 0.3), (5.0, 75.0, 2.0), (11.0, -140.0, -0.7)]),
    "three-headings-30m": (30.0, [(12.0, 10.0, 0.3), (6.0, 100.0, 1.0), (8.0, -120.0, 2.5)]),
}
KINDS = ["complex", "none", "vertical", "wheeler"]


class _Sea:
    """One way of evaluating the waves: velocity, acceleration and elevation at points, time."""

    def __init__(self, kind: str, name: str):
        depth, comps = SEAS[name]
        self.kind, self.depth = kind, depth
        self.omega = np.array([2 * math.pi / c[0] for c in comps])
        self.heading = np.radians([c[1] for c in comps])
        self.phase = np.array([c[2] for c in comps])
        self.amplitude = np.full(len(comps), AMP)
        self.k = wave_number(self.omega, depth, G)
        if kind != "complex":
            self.field = AiryField(
                self.amplitude, self.omega, self.k, self.phase, self.heading, depth, stretching=kind
            )

    def kinematics(self, p: np.ndarray, t: float) -> tuple[np.ndarray, np.ndarray]:
        if self.kind != "complex":
            u, a, _ = self.field.evaluate(p, t)
            return u, a
        vel, acc = airy_kinematics(
            self.amplitude, self.omega, self.k, self.phase, self.heading, self.depth, *p.T
        )
        phasor = np.exp(1j * self.omega * t)[None, :, None]
        return np.real((vel * phasor).sum(axis=1)), np.real((acc * phasor).sum(axis=1))

    def velocity(self, p, t):
        return self.kinematics(np.atleast_2d(np.asarray(p, dtype=float)), t)[0]

    def elevation(self, p, t) -> np.ndarray:
        """The case format's definition of eta (module docstring of numerics.waves)."""
        p = np.atleast_2d(np.asarray(p, dtype=float))
        xi = np.outer(p[:, 0], np.cos(self.heading)) + np.outer(p[:, 1], np.sin(self.heading))
        theta = self.omega * t + self.phase - self.k * xi
        return np.cos(theta) @ self.amplitude


def _points(depth: float) -> np.ndarray:
    """Points below MWL (and below every trough), to the sea bed in finite depth."""
    z = [-0.5, -7.0, -25.0] + ([-depth + 2.0] if math.isfinite(depth) else [-60.0])
    xy = [(0.0, 0.0), (13.0, -4.0), (-31.0, 22.0)]
    return np.array([(x, y, zz) for x, y in xy for zz in z])


def _d(f, p, axis, step=DX):
    """Central difference of f(points) along x (0), y (1) or z (2)."""
    e = np.zeros(3)
    e[axis] = step
    return (f(p + e) - f(p - e)) / (2 * step)


TIMES = (0.0, 1.7, 4.1)


@pytest.mark.parametrize("name", list(SEAS))
@pytest.mark.parametrize("kind", KINDS)
def test_velocity_field_is_divergence_free_and_irrotational(kind, name):
    """du/dx + dv/dy + dw/dz = 0 (continuity of an incompressible fluid) and du/dz = dw/dx,
    dv/dz = dw/dy (potential flow), by central differences at 12 points below MWL and three
    times; residuals under 1e-5 of the largest derivative (see the section's comment)."""
    sea = _Sea(kind, name)
    p = _points(sea.depth)
    for t in TIMES:

        def v(q, t=t):
            return sea.velocity(q, t)

        dx, dy, dz = (_d(v, p, i) for i in range(3))
        scale = max(np.abs(dx).max(), np.abs(dy).max(), np.abs(dz).max())
        divergence = dx[:, 0] + dy[:, 1] + dz[:, 2]
        assert np.abs(divergence).max() < TOL * scale
        assert np.abs(dz[:, 0] - dx[:, 2]).max() < TOL * scale
        assert np.abs(dz[:, 1] - dy[:, 2]).max() < TOL * scale


@pytest.mark.parametrize("name", list(SEAS))
@pytest.mark.parametrize("kind", KINDS)
def test_vertical_velocity_at_the_surface_is_the_rate_of_rise_of_the_surface(kind, name):
    """Kinematic free-surface condition, linearised: w = d(eta)/dt at MWL (at the
    instantaneous surface for the stretchings that carry the kinematics up to it), with
    d(eta)/dt a central difference in time of the elevation; at 3 points and 7 times over a
    period, under 1e-5 of the largest rate of rise."""
    sea = _Sea(kind, name)
    xy = np.array([[0.0, 0.0], [13.0, -4.0], [-31.0, 22.0]])
    period = 2 * math.pi / sea.omega.min()
    for t in np.linspace(0.0, period, 7, endpoint=False):
        p = np.column_stack([xy, np.zeros(3)])
        if kind in ("vertical", "wheeler"):
            p[:, 2] = sea.elevation(p, t) - 1e-9  # just below: round-off in eta
        w = sea.velocity(p, t)[:, 2]
        rate = (sea.elevation(p, t + DT) - sea.elevation(p, t - DT)) / (2 * DT)
        scale = AMP * sea.omega.sum()
        assert np.abs(w - rate).max() < TOL * scale
        if kind != "complex":
            assert sea.field.elevation(p, t) == pytest.approx(sea.elevation(p, t), abs=1e-15)


@pytest.mark.parametrize("name", list(SEAS))
@pytest.mark.parametrize("kind", KINDS)
def test_horizontal_and_vertical_velocities_satisfy_the_free_surface_condition(kind, name):
    """The linearised dynamic and kinematic free-surface conditions together,
    d2(phi)/dt2 + g d(phi)/dz = 0 at MWL, differentiated along x and y: d2u/dt2 + g dw/dx = 0
    and d2v/dt2 + g dw/dy = 0 (Dean & Dalrymple 1991, ch. 3: the condition that yields the
    dispersion relation, so it ties the size and the sign of w to u). Second differences in
    time, first in space, just below the lowest trough (z = -3 a: the stretched fields are
    Airy's there to O(k a)); under 1e-5 of the largest term."""
    sea = _Sea(kind, name)
    xy = np.array([[0.0, 0.0], [13.0, -4.0], [-31.0, 22.0], [250.0, 90.0]])
    p = np.column_stack([xy, np.full(len(xy), -3.0 * sea.amplitude.sum())])
    for t in TIMES:
        v = [sea.velocity(p, t + s * DT) for s in (-1, 0, 1)]
        utt = (v[0] - 2 * v[1] + v[2]) / DT**2
        wx = _d(lambda q, t=t: sea.velocity(q, t)[:, 2], p, 0)
        wy = _d(lambda q, t=t: sea.velocity(q, t)[:, 2], p, 1)
        scale = max(np.abs(utt).max(), G * np.abs(wx).max(), G * np.abs(wy).max())
        assert np.abs(utt[:, 0] + G * wx).max() < TOL * scale
        assert np.abs(utt[:, 1] + G * wy).max() < TOL * scale


@pytest.mark.parametrize("name", list(SEAS))
@pytest.mark.parametrize("kind", KINDS)
def test_acceleration_is_the_time_derivative_of_the_velocity(kind, name):
    """The local acceleration equals the central difference in time of the velocity at the
    same fixed points (12 points below MWL, three times); under 1e-5 of its largest value."""
    sea = _Sea(kind, name)
    p = _points(sea.depth)
    for t in TIMES:
        _, acc = sea.kinematics(p, t)
        dvdt = (sea.velocity(p, t + DT) - sea.velocity(p, t - DT)) / (2 * DT)
        assert np.abs(acc - dvdt).max() < TOL * np.abs(acc).max()


@pytest.mark.parametrize("name", ["head-0-deep", "head-30-300m", "head-200-30m"])
@pytest.mark.parametrize("kind", KINDS)
def test_orbits_turn_with_the_wave(kind, name):
    """A single wave, seen in the vertical plane of its direction of travel (s along the
    heading, z up): under the crest the particle moves forward (+s), a quarter period earlier
    (the surface rising at the point) it moves up, half a period after the crest backward and
    three quarters after down. Integrating the velocity over one period (its Fourier series
    from 32 samples) gives the orbit, whose signed area ``1/2 closed-integral (s dz - z ds)``
    is negative (clockwise for travel toward +s with the third axis into the page) and equals
    -pi A_s A_z, the ellipse of semi-axes a cosh(k (z + h)) / sinh(k h) and
    a sinh(k (z + h)) / sinh(k h) (Dean & Dalrymple 1991, sec. 4.3; deep water a exp(k z) for
    both), to 1e-5."""
    sea = _Sea(kind, name)
    (w,), (k,), (beta,), (eps,) = sea.omega, sea.k, sea.heading, sea.phase
    along = np.array([math.cos(beta), math.sin(beta), 0.0])
    for x, y, z in ((7.0, -3.0, -0.5), (-40.0, 15.0, -12.0)):
        p = np.array([[x, y, z]])
        t_crest = (k * (x * math.cos(beta) + y * math.sin(beta)) - eps) / w
        assert sea.elevation(p, t_crest)[0] == pytest.approx(AMP, rel=1e-12)
        period = 2 * math.pi / w
        quarter = [sea.velocity(p, t_crest + q * period / 4)[0] for q in (-1, 0, 1, 2)]
        ups = [v[2] for v in quarter]
        forwards = [v @ along for v in quarter]
        assert ups[0] > 0  # rising before the crest
        assert forwards[1] > 0  # forward under the crest
        assert forwards[3] < 0  # backward under the trough
        assert ups[2] < 0  # sinking after the crest
        n = 32  # samples of one period: the velocity is a single harmonic, so exact
        t = t_crest + np.arange(n) * period / n
        vel = np.array([sea.velocity(p, tt)[0] for tt in t])
        vs, vz = vel @ along, vel[:, 2]
        # the orbit: displacements of zero mean whose derivatives are the velocity samples
        # (integration of the Fourier series of one period)
        harmonics = np.fft.rfftfreq(n, 1.0 / n)
        factor = np.zeros(harmonics.size, dtype=complex)
        factor[1:] = 1.0 / (1j * w * harmonics[1:])
        s = np.fft.irfft(np.fft.rfft(vs) * factor, n)
        zz = np.fft.irfft(np.fft.rfft(vz) * factor, n)
        area = 0.5 * np.mean(s * vz - zz * vs) * period
        ch, sh = (
            (math.exp(k * z), math.exp(k * z))
            if not math.isfinite(sea.depth)
            else (
                math.cosh(k * (z + sea.depth)) / math.sinh(k * sea.depth),
                math.sinh(k * (z + sea.depth)) / math.sinh(k * sea.depth),
            )
        )
        assert area < 0.0
        assert area == pytest.approx(-math.pi * AMP**2 * ch * sh, rel=TOL)


def test_shallow_water_velocity_is_depth_uniform():
    """Long waves (k h = 0.01): u = a sqrt(g/h) at every depth (Dean & Dalrymple 1991), 1e-4."""
    h = 10.0
    w = 0.01 * math.sqrt(G / h) / h * h  # k h ~ 0.01
    k = wave_number(np.array([w]), h, G)
    vel, _ = airy_kinematics(
        [1.0], [w], k, [0.0], [0.0], h, np.zeros(3), np.zeros(3), np.array([0.0, -5.0, -10.0])
    )
    assert np.allclose(np.abs(vel[:, 0, 0]), math.sqrt(G / h), rtol=1e-4)


def test_harmonic_sum_is_the_real_part_of_the_phasor_sum():
    """Two components summed at four times against the written-out cosines (1e-14)."""
    amps = np.array([1.0 * np.exp(0.3j), 0.5 * np.exp(-1.1j)])
    w = np.array([0.5, 1.3])
    t = np.array([0.0, 1.0, 2.5, 7.0])
    expected = np.cos(0.5 * t + 0.3) + 0.5 * np.cos(1.3 * t - 1.1)
    assert np.allclose(harmonic_sum(amps, w, t), expected, atol=1e-14)
