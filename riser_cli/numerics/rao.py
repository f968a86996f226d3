"""Rigid-body motion RAOs from hydrodynamic coefficients: the 6x6 equation of motion per frequency.

Pure numpy kernel (arrays in, arrays out). Complex amplitudes follow the time factor
``exp(-i w t)`` of Capytaine (and of most potential-flow codes written in that convention): a
motion ``x(t) = Re(X exp(-i w t)) = |X| cos(w t - arg X)``, so ``arg X`` is the phase *lag*
of the motion behind the wave crest at the reference point. The equation of motion
(Newman 1977, *Marine Hydrodynamics*, sec. 6.16; Faltinsen 1990, *Sea Loads on Ships and
Offshore Structures*, eq. 7.2)::

    [-w^2 (M + A(w)) - i w (B(w) + B_v) + C] X(w, beta) = F(w, beta)

with M the rigid-body mass matrix, A and B the added mass and radiation damping, B_v an
additional (viscous) damping, C the hydrostatic (and any mooring) stiffness and F the wave
excitation (Froude-Krylov + diffraction) per unit wave amplitude. The DOF order is surge,
sway, heave, roll, pitch, yaw about one reference point.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

#: Index of roll among the six rigid-body DOFs.
ROLL = 3


def rigid_body_mass_matrix(
    mass: float, centre_of_gravity: Sequence[float], radii: Sequence[float]
) -> np.ndarray:
    """Rigid-body mass matrix about the origin from mass, CoG and radii of gyration.

    Newman (1977) sec. 6.16: ``M = [[m I, -m [r_G]x], [m [r_G]x, I_O]]`` with ``[r]x`` the
    cross-product matrix and ``I_O = I_G + m (|r_G|^2 I - r_G r_G^T)`` (parallel axes), where
    ``I_G = m diag(r_xx^2, r_yy^2, r_zz^2)`` about axes through the CoG parallel to the global
    ones (principal axes assumed).

    Parameters
    ----------
    mass : float
        Vessel mass m [kg].
    centre_of_gravity : sequence of 3 floats
        CoG (x, y, z) relative to the reference point [m].
    radii : sequence of 3 floats
        Radii of gyration (r_xx, r_yy, r_zz) about the CoG [m].

    Returns
    -------
    numpy.ndarray
        (6, 6) mass matrix [kg, kg m, kg m^2].

    Examples
    --------
    >>> M = rigid_body_mass_matrix(2.0, (0.0, 0.0, -1.0), (1.0, 1.0, 1.0))
    >>> float(M[0, 4]), float(M[3, 3])
    (-2.0, 4.0)
    """
    r = np.asarray(centre_of_gravity, dtype=float)
    cross = np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])
    inertia_g = mass * np.diag(np.asarray(radii, dtype=float) ** 2)
    inertia_o = inertia_g + mass * (float(r @ r) * np.eye(3) - np.outer(r, r))
    out = np.zeros((6, 6))
    out[:3, :3] = mass * np.eye(3)
    out[:3, 3:] = -mass * cross
    out[3:, :3] = mass * cross
    out[3:, 3:] = inertia_o
    return out


def natural_frequency(
    omega: np.ndarray, inertia: float, added_mass: np.ndarray, stiffness: float
) -> float:
    """Undamped natural frequency of one DOF with frequency-dependent added mass [rad/s].

    Solves ``w_n = sqrt(C / (M + A(w_n)))`` by fixed-point iteration, A interpolated linearly
    in w (constant beyond the table). Returns 0 when C <= 0 (no restoring: surge, sway, yaw).

    Parameters
    ----------
    omega : numpy.ndarray
        Increasing frequencies of the added-mass table [rad/s].
    inertia : float
        Rigid-body inertia of the DOF [kg or kg m^2].
    added_mass : numpy.ndarray
        A(w) of the DOF at ``omega`` [kg or kg m^2].
    stiffness : float
        Restoring stiffness C [N/m or N m/rad].

    Examples
    --------
    >>> w = np.array([0.1, 1.0, 2.0])
    >>> round(natural_frequency(w, 1.0, np.array([1.0, 1.0, 1.0]), 2.0), 6)
    1.0
    """
    if stiffness <= 0.0:
        return 0.0
    w = math.sqrt(stiffness / (inertia + float(added_mass[0])))
    for _ in range(100):
        total = inertia + float(np.interp(w, omega, added_mass))
        if total <= 0.0:
            return 0.0
        new = math.sqrt(stiffness / total)
        if abs(new - w) <= 1e-12 * max(new, 1.0):
            return new
        # half steps converge where A(w) makes the plain iteration oscillate
        w = 0.5 * (w + new)
    return w


def critical_damping_fraction(
    fraction: float,
    omega: np.ndarray,
    inertia: float,
    added_mass: np.ndarray,
    stiffness: float,
) -> float:
    """Linear damping that is a fraction of the critical damping of one DOF [N s/m or N m s].

    ``B_v = zeta 2 sqrt(C (M + A(w_n)))`` (the critical damping of a single-DOF oscillator,
    Faltinsen 1990 sec. 7.1), with w_n from :func:`natural_frequency`; the usual way of adding
    the viscous roll damping potential flow leaves out (e.g. DNV-RP-C205 sec. 7.5). Zero when
    the DOF has no restoring stiffness.

    Examples
    --------
    >>> w = np.array([0.1, 1.0, 2.0])
    >>> critical_damping_fraction(0.05, w, 1.0, np.ones(3), 2.0)
    0.2
    """
    w_n = natural_frequency(omega, inertia, added_mass, stiffness)
    if w_n <= 0.0 or fraction == 0.0:
        return 0.0
    total = inertia + float(np.interp(w_n, omega, added_mass))
    return fraction * 2.0 * math.sqrt(stiffness * total)


def motion_raos(
    omega: np.ndarray,
    mass: np.ndarray,
    added_mass: np.ndarray,
    damping: np.ndarray,
    stiffness: np.ndarray,
    excitation: np.ndarray,
    extra_damping: np.ndarray | None = None,
) -> np.ndarray:
    """Complex motion RAOs from the 6x6 equation of motion (module docstring), ``exp(-i w t)``.

    Parameters
    ----------
    omega : numpy.ndarray
        (n_w,) wave frequencies [rad/s], positive.
    mass : numpy.ndarray
        (6, 6) rigid-body mass matrix.
    added_mass, damping : numpy.ndarray
        (n_w, 6, 6) added mass A and radiation damping B, row = influenced DOF, column =
        radiating DOF.
    stiffness : numpy.ndarray
        (6, 6) hydrostatic (+ mooring) stiffness C.
    excitation : numpy.ndarray
        (n_w, n_beta, 6) complex excitation force per unit wave amplitude [N/m, N m/m].
    extra_damping : numpy.ndarray, optional
        (6, 6) additional linear damping B_v (viscous roll damping).

    Returns
    -------
    numpy.ndarray
        (n_w, n_beta, 6) complex RAOs [m/m, rad/m]; ``abs`` is the amplitude, ``angle`` the
        phase lag [rad].

    Examples
    --------
    A free heaving mass on a spring, no added mass or damping: X = F / (C - w^2 M).

    >>> w = np.array([1.0])
    >>> M, C = np.eye(6), 4.0 * np.eye(6)
    >>> zero = np.zeros((1, 6, 6))
    >>> X = motion_raos(w, M, zero, zero, C, np.ones((1, 1, 6), dtype=complex))
    >>> complex(X[0, 0, 2])
    (0.3333333333333333+0j)
    """
    omega = np.asarray(omega, dtype=float)
    w = omega[:, None, None]
    viscous = np.zeros((6, 6)) if extra_damping is None else np.asarray(extra_damping, dtype=float)
    impedance = -(w**2) * (mass[None] + added_mass) - 1j * w * (damping + viscous[None])
    impedance = impedance + stiffness[None]
    # one solve per frequency for every heading at once (headings are right-hand sides)
    rhs = np.swapaxes(np.asarray(excitation, dtype=complex), 1, 2)  # (n_w, 6, n_beta)
    return np.swapaxes(np.linalg.solve(impedance, rhs), 1, 2)
