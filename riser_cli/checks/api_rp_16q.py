"""API RP 16Q drilling-riser limits and the minimum top tension (standards.md 1.1-1.2).

Limits (defaults of :class:`riser_cli.model.criteria.ApiRp16qCriteria`; the angle values and
the 0.40 factor are [M] in standards.md, i.e. to confirm against the standard):

- von Mises stress <= 0.40 sigma_y connected drilling, 0.67 sigma_y otherwise;
- mean and maximum upper and lower flex-joint angle: 2 deg and 4 deg drilling; non-drilling
  no mean limit and 90 % of the joint's rated angle;
- effective tension positive everywhere along the riser.

Minimum tension (API RP 16Q 1993 sec. 3.3; standards.md 1.2):

``T_SRmin = W_s f_wt - B_n f_bt + A_i (d_m H_m - d_w H_w)`` (minimum slip-ring tension) and
``T_min = T_SRmin N / (R_f (N - n))`` (minimum tensioner setting), with W_s the submerged
weight of the riser (bore flooded with sea water below MWL), B_n the net lift of the buoyancy,
A_i the internal area, d_m H_m and d_w H_w the weight densities and column heights of the mud
and the sea water at the point considered (the bottom of the riser, the lower flex joint).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from riser_cli.checks.api_rp_2rd import von_mises_envelope
from riser_cli.model.checks import CheckResult, CriterionResult, StationEnvelope
from riser_cli.model.criteria import ApiRp16qCriteria
from riser_cli.model.environment import Environment
from riser_cli.model.quantities import to_output
from riser_cli.model.riser import Riser
from riser_cli.physics.properties import (
    circle_area,
    effective_tension_at,
    length_in_air,
    mean_section_properties,
    section_at,
)

CODE = "api_rp_16q"
TITLE = "API RP 16Q drilling riser"


def _passed(utilisation: np.ndarray) -> bool | None:
    """True when every finite utilisation is <= 1; None when there is none (not evaluated)."""
    finite = np.isfinite(utilisation)
    if not finite.any():
        return None
    return bool(np.all(utilisation[finite] <= 1.0))


def minimum_slip_ring_tension(
    submerged_weight: float,
    buoyancy_lift: float,
    internal_area: float,
    mud_weight_density: float,
    mud_height: float,
    water_weight_density: float,
    water_height: float,
    weight_tolerance: float = 1.05,
    buoyancy_tolerance: float = 0.96,
) -> float:
    """``T_SRmin = W_s f_wt - B_n f_bt + A_i (d_m H_m - d_w H_w)`` [N] (API RP 16Q sec. 3.3).

    Parameters
    ----------
    submerged_weight : float
        W_s [N].
    buoyancy_lift : float
        B_n [N].
    internal_area : float
        A_i [m^2].
    mud_weight_density, water_weight_density : float
        d_m, d_w [N/m^3].
    mud_height, water_height : float
        H_m, H_w [m].
    weight_tolerance, buoyancy_tolerance : float
        f_wt, f_bt [-].
    """
    return (
        submerged_weight * weight_tolerance
        - buoyancy_lift * buoyancy_tolerance
        + internal_area * (mud_weight_density * mud_height - water_weight_density * water_height)
    )


def minimum_tensioner_setting(
    slip_ring_tension: float, tensioners: int, failed: int, reduction_factor: float
) -> float:
    """``T_min = T_SRmin N / (R_f (N - n))`` [N] (API RP 16Q sec. 3.3)."""
    if failed >= tensioners:
        raise ValueError("the number of failed tensioners must be below the number of tensioners")
    return slip_ring_tension * tensioners / (reduction_factor * (tensioners - failed))


@dataclass(frozen=True)
class TensionData:
    """The terms of T_SRmin computed from the riser data (SI).

    Attributes
    ----------
    submerged_weight, buoyancy_lift : float
        W_s, B_n [N].
    internal_area : float
        A_i [m^2].
    mud_weight_density, water_weight_density : float
        [N/m^3].
    mud_height, water_height : float
        [m].
    slip_ring_tension, tensioner_setting : float
        T_SRmin, T_min [N].
    """

    submerged_weight: float
    buoyancy_lift: float
    internal_area: float
    mud_weight_density: float
    mud_height: float
    water_weight_density: float
    water_height: float
    slip_ring_tension: float
    tensioner_setting: float


def slip_ring_arc_length(riser: Riser, criteria: ApiRp16qCriteria) -> float:
    """Arc length of the slip ring [m] (0 when ``slip_ring_elevation`` is not given)."""
    if criteria.slip_ring_elevation is None:
        return 0.0
    return min(max(riser.top.elevation - criteria.slip_ring_elevation, 0.0), riser.length)


def tension_data(riser: Riser, environment: Environment, criteria: ApiRp16qCriteria) -> TensionData:
    """W_s, B_n and the mud term from the riser sections, then T_SRmin and T_min.

    Per section of length L (L_w of it below MWL): the buoyancy sections (``buoyancy_sections``
    or those whose buoyancy diameter exceeds the outer diameter) lift
    ``B_n = g (rho_w - rho_b) pi/4 (D_b^2 - D_o^2) L_w`` (rho_b the buoyancy material
    density) and weigh ``W_s = g (m_s - rho_b A_b' + rho_w A_i - rho_w pi/4 D_o^2) L_w
    + g m_s (L - L_w)`` with ``A_b' = pi/4 (D_b^2 - D_o^2)``; other sections weigh
    ``g (m_s + rho_w A_i - rho_w pi/4 D_b^2) L_w + g m_s (L - L_w)``. So ``W_s - B_n`` is the
    submerged weight of the riser with its bore flooded below MWL and empty above it (the
    mud term adds the contents); the bottom mass hangs below the lower flex joint and is left
    out. Only the riser below the slip ring (``slip_ring_elevation``, default the top) counts.
    """
    g, rho_w = environment.gravity, environment.water_density
    ends = riser.section_ends
    s_ring = slip_ring_arc_length(riser, criteria)
    w_s = 0.0
    b_n = 0.0
    for index, section in enumerate(riser.sections):
        start, end = max(ends[index], s_ring), ends[index + 1]
        if end <= start:
            continue
        dry = length_in_air(riser.top.elevation, start, end)
        wet = (end - start) - dry
        # a taper: the exact means over the piece (the weight is linear in them)
        mean = mean_section_properties(
            section, riser.contents_density, environment, start - ends[index], end - ends[index]
        )
        a_i, a_o, a_b = mean.inner_area, mean.outer_area, mean.displaced_area
        mass = mean.structural_mass
        if criteria.buoyancy_sections is not None:
            buoyant = section.name in criteria.buoyancy_sections
        else:
            buoyant = section.buoyancy_diameter > section.outer_diameter
        bare = (
            float(circle_area(criteria.bare_buoyancy_diameter))
            if criteria.bare_buoyancy_diameter is not None
            else a_o
        )
        displaced = bare if buoyant else a_b
        flooded_submerged = g * (mass + rho_w * a_i - rho_w * displaced) * wet
        weight = flooded_submerged + g * mass * dry
        if buoyant:
            a_f = max(0.0, a_b - bare)
            # the buoyancy material's own mass leaves W_s when its density is known
            weight -= g * criteria.buoyancy_density * a_f * wet
            b_n += g * (rho_w - criteria.buoyancy_density) * a_f * wet
        w_s += weight
    bottom = riser.sections[-1]
    internal_area = (
        criteria.internal_area
        if criteria.internal_area is not None
        else float(circle_area(section_at(bottom, bottom.length).inner_diameter))
    )
    z = riser.bottom.elevation
    mud_height = max(0.0, riser.contents_surface_elevation - z)
    water_height = max(0.0, -z)
    d_m = riser.contents_density * g
    d_w = rho_w * g
    tsr = minimum_slip_ring_tension(
        w_s,
        b_n,
        internal_area,
        d_m,
        mud_height,
        d_w,
        water_height,
        criteria.weight_tolerance,
        criteria.buoyancy_tolerance,
    )
    t_min = minimum_tensioner_setting(
        tsr, criteria.tensioners, criteria.tensioners_failed, criteria.reduction_factor
    )
    return TensionData(w_s, b_n, internal_area, d_m, mud_height, d_w, water_height, tsr, t_min)


def _angle(name: str, where: str, value: float | None, limit: float | None, s: float):
    label = f"{where} flex-joint {name.split('_')[0]} angle"
    if limit is None:
        return None
    if value is None:
        return CriterionResult(
            name=f"{where}_{name}",
            description=f"{label} <= {math.degrees(limit):.2f} deg",
            utilisation=None,
            passed=None,
            limit=limit,
            quantity="angle",
            arc_length=s,
            note="the analysis gives no flex-joint angle",
        )
    return CriterionResult(
        name=f"{where}_{name}",
        description=f"{label} <= {math.degrees(limit):.2f} deg",
        utilisation=value / limit,
        passed=bool(value <= limit),
        value=value,
        limit=limit,
        quantity="angle",
        arc_length=s,
    )


def check(
    env: StationEnvelope,
    criteria: ApiRp16qCriteria,
    riser: Riser,
    environment: Environment,
) -> CheckResult:
    """API RP 16Q check of one analysis (stress, tension, minimum top tension, angles)."""
    s = np.asarray(env.arc_length, dtype=float)
    items: list[CriterionResult] = []
    vm = von_mises_envelope(env)
    allow = criteria.stress_fraction * np.asarray(env.yield_strength, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        u = vm / allow
    stress = CriterionResult(
        name="von_mises",
        description=f"von Mises stress <= {criteria.stress_fraction:g} x yield ({criteria.mode})",
        utilisation=u,
        passed=_passed(u),
        quantity="von_mises_stress",
        note="" if np.isfinite(u).any() else "no section has a yield_strength",
    )
    if stress.governing_index is not None:
        i = stress.governing_index
        stress = replace(stress, value=float(vm[i]), limit=float(allow[i]))
    items.append(stress)
    if criteria.positive_tension:
        tension = np.asarray(env.effective_tension_min, dtype=float).copy()
        if riser.bottom.connection == "free":
            # a free end carries only what hangs from it
            tension[-1] = np.inf
        i = int(np.argmin(tension))
        items.append(
            CriterionResult(
                name="positive_tension",
                description="effective tension > 0 everywhere",
                utilisation=None,
                passed=bool(tension[i] > 0.0),
                value=float(tension[i]),
                limit=0.0,
                quantity="effective_tension",
                arc_length=float(s[i]),
            )
        )
    data = tension_data(riser, environment, criteria)
    s_ring = slip_ring_arc_length(riser, criteria)
    ring_tension = effective_tension_at(riser, environment, s_ring)
    where = "top tension" if s_ring == 0.0 else "effective tension at the slip ring"
    items.append(
        CriterionResult(
            name="minimum_top_tension",
            description=(
                f"T_min = T_SRmin N / (R_f (N - n)) <= {where}, with T_SRmin = W_s f_wt "
                "- B_n f_bt + A_i (d_m H_m - d_w H_w)"
            ),
            utilisation=data.tensioner_setting / ring_tension,
            passed=bool(data.tensioner_setting <= ring_tension),
            value=data.tensioner_setting,
            limit=ring_tension,
            quantity="effective_tension",
            arc_length=s_ring,
        )
    )
    length = float(s[-1])
    for where, mean, peak, mean_limit, max_limit, at in (
        (
            "upper",
            env.top_angle_mean,
            env.top_angle_max,
            criteria.upper_mean_angle,
            criteria.upper_max_angle,
            0.0,
        ),
        (
            "lower",
            env.bottom_angle_mean,
            env.bottom_angle_max,
            criteria.lower_mean_angle,
            criteria.lower_max_angle,
            length,
        ),
    ):
        for name, value, limit in (
            ("mean_angle", mean, mean_limit),
            ("max_angle", peak, max_limit),
        ):
            item = _angle(name, where, value, limit, at)
            if item is not None:
                items.append(item)

    def kn(value: float) -> float:
        return float(to_output(value, "effective_tension"))

    figures = {
        "minimum_top_tension_kN": kn(data.tensioner_setting),
        "minimum_slip_ring_tension_kN": kn(data.slip_ring_tension),
        "submerged_weight_kN": kn(data.submerged_weight),
        "buoyancy_lift_kN": kn(data.buoyancy_lift),
        "top_tension_kN": kn(riser.top_tension),
        "slip_ring_tension_kN": kn(ring_tension),
    }
    return CheckResult(
        code=CODE,
        title=TITLE,
        analysis=env.analysis,
        arc_length=s,
        criteria=tuple(items),
        figures=figures,
    )
