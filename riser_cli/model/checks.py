"""The typed interface between the analyses and the design checks (frozen, SI units, radians).

An analysis hands the checks one :class:`StationEnvelope` (extremes of its response at every
station); the checks return a :class:`CheckResult` per code and analysis, and a
:class:`CodeCheck` gathers them and names the governing one. ``summary.json`` gets
``checks.<code>`` = :meth:`CodeCheck.summary`.

Verdicts have three states: ``"pass"``, ``"fail"`` and ``"not evaluated"`` (the analyses did
not give what a criterion needs, or the case lacks a datum such as ``yield_strength``). A
criterion or code that was not evaluated never counts as a pass: its ``pass`` is None in
summary.json and its ``status`` says ``not evaluated`` with the reason.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

#: The three verdicts of a criterion, an analysis' check or a code.
PASS, FAIL, NOT_EVALUATED = "pass", "fail", "not evaluated"


def status_of(passed: bool | None) -> str:
    """``"pass"``, ``"fail"`` or ``"not evaluated"`` (None) of a verdict."""
    if passed is None:
        return NOT_EVALUATED
    return PASS if passed else FAIL


@dataclass(frozen=True)
class StationEnvelope:
    """Extremes of one analysis at every station (shape (n,) arrays, SI units).

    Where a value is an extreme over time (dynamic analyses), the extremes of different
    quantities need not occur together; the checks combine them as if they did, which is
    conservative.

    Attributes
    ----------
    analysis : str
        Name of the analysis (``properties``, ``static``, ``time_domain``...).
    arc_length : ndarray
        s of the stations [m].
    outer_diameter, inner_diameter : ndarray
        Pipe wall at the station [m].
    yield_strength : ndarray
        [Pa]; NaN where the section has none (checks skip those stations).
    effective_tension_min, effective_tension_max : ndarray
        [N].
    wall_tension_min, wall_tension_max : ndarray
        [N].
    bending_moment_max : ndarray
        Largest resultant bending moment magnitude [N*m].
    internal_pressure, external_pressure : ndarray
        [Pa].
    von_mises_max : ndarray or None
        Largest von Mises stress [Pa]; None = the checks compute it from the extremes.
    functional_effective_tension : ndarray or None
        Part of the effective tension due to functional loads [N] (DNV load factors); None =
        all of it is functional.
    functional_bending_moment : ndarray or None
        Functional part of the bending moment [N*m]; None = all of it.
    top_angle_mean, top_angle_max, bottom_angle_mean, bottom_angle_max : float or None
        Flex-joint (end) inclination magnitudes [rad]; None = the analysis has none.
    youngs_modulus : ndarray or None
        [Pa] per station (collapse pressure); None = 207 GPa.
    bending_stress_max : ndarray or None
        Largest bending stress at the outer fibre [Pa] (for the envelope plots; None = from
        the bending moment and the station's section).
    elevation : ndarray or None
        True z of each station in the static (mean) position [m], for analyses that solve the
        line's shape (catenaries, lazy waves); None = a near-vertical riser, whose station at
        arc length s sits at ``top.elevation - s`` (see :meth:`station_elevation`).
    contents_column : ndarray or None
        Hydrostatic pressure of the contents column alone at each station [Pa]
        (:func:`riser_cli.physics.properties.contents_column`; the minimum internal pressure
        p_min: the riser depressurised, full of its contents); None = ``internal_pressure``
        less ``operating_pressure`` (an envelope built by hand).
    reference_column : float
        The column's pressure at the reference elevation of the riser's pressures [Pa] (0 at
        the top): a load case of pressure p_ref there has the bore pressure
        ``max(0, p_ref - reference_column + contents_column)``.
    operating_pressure : float
        Operating contents pressure at the reference elevation [Pa] (``internal_pressure``
        includes it).
    design_pressure, incidental_pressure : float or None
        The riser's design and incidental pressures at the reference elevation [Pa]; None =
        not given (the codes' fallbacks, docs/checks.md).
    corrosion_allowance, fabrication_tolerance : ndarray or None
        Wall taken off by the strength checks at each station [m] (corrosion on the bore side;
        the fabrication tolerance as a length, DNV t1); None = the criteria's case-wide values.
    statistic : str
        What the dynamic extremes are when not the sample extremes of one record (the
        time domain's ``criteria.extreme: mpm | p90``), in words for the check's notes;
        empty = the analysis' own extremes.
    """

    analysis: str
    arc_length: np.ndarray
    outer_diameter: np.ndarray
    inner_diameter: np.ndarray
    yield_strength: np.ndarray
    effective_tension_min: np.ndarray
    effective_tension_max: np.ndarray
    wall_tension_min: np.ndarray
    wall_tension_max: np.ndarray
    bending_moment_max: np.ndarray
    internal_pressure: np.ndarray
    external_pressure: np.ndarray
    von_mises_max: np.ndarray | None = None
    functional_effective_tension: np.ndarray | None = None
    functional_bending_moment: np.ndarray | None = None
    top_angle_mean: float | None = None
    top_angle_max: float | None = None
    bottom_angle_mean: float | None = None
    bottom_angle_max: float | None = None
    youngs_modulus: np.ndarray | None = None
    bending_stress_max: np.ndarray | None = None
    elevation: np.ndarray | None = None
    contents_column: np.ndarray | None = None
    reference_column: float = 0.0
    operating_pressure: float = 0.0
    design_pressure: float | None = None
    incidental_pressure: float | None = None
    corrosion_allowance: np.ndarray | None = None
    fabrication_tolerance: np.ndarray | None = None
    statistic: str = ""

    def bore_pressure(self, reference: float) -> np.ndarray:
        """Bore pressure at the stations of a load case whose pressure at the reference
        elevation is ``reference`` [Pa]: ``max(0, reference - reference_column + column)``
        (:func:`riser_cli.physics.properties.pipe_pressures`)."""
        return np.maximum(0.0, reference - self.reference_column + self.minimum_internal_pressure)

    @property
    def minimum_internal_pressure(self) -> np.ndarray:
        """The contents column alone at each station [Pa] (DNV-ST-F201 p_min: depressurised)."""
        column = self.contents_column
        if column is None:
            column = np.asarray(self.internal_pressure, dtype=float) - self.operating_pressure
        return np.asarray(column, dtype=float)

    @property
    def strength_inner_diameter(self) -> np.ndarray:
        """Bore of the corroded wall ``ID + 2 t_corr`` at each station [m] (the nominal bore
        without a corrosion allowance)."""
        d_i = np.asarray(self.inner_diameter, dtype=float)
        if self.corrosion_allowance is None:
            return d_i
        return d_i + 2.0 * np.asarray(self.corrosion_allowance, dtype=float)

    @property
    def n_stations(self) -> int:
        """Number of stations."""
        return int(np.asarray(self.arc_length).size)

    def station_elevation(self, top_elevation: float) -> np.ndarray:
        """z of every station [m]: the solved static shape, or ``top_elevation - s``.

        Parameters
        ----------
        top_elevation : float
            z of the top of the riser [m] (used only without a solved shape).
        """
        if self.elevation is not None:
            return np.asarray(self.elevation, dtype=float)
        return top_elevation - np.asarray(self.arc_length, dtype=float)

    def is_near_vertical(self, top_elevation: float, tolerance: float = 0.01) -> bool:
        """True when z departs from ``top_elevation - s`` by at most ``tolerance`` of the
        length at every station, i.e. arc length and depth below the top are interchangeable
        (to within the line's stretch and sag) in plots and tables.
        """
        if self.elevation is None:
            return True
        s = np.asarray(self.arc_length, dtype=float)
        length = float(s.max() - s.min()) if s.size else 0.0
        gap = np.abs(self.station_elevation(top_elevation) - (top_elevation - s))
        return bool(np.all(gap <= tolerance * max(length, 1e-9)))


@dataclass(frozen=True)
class CriterionResult:
    """One criterion of a code: per station (array) or a single value.

    Attributes
    ----------
    name : str
        Stable key (``von_mises``, ``minimum_top_tension``...).
    description : str
        What is compared, with the formula.
    utilisation : ndarray, float or None
        Demand / capacity per station, or one number; None = pass/fail only or not
        evaluated (see ``evaluated``).
    passed : bool or None
        None = not evaluated (the analysis lacks the quantity).
    value, limit : float or None
        Governing demand and its limit, SI, in the unit of ``quantity``.
    quantity : str
        Quantity of ``value`` and ``limit`` (units for the report), e.g. ``von_mises_stress``.
    arc_length : float or None
        Where a single-valued criterion applies [m].
    note : str
        Why it was not evaluated, or an assumption.
    """

    name: str
    description: str
    utilisation: np.ndarray | float | None
    passed: bool | None
    value: float | None = None
    limit: float | None = None
    quantity: str = "utilisation"
    arc_length: float | None = None
    note: str = ""

    @property
    def evaluated(self) -> bool:
        """False when the analysis could not provide what the criterion needs."""
        return self.passed is not None

    @property
    def status(self) -> str:
        """``"pass"``, ``"fail"`` or ``"not evaluated"``."""
        return status_of(self.passed)

    @property
    def per_station(self) -> bool:
        """True for an array of utilisations along the riser."""
        return isinstance(self.utilisation, np.ndarray)

    @property
    def max_utilisation(self) -> float | None:
        """Largest utilisation (NaN stations ignored), None when there is none."""
        if self.utilisation is None:
            return None
        if self.per_station:
            u = np.asarray(self.utilisation, dtype=float)
            if not np.isfinite(u).any():
                return None
            return float(np.nanmax(np.where(np.isfinite(u), u, np.nan)))
        return float(self.utilisation)

    @property
    def governing_index(self) -> int | None:
        """Station of the largest utilisation (per-station criteria)."""
        if not self.per_station or self.max_utilisation is None:
            return None
        u = np.asarray(self.utilisation, dtype=float)
        return int(np.nanargmax(np.where(np.isfinite(u), u, np.nan)))


@dataclass(frozen=True)
class CheckResult:
    """A code's check of one analysis.

    Attributes
    ----------
    code : str
        ``api_rp_2rd``, ``api_rp_16q``, ``dnv_st_f201``.
    title : str
    analysis : str
    arc_length : ndarray
        Stations [m].
    criteria : tuple of CriterionResult
    figures : dict
        Extra key figures for the summary, in output units under unit-carrying keys.
    notes : tuple of str
        Assumptions the report should state.
    """

    code: str
    title: str
    analysis: str
    arc_length: np.ndarray
    criteria: tuple[CriterionResult, ...]
    figures: dict = field(default_factory=dict)
    notes: tuple[str, ...] = ()

    @property
    def utilisation(self) -> np.ndarray:
        """Envelope of the per-station utilisations (NaN where none applies)."""
        out = np.full(np.asarray(self.arc_length).size, np.nan)
        for c in self.criteria:
            if c.per_station:
                u = np.asarray(c.utilisation, dtype=float)
                out = np.fmax(out, u)
        return out

    def governing(self) -> CriterionResult | None:
        """The criterion with the largest utilisation (None if no criterion has one)."""
        rated = [(u, c) for c in self.criteria if (u := c.max_utilisation) is not None]
        if not rated:
            return None
        return max(rated, key=lambda pair: pair[0])[1]

    @property
    def max_utilisation(self) -> float | None:
        """Largest utilisation over all criteria and stations."""
        g = self.governing()
        return None if g is None else g.max_utilisation

    @property
    def governing_arc_length(self) -> float | None:
        """Where the largest utilisation occurs [m]."""
        g = self.governing()
        if g is None:
            return None
        if g.per_station:
            return float(np.asarray(self.arc_length)[g.governing_index])
        return g.arc_length

    @property
    def passed(self) -> bool | None:
        """False when an evaluated criterion fails, True when every evaluated criterion
        passes, None when no criterion was evaluated (nothing was checked: not a pass)."""
        evaluated = [c for c in self.criteria if c.evaluated]
        if not evaluated:
            return None
        return all(c.passed for c in evaluated)

    @property
    def status(self) -> str:
        """``"pass"``, ``"fail"`` or ``"not evaluated"``."""
        return status_of(self.passed)


@dataclass(frozen=True)
class CodeCheck:
    """A code checked against every analysis that gave an envelope.

    Verdict of the code (docs/checks.md, "Not evaluated"): ``fail`` when a criterion of any
    analysis fails; otherwise ``pass`` when at least one criterion was evaluated, with the
    criteria that no analysis evaluated listed in :meth:`not_evaluated`; ``not evaluated``
    when no analysis evaluated any criterion (or no analysis gave an envelope).

    In :meth:`summary`: ``pass`` is True/False for an evaluated code and None (null) for one
    that was not, ``status`` one of ``pass``, ``fail``, ``not evaluated``; ``reason`` says why
    a code was not evaluated; ``not_evaluated`` lists the criteria no analysis evaluated (with
    their reasons in ``not_evaluated_reasons``).
    """

    code: str
    title: str
    results: tuple[CheckResult, ...]

    def governing(self) -> CheckResult | None:
        """The analysis with the largest utilisation."""
        if not self.results:
            return None
        return max(
            self.results, key=lambda r: -1.0 if r.max_utilisation is None else r.max_utilisation
        )

    @property
    def passed(self) -> bool | None:
        """False when an analysis fails, True when at least one passes and none fails, None
        when none was evaluated."""
        verdicts = [r.passed for r in self.results if r.passed is not None]
        if not verdicts:
            return None
        return all(verdicts)

    @property
    def status(self) -> str:
        """``"pass"``, ``"fail"`` or ``"not evaluated"``."""
        return status_of(self.passed)

    def not_evaluated(self) -> dict[str, str]:
        """Criterion name -> reason, for the criteria that no analysis evaluated."""
        reasons: dict[str, str] = {}
        evaluated = set()
        for r in self.results:
            for c in r.criteria:
                if c.evaluated:
                    evaluated.add(c.name)
                else:
                    reasons.setdefault(c.name, c.note or "the analyses give no value for it")
        return {name: why for name, why in reasons.items() if name not in evaluated}

    def reason(self) -> str:
        """Why the code as a whole was not evaluated ("" when it was)."""
        if self.passed is not None:
            return ""
        if not self.results:
            return "no analysis of this case gives a response envelope to check"
        missing = self.not_evaluated()
        reasons = list(dict.fromkeys(missing.values()))
        return "; ".join(reasons) if reasons else "no criterion could be evaluated"

    def summary(self) -> dict[str, Any]:
        """``checks.<code>`` of summary.json (docs/results.md), output units."""
        out: dict[str, Any]
        g = self.governing()
        if g is None or self.passed is None:
            out = {
                "max_utilisation": None,
                "pass": None,
                "status": NOT_EVALUATED,
                "reason": self.reason(),
            }
            missing = self.not_evaluated()
            if missing:
                out["not_evaluated"] = sorted(missing)
            return out
        criterion = g.governing()
        out = {
            "max_utilisation": g.max_utilisation,
            "governing_arc_length_m": g.governing_arc_length,
            "governing_analysis": g.analysis,
            "pass": self.passed,
            "status": self.status,
            "governing_criterion": None if criterion is None else criterion.name,
        }
        failed = sorted({c.name for r in self.results for c in r.criteria if c.passed is False})
        if failed:
            out["failed_criteria"] = failed
        missing = self.not_evaluated()
        if missing:
            out["not_evaluated"] = sorted(missing)
            out["not_evaluated_reasons"] = dict(sorted(missing.items()))
        out.update(g.figures)
        return out


@dataclass(frozen=True)
class FatigueMethodResult:
    """Long-term fatigue of one analysis by one counting method, per station (SI).

    Attributes
    ----------
    method : str
        ``rainflow`` (time histories), ``narrow_band`` or ``dirlik`` (spectra).
    damage_rate : ndarray (n_s,)
        Palmgren-Miner damage per second at the worst point of the wall [1/s].
    life : ndarray (n_s,)
        ``1 / damage_rate`` [s] (inf where there is no damage).
    utilisation : ndarray (n_s,)
        ``DFF x design life x damage rate`` [-]; at most 1 to pass.
    worst_angle : ndarray (n_s,) or None
        Angle of the worst point around the wall from the local x axis toward y [rad].
    sea_state_damage_rate : ndarray (n_sea_states, n_s) or None
        Part of ``damage_rate`` from each sea state, probability times its rate [1/s].
    """

    method: str
    damage_rate: np.ndarray
    life: np.ndarray
    utilisation: np.ndarray
    worst_angle: np.ndarray | None = None
    sea_state_damage_rate: np.ndarray | None = None

    @property
    def governing_index(self) -> int:
        """Station of the shortest life."""
        return int(np.argmax(self.damage_rate))


@dataclass(frozen=True)
class FatigueSeaState:
    """One sea state of a fatigue assessment and its response statistics.

    Attributes
    ----------
    hs, tp, probability : float
        [m], [s], [-].
    heading : float
        Wave heading [rad].
    stress_std : ndarray (n_s,) or None
        Largest standard deviation of the stress around the wall at each station [Pa]
        (random seas; no SCF).
    zero_crossing_period : ndarray (n_s,) or None
        Its zero-up-crossing period [s].
    """

    hs: float
    tp: float
    probability: float
    heading: float = 0.0
    stress_std: np.ndarray | None = None
    zero_crossing_period: np.ndarray | None = None


@dataclass(frozen=True)
class FatigueAssessment:
    """What an analysis hands to the fatigue verdict of the run (``Assessment.fatigue``).

    Attributes
    ----------
    analysis : str
        ``frequency_domain``, ``time_domain``...
    arc_length, elevation : ndarray (n_s,)
        Stations [m].
    methods : tuple of FatigueMethodResult
        In report order.
    headline : str
        The method whose shortest life and utilisation the summary and the PASS/FAIL use.
    sea_states : tuple of FatigueSeaState
    design_fatigue_factor : float
    design_life_years : float
    notes : tuple of str
        Assumptions for the report.
    """

    analysis: str
    arc_length: np.ndarray
    elevation: np.ndarray
    methods: tuple[FatigueMethodResult, ...]
    headline: str
    sea_states: tuple[FatigueSeaState, ...]
    design_fatigue_factor: float
    design_life_years: float
    notes: tuple[str, ...] = ()

    def method(self, name: str) -> FatigueMethodResult:
        """The result of method ``name``."""
        for m in self.methods:
            if m.method == name:
                return m
        raise KeyError(name)

    @property
    def governing(self) -> FatigueMethodResult:
        """The headline method's result."""
        return self.method(self.headline)


@dataclass(frozen=True)
class FatigueCheck:
    """The fatigue verdict of a run (``checks.fatigue`` of summary.json), typed.

    Attributes
    ----------
    assessments : tuple of FatigueAssessment
        One per analysis that gave stress ranges, with damage, life and utilisation per station.
    governing : FatigueAssessment or None
        The one with the shortest life of its headline method; None when nothing was evaluated.
    summary : dict
        ``checks.fatigue`` of summary.json (output units).
    warnings : tuple of Diagnostic
        ``fatigue-not-assessed`` or ``design-check-failed``.
    """

    assessments: tuple[FatigueAssessment, ...]
    governing: FatigueAssessment | None
    summary: dict
    warnings: tuple = ()

    @property
    def passed(self) -> bool | None:
        """True or False when evaluated, None when not (never a pass by default)."""
        return self.summary.get("pass")


@dataclass(frozen=True)
class DesignChecks:
    """Every design check and the fatigue of a run, typed.

    Attributes
    ----------
    codes : tuple of CodeCheck
        One per code of ``criteria:``; each holds per analysis the utilisation per station.
    fatigue : FatigueCheck or None
        None without a ``fatigue:`` block.
    summary : dict
        ``checks`` of summary.json: one entry per code, and ``fatigue``.
    warnings : tuple of Diagnostic
        ``design-check-failed``, ``no-yield-strength`` (the fatigue's are in :attr:`fatigue`).
    """

    codes: tuple[CodeCheck, ...] = ()
    fatigue: FatigueCheck | None = None
    summary: dict = field(default_factory=dict)
    warnings: tuple = ()

    def code(self, name: str) -> CodeCheck:
        """The check of one code (``api_rp_2rd``...)."""
        for check in self.codes:
            if check.code == name:
                return check
        raise KeyError(name)

    def __iter__(self):
        return iter(self.codes)

    def __len__(self) -> int:
        return len(self.codes)
