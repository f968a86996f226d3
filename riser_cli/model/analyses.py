"""Settings of the analyses a case asks for (frozen).

Each analysis has one settings class with a ``name`` class attribute equal to its key under
``analyses:`` in the case file, and a ``from_options`` class method that builds it from the
analysis' block of the normalised case (units converted to SI, schema defaults filled in; angles
and percentages in the case-file convention, converted here). A key the block does not give
takes the dataclass default: the defaults are written once, on the fields, and
``tests/unit/test_settings_defaults.py`` shows that the case schema's defaults equal them.
:data:`SETTINGS_CLASSES` maps each analysis key to its class; :class:`Analyses` keeps the
settings in the order of the case file.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, ClassVar, Literal, Protocol, Self, TypeVar

from riser_cli.model.batch import MonteCarloSettings
from riser_cli.model.environment import CurrentBin

#: The block of one analysis in the normalised case (``analyses.<name>``).
Options = Mapping[str, Any]


def _option(
    options: Options, key: str, default: Any, convert: Callable[[Any], Any] | None = None
) -> Any:
    """``options[key]`` (through ``convert``), or ``default`` when the block does not give it."""
    if key not in options:
        return default
    value = options[key]
    return value if convert is None else convert(value)


def _floats(values: Any) -> tuple[float, ...]:
    return tuple(float(v) for v in values)


class AnalysisSettings(Protocol):
    """What the settings class of every analysis provides."""

    #: Key of the analysis under ``analyses:`` (and in ``summary.json``).
    name: ClassVar[str]

    @classmethod
    def from_options(cls, options: Options) -> Self:
        """The settings of a normalised ``analyses.<name>`` block."""
        ...


@dataclass(frozen=True)
class MeshRefinement:
    """A stretch of the riser meshed finer than the rest (a graded mesh).

    Attributes
    ----------
    start, end : float
        Arc lengths of the stretch [m] (clipped to the riser).
    element_length : float
        Element length inside the stretch [m]; away from it the elements grow by the mesh's
        ``growth`` ratio per element up to the base length.
    """

    start: float
    end: float
    element_length: float


@dataclass(frozen=True)
class MeshSettings:
    """Discretisation along the riser: an element count or a target element length.

    With neither and no refinements the analysis builds the automatic graded mesh
    (:func:`riser_cli.physics.mesh_rules.auto_mesh_settings`: a quarter of the boundary-layer
    length at stiff ends, stiffness changes and the wave zone; docs/meshing.md).

    Attributes
    ----------
    elements : int or None
        Number of elements over the whole riser.
    element_length : float or None
        Target element length [m]; each section gets ceil(length / element_length) elements.
    refinements : tuple of MeshRefinement
        Stretches meshed finer (graded mesh, :func:`riser_cli.physics.mesh.build_mesh`); the
        base length is ``element_length`` (or the riser length over ``elements``).
    growth : float
        Largest ratio of neighbouring element lengths away from a refinement [-].
    """

    elements: int | None = None
    element_length: float | None = None
    refinements: tuple[MeshRefinement, ...] = ()
    growth: float = 1.3

    @classmethod
    def from_options(cls, options: Options) -> Self:
        """The mesh keys shared by every analysis block (``elements``, ``element_length``
        [m], ``refine`` [m], ``growth`` [-])."""
        d = cls()
        refinements = tuple(
            MeshRefinement(
                start=float(r["from"]),
                end=float(r["to"]),
                element_length=float(r["element_length"]),
            )
            for r in options.get("refine") or ()
        )
        elements = options.get("elements")
        return cls(
            elements=int(elements) if elements is not None else d.elements,
            element_length=_option(options, "element_length", d.element_length),
            refinements=refinements or d.refinements,
            growth=_option(options, "growth", d.growth, float),
        )


@dataclass(frozen=True)
class PropertiesSettings:
    """Section properties and the tension profile (always run)."""

    name: ClassVar[str] = "properties"
    mesh: MeshSettings = MeshSettings()

    @classmethod
    def from_options(cls, options: Options) -> Self:
        """Settings of a normalised ``analyses.properties`` block."""
        return cls(mesh=MeshSettings.from_options(options))


@dataclass(frozen=True)
class LumpedMassSettings:
    """3-D lumped-mass statics and dynamics of the line (van den Boom et al., OTC 5531, 1987).

    Attributes
    ----------
    mesh : MeshSettings
        Segments: ``elements`` (the case key ``segments`` or ``elements``) or
        ``element_length``; nodes always fall on section ends and attachment ends.
    duration : float
        Simulated time after the statics [s]; 0 = statics alone.
    time_step : float
        Time step [s].
    ramp_duration : float or None
        Build-up time over which the top motion grows smoothly from zero [s]; statistics
        exclude it. None = two motion periods (10 s without motion), at most half the duration.
    scheme : {"generalized_alpha", "houbolt"}
        Time integration: generalized-alpha (Chung & Hulbert 1993) or Houbolt (OTC 5531).
    spectral_radius : float
        Generalized-alpha spectral radius at infinite frequency rho_inf [-] (1 = no numerical
        damping, 0 = strongest).
    history_arc_lengths : tuple of float or None
        Arc lengths of the nodes whose time histories are written [m]; None = top, quarter
        points, bottom.
    output_interval : float or None
        Sampling interval of the histories [s]; None = every time step.
    static_tolerance : float
        Static convergence: largest out-of-balance nodal force over a reference nodal load [-].
    max_iterations : int
        Newton iterations per time step.
    stretching : {"none", "vertical", "wheeler"}
        Wave kinematics above MWL (:class:`riser_cli.numerics.waves.AiryField`); with
        ``vertical`` and ``wheeler`` the line is also wetted to the instantaneous surface.
    """

    name: ClassVar[str] = "lumped_mass"
    mesh: MeshSettings = MeshSettings()
    duration: float = 600.0
    time_step: float = 0.1
    ramp_duration: float | None = None
    scheme: Literal["generalized_alpha", "houbolt"] = "generalized_alpha"
    spectral_radius: float = 0.8
    history_arc_lengths: tuple[float, ...] | None = None
    output_interval: float | None = None
    static_tolerance: float = 1.0e-8
    max_iterations: int = 25
    stretching: Literal["none", "vertical", "wheeler"] = "wheeler"

    @classmethod
    def from_options(cls, options: Options) -> Self:
        """Settings of a normalised ``analyses.lumped_mass`` block (``segments`` = elements)."""
        d = cls()
        mesh = MeshSettings.from_options(options)
        if options.get("segments") is not None:
            # the segment count replaces the element count and length, not the grading
            mesh = MeshSettings(
                elements=int(options["segments"]),
                refinements=mesh.refinements,
                growth=mesh.growth,
            )
        history = options.get("history_arc_lengths")
        return cls(
            mesh=mesh,
            duration=_option(options, "duration", d.duration),
            time_step=_option(options, "time_step", d.time_step),
            ramp_duration=_option(options, "ramp_duration", d.ramp_duration),
            scheme=_option(options, "scheme", d.scheme),
            spectral_radius=_option(options, "spectral_radius", d.spectral_radius),
            history_arc_lengths=tuple(history) if history else d.history_arc_lengths,
            output_interval=_option(options, "output_interval", d.output_interval),
            static_tolerance=_option(options, "static_tolerance", d.static_tolerance),
            max_iterations=_option(options, "max_iterations", d.max_iterations, int),
            stretching=_option(options, "stretching", d.stretching),
        )


_SettingsT = TypeVar("_SettingsT")


@dataclass(frozen=True)
class Analyses:
    """The analyses of a case, in the order the case lists them."""

    items: tuple[object, ...] = ()

    def names(self) -> tuple[str, ...]:
        """Analysis keys in order."""
        return tuple(item.name for item in self.items)  # type: ignore[attr-defined]

    def get(self, name: str) -> object | None:
        """Settings of analysis ``name``, or None when the case does not ask for it."""
        for item in self.items:
            if item.name == name:  # type: ignore[attr-defined]
                return item
        return None

    def settings(self, name: str, kind: type[_SettingsT]) -> _SettingsT | None:
        """:meth:`get`, typed: the settings of analysis ``name``, of class ``kind``, or None."""
        item = self.get(name)
        if item is not None and not isinstance(item, kind):
            raise TypeError(f"analyses.{name} holds {type(item).__name__}, not {kind.__name__}")
        return item


@dataclass(frozen=True)
class StaticSettings:
    """Static analysis: vessel offset and current (Kirk et al. 1979 eqs 35-44).

    Attributes
    ----------
    mesh : MeshSettings
        Elements of the ``fe`` method (and the stations where ``kirk`` is evaluated); none
        given = the default of :func:`riser_cli.solvers.static.default_mesh_settings`.
    methods : tuple of str
        ``fe`` (finite elements, default) and/or ``kirk`` (rigid body plus sine series); the
        summary keys hold the first method's answer.
    kirk_terms : int
        Number N of sine terms of the ``kirk`` series (Kirk et al. 1979 eq 38; the paper uses 4).
    kirk_e_terms : bool
        Keep the coupling terms E(m, n) of the varying tension that Kirk et al. omit (eq 39).
    tolerance : float
        Convergence of the nonlinear flex-joint iteration: Newton step of the joint angles
        relative to their size [-].
    max_iterations : int
        Iteration limit of the nonlinear flex joint.
    """

    name: ClassVar[str] = "static"
    mesh: MeshSettings = MeshSettings()
    methods: tuple[str, ...] = ("fe",)
    kirk_terms: int = 4
    kirk_e_terms: bool = False
    tolerance: float = 1.0e-10
    max_iterations: int = 50

    @classmethod
    def from_options(cls, options: Options) -> Self:
        """Settings of a normalised ``analyses.static`` block."""
        d = cls()
        return cls(
            mesh=MeshSettings.from_options(options),
            methods=_option(options, "methods", d.methods, tuple),
            kirk_terms=_option(options, "kirk_terms", d.kirk_terms, int),
            kirk_e_terms=_option(options, "kirk_e_terms", d.kirk_e_terms, bool),
            tolerance=_option(options, "tolerance", d.tolerance, float),
            max_iterations=_option(options, "max_iterations", d.max_iterations, int),
        )


#: Methods of the natural-frequency analysis, in the order the report lists them.
NATURAL_FREQUENCY_METHODS = ("fe", "kirk", "galerkin", "rayleigh_ritz", "power_series")


@dataclass(frozen=True)
class TensionSweep:
    """Top tensions at which the natural periods are tabulated (Kirk et al. 1979 Fig 2).

    Exactly one of the two is given.

    Attributes
    ----------
    tension_ratios : tuple of float
        Top tension / effective weight of the riser [-].
    top_tensions : tuple of float
        Top effective tensions [N].
    """

    tension_ratios: tuple[float, ...] = ()
    top_tensions: tuple[float, ...] = ()

    @classmethod
    def from_options(cls, options: Options) -> Self:
        """The ``sweep`` block of ``analyses.natural_frequency``."""
        d = cls()
        return cls(
            tension_ratios=_option(options, "tension_ratios", d.tension_ratios, tuple),
            top_tensions=_option(options, "top_tensions", d.top_tensions, tuple),
        )


@dataclass(frozen=True)
class PeriodReference:
    """Published natural periods to compare the computed ones with (shown in the report).

    Attributes
    ----------
    name : str
        Key of the comparison in ``summary.json``.
    source : str
        Where the periods come from (author, year, table).
    methods : tuple of str
        Methods whose periods are compared with these.
    periods : tuple of float or None
        Published periods, mode 1 first [s]; None skips a mode (a misprint).
    tension_ratio : float or None
        Compare at this top tension / riser weight [-] ...
    top_tension : float or None
        ... or at this top tension [N]; neither = the case's own top tension.
    note : str
        Shown in the report under the comparison.
    """

    name: str
    source: str
    methods: tuple[str, ...]
    periods: tuple[float | None, ...]
    tension_ratio: float | None = None
    top_tension: float | None = None
    note: str = ""

    @classmethod
    def from_options(cls, options: Options, index: int = 0) -> Self:
        """Item ``index`` (0-based) of the ``references`` list; unnamed = ``reference_<i+1>``."""
        return cls(
            name=options.get("name") or f"reference_{index + 1}",
            source=options["source"],
            methods=tuple(options["methods"]),
            periods=tuple(options["periods"]),
            tension_ratio=_option(options, "tension_ratio", cls.tension_ratio),
            top_tension=_option(options, "top_tension", cls.top_tension),
            note=_option(options, "note", cls.note),
        )


@dataclass(frozen=True)
class NaturalFrequencySettings:
    """Natural periods and mode shapes of lateral vibration, by several methods.

    Attributes
    ----------
    methods : tuple of str
        Subset of :data:`NATURAL_FREQUENCY_METHODS`; the first one fills the top-level summary.
    modes : int
        Number of modes.
    mesh : MeshSettings
        FE mesh (also the stations where the sine-series integrals are taken).
    galerkin_terms : int
        Sine terms N of the ``galerkin`` method (Kirk et al. 1979 use 4).
    galerkin_coupling : {"full", "kirk"}
        ``full``: the complete eq 7 coupling; ``kirk``: without the E(m, n) term, as the
        paper computed eq 13.
    sweep : TensionSweep or None
        Periods against top tension.
    references : tuple of PeriodReference
        Published periods to compare with.
    mds : bool
        Also write the FE mode shapes in the SHEAR7 ``.mds`` layout.
    mds_segments : int
        Equal segments along the riser for the ``.mds`` file.
    mds_origin : {"bottom", "top"}
        End at x/L = 0 in the ``.mds`` file.
    """

    name: ClassVar[str] = "natural_frequency"
    mesh: MeshSettings = MeshSettings()
    methods: tuple[str, ...] = ("fe",)
    modes: int = 10
    galerkin_terms: int = 4
    galerkin_coupling: str = "full"
    sweep: TensionSweep | None = None
    references: tuple[PeriodReference, ...] = ()
    mds: bool = False
    mds_segments: int = 200
    mds_origin: str = "bottom"

    @classmethod
    def from_options(cls, options: Options) -> Self:
        """Settings of a normalised ``analyses.natural_frequency`` block."""
        d = cls()
        sweep = options.get("sweep")
        references = options.get("references", ())
        return cls(
            mesh=MeshSettings.from_options(options),
            methods=_option(options, "methods", d.methods, tuple),
            modes=_option(options, "modes", d.modes, int),
            galerkin_terms=_option(options, "galerkin_terms", d.galerkin_terms, int),
            galerkin_coupling=_option(options, "galerkin_coupling", d.galerkin_coupling),
            sweep=TensionSweep.from_options(sweep) if sweep else d.sweep,
            references=tuple(PeriodReference.from_options(r, i) for i, r in enumerate(references)),
            mds=_option(options, "mds", d.mds, bool),
            mds_segments=_option(options, "mds_segments", d.mds_segments, int),
            mds_origin=_option(options, "mds_origin", d.mds_origin),
        )


@dataclass(frozen=True)
class FrequencyDomainSettings:
    """Frequency-domain dynamic analysis (issue 5): harmonic response to waves and top motion.

    Attributes
    ----------
    mesh : MeshSettings
    methods : tuple of str
        ``fe`` (finite elements) and/or ``kirk`` (Kirk et al. 1979 normal modes); the first
        gives the summary keys.
    modes : int
        ``kirk``: number N of sine modes besides the rigid-body mode.
    kirk_drag : {"mean", "equivalent"}
        ``kirk``: the paper's drag linearisation (|cos w t| -> 2/pi, secant) or the
        equivalent (Lorentz / Borgman) one that ``fe`` uses.
    drag : bool
        Include Morison drag (False: linear, undamped apart from nothing; for verification).
    max_iterations : int
        Limit of the drag-linearisation iterations.
    tolerance : float
        Convergence: relative change of the linearised drag between iterations [-].
    relaxation : float
        Under-relaxation of the linearised drag update, in (0, 1] [-].
    storm_duration : float
        Random seas: duration of the most probable maximum [s].
    spectrum_stations : tuple of float
        Random seas: arc lengths [m] at which response spectra are written; empty = the
        station of the largest bending-stress standard deviation.
    """

    name: ClassVar[str] = "frequency_domain"
    mesh: MeshSettings = MeshSettings()
    methods: tuple[str, ...] = ("fe",)
    modes: int = 4
    kirk_drag: str = "mean"
    drag: bool = True
    max_iterations: int = 100
    tolerance: float = 1.0e-4
    relaxation: float = 0.7
    storm_duration: float = 10800.0
    spectrum_stations: tuple[float, ...] = ()

    @classmethod
    def from_options(cls, options: Options) -> Self:
        """Settings of a normalised ``analyses.frequency_domain`` block."""
        d = cls()
        return cls(
            mesh=MeshSettings.from_options(options),
            methods=_option(options, "methods", d.methods, tuple),
            modes=_option(options, "modes", d.modes, int),
            kirk_drag=_option(options, "kirk_drag", d.kirk_drag),
            drag=_option(options, "drag", d.drag, bool),
            max_iterations=_option(options, "max_iterations", d.max_iterations, int),
            tolerance=_option(options, "tolerance", d.tolerance, float),
            relaxation=_option(options, "relaxation", d.relaxation, float),
            storm_duration=_option(options, "storm_duration", d.storm_duration, float),
            spectrum_stations=_option(options, "spectrum_stations", d.spectrum_stations, _floats),
        )


@dataclass(frozen=True)
class StructuralDamping:
    """Rayleigh structural damping ``C = a M + b K`` (Clough & Penzien, eq 12-35).

    Either the coefficients directly, or a ratio of critical damping at one or two periods
    (one period: stiffness-proportional only).

    Attributes
    ----------
    mass_coefficient : float
        a [1/s].
    stiffness_coefficient : float
        b [s].
    ratio : float
        Fraction of critical damping [-] at ``periods`` (0.01 = 1 %).
    periods : tuple of float
        Periods [s] where the damping equals ``ratio``.
    """

    mass_coefficient: float = 0.0
    stiffness_coefficient: float = 0.0
    ratio: float = 0.0
    periods: tuple[float, ...] = ()

    @classmethod
    def from_options(cls, options: Options) -> Self:
        """The ``damping`` block of ``analyses.time_domain``."""
        d = cls()
        return cls(
            mass_coefficient=_option(options, "mass_coefficient", d.mass_coefficient),
            stiffness_coefficient=_option(
                options, "stiffness_coefficient", d.stiffness_coefficient
            ),
            ratio=_option(options, "ratio", d.ratio),
            periods=_option(options, "periods", d.periods, tuple),
        )


@dataclass(frozen=True)
class LiftSettings:
    """Cross-flow vortex-shedding lift ``1/2 rho C_L D U^2 sin(2 pi f t)`` (0 = none).

    Attributes
    ----------
    coefficient : float
        Lift coefficient C_L [-].
    strouhal_number : float
        St [-]: shedding frequency ``f = St U / D`` at each node.
    frequency : float or None
        A fixed shedding frequency [Hz] instead of the Strouhal one.
    """

    coefficient: float = 0.0
    strouhal_number: float = 0.2
    frequency: float | None = None

    @classmethod
    def from_options(cls, options: Options) -> Self:
        """The ``lift`` block of ``analyses.time_domain``."""
        d = cls()
        return cls(
            coefficient=_option(options, "coefficient", d.coefficient),
            strouhal_number=_option(options, "strouhal_number", d.strouhal_number),
            frequency=_option(options, "frequency", d.frequency),
        )


@dataclass(frozen=True)
class TimeDomainSettings:
    """Time-domain dynamics in two horizontal directions (Moghiseh et al.; Kirk et al. 1979).

    Attributes
    ----------
    mesh : MeshSettings
    duration : float or None
        Simulated time [s], ramp included; None = the statistics start plus 10 periods of the
        top motion or regular wave (100 s without one); in a random sea plus 3 hours.
    time_step : float or None
        Integration step [s] (implicit, rk4) or output interval (rk45); None = chosen
        (implicit: min(0.1 s, shortest load period / 50); rk4: 0.9 x the stable step).
    scheme : {"implicit", "rk4", "rk45"}
    spatial : {"finite_element", "finite_difference"}
    initial_state : {"static", "rest"}
        ``static``: the static equilibrium under current and offset, then the dynamic loads
        ramped; ``rest``: zero displacement and velocity (Moghiseh et al. eqs 6-7), every load
        ramped.
    ramp_duration : float or None
        Length of the smooth start of the loading [s]; None = 2 periods of the top motion
        (20 s without one).
    statistics_start : float or None
        Start of the statistics window [s]; None = the end of the ramp plus the estimated
        decay time of the start-up transient to 1 % (at most 50 load periods,
        :func:`riser_cli.solvers.time_domain_window.decay_estimate`) when ``duration`` is None
        too, else the end of the ramp (a window that still holds the transient is warned
        about).
    spectral_radius : float
        Generalized-alpha rho_inf (1 = no numerical damping).
    iteration_tolerance : float
        Relative change of the force ending the implicit step's iteration [-].
    max_iterations : int
        Fixed-point iterations of the drag per implicit step at most; 0 (default): the drag
        of the predicted state only (one solve per step; measured within 6e-4 of the fully
        iterated maxima, docs/time_domain.md).
    relative_tolerance : float
        rk45 local error tolerance [-].
    damping : StructuralDamping
    lift : LiftSettings
    history_stations : tuple of float
        Arc lengths [m] of the stations whose time histories are written (the top and the
        bottom always are).
    history_interval : float or None
        Sampling interval of the histories [s]; None = every step (at most 0.1 s apart).
    snapshot_times : tuple of float
        Times [s] at which the whole riser is written; empty = 4 times over the last period.
    convergence_study : bool
        Also run with the time step halved and with the elements halved, and report the
        change of the key maxima (Wang et al. 2025, Tables 5-6).
    history_every_station : bool
        Record the time histories at every node (for fatigue: the stress resultants of the
        whole riser), not only at ``history_stations``; memory grows with nodes x samples.
    seeds : int or tuple of int
        Realisations of a random sea (docs/extreme-statistics.md): a count n runs the wave
        seeds ``waves.seed``, ``waves.seed + 1`` ... ``waves.seed + n - 1`` (1 = the case's
        sea alone, the default), a tuple runs those seeds (the first is the one whose
        histories, figures and fatigue the analysis reports).
    storm_duration : float
        Duration of the design storm of the extreme statistics [s] (3 hours).
    pot_threshold : float
        Threshold of the Weibull fit of the peaks, in standard deviations of the response
        above its mean [-].
    workers : int or None
        Processes running the seeds; None = one per core (at most one per seed), one inside a
        process that is itself a worker (a batch variant).
    """

    name: ClassVar[str] = "time_domain"
    mesh: MeshSettings = MeshSettings()
    duration: float | None = None
    time_step: float | None = None
    scheme: str = "implicit"
    spatial: str = "finite_element"
    initial_state: str = "static"
    ramp_duration: float | None = None
    statistics_start: float | None = None
    spectral_radius: float = 0.9
    iteration_tolerance: float = 1.0e-3
    max_iterations: int = 0
    relative_tolerance: float = 1.0e-6
    damping: StructuralDamping = StructuralDamping()
    lift: LiftSettings = LiftSettings()
    history_stations: tuple[float, ...] = ()
    history_interval: float | None = None
    snapshot_times: tuple[float, ...] = ()
    convergence_study: bool = False
    history_every_station: bool = False
    seeds: int | tuple[int, ...] = 1
    storm_duration: float = 10800.0
    pot_threshold: float = 1.4
    workers: int | None = None

    def seed_list(self, base: int) -> tuple[int, ...]:
        """The wave seeds to run: ``base`` (the case's ``waves.seed``) and the ones after it
        for a count, the listed ones otherwise."""
        if isinstance(self.seeds, int):
            return tuple(base + i for i in range(self.seeds))
        return tuple(self.seeds)

    @classmethod
    def from_options(cls, options: Options) -> Self:
        """Settings of a normalised ``analyses.time_domain`` block."""
        d = cls()
        return cls(
            mesh=MeshSettings.from_options(options),
            duration=_option(options, "duration", d.duration),
            time_step=_option(options, "time_step", d.time_step),
            scheme=_option(options, "scheme", d.scheme),
            spatial=_option(options, "spatial", d.spatial),
            initial_state=_option(options, "initial_state", d.initial_state),
            ramp_duration=_option(options, "ramp_duration", d.ramp_duration),
            statistics_start=_option(options, "statistics_start", d.statistics_start),
            spectral_radius=_option(options, "spectral_radius", d.spectral_radius, float),
            iteration_tolerance=_option(
                options, "iteration_tolerance", d.iteration_tolerance, float
            ),
            max_iterations=_option(options, "max_iterations", d.max_iterations, int),
            relative_tolerance=_option(options, "relative_tolerance", d.relative_tolerance, float),
            damping=StructuralDamping.from_options(options.get("damping", {})),
            lift=LiftSettings.from_options(options.get("lift", {})),
            history_stations=_option(options, "history_stations", d.history_stations, tuple),
            history_interval=_option(options, "history_interval", d.history_interval),
            snapshot_times=_option(options, "snapshot_times", d.snapshot_times, tuple),
            convergence_study=_option(options, "convergence_study", d.convergence_study, bool),
            history_every_station=_option(
                options, "history_every_station", d.history_every_station, bool
            ),
            seeds=_seeds(options.get("seeds", d.seeds)),
            storm_duration=_option(options, "storm_duration", d.storm_duration, float),
            pot_threshold=_option(options, "pot_threshold", d.pot_threshold, float),
            workers=_workers(options.get("workers")),
        )


def _seeds(value: Any) -> int | tuple[int, ...]:
    """``seeds`` of the case: a count or a list of seeds."""
    if isinstance(value, int):
        return value
    return tuple(int(v) for v in value)


def _workers(value: Any) -> int | None:
    """``workers`` of the case: a count, or ``auto`` / absent (None)."""
    return None if value in (None, "auto") else int(value)


@dataclass(frozen=True)
class OperabilitySettings:
    """Operability envelope of a drilling riser (issue 9): offsets x current speeds.

    Attributes
    ----------
    mesh : MeshSettings
        Mesh of the static and frequency-domain solves.
    max_offset : float
        Largest vessel offset, as a fraction of the water depth [-]; the grid runs from
        ``-max_offset`` (up-current) to ``+max_offset`` (down-current) along the current.
    offset_points : int
        Offsets of the grid (odd: zero is one of them).
    current_speeds : tuple of float or None
        Surface current speeds [m/s]; the case's current profile is scaled to each. None =
        0 to 1.5 times the case's surface speed in seven steps.
    dynamics : bool
        Add the frequency-domain response to the static state (when the case has waves or
        vessel motion).
    iso_angles : tuple of float
        Flex-joint angles of the iso-angle curves [rad].
    method : {"auto", "superposition", "direct"}
        Static states: superposition of an offset and a current solution (exact for the
        linear beam model), a solve per grid point, or ``auto`` (direct only when a flex
        joint has a nonlinear ``moment_angle`` law).
    """

    name: ClassVar[str] = "operability"
    mesh: MeshSettings = MeshSettings()
    max_offset: float = 0.06
    offset_points: int = 25
    current_speeds: tuple[float, ...] | None = None
    dynamics: bool = True
    iso_angles: tuple[float, ...] = tuple(math.radians(a) for a in (1.0, 2.0, 3.0, 4.0))
    method: Literal["auto", "superposition", "direct"] = "auto"

    @classmethod
    def from_options(cls, options: Options) -> Self:
        """Settings of a normalised ``analyses.operability`` block in model units:
        ``max_offset`` as a fraction of the water depth [-], ``iso_angles`` [rad] (the case
        loader converts the case file's percent and degrees,
        :func:`riser_cli.case.build.build_analyses`)."""
        d = cls()
        speeds = options.get("current_speeds")
        return cls(
            mesh=MeshSettings.from_options(options),
            max_offset=_option(options, "max_offset", d.max_offset, float),
            offset_points=_option(options, "offset_points", d.offset_points, int),
            current_speeds=_floats(speeds) if speeds else d.current_speeds,
            dynamics=_option(options, "dynamics", d.dynamics, bool),
            iso_angles=_option(
                options,
                "iso_angles",
                d.iso_angles,
                _floats,
            ),
            method=_option(options, "method", d.method),
        )


#: VIV methods, in the order of the report.
VIV_METHODS = ("modal", "response_model", "wake_oscillator")

#: Cross-flow lift coefficient against A/D (peak amplitude over diameter) of a bare pipe: a
#: representative curve of the lift in phase with velocity in forced-oscillation tests
#: (Gopalkrishnan 1993), of the shape SHEAR7 uses: 0.3 at rest, 0.7 at A/D = 0.3, zero (the
#: self-limited amplitude) at A/D = 0.9.
DEFAULT_LIFT_TABLE = ((0.0, 0.3), (0.3, 0.7), (0.9, 0.0))
#: In-line excitation coefficient against in-line A/D (the fluctuating drag at twice the
#: shedding frequency): small, self-limited at A/D = 0.2, the top of DNV-RP-F105's in-line
#: response curve (A_Y/D at most 0.18 for a pipe of low stability parameter).
DEFAULT_INLINE_LIFT_TABLE = ((0.0, 0.1), (0.05, 0.15), (0.2, 0.0))


def _table(values: Any) -> tuple[tuple[float, float], ...]:
    return tuple((float(a), float(b)) for a, b in values)


@dataclass(frozen=True)
class VivSweep:
    """Current speeds at which the VIV response is tabulated (exactly one list is given).

    Attributes
    ----------
    surface_speeds : tuple of float
        Surface speeds [m/s]: the case's profile scaled to each.
    scale_factors : tuple of float
        Factors on the case's whole profile [-].
    """

    surface_speeds: tuple[float, ...] = ()
    scale_factors: tuple[float, ...] = ()

    @classmethod
    def from_options(cls, options: Options) -> Self:
        """The ``sweep`` block of ``analyses.viv``."""
        d = cls()
        return cls(
            surface_speeds=_option(options, "surface_speeds", d.surface_speeds, _floats),
            scale_factors=_option(options, "scale_factors", d.scale_factors, _floats),
        )


#: One current of ``analyses.viv.current_distribution``: the shared form of a long-term current
#: distribution (also ``fatigue.current_profiles``).
VivCurrentBin = CurrentBin


@dataclass(frozen=True)
class WakeOscillatorSettings:
    """The van der Pol wake oscillator of Facchinetti, de Langre & Biolley (2004).

    Attributes
    ----------
    epsilon : float
        Van der Pol nonlinearity epsilon [-] (their 0.3).
    coupling : float
        Acceleration coupling A [-] (their 12).
    lift_coefficient : float
        Lift coefficient of the fixed cylinder C_L0 [-] (their 0.3).
    duration : float or None
        Simulated time [s]; None = 150 periods of the shedding at the riser's mean current
        speed (at least 60 s), of which the first ``transient`` are left out of the
        statistics.
    transient : float or None
        Start of the statistics [s]; None = the first third of ``duration``.
    time_step : float or None
        [s]; None = 1/40 of the shortest shedding period and of the highest excited mode's
        period.
    """

    epsilon: float = 0.3
    coupling: float = 12.0
    lift_coefficient: float = 0.3
    duration: float | None = None
    transient: float | None = None
    time_step: float | None = None

    @classmethod
    def from_options(cls, options: Options) -> Self:
        """The ``wake_oscillator`` block of ``analyses.viv``."""
        d = cls()

        def optional(key: str) -> float | None:
            value = options.get(key)
            return None if value is None else float(value)

        return cls(
            epsilon=_option(options, "epsilon", d.epsilon, float),
            coupling=_option(options, "coupling", d.coupling, float),
            lift_coefficient=_option(options, "lift_coefficient", d.lift_coefficient, float),
            duration=optional("duration"),
            transient=optional("transient"),
            time_step=optional("time_step"),
        )


@dataclass(frozen=True)
class VivSettings:
    """Vortex-induced vibration in the case's current (issue 16; docs/viv.md).

    Attributes
    ----------
    mesh : MeshSettings
        FE mesh of the mode shapes (default: 10 elements per mode, at least 200).
    methods : tuple of str
        Subset of :data:`VIV_METHODS`; the first fills the top-level summary.
    modes : int
        Modes considered (cross-flow; in-line uses the same modes).
    strouhal : float
        Strouhal number St [-]: shedding frequency St U / D.
    bandwidth : float
        Power-in half-width as a fraction of the mode frequency [-]: a point is in mode n's
        power-in zone when |St U / D - f_n| <= bandwidth f_n.
    lift_table : tuple of (A/D, C_L)
        Cross-flow lift coefficient against peak A/D (a section's ``lift_table`` overrides).
    inline_lift_table : tuple of (A/D, C)
        In-line excitation coefficient against in-line peak A/D.
    in_line : bool
        Also predict in-line VIV (modes excited at twice the shedding frequency).
    structural_damping : float
        Structural damping ratio [-].
    still_water_damping, reduced_velocity_damping : float
        Hydrodynamic damping coefficients C_sw and C_rv [-] (Venugopal 1996).
    kinematic_viscosity : float
        Of the sea water [m^2/s] (for the still-water damping's Reynolds number).
    combination : {"time_sharing", "concurrent"}
        Several excited modes share the time (each its fraction of the time, from its power)
        or respond at once.
    drag_amplification : bool
        Feed the amplified drag into the static, frequency- and time-domain analyses.
    amplification_coefficient, amplification_exponent : float
        Cd/Cd0 = 1 + coefficient (2 A_rms / D) ** exponent (Vandiver 1983: 1.043, 0.65).
    sweep : VivSweep or None
    current_distribution : tuple of VivCurrentBin
        Long-term currents weighting the VIV damage; empty = the case's current all the time.
    wake_oscillator : WakeOscillatorSettings
    """

    name: ClassVar[str] = "viv"
    mesh: MeshSettings = MeshSettings()
    methods: tuple[str, ...] = ("modal",)
    modes: int = 100
    strouhal: float = 0.18
    bandwidth: float = 0.4
    lift_table: tuple[tuple[float, float], ...] = DEFAULT_LIFT_TABLE
    inline_lift_table: tuple[tuple[float, float], ...] = DEFAULT_INLINE_LIFT_TABLE
    in_line: bool = True
    structural_damping: float = 0.005
    still_water_damping: float = 0.25
    reduced_velocity_damping: float = 0.18
    kinematic_viscosity: float = 1.0e-6
    combination: Literal["time_sharing", "concurrent"] = "time_sharing"
    drag_amplification: bool = False
    amplification_coefficient: float = 1.043
    amplification_exponent: float = 0.65
    sweep: VivSweep | None = None
    current_distribution: tuple[VivCurrentBin, ...] = ()
    wake_oscillator: WakeOscillatorSettings = WakeOscillatorSettings()

    @classmethod
    def from_options(cls, options: Options) -> Self:
        """Settings of a normalised ``analyses.viv`` block."""
        d = cls()
        sweep = options.get("sweep")
        return cls(
            mesh=MeshSettings.from_options(options),
            methods=_option(options, "methods", d.methods, tuple),
            modes=_option(options, "modes", d.modes, int),
            strouhal=_option(options, "strouhal", d.strouhal, float),
            bandwidth=_option(options, "bandwidth", d.bandwidth, float),
            lift_table=_option(options, "lift_table", d.lift_table, _table),
            inline_lift_table=_option(options, "inline_lift_table", d.inline_lift_table, _table),
            in_line=_option(options, "in_line", d.in_line, bool),
            structural_damping=_option(options, "structural_damping", d.structural_damping, float),
            still_water_damping=_option(
                options, "still_water_damping", d.still_water_damping, float
            ),
            reduced_velocity_damping=_option(
                options, "reduced_velocity_damping", d.reduced_velocity_damping, float
            ),
            kinematic_viscosity=_option(
                options, "kinematic_viscosity", d.kinematic_viscosity, float
            ),
            combination=_option(options, "combination", d.combination),
            drag_amplification=_option(options, "drag_amplification", d.drag_amplification, bool),
            amplification_coefficient=_option(
                options, "amplification_coefficient", d.amplification_coefficient, float
            ),
            amplification_exponent=_option(
                options, "amplification_exponent", d.amplification_exponent, float
            ),
            sweep=None if sweep is None else VivSweep.from_options(sweep),
            current_distribution=tuple(
                VivCurrentBin.from_options(b) for b in options.get("current_distribution", ())
            ),
            wake_oscillator=WakeOscillatorSettings.from_options(options.get("wake_oscillator", {})),
        )


#: The settings class of every analysis a case can list, by its key under ``analyses:``
#: (the order of the case schema; ``monte_carlo`` is the batch analysis).
SETTINGS_CLASSES: dict[str, type[AnalysisSettings]] = {
    cls.name: cls
    for cls in (
        PropertiesSettings,
        StaticSettings,
        NaturalFrequencySettings,
        MonteCarloSettings,
        FrequencyDomainSettings,
        LumpedMassSettings,
        TimeDomainSettings,
        OperabilitySettings,
        VivSettings,
    )
}
