"""Numerical kernels: pure functions of arrays, no files, no case objects.

The kernels a riser engineer calls directly are public here (``__all__``); each is documented
with its units, its source and an example (docs/numerics.md gives the overview):

- rainflow counting, ASTM E1049-85 (:func:`rainflow_cycles`, :func:`turning_points`,
  :func:`cycle_histogram`);
- wave spectra and their moments, DNV-RP-C205 / Hasselmann et al. 1973 (:func:`jonswap`,
  :func:`pierson_moskowitz`, :func:`dnv_gamma`, :func:`spectral_moment`,
  :func:`discretise`, :func:`random_phases`);
- linear (Airy) wave kinematics, DNV-RP-C205 sec. 3.2 (:func:`wave_number`,
  :func:`deep_water_wave_number`, :func:`airy_kinematics`, :func:`harmonic_sum`,
  :class:`AiryField`);
- S-N curves of DNV-RP-C203 (2016) and the Palmgren-Miner sum (:func:`sn_curve`,
  :class:`SNCurve`, :func:`miner_damage`, :func:`thickness_factor`);
- spectral fatigue damage, narrow band and Dirlik 1985 (:func:`spectral_moments`,
  :func:`narrow_band_damage`, :func:`narrow_band_damage_two_slope`,
  :func:`rayleigh_damage`, :func:`dirlik_damage`, :func:`dirlik_range_pdf`).

The submodules load on first use (PEP 562): ``import riser_cli.numerics`` imports nothing,
and only the spectral fatigue kernels need scipy. The other modules of the package (beam,
catenary, time integration...) are kernels of the solvers, importable as submodules but not
part of this list.

``rainflow_cycles`` is :func:`riser_cli.numerics.rainflow.rainflow` under a name of its own:
a package attribute named like a submodule would be replaced by the submodule as soon as
anything imports ``riser_cli.numerics.rainflow``.

Examples
--------
Stress history [MPa] -> rainflow -> Miner sum on the DNV-RP-C203 D curve in seawater with
cathodic protection: the history 0, 200, 0, 200, 0 is four half cycles of 200 MPa, i.e. two
cycles above the knee (slope 3, log10 a = 11.764), so ``D = 2 * 200^3 / 10^11.764``:

>>> from riser_cli import numerics
>>> ranges, means, counts = numerics.rainflow_cycles([0.0, 200.0, 0.0, 200.0, 0.0])
>>> float(counts.sum())
2.0
>>> curve = numerics.sn_curve("D", "seawater_cp")
>>> round(numerics.miner_damage(ranges, counts, curve) * 1e5, 4)
2.755
>>> round(2 * 200.0**3 / 10**11.764 * 1e5, 4)
2.755
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

#: Public name -> (submodule, name in it).
_EXPORTS: dict[str, tuple[str, str]] = {
    # rainflow counting, ASTM E1049-85
    "rainflow_cycles": ("rainflow", "rainflow"),
    "turning_points": ("rainflow", "turning_points"),
    "cycle_histogram": ("rainflow", "cycle_histogram"),
    # wave spectra
    "jonswap": ("spectra", "jonswap"),
    "pierson_moskowitz": ("spectra", "pierson_moskowitz"),
    "dnv_gamma": ("spectra", "dnv_gamma"),
    "spectral_moment": ("spectra", "spectral_moment"),
    "discretise": ("spectra", "discretise"),
    "random_phases": ("spectra", "random_phases"),
    # Airy wave kinematics
    "wave_number": ("waves", "wave_number"),
    "deep_water_wave_number": ("waves", "deep_water_wave_number"),
    "airy_kinematics": ("waves", "airy_kinematics"),
    "harmonic_sum": ("waves", "harmonic_sum"),
    "AiryField": ("waves", "AiryField"),
    # S-N curves and Miner damage, DNV-RP-C203
    "SNCurve": ("sn_damage", "SNCurve"),
    "sn_curve": ("sn_damage", "sn_curve"),
    "miner_damage": ("sn_damage", "miner_damage"),
    "thickness_factor": ("sn_damage", "thickness_factor"),
    # spectral fatigue damage (scipy)
    "spectral_moments": ("spectral_fatigue", "spectral_moments"),
    "narrow_band_damage": ("spectral_fatigue", "narrow_band_damage"),
    "narrow_band_damage_two_slope": ("spectral_fatigue", "narrow_band_damage_two_slope"),
    "rayleigh_damage": ("spectral_fatigue", "rayleigh_damage"),
    "dirlik_damage": ("spectral_fatigue", "dirlik_damage"),
    "dirlik_range_pdf": ("spectral_fatigue", "dirlik_range_pdf"),
}

#: The public kernels, in the order of the docs (every one a key of _EXPORTS).
__all__ = [
    "rainflow_cycles",
    "turning_points",
    "cycle_histogram",
    "jonswap",
    "pierson_moskowitz",
    "dnv_gamma",
    "spectral_moment",
    "discretise",
    "random_phases",
    "wave_number",
    "deep_water_wave_number",
    "airy_kinematics",
    "harmonic_sum",
    "AiryField",
    "SNCurve",
    "sn_curve",
    "miner_damage",
    "thickness_factor",
    "spectral_moments",
    "narrow_band_damage",
    "narrow_band_damage_two_slope",
    "rayleigh_damage",
    "dirlik_damage",
    "dirlik_range_pdf",
]

if TYPE_CHECKING:  # the names for type checkers and editors; at run time, __getattr__
    from riser_cli.numerics.rainflow import cycle_histogram, turning_points
    from riser_cli.numerics.rainflow import rainflow as rainflow_cycles
    from riser_cli.numerics.sn_damage import SNCurve, miner_damage, sn_curve, thickness_factor
    from riser_cli.numerics.spectra import (
        discretise,
        dnv_gamma,
        jonswap,
        pierson_moskowitz,
        random_phases,
        spectral_moment,
    )
    from riser_cli.numerics.spectral_fatigue import (
        dirlik_damage,
        dirlik_range_pdf,
        narrow_band_damage,
        narrow_band_damage_two_slope,
        rayleigh_damage,
        spectral_moments,
    )
    from riser_cli.numerics.waves import (
        AiryField,
        airy_kinematics,
        deep_water_wave_number,
        harmonic_sum,
        wave_number,
    )


def __getattr__(name: str) -> Any:
    """Import the submodule of a public kernel on first access (PEP 562)."""
    try:
        module, attribute = _EXPORTS[name]
    except KeyError:
        # also how ``from riser_cli.numerics import beam`` learns to import the submodule
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
    value = getattr(importlib.import_module(f"{__name__}.{module}"), attribute)
    globals()[name] = value  # later look-ups skip this function
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
