"""Linear (Airy) waves in finite depth: dispersion relation and particle kinematics (kernel).

Conventions (the case format's): a wave component of amplitude ``a``, angular frequency ``w``,
wave number ``k``, heading ``beta`` (direction of travel, from +x toward +y) and phase ``eps``
has the surface elevation

    eta(x, y, t) = a cos(w t + eps - k (x cos beta + y sin beta)),

so that with ``eps = 0`` the elevation at the origin (the vessel reference point) is
``a cos(w t)``. Every harmonic quantity q(t) is stored as a complex amplitude Q with
``q(t) = Re[Q exp(i w t)]``; a time derivative is a factor ``i w``.

Airy kinematics below the mean water level (z <= 0, sea bed at z = -h; DNV-RP-C205 (2010)
sec. 3.2.2, table 3-1; Dean & Dalrymple, *Water Wave Mechanics* (1991) ch. 4):

- horizontal velocity along beta: ``u = w a cosh(k (z + h)) / sinh(k h) cos(theta)``,
- vertical velocity: ``w_z = -w a sinh(k (z + h)) / sinh(k h) sin(theta)``,
- accelerations: the time derivatives (``i w`` times the complex velocity),
  ``du/dt = -w^2 a cosh(k (z + h)) / sinh(k h) sin(theta)`` and
  ``dw_z/dt = -w^2 a sinh(k (z + h)) / sinh(k h) cos(theta)``,

with theta = w t + eps - k (x cos beta + y sin beta) the phase of eta at the point. The minus
sign of w_z belongs to this phase (the textbooks write ``k x - w t``, the opposite sign, and
``+ sin``): at MWL ``w_z = d(eta)/dt`` (kinematic free-surface condition), a particle under
the crest moves with the wave and rises before the crest arrives (clockwise orbits for waves
travelling +x, seen with +y into the page), and ``du/dx + dw_z/dz = 0``. As complex amplitudes,
with ``E = a exp(i (eps - k (x cos beta + y sin beta)))``: ``U = w E cosh / sinh`` along beta
and ``W = i w E sinh / sinh``, the derivatives of the potential
``Phi = i g E / w cosh(k (z + h)) / cosh(k h)``. The hyperbolic ratios are evaluated in a form
that cannot overflow in deep water. Linear theory gives no kinematics above MWL; this module returns
zero there (no stretching: in a linear frequency-domain analysis the splash zone is not modelled).
:class:`AiryField` evaluates the same waves in the time domain, with stretching to the
instantaneous surface.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

#: Newton iterations of the dispersion relation (quadratic convergence from a start good to
#: 1.7 %: four reach machine precision; two more cost nothing and guard the far tails).
_NEWTON_ITERATIONS = 6


def wave_number(omega, depth, gravity: float = 9.80665) -> np.ndarray:
    """Wave number k [rad/m] of ``w^2 = g k tanh(k h)``, to machine precision (vectorised).

    Newton's method on ``x tanh(x) = y`` with x = k h and y = w^2 h / g, started from the
    explicit approximation of Fenton & McKee (1990), ``x0 = y / tanh(y^(3/4))^(2/3)`` (error
    below 1.7 % for every depth), converges quadratically.

    Parameters
    ----------
    omega : array_like
        Angular frequencies [rad/s] (>= 0).
    depth : float or array_like
        Water depth h [m]; ``numpy.inf`` gives deep water, ``k = w^2 / g``.
    gravity : float
        g [m/s^2].

    Returns
    -------
    ndarray
        k [rad/m], 0 where ``omega`` is 0.

    Notes
    -----
    The dispersion relation of linear (Airy) wave theory, DNV-RP-C205 (2010) sec. 3.2.2.

    Examples
    --------
    In deep water the relation is ``w^2 = g k``: 1 rad/s gives ``k = 1 / g``. In 20 m of water
    the wave number of 0.5 rad/s satisfies ``g k tanh(k h) = w^2 = 0.25`` to round-off, and in
    very shallow water k tends to ``w / sqrt(g h)``:

    >>> import numpy as np
    >>> round(float(wave_number(1.0, np.inf)), 6), round(1.0 / 9.80665, 6)
    (0.101972, 0.101972)
    >>> k = float(wave_number(0.5, 20.0))
    >>> round(9.80665 * k * math.tanh(k * 20.0), 12)
    0.25
    >>> round(float(wave_number(0.1, 1.0)), 4), round(0.1 / math.sqrt(9.80665), 4)
    (0.0319, 0.0319)
    """
    w = np.asarray(omega, dtype=float)
    h = np.broadcast_to(np.asarray(depth, dtype=float), w.shape)
    deep = w**2 / gravity
    out = np.array(deep, dtype=float)
    finite = np.isfinite(h) & (w > 0)
    if not np.any(finite):
        return out
    y = deep[finite] * h[finite]
    x = y / np.tanh(y**0.75) ** (2.0 / 3.0)
    for _ in range(_NEWTON_ITERATIONS):
        t = np.tanh(x)
        f = x * t - y
        df = t + x * (1.0 - t * t)
        x = x - f / df
    out[finite] = x / h[finite]
    return out


def deep_water_wave_number(omega, gravity: float = 9.80665) -> np.ndarray:
    """Deep-water limit ``k = w^2 / g`` [rad/m] (k h -> infinity).

    Parameters
    ----------
    omega : array_like
        Angular frequencies [rad/s].
    gravity : float
        g [m/s^2].

    Returns
    -------
    ndarray
        k [rad/m].

    Examples
    --------
    A 10 s wave in deep water is ``L = g T^2 / (2 pi) = 156.1 m`` long:

    >>> k = float(deep_water_wave_number(2 * math.pi / 10.0))
    >>> round(2 * math.pi / k, 1), round(9.80665 * 10.0**2 / (2 * math.pi), 1)
    (156.1, 156.1)
    """
    return np.asarray(omega, dtype=float) ** 2 / gravity


def shallow_water_wave_number(omega, depth, gravity: float = 9.80665) -> np.ndarray:
    """Shallow-water limit ``k = w / sqrt(g h)`` [rad/m] (k h -> 0)."""
    return np.asarray(omega, dtype=float) / np.sqrt(gravity * np.asarray(depth, dtype=float))


def depth_factors(k, depth, z):
    """``cosh(k (z + h)) / sinh(k h)`` and ``sinh(k (z + h)) / sinh(k h)`` without overflow.

    Written as ``(exp(k z) +/- exp(-k (z + 2 h))) / (1 - exp(-2 k h))``, exact for z <= 0.
    Broadcasts ``k`` against ``z``; zero where k = 0 (no wave) or z > 0 (above MWL).
    Deep water (h = inf) gives ``exp(k z)`` for both.
    """
    k = np.asarray(k, dtype=float)
    z = np.asarray(z, dtype=float)
    k, z = np.broadcast_arrays(k, z)
    h = np.asarray(depth, dtype=float)
    zc = np.minimum(z, 0.0)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        a = np.exp(k * zc)
        if np.isfinite(h):
            b = np.exp(-k * (zc + 2.0 * h))
            den = -np.expm1(-2.0 * k * h)
            cosh_ratio = (a + b) / den
            sinh_ratio = (a - b) / den
        else:
            cosh_ratio = a
            sinh_ratio = a
    wet = (z <= 0.0) & (k > 0.0)
    return np.where(wet, cosh_ratio, 0.0), np.where(wet, sinh_ratio, 0.0)


def elevation_phase(k, heading, x, y):
    """Phase lag of each component at horizontal points, ``k (x cos beta + y sin beta)`` [rad].

    ``k``, ``heading``: shape (n_components,); ``x``, ``y``: shape (n_points,). Returns
    (n_points, n_components).
    """
    k = np.asarray(k, dtype=float)
    beta = np.asarray(heading, dtype=float)
    x = np.asarray(x, dtype=float)[:, None]
    y = np.asarray(y, dtype=float)[:, None]
    return k[None, :] * (x * np.cos(beta)[None, :] + y * np.sin(beta)[None, :])


def airy_kinematics(amplitude, omega, k, phase, heading, depth, x, y, z):
    """Complex amplitudes of Airy particle velocity and acceleration at many points.

    Parameters
    ----------
    amplitude, omega, k, phase, heading : array_like, shape (n_components,)
        Wave amplitude a [m], angular frequency [rad/s], wave number [rad/m] (from
        :func:`wave_number`), phase eps [rad] and direction of travel [rad] of each component.
    depth : float
        Water depth h [m] (``numpy.inf`` for deep water).
    x, y, z : array_like, shape (n_points,)
        Positions [m] (z up from MWL; zero kinematics above MWL).

    Returns
    -------
    velocity, acceleration : ndarray, complex, shape (n_points, n_components, 3)
        Components (x, y, z) [m/s] and [m/s^2]; ``v(t) = Re[V exp(i w t)]``.

    Notes
    -----
    Linear (Airy) wave theory, DNV-RP-C205 (2010) sec. 3.2.2 and table 3-1; the sign
    conventions are those of the module docstring.

    Examples
    --------
    One deep-water component of 1 m and 1 rad/s travelling along +x, at the origin on the
    mean water level: under the crest (t = 0) the particle moves forward at ``u = w a = 1 m/s``
    and accelerates downward at ``w^2 a = 1 m/s^2``; half a wavelength down the velocity has
    decayed by ``exp(-k L / 2) = exp(-pi)``:

    >>> import numpy as np
    >>> k = wave_number([1.0], np.inf)
    >>> v, acc = airy_kinematics([1.0], [1.0], k, [0.0], [0.0], np.inf, [0.0], [0.0], [0.0])
    >>> float(v[0, 0, 0].real), float(acc[0, 0, 2].real)
    (1.0, -1.0)
    >>> half_wavelength = [-math.pi / float(k[0])]
    >>> v, _ = airy_kinematics([1.0], [1.0], k, [0.0], [0.0], np.inf, [0.0], [0.0], half_wavelength)
    >>> round(float(abs(v[0, 0, 0])), 6), round(math.exp(-math.pi), 6)
    (0.043214, 0.043214)

    In 20 m of water the horizontal velocity at the sea bed is ``w a / sinh(k h)``:

    >>> k = wave_number([0.5], 20.0)
    >>> v, _ = airy_kinematics([1.0], [0.5], k, [0.0], [0.0], 20.0, [0.0], [0.0], [-20.0])
    >>> round(float(v[0, 0, 0].real), 6), round(0.5 / math.sinh(float(k[0]) * 20.0), 6)
    (0.579758, 0.579758)
    """
    a = np.asarray(amplitude, dtype=float)
    w = np.asarray(omega, dtype=float)
    kk = np.asarray(k, dtype=float)
    beta = np.asarray(heading, dtype=float)
    eps = np.asarray(phase, dtype=float)
    z = np.asarray(z, dtype=float)
    ch, sh = depth_factors(kk[None, :], depth, z[:, None])
    theta = eps[None, :] - elevation_phase(kk, beta, x, y)
    eta = (a[None, :] * np.exp(1j * theta)) * w[None, :]
    horizontal = eta * ch
    velocity = np.empty(ch.shape + (3,), dtype=complex)
    velocity[..., 0] = horizontal * np.cos(beta)[None, :]
    velocity[..., 1] = horizontal * np.sin(beta)[None, :]
    # w_z = d(eta)/dt at MWL, the sinh ratio below: i w times the elevation's amplitude
    velocity[..., 2] = 1j * eta * sh
    acceleration = 1j * w[None, :, None] * velocity
    return velocity, acceleration


def harmonic_sum(amplitudes, omega, t) -> np.ndarray:
    """Time series ``sum_j Re[A_j exp(i w_j t)]`` of complex amplitudes (vectorised).

    Parameters
    ----------
    amplitudes : array_like, complex, shape (..., n_components)
    omega : array_like, shape (n_components,)
        [rad/s].
    t : array_like, shape (n_times,)
        [s].

    Returns
    -------
    ndarray, shape (..., n_times)

    Examples
    --------
    ``cos(t) - 0.5 sin(2 t)`` (amplitudes 1 and 0.5i at 1 and 2 rad/s) at t = 0 and pi / 4:

    >>> import numpy as np
    >>> eta = harmonic_sum([1.0, 0.5j], [1.0, 2.0], [0.0, math.pi / 4])
    >>> [round(float(v), 6) for v in eta]
    [1.0, 0.207107]
    >>> round(math.cos(math.pi / 4) - 0.5, 6)
    0.207107
    """
    phasor = np.exp(1j * np.outer(np.asarray(omega, dtype=float), np.asarray(t, dtype=float)))
    return np.real(np.asarray(amplitudes) @ phasor)


# ----------------------------------------------------------------------------- time domain
#
# The time-domain companion of the functions above: the same components, conventions and depth
# factors, evaluated as real values at moving points and one instant (a time-stepping solver
# evaluates them afresh every step at the structure's predicted positions), with kinematic
# stretching above MWL. See AiryField.

Stretching = Literal["none", "vertical", "wheeler"]

#: Components with ``exp(-k h)`` below this are treated as deep: their depth factors are
#: ``exp(k z)``, off by less than this fraction of their MWL value anywhere in the column.
_DEEP = 1.0e-12


@dataclass
class AiryField:
    """Linear waves as components, evaluated at points and one instant (time domain).

    Per point and component the work is one complex exponential of the phase and one real
    exponential of the depth factor; the time phasor ``exp(i w t)`` costs one exponential per
    component and step, so a recurrence in time (``P(t + h) = P(t) exp(i w h)``) would save
    nothing measurable and is not used.

    Kinematic stretching (linear theory carried up to the instantaneous surface eta;
    DNV-RP-C205 (2010) sec. 3.2.3; Wheeler 1970):

    - ``none``: Airy kinematics below MWL, zero above it (as the frequency-domain analysis);
    - ``vertical``: Airy below MWL; between MWL and eta the MWL values; zero above eta;
    - ``wheeler``: the column from the sea bed to eta is mapped onto the one up to MWL,
      ``z' = (z - eta) h / (h + eta)`` (deep water ``z' = z - eta``), and the Airy expressions
      are evaluated at z'; zero above eta.

    Accelerations are the local ones (du/dt at a fixed point; the convective terms are second
    order and linear theory drops them).

    Attributes
    ----------
    amplitude, omega, k, phase, heading : ndarray, shape (m,)
        Components: amplitude a [m], angular frequency [rad/s], wave number [rad/m], phase eps
        [rad], direction of travel [rad].
    depth : float
        Water depth h [m] (``numpy.inf``: deep water).
    origin : (2,) array
        Horizontal position of the wave reference point [m] (where eta = sum a cos(w t + eps)).
    stretching : {"none", "vertical", "wheeler"}
        Kinematics above MWL (see above).

    Examples
    --------
    One deep-water component of 1 m and 1 rad/s along +x: at t = pi / 3 the surface at the
    origin is ``cos(pi / 3) = 0.5 m``; at t = 0, 10 m below MWL, the horizontal velocity is
    ``w a exp(k z) = exp(-10 / g)``, the value of :func:`airy_kinematics`:

    >>> import numpy as np
    >>> k = wave_number([1.0], np.inf)
    >>> field = AiryField([1.0], [1.0], k, [0.0], [0.0], np.inf, stretching="none")
    >>> points = np.array([[0.0, 0.0, -10.0]])
    >>> round(float(field.elevation(points, math.pi / 3)[0]), 6)
    0.5
    >>> velocity, acceleration, eta = field.evaluate(points, 0.0)
    >>> round(float(velocity[0, 0]), 6), round(math.exp(-10.0 / 9.80665), 6)
    (0.360697, 0.360697)
    >>> round(float(acceleration[0, 2]), 6)
    -0.360697
    """

    amplitude: np.ndarray
    omega: np.ndarray
    k: np.ndarray
    phase: np.ndarray
    heading: np.ndarray
    depth: float
    origin: np.ndarray = field(default_factory=lambda: np.zeros(2))
    stretching: Stretching = "wheeler"

    def __post_init__(self) -> None:
        self.amplitude = np.asarray(self.amplitude, dtype=float)
        self.omega = np.asarray(self.omega, dtype=float)
        self.k = np.asarray(self.k, dtype=float)
        self.phase = np.asarray(self.phase, dtype=float)
        self.heading = np.broadcast_to(
            np.asarray(self.heading, dtype=float), self.omega.shape
        ).copy()
        self.origin = np.asarray(self.origin, dtype=float)[:2]
        # internal copies ordered by wave number: the components in finite depth (whose depth
        # factors need the sea-bed term) then come first, as one contiguous block
        order = np.argsort(self.k, kind="stable")
        self._a = self.amplitude[order]
        self._wn = self.k[order]
        self._om = self.omega[order]
        self._eps = self.phase[order]
        beta = self.heading[order]
        self._kx = self._wn * np.cos(beta)
        self._ky = self._wn * np.sin(beta)
        self._one_heading = bool(np.all(beta == beta[0])) if beta.size else True
        self._beta0 = float(beta[0]) if beta.size else 0.0
        # weights of the sums: (a w, a w^2) [m/s, m/s^2], per direction for several headings
        wa, w2a = self._a * self._om, self._a * self._om**2
        self._w_axis = np.column_stack([wa, w2a])
        self._w_dirs = np.column_stack(
            [wa * np.cos(beta), wa * np.sin(beta), w2a * np.cos(beta), w2a * np.sin(beta)]
        )
        # cosh(k (z + h)) / sinh(k h) = c1 (D + q / D) and sinh(...) / sinh(k h) = c1 (D - q / D)
        # with D = exp(k z), q = exp(-2 k h), c1 = 1 / (1 - q): no exponential beyond D
        finite = math.isfinite(self.depth)
        with np.errstate(over="ignore", under="ignore"):
            decay = np.exp(-self._wn * self.depth) if finite else np.zeros_like(self._wn)
        self._n_shallow = int(np.count_nonzero(decay > _DEEP))
        ns = self._n_shallow
        self._q = decay[:ns] ** 2
        self._c1 = 1.0 / (1.0 - self._q) if ns else self._q

    @property
    def n_components(self) -> int:
        """Number of components."""
        return int(self.omega.size)

    def _theta(self, x: np.ndarray, t: float) -> np.ndarray:
        """Phases theta (n, m) of the (sorted) components at points x and time t [rad]."""
        dx = x[:, 0] - self.origin[0]
        dy = x[:, 1] - self.origin[1]
        base = self._om * t + self._eps
        if self._one_heading:
            xi = dx * math.cos(self._beta0) + dy * math.sin(self._beta0)
            return base[None, :] - np.multiply.outer(xi, self._wn)
        return base[None, :] - (np.multiply.outer(dx, self._kx) + np.multiply.outer(dy, self._ky))

    def phases(self, x: np.ndarray, t: float) -> np.ndarray:
        """Complex ``a exp(i theta)`` (n, m) at points x (n, >= 2) and time t [s], columns in
        the order of increasing wave number."""
        return self._a[None, :] * np.exp(1j * self._theta(x, t))

    def elevation(self, x: np.ndarray, t: float) -> np.ndarray:
        """Surface elevation eta (n,) [m] above the horizontal positions of x at time t."""
        if x.shape[0] == 0 or self.n_components == 0:
            return np.zeros(x.shape[0])
        return np.cos(self._theta(x, t)) @ self._a

    def evaluate(
        self, x: np.ndarray, t: float, scale: float = 1.0
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Velocity (n, 3) [m/s], acceleration (n, 3) [m/s^2] and eta (n,) [m] at x, t.

        Zero above the surface (MWL for ``none``, eta otherwise). ``scale`` multiplies every
        amplitude (a wave being built up), so that the stretching follows the scaled surface.
        """
        n = x.shape[0]
        velocity = np.zeros((n, 3))
        acceleration = np.zeros((n, 3))
        if n == 0 or self.n_components == 0:
            return velocity, acceleration, np.zeros(n)
        theta = self._theta(x, t)
        c = np.cos(theta)
        s = np.sin(theta)
        eta = scale * (c @ self._a)
        z = x[:, 2]
        if self.stretching == "none":
            zs = z
            wet = z <= 0.0
        elif self.stretching == "vertical":
            zs = np.minimum(z, 0.0)
            wet = z <= eta
        elif self.stretching == "wheeler":
            if math.isfinite(self.depth):
                zs = (z - eta) * self.depth / np.maximum(self.depth + eta, 1e-6 * self.depth)
            else:
                zs = z - eta
            zs = np.minimum(zs, 0.0)
            wet = z <= eta
        else:
            raise ValueError(f"unknown stretching {self.stretching!r}")
        zs = np.where(wet, np.minimum(zs, 0.0), -np.inf)
        with np.errstate(under="ignore"):
            d = np.exp(np.multiply.outer(zs, self._wn))
        # u ~ sum a w ch cos(theta), w_z ~ -sum a w sh sin(theta) (module docstring: the sign
        # of theta = w t + eps - k x); du/dt ~ -sum a w^2 ch sin, dw_z/dt ~ -sum a w^2 sh cos
        ns = self._n_shallow
        if ns:
            ds = d[:, :ns]
            with np.errstate(divide="ignore", invalid="ignore"):
                back = np.where(ds > 0.0, self._q / ds, 0.0)
            d_sh = self._c1 * (ds - back)
            d = d.copy()
            d[:, :ns] = self._c1 * (ds + back)
        p_c, p_s = d * c, d * s
        if self._one_heading:
            cu, sa = p_c @ self._w_axis, p_s @ self._w_axis  # (n, 2): [w a, w^2 a] weights
            u, az = cu[:, 0], -cu[:, 1]
            wz, ax = -sa[:, 0], -sa[:, 1]
            cb, sb = math.cos(self._beta0), math.sin(self._beta0)
            velocity[:, 0], velocity[:, 1] = u * cb, u * sb
            acceleration[:, 0], acceleration[:, 1] = ax * cb, ax * sb
        else:
            cu, sa = p_c @ self._w_dirs, p_s @ self._w_dirs
            velocity[:, 0], velocity[:, 1] = cu[:, 0], cu[:, 1]
            acceleration[:, 0], acceleration[:, 1] = -sa[:, 2], -sa[:, 3]
            wz = -(p_s @ self._w_axis[:, 0])
            az = -(p_c @ self._w_axis[:, 1])
        if ns:
            # the vertical components use the sinh ratio: replace the shallow block's cosh one
            wz = wz - (d_sh * s[:, :ns] - p_s[:, :ns]) @ self._w_axis[:ns, 0]
            az = az - (d_sh * c[:, :ns] - p_c[:, :ns]) @ self._w_axis[:ns, 1]
        velocity[:, 2] = wz
        acceleration[:, 2] = az
        if scale != 1.0:
            velocity *= scale
            acceleration *= scale
        velocity[~wet] = 0.0
        acceleration[~wet] = 0.0
        return velocity, acceleration, eta

    def cutoff_depth(self, fraction: float = 1.0e-3) -> float:
        """z [m] below which the kinematics are below ``fraction`` of their MWL bound.

        The bound is ``sum a w^p cosh(k (z + h)) / sinh(k h)`` (p = 1 velocity, p = 2
        acceleration), the largest value the sum of the components can take at depth z; below
        the returned depth both bounds are under ``fraction`` of their values at MWL, so
        points there can skip the wave kinematics. Returns -depth when the waves reach the sea
        bed (shallow water) and 0 without components.
        """
        if self.n_components == 0 or not np.any(self.amplitude > 0.0):
            return 0.0
        bottom = (
            -self.depth
            if math.isfinite(self.depth)
            else -50.0 * float(np.max(2.0 * math.pi / np.maximum(self.k, 1e-12)))
        )

        wa, w2a = self.amplitude * self.omega, self.amplitude * self.omega**2
        c0, _ = depth_factors(self.k, self.depth, np.zeros_like(self.k))

        def ratio(z: float) -> float:
            ch, _ = depth_factors(self.k, self.depth, np.full(self.k.shape, z))
            return max(
                float(np.sum(wa * ch) / np.sum(wa * c0)), float(np.sum(w2a * ch) / np.sum(w2a * c0))
            )

        if ratio(bottom) >= fraction:
            return float(bottom)
        lo, hi = bottom, 0.0
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            if ratio(mid) < fraction:
                lo = mid
            else:
                hi = mid
        return float(lo)
