"""ILLUSTRATIVE vessel RAOs for the mining-riser risk case (not Wang et al.'s vessel).

Wang, Zhou & Hu (2025) computed the RAOs of their 227 m multi-purpose vessel with AQWA but
published no numbers (their Fig. 4 is described only qualitatively). The Monte Carlo case
``mining-riser-5000m-risk.yaml`` needs a vessel that moves in waves, or the dynamic tension of
the hanging riser (the inertia of what hangs below the heaving top) would be zero in every
sample. This script writes a stand-in: the linear motions of a floating *box* of the vessel's
main dimensions (Table 2: L 227 m, B 40 m, draught 13.2 m, 68,000 t) under Froude-Krylov
excitation, each degree of freedom a damped single-degree-of-freedom system:

- heave:  ``R3 = e^{-kT} S(k_x L/2) S(k_y B/2) / D3(w)``,
- pitch:  ``R5 = i k_x e^{-kT} P(k_x L/2) S(k_y B/2) / D5(w)``,
- roll:   ``R4 = -i k_y e^{-kT} S(k_x L/2) P(k_y B/2) / D4(w)``,
- surge and sway: the water particle motion at half draught averaged over the hull,
  ``R1 = -i cos(beta) e^{-kT/2} S S``, ``R2 = -i sin(beta) e^{-kT/2} S S`` (no restoring:
  the dynamically positioned vessel drifts with the wave orbit),

with ``k = w^2/g`` (deep water), ``k_x = k cos(beta)``, ``k_y = k sin(beta)`` (beta the wave
heading, the direction of travel, 0 = following seas with the bow toward +x),
``S(u) = sin(u)/u`` (the pressure averaged over a length), ``P(u) = -3 (u cos u - sin u)/u^3``
(its first moment, normalised to 1 in long waves) and
``D(w) = 1 - (w/w_n)^2 + 2 i zeta w/w_n``. In long waves heave tends to 1 m/m, pitch and roll
to the wave slope (the vessel follows the surface). Natural periods and damping ratios are
typical of a ship of this size, chosen, not computed: heave 9 s and pitch 8.5 s with 25 %
damping (radiation damping of a ship near heave resonance), roll 19 s with 6 %. Yaw is left at zero (the riser hangs at the RAO origin).

The numbers are for exercising the Monte Carlo pipeline and showing how the responses depend on
Hs, Tp and direction; they are NOT a real vessel and NOT the RAOs of Wang et al. The box is
fore-aft symmetric, so head (180 deg) and following (0 deg) seas give the same amplitudes.

Run: ``python cases/illustrative_raos.py`` (rewrites ``cases/mining-riser-5000m-raos.csv``;
``tests/unit/test_illustrative_raos.py`` checks the CSV is this script's output).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

LENGTH = 227.0  # m, Table 2 length overall
BEAM = 40.0  # m
DRAUGHT = 13.2  # m
GRAVITY = 9.80665
#: (natural period [s], damping ratio [-]) per degree of freedom: chosen, typical of a ship.
HEAVE = (9.0, 0.25)
PITCH = (8.5, 0.25)
ROLL = (19.0, 0.06)
HEADINGS = np.arange(0.0, 360.0, 30.0)  # deg, direction of travel
PERIODS = np.array(
    [
        2.0,
        2.5,
        3.0,
        4.0,
        5.0,
        6.0,
        7.0,
        8.0,
        9.0,
        10.0,
        11.0,
        12.0,
        13.0,
        14.0,
        16.0,
        18.0,
        19.0,
        20.0,
        22.0,
        25.0,
        30.0,
    ]
)  # s
CSV = Path(__file__).with_name("mining-riser-5000m-raos.csv")


def _sinc(u):
    u = np.asarray(u, dtype=float)
    safe = np.where(np.abs(u) < 1e-8, 1.0, u)
    return np.where(np.abs(u) < 1e-8, 1.0 - u**2 / 6.0, np.sin(safe) / safe)


def _moment(u):
    """-3 (u cos u - sin u) / u^3: first moment of the pressure, 1 in long waves."""
    u = np.asarray(u, dtype=float)
    safe = np.where(np.abs(u) < 1e-4, 1.0, u)
    exact = -3.0 * (safe * np.cos(safe) - np.sin(safe)) / safe**3
    return np.where(np.abs(u) < 1e-4, 1.0 - u**2 / 10.0, exact)


def _oscillator(omega, period, zeta):
    r = omega * period / (2.0 * math.pi)
    return 1.0 - r**2 + 2j * zeta * r


def raos(heading_deg: float, periods: np.ndarray) -> np.ndarray:
    """Complex RAOs (n, 6): surge, sway, heave [m/m], roll, pitch, yaw [rad/m] (motion = R zeta)."""
    omega = 2.0 * math.pi / periods
    k = omega**2 / GRAVITY
    beta = math.radians(heading_deg)
    kx, ky = k * math.cos(beta), k * math.sin(beta)
    s_l, s_b = _sinc(kx * LENGTH / 2.0), _sinc(ky * BEAM / 2.0)
    p_l, p_b = _moment(kx * LENGTH / 2.0), _moment(ky * BEAM / 2.0)
    deep = np.exp(-k * DRAUGHT)
    half = np.exp(-k * DRAUGHT / 2.0)
    out = np.zeros((periods.size, 6), complex)
    out[:, 0] = -1j * math.cos(beta) * half * s_l * s_b
    out[:, 1] = -1j * math.sin(beta) * half * s_l * s_b
    out[:, 2] = deep * s_l * s_b / _oscillator(omega, *HEAVE)
    out[:, 3] = -1j * ky * deep * s_l * p_b / _oscillator(omega, *ROLL)
    out[:, 4] = 1j * kx * deep * p_l * s_b / _oscillator(omega, *PITCH)
    return out


#: The CSV header of this script's table.
HEADER = (
    "# ILLUSTRATIVE RAOs, NOT A REAL VESSEL and not the RAOs of Wang, Zhou & Hu (2025):",
    "# a 227 x 40 x 13.2 m box under Froude-Krylov excitation, written by",
    "# cases/illustrative_raos.py (see its docstring for the formulas and chosen periods).",
)


def table_text(
    rao_function=None,
    headings: np.ndarray = HEADINGS,
    periods: np.ndarray = PERIODS,
    header: tuple[str, ...] = HEADER,
) -> str:
    """The CSV file's text (the case format: amplitudes [m/m, deg/m], phase lags [deg]).

    ``rao_function(heading_deg, periods) -> (n, 6)`` complex RAOs (default :func:`raos`, this
    box); ``header`` the comment lines that say what the table is. Other illustrative vessels
    (``cases/illustrative_semi_raos.py``) write their tables with it.
    """
    rao_function = raos if rao_function is None else rao_function
    dofs = ("surge", "sway", "heave", "roll", "pitch", "yaw")
    lines = [
        *header,
        "# heading [deg, direction of travel], period [s], translations [m/m], rotations",
        "# [deg/m], phase lags [deg] relative to the wave elevation at the RAO origin.",
        "heading,period," + ",".join(f"{d}_amplitude,{d}_phase" for d in dofs),
    ]
    for heading in headings:
        r = rao_function(float(heading), periods)
        for i, period in enumerate(periods):
            cells = [f"{heading:g}", f"{period:g}"]
            for j in range(6):
                if abs(r[i, j]) < 1e-12:  # round-off of cos(90 deg) and the like
                    amplitude = phase = 0.0
                else:
                    amplitude = abs(r[i, j]) * (180.0 / math.pi if j >= 3 else 1.0)
                    phase = -math.degrees(np.angle(r[i, j]))
                cells += [f"{amplitude:.5g}", f"{phase:.5g}"]
            lines.append(",".join(cells))
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    CSV.write_text(table_text())
    print(f"wrote {CSV}")
