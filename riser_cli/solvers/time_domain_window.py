"""The statistics window of a time-domain run: the decay of the start-up transient.

A time-domain run starts from the static state and ramps the loads on; whatever the ramp does
not match of the steady response is a free vibration of the riser, damped only by the drag
(and any structural damping). Statistics taken before it has decayed measure the start, not
the response. This module estimates how long the free vibration takes to decay, for the
default statistics start, and checks afterwards whether the window still holds a transient.

Decay estimate (:func:`decay_estimate`): the lowest modes of the riser (the beam elements of
the time domain on a coarse mesh, eigenvalues of ``K phi = w^2 M phi``) and their damping
ratios ``zeta_n = phi_n^T C phi_n / (2 w_n phi_n^T M phi_n)`` (mass-normalised modes), with C
the Rayleigh structural damping plus the drag linearised about the steady response: the
frequency-domain ``fe`` solver's converged equivalent linearisation (Lorentz for a regular
load, Borgman for a random sea, the current as the mean flow; its in-line component ``e^T G e``
as Kirk, Etok & Cooper 1979 eq 45 take the in-line damping of each mode). A free vibration of
mode n decays as ``exp(-zeta_n w_n t)``, to 1 % after ``t_n = ln(100) / (zeta_n w_n)``
(overdamped, ``zeta_n > 1``: at the slower rate ``w_n (zeta_n - sqrt(zeta_n^2 - 1))``). The
modes counted are those whose frequency lies within a factor 2 of the load frequencies (and
the nearest to each): those the ramped loads excite.

For a small free vibration on top of a harmonic response the tangent of the drag,
``<d(|u| u)/du> = (4 / pi) |U~|`` in one dimension, damps more than Lorentz's secant
``8 / (3 pi) |U~|`` (factor 1.5); in a random sea the two are the same (Borgman's is the mean
tangent). So the estimate is long rather than short (conservative).

When the frequency domain cannot analyse the case (or the loads come from outside the case),
the drag is linearised about the current alone (tangent ``2 |U|``: the exact damping of a small
motion in a steady flow) and the riser's own motion is ignored: longer still.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse.linalg

from riser_cli.model.analyses import FrequencyDomainSettings, MeshSettings, TimeDomainSettings
from riser_cli.model.case import Case
from riser_cli.physics.dynamic_model import MorisonLoads, build_spatial_model
from riser_cli.physics.mesh import build_mesh
from riser_cli.physics.properties import discretise

#: Elements of the coarse mesh the decay is estimated on (the lowest modes and a smooth drag).
ESTIMATE_ELEMENTS = 100
#: The transient has decayed when its amplitude is this fraction of its start [-].
DECAY_FRACTION = 0.01
#: Modes whose frequency lies in [w_min / BAND, BAND w_max] of the load frequencies count,
#: and the mode nearest to each load frequency.
BAND = 2.0
#: The decay time is capped at this many longest load periods ...
CAP_PERIODS = 50.0
#: ... or at this time without a load period [s].
CAP_WITHOUT_PERIOD = 500.0
#: Shift of the Lanczos iteration [rad^2/s^2]: slightly below zero, so that a riser without
#: stiffness against a rigid motion (K singular) still factorises.
SHIFT = -1.0e-6
#: Relative difference of the first and last thirds of the window that flags a transient [-].
TRANSIENT_TOLERANCE = 0.03
#: Quantities of the histories compared in the transient check, with the range below which
#: a quantity counts as still (a riser at rest in its static state moves by round-off only):
#: 0.1 mm, 1e-5 rad, 1 kPa.
CHECKED_QUANTITIES = {
    "displacement_x": 1.0e-4,
    "displacement_y": 1.0e-4,
    "angle": 1.0e-5,
    "bending_stress": 1.0e3,
}


@dataclass(frozen=True)
class DecayEstimate:
    """Decay of the start-up transient to :data:`DECAY_FRACTION`.

    Attributes
    ----------
    time : float
        Estimated decay time [s] (the longest of the modes counted; inf when undamped).
    capped_time : float
        ``time`` limited to the cap [s].
    cap : float
        The cap [s] (:data:`CAP_PERIODS` longest load periods).
    natural_periods, damping_ratios, decay_times : ndarray
        Per mode counted: period [s], damping ratio [-], decay time [s].
    drag : str
        ``frequency_domain`` (the linearisation of the steady response) or ``current`` (the
        current alone, the fallback).
    """

    time: float
    capped_time: float
    cap: float
    natural_periods: np.ndarray
    damping_ratios: np.ndarray
    decay_times: np.ndarray
    drag: str

    @property
    def capped(self) -> bool:
        """True when the cap binds."""
        return self.time > self.cap


def _drag_tangent_nodes(case: Case, nodes: np.ndarray, use_frequency_domain: bool):
    """In-line linearised drag factor g [m/s] at ``nodes`` (drag per length ``c0 g u``)."""
    if use_frequency_domain:
        # imported here: the frequency domain is only needed for the default window
        from riser_cli.solvers.frequency_domain import solve_frequency_domain

        try:
            fd = solve_frequency_domain(
                case,
                FrequencyDomainSettings(
                    mesh=MeshSettings(elements=ESTIMATE_ELEMENTS), methods=("fe",)
                ),
            )
        except (ValueError, ArithmeticError, np.linalg.LinAlgError):
            # a case the frequency domain refuses (FrequencyDomainError is a ValueError) or
            # whose drag iteration does not converge: the fallback
            fd = None
        if fd is not None:
            m = fd.methods[0]
            e = fd.problem.in_line
            g = np.einsum("a,nab,b->n", e, m.tensor, e)
            return np.interp(nodes, fd.problem.nodes, g), "frequency_domain"
    return None, "current"


def decay_estimate(
    case: Case,
    settings: TimeDomainSettings,
    rayleigh: tuple[float, float],
    load_periods: list[float],
    use_frequency_domain: bool = True,
) -> DecayEstimate:
    """Time for the start-up free vibration to decay to 1 % (module docstring).

    Parameters
    ----------
    case : Case
    settings : TimeDomainSettings
        The spatial method is not used: the estimate is on beam elements.
    rayleigh : (float, float)
        Structural damping ``C_s = a M + b K``: a [1/s], b [s].
    load_periods : list of float
        Periods of the loading [s]: choose the modes and the cap.
    use_frequency_domain : bool
        Linearise the drag about the frequency domain's steady response (False: about the
        current alone, e.g. when the loads come from outside the case).

    Returns
    -------
    DecayEstimate
        ``t_n = ln(1 / DECAY_FRACTION) / (zeta_n w_n)`` (Clough & Penzien 1993: the free
        vibration of a damped mode decays as ``exp(-zeta w t)``), the longest over the modes
        counted.
    """
    riser, env = case.riser, case.environment
    line = discretise(riser, env, build_mesh(riser, MeshSettings(elements=ESTIMATE_ELEMENTS)))
    model = build_spatial_model(riser, env, line, "finite_element")
    loads = MorisonLoads(riser, env, line)
    f = model.free
    m_ff = model.mass.tocsr()[f][:, f].tocsc()
    k_ff = model.stiffness.tocsr()[f][:, f].tocsc()
    freqs = np.array([2.0 * math.pi / p for p in load_periods if p > 0.0 and math.isfinite(p)])
    highest = BAND * float(freqs.max()) if freqs.size else 0.0
    omega, phi = _lowest_modes(k_ff, m_ff, highest)

    g_nodes, drag = _drag_tangent_nodes(case, line.mesh.nodes, use_frequency_domain)
    current = np.hypot(loads.current_nodes[:, 0], loads.current_nodes[:, 1])
    tangent = 2.0 * current  # d(|u| u)/du about a steady flow U
    if g_nodes is not None:
        g = g_nodes
    else:
        g = tangent
    g_ends = np.maximum(g, 0.0)[loads.end_nodes]
    c_ends = 0.5 * loads.density * loads.drag_coefficient * loads.drag_diameter * g_ends
    c_nodes = np.zeros(model.n_dofs)
    trans = model.translation_dofs
    c_nodes[trans] = np.asarray(model.load_map[trans] @ c_ends).ravel()
    c_f = c_nodes[f]
    a_r, b_r = rayleigh
    # drag (lumped on the translations) plus Rayleigh: a + b w^2 on mass-normalised modes
    zeta = (np.einsum("i,ij,ij->j", c_f, phi, phi) + a_r + b_r * omega**2) / (2.0 * omega)

    if freqs.size:
        chosen = (omega >= freqs.min() / BAND) & (omega <= BAND * freqs.max())
        for w in freqs:
            chosen[int(np.argmin(np.abs(omega - w)))] = True
        cap = CAP_PERIODS * (2.0 * math.pi / freqs.min())
    else:
        chosen = np.zeros(omega.size, dtype=bool)
        chosen[: min(2, omega.size)] = True
        cap = CAP_WITHOUT_PERIOD
    zeta, omega = zeta[chosen], omega[chosen]
    # the slower root of s^2 + 2 zeta w s + w^2: zeta w underdamped, w (zeta - sqrt(zeta^2 - 1))
    # overdamped (a heavily damped mode creeps back rather than ringing)
    rate = omega * np.where(zeta <= 1.0, zeta, zeta - np.sqrt(np.maximum(zeta**2 - 1.0, 0.0)))
    with np.errstate(divide="ignore"):
        times = np.where(rate > 0.0, math.log(1.0 / DECAY_FRACTION) / rate, math.inf)
    longest = float(times.max()) if times.size else 0.0
    return DecayEstimate(
        time=longest,
        capped_time=min(longest, cap),
        cap=cap,
        natural_periods=2.0 * math.pi / omega,
        damping_ratios=zeta,
        decay_times=times,
        drag=drag,
    )


def _lowest_modes(k_ff, m_ff, highest: float, first: int = 12):
    """Modes (w [rad/s], mass-normalised shapes) from the lowest up past ``highest`` [rad/s]
    (at least two; shift-invert Lanczos about zero, more modes until the band is covered)."""
    n = k_ff.shape[0]
    count = min(first, n - 2)
    while True:
        omega2, phi = scipy.sparse.linalg.eigsh(k_ff, k=count, M=m_ff, sigma=SHIFT, which="LM")
        order = np.argsort(omega2)
        omega2, phi = omega2[order], phi[:, order]
        if omega2[-1] > highest**2 or count >= n - 2:
            break
        count = min(2 * count, n - 2)
    keep = omega2 > 0.0
    return np.sqrt(omega2[keep]), phi[:, keep]


@dataclass(frozen=True)
class TransientCheck:
    """First and last thirds of the statistics window compared (:func:`transient_check`).

    Attributes
    ----------
    difference : float
        Largest relative difference of a quantity's measure between the two thirds [-].
    tolerance : float
        The difference above which the window is taken to hold a transient [-].
    quantity : str
        The quantity with the largest difference.
    arc_length : float
        Its station [m].
    measure : str
        ``range`` (periodic loading) or ``standard deviation`` (a random sea).
    """

    difference: float
    tolerance: float
    quantity: str
    arc_length: float
    measure: str

    @property
    def transient(self) -> bool:
        """True when the window still holds a transient."""
        return self.difference > self.tolerance


def _zero_crossing_period(values: np.ndarray, dt: float) -> float:
    """Mean up-crossing period of a record about its mean [s] (inf without crossings)."""
    x = values - values.mean()
    ups = np.count_nonzero((x[:-1] < 0.0) & (x[1:] >= 0.0))
    return values.size * dt / ups if ups else math.inf


def _measures(h: np.ndarray, first: slice, last: slice, random: bool, block: int = 256):
    """Per column of ``h``: the measure over ``first`` and over ``last`` (standard deviation or
    range), by blocks of columns (small temporaries)."""
    n = h.shape[1]
    a, b = np.empty(n), np.empty(n)
    for c in range(0, n, block):
        cols = slice(c, min(c + block, n))
        for part, out in ((first, a), (last, b)):
            x = h[part, cols]
            out[cols] = x.std(axis=0) if random else x.max(axis=0) - x.min(axis=0)
    return a, b


def transient_check(
    times: np.ndarray,
    histories: dict[str, np.ndarray],
    arc_lengths: np.ndarray,
    start: float,
    end: float,
    random: bool,
) -> TransientCheck | None:
    """Compare the first and the last thirds of the statistics window at the history stations.

    Periodic loading: the range (max - min) of each quantity of :data:`CHECKED_QUANTITIES` at
    each station in the two thirds; a steady response repeats every period, so they agree
    once the free vibration has decayed. A random sea: the standard deviations, with the
    tolerance widened to three standard errors of the difference of two estimates over a
    third (for N = third / T_z response cycles, the relative standard error of a standard
    deviation is about ``1 / sqrt(2 N)``, of the difference of two ``1 / sqrt(N)``). The
    difference is relative to the largest measure of the quantity over the stations (a
    station that barely moves does not count, nor a quantity whose range stays below the
    round-off floor of :data:`CHECKED_QUANTITIES`; a quarter of it for a standard deviation).
    None when the window is too short to split or nothing moves.
    """
    # slices, not masks: the histories of every node over a storm are large (no copies)
    i0 = int(np.searchsorted(times, start - 1e-9, side="left"))
    i1 = int(np.searchsorted(times, end + 1e-9, side="right"))
    if i1 - i0 < 12:
        return None
    t0, t1 = float(times[i0]), float(times[i1 - 1])
    third = (t1 - t0) / 3.0
    first = slice(i0, int(np.searchsorted(times, t0 + third, side="right")))
    last = slice(int(np.searchsorted(times, t1 - third, side="left")), i1)
    dt = float(np.median(np.diff(times[i0:i1])))
    worst: tuple[float, float, str, float] | None = None
    measure = "standard deviation" if random else "range"
    for q, still in CHECKED_QUANTITIES.items():
        h = histories.get(q)
        if h is None or h.size == 0:
            continue
        a, b = _measures(h, first, last, random)
        scale = float(max(a.max(), b.max()))
        # a quantity that barely moves anywhere (round-off about its mean) does not count
        if scale <= (0.25 * still if random else still):
            continue
        diff = np.abs(a - b) / scale
        i = int(np.argmax(diff))
        tol = TRANSIENT_TOLERANCE
        if random:
            tz = _zero_crossing_period(h[last, i], dt)
            cycles = third / tz if math.isfinite(tz) else 0.0
            tol = max(tol, 3.0 / math.sqrt(cycles)) if cycles > 0 else math.inf
        if worst is None or diff[i] - tol > worst[0] - worst[1]:
            worst = (float(diff[i]), tol, q, float(arc_lengths[i]))
    if worst is None:
        return None
    return TransientCheck(worst[0], worst[1], worst[2], worst[3], measure)
