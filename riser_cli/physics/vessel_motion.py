"""Motion of the riser's top connection: prescribed harmonic motion or vessel RAOs.

Conventions (docs/case-format.md, "Conventions"):

- vessel axes are parallel to the global axes (x, y horizontal, z up), origin at the RAO
  reference point, which is also the wave reference point: a wave component's elevation there
  is ``Re[zeta exp(i w t)]`` with ``zeta = a exp(i eps)`` (``a cos(w t)`` for a regular wave);
- an RAO is an amplitude |R| per unit wave amplitude ([m/m], or [rad/m] for the rotations)
  and a phase *lag* phi: the motion is ``a |R| cos(w t - phi)``, i.e. the complex amplitude
  ``zeta |R| exp(-i phi)``;
- roll, pitch, yaw are right-handed rotations (theta_x, theta_y, theta_z) about +x, +y, +z;
  with small angles a point r = (x, y, z) of the vessel moves by ``X + theta x r``:
  ``dx = surge + pitch z - yaw y``, ``dy = sway + yaw x - roll z``, ``dz = heave + roll y - pitch x``;
- the axis of a vertical riser hanging from the vessel turns with it: going down the riser
  (increasing arc length s) the slope dv/ds of the vessel's vertical becomes ``-pitch`` in x
  and ``+roll`` in y. A fixed top follows it; a flex joint's spring acts on the difference.

RAO interpolation: in period, linear in amplitude and in phase unwrapped along the period
axis, constant beyond the table's first and last periods (the consistency check warns);
in heading, linear between the two neighbouring table headings on the circle (the table wraps
through 360 deg), amplitude linearly and phase along the shorter arc. A table with one heading
applies to every heading.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from riser_cli.model.vessel import HarmonicMotion, RaoMotion, RaoTable, Vessel
from riser_cli.physics.sea_state import WaveComponents

TWO_PI = 2.0 * math.pi


def _wrap(angle):
    """Angle in (-pi, pi]."""
    return -((-np.asarray(angle) + math.pi) % TWO_PI - math.pi)


def heading_weights(table_headings: np.ndarray, heading: float) -> tuple[int, int, float]:
    """Indices of the two table headings around ``heading`` and the weight of the second."""
    h = np.asarray(table_headings, dtype=float) % TWO_PI
    if h.size == 1:
        return 0, 0, 0.0
    order = np.argsort(h)
    hs = h[order]
    x = heading % TWO_PI
    upper = int(np.searchsorted(hs, x, side="right"))
    i0, i1 = (upper - 1) % hs.size, upper % hs.size
    lo, hi = hs[i0], hs[i1]
    span = (hi - lo) % TWO_PI or TWO_PI
    weight = ((x - lo) % TWO_PI) / span
    return int(order[i0]), int(order[i1]), float(weight)


def heading_gap(table_headings: np.ndarray, heading: float) -> float:
    """Angular width [rad] of the table interval that contains ``heading`` (2 pi for one heading)."""
    h = np.asarray(table_headings, dtype=float) % TWO_PI
    if h.size == 1:
        return TWO_PI
    i0, i1, _ = heading_weights(h, heading)
    return float((h[i1] - h[i0]) % TWO_PI or TWO_PI)


def _in_period(table: RaoTable, heading_index: int, periods: np.ndarray):
    """Amplitude and phase (n, 6) of one table heading at ``periods`` (see module docstring)."""
    t = table.periods
    amp = table.amplitudes[heading_index]  # (n_periods, 6)
    phase = np.unwrap(table.phases[heading_index], axis=0)
    a = np.stack([np.interp(periods, t, amp[:, j]) for j in range(6)], axis=-1)
    p = np.stack([np.interp(periods, t, phase[:, j]) for j in range(6)], axis=-1)
    return a, p


def interpolate_raos(table: RaoTable, periods, heading: float):
    """RAO amplitude [m/m, rad/m] and phase lag [rad] at ``periods`` [s] and ``heading`` [rad].

    Returns
    -------
    amplitude, phase : ndarray, shape (n, 6)
        DOFs in :data:`riser_cli.model.vessel.RAO_DOFS` order.
    """
    periods = np.atleast_1d(np.asarray(periods, dtype=float))
    i0, i1, weight = heading_weights(table.headings, heading)
    a0, p0 = _in_period(table, i0, periods)
    if weight == 0.0 or i0 == i1:
        return a0, p0
    a1, p1 = _in_period(table, i1, periods)
    return (1.0 - weight) * a0 + weight * a1, p0 + weight * _wrap(p1 - p0)


def complex_raos(table: RaoTable, periods, heading: float) -> np.ndarray:
    """Complex RAOs ``|R| exp(-i phi)`` (n, 6) at ``periods`` [s] and ``heading`` [rad]."""
    amplitude, phase = interpolate_raos(table, periods, heading)
    return amplitude * np.exp(-1j * phase)


def component_raos(table: RaoTable, omega, headings) -> np.ndarray:
    """Complex RAOs (n, 6) of wave components of frequencies ``omega`` [rad/s] and their own
    ``headings`` [rad] (a spread or multi-directional sea has several)."""
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    headings = np.broadcast_to(np.asarray(headings, dtype=float), omega.shape)
    out = np.zeros((omega.size, 6), complex)
    for heading in np.unique(headings):
        rows = headings == heading
        out[rows] = complex_raos(table, TWO_PI / omega[rows], float(heading))
    return out


def point_motion(rigid_body: np.ndarray, point) -> np.ndarray:
    """Translation (n, 3) of ``point`` [m] from 6-DOF complex motions (n, 6), small angles."""
    x, y, z = (float(c) for c in point)
    surge, sway, heave, roll, pitch, yaw = (rigid_body[:, j] for j in range(6))
    return np.stack(
        [surge + pitch * z - yaw * y, sway + yaw * x - roll * z, heave + roll * y - pitch * x],
        axis=-1,
    )


@dataclass(frozen=True)
class TopMotion:
    """Complex amplitudes of the top connection's motion, one row per wave component.

    Attributes
    ----------
    translation : ndarray, complex, shape (n, 3)
        Displacement (x, y, z) of the top connection [m].
    slope : ndarray, complex, shape (n, 2)
        Change of the vessel vertical's slope dv/ds in x and y (``-pitch``, ``+roll``) [rad].
    position : tuple of float
        Horizontal (x, y) of the top connection relative to the wave reference point [m]
        (where the wave kinematics along the riser are evaluated).
    """

    translation: np.ndarray
    slope: np.ndarray
    position: tuple[float, float]


def top_motion(vessel: Vessel, components: WaveComponents | None, omega: np.ndarray) -> TopMotion:
    """Motion of the top connection for each frequency in ``omega``.

    Parameters
    ----------
    vessel : Vessel
        Its ``motion``: None (no motion), :class:`HarmonicMotion` (amplitudes in metres, phase
        lag relative to the regular wave's elevation at the vessel), or :class:`RaoMotion`.
    components : WaveComponents or None
        The waves (None = still water: only a harmonic motion can move the top).
    omega : ndarray, shape (n,)
        Frequencies of the components [rad/s].
    """
    n = omega.size
    motion = vessel.motion
    if motion is None or (isinstance(motion, RaoMotion) and components is None):
        return TopMotion(np.zeros((n, 3), complex), np.zeros((n, 2), complex), (0.0, 0.0))
    if isinstance(motion, HarmonicMotion):
        parts = (motion.surge, motion.sway, motion.heave)
        row = np.array([c.amplitude * np.exp(-1j * c.phase) for c in parts])
        return TopMotion(np.tile(row, (n, 1)), np.zeros((n, 2), complex), (0.0, 0.0))
    assert isinstance(motion, RaoMotion)
    assert components is not None
    rigid = component_raos(motion.raos, omega, components.heading) * components.elevation[:, None]
    translation = point_motion(rigid, motion.hang_off)
    slope = np.stack([-rigid[:, 4], rigid[:, 3]], axis=-1)
    return TopMotion(translation, slope, (motion.hang_off[0], motion.hang_off[1]))
