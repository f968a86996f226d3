"""Environment: water, current, waves and sea floor (frozen, SI units, radians)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal, Self

CurrentProfileType = Literal["uniform", "linear", "power_law", "table"]
WaveType = Literal[
    "regular", "jonswap", "pierson_moskowitz", "spectrum_table", "record", "combined"
]
SpreadingType = Literal["cos2s", "cosn"]


@dataclass(frozen=True)
class CurrentProfile:
    """Speed of the current against depth below mean water level.

    Attributes
    ----------
    type : {"uniform", "linear", "power_law", "table"}
        Profile form; see :func:`riser_cli.physics.current.current_speed`.
    surface_speed : float
        Speed at the mean water level [m/s] (uniform, linear, power law).
    seabed_speed : float
        Speed at the sea bed [m/s] (linear; Kirk et al. 1979 eq 37 has 0).
    exponent : float
        Power-law exponent [-]: ``speed = surface_speed * (1 - depth/water_depth)**exponent``.
    depths : tuple of float
        Table: depths below MWL [m], increasing.
    speeds : tuple of float
        Table: speeds at ``depths`` [m/s].
    directions : tuple of float or None
        Table: heading of the current at each depth [rad], or None for the block heading.
    """

    type: CurrentProfileType
    surface_speed: float = 0.0
    seabed_speed: float = 0.0
    exponent: float = 1.0 / 7.0
    depths: tuple[float, ...] = ()
    speeds: tuple[float, ...] = ()
    directions: tuple[float, ...] | None = None


@dataclass(frozen=True)
class Current:
    """A steady current: a heading [rad] (toward which it flows) and a speed profile."""

    heading: float
    profile: CurrentProfile


@dataclass(frozen=True)
class CurrentBin:
    """One current of a long-term distribution, with the fraction of the time it blows.

    The one form of ``analyses.viv.current_distribution`` (the VIV fatigue) and
    ``fatigue.current_profiles`` (the wave fatigue).

    Attributes
    ----------
    probability : float
        Fraction of the time with this current [-].
    scale : float
        Factor on the case's current profile [-] (used when ``surface_speed`` is None).
    surface_speed : float or None
        Surface speed [m/s]: the case's profile (or ``profile``) scaled to it.
    profile : CurrentProfile or None
        A profile of its own (instead of the case's, scaled by ``scale``); its heading is the
        case current's.
    """

    probability: float
    scale: float = 1.0
    surface_speed: float | None = None
    profile: CurrentProfile | None = None

    @classmethod
    def from_options(cls, options: Mapping[str, Any]) -> Self:
        """One entry of a current distribution (its ``profile`` already a
        :class:`CurrentProfile`, as :func:`riser_cli.case.build.current_distribution_options`
        leaves it)."""
        speed = options.get("surface_speed")
        return cls(
            probability=float(options["probability"]),
            scale=float(options.get("scale", 1.0)),
            surface_speed=None if speed is None else float(speed),
            profile=options.get("profile"),
        )


@dataclass(frozen=True)
class Seabed:
    """Sea-floor contact (lumped-mass line model; van den Boom et al. 1987).

    Attributes
    ----------
    stiffness : float
        Vertical stiffness per m of line per m of penetration [N/m/m].
    damping : float
        Vertical damping per m of line [N*s/m/m].
    friction : float
        Coulomb friction coefficient [-] (across the line, and along it unless
        ``axial_friction`` is given).
    axial_friction : float or None
        Coulomb friction coefficient along the line [-]; None = ``friction``.
    friction_velocity : float
        Sliding speed below which friction is regularised (viscous) [m/s].
    """

    stiffness: float = 1.0e5
    damping: float = 0.0
    friction: float = 0.0
    axial_friction: float | None = None
    friction_velocity: float = 0.01


@dataclass(frozen=True)
class Spreading:
    """Directional spreading of a spectrum: ``S(w, theta) = S(w) D(theta - heading)``.

    Attributes
    ----------
    type : {"cos2s", "cosn"}
        ``cos2s``: ``D = C(s) cos^{2s}(t / 2)``; ``cosn``: ``D = C(n) cos^n(t)``
        (:mod:`riser_cli.numerics.spreading`, DNV-RP-C205 3.5.8).
    exponent : float
        s (cos-2s) or n (cos^n) [-].
    directions : int
        Directions M of the spread, each carrying 1/M of the energy (the sea has
        ``components x M`` wave components).
    discretisation : {"equal_energy", "random"}
        Directions at the centroids of M equal-energy sectors of D, or drawn from D.
    seed : int or None
        ``random``: seed of the drawn directions; None = the sea's seed.
    max_angle : float or None
        Half-width of the spread [rad]; None = pi (cos-2s) or pi/2 (cos^n).
    frequencies : {"distinct", "shared"}
        ``distinct``: the spectrum is cut into components x M bins that the directions take
        in turn (no two components share a frequency: ergodic time histories); ``shared``:
        each frequency component split into M directions of its frequency
        (:func:`riser_cli.physics.sea_state.wave_components`).
    """

    type: SpreadingType
    exponent: float
    directions: int = 9
    discretisation: Literal["equal_energy", "random"] = "equal_energy"
    seed: int | None = None
    max_angle: float | None = None
    frequencies: Literal["distinct", "shared"] = "distinct"


@dataclass(frozen=True)
class Waves:
    """A regular wave, an irregular sea given by a spectrum, a wave elevation record, or a
    multi-directional sea combining several spectra.

    Attributes
    ----------
    type : {"regular", "jonswap", "pierson_moskowitz", "spectrum_table", "record", "combined"}
        Wave model; ``combined`` is a sum of independent ``partitions`` (wind sea and swell).
    height : float
        Regular: wave height H [m]; spectra: significant wave height Hs [m].
    period : float
        Regular: period T [s]; spectra: peak period Tp [s].
    heading : float
        Direction of travel [rad], from +x toward +y.
    gamma : float or None
        JONSWAP peak enhancement [-]; None = from Tp/sqrt(Hs) (DNV-RP-C205 3.5.5.5).
    components : int
        Number of wave components of a spectrum.
    seed : int
        Seed of the random phases of a spectrum.
    discretisation : {"equal_energy", "equal_frequency"}
        How a spectrum is cut into components (:func:`riser_cli.numerics.spectra.discretise`).
    period_range : tuple of float or None
        (shortest, longest) period [s] the components cover; None = the range holding all but
        0.05 % of the energy at each end.
    table_frequencies, table_densities : tuple of float
        ``spectrum_table``: angular frequencies [rad/s], increasing, and S(w) [m^2 s/rad]
        (the case loader converts tables given in Hz). For a table, ``height`` and ``period``
        are its Hs = 4 sqrt(m0) and peak period.
    record_time, record_elevation : tuple of float
        ``record``: a uniformly sampled elevation record at the wave reference point [s], [m]
        (OTC 5531 eqs 12-13: the kinematics follow by linear filtering); its first sample is at
        time zero of the simulation. For a record, ``height`` is 4 times its standard deviation
        and ``period`` its mean period ``2 pi m0 / m1``.
    record_source : str
        Where the record came from (a file name, or "inline").
    record_taper : float or None
        Duration of the cosine taper at each end of the record [s]
        (:func:`riser_cli.numerics.wave_record.taper`); None = two mean periods, at most a
        tenth of the record.
    spreading : Spreading or None
        Directional spreading of a spectrum about ``heading``; None = long-crested.
    partitions : tuple of Waves
        ``combined``: the spectra summed (each with its own heading and spreading). The
        combined sea's ``height`` is ``sqrt(sum Hs_i^2)``, its ``period`` and ``heading``
        those of the partition with the largest Hs.
    """

    type: WaveType
    height: float
    period: float
    heading: float = 0.0
    gamma: float | None = None
    components: int = 200
    seed: int = 1
    discretisation: Literal["equal_energy", "equal_frequency"] = "equal_energy"
    period_range: tuple[float, float] | None = None
    table_frequencies: tuple[float, ...] = ()
    table_densities: tuple[float, ...] = ()
    record_time: tuple[float, ...] = ()
    record_elevation: tuple[float, ...] = ()
    record_source: str = ""
    record_taper: float | None = None
    spreading: Spreading | None = None
    partitions: tuple[Waves, ...] = ()

    @property
    def is_regular(self) -> bool:
        """True for a regular (single-frequency) wave."""
        return self.type == "regular"

    @property
    def is_short_crested(self) -> bool:
        """True when the sea has more than one direction (spread, or partitions of other headings)."""
        if self.type == "combined":
            return any(p.is_short_crested for p in self.partitions) or (
                len({p.heading for p in self.partitions}) > 1
            )
        return self.spreading is not None and self.spreading.directions > 1


@dataclass(frozen=True)
class Environment:
    """Water, gravity, current, waves and sea floor.

    Attributes
    ----------
    water_depth : float
        Depth of the sea bed below mean water level [m].
    water_density : float
        Sea water density [kg/m^3].
    gravity : float
        Acceleration of gravity [m/s^2].
    current : Current or None
        Steady current; None = still water.
    waves : Waves or None
        Waves; None = no waves.
    seabed : Seabed
        Sea-floor contact properties.
    sea_temperature : float
        Ambient sea temperature [K]: the installed state of the riser's temperature load.
    """

    water_depth: float
    water_density: float = 1025.0
    gravity: float = 9.80665
    current: Current | None = None
    waves: Waves | None = None
    seabed: Seabed = Seabed()
    sea_temperature: float = 277.15
