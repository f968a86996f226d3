"""Sums of harmonics ``q(t) = Re[A exp(i w t)]`` evaluated step after step without trigonometry.

A time-domain run in a random sea needs, at every step, the wave kinematics at the upper nodes
and the vessel motion: sums over a few hundred components of complex amplitudes times
``exp(i w_j t)``. Calling ``cos`` and ``sin`` for every component and step, or a matrix-vector
product per step, costs more than the rest of the step. On a uniform time grid
``t_n = n h`` the phasors obey the recurrence ``exp(i w (n + 1) h) = exp(i w n h) exp(i w h)``;
this kernel applies it a block of B steps at a time: the phasors of a block are
``exp(i w t_b) E`` with the fixed matrix ``E_jm = exp(i w_j m h)`` (m = 0 .. B - 1), and the
values of all B steps follow from one matrix product (BLAS level 3, far cheaper per step than
B matrix-vector products). The block start advances by the recurrence too,
``exp(i w t_{b+1}) = exp(i w t_b) exp(i w B h)``, renewed exactly from ``cos`` and ``sin``
every :data:`RESYNC_BLOCKS` blocks so that round-off cannot accumulate over a long storm
(relative drift below 1e-13 either way). Off the grid (an adaptive integrator's times), the
sum is evaluated directly.

Imports nothing of the package: arrays in, arrays out.
"""

from __future__ import annotations

import numpy as np

#: Steps per block.
BLOCK = 256
#: The block-start phasors are recomputed from cos / sin every this many blocks.
RESYNC_BLOCKS = 64


class HarmonicSeries:
    """``q(t) = Re[sum_j A[:, j] exp(i w_j t)]`` for many rows, fast on a uniform time grid.

    Parameters
    ----------
    amplitudes : array_like, complex, shape (n_rows, n_components)
        Complex amplitudes A.
    omega : array_like, shape (n_components,)
        Angular frequencies w [rad/s].
    time_step : float or None
        Grid step h [s] of the times the caller will ask for (t = n h); None = always direct.
    block : int
        Steps per block B.

    Notes
    -----
    ``series(t)`` returns a read-only view of shape (n_rows,) that stays valid until the next
    call; copy it to keep it.
    """

    def __init__(self, amplitudes, omega, time_step: float | None = None, block: int = BLOCK):
        a = np.atleast_2d(np.asarray(amplitudes, dtype=complex))
        self.omega = np.asarray(omega, dtype=float).ravel()
        if a.shape[1] != self.omega.size:
            raise ValueError("amplitudes must have one column per frequency")
        self.n_rows = a.shape[0]
        # Re[A p] = Re(A) Re(p) - Im(A) Im(p): one real product with [cos; sin] stacked
        self._real = np.ascontiguousarray(np.hstack([a.real, -a.imag]))
        self._real_t = np.ascontiguousarray(self._real.T)
        self.step = float(time_step) if time_step else None
        self.block = max(1, int(block))
        self._block_index: int | None = None
        self._values: np.ndarray | None = None
        self._direct_t: float | None = None
        self._direct = np.zeros(self.n_rows)
        if self.step is not None:
            m = np.arange(self.block)
            # phasors of the steps inside a block, relative to the block start
            self._within = np.exp(1j * np.outer(self.omega, m * self.step))
            self._advance = np.exp(1j * self.omega * self.block * self.step)
            self._start: np.ndarray | None = None
            self._start_index: int | None = None
            self._since_sync = 0
            self._phasors = np.empty((2 * self.omega.size, self.block))

    def __call__(self, t: float) -> np.ndarray:
        """Values at time ``t`` [s], shape (n_rows,)."""
        if self.step is not None:
            n = round(t / self.step)
            if n >= 0 and abs(t - n * self.step) <= 1e-9 * max(1.0, abs(t)):
                b, m = divmod(n, self.block)
                values = self._values
                if b != self._block_index or values is None:  # None before the first block
                    values = self._fill(b, self.step)
                return values[m]
        if t != self._direct_t:
            p = np.exp(1j * self.omega * t)
            np.dot(self._real, np.concatenate([p.real, p.imag]), out=self._direct)
            self._direct_t = t
        return self._direct

    def _fill(self, b: int, step: float) -> np.ndarray:
        """Values of every step of block ``b`` (grid step ``step``), also kept in ``_values``."""
        start = self._start
        if (
            start is not None
            and self._start_index is not None
            and b == self._start_index + 1
            and self._since_sync < RESYNC_BLOCKS
        ):
            start = start * self._advance
            self._since_sync += 1
        else:
            start = np.exp(1j * self.omega * (b * self.block * step))
            self._since_sync = 0
        self._start = start
        self._start_index = b
        p = start[:, None] * self._within
        k = self.omega.size
        self._phasors[:k] = p.real
        self._phasors[k:] = p.imag
        # (B, n_rows): each step's values contiguous
        self._values = self._phasors.T @ self._real_t
        self._block_index = b
        return self._values
