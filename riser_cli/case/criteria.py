"""``criteria:``, ``fatigue:`` and ``outputs:`` of a case: mode-dependent defaults, checks, model.

The schema fills the constant defaults; :func:`complete_criteria_defaults` adds those that
depend on other keys (API RP 16Q limits by mode) so that the resolved case shows every limit
in force. Angles stay in degrees in the resolved case and become radians in the model.
"""

from __future__ import annotations

import math

from riser_cli.case.errors import Problem
from riser_cli.case.yamlio import Marks
from riser_cli.model.criteria import (
    ApiRp2rdCriteria,
    ApiRp16qCriteria,
    Criteria,
    DnvStF201Criteria,
    EulerBucklingCriteria,
    FatigueSettings,
    Outputs,
    SeaState,
)
from riser_cli.model.environment import CurrentBin

_DEG = math.pi / 180.0

#: API RP 16Q defaults by mode (standards.md 1.1): angles [deg], stress fraction [-].
API_RP_16Q_MODE_DEFAULTS = {
    "drilling": {
        "upper_mean_angle": 2.0,
        "upper_max_angle": 4.0,
        "lower_mean_angle": 2.0,
        "lower_max_angle": 4.0,
        "stress_fraction": 0.40,
    },
    "non_drilling": {"stress_fraction": 0.67},
}

#: Probabilities of a scatter diagram must sum to 1 within this.
PROBABILITY_TOLERANCE = 1.0e-3


def complete_criteria_defaults(doc: dict) -> None:
    """Fill in, in place, the criteria defaults that depend on other keys."""
    criteria = doc.get("criteria")
    if not isinstance(criteria, dict):
        return
    q = criteria.get("api_rp_16q")
    if isinstance(q, dict):
        for key, value in API_RP_16Q_MODE_DEFAULTS[q.get("mode", "drilling")].items():
            q.setdefault(key, value)
        if q.get("mode") == "non_drilling":
            rating = q.get("flex_joint_rating", 10.0)
            q.setdefault("upper_max_angle", 0.9 * rating)
            q.setdefault("lower_max_angle", 0.9 * rating)


def criteria_problems(doc: dict, marks: Marks, filename: str) -> list[Problem]:
    """Cross-field problems of ``criteria:`` and ``fatigue:``."""
    out: list[Problem] = []

    def add(message: str, path: tuple, hint: str = "") -> None:
        out.append(Problem(message, path=path, line=marks.line(path), hint=hint, file=filename))

    q = (doc.get("criteria") or {}).get("api_rp_16q")
    if isinstance(q, dict) and q.get("tensioners_failed", 1) >= q.get("tensioners", 6):
        add(
            f"tensioners_failed ({q.get('tensioners_failed', 1)}) must be fewer than "
            f"tensioners ({q.get('tensioners', 6)})",
            ("criteria", "api_rp_16q", "tensioners_failed"),
            "n counts the tensioners that may fail suddenly, usually 1 (2 when paired)",
        )
    if isinstance(q, dict) and q.get("buoyancy_sections"):
        names = {s.get("name") for s in doc["riser"]["sections"]}
        for index, name in enumerate(q["buoyancy_sections"]):
            if name not in names:
                add(
                    f"no section is named {name!r}",
                    ("criteria", "api_rp_16q", "buoyancy_sections", index),
                    "available: " + ", ".join(sorted(str(n) for n in names)),
                )
    fatigue = doc.get("fatigue")
    if isinstance(fatigue, dict) and fatigue.get("current_profiles"):
        for issue in current_distribution_problems(
            fatigue["current_profiles"], ("fatigue", "current_profiles"), whole=True
        ):
            add(*issue)
    if isinstance(fatigue, dict) and isinstance(fatigue.get("scatter_diagram"), list):
        total = sum(row[2] for row in fatigue["scatter_diagram"])
        if abs(total - 1.0) > PROBABILITY_TOLERANCE:
            add(
                f"the probabilities of the scatter diagram sum to {total:.6g}, not 1",
                ("fatigue", "scatter_diagram"),
                f"normalise them (tolerance {PROBABILITY_TOLERANCE:g})",
            )
    return out


def current_distribution_problems(
    bins: list, base: tuple, whole: bool
) -> list[tuple[str, tuple, str]]:
    """(message, path, hint) of a long-term current distribution (``analyses.viv.
    current_distribution``, ``fatigue.current_profiles``): scale or surface speed, not both;
    probabilities summing to 1 (``whole``) or to at most 1 (the rest still water)."""
    out = []
    total = sum(b["probability"] for b in bins)
    if whole and abs(total - 1.0) > PROBABILITY_TOLERANCE:
        out.append(
            (
                f"the current profiles' probabilities add up to {total:.6g}, not 1",
                base,
                "every sea state runs with every profile: give each the fraction of the time "
                "it blows (a profile with scale 0 for the time without current)",
            )
        )
    elif not whole and total > 1.0 + 1e-9:
        out.append(
            (
                f"the current distribution's probabilities add up to {total:.6g}, more than 1",
                base,
                "give each current the fraction of the time it blows; the rest is still water",
            )
        )
    for index, b in enumerate(bins):
        if "scale" in b and "surface_speed" in b:
            out.append(
                ("give scale or surface_speed, not both", base + (index, "surface_speed"), "")
            )
    return out


def _deg(value):
    return None if value is None else value * _DEG


def build_criteria(criteria: dict | None) -> Criteria:
    """:class:`Criteria` from the resolved ``criteria:`` block (None = no checks)."""
    if not criteria:
        return Criteria()
    r = criteria.get("api_rp_2rd")
    q = criteria.get("api_rp_16q")
    d = criteria.get("dnv_st_f201")
    api_2rd = None
    if r is not None:
        api_2rd = ApiRp2rdCriteria(
            design_case=r["design_case"],
            design_factor=r.get("design_factor"),
            allowable_factor=r["allowable_factor"],
        )
    api_16q = None
    if q is not None:
        sections = q.get("buoyancy_sections")
        api_16q = ApiRp16qCriteria(
            mode=q["mode"],
            upper_mean_angle=_deg(q.get("upper_mean_angle")),
            upper_max_angle=_deg(q.get("upper_max_angle")),
            lower_mean_angle=_deg(q.get("lower_mean_angle")),
            lower_max_angle=_deg(q.get("lower_max_angle")),
            flex_joint_rating=q["flex_joint_rating"] * _DEG,
            stress_fraction=q["stress_fraction"],
            positive_tension=q["positive_tension"],
            tensioners=int(q["tensioners"]),
            tensioners_failed=int(q["tensioners_failed"]),
            reduction_factor=q["reduction_factor"],
            weight_tolerance=q["weight_tolerance"],
            buoyancy_tolerance=q["buoyancy_tolerance"],
            buoyancy_density=q["buoyancy_density"],
            buoyancy_sections=tuple(sections) if sections is not None else None,
            internal_area=q.get("internal_area"),
            slip_ring_elevation=q.get("slip_ring_elevation"),
            bare_buoyancy_diameter=q.get("bare_buoyancy_diameter"),
        )
    dnv = None
    if d is not None:
        dnv = DnvStF201Criteria(
            safety_class=d["safety_class"],
            gamma_sc=d.get("gamma_sc"),
            gamma_m=d["gamma_m"],
            gamma_f=d["gamma_f"],
            gamma_e=d["gamma_e"],
            gamma_a=d["gamma_a"],
            alpha_u=d["alpha_u"],
            tensile_strength=d.get("tensile_strength"),
            yield_derating=d["yield_derating"],
            tensile_derating=d["tensile_derating"],
            fabrication_tolerance=d["fabrication_tolerance"],
            corrosion_allowance=d["corrosion_allowance"],
            design_pressure=d["design_pressure"],
            incidental_factor=d["incidental_factor"],
            ovality=d["ovality"],
            fabrication_factor=d["fabrication_factor"],
            poisson_ratio=d["poisson_ratio"],
        )
    e = criteria.get("euler_buckling")
    euler = None
    if e is not None:
        euler = EulerBucklingCriteria(effective_length_factor=e["effective_length_factor"])
    return Criteria(
        api_rp_2rd=api_2rd,
        api_rp_16q=api_16q,
        dnv_st_f201=dnv,
        euler_buckling=euler,
        not_evaluated=criteria.get("not_evaluated", "fail"),
        extreme=criteria.get("extreme", "sample_max"),
    )


def build_fatigue(fatigue: dict | None) -> FatigueSettings | None:
    """:class:`FatigueSettings` from the resolved ``fatigue:`` block (None when absent)."""
    if fatigue is None:
        return None
    rows = fatigue.get("scatter_diagram") or []
    return FatigueSettings(
        sn_curve=fatigue["sn_curve"],
        environment=fatigue["environment"],
        scf=fatigue["scf"],
        thickness=fatigue.get("thickness"),
        design_fatigue_factor=fatigue["design_fatigue_factor"],
        design_life=fatigue["design_life"],
        circumferential_points=int(fatigue["circumferential_points"]),
        method=fatigue["method"],
        scatter_diagram=tuple(
            SeaState(row[0], row[1], row[2], _deg(row[3]) if len(row) > 3 else None) for row in rows
        ),
        scatter_source=_describe_source(fatigue.get("scatter_source")),
        current_profiles=tuple(
            CurrentBin.from_options(b) for b in fatigue.get("current_profiles") or ()
        ),
    )


def _describe_source(source: dict | None) -> str:
    """A sentence on a scatter diagram read from files (``scatter_source`` of the loader)."""
    if not source:
        return ""
    text = (
        f"Scatter diagram read from {', '.join(source['files'])}: {source['cells']} non-empty "
        f"cells, probabilities = occurrences / total ({source['total_occurrences']:g})"
    )
    lump = source.get("lump")
    if lump:
        text += (
            f"; lumped into {lump['blocks']} blocks (Hs step {lump['hs_step']:.4g} m, Tp step "
            f"{lump['tp_step']:.4g} s), each keeping its probability, Hs = (sum p Hs^m / sum p)"
            f"^(1/m) with m = {lump['exponent']:g} and Tp the probability-weighted mean"
        )
    return text + "."


def build_outputs(outputs: dict | None) -> Outputs:
    """:class:`Outputs` from the resolved ``outputs:`` block."""
    if not outputs:
        return Outputs()
    return Outputs(xlsx=bool(outputs["xlsx"]), plots=bool(outputs["plots"]))
