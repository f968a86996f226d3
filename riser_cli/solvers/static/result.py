"""The static state of the riser along its stations, shared by the ``fe`` and ``kirk`` methods.

Both methods give, at every mesh node and in each horizontal plane (x and y), the displacement
v, the slope dv/ds, the bending moment EI v'' and the shear force EI v''' (Kirk et al. 1979
eq 34). :func:`station_result` turns them into the resultant quantities and the pipe stresses:

- angle: inclination from the vertical, ``arctan(sqrt(v_x'^2 + v_y'^2))`` (a magnitude); the
  vessel and the wellhead are taken vertical in statics, so at a flex joint it is also the
  angle across the joint;
- bending moment and shear force: resultants ``sqrt(M_x^2 + M_y^2)`` (magnitudes);
- wall tension from the effective tension, ``T_wall = T_eff + p_i A_i - p_o A_o`` (Sparks
  1984; API RP 2RD), with the internal pressure of the contents column up to
  ``contents_surface_elevation`` and the external hydrostatic pressure below MWL;
- stresses at the outer fibre (:func:`riser_cli.physics.stress.pipe_stresses`): bending
  ``M D_o / (2 I)`` (Kirk et al. 1979 eq 33), axial ``T_wall / A_s`` (eq 44 with the wall
  tension), Lame hoop and radial stress, von Mises.

Where a node joins two different sections, the bending and von Mises stresses are the larger
of their values at the end of the section above and at the start of the section below (an
envelope); the axial, hoop and radial stresses and the wall tension belong to the section
below, as in the ``properties`` table.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from riser_cli.model.diagnostics import Diagnostic
from riser_cli.physics.properties import DiscreteRiser, circle_area, wall_tension
from riser_cli.physics.stress import PipeStresses, pipe_stresses

#: Inclination beyond which small-angle beam theory is doubtful [rad] (about 10 deg).
SMALL_ANGLE_LIMIT = math.radians(10.0)


@dataclass(frozen=True)
class SupportReaction:
    """The force and moment a lateral support (``riser.supports``) puts on the riser.

    Attributes
    ----------
    name : str
        The support's name.
    arc_length : float
        Where it acts [m].
    force : ndarray (2,)
        Reaction on the riser in x and y [N] (against the displacement: ``-k (|v| - gap) e``).
    moment : ndarray (2,)
        Reaction moment about the x- and y-plane rotations [N*m] (``-k_r theta``).
    displacement : float
        Lateral displacement magnitude at the support [m].
    in_contact : bool
        The displacement exceeds the gap (always True for a support without gap and any
        displacement).
    """

    name: str
    arc_length: float
    force: np.ndarray
    moment: np.ndarray
    displacement: float
    in_contact: bool

    @property
    def force_magnitude(self) -> float:
        """Resultant lateral reaction [N]."""
        return float(np.hypot(self.force[0], self.force[1]))

    @property
    def moment_magnitude(self) -> float:
        """Resultant reaction moment [N*m]."""
        return float(np.hypot(self.moment[0], self.moment[1]))


@dataclass(frozen=True)
class StaticResult:
    """Static state of the riser at its stations (mesh nodes), in both horizontal planes.

    Per-station arrays have shape (n_nodes,); per-plane arrays (n_nodes, 2) hold the x and y
    components. SI units.

    Attributes
    ----------
    method : str
        ``fe`` or ``kirk``.
    label : str
        Human description of the method and its settings.
    line : DiscreteRiser
        The discretised riser (mesh, properties, tension, pressures).
    displacement : ndarray (n_nodes, 2)
        Horizontal displacement v_x, v_y [m] (the top carries the vessel offset).
    slope : ndarray (n_nodes, 2)
        dv/ds in x and y [-].
    bending_moment : ndarray (n_nodes, 2)
        EI v'' in x and y [N*m] (signed).
    shear_force : ndarray (n_nodes, 2)
        EI v''' in x and y [N] (signed; Kirk et al. 1979 eq 34).
    stresses : PipeStresses
        Bending, axial, hoop, radial and von Mises stress at the outer fibre [Pa].
    wall_tension : ndarray
        True wall tension [N].
    dofs : ndarray (2 n_nodes, 2)
        The beam-model DOF vector (v_i, theta_i per node) of each plane: the mean state other
        solvers start from.
    iterations : int
        Newton iterations of the nonlinear flex-joint solution (0 when every joint is linear).
    supports : tuple of SupportReaction
        The reactions of ``riser.supports`` (``fe``; empty for a riser without supports).
    nonlinear_joints : tuple of str
        Ends (``top``, ``bottom``) with a ``moment_angle`` law.
    warnings : tuple of Diagnostic
    """

    method: str
    label: str
    line: DiscreteRiser
    displacement: np.ndarray
    slope: np.ndarray
    bending_moment: np.ndarray
    shear_force: np.ndarray
    stresses: PipeStresses
    wall_tension: np.ndarray
    dofs: np.ndarray
    iterations: int = 0
    nonlinear_joints: tuple[str, ...] = ()
    warnings: tuple[Diagnostic, ...] = ()
    supports: tuple[SupportReaction, ...] = ()

    @property
    def arc_length(self) -> np.ndarray:
        """Arc length of the stations [m]."""
        return self.line.mesh.nodes

    @property
    def elevation(self) -> np.ndarray:
        """Elevation of the stations (vertical riser) [m]."""
        return self.line.elevation

    @property
    def effective_tension(self) -> np.ndarray:
        """Effective tension [N] (unchanged by the small deflection)."""
        return self.line.effective_tension

    @property
    def displacement_magnitude(self) -> np.ndarray:
        """Horizontal displacement sqrt(v_x^2 + v_y^2) [m]."""
        return np.hypot(self.displacement[:, 0], self.displacement[:, 1])

    @property
    def angle(self) -> np.ndarray:
        """Inclination from the vertical [rad] (a magnitude)."""
        return np.arctan(np.hypot(self.slope[:, 0], self.slope[:, 1]))

    @property
    def moment_magnitude(self) -> np.ndarray:
        """Resultant bending moment [N*m]."""
        return np.hypot(self.bending_moment[:, 0], self.bending_moment[:, 1])

    @property
    def shear_magnitude(self) -> np.ndarray:
        """Resultant shear force [N]."""
        return np.hypot(self.shear_force[:, 0], self.shear_force[:, 1])

    @property
    def set_down(self) -> float:
        """Vertical shortening of the leaning riser, integral of (1 - cos angle) ds [m].

        The small-angle theory keeps the stations on the vertical; this is the stroke the
        tensioner (or, for a free bottom, the rise of the bottom end) takes up as the riser
        leans, to second order in the angle.
        """
        gap = 1.0 - np.cos(self.angle)
        return float(np.sum(0.5 * (gap[1:] + gap[:-1]) * np.diff(self.arc_length)))

    @property
    def top_angle(self) -> float:
        """Inclination at the top connection (across the flex joint) [rad]."""
        return float(self.angle[0])

    @property
    def bottom_angle(self) -> float:
        """Inclination at the bottom connection (across the flex joint) [rad]."""
        return float(self.angle[-1])

    @property
    def max_bending_stress_index(self) -> int:
        """Station of the largest bending stress."""
        return int(np.argmax(self.stresses.bending))

    @property
    def max_bending_stress(self) -> float:
        """Largest bending stress along the riser [Pa]."""
        return float(self.stresses.bending[self.max_bending_stress_index])

    @property
    def max_bending_stress_arc_length(self) -> float:
        """Arc length of the largest bending stress [m]."""
        return float(self.arc_length[self.max_bending_stress_index])


def _side_stresses(line: DiscreteRiser, moment: np.ndarray, element: np.ndarray):
    """Wall tension and stresses at the nodes with the properties of ``element`` (per node)."""
    # the local tube at the node (a taper's, not its element's mean)
    d_o, d_i, area, inertia = line.node_tube(element)
    p_i, p_o = line.internal_pressure, line.external_pressure
    wall = wall_tension(line.effective_tension, p_i, p_o, circle_area(d_i), circle_area(d_o))
    stresses = pipe_stresses(wall, moment, p_i, p_o, d_o, d_i, area, inertia)
    return wall, stresses


def station_result(
    method: str,
    label: str,
    line: DiscreteRiser,
    displacement: np.ndarray,
    slope: np.ndarray,
    bending_moment: np.ndarray,
    shear_force: np.ndarray,
    iterations: int = 0,
    nonlinear_joints: tuple[str, ...] = (),
    warnings: tuple[Diagnostic, ...] = (),
    supports: tuple[SupportReaction, ...] = (),
) -> StaticResult:
    """Stresses and resultants of a static solution given per node and plane (module docstring).

    Parameters
    ----------
    displacement, slope, bending_moment, shear_force : ndarray (n_nodes, 2)
        v [m], dv/ds [-], EI v'' [N*m] and EI v''' [N] in the x and y planes.
    """
    n_nodes = line.mesh.nodes.size
    n_el = line.mesh.n_elements
    below = np.minimum(np.arange(n_nodes), n_el - 1)
    above = np.maximum(np.arange(n_nodes) - 1, 0)
    moment = np.hypot(bending_moment[:, 0], bending_moment[:, 1])
    wall, s_below = _side_stresses(line, moment, below)
    _, s_above = _side_stresses(line, moment, above)
    stresses = PipeStresses(
        bending=np.maximum(s_below.bending, s_above.bending),
        axial=s_below.axial,
        hoop=s_below.hoop,
        radial=s_below.radial,
        von_mises=np.maximum(s_below.von_mises, s_above.von_mises),
        hoop_inner=s_below.hoop_inner,
        radial_inner=s_below.radial_inner,
        von_mises_outer=np.maximum(s_below.von_mises_outer, s_above.von_mises_outer),
        von_mises_inner=np.maximum(s_below.von_mises_inner, s_above.von_mises_inner),
    )
    dofs = np.empty((2 * n_nodes, 2))
    dofs[0::2] = displacement
    dofs[1::2] = slope
    result = StaticResult(
        method=method,
        label=label,
        line=line,
        displacement=displacement,
        slope=slope,
        bending_moment=bending_moment,
        shear_force=shear_force,
        stresses=stresses,
        wall_tension=wall,
        dofs=dofs,
        iterations=iterations,
        nonlinear_joints=tuple(nonlinear_joints),
        warnings=tuple(warnings),
        supports=tuple(supports),
    )
    return _with_angle_warning(result)


def _with_angle_warning(result: StaticResult) -> StaticResult:
    angle = result.angle
    index = int(np.argmax(angle))
    if angle[index] <= SMALL_ANGLE_LIMIT:
        return result
    warning = Diagnostic(
        "static-large-angle",
        f"the {result.method} static solution inclines the riser by up to "
        f"{math.degrees(angle[index]):.1f} deg (at s = {result.arc_length[index]:.1f} m), "
        f"more than {math.degrees(SMALL_ANGLE_LIMIT):.0f} deg from the vertical",
        "This warning appears because the static analysis uses small-angle beam theory "
        "(vertical stations, tension unchanged by the deflection), which loses accuracy beyond "
        "about 10 deg; check the answer with the large-deflection lumped-mass analysis "
        "(analyses.lumped_mass, a later issue).",
        source="static",
    )
    return replace(result, warnings=result.warnings + (warning,))


def geometry_warnings(case) -> tuple[Diagnostic, ...]:
    """Doubts about the near-vertical assumption from the end positions, when both are given.

    The beam model puts the stations on the vertical through the top; end positions whose
    chord leans more than :data:`SMALL_ANGLE_LIMIT`, or sections more than 1 % longer than the
    chord (a slack, catenary-like line), are outside its range.
    """
    top, bottom = case.riser.top.position, case.riser.bottom.position
    if top is None or bottom is None:
        return ()
    dx, dy, dz = (t - b for t, b in zip(top, bottom, strict=True))
    chord = math.sqrt(dx * dx + dy * dy + dz * dz)
    lean = math.atan2(math.hypot(dx, dy), dz)
    slack = case.riser.length / chord - 1.0 if chord > 0 else math.inf
    if lean <= SMALL_ANGLE_LIMIT and slack <= 0.01:
        return ()
    return (
        Diagnostic(
            "static-not-near-vertical",
            f"the end positions give a chord leaning {math.degrees(lean):.1f} deg from the "
            f"vertical with the sections {100 * slack:.1f} % longer than the chord",
            "This warning appears because the static beam model assumes a near-vertical, taut "
            "riser (stations on the vertical through the top; the end positions are not used); "
            "use the lumped-mass analysis (analyses.lumped_mass, a later issue) for such lines.",
            source="static",
        ),
    )
