"""Design criteria, fatigue settings and output options of a case (frozen, SI units, radians).

Every limit is configurable; the defaults are the codes' values as collected in
``docs/standards.md``. Values tagged [M] there (recalled from the standard, no
readable copy seen) are defaults to confirm against the licensed document; the docstrings say
which.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from riser_cli.model.environment import CurrentBin

_DEG = math.pi / 180.0

#: API RP 2RD (1998) design-case factor C_f (standards.md 2.1). ``temporary`` is 1.2 as
#: standards.md [M] recalls for installation cases; the issue text groups it with survival
#: (1.5); 1.2 is the conservative reading until the standard is checked.
API_RP_2RD_DESIGN_FACTORS = {"operating": 1.0, "extreme": 1.2, "temporary": 1.2, "survival": 1.5}

#: DNV-OS-F201 safety class factor gamma_SC (standards.md 2.2, [S] third-party code).
DNV_SAFETY_CLASS_FACTORS = {"low": 1.04, "normal": 1.14, "high": 1.26}

#: Design fatigue factors of DNV-OS-F201 by safety class (standards.md 2.2, [M]).
DNV_DESIGN_FATIGUE_FACTORS = {"low": 3.0, "normal": 6.0, "high": 10.0}


@dataclass(frozen=True)
class ApiRp2rdCriteria:
    """API RP 2RD working-stress check: ``sigma_vM <= C_f C_a sigma_y`` (standards.md 2.1).

    Attributes
    ----------
    design_case : {"operating", "extreme", "temporary", "survival"}
        Selects C_f from :data:`API_RP_2RD_DESIGN_FACTORS`.
    design_factor : float or None
        C_f override [-].
    allowable_factor : float
        Basic allowable C_a [-], 2/3.
    """

    design_case: Literal["operating", "extreme", "temporary", "survival"] = "operating"
    design_factor: float | None = None
    allowable_factor: float = 2.0 / 3.0

    @property
    def cf(self) -> float:
        """The design-case factor C_f in force [-]."""
        if self.design_factor is not None:
            return self.design_factor
        return API_RP_2RD_DESIGN_FACTORS[self.design_case]


@dataclass(frozen=True)
class ApiRp16qCriteria:
    """API RP 16Q drilling-riser limits (standards.md 1.1-1.2; the angle limits are [M]).

    Attributes
    ----------
    mode : {"drilling", "non_drilling"}
        Connected drilling or connected non-drilling.
    upper_mean_angle, upper_max_angle, lower_mean_angle, lower_max_angle : float or None
        Flex-joint angle limits [rad]; None = not checked. Defaults: drilling 2 deg mean and
        4 deg maximum; non-drilling no mean limit and 90 % of ``flex_joint_rating``.
    flex_joint_rating : float
        Rated angle of the flex joints [rad] (non-drilling maximum = 90 % of it).
    stress_fraction : float
        Allowed von Mises stress as a fraction of yield [-]: 0.40 drilling, 0.67 otherwise.
    positive_tension : bool
        Check that the effective tension is positive everywhere.
    tensioners, tensioners_failed : int
        N tensioners, n subject to sudden failure.
    reduction_factor : float
        R_f, vertical tension at the slip ring / tensioner setting [-] ([M], 0.90-0.95).
    weight_tolerance : float
        f_wt, submerged-weight tolerance factor [-] (1.05).
    buoyancy_tolerance : float
        f_bt, buoyancy loss and tolerance factor [-] (0.96, syntactic foam).
    buoyancy_density : float
        Density of the buoyancy material [kg/m^3] for the net lift B_n; 0 (default) books
        its mass in W_s and its gross displacement in B_n (conservative by
        (f_wt - f_bt) x module weight).
    buoyancy_sections : tuple of str or None
        Names of the sections that carry buoyancy; None = every section whose buoyancy
        diameter exceeds its outer diameter.
    internal_area : float or None
        A_i of the mud term [m^2] (main bore plus choke, kill and booster lines); None = the
        bore of the bottom section.
    bare_buoyancy_diameter : float or None
        Displaced diameter of a buoyant joint without its modules (pipe plus auxiliary lines)
        [m]; the modules' volume is the rest of the section's buoyancy diameter. None = the
        section's outer diameter.
    slip_ring_elevation : float or None
        Elevation of the tensioner (slip) ring [m]; W_s and B_n count the riser below it and
        T_min is compared with the effective tension there. None = the top end.
    """

    mode: Literal["drilling", "non_drilling"] = "drilling"
    upper_mean_angle: float | None = 2.0 * _DEG
    upper_max_angle: float | None = 4.0 * _DEG
    lower_mean_angle: float | None = 2.0 * _DEG
    lower_max_angle: float | None = 4.0 * _DEG
    flex_joint_rating: float = 10.0 * _DEG
    stress_fraction: float = 0.40
    positive_tension: bool = True
    tensioners: int = 6
    tensioners_failed: int = 1
    reduction_factor: float = 0.95
    weight_tolerance: float = 1.05
    buoyancy_tolerance: float = 0.96
    buoyancy_density: float = 0.0
    buoyancy_sections: tuple[str, ...] | None = None
    internal_area: float | None = None
    slip_ring_elevation: float | None = None
    bare_buoyancy_diameter: float | None = None


@dataclass(frozen=True)
class DnvStF201Criteria:
    """DNV-ST-F201 (DNV-OS-F201 2010 sec. 5) LRFD combined loading and burst.

    All factors are configurable; those tagged [M] in standards.md 2.2 (load effect factors,
    gamma_m, alpha_U, the collapse data) are defaults to confirm against the standard.

    Attributes
    ----------
    safety_class : {"low", "normal", "high"}
        Selects gamma_SC (1.04 / 1.14 / 1.26).
    gamma_sc : float or None
        Override of the safety class factor [-].
    gamma_m : float
        Material resistance factor [-] (1.15 ULS/ALS) [M].
    gamma_f, gamma_e, gamma_a : float
        Load effect factors, functional / environmental / accidental [-] (1.1 / 1.3 / 1.0) [M].
    alpha_u : float
        Material strength factor [-] (0.96; 1.0 with supplementary requirement U) [M].
    tensile_strength : float or None
        SMTS [Pa]; None = equal to the yield strength (conservative; a warning says so).
    yield_derating, tensile_derating : float
        Temperature derating of f_y and f_u [Pa].
    fabrication_tolerance, corrosion_allowance : float
        t_fab and t_corr [m]: t1 = t - t_fab - t_corr (burst, collapse), t2 = t - t_corr
        (combined); case-wide values of this check, used where the sections give none.
    design_pressure : float
        Internal design pressure at the top of the contents column [Pa] (added to the
        contents' hydrostatic pressure); ``riser.design_pressure`` takes precedence (the case
        layer refuses the two given apart), 0 = not given.
    incidental_factor : float
        p_inc / p_d [-] (1.1) [M].
    ovality : float
        Initial ovality f0 [-] for the collapse pressure (0.005) [M].
    fabrication_factor : float
        alpha_fab of the plastic collapse pressure [-] (1.0 seamless) [M].
    poisson_ratio : float
        [-].
    """

    safety_class: Literal["low", "normal", "high"] = "normal"
    gamma_sc: float | None = None
    gamma_m: float = 1.15
    gamma_f: float = 1.1
    gamma_e: float = 1.3
    gamma_a: float = 1.0
    alpha_u: float = 0.96
    tensile_strength: float | None = None
    yield_derating: float = 0.0
    tensile_derating: float = 0.0
    fabrication_tolerance: float = 0.0
    corrosion_allowance: float = 0.0
    design_pressure: float = 0.0
    incidental_factor: float = 1.1
    ovality: float = 0.005
    fabrication_factor: float = 1.0
    poisson_ratio: float = 0.3

    @property
    def safety_factor(self) -> float:
        """gamma_SC in force [-]."""
        if self.gamma_sc is not None:
            return self.gamma_sc
        return DNV_SAFETY_CLASS_FACTORS[self.safety_class]


@dataclass(frozen=True)
class EulerBucklingCriteria:
    """Euler buckling of a stretch in effective compression (Euler 1744; Timoshenko & Gere
    1961 sec. 2.1): ``|min T_eff| <= pi^2 EI / (K L_c)^2`` over the compressed length L_c.

    Attributes
    ----------
    effective_length_factor : float
        K [-]: 1 pinned-pinned (the default: the riser's end and the point of zero tension
        hold the pipe laterally, not in rotation), 0.5 fixed-fixed, 0.7 fixed-pinned, 2 a
        cantilever.
    """

    effective_length_factor: float = 1.0


@dataclass(frozen=True)
class Criteria:
    """The design codes a case is checked against (None = not checked).

    Attributes
    ----------
    api_rp_2rd, api_rp_16q, dnv_st_f201, euler_buckling : criteria or None
        The codes' limits; None = the code is not checked.
    not_evaluated : {"fail", "ignore"}
        What ``riser run --fail-on-check`` makes of a check (a code, one of its criteria, or
        fatigue) that the run could not evaluate: ``fail`` (exit 1, the default: nothing was
        shown to pass) or ``ignore`` (only real failures exit 1).
    extreme : {"sample_max", "mpm", "p90"}
        Statistic of the time-domain envelopes the codes check: the sample extremes of the
        case's seed, or per station the Gumbel most probable maximum or 90 % value of the seed
        maxima for the storm duration (docs/extreme-statistics.md).
    """

    api_rp_2rd: ApiRp2rdCriteria | None = None
    api_rp_16q: ApiRp16qCriteria | None = None
    dnv_st_f201: DnvStF201Criteria | None = None
    euler_buckling: EulerBucklingCriteria | None = None
    not_evaluated: Literal["fail", "ignore"] = "fail"
    extreme: Literal["sample_max", "mpm", "p90"] = "sample_max"

    def codes(self) -> tuple[str, ...]:
        """Keys of the codes asked for, in a fixed order."""
        return tuple(
            name
            for name in ("api_rp_2rd", "api_rp_16q", "dnv_st_f201", "euler_buckling")
            if getattr(self, name)
        )


@dataclass(frozen=True)
class SeaState:
    """One cell of a wave scatter diagram.

    Attributes
    ----------
    hs, tp : float
        Significant wave height [m], peak period [s].
    probability : float
        Probability of occurrence [-].
    heading : float or None
        Wave heading [rad]; None = that of the case's waves.
    current : CurrentBin or None
        The long-term current profile this sea state runs with (``fatigue.current_profiles``;
        ``probability`` is then the joint one); None = the case's current.
    """

    hs: float
    tp: float
    probability: float
    heading: float | None = None
    current: CurrentBin | None = None


@dataclass(frozen=True)
class FatigueSettings:
    """Fatigue assessment (DNV-RP-C203 2016, DNV-OS-F201 DFF; standards.md 3.5).

    Attributes
    ----------
    sn_curve : str
        DNV-RP-C203 class, B1 .. W3.
    environment : {"air", "seawater_cp", "free_corrosion"}
    scf : float
        Stress concentration factor [-].
    thickness : float or None
        Wall thickness for the thickness effect [m]; None = each section's nominal wall.
    design_fatigue_factor : float
        DFF [-].
    design_life : float
        [year].
    circumferential_points : int
        Points around the wall (at least 8).
    method : {"rainflow", "narrow_band", "dirlik"}
        Rainflow of time histories, or spectral damage from the frequency domain.
    scatter_diagram : tuple of SeaState
        Empty = the case's one sea state with probability 1.
    scatter_source : str
        Where the scatter diagram came from when read from files (files, cells, normalisation
        and lumping), for the report; empty for an inline diagram.
    current_profiles : tuple of CurrentBin
        Long-term current profiles with their probabilities (summing to 1); every sea state
        runs with every profile, the joint probability the product (wave and current taken
        independent). Empty = the case's current all the time.
    """

    sn_curve: str = "F1"
    environment: Literal["air", "seawater_cp", "free_corrosion"] = "seawater_cp"
    scf: float = 1.0
    thickness: float | None = None
    design_fatigue_factor: float = 3.0
    design_life: float = 20.0
    circumferential_points: int = 8
    method: Literal["rainflow", "narrow_band", "dirlik"] = "rainflow"
    scatter_diagram: tuple[SeaState, ...] = ()
    scatter_source: str = ""
    current_profiles: tuple[CurrentBin, ...] = ()


@dataclass(frozen=True)
class Outputs:
    """Optional output files.

    Attributes
    ----------
    xlsx : bool
        Also write ``results.xlsx`` (summary sheet and one sheet per CSV table).
    plots : bool
        Write the PNG plots (``--no-plots`` turns them off too).
    """

    xlsx: bool = False
    plots: bool = True
