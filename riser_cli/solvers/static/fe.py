"""Static ``fe`` method: the variable-tension beam-column in finite elements, x and y planes.

Static equilibrium (Kirk et al. 1979 eq 35, written for any tension profile)::

    (EI v'')'' - (T v')' = f(s),        T(s) = effective tension,

in each horizontal plane, with the current drag f of :mod:`.loads` and the vessel's mean
offset as the prescribed displacement of the top connection. The equation is solved with the
Hermite beam-column elements of :mod:`riser_cli.physics.beam_model` (the same model as the
natural-frequency analysis): K u = F with K = K_bending + K_geometric(T) + flex-joint springs,
one sparse factorisation for both planes. Because the tension falls with depth, a straight
inclined riser is not in equilibrium: the offset alone bends a heavy riser (the ``g mu_s dv/dx``
term of eq 35); only at constant tension is it a rigid rotation.

End connections: pinned (v prescribed), fixed (v and theta prescribed, theta = 0: the vessel
and the wellhead are taken vertical), flex joint (linear rotational spring k_r, or the
nonlinear ``moment_angle`` law), free bottom (nothing prescribed; the hanging riser swings
with the current, its bottom mass acting through the effective tension).

Nonlinear flex joint. The joint is axisymmetric: its moment vector is ``m(r) e`` with r the
resultant angle across the joint and e its direction, m(r) interpolated linearly in the table
(through (0, 0), extrapolated with the last slope). The rest of the riser is linear, so the
joint angles theta (x and y at each table joint) are found on the condensed problem

    S (theta - theta_0) + M(theta) = 0,     S = C^-1,  C_jk = e_j^T K_0^-1 e_k,

where K_0 is the stiffness without the table springs and theta_0 the joint angles of the
linear problem without them. With a non-decreasing m(r) the condensed problem minimises the
convex energy ``1/2 (theta - theta_0)^T S (theta - theta_0) + sum_j Phi(r_j)``, Phi = integral
of m; Newton's method on it with a backtracking line search converges from any start (a
linear table converges in one step). The iteration count is reported.

Lateral supports (``riser.supports``). A support without gap is a linear spring in K (lateral
and rotational, :mod:`riser_cli.physics.beam_model`). A support with a contact gap g is a
unilateral, axisymmetric spring: force ``f(r) e`` with r the lateral displacement magnitude at
its node, ``f = k max(0, r - g)``. That is a piecewise-linear law of the same kind as the
nonlinear flex joint's (through (0, 0), zero up to g, slope k beyond), on the displacement DOF
instead of the rotation: the gapped supports join the nonlinear joints in the condensed
problem above (unit forces instead of unit moments), whose convex energy
``1/2 k max(0, r - g)^2`` Newton's method minimises. The reactions ``-f e`` (and ``-k_r theta``)
are reported per support (:class:`~riser_cli.solvers.static.result.SupportReaction`).

Nodal moments and shears come from element end forces ``r_e = (K_b + K_g)_e q_e - f_e`` (the
equilibrium of each element, continuous and more accurate at the nodes than differentiated
shape functions): ``M = EI v'' = -r_e[1]`` at an element's first node and ``r_e[3]`` at its
last; ``EI v''' - T v' = r_e[0]`` at its first node, so the shear EI v''' adds T v'.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from riser_cli.model.analyses import StaticSettings
from riser_cli.model.case import Case
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.riser import EndConnection
from riser_cli.numerics import beam
from riser_cli.physics.beam_model import (
    build_beam_system,
    end_force_resultants,
    solve_static,
    support_nodes,
)
from riser_cli.physics.properties import DiscreteRiser
from riser_cli.solvers.static.loads import current_element_loads, top_offset
from riser_cli.solvers.static.result import StaticResult, SupportReaction, station_result


@dataclass(frozen=True)
class MomentAngleLaw:
    """Piecewise-linear flex-joint law m(r) through (0, 0), extrapolated with the last slope.

    Attributes
    ----------
    angles : ndarray
        Breakpoints r_k [rad], increasing, starting at 0.
    moments : ndarray
        m(r_k) [N*m].
    """

    angles: np.ndarray
    moments: np.ndarray

    @classmethod
    def from_table(cls, table) -> MomentAngleLaw:
        """Law of a ``moment_angle`` table ((angle [rad], moment [N*m]) rows)."""
        angles = np.array([row[0] for row in table], dtype=float)
        moments = np.array([row[1] for row in table], dtype=float)
        if angles[0] > 0.0:
            angles = np.concatenate(([0.0], angles))
            moments = np.concatenate(([0.0], moments))
        return cls(angles, moments)

    @property
    def slopes(self) -> np.ndarray:
        """Stiffness of each segment [N*m/rad]."""
        return np.diff(self.moments) / np.diff(self.angles)

    def _segment(self, r: float) -> int:
        return int(
            np.clip(np.searchsorted(self.angles, r, side="right") - 1, 0, self.angles.size - 2)
        )

    def moment(self, r: float) -> float:
        """m(r) [N*m]."""
        k = self._segment(r)
        return float(self.moments[k] + self.slopes[k] * (r - self.angles[k]))

    def stiffness(self, r: float) -> float:
        """dm/dr [N*m/rad] (the slope of the segment holding r)."""
        return float(self.slopes[self._segment(r)])

    def energy(self, r: float) -> float:
        """Phi(r) = integral of m from 0 to r [N*m*rad] (exact for the linear segments)."""
        k = self._segment(r)
        a, m = self.angles, self.moments
        full = float(np.sum(0.5 * (m[1 : k + 1] + m[:k]) * np.diff(a[: k + 1])))
        return full + 0.5 * (m[k] + self.moment(r)) * (r - a[k])

    @property
    def last_angle(self) -> float:
        """Largest angle of the table [rad]."""
        return float(self.angles[-1])


def _vector_moment(law: MomentAngleLaw, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Moment vector m(r) e and its Jacobian d(m e)/d theta of a 2-vector angle theta."""
    r = float(np.hypot(theta[0], theta[1]))
    k = law.stiffness(r)
    if r < 1e-300:
        return np.zeros(2), k * np.eye(2)
    e = theta / r
    m = law.moment(r)
    outer = np.outer(e, e)
    return m * e, k * outer + (m / r) * (np.eye(2) - outer)


def _solve_joints(laws, theta0, flexibility, tolerance, max_iterations):
    """Newton with line search on the condensed joint problem (module docstring).

    Parameters
    ----------
    laws : list of MomentAngleLaw
        One per table joint.
    theta0 : ndarray (n_j, 2)
        Joint angles without the table springs [rad].
    flexibility : ndarray (n_j, n_j)
        C_jk: angle at joint j per unit moment at joint k [rad/(N*m)] (same in x and y).

    Returns
    -------
    theta : ndarray (n_j, 2)
    iterations : int
    converged : bool
    """
    n_j = len(laws)
    stiffness = np.linalg.inv(flexibility)
    s_full = np.kron(stiffness, np.eye(2))  # unknowns ordered (joint, plane)
    x0 = theta0.ravel()

    def energy(x):
        d = x - x0
        phi = sum(law.energy(float(np.hypot(*x[2 * j : 2 * j + 2]))) for j, law in enumerate(laws))
        return 0.5 * d @ s_full @ d + phi

    def gradient_and_hessian(x):
        g = s_full @ (x - x0)
        h = s_full.copy()
        for j, law in enumerate(laws):
            m, dm = _vector_moment(law, x[2 * j : 2 * j + 2])
            g[2 * j : 2 * j + 2] += m
            h[2 * j : 2 * j + 2, 2 * j : 2 * j + 2] += dm
        return g, h

    x = x0.copy()
    scale = max(float(np.max(np.abs(x0))), 1e-12)
    for iteration in range(max_iterations + 1):
        g, h = gradient_and_hessian(x)
        step = -np.linalg.solve(h, g)
        if np.max(np.abs(step)) <= tolerance * max(scale, float(np.max(np.abs(x)))):
            # converged: ``iteration`` updates were needed (this last step is below tolerance)
            return (x + step).reshape(n_j, 2), iteration, True
        if iteration == max_iterations:
            break
        e_now, t = energy(x), 1.0
        # backtracking (Armijo) keeps the convex energy decreasing across the kinks of m(r)
        while energy(x + t * step) > e_now + 1e-4 * t * (g @ step) and t > 1e-12:
            t *= 0.5
        x = x + t * step
    return x.reshape(n_j, 2), max_iterations, False


def _without_table_springs(end: EndConnection) -> EndConnection:
    if end.connection == "flex_joint" and end.moment_angle:
        return replace(end, rotational_stiffness=0.0)
    return end


def solve_fe(
    case: Case, line: DiscreteRiser, settings: StaticSettings, system=None
) -> StaticResult:
    """Static state by finite elements on the mesh of ``line`` (module docstring).

    Parameters
    ----------
    case : Case
        Riser, environment (current), vessel (offset).
    line : DiscreteRiser
        The riser discretised on the mesh to solve on.
    settings : StaticSettings
        Flex-joint iteration tolerance and limit.
    system : BeamSystem, optional
        The beam system of ``line`` at its own tension, when the caller has it (a riser without
        ``moment_angle`` tables only: the tables' springs are not in it); default assembled here.
    """
    riser = case.riser
    base = replace(
        riser,
        top=_without_table_springs(riser.top),
        bottom=_without_table_springs(riser.bottom),
        supports=tuple(x for x in riser.supports if x.gap <= 0.0),
    )
    if system is None or base != riser or system.line is not line:
        system = build_beam_system(base, case.environment, line)
    element_loads = current_element_loads(case, line)
    load = beam.assemble_vector(element_loads)
    offset = top_offset(case)
    warnings: list[Diagnostic] = []

    joints = []  # (name, rotation dof, law) of the nonlinear flex joints
    for name, end, dof in (
        ("top", riser.top, system.top_rotation_dof),
        ("bottom", riser.bottom, system.bottom_rotation_dof),
    ):
        if end.connection == "flex_joint" and end.moment_angle:
            joints.append((name, dof, MomentAngleLaw.from_table(end.moment_angle)))
            if end.rotational_stiffness > 0.0:
                warnings.append(
                    Diagnostic(
                        "flex-joint-table-governs",
                        f"riser.{name} has both rotational_stiffness and moment_angle; the "
                        "static analysis uses the moment_angle table",
                        "This warning appears because the nonlinear law replaces the linear "
                        "stiffness; remove one of the two to make the intent clear.",
                        source="static",
                    )
                )

    n_flex = len(joints)
    nodes = support_nodes(riser, line)
    for support, node in zip(riser.supports, nodes, strict=True):
        # (a support at an end whose displacement is prescribed has nothing to solve)
        if support.gap > 0.0 and 2 * int(node) not in system.constrained:
            g, k = support.gap, support.lateral_stiffness
            contact = MomentAngleLaw(np.array([0.0, g, 2.0 * g]), np.array([0.0, 0.0, k * g]))
            joints.append((support.name, 2 * int(node), contact))

    # one factorisation: the two planes, then a unit moment (force) at each nonlinear joint
    n_j = len(joints)
    rhs = np.zeros((system.n_dofs, 2 + n_j))
    rhs[:, :2] = load
    for j, (_, dof, _) in enumerate(joints):
        rhs[dof, 2 + j] = 1.0
    top_value = np.concatenate((offset, np.zeros(n_j)))
    solution = solve_static(system, rhs, {system.top_displacement_dof: top_value})
    u = solution[:, :2].copy()
    iterations = 0
    if joints:
        dofs = [dof for _, dof, _ in joints]
        influence = solution[:, 2:]  # displacement per unit joint moment
        flexibility = influence[dofs, :]
        theta0 = u[dofs, :]
        laws = [law for _, _, law in joints]
        theta, iterations, converged = _solve_joints(
            laws, theta0, flexibility, settings.tolerance, settings.max_iterations
        )
        spring = np.array([_vector_moment(law, theta[j])[0] for j, law in enumerate(laws)])
        u = u - influence @ spring  # the joints push back with -m(r) e
        for j, (name, _, law) in enumerate(joints[:n_flex]):
            r = float(np.hypot(*theta[j]))
            if r > law.last_angle:
                warnings.append(
                    Diagnostic(
                        "flex-joint-table-extrapolated",
                        f"the {name} flex-joint angle {math.degrees(r):.3f} deg exceeds the last "
                        f"moment_angle row ({math.degrees(law.last_angle):.3f} deg)",
                        "This warning appears because the moment beyond the table is "
                        "extrapolated with the last slope; extend the table to cover the angle.",
                        source="static",
                    )
                )
        if not converged:
            warnings.append(
                Diagnostic(
                    "flex-joint-not-converged",
                    f"the nonlinear flex-joint (or support contact) iteration did not converge "
                    f"in {iterations} iterations",
                    "This warning appears because the Newton iteration on the moment_angle law "
                    "stopped at max_iterations; raise analyses.static.max_iterations or check "
                    "the table for very steep segments.",
                    source="static",
                )
            )

    moment, shear = _nodal_forces(system, line, u, element_loads)
    reactions = []
    for support, node in zip(riser.supports, nodes, strict=True):
        v, slope = u[2 * node], u[2 * node + 1]
        r = float(np.hypot(v[0], v[1]))
        stretch = max(0.0, r - support.gap)
        force = -support.lateral_stiffness * stretch * v / r if r > 0.0 else np.zeros(2)
        reactions.append(
            SupportReaction(
                name=support.name,
                arc_length=support.arc_length,
                force=force,
                moment=-support.rotational_stiffness * slope,
                displacement=r,
                in_contact=bool(stretch > 0.0) or support.gap <= 0.0,
            )
        )
    label = "finite elements, " + f"{line.mesh.n_elements} elements"
    return station_result(
        "fe",
        label,
        line,
        displacement=u[0::2],
        slope=u[1::2],
        bending_moment=moment,
        shear_force=shear,
        iterations=iterations,
        nonlinear_joints=tuple(name for name, _, _ in joints[:n_flex]),
        warnings=tuple(warnings),
        supports=tuple(reactions),
    )


def _nodal_forces(system, line: DiscreteRiser, u: np.ndarray, element_loads: np.ndarray):
    """Nodal bending moment and shear from the element end forces (module docstring)."""
    return end_force_resultants(system, u, element_loads)
