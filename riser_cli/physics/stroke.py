"""Tensioner stroke of a top-tensioned riser and the set-down of a tension-leg platform.

The stroke is the vertical motion of the riser's top (the tension ring) relative to the vessel
at the tensioner, positive when the riser rises relative to the vessel (the sign of
``heave(t)`` in the tensioner law ``T(t) = top_tension - f k heave(t)``, docs/case-format.md),
measured from the neutral position: no offset, calm sea. Three things move the two apart:

- the riser's vertical projection shortens when it inclines (offset, current): its top sinks
  by ``integral (1 - cos theta) ds`` while its length stays;
- the vessel sinks: a TLP sets down at offset x by ``l - sqrt(l^2 - x^2)`` (tendon pivot
  geometry), and heaves by z(t) at the hang-off point;
- a linear tensioner changes the tension by ``-f k h`` with the stroke h; the riser stretches
  by that change times its axial compliance ``C = integral ds / EA``, which gives back part of
  the stroke. Spring and riser in series: ``h = h_rigid / (1 + f k C)``.

- the riser grows with its contents' temperature and pressure (the free growth
  ``delta = integral d_eps ds`` of :func:`riser_cli.physics.properties.free_growth`); a
  tensioner lets it through as stroke, reduced by the same series-spring factor.

So ``h(t) = (-z_v(t) - d_proj + delta) / (1 + f k C)`` with ``z_v`` the vessel's vertical motion
at the hang-off point (heave minus set-down). Left out: the riser's axial dynamics (the analyses take
it axially rigid below the stretch above), and the change of the projection from the
riser's dynamic lateral motion (second order in the motion).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from riser_cli.model.vessel import Tensioner, Vessel


def tlp_set_down(tendon_length: float, offset: float) -> float:
    """Set-down [m] of a TLP at horizontal offset x: ``l - sqrt(l^2 - x^2)``.

    The hull moves on a circle about the tendons' bottom pivots (tendons of constant length,
    their stretch left out; API RP 2T (2010), sec. 6.2, the offset-set-down relation of the
    tendon geometry). For x << l it is close to x^2 / (2 l).

    Parameters
    ----------
    tendon_length : float
        Tendon length l between its pivots [m].
    offset : float
        Horizontal offset x [m], |x| < l.

    Examples
    --------
    >>> round(tlp_set_down(1000.0, 50.0), 4)
    1.2508
    """
    x = abs(float(offset))
    if x >= tendon_length:
        raise ValueError(f"offset {x} m is not below the tendon length {tendon_length} m")
    return tendon_length - math.sqrt(tendon_length**2 - x * x)


def tlp_set_down_rate(tendon_length: float, offset: float) -> float:
    """d(set-down)/dx [-] at offset x: ``x / sqrt(l^2 - x^2)`` (the linearised set-down of a
    dynamic surge about the mean offset)."""
    x = abs(float(offset))
    return x / math.sqrt(tendon_length**2 - x * x)


def vessel_set_down(vessel: Vessel, offset: float | None = None) -> float:
    """The vessel's set-down [m] at ``offset`` (default its mean offset); 0 unless a TLP.

    An offset beyond the tendons (refused by the case layer) gives the whole tendon length.
    """
    if vessel.tlp is None:
        return 0.0
    x = abs(vessel.offset if offset is None else offset)
    length = vessel.tlp.tendon_length
    return length if x >= length else tlp_set_down(length, x)


def projection_shortening(arc_length: np.ndarray, slope: np.ndarray) -> float:
    """Shortening [m] of the vertical projection of an inclined riser: ``integral (1 - cos
    theta) ds`` with ``tan theta`` the slope magnitude at the stations (trapezoidal rule).

    Parameters
    ----------
    arc_length : ndarray, shape (n,)
        Stations [m], increasing.
    slope : ndarray, shape (n,) or (n, 2)
        Slope magnitude |dv/ds|, or its x and y parts [-].
    """
    s = np.asarray(arc_length, dtype=float)
    g = np.asarray(slope, dtype=float)
    if g.ndim == 2:
        g = np.hypot(g[:, 0], g[:, 1])
    drop = 1.0 - 1.0 / np.sqrt(1.0 + g * g)
    return float(np.sum(0.5 * (drop[1:] + drop[:-1]) * np.diff(s)))


def axial_compliance(element_lengths: np.ndarray, axial_stiffness: np.ndarray) -> float:
    """Axial compliance ``C = sum L_e / EA_e`` [m/N] of the riser (elements in series)."""
    return float(np.sum(np.asarray(element_lengths, float) / np.asarray(axial_stiffness, float)))


def stroke_gain(tensioner: Tensioner, compliance: float) -> float:
    """``1 / (1 + f k C)`` [-]: the part of the rigid-riser stroke left after the riser's stretch
    under the tensioner's tension change (1 for a constant-tension tensioner)."""
    if tensioner.type != "linear":
        return 1.0
    return 1.0 / (1.0 + tensioner.compensator_factor * tensioner.stiffness * compliance)


@dataclass(frozen=True)
class StrokeEnvelope:
    """The stroke of one analysis (positive: the riser rises relative to the vessel) [m].

    Attributes
    ----------
    analysis : str
        The analysis (``time_domain``, ``frequency_domain``).
    mean : float
        Mean stroke: projection shortening and set-down at the mean offset [m].
    up, down : float
        Largest stroke up (>= 0) and down (>= 0, the magnitude of the lowest) [m].
    statistic : str
        What the extremes are (``maximum over the statistics window``, ``most probable
        maximum in 10800 s``, ``amplitude``).
    projection : float
        The projection shortening part of the mean, before the stretch [m].
    set_down : float
        The TLP set-down at the mean offset [m].
    gain : float
        ``1 / (1 + f k C)`` [-].
    growth : float
        The riser's free growth from temperature and pressure, part of the mean before the
        stretch [m].
    """

    analysis: str
    mean: float
    up: float
    down: float
    statistic: str
    projection: float = 0.0
    set_down: float = 0.0
    gain: float = 1.0
    growth: float = 0.0


def stroke_envelope(
    analysis: str,
    projection: float,
    vertical_min: float,
    vertical_max: float,
    vertical_mean: float,
    gain: float,
    statistic: str,
    growth: float = 0.0,
) -> StrokeEnvelope:
    """The stroke from the vessel's vertical motion at the hang-off point z_v (heave minus
    set-down: its lowest, highest and mean [m]), the projection shortening [m] and the riser's
    free growth [m]: ``h = gain (-z_v - d_proj + delta)``, the neutral stroke at zero."""
    mean = gain * (-vertical_mean - projection + growth)
    highest = gain * (-vertical_min - projection + growth)
    lowest = gain * (-vertical_max - projection + growth)
    return StrokeEnvelope(
        analysis=analysis,
        mean=mean,
        up=max(highest, 0.0),
        down=max(-lowest, 0.0),
        statistic=statistic,
        projection=projection,
        gain=gain,
        growth=growth,
    )
