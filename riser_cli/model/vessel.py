"""Vessel: mean offset, motion of the riser top and the tensioner (frozen, SI, radians)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

#: The six rigid-body motions of an RAO table, in this order.
RAO_DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")


@dataclass(frozen=True)
class HarmonicComponent:
    """One harmonic translation of the top connection: ``amplitude * cos(w t - phase)``.

    Attributes
    ----------
    amplitude : float
        Single amplitude [m].
    phase : float
        Phase lag relative to the wave elevation at the vessel [rad].
    """

    amplitude: float = 0.0
    phase: float = 0.0


@dataclass(frozen=True)
class HarmonicMotion:
    """Prescribed harmonic motion of the top connection.

    Attributes
    ----------
    period : float or None
        Period [s]; None = the period of the regular wave.
    surge, sway, heave : HarmonicComponent
        Translations along x, y and z.
    """

    period: float | None = None
    surge: HarmonicComponent = HarmonicComponent()
    sway: HarmonicComponent = HarmonicComponent()
    heave: HarmonicComponent = HarmonicComponent()
    type: Literal["harmonic"] = "harmonic"


@dataclass(frozen=True, eq=False)
class RaoTable:
    """Vessel motion RAOs: 6 DOF, per wave heading and period (SI, radians).

    Conventions (docs/case-format.md, "Conventions"): vessel axes parallel to the global x, y,
    z (z up) with the origin at the RAO reference point; the wave elevation at that point is
    ``a cos(w t)``; the motion of DOF j is ``a |R_j| cos(w t - phase_j)`` (phase = lag). Roll,
    pitch and yaw are right-handed rotations about +x, +y and +z.

    Attributes
    ----------
    headings : ndarray, shape (n_headings,)
        Wave headings [rad] in [0, 2 pi), increasing (direction of travel, as ``waves.heading``).
    periods : ndarray, shape (n_periods,)
        Wave periods [s], increasing (the same for every heading).
    amplitudes : ndarray, shape (n_headings, n_periods, 6)
        |R| per unit wave amplitude: [m/m] for surge, sway, heave, [rad/m] for roll, pitch, yaw.
    phases : ndarray, shape (n_headings, n_periods, 6)
        Phase lags [rad].
    source : str
        Where the table came from (a file name, or "inline").
    """

    headings: np.ndarray
    periods: np.ndarray
    amplitudes: np.ndarray
    phases: np.ndarray
    source: str = "inline"

    def __post_init__(self) -> None:
        for name in ("headings", "periods", "amplitudes", "phases"):
            array = np.array(getattr(self, name), dtype=float)
            array.setflags(write=False)
            object.__setattr__(self, name, array)


@dataclass(frozen=True)
class RaoMotion:
    """Top motion from vessel RAOs and the lever arm of the hang-off point.

    Attributes
    ----------
    raos : RaoTable
    hang_off : tuple of float
        (x, y, z) of the riser's top connection relative to the RAO origin [m]; roll, pitch
        and yaw move it by ``theta x r`` (small angles).
    """

    raos: RaoTable
    hang_off: tuple[float, float, float] = (0.0, 0.0, 0.0)
    type: Literal["rao"] = "rao"


@dataclass(frozen=True)
class Tensioner:
    """Top tensioner: constant tension, or a linear heave compensator.

    Attributes
    ----------
    type : {"constant", "linear"}
        ``linear``: ``T(t) = top_tension - stiffness * heave(t)``, with ``heave(t)`` the stroke:
        the riser's vertical motion relative to the vessel (minus the vessel heave for a riser
        held at the sea bed), so the tension rises when the vessel heaves up.
    stiffness : float
        Compensator stiffness [N/m].
    compensator_factor : float
        Moghiseh et al.'s compensator factor f [-]: the fraction of the stroke that reaches the
        spring, ``T(t) = top_tension - f * stiffness * heave(t)`` (1 = the bare spring).
    stroke_limit_up, stroke_limit_down : float or None
        Stroke the tensioner allows from its neutral position, the riser rising relative to
        the vessel (up) and sinking (down) [m] (both positive); None = no stroke check
        (``checks.tensioner_stroke``, docs/checks.md).
    """

    type: Literal["constant", "linear"] = "constant"
    stiffness: float = 0.0
    compensator_factor: float = 1.0
    stroke_limit_up: float | None = None
    stroke_limit_down: float | None = None

    @property
    def has_stroke_limit(self) -> bool:
        """True when a stroke limit is given (either way)."""
        return self.stroke_limit_up is not None or self.stroke_limit_down is not None


@dataclass(frozen=True)
class Tlp:
    """A tension-leg platform: the vessel sets down as it moves off (tendon pivot geometry).

    Attributes
    ----------
    tendon_length : float
        Length of the tendons between their pivots [m] (physics/stroke.tlp_set_down).
    """

    tendon_length: float


@dataclass(frozen=True)
class OffsetSet:
    """Near, far and cross offsets run as one load-case set (pipeline/load_cases.py).

    Attributes
    ----------
    near, far, cross : float or None
        Offset magnitudes [m]; None = that load case is not run. Far is along the reference
        direction, near against it, cross perpendicular to it (+90 deg).
    heading : float or None
        Reference (far) direction [rad]; None = away from the anchor of a line given by end
        positions, else the direction of the current, else of the waves, else +x.
    """

    near: float | None = None
    far: float | None = None
    cross: float | None = None
    heading: float | None = None


@dataclass(frozen=True)
class Vessel:
    """Mean offset of the top connection, its motion and the tensioner.

    Attributes
    ----------
    offset : float
        Mean horizontal offset of the top connection [m].
    offset_heading : float
        Direction of the offset [rad], from +x toward +y.
    motion : HarmonicMotion, RaoMotion or None
        Motion of the top connection; None = fixed at the mean offset.
    tensioner : Tensioner
        Tensioner model.
    tlp : Tlp or None
        The vessel is a TLP: it sets down with the offset; None = no set-down.
    offsets : OffsetSet or None
        Near, far and cross offsets run as one load-case set; None = the case's one offset.
    """

    offset: float = 0.0
    offset_heading: float = 0.0
    motion: HarmonicMotion | RaoMotion | None = None
    tensioner: Tensioner = Tensioner()
    tlp: Tlp | None = None
    offsets: OffsetSet | None = None
