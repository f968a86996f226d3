"""API RP 2RD (1998) working-stress check of riser pipe (standards.md 2.1).

``sigma_vM <= C_f sigma_a`` with the basic allowable ``sigma_a = C_a sigma_y``, ``C_a = 2/3``
and the design-case factor C_f (1.0 operating, 1.2 extreme, 1.5 survival). The von Mises
stress combines the wall tension and bending stresses with the Lame hoop and radial stresses
(:func:`riser_cli.physics.stress.pipe_stresses`, API RP 2RD sec. 4).

Wang, Zhou & Hu (2025, eqs 25-29) also quote the limits of each load acting alone:
``T_lim = A sigma_allow`` (tension) and ``M_lim = Z sigma_allow`` (bending) with the elastic
section modulus ``Z = pi (D^4 - d^4) / (32 D)``; :func:`tension_limit` and
:func:`moment_limit` give them (reported as key figures, not as criteria: the code's criterion
is the von Mises stress).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from riser_cli.model.checks import CheckResult, CriterionResult, StationEnvelope
from riser_cli.model.criteria import ApiRp2rdCriteria
from riser_cli.model.quantities import to_output
from riser_cli.physics.properties import circle_area, tube_area, tube_second_moment
from riser_cli.physics.stress import pipe_stresses

CODE = "api_rp_2rd"
TITLE = "API RP 2RD working stress"


def _passed(utilisation: np.ndarray) -> bool | None:
    """True when every finite utilisation is <= 1; None when there is none (not evaluated)."""
    finite = np.isfinite(utilisation)
    if not finite.any():
        return None
    return bool(np.all(utilisation[finite] <= 1.0))


def allowable_stress(yield_strength, cf: float = 1.0, ca: float = 2.0 / 3.0):
    """``sigma_allow = C_f C_a sigma_y`` [Pa]."""
    return cf * ca * np.asarray(yield_strength, dtype=float)


def steel_area(outer_diameter, inner_diameter):
    """``A = pi/4 (D^2 - d^2)`` [m^2] (:func:`riser_cli.physics.properties.tube_area`)."""
    return tube_area(np.asarray(outer_diameter, float), np.asarray(inner_diameter, float))


def section_modulus(outer_diameter, inner_diameter):
    """Elastic section modulus of a tube ``Z = pi (D^4 - d^4) / (32 D)`` [m^3]."""
    d_o, d_i = np.asarray(outer_diameter, float), np.asarray(inner_diameter, float)
    return 2.0 * tube_second_moment(d_o, d_i) / d_o  # I / (D / 2)


def tension_limit(outer_diameter, inner_diameter, sigma_allow):
    """Tension alone at the allowable stress ``T_lim = A sigma_allow`` [N]."""
    return steel_area(outer_diameter, inner_diameter) * sigma_allow


def moment_limit(outer_diameter, inner_diameter, sigma_allow):
    """Bending moment alone at the allowable stress ``M_lim = Z sigma_allow`` [N*m]."""
    return section_modulus(outer_diameter, inner_diameter) * sigma_allow


def design_internal_pressure(env: StationEnvelope) -> np.ndarray:
    """Bore pressure of the API RP 2RD check at each station [Pa]: the design pressure where
    the riser gives one (API RP 2RD sec. 4.2: the design load cases take the design
    pressure), the operating pressure of the analysis otherwise."""
    if env.design_pressure is None:
        return np.asarray(env.internal_pressure, dtype=float)
    return env.bore_pressure(env.design_pressure)


def von_mises_envelope(env: StationEnvelope) -> np.ndarray:
    """Largest von Mises stress at each station [Pa], both fibres
    (:func:`riser_cli.physics.stress.pipe_stresses`).

    ``env.von_mises_max`` when the analysis gives it and the check's wall and pressure are the
    analysis' (nominal wall, operating pressure); otherwise the larger of the von Mises
    stresses with the minimum and maximum wall tension, each with the maximum bending moment
    (conservative where the extremes do not coincide), on the corroded wall (bore
    ``ID + 2 t_corr``) with the design pressure. The wall tension follows the pressure and
    the bore: ``T_wall = T_eff + p_i A_i - p_o A_o`` with the check's ``p_i`` and ``A_i``.
    """
    corroded = env.corrosion_allowance is not None
    if env.von_mises_max is not None and env.design_pressure is None and not corroded:
        return np.asarray(env.von_mises_max, dtype=float)
    d_o = np.asarray(env.outer_diameter, dtype=float)
    d_i = env.strength_inner_diameter
    p_i = design_internal_pressure(env)
    if env.design_pressure is None and not corroded:
        walls = (env.wall_tension_min, env.wall_tension_max)
    else:
        shift = p_i * circle_area(d_i) - np.asarray(env.internal_pressure) * circle_area(
            np.asarray(env.inner_diameter, dtype=float)
        )
        walls = (env.wall_tension_min + shift, env.wall_tension_max + shift)
    area = steel_area(d_o, d_i)
    inertia = tube_second_moment(d_o, d_i)
    low, high = (
        pipe_stresses(
            wall,
            env.bending_moment_max,
            p_i,
            env.external_pressure,
            d_o,
            d_i,
            area,
            inertia,
        ).von_mises
        for wall in walls
    )
    return np.maximum(low, high)


def check(env: StationEnvelope, criteria: ApiRp2rdCriteria) -> CheckResult:
    """API RP 2RD check of one analysis: utilisation ``sigma_vM / (C_f C_a sigma_y)``."""
    sigma_allow = allowable_stress(env.yield_strength, criteria.cf, criteria.allowable_factor)
    vm = von_mises_envelope(env)
    with np.errstate(invalid="ignore", divide="ignore"):
        utilisation = vm / sigma_allow
    criterion = CriterionResult(
        name="von_mises",
        description=(
            f"von Mises stress <= C_f C_a sigma_y = {criteria.cf:g} x "
            f"{criteria.allowable_factor:.4g} x yield ({criteria.design_case} design case)"
        ),
        utilisation=utilisation,
        passed=_passed(utilisation),
        quantity="von_mises_stress",
        note="" if np.isfinite(utilisation).any() else "no section has a yield_strength",
    )
    index = criterion.governing_index
    notes = []
    if not np.isfinite(np.asarray(env.yield_strength, float)).all():
        notes.append("stations without a yield_strength are not checked")
    if env.design_pressure is not None:
        notes.append(
            "bore pressure: the design pressure "
            f"{env.design_pressure / 1e6:.6g} MPa at the reference elevation with the contents' "
            "head (von Mises from the tension and moment extremes)"
        )
    if env.corrosion_allowance is not None:
        notes.append(
            "stresses on the corroded wall (bore ID + 2 t_corr, corrosion allowance up to "
            f"{float(np.max(env.corrosion_allowance)) * 1e3:.6g} mm)"
        )
    figures = {}
    if index is not None:
        criterion = replace(criterion, value=float(vm[index]), limit=float(sigma_allow[index]))
        d_o, d_i = env.outer_diameter[index], env.strength_inner_diameter[index]
        s_a = float(sigma_allow[index])
        figures = {
            "design_factor": criteria.cf,
            "allowable_stress_MPa": float(to_output(s_a, "von_mises_stress")),
            "tension_limit_kN": float(to_output(tension_limit(d_o, d_i, s_a), "effective_tension")),
            "moment_limit_kNm": float(to_output(moment_limit(d_o, d_i, s_a), "bending_moment")),
        }
    return CheckResult(
        code=CODE,
        title=TITLE,
        analysis=env.analysis,
        arc_length=np.asarray(env.arc_length, dtype=float),
        criteria=(criterion,),
        figures=figures,
        notes=tuple(notes),
    )
