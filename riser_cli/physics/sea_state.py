"""The sea state as wave components: a regular wave, a spectrum cut into components, or the
Fourier components of a wave elevation record.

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
from dataclasses import dataclass, replace

import numpy as np

from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.environment import Environment, Waves
from riser_cli.numerics import spectra, spreading, wave_record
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
    """S(w) [m^2 s/rad] of a spectrum sea state (not for a regular wave or a record)."""
    if waves.type == "jonswap":
        return spectra.jonswap(omega, waves.height, waves.period, waves.gamma)
    if waves.type == "pierson_moskowitz":
        return spectra.pierson_moskowitz(omega, waves.height, waves.period)
    if waves.type == "spectrum_table":
        return spectra.table_spectrum(omega, waves.table_frequencies, waves.table_densities)
    if waves.type == "combined":
        # independent partitions: their (omnidirectional) densities add
        return np.sum([spectral_density(p, omega) for p in waves.partitions], axis=0)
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
    the energy out at each end (a record: all its Fourier frequencies below the Nyquist one).
    """
    if waves.type == "combined":
        ranges = [frequency_range(p) for p in waves.partitions]
        return min(r[0] for r in ranges), max(r[1] for r in ranges)
    if waves.period_range is not None:
        t_short, t_long = waves.period_range
        return 2.0 * math.pi / t_long, 2.0 * math.pi / t_short
    if waves.type == "record":
        # every Fourier component of the record: the record's leakage spreads a little energy
        # over all frequencies, so an energy quantile would cut real waves along with it
        omega, _, _ = _record_fourier(waves)
        return float(omega[0]), float(omega[-1])
    grid = _wide_grid(waves)
    return spectra.energy_quantile_range(
        grid, spectral_density(waves, grid), TAIL_FRACTION, 1.0 - TAIL_FRACTION
    )


def record_taper(waves: Waves) -> float:
    """Taper duration [s] at each end of a record: ``waves.record_taper``, or two mean periods
    but at most a tenth of the record."""
    if waves.record_taper is not None:
        return float(waves.record_taper)
    t = waves.record_time
    span = float(t[-1] - t[0])
    period = waves.period if math.isfinite(waves.period) else 0.0
    return min(2.0 * period, 0.1 * span)


def _record_fourier(waves: Waves) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """All Fourier components of a record, tapered at its ends
    (:func:`riser_cli.numerics.wave_record.taper`, :func:`~riser_cli.numerics.wave_record.
    record_components`), their phases referred to time zero at the first sample."""
    dt = wave_record.uniform_step(np.asarray(waves.record_time))
    tapered = wave_record.taper(waves.record_elevation, dt, record_taper(waves))
    omega, amplitude, phase, _ = wave_record.record_components(tapered, dt)
    return omega, amplitude, phase


#: Spectrum grids of the last sea states (the case checks and the solver of one run, or the
#: samples of a batch, ask for the same sea state more than once).
_GRIDS: OrderedDict = OrderedDict()
_GRIDS_SIZE = 8
_GRIDS_LOCK = threading.Lock()


def spectrum_grid(waves: Waves) -> tuple[np.ndarray, np.ndarray]:
    """Fine grid over the components' range and S on it, ([rad/s], [m^2 s/rad]).

    A record gives its Fourier frequencies in the range and its periodogram ``a^2 / (2 dw)``.
    A spectrum's grid is memoised on the (frozen) sea state; the arrays are read-only.
    """
    if waves.type == "record":
        lo, hi = frequency_range(waves)
        omega, amplitude, _ = _record_fourier(waves)
        keep = (omega >= lo) & (omega <= hi)
        return omega[keep], wave_record.periodogram(amplitude, omega)[keep]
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
    :func:`riser_cli.numerics.spectra.random_phases` for ``waves.seed``; with
    ``waves.spreading`` each is split into its directions (:func:`_spectrum_components`). A
    combined sea concatenates its partitions' components. A record gives its Fourier
    components (the FFT form of the linear filter of OTC 5531 eqs 12-13,
    :mod:`riser_cli.numerics.wave_record`) in :func:`frequency_range`.
    """
    g, h = environment.gravity, environment.water_depth
    if waves.type == "record":
        lo, hi = frequency_range(waves)
        omega, amplitude, phase = _record_fourier(waves)
        keep = (omega >= lo) & (omega <= hi) & (amplitude > 0.0)
        dw = float(omega[1] - omega[0]) if omega.size > 1 else math.nan
        return WaveComponents(
            omega=omega[keep],
            amplitude=amplitude[keep],
            phase=phase[keep],
            heading=np.full(int(keep.sum()), waves.heading),
            k=wave_number(omega[keep], h, g),
            bin_width=np.full(int(keep.sum()), dw),
            regular=False,
        )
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
    if waves.type == "combined":
        parts = [_spectrum_components(p, environment, i) for i, p in enumerate(waves.partitions)]
        return WaveComponents(
            omega=np.concatenate([c.omega for c in parts]),
            amplitude=np.concatenate([c.amplitude for c in parts]),
            phase=np.concatenate([c.phase for c in parts]),
            heading=np.concatenate([c.heading for c in parts]),
            k=np.concatenate([c.k for c in parts]),
            bin_width=np.concatenate([c.bin_width for c in parts]),
            regular=False,
        )
    return _spectrum_components(waves, environment, 0)


def partition_rows(waves: Waves | None) -> tuple[int, ...] | None:
    """Rows of :func:`wave_components` per partition of a combined sea (None otherwise)."""
    if waves is None or waves.type != "combined":
        return None
    return tuple(
        p.components * (1 if p.spreading is None else p.spreading.directions)
        for p in waves.partitions
    )


def interleaved_directions(waves: Waves | None) -> tuple[int, ...]:
    """Per partition (one entry for a single sea), the number M of directions that take turns
    over neighbouring frequency bins (``frequencies: distinct``), 1 where the directions share
    frequencies or the sea is long-crested: M neighbouring bins together are the spread sea
    at their frequency (:func:`riser_cli.solvers.frequency_domain.response.fold_directions`)."""
    if waves is None:
        return ()
    parts = waves.partitions if waves.type == "combined" else (waves,)
    return tuple(
        int(p.spreading.directions)
        if p.spreading is not None and p.spreading.frequencies == "distinct"
        else 1
        for p in parts
    )


def _partition_phases(n: int, seed: int, index: int) -> np.ndarray:
    """Phases of partition ``index`` of a combined sea: the sea's own for the first (so a sea of
    one partition is the long-crested sea), an independent PCG64 stream for the others (two
    partitions with the same seed must not share phases)."""
    if index == 0:
        return spectra.random_phases(n, seed)
    raw = np.random.PCG64(np.random.SeedSequence([seed, index])).random_raw(n)
    return (
        2.0 * math.pi * (np.asarray(raw, dtype=np.uint64) >> np.uint64(11)).astype(float) * 2.0**-53
    )


def _spectrum_components(waves: Waves, environment: Environment, index: int) -> WaveComponents:
    """Components of one spectrum, spread over ``waves.spreading.directions`` = M directions.

    Each of the ``components`` x M components carries 1/M of the energy of a frequency
    component (``a_ij = sqrt(2 S dw D dtheta)`` with ``D dtheta = 1/M``), at the directions of
    :func:`riser_cli.numerics.spreading.discretise_directions` about ``waves.heading``, with
    independent random phases.

    ``frequencies: distinct`` (default): the spectrum is discretised into ``components`` x M
    bins and the M directions take turns over them (fine bin ``i M + r`` gets direction
    ``(r + i) mod M``: every direction spans the whole spectrum, and the directions within a
    group of M neighbouring bins all differ), so no two components share a frequency: a time
    history is then ergodic (its variance tends to the sea's as the record grows).
    ``frequencies: shared``: each frequency component is split into M components of its own
    frequency and bin (amplitude ``a / sqrt(M)``); the directions at one frequency then add
    coherently in a time history, whose variance depends on their phases however long the
    record (a non-ergodic realisation; the ensemble statistics, and the frequency domain's,
    are those of the sea).
    """
    g, h = environment.gravity, environment.water_depth
    grid, density = spectrum_grid(waves)
    spread = waves.spreading
    m = 1 if spread is None else int(spread.directions)
    n = waves.components
    distinct = spread is not None and spread.frequencies == "distinct" and m > 1
    omega, amplitude, edges = spectra.discretise(
        grid, density, n * m if distinct else n, waves.discretisation
    )
    width = np.diff(edges)
    if m == 1:
        heading = np.full(omega.size, waves.heading)
    else:
        assert spread is not None
        offsets = spreading.discretise_directions(
            spread.type,
            spread.exponent,
            m,
            spread.discretisation,
            spread.max_angle,
            seed=waves.seed if spread.seed is None else spread.seed,
            draws=n,
            stream=index,
        )
        table = np.broadcast_to(offsets, (n, m))
        if distinct:
            group, r = np.divmod(np.arange(n * m), m)
            heading = waves.heading + table[group, (r + group) % m]
        else:
            heading = waves.heading + table.reshape(-1)
            omega, amplitude, width = (
                np.repeat(omega, m),
                np.repeat(amplitude / math.sqrt(m), m),
                np.repeat(width, m),
            )
    return WaveComponents(
        omega=omega,
        amplitude=amplitude,
        phase=_partition_phases(omega.size, waves.seed, index),
        heading=heading,
        k=wave_number(omega, h, g),
        bin_width=width,
        regular=False,
    )


def table_height_and_period(frequencies, densities) -> tuple[float, float]:
    """Hs = 4 sqrt(m0) [m] and the peak period [s] of a tabulated spectrum [rad/s, m^2 s/rad]."""
    w = np.asarray(frequencies, dtype=float)
    s = np.asarray(densities, dtype=float)
    m0 = spectra.spectral_moment(w, s, 0)
    peak = float(w[int(np.argmax(s))])
    return 4.0 * math.sqrt(max(m0, 0.0)), 2.0 * math.pi / peak if peak > 0 else math.inf


#: Half-overlapping Welch segments of the spectrum estimate of a record (Welch 1967).
RECORD_SPECTRUM_SEGMENTS = 8


def record_spectrum(waves: Waves) -> Waves:
    """A record's spectrum estimate as a ``spectrum_table`` sea state, for the frequency domain.

    Welch's averaged periodogram of the record (:func:`riser_cli.numerics.wave_record.
    welch_spectrum`, :data:`RECORD_SPECTRUM_SEGMENTS` half-overlapping Hann segments), its Hs
    = 4 sqrt(m0) and peak period from the table; heading, components, seed, discretisation
    and period range are the record's. The phases of the record are lost: the frequency
    domain analyses a random sea with the record's spectrum, not the record.
    """
    dt = wave_record.uniform_step(np.asarray(waves.record_time))
    omega, density = wave_record.welch_spectrum(
        waves.record_elevation, dt, RECORD_SPECTRUM_SEGMENTS
    )
    height, period = table_height_and_period(omega, density)
    return replace(
        waves,
        type="spectrum_table",
        height=height,
        period=period,
        table_frequencies=tuple(float(w) for w in omega),
        table_densities=tuple(float(s) for s in density),
        record_time=(),
        record_elevation=(),
    )


def record_spectrum_warning(waves: Waves, source: str) -> Diagnostic:
    """The warning of an analysis that uses a record's spectrum instead of the record."""
    return Diagnostic(
        "wave-record-as-spectrum",
        f"the wave record ({waves.record_source or 'inline'}) is analysed through its spectrum "
        f"estimate (Welch, {RECORD_SPECTRUM_SEGMENTS} segments): a random sea with the "
        "record's spectrum, not the record itself",
        "This warning appears because a frequency-domain analysis needs a spectrum; the "
        "record's phases (the order of its waves) are not used. Run the time_domain or "
        "lumped_mass analysis for the response to the record itself.",
        source=source,
    )


def record_repeat_warning(waves: Waves | None, duration: float, source: str) -> Diagnostic | None:
    """A wave record shorter than the simulation repeats itself (the filter takes it as
    periodic); None when it does not (or the sea is no record)."""
    if waves is None or waves.type != "record":
        return None
    t = waves.record_time
    span = (t[-1] - t[0]) * len(t) / max(len(t) - 1, 1)
    if duration <= span:
        return None
    return Diagnostic(
        "wave-record-repeats",
        f"the wave record lasts {span:.6g} s and the simulation {duration:.6g} s; "
        "the record repeats after its end",
        "This warning appears because the record's Fourier components (the FFT form of the "
        "linear filter, OTC 5531 eqs 12-13) make a periodic sea; give a longer record.",
        source=source,
    )
