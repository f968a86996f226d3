"""Statistics of a frequency-domain response and its combination with the mean state.

Every response quantity is a complex amplitude per node and wave component, a vector (x, y)
for displacement, slope (angle) and bending moment.

- Regular wave: the vector traces an ellipse over a cycle; its **amplitude** is the semi-major
  axis ``sqrt((|Zx|^2 + |Zy|^2 + |Zx^2 + Zy^2|) / 2)``. The **total** with the mean vector S is
  ``max over the cycle of |S + Re(Z exp(i theta))|`` (sampled at 720 phases), and for the
  effective tension ``T_mean +/- |dT|``.
- Random sea: the covariance ``1/2 sum_k Re(Z_k Z_k^H)`` gives the **standard deviation** sigma
  along its major axis e; the zero-up-crossing period of that response is
  ``Tz = 2 pi sqrt(m0 / m2)`` with ``m_n = sum_k 1/2 |e . Z_k|^2 w_k^n``, and the **most probable
  maximum** over a storm of duration D is Rayleigh's ``sigma sqrt(2 ln N)``, N = D / Tz
  (standards.md 3.4; the response's own Tz, not the waves'). The total is ``|S| + MPM``
  (conservative: the mean and the extreme taken in line).

Bending stress is ``|M| D_o / (2 I)`` at the outer fibre (Kirk et al. 1979 eq 33), with the
larger ``D_o / (2 I)`` of the two elements at a node.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: Phases per cycle for the regular-wave totals.
TOTAL_PHASES = 720


@dataclass(frozen=True)
class Envelope:
    """Per-node statistics of one method's response (SI).

    Attributes
    ----------
    regular : bool
    dynamic : dict of str -> ndarray (n,)
        Regular: amplitudes; random: standard deviations. Keys ``displacement_x``,
        ``displacement_y``, ``displacement``, ``angle``, ``bending_moment``, ``bending_stress``,
        ``shear_force``, ``effective_tension``.
    extreme : dict of str -> ndarray (n,)
        Regular: the amplitudes again; random: most probable maxima over the storm.
    zero_crossing_period : dict of str -> ndarray (n,)
        Random: Tz of each response [s] (empty for a regular wave).
    total : dict of str -> ndarray (n,)
        Mean combined with the dynamic extreme: ``displacement_max``, ``angle_max``,
        ``bending_moment_max``, ``bending_stress_max``, ``effective_tension_max``,
        ``effective_tension_min``.
    """

    regular: bool
    dynamic: dict
    extreme: dict
    zero_crossing_period: dict
    total: dict


def ellipse_amplitude(z: np.ndarray) -> np.ndarray:
    """Semi-major axis of ``Re(Z exp(i theta))`` for complex vectors Z (..., 2)."""
    zx, zy = z[..., 0], z[..., 1]
    power = np.abs(zx) ** 2 + np.abs(zy) ** 2
    return np.sqrt(np.maximum(0.5 * (power + np.abs(zx**2 + zy**2)), 0.0))


def max_over_cycle(mean: np.ndarray, z: np.ndarray) -> np.ndarray:
    """``max_theta |S + Re(Z exp(i theta))|`` for S (n, 2) and Z (n, 2)."""
    theta = 2.0 * math.pi * np.arange(TOTAL_PHASES) / TOTAL_PHASES
    e = np.exp(1j * theta)
    vec = mean[:, None, :] + np.real(z[:, None, :] * e[None, :, None])
    return np.max(np.hypot(vec[..., 0], vec[..., 1]), axis=1)


def principal_statistics(z: np.ndarray, omega: np.ndarray):
    """Standard deviation along the major axis, its direction and m2 of complex vectors (n, k, 2).

    Returns sigma (n,), m0 (n,), m2 (n,), e (n, 2).
    """
    cov = 0.5 * np.real(np.einsum("nka,nkb->nab", z, z.conj()))
    lam, vec = np.linalg.eigh(cov)
    e = vec[:, :, 1]
    proj = np.einsum("nka,na->nk", z, e)
    power = 0.5 * np.abs(proj) ** 2
    m0 = power.sum(axis=1)
    m2 = (power * omega[None, :] ** 2).sum(axis=1)
    return np.sqrt(np.maximum(lam[:, 1], 0.0)), m0, m2, e


def scalar_statistics(z: np.ndarray, omega: np.ndarray):
    """sigma, m0, m2 (n,) of complex scalars (n, k)."""
    power = 0.5 * np.abs(z) ** 2
    m0 = power.sum(axis=1)
    return np.sqrt(m0), m0, (power * omega[None, :] ** 2).sum(axis=1)


def most_probable_maximum(sigma: np.ndarray, m0: np.ndarray, m2: np.ndarray, duration: float):
    """Rayleigh most probable maximum ``sigma sqrt(2 ln N)``, N = duration / Tz, and Tz [s]."""
    with np.errstate(divide="ignore", invalid="ignore"):
        tz = np.where(m2 > 0.0, 2.0 * math.pi * np.sqrt(m0 / np.where(m2 > 0, m2, 1.0)), np.inf)
        cycles = np.where(np.isfinite(tz), duration / tz, 1.0)
    factor = np.sqrt(2.0 * np.log(np.maximum(cycles, 1.0)))
    return sigma * factor, tz


def envelope(
    displacement: np.ndarray,
    slope: np.ndarray,
    moment: np.ndarray,
    shear: np.ndarray,
    tension: np.ndarray,
    stress_factor: np.ndarray,
    mean,
    omega: np.ndarray,
    regular: bool,
    duration: float,
) -> Envelope:
    """Statistics and totals of one method (see module docstring); ``mean`` is a MeanState."""
    vectors = {
        "displacement": displacement,
        "angle": slope,
        "bending_moment": moment,
        "shear_force": shear,
    }
    dynamic: dict = {}
    extreme: dict = {}
    tz: dict = {}
    if regular:
        for key, z in vectors.items():
            dynamic[key] = ellipse_amplitude(z[:, 0])
        dynamic["displacement_x"] = np.abs(displacement[:, 0, 0])
        dynamic["displacement_y"] = np.abs(displacement[:, 0, 1])
        dynamic["effective_tension"] = np.abs(tension[:, 0])
        dynamic["bending_stress"] = dynamic["bending_moment"] * stress_factor
        extreme = dict(dynamic)
        moment_max = max_over_cycle(mean.bending_moment, moment[:, 0])
        total = {
            "displacement_max": max_over_cycle(mean.displacement, displacement[:, 0]),
            "angle_max": max_over_cycle(mean.slope, slope[:, 0]),
            "bending_moment_max": moment_max,
            "bending_stress_max": moment_max * stress_factor,
        }
    else:
        for key, z in vectors.items():
            sigma, m0, m2, _ = principal_statistics(z, omega)
            dynamic[key] = sigma
            extreme[key], tz[key] = most_probable_maximum(sigma, m0, m2, duration)
        for a, key in enumerate(("displacement_x", "displacement_y")):
            sigma, m0, m2 = scalar_statistics(displacement[..., a], omega)
            dynamic[key] = sigma
            extreme[key], tz[key] = most_probable_maximum(sigma, m0, m2, duration)
        sigma, m0, m2 = scalar_statistics(tension, omega)
        dynamic["effective_tension"] = sigma
        extreme["effective_tension"], tz["effective_tension"] = most_probable_maximum(
            sigma, m0, m2, duration
        )
        dynamic["bending_stress"] = dynamic["bending_moment"] * stress_factor
        extreme["bending_stress"] = extreme["bending_moment"] * stress_factor
        tz["bending_stress"] = tz["bending_moment"]

        def magnitude(v: np.ndarray) -> np.ndarray:
            return np.hypot(v[:, 0], v[:, 1])

        moment_max = magnitude(mean.bending_moment) + extreme["bending_moment"]
        total = {
            "displacement_max": magnitude(mean.displacement) + extreme["displacement"],
            "angle_max": magnitude(mean.slope) + extreme["angle"],
            "bending_moment_max": moment_max,
            "bending_stress_max": moment_max * stress_factor,
        }
    total["effective_tension_max"] = mean.effective_tension + extreme["effective_tension"]
    total["effective_tension_min"] = mean.effective_tension - extreme["effective_tension"]
    return Envelope(regular, dynamic, extreme, tz, total)


def response_spectra(z: np.ndarray, bin_width: np.ndarray, factor: float = 1.0) -> np.ndarray:
    """One-sided spectral density along the major axis, ``1/2 |e . Z_k|^2 / dw_k`` (k,) of Z (k, 2)."""
    cov = 0.5 * np.real(np.einsum("ka,kb->ab", z, z.conj()))
    _, vec = np.linalg.eigh(cov)
    proj = z @ vec[:, 1]
    return 0.5 * np.abs(proj * factor) ** 2 / bin_width


def fold_directions(
    omega: np.ndarray, density: np.ndarray, groups=None, widths=None, interleaved=None
):
    """One-sided density per frequency of a spread or combined sea's components [rad/s].

    A spread sea with shared frequencies has M components (directions) per frequency,
    independent, so their densities at that frequency add (incoherent superposition:
    variances add). With distinct frequencies (``interleaved``: M directions taking turns over
    neighbouring bins) each bin holds one direction, so M neighbouring bins together are the
    spread sea there: their densities are averaged, weighted by the bin widths, at their
    width-weighted mean frequency (the variance, sum of density x width, is kept). With
    several partitions (``groups``, their row counts in order) each partition's density is
    interpolated linearly onto the union of the frequencies (zero outside its range) and the
    partitions' densities added.

    Parameters
    ----------
    omega : ndarray, shape (k,)
        Component frequencies [rad/s].
    density : ndarray, shape (..., k)
        Component densities (``1/2 |X_k|^2 / dw_k``).
    groups : sequence of int, optional
        Rows of each partition; None = one.
    widths : ndarray, shape (k,), optional
        Bin widths [rad/s] (needed with ``interleaved``).
    interleaved : sequence of int, optional
        Per partition, the M directions taking turns over neighbouring bins (1 = none;
        :func:`riser_cli.physics.sea_state.interleaved_directions`).

    Returns
    -------
    frequencies : ndarray, shape (u,)
        Distinct frequencies, increasing.
    folded : ndarray, shape (..., u)
    """
    density = np.asarray(density, dtype=float)
    sizes = [omega.size] if groups is None else [int(g) for g in groups]
    parts: list[tuple[np.ndarray, np.ndarray]] = []
    start = 0
    for size in sizes:
        w = omega[start : start + size]
        order = np.argsort(w, kind="stable")
        sorted_w = w[order]
        starts = np.flatnonzero(np.concatenate(([True], np.diff(sorted_w) > 0.0)))
        unique = sorted_w[starts]
        block = density[..., start : start + size]
        m = 1 if interleaved is None else int(interleaved[len(parts)])
        if unique.size == size and m > 1 and widths is not None:
            # one direction per bin: M neighbouring bins average to the spread sea
            dw = np.asarray(widths, dtype=float)[start : start + size][order]
            cuts = np.arange(0, size, m)
            weight = np.add.reduceat(dw, cuts)
            unique = np.add.reduceat(sorted_w * dw, cuts) / weight
            folded = np.add.reduceat(block[..., order] * dw, cuts, axis=-1) / weight
        elif unique.size == size:
            # distinct frequencies (a long-crested sea): the densities as they are
            folded = block[..., order].copy()
        else:
            folded = np.add.reduceat(block[..., order], starts, axis=-1)
        parts.append((unique, folded))
        start += size
    if len(parts) == 1:
        return parts[0]
    grid = np.unique(np.concatenate([u for u, _ in parts]))
    total = np.zeros(density.shape[:-1] + (grid.size,))
    for unique, folded in parts:
        flat = folded.reshape(-1, unique.size)
        interpolated = np.array([np.interp(grid, unique, row, left=0.0, right=0.0) for row in flat])
        total += interpolated.reshape(total.shape)
    return grid, total


def joint_angles(slope: np.ndarray, vessel_slope: np.ndarray, mean, omega, regular: bool, duration):
    """Mean and largest angle across the end connections (flex joints) [rad].

    At the top the joint turns by the riser's slope less the vessel's (``vessel_slope``, the
    slope of the vessel's vertical, (k, 2)); at the bottom the wellhead does not move, so the
    angle is the riser's slope. The largest value is the mean combined with the dynamic
    extreme as for the other totals (regular: over the cycle; random: ``|mean| + MPM``).

    Returns
    -------
    dict
        ``top_mean``, ``top_max``, ``bottom_mean``, ``bottom_max`` [rad].
    """
    out = {}
    for where, z, s0 in (
        ("top", slope[0] - vessel_slope, mean.slope[0]),
        ("bottom", slope[-1], mean.slope[-1]),
    ):
        mean_angle = float(np.hypot(s0[0], s0[1]))
        if regular:
            peak = float(max_over_cycle(s0[None, :], z[None, 0, :])[0])
        else:
            sigma, m0, m2, _ = principal_statistics(z[None], omega)
            extreme, _ = most_probable_maximum(sigma, m0, m2, duration)
            peak = mean_angle + float(extreme[0])
        out[f"{where}_mean"] = mean_angle
        out[f"{where}_max"] = peak
    return out
