"""Static ``kirk`` method: rigid body plus sine series, Galerkin (Kirk et al. 1979 eqs 38-44).

The deflection in each horizontal plane is taken as (eq 38)::

    v(x) = g(x) v_0 + sum_{n=1..N} A_n sin(n pi x / L),      g(x) = 1 - x / L,

x the arc length from the top, L the riser length, v_0 the vessel's mean offset (its x or y
component). The rigid-body term meets the offset at the top and zero displacement at the
bottom; every sine term has zero displacement and zero moment at both ends, so the method
applies to a riser pinned (ball-jointed) at both ends, as in the paper.

Substituting into the static equation (eq 35), ``EI v'''' - (T v')' = f`` with ``-T' = w``
the effective weight per length, multiplying by sin(m pi x / L) and integrating over the
length gives N linear equations ``sum_n K_mn A_n = C_m`` (eqs 39-42) with

- bending: ``int EI phi_m'' phi_n'' dx`` (``EI (m pi/L)^4 L/2`` on the diagonal for a uniform
  riser);
- tension: ``int T (n pi/L)^2 phi_m phi_n dx``; for ``T = T_0 - w x`` its diagonal is
  ``T_0 (m pi/L)^2 L/2 - w (m pi/2)^2`` and its off-diagonal part is ``-w (n pi/L)^2 E(m, n)``,
  which the paper omits (eq 39: "omitting the term in E(m, n)"); ``kirk_e_terms`` keeps it;
- weight: ``int w phi_m phi_n' dx = w (n pi / L) F(m, n)`` (the delta terms of eq 42);
- load: ``C_m = int f phi_m dx + (v_0 / L) int w phi_m dx`` (eq 41: the drag of the current,
  and the weight acting on the rigid-body rotation).

The paper evaluates these integrals in closed form for a uniform riser with its top at MWL and
the linear current of eq 37. Here they are integrated numerically (composite 4-point Gauss,
at least 16 points per half-wave of the highest term, split at section ends and at MWL), so the
same method covers sections of different properties, a top above or below MWL and any current
profile and heading; for the paper's riser the integrals equal its closed forms (tested). The
system is solved for both planes at once (N x N, dense).

Stations are the mesh nodes: v, dv/dx, bending moment ``EI v''`` (bending stress, eq 33) and
shear ``EI v'''`` (eq 34) come from the series; the axial stress (eq 44) uses the wall tension.
"""

from __future__ import annotations

import math

import numpy as np

from riser_cli.model.case import Case
from riser_cli.numerics import beam
from riser_cli.physics.properties import DiscreteRiser
from riser_cli.solvers.static.loads import drag_per_length, top_offset
from riser_cli.solvers.static.result import StaticResult, station_result

#: Quadrature pieces per half-wave of the highest sine product (accuracy of the integrals).
PIECES_PER_HALF_WAVE = 16


def applicability_problem(case: Case) -> str | None:
    """Why the kirk series cannot represent this riser, or None when it can."""
    top, bottom = case.riser.top.connection, case.riser.bottom.connection
    if top != "pinned" or bottom != "pinned":
        return (
            f"the kirk method needs pinned ends (the sine terms carry no end moment), but the "
            f"top is {top} and the bottom is {bottom}"
        )
    if case.riser.supports:
        return (
            "the kirk method has no lateral supports (its sine series carries no point "
            "spring); the fe method includes riser.supports"
        )
    return None


def _quadrature(line: DiscreteRiser, terms: int):
    """Points [m], weights [m] and element index of a composite Gauss rule over the mesh."""
    nodes = line.mesh.nodes
    length = float(nodes[-1])
    piece = length / (2 * terms * PIECES_PER_HALF_WAVE)
    lengths = np.diff(nodes)
    counts = np.maximum(1, np.ceil(lengths / piece - 1e-9).astype(int))
    element = np.repeat(np.arange(lengths.size), counts)
    # sub-interval starts and lengths inside each element
    first = np.repeat(np.cumsum(counts) - counts, counts)
    local = np.arange(element.size) - first
    h = lengths[element] / counts[element]
    start = nodes[element] + local * h
    points = start[:, None] + h[:, None] * beam.GAUSS_XI[None, :]
    weights = h[:, None] * beam.GAUSS_W[None, :]
    return points.ravel(), weights.ravel(), np.repeat(element, beam.GAUSS_XI.size)


def galerkin_system(case: Case, line: DiscreteRiser, terms: int, e_terms: bool):
    """The Galerkin matrix K (N, N) and right-hand sides C (N, 2) of eqs 39-42.

    Returns
    -------
    K : ndarray (N, N)
        [N/m * m] per unit A_n.
    C : ndarray (N, 2)
        Generalised loads of the x and y planes [N].
    """
    length = float(line.mesh.nodes[-1])
    x, wq, element = _quadrature(line, terms)
    n = np.arange(1, terms + 1)
    k = n * math.pi / length
    phase = np.outer(x, k)
    sin, cos = np.sin(phase), np.cos(phase)
    ei = line.bending_stiffness[element]
    weight = line.effective_weight[element]
    tension = np.interp(x, line.mesh.nodes, line.effective_tension)  # exact: linear per element
    bending = np.einsum("q,qm,qn->mn", wq * ei, sin * k**2, sin * k**2)
    tension_term = np.einsum("q,qm,qn->mn", wq * tension, sin, sin * k**2)
    if not e_terms:
        tension_term = np.diag(np.diag(tension_term))
    weight_term = np.einsum("q,qm,qn->mn", wq * weight, sin, cos * k)
    matrix = bending + tension_term + weight_term

    z = case.riser.top.elevation - x
    drag = drag_per_length(case, x, line.drag_coefficient[element], line.drag_diameter[element])
    drag *= (z < 0.0)[:, None]
    offset = top_offset(case)
    rhs = np.einsum("q,qm,qk->mk", wq, sin, drag)
    rhs += np.einsum("q,qm->m", wq * weight, sin)[:, None] * (offset / length)[None, :]
    return matrix, rhs


def solve_kirk(
    case: Case, line: DiscreteRiser, terms: int = 4, e_terms: bool = False
) -> StaticResult:
    """Static state by the rigid-body plus sine-series Galerkin method (module docstring).

    Parameters
    ----------
    case : Case
        A riser pinned at both ends (see :func:`applicability_problem`).
    line : DiscreteRiser
        Properties and the stations (mesh nodes) where the series is evaluated.
    terms : int
        Number N of sine terms (the paper uses 4).
    e_terms : bool
        Keep the E(m, n) tension-coupling terms the paper omits.
    """
    problem = applicability_problem(case)
    if problem:
        raise ValueError(problem)
    matrix, rhs = galerkin_system(case, line, terms, e_terms)
    coefficients = np.linalg.solve(matrix, rhs)  # (N, 2)
    length = float(line.mesh.nodes[-1])
    s = line.mesh.nodes
    n = np.arange(1, terms + 1)
    k = n * math.pi / length
    sin, cos = np.sin(np.outer(s, k)), np.cos(np.outer(s, k))
    offset = top_offset(case)
    g = 1.0 - s / length
    displacement = g[:, None] * offset[None, :] + sin @ coefficients
    slope = -offset[None, :] / length + (cos * k) @ coefficients
    curvature = -(sin * k**2) @ coefficients
    third = -(cos * k**3) @ coefficients
    node_elem = np.minimum(np.arange(s.size), line.mesh.n_elements - 1)
    ei = line.bending_stiffness[node_elem][:, None]
    label = f"Kirk et al. (1979) series, N = {terms}, E(m, n) {'kept' if e_terms else 'omitted'}"
    return station_result(
        "kirk",
        label,
        line,
        displacement=displacement,
        slope=slope,
        bending_moment=ei * curvature,
        shear_force=ei * third,
    )
