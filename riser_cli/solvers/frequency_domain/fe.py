"""``fe``: complex harmonic response of the Hermite beam-column elements in two planes.

For each wave component of angular frequency w the riser obeys, in both horizontal directions
x and y (Kirk et al. 1979 eq 1 with Morison loads on the relative velocity),

    (K - w^2 M + i w C) U = F_wave + (prescribed top motion),

with K and M the shared plane matrices (:mod:`riser_cli.physics.beam_model`) in each plane,
C the linearised drag ``integral N^T c0 G(s) N ds`` (G the 2 x 2 tensor of
:mod:`riser_cli.numerics.drag_linearisation`, linear between nodes), which couples x and y,
and ``F_wave = integral N^T (c0 G u_w + rho (1 + Ca) A du_w/dt) ds``, the linearised drag on
the fluid velocity plus the Froude-Krylov and added-mass inertia. The top connection's
displacement (and rotation, for a fixed top) is prescribed; a flex joint's spring acts on the
rotation relative to the vessel.

Linear algebra: each component costs one banded LU solve with partial pivoting (LAPACK
``zgbsv``); the components are stacked into one block-diagonal band and factorised together
(one call per chunk of components). When every node's G has the same principal axes (waves,
current and motion in one vertical plane, the usual case), the two planes decouple in those
axes and are solved apart (half-bandwidth 3, and a plane without load is skipped); otherwise
the DOFs interleave per node (v_x, theta_x, v_y, theta_y) and the coupled system has
half-bandwidth 7.
"""

from __future__ import annotations

import threading
from collections import OrderedDict

import numpy as np
from scipy.linalg.lapack import zgbsv

from riser_cli.numerics import beam
from riser_cli.physics.beam_model import BeamSystem
from riser_cli.solvers.frequency_domain.problem import DynamicProblem

#: Off-diagonal part of G (relative) below which the planes are solved apart.
DECOUPLED = 1.0e-12
#: Largest band of stacked components factorised in one LAPACK call [bytes].
CHUNK_BYTES = 8.0e6
#: Largest coupling ratio |g12| / sqrt(g11 g22) of the drag in the in-line axes for which the
#: planes are solved apart with the off-diagonal drag lagged by one iteration (split solve).
SPLIT_COUPLING = 0.1


def _band_matvec(ab: np.ndarray, offset: int, x: np.ndarray) -> np.ndarray:
    """``A x`` for A in LAPACK band storage (``A[i, j] = ab[offset + i - j, j]``), x (n, k)."""
    n = ab.shape[1]
    y = np.zeros(x.shape, dtype=np.result_type(ab, x))
    for row in range(ab.shape[0]):
        d = row - offset  # i - j
        if d >= 0:
            y[d:] += ab[row, : n - d, None] * x[: n - d]
        else:
            y[:d] += ab[row, -d:, None] * x[-d:]
    return y


def _linear_weight_integrals(lengths: np.ndarray):
    """``int (1 - xi) N_i N_j dx``, ``int xi N_i N_j dx`` (n, 4, 4) and ``int (1 - xi) N_i dx``,
    ``int xi N_i dx`` (n, 4) by 4-point Gauss (exact for these degree <= 7 integrands)."""
    n, _, _ = beam.shape_functions(beam.GAUSS_XI, lengths)
    w = beam.GAUSS_W[None, :] * lengths[:, None]
    lo, hi = 1.0 - beam.GAUSS_XI, beam.GAUSS_XI
    ms = np.einsum("ep,p,epi,epj->eij", w, lo, n, n)
    me = np.einsum("ep,p,epi,epj->eij", w, hi, n, n)
    ps = np.einsum("ep,p,epi->ei", w, lo, n)
    pe = np.einsum("ep,p,epi->ei", w, hi, n)
    return ms, me, ps, pe


class _Banded:
    """K and M of one banded layout, with the constrained DOFs taken out (rows and columns)."""

    def __init__(self, rows, cols, k_data, m_data, size: int, bandwidth: int, constrained):
        self.kl = self.ku = bandwidth
        self.size = size
        self.rows = 2 * bandwidth + bandwidth + 1
        self.offset = 2 * bandwidth
        self.constrained = np.asarray(constrained, dtype=int)
        self.ab_k = self.band(rows, cols, k_data)
        self.ab_m = self.band(rows, cols, m_data)
        self.k_columns = self.columns(self.ab_k)
        self.m_columns = self.columns(self.ab_m)
        self.ab_k0 = self.zero_constrained(self.ab_k.copy(), unit=True)
        self.ab_m0 = self.zero_constrained(self.ab_m.copy(), unit=False)

    def band(self, rows, cols, data) -> np.ndarray:
        flat = (self.offset + rows - cols) * self.size + cols
        out = np.bincount(flat, weights=data, minlength=self.rows * self.size)
        return out.reshape(self.rows, self.size)

    def columns(self, ab: np.ndarray) -> np.ndarray:
        """Dense columns (size, n_constrained) at the constrained DOFs."""
        out = np.zeros((self.size, self.constrained.size))
        for j, c in enumerate(self.constrained):
            r = np.arange(max(0, c - self.ku), min(self.size, c + self.kl + 1))
            out[r, j] = ab[self.offset + r - c, c]
        return out

    def zero_constrained(self, ab: np.ndarray, unit: bool) -> np.ndarray:
        for c in self.constrained:
            ab[:, c] = 0.0
            cols = np.arange(max(0, c - self.kl), min(self.size, c + self.ku + 1))
            ab[self.offset + c - cols, cols] = 0.0
            if unit:
                ab[self.offset, c] = 1.0
        return ab

    def solve(self, ab_c, load, prescribed, omega) -> np.ndarray:
        """``(K - w^2 M + i w C) x = load`` with prescribed constrained values, per column."""
        return self.solve_many([(ab_c, load, prescribed)], omega)[0]

    def solve_many(self, systems, omega) -> list[np.ndarray]:
        """:meth:`solve` for several damping matrices at once: ``[(ab_c, load, prescribed)]``.

        The components are independent: their banded matrices (of every system) are stacked
        into one block-diagonal band of the same bandwidth and factorised by one ``zgbsv``
        call per chunk of components (the LU of a block-diagonal matrix is that of each block:
        rows of the next block hold zeros in a block's columns, so partial pivoting never
        crosses a block boundary and the arithmetic is that of separate solves).
        """
        outs = [np.zeros((self.size, omega.size), complex) for _ in systems]
        blocks = []  # (system, active components, w, rhs (m, size), ab_c0)
        for index, (ab_c, load, prescribed) in enumerate(systems):
            active = np.flatnonzero(np.any(load != 0.0, axis=0) | np.any(prescribed != 0.0, axis=0))
            if active.size == 0:
                continue
            c_columns = self.columns(ab_c)
            ab_c0 = self.zero_constrained(ab_c.copy(), unit=False)
            w = omega[active]
            uc = prescribed[:, active]
            rhs = (
                load[:, active]
                - self.k_columns @ uc
                + (self.m_columns @ uc) * (w * w)
                - (c_columns @ uc) * (1j * w)
            )
            rhs[self.constrained] = uc
            blocks.append((index, active, w, rhs.T, ab_c0))
        chunk = max(1, int(CHUNK_BYTES // (16 * self.rows * self.size)))
        # pieces of blocks, grouped into chunks of at most `chunk` components
        pieces = [
            (b, first, min(first + chunk, blk[1].size))
            for b, blk in enumerate(blocks)
            for first in range(0, blk[1].size, chunk)
        ]
        group: list = []
        count = 0
        for piece in [*pieces, None]:
            size = 0 if piece is None else piece[2] - piece[1]
            if group and (piece is None or count + size > chunk):
                self._factorise(group, blocks, outs)
                group, count = [], 0
            if piece is not None:
                group.append(piece)
                count += size
        return outs

    def _factorise(self, group, blocks, outs) -> None:
        """One ``zgbsv`` of the stacked components of ``group`` (pieces of blocks)."""
        m = sum(last - first for _, first, last in group)
        band = np.empty((self.rows, m * self.size), complex, order="F")
        # the Fortran band seen as (component, DOF, band row): filled in place
        view = band.T.reshape(m, self.size, self.rows)
        rhs = np.empty((m, self.size), complex)
        at = 0
        for b, first, last in group:
            _, _, w, block_rhs, ab_c0 = blocks[b]
            wj = w[first:last]
            part = view[at : at + wj.size]
            np.multiply(self.ab_m0.T[None], -(wj * wj)[:, None, None], out=part.real)
            part.real += self.ab_k0.T[None]
            np.multiply(ab_c0.T[None], wj[:, None, None], out=part.imag)
            rhs[at : at + wj.size] = block_rhs[first:last]
            at += wj.size
        _, _, x, info = zgbsv(
            self.kl, self.ku, band, rhs.reshape(-1), overwrite_ab=1, overwrite_b=1
        )
        if info != 0:
            j = (abs(info) - 1) // self.size
            for b, first, last in group:
                if j < last - first:
                    w = blocks[b][2][first + j]
                    break
                j -= last - first
            raise np.linalg.LinAlgError(f"singular dynamic stiffness at w = {w:.6g} rad/s")
        x = x.reshape(m, self.size)
        at = 0
        for b, first, last in group:
            index, active = blocks[b][0], blocks[b][1]
            outs[index][:, active[first:last]] = x[at : at + last - first].T
            at += last - first


class _Structure:
    """What the solver needs of a beam system alone: banded K and M, load and index maps.

    It depends on the beam system only (not on the waves or the drag), so the samples of a
    Monte Carlo batch that share a system share it (:func:`_structure`).
    """

    def __init__(self, system: BeamSystem) -> None:
        n1 = system.n_dofs
        self.n1, self.n2 = n1, 2 * n1
        self.constrained = system.constrained
        mesh = system.line.mesh
        n_el = mesh.n_elements
        k_coo, m_coo = system.stiffness.tocoo(), system.mass.tocoo()
        # one plane (bandwidth 3)
        self.single = _Banded(*FeSolver._coo_pair(k_coo, m_coo), n1, 3, system.constrained)
        # two planes interleaved (bandwidth 7), built when a solve needs it
        idx1 = np.arange(n1)
        base = idx1 + 2 * (idx1 // 2)
        self.plane_dofs = np.stack([base, base + 2])  # plane a -> two-plane DOF
        self._coo = (k_coo, m_coo)
        self._coupled: _Banded | None = None
        self._lock = threading.Lock()
        self.ms, self.me, ps, pe = _linear_weight_integrals(mesh.element_lengths)
        # consistent loads of loads per length linear in an element: ps f(start) + pe f(end)
        dofs = beam.element_dofs(n_el)
        self.load_start, self.load_end = ps, pe  # (n_el, 4)
        # stress resultants at the element ends (FeSolver.nodal)
        lengths = mesh.element_lengths
        self.element_dofs = dofs
        self.ddn_ends = beam.shape_functions(np.array([0.0, 1.0]), lengths)[2]
        self.dddn = np.stack(
            [12 / lengths**3, 6 / lengths**2, -12 / lengths**3, 6 / lengths**2], axis=-1
        )
        self.bending_stiffness = np.asarray(system.line.bending_stiffness, dtype=float)
        # element index maps for the banded damping matrices
        r4 = dofs[:, :, None] + 0 * dofs[:, None, :]
        c4 = dofs[:, None, :] + 0 * dofs[:, :, None]
        self.single_index = ((self.single.offset + r4 - c4) * n1 + c4).ravel()
        local = np.array([[4 * (i // 2) + 2 * a + (i % 2) for i in range(4)] for a in range(2)])
        glob = 4 * np.arange(n_el)[:, None, None] + local[None]  # (n_el, 2, 4)
        r8 = glob[:, :, :, None, None]
        c8 = glob[:, None, None, :, :]
        self.coupled_index = ((2 * 7 + r8 - c8) * self.n2 + c8).ravel()

    @property
    def coupled(self) -> _Banded:
        """The two-plane banded K and M (half-bandwidth 7), built on first use."""
        with self._lock:
            if self._coupled is None:
                k_coo, m_coo = self._coo
                c1 = self.constrained
                rows2, cols2, kd2, md2 = [], [], [], []
                for a in range(2):
                    r, c, kd, md = FeSolver._coo_pair(k_coo, m_coo)
                    rows2.append(self.plane_dofs[a][r])
                    cols2.append(self.plane_dofs[a][c])
                    kd2.append(kd)
                    md2.append(md)
                self._coupled = _Banded(
                    np.concatenate(rows2),
                    np.concatenate(cols2),
                    np.concatenate(kd2),
                    np.concatenate(md2),
                    self.n2,
                    7,
                    np.concatenate([self.plane_dofs[0][c1], self.plane_dofs[1][c1]]),
                )
            return self._coupled


#: Structures kept for reuse, keyed by the identity of their beam system (kept alive with it).
_STRUCTURES: OrderedDict = OrderedDict()
_STRUCTURES_LOCK = threading.Lock()
STRUCTURE_CACHE_SIZE = 4


def _structure(system: BeamSystem) -> _Structure:
    """The :class:`_Structure` of ``system``, memoised on the system object."""
    key = id(system)
    with _STRUCTURES_LOCK:
        hit = _STRUCTURES.get(key)
        if hit is not None and hit[0] is system:
            _STRUCTURES.move_to_end(key)
            return hit[1]
    structure = _Structure(system)
    with _STRUCTURES_LOCK:
        _STRUCTURES[key] = (system, structure)
        while len(_STRUCTURES) > STRUCTURE_CACHE_SIZE:
            _STRUCTURES.popitem(last=False)
    return structure


class FeSolver:
    """Frequency-response solver of one :class:`DynamicProblem` (two horizontal planes)."""

    name = "fe"

    def __init__(self, problem: DynamicProblem):
        self.problem = problem
        system = problem.system
        structure = _structure(system)
        self.structure = structure
        n1 = structure.n1
        self.n1, self.n2 = structure.n1, structure.n2
        self.single = structure.single
        self.plane_dofs = structure.plane_dofs
        self.ms, self.me = structure.ms, structure.me
        self.single_index = structure.single_index
        self.coupled_index = structure.coupled_index
        # prescribed DOF values per component, per plane (x, y)
        k = problem.omega.size
        c1 = system.constrained
        self.prescribed = np.zeros((2, c1.size, k), complex)
        for j, dof in enumerate(c1):
            if dof == system.top_displacement_dof:
                self.prescribed[:, j] = problem.top.translation[:, :2].T
            elif dof == system.top_rotation_dof:
                self.prescribed[:, j] = problem.top.slope.T
        # flex joint at the top: moment k (theta - theta_vessel), so k theta_vessel is a load
        self.spring_load = np.zeros((2, n1, k), complex)
        self.spring_load[:, system.top_rotation_dof] = (
            problem.top_rotational_stiffness * problem.top.slope.T
        )
        ci = problem.inertia_coefficient[:, None, None]
        acc = problem.fluid_acceleration
        self.inertia_load = self._load(ci * acc[:-1], ci * acc[1:])  # (2, n1, k)
        self.decoupled_solves = 0
        self.coupled_solves = 0
        self.split_solves = 0
        #: Relative change of the last split solve's answer (0 after an exact solve).
        self.split_change = 0.0
        self._previous: np.ndarray | None = None  # last answer (2, n1, k), x and y

    @property
    def coupled(self) -> _Banded:
        """The two-plane banded K and M (half-bandwidth 7), built on first use."""
        return self.structure.coupled

    @staticmethod
    def _coo_pair(k_coo, m_coo) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        rows = np.concatenate([k_coo.row, m_coo.row])
        cols = np.concatenate([k_coo.col, m_coo.col])
        kd = np.concatenate([k_coo.data, np.zeros(m_coo.nnz)])
        md = np.concatenate([np.zeros(k_coo.nnz), m_coo.data])
        return rows, cols, kd, md

    def _load(self, start: np.ndarray, end: np.ndarray) -> np.ndarray:
        """Consistent loads (2, n1, k) of loads per length (n_el, k, 2) linear in each element."""
        st = self.structure
        # element loads (n_el, 4, k, 2), then the chain assembly: element e adds to DOFs 2e..2e+3
        fe = (
            st.load_start[:, :, None, None] * start[:, None]
            + st.load_end[:, :, None, None] * end[:, None]
        )
        out = np.zeros((st.n1,) + fe.shape[2:], dtype=fe.dtype)
        n_el = fe.shape[0]
        out[: 2 * n_el] += fe[:, :2].reshape((2 * n_el,) + fe.shape[2:])
        out[2 : 2 * n_el + 2] += fe[:, 2:].reshape((2 * n_el,) + fe.shape[2:])
        return np.moveaxis(out, -1, 0)

    def _wave_load(self, tensor: np.ndarray) -> np.ndarray:
        p = self.problem
        c0 = p.drag_coefficient[:, None, None]
        uw = p.fluid_velocity
        drag = np.stack(
            [
                tensor[:, None, a, 0] * uw[..., 0] + tensor[:, None, a, 1] * uw[..., 1]
                for a in range(2)
            ],
            axis=-1,
        )
        return self.inertia_load + self._load(c0 * drag[:-1], c0 * drag[1:]) + self.spring_load

    def _frame(self, tensor: np.ndarray) -> np.ndarray | None:
        """Rotation [e, e_perp] that diagonalises every G, or None (planes coupled).

        Tried: the in-line axes of the excitation, then the principal axes of the
        drag-weighted mean tensor (:meth:`_split_axes`)."""
        e = self.problem.in_line
        for frame in (np.array([[e[0], -e[1]], [e[1], e[0]]]), self._split_axes(tensor)):
            rotated = np.einsum("ai,nab,bj->nij", frame, tensor, frame)
            scale = float(np.max(np.abs(rotated))) if rotated.size else 0.0
            if scale == 0.0 or float(np.max(np.abs(rotated[:, 0, 1]))) <= DECOUPLED * scale:
                return frame
        return None

    def _coupling_ratio(self, rotated: np.ndarray) -> float:
        """Largest ``|g12| / sqrt(g11 g22)`` of the drag tensors in the in-line frame, where the
        riser carries drag (0 when nothing couples)."""
        c0 = self.problem.drag_coefficient
        wet = np.zeros(rotated.shape[0], dtype=bool)
        wet[:-1] |= c0 > 0.0
        wet[1:] |= c0 > 0.0
        g = rotated[wet]
        if g.size == 0:
            return 0.0
        diag = np.sqrt(np.maximum(g[:, 0, 0] * g[:, 1, 1], 0.0))
        off = np.abs(g[:, 0, 1])
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(off > 0.0, off / diag, 0.0)
        return float(np.max(np.nan_to_num(ratio, nan=np.inf)))

    def _split_axes(self, tensor: np.ndarray) -> np.ndarray:
        """Principal axes [e, e_perp] of the drag-weighted mean tensor ``sum c0 G`` (the axes
        in which the tensors are, on the whole, the most nearly diagonal)."""
        c0 = self.problem.drag_coefficient
        weight = np.zeros(tensor.shape[0])
        weight[:-1] += c0
        weight[1:] += c0
        _, vec = np.linalg.eigh(np.einsum("n,nab->ab", weight, tensor))
        e = vec[:, 1]
        e = e if e[np.argmax(np.abs(e))] >= 0 else -e
        return np.array([[e[0], -e[1]], [e[1], e[0]]])

    def _plane_damping(self, values_start: np.ndarray, values_end: np.ndarray) -> np.ndarray:
        """Banded single-plane damping of ``c0 g`` given at the element ends (n_el,)."""
        values = values_start[:, None, None] * self.ms + values_end[:, None, None] * self.me
        flat = np.bincount(
            self.single_index, weights=values.ravel(), minlength=self.single.rows * self.n1
        )
        return flat.reshape(self.single.rows, self.n1)

    def solve(self, tensor: np.ndarray) -> np.ndarray:
        """DOF amplitudes (2, n1, k) per plane (x, y) for nodal drag tensors G (n, 2, 2).

        Three ways, by how much the drag couples the planes (module docstring): in the axes
        that diagonalise every G the planes are independent (decoupled solve); when G is
        nearly diagonal in the in-line axes (coupling ratio below :data:`SPLIT_COUPLING`) the
        planes are solved apart with the off-diagonal drag taken from the previous solution
        (split solve; :attr:`split_change` says how much that solution moved, and the drag
        iteration goes on until it is below its tolerance); otherwise the two planes are
        solved together (coupled solve).
        """
        p = self.problem
        load = self._wave_load(tensor)  # (2, n1, k) in x, y
        c0 = p.drag_coefficient
        frame = self._frame(tensor)
        split = False
        if frame is None:
            axes = self._split_axes(tensor)
            rotated = np.einsum("ai,nab,bj->nij", axes, tensor, axes)
            if self._coupling_ratio(rotated) <= SPLIT_COUPLING:
                frame, split = axes, True
        if frame is not None:
            rotated = np.einsum("ai,nab,bj->nij", frame, tensor, frame)
            load_r = [frame[0, i] * load[0] + frame[1, i] * load[1] for i in range(2)]
            pres_r = [
                frame[0, i] * self.prescribed[0] + frame[1, i] * self.prescribed[1]
                for i in range(2)
            ]
            if split and self._previous is not None:
                # the off-diagonal drag -i w C12 v of the other plane, from the last solution
                c12 = self._plane_damping(c0 * rotated[:-1, 0, 1], c0 * rotated[1:, 0, 1])
                iw = 1j * p.omega[None, :]
                prev = [
                    frame[0, i] * self._previous[0] + frame[1, i] * self._previous[1]
                    for i in range(2)
                ]
                load_r = [
                    load_r[0] - iw * _band_matvec(c12, self.single.offset, prev[1]),
                    load_r[1] - iw * _band_matvec(c12, self.single.offset, prev[0]),
                ]
            # both planes in one factorisation (a plane without load gets a zero answer)
            out = self.single.solve_many(
                [
                    (
                        self._plane_damping(c0 * rotated[:-1, i, i], c0 * rotated[1:, i, i]),
                        load_r[i],
                        pres_r[i],
                    )
                    for i in range(2)
                ],
                p.omega,
            )
            if frame[0, 0] == 1.0 and frame[1, 1] == 1.0:
                u = np.stack(out)
            else:
                u = np.stack([frame[a, 0] * out[0] + frame[a, 1] * out[1] for a in range(2)])
            if split:
                self.split_solves += 1
                if self._previous is None:
                    self.split_change = np.inf
                else:
                    scale = float(np.max(np.abs(u)))
                    change = float(np.max(np.abs(u - self._previous)))
                    self.split_change = change / scale if scale > 0.0 else 0.0
            else:
                self.decoupled_solves += 1
                self.split_change = 0.0
            self._previous = u
            return u
        cs, ce = c0[:, None, None] * tensor[:-1], c0[:, None, None] * tensor[1:]
        values = np.einsum("eab,eij->eaibj", cs, self.ms) + np.einsum("eab,eij->eaibj", ce, self.me)
        flat = np.bincount(
            self.coupled_index, weights=values.ravel(), minlength=self.coupled.rows * self.n2
        )
        ab_c = flat.reshape(self.coupled.rows, self.n2)
        load2 = np.zeros((self.n2, p.omega.size), complex)
        for a in range(2):
            load2[self.plane_dofs[a]] = load[a]
        x = self.coupled.solve(ab_c, load2, self.prescribed.reshape(-1, p.omega.size), p.omega)
        self.coupled_solves += 1
        u = np.stack([x[self.plane_dofs[a]] for a in range(2)])
        self._previous = u  # the exact answer seeds a later split solve
        self.split_change = 0.0
        return u

    def nodal(self, u: np.ndarray) -> dict[str, np.ndarray]:
        """Displacement, slope, curvature, moment and shear (n, k, 2) of a solution (2, n1, k).

        As :func:`riser_cli.physics.beam_model.stress_resultants` in each plane (the DOF
        values at the nodes; curvature, moment and shear from the element shape functions,
        averaged at interior nodes), both planes at once.
        """
        st = self.structure
        q = np.moveaxis(u, 0, -1)[st.element_dofs]  # (n_el, 4, k, 2)
        curvature = np.einsum("epi,eika->epka", st.ddn_ends, q)
        third = np.einsum("ei,eika->eka", st.dddn, q)
        ei = st.bending_stiffness[:, None, None, None]
        moment = ei * curvature
        shear = np.broadcast_to((ei[:, 0] * third)[:, None], moment.shape)
        return {
            "displacement": np.moveaxis(u[:, 0::2], 0, -1),
            "slope": np.moveaxis(u[:, 1::2], 0, -1),
            "curvature": beam.nodal_average(curvature),
            "moment": beam.nodal_average(moment),
            "shear": beam.nodal_average(shear),
        }

    def displacement(self, u: np.ndarray) -> np.ndarray:
        """Nodal displacement (n, k, 2) of a solution (2, n1, k)."""
        return np.stack([u[a][0::2] for a in range(2)], axis=-1)
