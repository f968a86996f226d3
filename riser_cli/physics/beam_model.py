"""The riser as a chain of Hermite beam-column elements in one horizontal plane.

Shared by the natural-frequency, static, frequency-domain and time-domain analyses: it turns
a :class:`~riser_cli.physics.properties.DiscreteRiser` and the end connections into the global
stiffness K = K_bending + K_geometric(T) + K_springs, the mass M (consistent, plus the bottom
lumped mass) and the list of constrained DOFs. DOFs: node i carries the horizontal
displacement v (index 2i) [m] and the slope theta = dv/ds (index 2i + 1) [rad]; s runs down
from the top, so theta is the inclination from the vertical for small angles.

End connections (Kirk et al. 1979 use ball joints at both ends):

- ``pinned``: v prescribed, theta free (no moment);
- ``fixed``: v and theta prescribed (theta = 0);
- ``flex_joint``: v prescribed, rotational spring k_r on theta (moment = k_r theta);
- ``free`` (bottom only): nothing prescribed; the bottom lumped mass (with its added mass) sits
  on the end node.

Lateral supports (``riser.supports``: keel joint, guide frames, centralisers) are linear springs
at their node (the mesh puts one there, :func:`riser_cli.physics.mesh.breakpoints`): the
lateral stiffness on v, the rotational stiffness on theta, the same in both planes. A contact
gap is taken closed here (a linear spring: natural frequencies, frequency domain, the time
domain's linear model); the static fe leaves gapped supports out of this matrix and solves
their contact itself (:mod:`riser_cli.solvers.static.fe`).
"""

from __future__ import annotations

import threading
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.environment import Environment
from riser_cli.model.riser import EndConnection, Riser
from riser_cli.numerics import beam
from riser_cli.physics.properties import DiscreteRiser, bottom_mass_dynamic


@dataclass(frozen=True)
class BeamSystem:
    """Assembled matrices of the riser in one plane (all DOFs, constraints listed apart).

    Attributes
    ----------
    line : DiscreteRiser
        The discretised riser the matrices come from.
    stiffness : scipy.sparse.csc_matrix
        K = K_bending + K_geometric + flex-joint and support springs [N/m, N, N*m/rad].
    bending_stiffness, geometric_stiffness : scipy.sparse.csc_matrix
        The two parts of K without springs.
    mass : scipy.sparse.csc_matrix
        Consistent mass plus the bottom lumped mass [kg].
    constrained : ndarray of int
        Prescribed DOFs (end displacements, fixed-end rotations).
    free : ndarray of int
        The other DOFs.
    top_displacement_dof, bottom_displacement_dof : int
        DOF of v at s = 0 and s = L.
    top_rotation_dof, bottom_rotation_dof : int
        DOF of theta at s = 0 and s = L.
    """

    line: DiscreteRiser
    stiffness: sp.csc_matrix
    bending_stiffness: sp.csc_matrix
    geometric_stiffness: sp.csc_matrix
    mass: sp.csc_matrix
    constrained: np.ndarray
    free: np.ndarray
    top_displacement_dof: int
    top_rotation_dof: int
    bottom_displacement_dof: int
    bottom_rotation_dof: int

    @property
    def n_dofs(self) -> int:
        """Number of DOFs (2 per node)."""
        return self.stiffness.shape[0]

    def element_values(self, u: np.ndarray) -> np.ndarray:
        """Gather a global DOF vector (n_dofs[, k]) into element DOF values (n_el, 4[, k])."""
        return u[beam.element_dofs(self.line.mesh.n_elements)]


def _end_constraints(end: EndConnection, v_dof: int, theta_dof: int) -> list[int]:
    if end.connection == "free":
        return []
    if end.connection == "fixed":
        return [v_dof, theta_dof]
    return [v_dof]


def support_nodes(riser: Riser, line: DiscreteRiser) -> np.ndarray:
    """Node index of each of ``riser.supports`` on the mesh of ``line`` (the nearest node;
    the mesh has one at each support)."""
    nodes = line.mesh.nodes
    at = np.array([x.arc_length for x in riser.supports], dtype=float)
    return np.abs(nodes[None, :] - at[:, None]).argmin(axis=1) if at.size else at.astype(int)


def support_warnings(
    riser: Riser, source: str, spatial: str = "finite_element"
) -> list[Diagnostic]:
    """Diagnostics of the supports a linear analysis cannot take as given: a contact gap
    taken closed (a linear spring), and a rotational stiffness the finite-difference chain
    (no rotation DOFs) leaves out."""
    out = []
    gapped = [x.name for x in riser.supports if x.gap > 0.0]
    if gapped:
        out.append(
            Diagnostic(
                "support-gap-closed",
                f"the {source} analysis takes the contact gap of {', '.join(gapped)} closed "
                "(a linear spring from zero displacement)",
                "This warning appears because the analysis is linear about its mean state; "
                "the static fe solves the contact (a gap that stays open there means the "
                "support carries nothing in the mean state, but this analysis still feels "
                "its stiffness).",
                source,
            )
        )
    rotational = [x.name for x in riser.supports if x.rotational_stiffness > 0.0]
    if rotational and spatial == "finite_difference":
        out.append(
            Diagnostic(
                "support-rotation-left-out",
                f"the finite_difference spatial model leaves out the rotational stiffness of "
                f"{', '.join(rotational)} (it has no rotation DOFs); their lateral stiffness "
                "is in",
                "This warning appears because the finite-difference chain carries only "
                "displacements; use spatial: finite_element for rotational supports.",
                source,
            )
        )
    return out


def build_beam_system(
    riser: Riser,
    environment: Environment,
    line: DiscreteRiser,
    node_tension: np.ndarray | None = None,
) -> BeamSystem:
    """Assemble the plane beam-column model of the riser.

    Parameters
    ----------
    riser : Riser
        End connections and bottom mass.
    environment : Environment
        Water density (added mass of the bottom mass) [kg/m^3].
    line : DiscreteRiser
        Mesh and per-element properties.
    node_tension : ndarray, optional
        Effective tension at the nodes [N]; default the static ``line.effective_tension``
        (a sweep or a time-varying tension passes its own).
    """
    mesh = line.mesh
    tension = line.effective_tension if node_tension is None else np.asarray(node_tension)
    kb_e, kg_e, me_e = beam.element_matrices(
        mesh.element_lengths, line.bending_stiffness, line.dynamic_mass, tension[:-1], tension[1:]
    )
    kb = beam.assemble_sparse(kb_e)
    kg = beam.assemble_sparse(kg_e)
    m = beam.assemble_sparse(me_e).tolil()
    n_dofs = kb.shape[0]
    top_v, top_t = 0, 1
    bottom_v, bottom_t = n_dofs - 2, n_dofs - 1
    springs = sp.lil_matrix((n_dofs, n_dofs))
    for end, t_dof in ((riser.top, top_t), (riser.bottom, bottom_t)):
        if end.connection == "flex_joint":
            springs[t_dof, t_dof] = end.rotational_stiffness
    for support, node in zip(riser.supports, support_nodes(riser, line), strict=True):
        springs[2 * node, 2 * node] += support.lateral_stiffness
        springs[2 * node + 1, 2 * node + 1] += support.rotational_stiffness
    m[bottom_v, bottom_v] += bottom_mass_dynamic(riser, environment)
    constrained = np.array(
        sorted(
            set(
                _end_constraints(riser.top, top_v, top_t)
                + _end_constraints(riser.bottom, bottom_v, bottom_t)
            )
        ),
        dtype=int,
    )
    free = np.setdiff1d(np.arange(n_dofs), constrained)
    return BeamSystem(
        line=line,
        stiffness=(kb + kg + springs.tocsc()).tocsc(),
        bending_stiffness=kb,
        geometric_stiffness=kg,
        mass=m.tocsc(),
        constrained=constrained,
        free=free,
        top_displacement_dof=top_v,
        top_rotation_dof=top_t,
        bottom_displacement_dof=bottom_v,
        bottom_rotation_dof=bottom_t,
    )


def distributed_load_vector(system: BeamSystem, load_nodes: np.ndarray) -> np.ndarray:
    """Consistent global load vector of a load per length given at the nodes [N/m].

    ``load_nodes`` has shape (n_nodes[, k]) and varies linearly within each element.
    """
    lengths = system.line.mesh.element_lengths
    fe = beam.element_load(lengths, load_nodes[:-1], load_nodes[1:])
    return beam.assemble_vector(fe)


def solve_static(
    system: BeamSystem, load: np.ndarray, prescribed: dict[int, float | np.ndarray] | None = None
) -> np.ndarray:
    """Solve K u = F with prescribed DOF values (constrained DOFs not listed are zero).

    Parameters
    ----------
    load : ndarray, shape (n_dofs[, k])
        Global load vector [N, N*m].
    prescribed : dict, optional
        DOF -> value (e.g. the top offset on ``top_displacement_dof``), or one value per load
        column.

    Returns
    -------
    ndarray, shape (n_dofs[, k])
        Displacements and rotations.
    """
    u = np.zeros(load.shape, dtype=np.result_type(load.dtype, float))
    for dof, value in (prescribed or {}).items():
        u[dof] = value
    c, f = system.constrained, system.free
    coupling, factor = _factorised(system)
    rhs = load[f] - coupling @ u[c]
    u[f] = factor.solve(rhs)
    return u


#: LU factors of the free-DOF stiffness of the last systems solved (a system solved again, as
#: the samples of a Monte Carlo batch do, reuses them); each entry keeps its system alive, so
#: the id is never reused while the entry exists.
_FACTORS: dict = {}
_FACTORS_SIZE = 4
_FACTORS_LOCK = threading.Lock()


def _factorised(system: BeamSystem):
    """``(K_fc, splu(K_ff))`` of ``system``, memoised on the system object."""
    with _FACTORS_LOCK:
        hit = _FACTORS.get(id(system))
    if hit is not None and hit[0] is system:
        return hit[1], hit[2]
    k = system.stiffness
    c, f = system.constrained, system.free
    coupling = k[f][:, c]
    factor = splu(k[f][:, f].tocsc())
    with _FACTORS_LOCK:
        if len(_FACTORS) >= _FACTORS_SIZE:
            _FACTORS.pop(next(iter(_FACTORS)))
        _FACTORS[id(system)] = (system, coupling, factor)
    return coupling, factor


def stress_resultants(system: BeamSystem, u: np.ndarray) -> dict[str, np.ndarray]:
    """Nodal displacement, slope, curvature, moment [N*m] and shear [N] of a solution ``u``.

    Interior nodes average the two adjacent elements (curvature jumps where EI does); end nodes
    take their element's value. The moment converges as h^2 only; for moments and shears at
    the nodes prefer :func:`end_force_resultants`.
    """
    line = system.line
    ends = beam.section_results(
        line.mesh.element_lengths, line.bending_stiffness, system.element_values(u)
    )
    return {key: beam.nodal_average(value) for key, value in ends.items()}


def end_force_resultants(
    system: BeamSystem,
    u: np.ndarray,
    element_rhs: np.ndarray | None = None,
    element_stiffness: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Nodal bending moment EI d2v/ds2 [N*m] and shear EI d3v/ds3 [N] from element end forces.

    Each element's end forces ``r_e = K_e q_e - f_e`` (its own equilibrium) give the moment
    and shear at its nodes far more accurately than differentiated shape functions (for the
    tensioned beam under uniform load 3e-7 against 2e-3 at 200 elements): the moment is
    ``-r_e[1]`` at an element's first node and ``r_e[3]`` at its last; ``EI d3v/ds3 - T dv/ds``
    is ``r_e[0]`` at its first node, so the shear adds ``T dv/ds``.

    Parameters
    ----------
    u : ndarray, shape (n_dofs[, k])
        Solution (k planes or cases; complex for harmonic responses).
    element_rhs : ndarray, shape (n_el, 4[, k]), optional
        What balances ``K_e q_e`` in each element: consistent loads minus inertia and damping
        forces (static: the loads; harmonic: ``f_e + w^2 M_e q_e``). Default none.
    element_stiffness : ndarray, shape (n_el, 4, 4), optional
        K_b + K_g per element; default from the system's line and static tension.
    """
    line = system.line
    mesh = line.mesh
    tension = line.effective_tension
    if element_stiffness is None:
        kb, kg, _ = beam.element_matrices(
            mesh.element_lengths,
            line.bending_stiffness,
            line.dynamic_mass,
            tension[:-1],
            tension[1:],
        )
        element_stiffness = kb + kg
    q = system.element_values(u)
    r = np.einsum("eij,ej...->ei...", element_stiffness, q)
    if element_rhs is not None:
        r = r - element_rhs
    shape = (mesh.nodes.size,) + u.shape[1:]
    moment = np.empty(shape, dtype=r.dtype)
    h = np.empty(shape, dtype=r.dtype)  # EI v''' - T v'
    moment[:-1] = -r[:, 1]
    moment[-1] = r[-1, 3]
    h[:-1] = r[:, 0]
    h[-1] = -r[-1, 2]
    slope = u[1::2]
    t = tension.reshape((-1,) + (1,) * (u.ndim - 1))
    return moment, h + t * slope
