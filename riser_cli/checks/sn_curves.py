"""S-N curves of DNV-RP-C203 (2016) for the fatigue check: the kernel's names, re-exported.

The tables, ``N(S)`` and the Miner sum are a numerical kernel,
:mod:`riser_cli.numerics.sn_damage` (public as ``riser_cli.numerics.sn_curve`` and friends);
this module keeps the names the checks layer and existing scripts import.
"""

from __future__ import annotations

from riser_cli.numerics.sn_damage import (
    CURVE_NAMES,
    ENVIRONMENTS,
    REFERENCE_THICKNESS,
    SNCurve,
    miner_damage,
    sn_curve,
    thickness_factor,
)

__all__ = [
    "CURVE_NAMES",
    "ENVIRONMENTS",
    "REFERENCE_THICKNESS",
    "SNCurve",
    "miner_damage",
    "sn_curve",
    "thickness_factor",
]
