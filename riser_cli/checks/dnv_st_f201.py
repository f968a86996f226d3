"""DNV-ST-F201 (= DNV-OS-F201 2010, sec. 5 C/D) LRFD combined loading, burst and collapse.

All equations are [M] in standards.md 2.2 (recalled from the standard, no readable copy seen);
the factors are configurable (:class:`riser_cli.model.criteria.DnvStF201Criteria`).

Design loads: ``M_d = gamma_F M_F + gamma_E M_E`` and ``T_ed = gamma_F T_eF + gamma_E T_eE``
(functional and environmental parts; accidental loads are not modelled).

Net internal overpressure (p_ld > p_e)::

    {gamma_SC gamma_m} [ |M_d|/M_k sqrt(1 - q^2) + (T_ed/T_k)^2 ] + q^2 <= 1,
    q = (p_ld - p_e) / p_b(t2)

Net external overpressure (p_ld <= p_e, valid for D/t2 < 45)::

    {gamma_SC gamma_m}^2 [ |M_d|/M_k + (T_ed/T_k)^2 ]^2
        + {gamma_SC gamma_m}^2 ((p_e - p_min)/p_c(t2))^2 <= 1

Capacities: ``M_k = f_y alpha_c (D - t2)^2 t2``, ``T_k = f_y alpha_c pi (D - t2) t2``,
``alpha_c = (1 - beta) + beta f_u/f_y`` with ``beta`` from D/t2 and q_h; burst resistance
``p_b(t) = 2/sqrt(3) 2t/(D - t) min(f_y, f_u/1.15)``; burst check
``(p_li - p_e) <= p_b(t1) / (gamma_m gamma_SC)``; collapse pressure from
``(p_c - p_el)(p_c^2 - p_p^2) = p_c p_el p_p f0 D/t`` with ``p_el = 2E (t/D)^3 / (1 - nu^2)``
and ``p_p = f_y alpha_fab 2t/D``; hoop buckling (collapse, sec. 5 D 400)
``(p_e - p_min) <= p_c(t1) / (gamma_m gamma_SC)``. The utilisation reported is the left-hand
side of each combined inequality (1 = at the limit), and of the burst and collapse checks the
ratio of their two sides.

Pressures (docs/checks.md): the local design pressure ``p_ld`` and incidental pressure
``p_li`` are those load cases' pressures at the reference elevation plus the contents' head
(:meth:`StationEnvelope.bore_pressure`; design: the riser's, else the criteria's, else the
operating pressure; incidental: the riser's, else ``incidental_factor`` x design); ``p_min``
is the contents column alone. Walls ``t1 = t - t_fab - t_corr``, ``t2 = t - t_corr`` per
station from the sections' allowances, or the criteria's case-wide ones.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from riser_cli.model.checks import CheckResult, CriterionResult, StationEnvelope
from riser_cli.model.criteria import DnvStF201Criteria

CODE = "dnv_st_f201"
TITLE = "DNV-ST-F201 combined loading (LRFD)"

_SQRT3 = math.sqrt(3.0)


def _passed(utilisation: np.ndarray) -> bool | None:
    """True when every finite utilisation is <= 1; None when there is none (not evaluated)."""
    finite = np.isfinite(utilisation)
    if not finite.any():
        return None
    return bool(np.all(utilisation[finite] <= 1.0))


def burst_resistance(diameter, thickness, f_y, f_u):
    """``p_b(t) = (2/sqrt(3)) (2t / (D - t)) min(f_y, f_u / 1.15)`` [Pa]."""
    d, t = np.asarray(diameter, float), np.asarray(thickness, float)
    return 2.0 / _SQRT3 * (2.0 * t / (d - t)) * np.minimum(f_y, np.asarray(f_u, float) / 1.15)


def strain_hardening_factor(diameter, t2, f_y, f_u, net_internal, p_b):
    """``alpha_c = (1 - beta) + beta f_u / f_y`` with beta from D/t2 and q_h [-]."""
    d_t = np.asarray(diameter, float) / np.asarray(t2, float)
    q_h = np.where(net_internal > 0.0, net_internal / p_b * 2.0 / _SQRT3, 0.0)
    beta = np.where(
        d_t < 15.0,
        0.4 + q_h,
        np.where(d_t <= 60.0, (0.4 + q_h) * (60.0 - d_t) / 45.0, 0.0),
    )
    return (1.0 - beta) + beta * np.asarray(f_u, float) / np.asarray(f_y, float)


def plastic_moment(f_y, alpha_c, diameter, t2):
    """``M_k = f_y alpha_c (D - t2)^2 t2`` [N*m]."""
    return f_y * alpha_c * (np.asarray(diameter, float) - t2) ** 2 * t2


def plastic_tension(f_y, alpha_c, diameter, t2):
    """``T_k = f_y alpha_c pi (D - t2) t2`` [N]."""
    return f_y * alpha_c * math.pi * (np.asarray(diameter, float) - t2) * t2


def collapse_pressure(diameter, thickness, youngs_modulus, poisson, f_y, ovality, alpha_fab=1.0):
    """Root p_c of ``(p_c - p_el)(p_c^2 - p_p^2) = p_c p_el p_p f0 D/t`` [Pa] (bisection).

    The left side minus the right is positive at p = 0 and not positive at
    min(p_el, p_p), so the root lies between (60 halvings: relative accuracy 1e-18).
    """
    d = np.atleast_1d(np.asarray(diameter, float))
    t = np.atleast_1d(np.asarray(thickness, float))
    p_el = 2.0 * youngs_modulus * (t / d) ** 3 / (1.0 - poisson**2)
    p_p = np.asarray(f_y, float) * alpha_fab * 2.0 * t / d
    coupling = p_el * p_p * ovality * d / t

    def residual(p):
        return (p - p_el) * (p**2 - p_p**2) - p * coupling

    lo = np.zeros_like(p_el)
    hi = np.minimum(p_el, p_p)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        positive = residual(mid) > 0.0
        lo = np.where(positive, mid, lo)
        hi = np.where(positive, hi, mid)
    return 0.5 * (lo + hi)


def combined_internal(m_d, t_ed, net_internal, m_k, t_k, p_b, gamma_sc, gamma_m):
    """Left side of the net-internal-overpressure criterion [-]."""
    q = np.asarray(net_internal, float) / p_b
    return (
        gamma_sc
        * gamma_m
        * (np.abs(m_d) / m_k * np.sqrt(np.clip(1.0 - q**2, 0.0, None)) + (t_ed / t_k) ** 2)
        + q**2
    )


def combined_external(m_d, t_ed, p_e, p_min, m_k, t_k, p_c, gamma_sc, gamma_m):
    """Left side of the net-external-overpressure criterion [-]."""
    f = (gamma_sc * gamma_m) ** 2
    return f * (np.abs(m_d) / m_k + (t_ed / t_k) ** 2) ** 2 + f * ((p_e - p_min) / p_c) ** 2


#: Why a criterion whose resistance is a function of the yield strength was not evaluated.
NO_YIELD = "no section has a yield_strength"


def _criterion(name: str, description: str, utilisation: np.ndarray) -> CriterionResult:
    """A per-station criterion; not evaluated (no yield strength) when nothing is finite."""
    return CriterionResult(
        name=name,
        description=description,
        utilisation=utilisation,
        passed=_passed(utilisation),
        note=NO_YIELD if not np.isfinite(utilisation).any() else "",
    )


def check(env: StationEnvelope, criteria: DnvStF201Criteria) -> CheckResult:
    """DNV-ST-F201 combined loading, burst and collapse of one analysis, per station."""
    c = criteria
    youngs_modulus = 2.07e11 if env.youngs_modulus is None else env.youngs_modulus
    s = np.asarray(env.arc_length, dtype=float)
    d = np.asarray(env.outer_diameter, float)
    t = 0.5 * (d - np.asarray(env.inner_diameter, float))
    # the sections' own allowances, or the criteria's case-wide ones (never both: case layer)
    t_corr = c.corrosion_allowance if env.corrosion_allowance is None else env.corrosion_allowance
    t_fab = (
        c.fabrication_tolerance if env.fabrication_tolerance is None else env.fabrication_tolerance
    )
    t1 = t - t_fab - t_corr
    t2 = t - t_corr
    smys = np.asarray(env.yield_strength, float)
    smts = smys if c.tensile_strength is None else np.full_like(smys, c.tensile_strength)
    f_y = (smys - c.yield_derating) * c.alpha_u
    f_u = (smts - c.tensile_derating) * c.alpha_u
    p_e = np.asarray(env.external_pressure, float)
    p_design, p_incidental = reference_pressures(env, c)
    p_ld = env.bore_pressure(p_design)
    p_li = env.bore_pressure(p_incidental)
    p_min = env.minimum_internal_pressure  # depressurised: the contents column alone
    gsc, gm = c.safety_factor, c.gamma_m

    # design loads: functional part times gamma_F, the rest times gamma_E
    def design(total, functional):
        total = np.asarray(total, float)
        f = total if functional is None else np.asarray(functional, float)
        return c.gamma_f * f + c.gamma_e * (total - f)

    m_d = design(env.bending_moment_max, env.functional_bending_moment)
    t_ed = np.maximum(
        np.abs(design(env.effective_tension_max, env.functional_effective_tension)),
        np.abs(design(env.effective_tension_min, env.functional_effective_tension)),
    )
    p_b2 = burst_resistance(d, t2, f_y, f_u)
    net = p_ld - p_e
    alpha_c = strain_hardening_factor(d, t2, f_y, f_u, net, p_b2)
    m_k = plastic_moment(f_y, alpha_c, d, t2)
    t_k = plastic_tension(f_y, alpha_c, d, t2)
    internal = combined_internal(m_d, t_ed, np.maximum(net, 0.0), m_k, t_k, p_b2, gsc, gm)
    p_c = collapse_pressure(
        d, t2, youngs_modulus, c.poisson_ratio, f_y, c.ovality, c.fabrication_factor
    )
    external = combined_external(m_d, t_ed, p_e, p_min, m_k, t_k, p_c, gsc, gm)
    combined = np.where(net > 0.0, internal, external)
    p_b1 = burst_resistance(d, t1, f_y, f_u)
    burst = np.maximum(p_li - p_e, 0.0) * gm * gsc / p_b1
    p_c1 = collapse_pressure(
        d, t1, youngs_modulus, c.poisson_ratio, f_y, c.ovality, c.fabrication_factor
    )
    collapse = collapse_utilisation(p_e, p_min, p_c1, gm, gsc)
    notes = []
    slender = (net <= 0.0) & (d / t2 >= 45.0)
    if slender.any():
        notes.append(
            "the net-external-overpressure criterion is stated for D/t2 < 45; "
            f"{int(slender.sum())} stations exceed it"
        )
    if c.tensile_strength is None:
        notes.append("no tensile_strength given: f_u = f_y assumed (conservative)")
    comb = _criterion(
        "combined_loading",
        "LRFD combined bending, effective tension and net pressure "
        f"(gamma_SC {gsc:g}, gamma_m {gm:g}, gamma_F {c.gamma_f:g}, gamma_E {c.gamma_e:g})",
        combined,
    )
    burst_item = _criterion("burst", "(p_li - p_e) <= p_b(t1) / (gamma_m gamma_SC)", burst)
    collapse_item = _criterion(
        "collapse", "(p_e - p_min) <= p_c(t1) / (gamma_m gamma_SC)", collapse
    )
    i = comb.governing_index
    if i is not None:
        comb = replace(comb, value=float(combined[i]), limit=1.0)
    if p_design or p_incidental:
        notes.append(
            f"bore pressures: design {p_design / 1e6:.6g} MPa and incidental "
            f"{p_incidental / 1e6:.6g} MPa at the reference elevation, with the contents' head"
        )
    if env.corrosion_allowance is not None or env.fabrication_tolerance is not None:
        notes.append("t1 and t2 from each section's corrosion allowance and fabrication tolerance")
    figures: dict[str, float] = {"safety_class_factor": gsc}
    if p_design or p_incidental:
        figures["design_pressure_MPa"] = p_design / 1e6
        figures["incidental_pressure_MPa"] = p_incidental / 1e6
    return CheckResult(
        code=CODE,
        title=TITLE,
        analysis=env.analysis,
        arc_length=s,
        criteria=(comb, burst_item, collapse_item),
        figures=figures,
        notes=tuple(notes),
    )


def reference_pressures(env: StationEnvelope, criteria: DnvStF201Criteria) -> tuple[float, float]:
    """Design and incidental contents pressure at the reference elevation [Pa].

    Design: the riser's ``design_pressure``, else the criteria's (at the top; the case layer
    refuses the two given apart), else the operating pressure. Incidental: the riser's
    ``incidental_pressure``, else ``incidental_factor`` (1.1) times the design pressure
    (DNV-ST-F201 sec. 3 B 300: p_inc = 1.1 p_d unless the pressure control system says
    otherwise).
    """
    if env.design_pressure is not None:
        design = env.design_pressure
    elif criteria.design_pressure:
        design = criteria.design_pressure
    else:
        design = env.operating_pressure
    if env.incidental_pressure is not None:
        return design, env.incidental_pressure
    return design, criteria.incidental_factor * design


def collapse_utilisation(p_e, p_min, p_c, gamma_m: float, gamma_sc: float) -> np.ndarray:
    """Hoop buckling (collapse) utilisation ``(p_e - p_min) gamma_m gamma_SC / p_c(t1)`` [-]
    (DNV-ST-F201 sec. 5 D 400; zero under a net internal overpressure)."""
    net = np.maximum(np.asarray(p_e, float) - np.asarray(p_min, float), 0.0)
    return net * gamma_m * gamma_sc / np.asarray(p_c, float)
