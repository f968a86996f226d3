"""Steady current velocity against depth: uniform, linear, power law or a table.

- linear (Kirk et al. 1979 eq 37): ``V(d) = V_s + (V_b - V_s) d / h`` from the surface speed V_s
  to the sea-bed speed V_b over the water depth h;
- power law (Wang et al. 2025; DNV-RP-C205 4.1.4): ``V(d) = V_s (1 - d / h) ** exponent``;
- table: linear interpolation between [depth, speed(, heading)] rows, constant beyond them.

Depth d = -z below mean water level; above MWL there is no current (air).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import numpy.typing as npt

from riser_cli.model.environment import Current, CurrentBin, Environment


def current_speed(current: Current | None, water_depth: float, z: npt.ArrayLike) -> np.ndarray:
    """Current speed [m/s] at elevations ``z`` [m] (0 above MWL and without a current)."""
    z = np.asarray(z, dtype=float)
    if current is None:
        return np.zeros_like(z)
    p = current.profile
    depth = np.clip(-z, 0.0, water_depth)
    if p.type == "uniform":
        speed = np.full_like(depth, p.surface_speed)
    elif p.type == "linear":
        speed = p.surface_speed + (p.seabed_speed - p.surface_speed) * depth / water_depth
    elif p.type == "power_law":
        speed = p.surface_speed * np.clip(1.0 - depth / water_depth, 0.0, 1.0) ** p.exponent
    else:
        order = np.argsort(p.depths)
        speed = np.interp(depth, np.asarray(p.depths)[order], np.asarray(p.speeds)[order])
    return np.where(z > 0.0, 0.0, speed)


def current_heading(current: Current | None, z: np.ndarray) -> np.ndarray:
    """Heading toward which the current flows [rad] at elevations ``z``."""
    z = np.asarray(z, dtype=float)
    if current is None:
        return np.zeros_like(z)
    p = current.profile
    if p.type == "table" and p.directions is not None:
        order = np.argsort(p.depths)
        # interpolate the direction as a unit vector, so 350 deg -> 10 deg passes through 0
        depths = np.asarray(p.depths)[order]
        angle = np.asarray(p.directions)[order]
        depth = np.maximum(-z, 0.0)
        cx = np.interp(depth, depths, np.cos(angle))
        cy = np.interp(depth, depths, np.sin(angle))
        return np.arctan2(cy, cx)
    return np.full_like(z, current.heading)


def current_velocity(environment: Environment, z: np.ndarray) -> np.ndarray:
    """Current velocity components (u_x, u_y) [m/s] at elevations ``z``, shape (len(z), 2)."""
    speed = current_speed(environment.current, environment.water_depth, z)
    heading = current_heading(environment.current, z)
    return np.stack([speed * np.cos(heading), speed * np.sin(heading)], axis=-1)


def bin_current(
    current: Current | None, current_bin: CurrentBin, water_depth: float
) -> Current | None:
    """The current of one entry of a long-term current distribution.

    The bin's own profile (at the case current's heading) or the case's, times the bin's
    ``scale``, or scaled so that its surface speed is the bin's ``surface_speed`` (every
    speed of the profile times one factor: the shape kept). None (no current) for a scale of 0
    or without any profile.

    Raises
    ------
    ValueError
        A surface speed asked of a profile without speed at the surface.
    """
    profile = (
        current_bin.profile
        if current_bin.profile is not None
        else (current.profile if current is not None else None)
    )
    if profile is None:
        return None
    base = Current(heading=current.heading if current is not None else 0.0, profile=profile)
    scale = current_bin.scale
    if current_bin.surface_speed is not None:
        own = float(current_speed(base, water_depth, np.array([0.0]))[0])
        if own <= 0.0:
            raise ValueError(
                "the current profile has no speed at the surface, so it cannot be scaled to a "
                "surface speed: give scale instead"
            )
        scale = current_bin.surface_speed / own
    if scale == 0.0:
        return None
    if scale == 1.0:
        return base
    scaled = replace(
        profile,
        surface_speed=profile.surface_speed * scale,
        seabed_speed=profile.seabed_speed * scale,
        speeds=tuple(v * scale for v in profile.speeds),
    )
    return replace(base, profile=scaled)
