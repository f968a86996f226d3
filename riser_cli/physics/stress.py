"""Pipe stresses from tension, bending moment and pressures (API RP 2RD; Lame thick wall).

At each station, for a plain pipe of outer and inner diameters D_o, D_i:

- bending stress at the outer fibre ``sigma_b = M D_o / (2 I)`` (Kirk et al. 1979 eq 33);
- axial (wall tension) stress ``sigma_a = T_wall / A_s`` (Kirk et al. 1979 eq 44 uses the
  effective tension of an unpressurised pipe);
- Lame thick-wall hoop and radial stress at the outer fibre (r = D_o / 2), where the
  combination governs for tension plus bending:
  ``sigma_h = (p_i r_i^2 - p_o r_o^2) / (r_o^2 - r_i^2) + (p_i - p_o) r_i^2 r_o^2 / ((r_o^2 - r_i^2) r^2)``,
  ``sigma_r = -p_o`` at r = r_o (and -p_i at r = r_i);
- von Mises ``sigma_vm = sqrt(((s_a - s_h)^2 + (s_h - s_r)^2 + (s_r - s_a)^2) / 2)`` with the
  axial stress on the tension side of the bending, ``s_a = sigma_a + |sigma_b|``, and on the
  compression side ``sigma_a - |sigma_b|``; the larger is reported (API RP 2RD 1998 sec. 4).

Wall tension from effective tension: ``T_wall = T_eff + p_i A_i - p_o A_o`` (see
:mod:`riser_cli.physics.properties`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PipeStresses:
    """Stresses at stations [Pa] (arrays of one shape)."""

    bending: np.ndarray
    axial: np.ndarray
    hoop: np.ndarray
    radial: np.ndarray
    von_mises: np.ndarray


def lame_stresses(p_inner, p_outer, d_outer, d_inner, radius=None):
    """Lame hoop and radial stress [Pa] at ``radius`` (default the outer radius) [m]."""
    ro, ri = np.asarray(d_outer) / 2.0, np.asarray(d_inner) / 2.0
    r = ro if radius is None else np.asarray(radius)
    denom = ro**2 - ri**2
    a = (p_inner * ri**2 - p_outer * ro**2) / denom
    b = (p_inner - p_outer) * ri**2 * ro**2 / denom
    hoop = a + b / r**2
    radial = a - b / r**2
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
    """Bending, axial, hoop, radial and von Mises stress at the outer fibre.

    Parameters
    ----------
    wall_tension : array_like
        True wall tension [N].
    bending_moment : array_like
        Resultant bending moment magnitude [N*m] (sqrt(Mx^2 + My^2) in 3-D).
    p_inner, p_outer : array_like
        Internal and external pressure [Pa].
    d_outer, d_inner : array_like
        Diameters [m].
    steel_area, second_moment : array_like
        A_s [m^2] and I [m^4].
    """
    bending = np.abs(bending_moment) * np.asarray(d_outer) / (2.0 * np.asarray(second_moment))
    axial = np.asarray(wall_tension) / np.asarray(steel_area)
    hoop, radial = lame_stresses(np.asarray(p_inner), np.asarray(p_outer), d_outer, d_inner)
    vm = np.maximum(
        von_mises(axial + bending, hoop, radial), von_mises(axial - bending, hoop, radial)
    )
    return PipeStresses(bending=bending, axial=axial, hoop=hoop, radial=radial, von_mises=vm)
