"""Elastic catenary of a uniform line, with or without a length resting on the sea bed (kernel).

A line of unstretched length L, submerged weight w per unit length and axial stiffness EA hangs
between an anchor A and a fairlead F that lies a horizontal distance X and a height Z above
the anchor. With H the horizontal tension (constant along the line when nothing pulls it
sideways) and V the vertical force at the fairlead, the end coordinates are (Irvine, *Cable
Structures*, 1981, eqs 2.7-2.8 for the suspended elastic cable; Jonkman 2007, NREL/TP-500-41958,
eqs 2-1 to 2-4 for the version with a grounded length):

suspended, anchor force V_A = V - w L (may be negative: the line pulls the anchor down)::

    X = H/w [asinh(V/H) - asinh(V_A/H)] + H L / EA
    Z = H/w [sqrt(1 + (V/H)^2) - sqrt(1 + (V_A/H)^2)] + (V L - w L^2 / 2) / EA

resting on a frictionless sea bed over L_B = L - V/w (anchor on the bed, V < w L)::

    X = L_B + H/w asinh(V/H) + H L / EA
    Z = H/w [sqrt(1 + (V/H)^2) - 1] + V^2 / (2 EA w)

The fairlead tension is sqrt(H^2 + V^2) and the suspended (unstretched) length from the
fairlead to the touch-down point is V/w. Both systems are solved for (H, V) by Newton's method
with the analytic Jacobian, from the starting values of Peyrot & Goulois (1979) quoted by
Jonkman (2007, eqs 2-5/2-6).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class CatenarySolution:
    """An elastic catenary.

    Attributes
    ----------
    horizontal_tension : float
        H [N].
    fairlead_vertical : float
        V at the fairlead [N].
    grounded_length : float
        Unstretched length resting on the sea bed L_B [m] (0 when fully suspended).
    length, weight, axial_stiffness : float
        L [m], w [N/m], EA [N] of the line.
    """

    horizontal_tension: float
    fairlead_vertical: float
    grounded_length: float
    length: float
    weight: float
    axial_stiffness: float

    @property
    def fairlead_tension(self) -> float:
        """Tension at the fairlead sqrt(H^2 + V^2) [N]."""
        return math.hypot(self.horizontal_tension, self.fairlead_vertical)

    @property
    def anchor_vertical(self) -> float:
        """Vertical force at the anchor [N] (0 when part of the line rests on the bed)."""
        if self.grounded_length > 0.0:
            return 0.0
        return self.fairlead_vertical - self.weight * self.length

    @property
    def anchor_tension(self) -> float:
        """Tension at the anchor [N]."""
        return math.hypot(self.horizontal_tension, self.anchor_vertical)

    @property
    def suspended_length(self) -> float:
        """Unstretched length from the fairlead to the touch-down point [m]."""
        return self.length - self.grounded_length

    def profile(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Horizontal distance, height above the anchor and tension at arc lengths ``s``.

        Parameters
        ----------
        s : ndarray
            Unstretched arc length from the anchor [m], 0 <= s <= L.

        Returns
        -------
        x, z, tension : ndarray
            [m], [m], [N].
        """
        s = np.asarray(s, dtype=float)
        h, w, ea = self.horizontal_tension, self.weight, self.axial_stiffness
        if self.grounded_length > 0.0:
            lb = self.grounded_length
            sp = np.maximum(s - lb, 0.0)
            v = w * sp
            x = np.minimum(s, lb) * (1.0 + h / ea) + h / w * np.arcsinh(v / h) + h * sp / ea
            z = h / w * (np.sqrt(1.0 + (v / h) ** 2) - 1.0) + w * sp**2 / (2.0 * ea)
        else:
            va = self.anchor_vertical
            v = va + w * s
            x = h / w * (np.arcsinh(v / h) - np.arcsinh(va / h)) + h * s / ea
            z = (
                h / w * (np.sqrt(1.0 + (v / h) ** 2) - np.sqrt(1.0 + (va / h) ** 2))
                + (va * s + 0.5 * w * s**2) / ea
            )
        return x, z, np.hypot(h, v)


def _suspended(h, v, length, w, ea):
    va = v - w * length
    a1, a0 = np.arcsinh(v / h), np.arcsinh(va / h)
    r1, r0 = math.sqrt(1.0 + (v / h) ** 2), math.sqrt(1.0 + (va / h) ** 2)
    x = h / w * (a1 - a0) + h * length / ea
    z = h / w * (r1 - r0) + (v * length - 0.5 * w * length**2) / ea
    # derivatives: d asinh(q/h)/dh = -(q/h)/(h r), d r/dh = -(q/h)^2/(h r)
    dx_dh = (a1 - a0) / w + h / w * (-(v / h) / (h * r1) + (va / h) / (h * r0)) + length / ea
    dx_dv = h / w * (1.0 / (h * r1) - 1.0 / (h * r0))
    dz_dh = (r1 - r0) / w + h / w * (-((v / h) ** 2) / (h * r1) + (va / h) ** 2 / (h * r0))
    dz_dv = h / w * ((v / h) / (h * r1) - (va / h) / (h * r0)) + length / ea
    return x, z, np.array([[dx_dh, dx_dv], [dz_dh, dz_dv]])


def _grounded(h, v, length, w, ea):
    a1 = math.asinh(v / h)
    r1 = math.sqrt(1.0 + (v / h) ** 2)
    x = length - v / w + h / w * a1 + h * length / ea
    z = h / w * (r1 - 1.0) + v**2 / (2.0 * ea * w)
    dx_dh = a1 / w - (v / h) / (w * r1) + length / ea
    dx_dv = -1.0 / w + 1.0 / (w * r1)
    dz_dh = (r1 - 1.0) / w - (v / h) ** 2 / (w * r1)
    dz_dv = (v / h) / (w * r1) + v / (ea * w)
    return x, z, np.array([[dx_dh, dx_dv], [dz_dh, dz_dv]])


def _newton(equations, span, height, h0, v0, length, w, ea, tol, max_iterations):
    h, v = h0, v0
    scale = max(span, height, 1.0)
    for _ in range(max_iterations):
        x, z, jac = equations(h, v, length, w, ea)
        r = np.array([x - span, z - height])
        if max(abs(r[0]), abs(r[1])) < tol * scale:
            return h, v, True
        try:
            dh, dv = np.linalg.solve(jac, -r)
        except np.linalg.LinAlgError:
            return h, v, False
        # keep H positive: halve steps that would make it negative
        step = 1.0
        while h + step * dh <= 0.0 and step > 1e-12:
            step *= 0.5
        h, v = h + step * dh, v + step * dv
    return h, v, False


def solve_catenary(
    span: float,
    height: float,
    length: float,
    weight: float,
    axial_stiffness: float,
    seabed: bool = True,
    tol: float = 1e-12,
    max_iterations: int = 200,
) -> CatenarySolution:
    """Elastic catenary between an anchor and a fairlead (module docstring equations).

    Parameters
    ----------
    span : float
        Horizontal distance from the anchor to the fairlead X [m], > 0.
    height : float
        Height of the fairlead above the anchor Z [m].
    length : float
        Unstretched line length L [m].
    weight : float
        Submerged weight per unstretched length w [N/m], > 0.
    axial_stiffness : float
        EA [N].
    seabed : bool
        True when the anchor lies on a sea bed that the line may rest on (frictionless).
    tol : float
        Relative tolerance on the end coordinates.

    Raises
    ------
    ValueError
        When no solution is found (line too short for the span, or no convergence).
    """
    if span <= 0.0 or length <= 0.0 or weight <= 0.0 or axial_stiffness <= 0.0:
        raise ValueError("span, length, weight and axial stiffness must be positive")
    chord = math.hypot(span, height)
    # Peyrot & Goulois starting values (Jonkman 2007 eqs 2-5, 2-6)
    if chord >= length:
        lam = 0.2
    else:
        lam = math.sqrt(max(3.0 * ((length**2 - height**2) / span**2 - 1.0), 1e-6))
    h0 = abs(weight * span / (2.0 * lam))
    v0 = weight / 2.0 * (height / math.tanh(lam) + length)
    if seabed:
        h, v, ok = _newton(
            _grounded,
            span,
            height,
            h0,
            min(v0, 0.99 * weight * length),
            length,
            weight,
            axial_stiffness,
            tol,
            max_iterations,
        )
        if ok and 0.0 < v < weight * length:
            return CatenarySolution(h, v, length - v / weight, length, weight, axial_stiffness)
    h, v, ok = _newton(
        _suspended, span, height, h0, v0, length, weight, axial_stiffness, tol, max_iterations
    )
    if not ok or h <= 0.0:
        raise ValueError(
            f"no elastic catenary found for span {span:.6g} m, height {height:.6g} m, "
            f"length {length:.6g} m"
        )
    if seabed and v - weight * length < 0.0:
        # the suspended solution would pull the anchor down through a sea bed
        raise ValueError("the catenary would need a downward anchor force on the sea bed")
    return CatenarySolution(h, v, 0.0, length, weight, axial_stiffness)


@dataclass(frozen=True)
class HangOff:
    """An elastic catenary hanging from its top at a given angle and resting on the sea bed.

    Attributes
    ----------
    angle : float
        Top angle from the vertical [rad].
    horizontal_tension : float
        H [N] (constant along the line, also along the frictionless grounded length).
    top_vertical : float
        V at the top [N], ``H / tan(angle)``: the weight of the suspended length.
    layback : float
        Horizontal distance from the top to the anchor at the far end of the line [m].
    touchdown_arc_length : float
        Unstretched arc length from the top to the touch-down point [m].
    touchdown_distance : float
        Horizontal distance from the top to the touch-down point [m].
    """

    angle: float
    horizontal_tension: float
    top_vertical: float
    layback: float
    touchdown_arc_length: float
    touchdown_distance: float

    @property
    def top_tension(self) -> float:
        """Effective tension at the top sqrt(H^2 + V^2) [N]."""
        return math.hypot(self.horizontal_tension, self.top_vertical)


def _hang_from_top(h, v_top, lengths, weights, stiffnesses):
    """Drop, horizontal run and touch-down of a piecewise uniform elastic catenary, from the top.

    Each segment of uniform w and EA adds (Irvine 1981 eqs 2.7-2.8, integrated from the top with
    V falling by w per unstretched length) ``dx = H/w [asinh(V1/H) - asinh(V2/H)] + H l / EA``
    and ``dz = H/w [sqrt(1 + (V1/H)^2) - sqrt(1 + (V2/H)^2)] + (V1 + V2) l / (2 EA)``; where V
    reaches 0 the line touches the bed, and the rest lies on it stretched by H:
    ``dx = l (1 + H / EA)``. Returns (drop, run to the touch-down point, total run, touch-down
    arc length); the drop is NaN when V stays positive to the end (no touch-down).
    """
    x = z = s = 0.0
    v1 = v_top
    touchdown = math.nan
    x_td = math.nan
    for length, w, ea in zip(lengths, weights, stiffnesses, strict=True):
        if not math.isnan(touchdown):
            x += length * (1.0 + h / ea)
            continue
        suspended = min(length, v1 / w)
        v2 = v1 - w * suspended
        x += h / w * (math.asinh(v1 / h) - math.asinh(v2 / h)) + h * suspended / ea
        z += h / w * (math.hypot(1.0, v1 / h) - math.hypot(1.0, v2 / h)) + (
            (v1 + v2) * suspended / (2.0 * ea)
        )
        if suspended < length or v2 <= 0.0:
            touchdown = s + suspended
            x_td = x
            x += (length - suspended) * (1.0 + h / ea)
            v1 = 0.0
        else:
            v1 = v2
        s += length
    if math.isnan(touchdown):
        return math.nan, math.nan, x, math.nan
    return z, x_td, x, touchdown


def solve_hang_off(
    angle: float,
    height: float,
    lengths,
    weights,
    axial_stiffnesses,
    tol: float = 1e-12,
) -> HangOff:
    """Elastic catenary of a given top angle, from a top ``height`` above a flat sea bed.

    The line (segments top to bottom, each uniform: unstretched length l, submerged weight w
    per length, axial stiffness EA) hangs from its top at ``angle`` from the vertical, touches
    a frictionless sea bed tangentially (V = 0 there) and lies on it to its far end, the
    anchor. With V = H / tan(angle) at the top, the drop of the suspended part grows with H;
    H is the root of ``drop(H) = height`` (bisection on a bracket, then the layback and the
    touch-down point follow from :func:`_hang_from_top`). For one uniform segment the drop is
    ``H/w (1/sin(angle) - 1) + H^2 / (2 EA w tan(angle)^2)`` (the grounded form of the module
    docstring with V = H / tan(angle)), a quadratic in H, solved in closed form.

    Parameters
    ----------
    angle : float
        Top angle from the vertical [rad], 0 < angle < pi/2.
    height : float
        Height of the top above the sea bed [m], > 0.
    lengths, weights, axial_stiffnesses : sequence of float
        Per segment, top first: [m], [N/m] (> 0), [N].

    Raises
    ------
    ValueError
        When the line is too short to reach the sea bed at that angle, or the input is out of
        range.

    Examples
    --------
    >>> sol = solve_hang_off(math.radians(12.0), 1000.0, [2500.0], [1000.0], [1e10])
    >>> round(math.degrees(math.atan2(sol.horizontal_tension, sol.top_vertical)), 9)
    12.0
    """
    lengths = [float(v) for v in lengths]
    weights = [float(v) for v in weights]
    stiffnesses = [float(v) for v in axial_stiffnesses]
    if not 0.0 < angle < 0.5 * math.pi:
        raise ValueError("the top angle must lie between 0 and 90 degrees")
    if height <= 0.0:
        raise ValueError("the top must lie above the sea bed")
    if min(weights) <= 0.0 or min(lengths) <= 0.0 or min(stiffnesses) <= 0.0:
        raise ValueError("every segment needs a positive length, submerged weight and EA")
    cot = 1.0 / math.tan(angle)
    if len(lengths) == 1:
        w, ea = weights[0], stiffnesses[0]
        a = cot**2 / (2.0 * ea * w)
        b = (1.0 / math.sin(angle) - 1.0) / w
        h = 2.0 * height / (b + math.sqrt(b * b + 4.0 * a * height))
    else:
        # a rigid line of the lightest weight drops most for a given H: start the bracket there
        hi = height * min(weights) / (1.0 / math.sin(angle) - 1.0)
        lo = 0.0
        for _ in range(200):
            drop = _hang_from_top(hi, hi * cot, lengths, weights, stiffnesses)[0]
            if math.isnan(drop) or drop >= height:
                break
            lo, hi = hi, 2.0 * hi
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            drop = _hang_from_top(mid, mid * cot, lengths, weights, stiffnesses)[0]
            if math.isnan(drop) or drop >= height:
                hi = mid
            else:
                lo = mid
            if hi - lo <= tol * hi:
                break
        h = hi
    drop, x_td, layback, s_td = _hang_from_top(h, h * cot, lengths, weights, stiffnesses)
    if math.isnan(drop) or abs(drop - height) > 1e-6 * height:
        raise ValueError(
            "the line is too short to reach the sea bed at this top angle: its whole weight "
            "hangs before the drop is covered"
        )
    return HangOff(angle, h, h * cot, layback, s_td, x_td)
