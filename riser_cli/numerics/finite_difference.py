"""Finite differences along a tensioned beam on a non-uniform grid (pure numpy/scipy kernel).

The transverse motion of a riser (Moghiseh et al. eqs 1-2; Kirk et al. 1979 eq 1)::

    (EI w'')'' - (T w')' + m w_tt = f(s, t)

is discretised here on the nodes s_0 < s_1 < ... < s_N with one unknown per node, the
displacement w_i. The operators come from the discrete energy, so that the matrices are
symmetric and a non-uniform grid or a jump of EI, m or T needs no special stencil:

- slope of element e (between nodes e and e + 1): ``theta_e = (w_{e+1} - w_e) / h_e``;
- curvature at interior node i: ``kappa_i = (theta_i - theta_{i-1}) / hbar_i`` with
  ``hbar_i = (h_{i-1} + h_i) / 2``; on a uniform grid this is the classical 3-point second
  difference and ``K_b`` below the classical 5-point fourth difference;
- bending energy ``1/2 sum_i EI_i kappa_i^2 hbar_i`` -> ``K_b = C^T diag(EI hbar) C``;
- tension energy ``1/2 sum_e Tbar_e h_e theta_e^2`` (Tbar_e the mean of the two node tensions,
  exact for a tension linear over the element) -> ``K_g = D^T diag(Tbar h) D``;
- lumped mass ``m_i = sum of m_e h_e / 2`` over the elements next to node i.

End conditions: ``pinned`` (w prescribed by the caller, no curvature energy at the end node:
zero moment, Moghiseh et al. eqs 4-5), ``fixed`` (zero slope through the mirror ghost node
``w_{-1} = w_1``: ``kappa_0 = 2 (w_1 - w_0) / h_0^2`` with weight ``h_0 / 2``), ``free`` (no
curvature energy: zero moment; the zero-shear condition follows from the energy, weakly) and
``spring`` (a rotational spring k on the chord slope of the end element, ``1/2 k theta_0^2``;
first order in h at the end).

The truncation error is O(h^2) in frequencies, displacements and moments (the Hermite beam
elements of :mod:`riser_cli.numerics.beam` reach O(h^4) in frequencies); docs/time_domain.md
compares the two on closed-form cases.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

#: End conditions the kernel knows.
END_KINDS = ("pinned", "fixed", "free", "spring")


@dataclass(frozen=True)
class FiniteDifferenceChain:
    """Operators of a chain of nodes (all nodes, constraints applied by the caller).

    Attributes
    ----------
    bending_stiffness : scipy.sparse.csc_matrix
        ``K_b = C^T diag(EI hbar) C`` plus end springs [N/m].
    mass : ndarray, shape (n_nodes,)
        Lumped mass of each node [kg].
    slope : scipy.sparse.csr_matrix
        Node slope dw/ds from the node displacements [-]: weighted central difference inside,
        the end element's chord slope at the ends (zero at a fixed end).
    moment : scipy.sparse.csr_matrix
        Bending moment EI w'' at the nodes [N*m per m of displacement].
    """

    bending_stiffness: sp.csc_matrix
    mass: np.ndarray
    slope: sp.csr_matrix
    moment: sp.csr_matrix


def element_slope_operator(nodes: np.ndarray) -> sp.csr_matrix:
    """``D``: element slopes ``(w_{e+1} - w_e) / h_e`` from node values, shape (n_el, n_nodes)."""
    h = np.diff(nodes)
    n_el = h.size
    rows = np.repeat(np.arange(n_el), 2)
    cols = np.stack([np.arange(n_el), np.arange(1, n_el + 1)], axis=1).ravel()
    vals = np.stack([-1.0 / h, 1.0 / h], axis=1).ravel()
    return sp.csr_matrix((vals, (rows, cols)), shape=(n_el, n_el + 1))


def curvature_operator(nodes: np.ndarray, start: str, end: str) -> tuple[sp.csr_matrix, np.ndarray]:
    """Node curvatures ``C`` (n_nodes, n_nodes) and their energy weights ``hbar`` [m].

    End rows are zero for pinned, free and spring ends (no moment from curvature there) and
    the mirror-ghost formula for a fixed end.
    """
    h = np.diff(nodes)
    n = nodes.size
    d = element_slope_operator(nodes)
    hbar = np.zeros(n)
    hbar[1:-1] = 0.5 * (h[:-1] + h[1:])
    # interior: (theta_i - theta_{i-1}) / hbar_i
    diff = sp.diags([-np.ones(n - 2), np.ones(n - 2)], [0, 1], shape=(n - 2, n - 1)) @ d
    interior = sp.diags(1.0 / hbar[1:-1]) @ diff
    rows = [sp.csr_matrix((1, n)), interior, sp.csr_matrix((1, n))]
    if start == "fixed":
        rows[0] = sp.csr_matrix(
            ([-2.0 / h[0] ** 2, 2.0 / h[0] ** 2], ([0, 0], [0, 1])), shape=(1, n)
        )
        hbar[0] = 0.5 * h[0]
    if end == "fixed":
        rows[2] = sp.csr_matrix(
            ([2.0 / h[-1] ** 2, -2.0 / h[-1] ** 2], ([0, 0], [n - 2, n - 1])), shape=(1, n)
        )
        hbar[-1] = 0.5 * h[-1]
    return sp.vstack(rows).tocsr(), hbar


def node_average(nodes: np.ndarray, element_values: np.ndarray) -> np.ndarray:
    """Length-weighted mean of element values at each node (an end node takes its element's)."""
    h = np.diff(nodes)
    v = np.asarray(element_values, dtype=float)
    out = np.empty(nodes.size)
    out[0], out[-1] = v[0], v[-1]
    out[1:-1] = (v[:-1] * h[:-1] + v[1:] * h[1:]) / (h[:-1] + h[1:])
    return out


def build_chain(
    nodes: np.ndarray,
    bending_stiffness: np.ndarray,
    mass: np.ndarray,
    start: str = "pinned",
    end: str = "pinned",
    start_spring: float = 0.0,
    end_spring: float = 0.0,
) -> FiniteDifferenceChain:
    """Bending stiffness, lumped mass and output operators of a chain of nodes.

    Parameters
    ----------
    nodes : ndarray, shape (n_nodes,)
        Arc lengths [m], increasing.
    bending_stiffness, mass : ndarray, shape (n_elements,)
        EI [N*m^2] and mass per length [kg/m] of each element (node EI: length-weighted mean).
    start, end : {"pinned", "fixed", "free", "spring"}
        End conditions (see the module docstring).
    start_spring, end_spring : float
        Rotational spring stiffness of ``spring`` ends [N*m/rad].
    """
    for kind in (start, end):
        if kind not in END_KINDS:
            raise ValueError(f"unknown end condition {kind!r}; use one of {END_KINDS}")
    nodes = np.asarray(nodes, dtype=float)
    h = np.diff(nodes)
    ei_node = node_average(nodes, bending_stiffness)
    c, hbar = curvature_operator(nodes, start, end)
    kb = (c.T @ sp.diags(ei_node * hbar) @ c).tolil()
    slope = _node_slope_operator(nodes, start, end)
    moment = (sp.diags(ei_node) @ c).tolil()
    n = nodes.size
    # rotational springs on the chord slope of the end elements
    for kind, k, a, b in (("start", start_spring, 0, 1), ("end", end_spring, n - 2, n - 1)):
        if (start if kind == "start" else end) != "spring" or k == 0.0:
            continue
        he = h[0] if kind == "start" else h[-1]
        g = np.array([-1.0 / he, 1.0 / he])
        idx = [a, b]
        for i in range(2):
            for j in range(2):
                kb[idx[i], idx[j]] += k * g[i] * g[j]
        # moment at the spring end equals the spring moment k theta (sign of EI w'')
        row = 0 if kind == "start" else n - 1
        sign = 1.0 if kind == "start" else -1.0
        moment[row, a] = sign * k * g[0]
        moment[row, b] = sign * k * g[1]
    lumped = np.zeros(n)
    lumped[:-1] += 0.5 * mass * h
    lumped[1:] += 0.5 * mass * h
    return FiniteDifferenceChain(
        bending_stiffness=kb.tocsc(), mass=lumped, slope=slope, moment=moment.tocsr()
    )


def geometric_stiffness(nodes: np.ndarray, node_tension: np.ndarray) -> sp.csc_matrix:
    """``K_g = D^T diag(Tbar_e h_e) D`` of a tension given at the nodes [N], linear between."""
    nodes = np.asarray(nodes, dtype=float)
    h = np.diff(nodes)
    t = np.asarray(node_tension, dtype=float)
    tbar = 0.5 * (t[:-1] + t[1:])
    d = element_slope_operator(nodes)
    return (d.T @ sp.diags(tbar * h) @ d).tocsc()


def load_operator(nodes: np.ndarray) -> sp.csr_matrix:
    """Node forces from a load per length given at both ends of every element, linear between.

    Column ``2 e`` is the load at the start of element e, ``2 e + 1`` at its end; the node
    forces are the work-equivalent ``h (2 f_a + f_b) / 6`` and ``h (f_a + 2 f_b) / 6`` (exact
    for the linear interpolation of w between nodes). Shape (n_nodes, 2 n_elements).
    """
    h = np.diff(np.asarray(nodes, dtype=float))
    n_el = h.size
    e = np.arange(n_el)
    rows = np.concatenate([e, e, e + 1, e + 1])
    cols = np.concatenate([2 * e, 2 * e + 1, 2 * e, 2 * e + 1])
    vals = np.concatenate([h / 3.0, h / 6.0, h / 6.0, h / 3.0])
    return sp.csr_matrix((vals, (rows, cols)), shape=(n_el + 1, 2 * n_el))


def _node_slope_operator(nodes: np.ndarray, start: str, end: str) -> sp.csr_matrix:
    h = np.diff(nodes)
    n = nodes.size
    d = element_slope_operator(nodes)
    # interior: the two element slopes weighted so that the result is exact for a quadratic
    w_left = h[1:] / (h[:-1] + h[1:])
    w_right = h[:-1] / (h[:-1] + h[1:])
    interior = sp.diags(w_left) @ d[:-1] + sp.diags(w_right) @ d[1:]
    first = sp.csr_matrix((1, n)) if start == "fixed" else d[0]
    last = sp.csr_matrix((1, n)) if end == "fixed" else d[n - 2]
    return sp.vstack([first, interior, last]).tocsr()
