"""Wave kinematics from a wave elevation record by linear filtering (kernel).

van den Boom, Dekker & van Elsacker (OTC 5531, 1987, eqs 12-13) obtain the water particle
velocity and acceleration at a point from a measured or synthetic elevation record zeta(t) at
a reference point as the output of a linear filter (a first-order Volterra series):

    v(t) = integral h_v(tau) zeta(t - tau) d tau,                                  (eq 12)
    h_v(tau) = 1 / (2 pi) integral H_v(w) exp(i w tau) dw,                          (eq 13)

with H_v(w) the linear (Airy) transfer function from the elevation at the reference point to
the kinematic quantity at the point, e.g. ``w cosh(k (z + h)) / sinh(k h) exp(-i k x)`` for
the horizontal velocity at distance x down-wave and elevation z, and
``i w sinh(k (z + h)) / sinh(k h) exp(-i k x)`` for the vertical one (at MWL ``i w``: the time
derivative of the elevation, the kinematic free-surface condition), with ``q(t) = Re[Q
exp(i w t)]`` as in :mod:`riser_cli.numerics.waves`.

The FFT equivalent used here: a record of N samples at a step dt is a Fourier series of N/2
components at ``w_m = 2 pi m / (N dt)`` (:func:`record_components`); multiplying each
component by H(w_m) and summing is the convolution of eq 12 with the record taken as periodic
(:func:`filter_record` does exactly that on the sample times, :func:`impulse_response` gives the
h of eq 13). The solvers evaluate the same components at any time and point
(:class:`riser_cli.numerics.waves.AiryField`), which is the filter's output interpolated
with the record's own band limit.

Edge effects. The record is first brought smoothly to zero at both ends (:func:`taper`), so
that its periodic extension has no jump (whose leakage would otherwise load every frequency up
to the Nyquist one with spurious energy). The filter is not causal (h_v(tau) is nonzero for tau < 0: the velocity under a
crest leads nothing and lags nothing) and at a point away from the reference the waves arrive
later (a dispersive delay x / c_g), so the output near the start and the end of the record
depends on elevations outside it. The periodic extension fills them in with the other end of
the record; the kinematics are then wrong over about the impulse response's length (a few of
the shortest periods at the reference point, plus x / c_g away from it) at both ends. The
record must therefore start a while before the part of the simulation that matters (the
build-up ramp covers the first part) and last beyond its end.
"""

from __future__ import annotations

import math

import numpy as np


def uniform_step(time: np.ndarray, rtol: float = 1.0e-3) -> float:
    """The sampling step of a record [s], or raises ValueError when it is not uniform.

    Accepts steps that differ from their mean by less than ``rtol`` of it (records written
    with rounded times).
    """
    t = np.asarray(time, dtype=float)
    if t.size < 2:
        raise ValueError("a record needs at least two samples")
    steps = np.diff(t)
    if np.any(steps <= 0.0):
        raise ValueError("the record's times must increase")
    dt = float((t[-1] - t[0]) / (t.size - 1))
    if np.max(np.abs(steps - dt)) > rtol * dt:
        raise ValueError(
            f"the record is not sampled uniformly (steps from {steps.min():.6g} s to "
            f"{steps.max():.6g} s)"
        )
    return dt


def record_components(elevation, dt: float):
    """Fourier components of an elevation record: ``zeta(t) = mean + sum a cos(w t + eps)``.

    Parameters
    ----------
    elevation : array_like, shape (N,)
        Samples [m] at ``t = n dt`` (n = 0..N-1; time zero at the first sample).
    dt : float
        Sampling step [s].

    Returns
    -------
    omega, amplitude, phase : ndarray, shape (M,)
        ``w_m = 2 pi m / (N dt)`` for m = 1..M, M = N // 2 [rad/s], [m], [rad]. The mean is
        left out (it is taken as the mean water level); for an even N the last component is
        the Nyquist term, ``a cos(pi t / dt + eps)`` with eps 0 or pi, so that the components
        reproduce every sample exactly.
    mean : float
        Mean of the record [m].
    """
    z = np.asarray(elevation, dtype=float)
    n = z.size
    mean = float(np.mean(z))
    spectrum = np.fft.rfft(z - mean)
    m = n // 2
    coeff = spectrum[1 : m + 1]
    amplitude = 2.0 * np.abs(coeff) / n
    if n % 2 == 0:
        amplitude[-1] *= 0.5  # the Nyquist coefficient is not doubled
    omega = 2.0 * math.pi * np.arange(1, m + 1) / (n * dt)
    return omega, amplitude, np.angle(coeff), mean


def taper(elevation, dt: float, duration: float) -> np.ndarray:
    """The record less its mean, brought smoothly to zero over ``duration`` [s] at each end.

    A cosine (Tukey) taper: ``(1 - cos(pi t / duration)) / 2`` over the first ``duration`` and
    its mirror image over the last. Without it the periodic extension of the FFT joins the
    record's end to its start with a jump, whose leakage spreads over every frequency up to
    the Nyquist one; near the surface, where short components do not decay, that leakage
    becomes large spurious accelerations (about 14 % of their standard deviation at MWL for
    a 0.25 s record; 4e-6 with a taper of one peak period). The tapered ends are inside the
    edge zone, where the kinematics are not the record's anyway.
    """
    z = np.asarray(elevation, dtype=float)
    out = z - np.mean(z)
    m = min(int(round(duration / dt)), z.size // 2)
    if m > 0:
        ramp = 0.5 * (1.0 - np.cos(math.pi * np.arange(m) / m))
        out[:m] *= ramp
        out[z.size - m :] *= ramp[::-1]
    return out


def periodogram(amplitude, omega) -> np.ndarray:
    """One-sided spectral density estimate ``a^2 / (2 dw)`` [m^2 s/rad] of record components."""
    w = np.asarray(omega, dtype=float)
    dw = w[1] - w[0] if w.size > 1 else 1.0
    return np.asarray(amplitude, dtype=float) ** 2 / (2.0 * dw)


def filter_record(elevation, dt: float, transfer) -> np.ndarray:
    """Output of the linear filter of OTC 5531 eq 12 on the sample times, by FFT.

    Parameters
    ----------
    elevation : array_like, shape (N,)
        Elevation record at the reference point [m] (its mean is removed first).
    dt : float
        [s].
    transfer : callable
        ``transfer(omega) -> complex array``, the transfer function H(w) from the elevation
        to the output, for ``omega`` >= 0 [rad/s] (H(-w) = conj H(w) for a real output).

    Returns
    -------
    ndarray, shape (N,)
        The output at the sample times (the record taken as periodic; module docstring).
    """
    z = np.asarray(elevation, dtype=float)
    n = z.size
    spectrum = np.fft.rfft(z - np.mean(z))
    omega = 2.0 * math.pi * np.fft.rfftfreq(n, dt)
    h = np.asarray(transfer(omega), dtype=complex)
    h[0] = 0.0
    if n % 2 == 0:
        # the Nyquist term of a real signal is real: keep the real part of H there
        h[-1] = h[-1].real
    return np.fft.irfft(spectrum * h, n)


def impulse_response(transfer, dt: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Impulse response h(tau) of OTC 5531 eq 13, sampled at dt over n points [unit/(m s)].

    Returns the lags ``tau`` (centred on zero) [s] and h on them; ``sum h(tau) zeta(t - tau) dt``
    is eq 12. At zero frequency, where the wave number vanishes and a transfer function may be
    undefined, H takes its value at the first frequency (in finite depth the horizontal
    velocity of long waves tends to ``sqrt(g / h) zeta``, not zero).
    """
    omega = 2.0 * math.pi * np.fft.rfftfreq(n, dt)
    h = np.asarray(transfer(omega), dtype=complex)
    h[0] = h[1].real if n > 2 else h[0].real
    if n % 2 == 0:
        h[-1] = h[-1].real
    response = np.fft.fftshift(np.fft.irfft(h, n)) / dt
    tau = (np.arange(n) - n // 2) * dt
    return tau, response


def welch_spectrum(elevation, dt: float, segments: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """One-sided spectral density of a record by Welch's method (Welch 1967).

    The record (less its mean) is cut into ``segments`` segments of equal length overlapping
    by half, each multiplied by a Hann window, its periodogram scaled by the window's power
    (``sum w^2``) so that the estimate keeps the variance; the segments' periodograms are
    averaged. Averaging K half-overlapping Hann segments cuts the estimate's variance to
    about 1 / (0.53 K) of a single periodogram's (Welch 1967 Table 1, 50 % overlap), at the
    price of a frequency resolution ``2 pi / (segment length)``.

    Parameters
    ----------
    elevation : array_like, shape (N,)
        Samples [m], uniformly spaced.
    dt : float
        Sampling step [s].
    segments : int
        Number of half-overlapping segments K (the segment holds ``2 N / (K + 1)`` samples).

    Returns
    -------
    omega : ndarray
        Angular frequencies ``2 pi m / (L dt)``, m = 1 .. L/2, of a segment of L samples
        [rad/s].
    density : ndarray
        S(w) [m^2 s/rad]; ``sum S dw`` is the record's variance (to the window's leakage).

    Examples
    --------
    A sine of amplitude 1 m keeps its variance 1/2 m^2:

    >>> import numpy as np
    >>> t = np.arange(4096) * 0.25
    >>> w, s = welch_spectrum(np.cos(2 * np.pi * t / 8.0), 0.25)
    >>> round(float(np.sum(s) * (w[1] - w[0])), 3)
    0.5
    """
    z = np.asarray(elevation, dtype=float)
    z = z - z.mean()
    n = z.size
    length = max(8, min(n, int(2 * n / (segments + 1))))
    step = max(1, length // 2)
    window = 0.5 * (1.0 - np.cos(2.0 * math.pi * np.arange(length) / length))
    power = float(np.sum(window**2))
    starts = range(0, n - length + 1, step)
    total = np.zeros(length // 2 + 1)
    count = 0
    for start in starts:
        coeff = np.fft.rfft(z[start : start + length] * window)
        total += np.abs(coeff) ** 2
        count += 1
    # one-sided density in rad/s: |X|^2 dt / (pi sum w^2) (twice the two-sided, over 2 pi)
    density = total / count * dt / (math.pi * power)
    omega = 2.0 * math.pi * np.arange(length // 2 + 1) / (length * dt)
    if length % 2 == 0:
        density[-1] *= 0.5  # the Nyquist bin is not doubled
    return omega[1:], density[1:]
