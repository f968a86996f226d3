"""Pipe stresses from tension, bending moment and pressures (API RP 2RD; Lame thick wall).

At each station, for a plain pipe of outer and inner diameters D_o, D_i (radii r_o, r_i):

- bending stress ``sigma_b = M r / I`` at radius r: ``M D_o / (2 I)`` at the outer fibre
  (Kirk et al. 1979 eq 33), ``M D_i / (2 I)`` at the inner;
- axial (wall tension) stress ``sigma_a = T_wall / A_s`` (Kirk et al. 1979 eq 44 uses the
  effective tension of an unpressurised pipe), the same across the wall;
- Lame thick-wall hoop and radial stress at radius r (Timoshenko & Goodier 1970 sec. 30):
  ``sigma_h = (p_i r_i^2 - p_o r_o^2) / (r_o^2 - r_i^2) + (p_i - p_o) r_i^2 r_o^2 / ((r_o^2 - r_i^2) r^2)``,
  ``sigma_r`` the same with the second term subtracted: ``-p_o`` at r_o, ``-p_i`` at r_i;
- von Mises ``sigma_vm = sqrt(((s_a - s_h)^2 + (s_h - s_r)^2 + (s_r - s_a)^2) / 2)`` with the
  axial stress on the tension side of the bending, ``s_a = sigma_a + |sigma_b|``, and on the
  compression side ``sigma_a - |sigma_b|``, at the outer and at the inner fibre; the largest
  of the four governs (API RP 2RD 1998 sec. 4.2). Bending is largest at the outer fibre, the
  hoop stress of an internal overpressure at the inner one, so either may govern.

Wall tension from effective tension: ``T_wall = T_eff + p_i A_i - p_o A_o`` (see
:mod:`riser_cli.physics.properties`). A corroded wall (the strength checks') is passed as its
own bore diameter, area and second moment.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PipeStresses:
    """Stresses at stations [Pa] (arrays of one shape).

    Attributes
    ----------
    bending : ndarray
        Bending stress magnitude at the outer fibre [Pa].
    axial : ndarray
        ``T_wall / A_s`` [Pa].
    hoop, radial : ndarray
        Lame stresses at the outer fibre [Pa].
    von_mises : ndarray
        The larger of the two fibres' von Mises stresses [Pa] (the one that governs).
    hoop_inner, radial_inner : ndarray or None
        Lame stresses at the inner fibre [Pa].
    von_mises_outer, von_mises_inner : ndarray or None
        Each fibre's von Mises stress, the worse side of the bending [Pa].
    """

    bending: np.ndarray
    axial: np.ndarray
    hoop: np.ndarray
    radial: np.ndarray
    von_mises: np.ndarray
    hoop_inner: np.ndarray | None = None
    radial_inner: np.ndarray | None = None
    von_mises_outer: np.ndarray | None = None
    von_mises_inner: np.ndarray | None = None


def lame_stresses(p_inner, p_outer, d_outer, d_inner, radius=None):
    """Lame hoop and radial stress [Pa] at ``radius`` (default the outer radius) [m]."""
    ro, ri = np.asarray(d_outer) / 2.0, np.asarray(d_inner) / 2.0
    r = ro if radius is None else np.asarray(radius)
    denom = ro**2 - ri**2
    a = (p_inner * ri**2 - p_outer * ro**2) / denom
    # b / r^2 with b = (p_i - p_o) r_i^2 r_o^2 / denom, written with (r_i / r)^2 so that the
    # inner fibre of a near-solid bore (r = r_i, r_i^2 underflowing to 0) stays finite
    # (a bore that underflows to r_i = r = 0 is a pin hole: (r_i / r)^2 -> 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(r > 0.0, (ri / np.where(r > 0.0, r, 1.0)) ** 2, 1.0)
    b_over_r2 = (p_inner - p_outer) * ratio * ro**2 / denom
    hoop = a + b_over_r2
    radial = a - b_over_r2
    return hoop, radial


def von_mises(axial, hoop, radial):
    """Von Mises equivalent stress of three principal stresses [Pa]."""
    return np.sqrt(0.5 * ((axial - hoop) ** 2 + (hoop - radial) ** 2 + (radial - axial) ** 2))


def von_mises_bending(axial, bending, hoop, radial):
    """Larger von Mises stress of the two sides of the bending (``axial +- |bending|``) [Pa].

    Equal to ``max(von_mises(axial + b, hoop, radial), von_mises(axial - b, hoop, radial))``
    with ``b = |bending|``, from ``vm(x)^2 = x^2 - x (h + r) + h^2 + r^2 - h r``:
    ``vm_max^2 = vm(axial)^2 + b^2 + b |2 axial - h - r|`` (fewer operations: the time domain
    evaluates it at every node and step).
    """
    b = np.abs(bending)
    sum_hr = hoop + radial
    square = axial * (axial - sum_hr) + hoop * hoop + radial * radial - hoop * radial
    return np.sqrt(np.maximum(square + b * (b + np.abs(2.0 * axial - sum_hr)), 0.0))


def pipe_stresses(
    wall_tension,
    bending_moment,
    p_inner,
    p_outer,
    d_outer,
    d_inner,
    steel_area,
    second_moment,
) -> PipeStresses:
    """Bending, axial, hoop, radial and von Mises stress at the outer and inner fibres.

    Parameters
    ----------
    wall_tension : array_like
        True wall tension [N].
    bending_moment : array_like
        Resultant bending moment magnitude [N*m] (sqrt(Mx^2 + My^2) in 3-D).
    p_inner, p_outer : array_like
        Internal and external pressure [Pa].
    d_outer, d_inner : array_like
        Diameters [m] (the corroded bore for the strength checks).
    steel_area, second_moment : array_like
        A_s [m^2] and I [m^4] of the same wall.

    Returns
    -------
    PipeStresses
        ``von_mises`` is the larger of the two fibres' (module docstring).
    """
    d_o, d_i = np.asarray(d_outer, dtype=float), np.asarray(d_inner, dtype=float)
    p_i, p_o = np.asarray(p_inner, dtype=float), np.asarray(p_outer, dtype=float)
    moment, twice_inertia = np.abs(bending_moment), 2.0 * np.asarray(second_moment)
    bending = moment * d_o / twice_inertia
    axial = np.asarray(wall_tension) / np.asarray(steel_area)
    hoop, radial = lame_stresses(p_i, p_o, d_o, d_i)
    inner_radius = np.where(d_i > 0.0, d_i, d_o) / 2.0  # a solid line: no inner fibre
    hoop_in, radial_in = lame_stresses(p_i, p_o, d_o, d_i, radius=inner_radius)
    vm_out = np.maximum(
        von_mises(axial + bending, hoop, radial), von_mises(axial - bending, hoop, radial)
    )
    bending_in = moment * d_i / twice_inertia
    vm_in = np.maximum(
        von_mises(axial + bending_in, hoop_in, radial_in),
        von_mises(axial - bending_in, hoop_in, radial_in),
    )
    # a solid line (D_i = 0) has no inner fibre: the centre's stress is the axial one
    vm_in = np.where(d_i > 0.0, vm_in, 0.0)
    return PipeStresses(
        bending=bending,
        axial=axial,
        hoop=hoop,
        radial=radial,
        von_mises=np.maximum(vm_out, vm_in),
        hoop_inner=hoop_in,
        radial_inner=radial_in,
        von_mises_outer=vm_out,
        von_mises_inner=vm_in,
    )
