"""Capytaine RAOs of the mining vessel of Wang, Zhou & Hu (2025) as a box: mining-riser-5000m-raos.nc.

Wang et al. computed their vessel's RAOs with AQWA on an MPV hull form and published no
numbers. This script computes the RAOs of a *box* with their Table 2 main dimensions by
linear potential flow (Capytaine: radiation, diffraction, hydrostatics; docs/hydrodynamics.md)
and writes them, with the coefficients they were solved from, as a NetCDF3 file that the base
install reads (``vessel.motion.raos: {file: mining-riser-5000m-raos.nc}``).

Inputs and their sources:

- hull: a box of length 227 m, breadth 40 m, draught 13.2 m (Wang et al. Table 2), origin at
  midships on the centreline and the waterline (the riser's moonpool, the RAO origin);
- mass: the design displacement, 68,000 t (Table 2). The box displaces 227 x 40 x 13.2 x 1.03
  = 123,500 t, more than the vessel (a real hull of these dimensions has a block coefficient of
  68,000 / 123,500 = 0.55): the linear RAOs take the box's added mass, damping, excitation and
  waterplane stiffness with the vessel's mass, i.e. a box-shaped stand-in for the hull, not the
  hull itself;
- radii of gyration: Wang et al.'s empirical ones (their sec. 3.2, from their ref. 50):
  k_xx = 0.34 B = 13.6 m, k_yy = 0.25 L = 56.75 m, k_zz = 0.26 L = 59.02 m;
- centre of gravity: at midships on the centreline, KG = 11.0 m above the keel (z = -2.2 m):
  an ENGINEERING ASSUMPTION (0.6 of the 18.2 m moulded depth, typical of a loaded cargo ship;
  the paper gives no KG). It sets the roll stiffness through -m g z_G;
- viscous roll damping: 5 % of critical (an assumption: potential flow gives a box almost no
  roll damping; 5 % is at the low end of ship practice, DNV-RP-C205 sec. 7.5);
- sea water 1030 kg/m^3 (Table 3), g = 9.80665 m/s^2, deep water (5000 m);
- panels of at most 4 m (1106 on the wetted box) and a lid on the waterplane against irregular
  frequencies (Capytaine's centroid rule over the 10 panels across the beam puts the
  waterplane's roll inertia 1 % low, the roll stiffness 2 % low and the roll natural period
  1 % long); periods 3.5 to 40 s, headings 0 to 345 deg by 15. Waves shorter than 3.5 s
  (16 panels per wavelength and fewer) are outside the table; the loader holds the 3.5 s
  values there, which are below 1e-3 m/m.

Run: ``python cases/capytaine_mining_raos.py`` (needs ``pip install riser-cli[hydro]``; a few
minutes on one core). tests/regression/test_bundled_cases.py checks the file's hull inputs.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

from riser_cli.case.hydro_cache import write_dataset
from riser_cli.physics.hydrodynamics import Hull, compute_hydrodynamics

LENGTH, BEAM, DRAUGHT, DEPTH = 227.0, 40.0, 13.2, 18.2  # Wang et al. Table 2 [m]
MASS = 68_000e3  # design displacement [kg], Table 2
KG = 11.0  # [m] above the keel: an assumption (0.6 of the moulded depth)
RADII = (0.34 * BEAM, 0.25 * LENGTH, 0.26 * LENGTH)  # Wang et al. sec. 3.2 [m]
ROLL_DAMPING = 0.05  # fraction of critical, an assumption
WATER_DENSITY, GRAVITY, WATER_DEPTH = 1030.0, 9.80665, 5000.0
PANEL = 4.0  # [m]
PERIODS = (3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0, 7.5, 8.0, 8.5, 9.0, 9.5, 10.0, 11.0, 12.0)
PERIODS += (13.0, 14.0, 15.0, 16.0, 18.0, 20.0, 22.0, 25.0, 30.0, 40.0)
HEADINGS_DEG = tuple(float(h) for h in range(0, 360, 15))
OUTPUT = Path(__file__).with_name("mining-riser-5000m-raos.nc")


def hull() -> Hull:
    """The box stand-in for Wang et al.'s vessel (module docstring)."""
    return Hull(
        mass=MASS,
        centre_of_gravity=(0.0, 0.0, KG - DRAUGHT),
        radii_of_gyration=RADII,
        periods=PERIODS,
        headings=tuple(math.radians(h) for h in HEADINGS_DEG),
        roll_damping=ROLL_DAMPING,
        box=(LENGTH, BEAM, DRAUGHT),
        panel_size=PANEL,
    )


def main(output: Path = OUTPUT) -> None:
    coefficients = compute_hydrodynamics(hull(), WATER_DENSITY, GRAVITY, WATER_DEPTH)
    write_dataset(
        str(output),
        coefficients,
        {
            "title": "Capytaine RAOs of a 227 x 40 x 13.2 m box, 68,000 t (Wang et al. 2025 Table 2)",
            "source": "cases/capytaine_mining_raos.py",
            "capytaine_version": coefficients.capytaine_version,
            "mass_kg": MASS,
            "kg_m": KG,
            "radii_of_gyration_m": " ".join(f"{r:g}" for r in RADII),
            "roll_damping": ROLL_DAMPING,
            "panels": coefficients.panels,
        },
    )
    heave = np.abs(coefficients.raos[:, 0, 2])
    print(f"wrote {output.name}: {coefficients.panels} panels, heave RAO at 0 deg:")
    for period, value in zip(PERIODS, heave, strict=True):
        print(f"  {period:5.1f} s  {value:.4f} m/m")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else OUTPUT)
