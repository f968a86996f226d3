"""The mean (static) state the dynamic amplitudes are added to: a hook for ``analyses.static``.

The frequency-domain analysis takes an optional :class:`MeanState`: nodal mean displacement,
slope and bending moment in x and y and the mean effective tension, along arc length. By
default :func:`static_mean_state` takes it from the static analysis
(:func:`riser_cli.solvers.static.solve_static_on`, ``fe``) on the frequency-domain mesh. The
mean state enters only the totals (mean +/- dynamic); the drag linearisation uses the current
velocity itself, not the static shape.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from riser_cli.model.analyses import StaticSettings
from riser_cli.model.case import Case
from riser_cli.physics.beam_model import BeamSystem
from riser_cli.solvers.static import solve_static_on


@dataclass(frozen=True)
class MeanState:
    """A mean state along the riser (arrays over stations at ``arc_length``).

    Attributes
    ----------
    arc_length : ndarray, shape (n,)
        Stations [m], increasing.
    displacement : ndarray, shape (n, 2)
        Mean horizontal displacement (x, y) [m].
    slope : ndarray, shape (n, 2)
        Mean slope dv/ds (x, y) [rad].
    bending_moment : ndarray, shape (n, 2)
        Mean bending moment EI v'' (x, y) [N*m].
    effective_tension : ndarray, shape (n,)
        Mean effective tension [N].
    source : str
        What computed it (shown in the report).
    """

    arc_length: np.ndarray
    displacement: np.ndarray
    slope: np.ndarray
    bending_moment: np.ndarray
    effective_tension: np.ndarray
    source: str

    def at(self, nodes: np.ndarray) -> MeanState:
        """The state interpolated (linearly) to other stations ``nodes`` [m]."""

        def interp(values: np.ndarray) -> np.ndarray:
            if values.ndim == 1:
                return np.interp(nodes, self.arc_length, values)
            return np.stack(
                [np.interp(nodes, self.arc_length, values[:, j]) for j in range(2)], axis=-1
            )

        return MeanState(
            arc_length=np.asarray(nodes, dtype=float),
            displacement=interp(self.displacement),
            slope=interp(self.slope),
            bending_moment=interp(self.bending_moment),
            effective_tension=interp(self.effective_tension),
            source=self.source,
        )


def static_mean_state(case: Case, system: BeamSystem) -> MeanState:
    """The static analysis's ``fe`` answer on the frequency-domain stations.

    Current drag, vessel offset, flex joints (also nonlinear ``moment_angle`` laws) and the
    bottom mass as in :func:`riser_cli.solvers.static.solve_static_on`, with the settings of
    the case's ``analyses.static`` block when it has one.
    """
    settings = case.analyses.settings("static", StaticSettings) or StaticSettings()
    result = solve_static_on(case, system.line, settings, "fe", system=system)
    return MeanState(
        arc_length=result.arc_length.copy(),
        displacement=result.displacement,
        slope=result.slope,
        bending_moment=result.bending_moment,
        effective_tension=result.effective_tension.copy(),
        source="the static analysis (fe) on the frequency-domain mesh: current drag and vessel "
        "offset, flex joints and bottom mass",
    )
