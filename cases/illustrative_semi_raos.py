"""ILLUSTRATIVE RAOs of a semisubmersible for the SCR case (not a real vessel).

``scr-semi-1500m.yaml`` hangs a steel catenary riser from a semisubmersible. No public RAO set
of a real semisubmersible could be bundled, so this script writes a stand-in: a four-column
semi on a ring pontoon (dimensions chosen, of the size of a deep-water production semi) whose
motions follow from the undisturbed-wave (Froude-Krylov) pressure with the pontoons' added
mass, each degree of freedom a damped single-degree-of-freedom system:

- heave: the dynamic pressure at the base of the columns acts on the water-plane area A_w,
  and the vertical pressure gradient with the pontoons' diffraction (added mass) on the
  pontoon volume V_p, in opposite directions,
  ``F3 / (rho g a) = A_w e^{-k d_c} C_col - (1 + Ca) V_p (w^2/g) e^{-k d_p} C_pon``,
  ``R3 = F3 / (rho g a A_w) / D3(w)``, ``D(w) = 1 - (w/w_n)^2 + 2 i zeta w/w_n``, with the
  natural frequency of the displaced mass plus the pontoons' heave added mass on the water
  plane stiffness, ``w_n^2 = g A_w / (V + Ca V_p)``. The two terms of F3 cancel near
  ``w^2 = g A_w / ((1 + Ca) V_p)`` (the heave cancellation period, here about 17 s), below
  the natural period (about 20 s), so the resonance is damped by the lack of excitation as
  well as by ``zeta``; in long waves the semi follows the surface (1 m/m);
- surge and sway: the water-particle displacement averaged over the submerged volume (the
  columns at their centroid depth, the pontoons at theirs), ``R1 = -i cos(beta) (V_c e^{-k
  z_c} C_col + V_p e^{-k d_p} C_pon) / V`` and ``R2`` with ``sin(beta)``: a moored semi's
  surge natural period (minutes) is far above the wave periods, and its inertia and the wave's
  inertia force carry the same (1 + Ca), so it moves with the water;
- roll, pitch and yaw: zero (left out: the riser hangs off at the RAO origin, so that only
  the translations move it; a real semi's pitch adds heave at a hang-off on the pontoon).

The spatial factors of the column positions (x, y = +/- S/2) and of the pontoons between them
are ``C_col = cos(k_x S/2) cos(k_y S/2)`` and ``C_pon = [S(k_x S/2) cos(k_y S/2) +
cos(k_x S/2) S(k_y S/2)] / 2`` (``S(u) = sin(u)/u``, the pressure averaged along a pontoon),
``k = w^2/g`` (deep water), ``k_x = k cos(beta)``, ``k_y = k sin(beta)``, beta the wave
heading (direction of travel). The semi is symmetric, so every heading 90 deg apart gives the
same amplitudes.

Chosen (typical of a production semi, not computed): four 16 x 16 m columns 70 m apart,
pontoons 16 m wide and 9 m high, draught 30 m (so the pontoon top at 21 m, its centroid at
25.5 m, the columns' submerged centroid at 10.5 m), pontoon heave added-mass coefficient 1.0
on the pontoon volume, heave damping ratio 8 %. That gives a displaced volume of
61,824 m^3 (63,400 t), A_w = 1024 m^2, a heave natural period of 20.0 s.

The numbers are for exercising the touch-down fatigue of the SCR case; they are NOT a real
vessel's RAOs (no diffraction analysis, no viscous drag, no second-order motion).

Run: ``python cases/illustrative_semi_raos.py`` (rewrites ``cases/scr-semi-1500m-raos.csv``;
``tests/regression/test_bundled_cases.py`` checks the CSV is this script's output).
"""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import numpy as np

# the box RAO script's CSV writer and sinc (cases/ is not a package: load it by path)
_spec = importlib.util.spec_from_file_location(
    "illustrative_raos", Path(__file__).with_name("illustrative_raos.py")
)
assert _spec is not None and _spec.loader is not None
_box = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_box)

GRAVITY = 9.80665
COLUMN_WIDTH = 16.0  # m, square columns
COLUMN_SPACING = 70.0  # m, centre to centre in x and y
PONTOON_WIDTH = 16.0  # m
PONTOON_HEIGHT = 9.0  # m
DRAUGHT = 30.0  # m
PONTOON_ADDED_MASS = 1.0  # -, heave added mass on the pontoon volume
HEAVE_DAMPING = 0.08  # -, damping ratio in heave

WATERPLANE = 4.0 * COLUMN_WIDTH**2  # m^2
COLUMN_BASE = DRAUGHT - PONTOON_HEIGHT  # m, depth of the pontoon top
COLUMN_VOLUME = WATERPLANE * COLUMN_BASE  # m^3, columns above the pontoons
PONTOON_VOLUME = PONTOON_HEIGHT * PONTOON_WIDTH * 4.0 * COLUMN_SPACING  # m^3, ring pontoon
VOLUME = COLUMN_VOLUME + PONTOON_VOLUME
PONTOON_DEPTH = DRAUGHT - PONTOON_HEIGHT / 2.0  # m, pontoon centroid
COLUMN_DEPTH = COLUMN_BASE / 2.0  # m, submerged column centroid
HEAVE_PERIOD = 2.0 * math.pi * math.sqrt(
    (VOLUME + PONTOON_ADDED_MASS * PONTOON_VOLUME) / (GRAVITY * WATERPLANE)
)  # s

HEADINGS = np.arange(0.0, 360.0, 30.0)  # deg, direction of travel
PERIODS = np.array(
    [2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0, 17.0, 18.0]
    + [19.0, 20.0, 21.0, 22.0, 23.0, 25.0, 28.0, 32.0, 40.0]
)  # s
CSV = Path(__file__).with_name("scr-semi-1500m-raos.csv")
HEADER = (
    "# ILLUSTRATIVE RAOs, NOT A REAL VESSEL: a four-column semisubmersible on a ring pontoon",
    "# (16 m columns 70 m apart, 30 m draught) under Froude-Krylov excitation with pontoon",
    "# added mass, heave natural period 20 s, written by cases/illustrative_semi_raos.py",
    "# (see its docstring for the formulas and chosen values).",
)


def spatial_factors(k: np.ndarray, heading_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """(C_col, C_pon): the wave's mean phase factor over the four columns and the pontoons."""
    beta = math.radians(heading_deg)
    ux = k * math.cos(beta) * COLUMN_SPACING / 2.0
    uy = k * math.sin(beta) * COLUMN_SPACING / 2.0
    columns = np.cos(ux) * np.cos(uy)
    pontoons = 0.5 * (_box._sinc(ux) * np.cos(uy) + np.cos(ux) * _box._sinc(uy))
    return columns, pontoons


def raos(heading_deg: float, periods: np.ndarray) -> np.ndarray:
    """Complex RAOs (n, 6): surge, sway, heave [m/m], roll, pitch, yaw [rad/m] (motion = R zeta)."""
    omega = 2.0 * math.pi / periods
    k = omega**2 / GRAVITY
    beta = math.radians(heading_deg)
    col, pon = spatial_factors(k, heading_deg)
    force = WATERPLANE * np.exp(-k * COLUMN_BASE) * col - (
        (1.0 + PONTOON_ADDED_MASS) * PONTOON_VOLUME * k * np.exp(-k * PONTOON_DEPTH) * pon
    )
    heave = force / WATERPLANE / _box._oscillator(omega, HEAVE_PERIOD, HEAVE_DAMPING)
    particle = (
        COLUMN_VOLUME * np.exp(-k * COLUMN_DEPTH) * col
        + PONTOON_VOLUME * np.exp(-k * PONTOON_DEPTH) * pon
    ) / VOLUME
    out = np.zeros((periods.size, 6), complex)
    out[:, 0] = -1j * math.cos(beta) * particle
    out[:, 1] = -1j * math.sin(beta) * particle
    out[:, 2] = heave
    return out


def table_text() -> str:
    """The CSV file's text (the case format: amplitudes [m/m, deg/m], phase lags [deg])."""
    return _box.table_text(raos, HEADINGS, PERIODS, HEADER)


if __name__ == "__main__":
    CSV.write_text(table_text())
    print(f"wrote {CSV}")
