"""The sea state as wave components: a regular wave, or a spectrum cut into components.

Shared by every dynamic solver (frequency domain, time domain, lumped mass): the case's
:class:`~riser_cli.model.environment.Waves` becomes arrays of angular frequency, amplitude,
phase, heading and wave number (``eta = sum a cos(w t + eps - k x . e_beta)``, see
:mod:`riser_cli.numerics.waves`). Spectra and their discretisation are in
:mod:`riser_cli.numerics.spectra`.
"""

from __future__ import annotations

import math
import threading
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from riser_cli.model.environment import Environment, Waves
from riser_cli.numerics import spectra
from riser_cli.numerics.waves import wave_number

#: Energy left out at each end of a spectrum when the case gives no period range [-].
TAIL_FRACTION = 5.0e-4
#: Points of the fine grid a spectrum is integrated on.
GRID_POINTS = 8001


@dataclass(frozen=True)
class WaveComponents:
    """Wave components of a sea state (arrays of one length, n = 1 for a regular wave).

    Attributes
    ----------
    omega : ndarray
        Angular frequencies [rad/s].
    amplitude : ndarray
        Amplitudes [m].
    phase : ndarray
        Phases eps [rad] (0 for a regular wave: eta = a cos(w t) at the origin).
    heading : ndarray
        Directions of travel [rad].
    k : ndarray
        Wave numbers [rad/m] in the water depth.
    bin_width : ndarray
        Width of each component's frequency bin [rad/s] (NaN for a regular wave).
    regular : bool
        True for a regular wave.
    """

    omega: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray
    heading: np.ndarray
    k: np.ndarray
    bin_width: np.ndarray
    regular: bool

    @property
    def elevation(self) -> np.ndarray:
        """Complex elevation amplitudes at the origin, ``a exp(i eps)`` [m]."""
        return self.amplitude * np.exp(1j * self.phase)

    @property
    def periods(self) -> np.ndarray:
        """Periods [s]."""
        return 2.0 * math.pi / self.omega

    @property
    def variance(self) -> float:
        """Variance of the elevation ``sum a^2 / 2`` [m^2]."""
        return float(np.sum(self.amplitude**2) / 2.0)


def spectral_density(waves: Waves, omega) -> np.ndarray:
    """S(w) [m^2 s/rad] of a spectrum sea state (not for a regular wave)."""
    if waves.type == "jonswap":
        return spectra.jonswap(omega, waves.height, waves.period, waves.gamma)
    if waves.type == "pierson_moskowitz":
        return spectra.pierson_moskowitz(omega, waves.height, waves.period)
    if waves.type == "spectrum_table":
        return spectra.table_spectrum(omega, waves.table_frequencies, waves.table_densities)
    raise ValueError(f"a {waves.type} wave has no spectrum")


def _wide_grid(waves: Waves) -> np.ndarray:
    if waves.type == "spectrum_table":
        return np.linspace(waves.table_frequencies[0], waves.table_frequencies[-1], 4 * GRID_POINTS)
    wp = 2.0 * math.pi / waves.period
    # below 0.3 wp the spectrum is below exp(-150) of its peak; above 20 wp lies 1e-5 of m0
    return np.linspace(0.3 * wp, 20.0 * wp, 4 * GRID_POINTS)


def frequency_range(waves: Waves) -> tuple[float, float]:
    """The angular frequencies [rad/s] a spectrum's components cover.

    ``waves.period_range`` when given, else the range that leaves :data:`TAIL_FRACTION` of
    the energy out at each end.
    """
    if waves.period_range is not None:
        t_short, t_long = waves.period_range
        return 2.0 * math.pi / t_long, 2.0 * math.pi / t_short
    grid = _wide_grid(waves)
    return spectra.energy_quantile_range(
        grid, spectral_density(waves, grid), TAIL_FRACTION, 1.0 - TAIL_FRACTION
    )


#: Spectrum grids of the last sea states (the case checks and the solver of one run, or the
#: samples of a batch, ask for the same sea state more than once).
_GRIDS: OrderedDict = OrderedDict()
_GRIDS_SIZE = 8
_GRIDS_LOCK = threading.Lock()


def spectrum_grid(waves: Waves) -> tuple[np.ndarray, np.ndarray]:
    """Fine grid over the components' range and S on it, ([rad/s], [m^2 s/rad]).

    Memoised on the (frozen) sea state; the arrays are read-only.
    """
    with _GRIDS_LOCK:
        hit = _GRIDS.get(waves)
        if hit is not None:
            _GRIDS.move_to_end(waves)
            return hit
    lo, hi = frequency_range(waves)
    grid = np.linspace(lo, hi, GRID_POINTS)
    density = spectral_density(waves, grid)
    grid.setflags(write=False)
    density.setflags(write=False)
    with _GRIDS_LOCK:
        _GRIDS[waves] = (grid, density)
        while len(_GRIDS) > _GRIDS_SIZE:
            _GRIDS.popitem(last=False)
    return grid, density


def wave_components(waves: Waves, environment: Environment) -> WaveComponents:
    """The components of ``waves`` in ``environment``'s water depth.

    A regular wave is one component of amplitude H/2 and phase 0. A spectrum is discretised by
    ``waves.discretisation`` into ``waves.components`` components with the phases of
    :func:`riser_cli.numerics.spectra.random_phases` for ``waves.seed``.
    """
    g, h = environment.gravity, environment.water_depth
    if waves.type == "regular":
        omega = np.array([2.0 * math.pi / waves.period])
        return WaveComponents(
            omega=omega,
            amplitude=np.array([waves.height / 2.0]),
            phase=np.zeros(1),
            heading=np.full(1, waves.heading),
            k=wave_number(omega, h, g),
            bin_width=np.full(1, np.nan),
            regular=True,
        )
    grid, density = spectrum_grid(waves)
    omega, amplitude, edges = spectra.discretise(
        grid, density, waves.components, waves.discretisation
    )
    return WaveComponents(
        omega=omega,
        amplitude=amplitude,
        phase=spectra.random_phases(waves.components, waves.seed),
        heading=np.full(omega.size, waves.heading),
        k=wave_number(omega, h, g),
        bin_width=np.diff(edges),
        regular=False,
    )


def table_height_and_period(frequencies, densities) -> tuple[float, float]:
    """Hs = 4 sqrt(m0) [m] and the peak period [s] of a tabulated spectrum [rad/s, m^2 s/rad]."""
    w = np.asarray(frequencies, dtype=float)
    s = np.asarray(densities, dtype=float)
    m0 = spectra.spectral_moment(w, s, 0)
    peak = float(w[int(np.argmax(s))])
    return 4.0 * math.sqrt(max(m0, 0.0)), 2.0 * math.pi / peak if peak > 0 else math.inf
