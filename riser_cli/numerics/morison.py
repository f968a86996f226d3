"""Morison's equation per unit length (kernel, no package imports).

``f = 1/2 rho Cd D |u_r| u_r + rho (1 + Ca) A u_dot - rho Ca A x_ddot`` with the relative
velocity u_r = u - x_dot (Morison et al. 1950; DNV-RP-C205 6.2). The inertia terms on the
structure's own acceleration belong in the mass matrix (added mass); this module gives the
drag and the fluid-acceleration (Froude-Krylov plus added-mass) force.
"""

from __future__ import annotations

import numpy as np


def drag_force(
    density: float,
    drag_coefficient: np.ndarray | float,
    diameter: np.ndarray | float,
    relative_velocity: np.ndarray,
) -> np.ndarray:
    """Quadratic drag per length ``1/2 rho Cd D |u_r| u_r`` [N/m].

    Parameters
    ----------
    density : float
        Water density [kg/m^3].
    drag_coefficient, diameter : ndarray, shape (n,), or float
        Cd [-] and drag diameter [m].
    relative_velocity : ndarray, shape (n,) or (n, 2)
        Fluid velocity minus structure velocity normal to the line [m/s]; with two components
        the magnitude couples the two directions (in-line and cross-flow).
    """
    u = np.asarray(relative_velocity, dtype=float)
    coeff = 0.5 * density * np.asarray(drag_coefficient) * np.asarray(diameter)
    if u.ndim == 2:
        speed = np.hypot(u[:, 0], u[:, 1])
        return (coeff * speed)[:, None] * u
    return coeff * np.abs(u) * u


def inertia_force(
    density: float,
    added_mass_coefficient: np.ndarray,
    diameter: np.ndarray,
    fluid_acceleration: np.ndarray,
) -> np.ndarray:
    """Fluid-acceleration force per length ``rho (1 + Ca) pi/4 D^2 u_dot`` [N/m]."""
    area = np.pi / 4.0 * np.asarray(diameter) ** 2
    coeff = density * (1.0 + np.asarray(added_mass_coefficient)) * area
    a = np.asarray(fluid_acceleration, dtype=float)
    return coeff[:, None] * a if a.ndim == 2 else coeff * a
