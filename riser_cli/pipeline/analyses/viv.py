"""The ``viv`` analysis: vortex-induced vibration by mode (solve), A/D, stress, VIV fatigue and
the drag amplification (assess), the mode and station tables, the sweep and the report
(present)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from riser_cli.case.errors import CaseError, Problem
from riser_cli.checks.fatigue import SECONDS_PER_YEAR
from riser_cli.checks.viv_fatigue import component_damage_rate, history_damage_rate
from riser_cli.model.analyses import VivSettings
from riser_cli.model.case import Case
from riser_cli.model.checks import FatigueAssessment, FatigueMethodResult
from riser_cli.model.criteria import FatigueSettings
from riser_cli.model.quantities import to_output, unit_of
from riser_cli.model.results import (
    Assessment,
    Block,
    Code,
    Column,
    Figure,
    FigureRef,
    Notes,
    Paragraph,
    Presentation,
    Series,
    Strong,
    Table,
    TableBlock,
    TextTable,
)
from riser_cli.numerics.sn_damage import sn_curve
from riser_cli.numerics.viv import drag_amplification
from riser_cli.pipeline.layout import STYLES, along_riser
from riser_cli.pipeline.registry import Analysis, StepProgress
from riser_cli.solvers.viv import (
    CROSS_FLOW,
    VivResponse,
    VivResult,
    solve_viv,
)

NAME = "viv"
TITLE = "Vortex-induced vibration"

METHOD_TITLES = {
    "modal": "modal power balance (SHEAR7 approach)",
    "response_model": "DNV-RP-F105 response curves mode by mode",
    "wake_oscillator": "van der Pol wake oscillator in the time domain (Facchinetti et al. 2004)",
}
#: Analyses that take the amplified drag when ``drag_amplification`` is on.
FED_ANALYSES = ("static", "frequency_domain", "time_domain", "operability")


@dataclass(frozen=True)
class MethodVerdict:
    """One method's numbers at the case's current and its long-term VIV fatigue (SI).

    Attributes
    ----------
    method : str
    damage_rate : ndarray (n,)
        Long-term VIV damage per second at the worst point of the wall [1/s] (SCF and
        thickness effect included; the current distribution's weights when it has one).
    worst_angle : ndarray (n,)
        [rad].
    drag_amplification : ndarray (n,)
        Cd / Cd0 at the case's current [-].
    stress_range : ndarray (n,)
        Largest stress range at the case's current, SCF included [Pa].
    """

    method: str
    damage_rate: np.ndarray
    worst_angle: np.ndarray
    drag_amplification: np.ndarray
    stress_range: np.ndarray


@dataclass(frozen=True)
class VivAssessment(Assessment):
    """The VIV assessment with its typed extras.

    Attributes
    ----------
    verdicts : tuple of MethodVerdict
        Per method that gave numbers, in the settings' order.
    drag_profile : tuple of (arc length [m], Cd/Cd0 [-])
        The headline method's amplification along the riser, for the other analyses.
    """

    verdicts: tuple[MethodVerdict, ...] = ()
    drag_profile: tuple[tuple[float, float], ...] = ()


def solve(case: Case, settings: VivSettings, progress: StepProgress | None) -> VivResult:
    """The modes and every method's response at the case's current, the distribution and
    the sweep."""
    try:
        return solve_viv(case, settings)
    except ValueError as exc:
        if "cannot be scaled" in str(exc):
            raise CaseError(
                [
                    Problem(
                        str(exc),
                        path=("analyses", "viv"),
                        hint="use sweep.scale_factors and current_distribution[].scale, or "
                        "give the current a speed at the surface",
                    )
                ]
            ) from None
        raise


def fatigue_settings(case: Case) -> FatigueSettings:
    """The case's ``fatigue:`` settings, or the defaults (F1 in seawater with CP, DFF 3)."""
    return case.fatigue if case.fatigue is not None else FatigueSettings()


def _damage_rate(
    case: Case, result: VivResult, response: VivResponse
) -> tuple[np.ndarray, np.ndarray]:
    """VIV damage rate [1/s] and worst angle per station, each station on its section's S-N
    curve (``sections[i].sn_curve``, default the fatigue settings')."""
    fatigue = fatigue_settings(case)
    mesh = result.structure.line.mesh
    n = mesh.nodes.size
    section_of = mesh.element_section[np.minimum(np.arange(n), mesh.n_elements - 1)]
    names = [case.riser.sections[int(j)].sn_curve or fatigue.sn_curve for j in section_of]
    rate, angle = np.zeros(n), np.zeros(n)
    for name in dict.fromkeys(names):
        at = np.array([other == name for other in names])
        r, a = _curve_damage_rate(case, result, response, sn_curve(name, fatigue.environment))
        rate[at], angle[at] = r[at], a[at]
    return rate, angle


def _curve_damage_rate(
    case: Case, result: VivResult, response: VivResponse, curve
) -> tuple[np.ndarray, np.ndarray]:
    fatigue = fatigue_settings(case)
    structure = result.structure
    thickness = fatigue.thickness if fatigue.thickness is not None else structure.wall_thickness
    n_points = fatigue.circumferential_points
    if response.stress_history is not None:
        rate = history_damage_rate(
            response.stress_history, response.history_duration, curve, fatigue.scf, thickness
        )
        return rate, np.full(rate.shape, 0.5 * math.pi)
    c = response.components
    if c is None:
        n = structure.arc_length.size
        return np.zeros(n), np.zeros(n)
    return component_damage_rate(
        c.frequency,
        c.share,
        c.stress_range,
        c.in_line,
        c.concurrent,
        curve,
        fatigue.scf,
        thickness,
        n_points,
    )


def _long_term_rate(case: Case, result: VivResult, method: str) -> tuple[np.ndarray, np.ndarray]:
    """Damage rate weighted over the current distribution (the case's current alone when
    there is none)."""
    if not result.long_term:
        return _damage_rate(case, result, result.case_current.response(method))
    total = np.zeros(result.structure.arc_length.size)
    worst = np.zeros_like(total)
    for current in result.long_term:
        rate, angle = _damage_rate(case, result, current.response(method))
        total += current.probability * rate
        worst = np.where(rate > 0.0, angle, worst)
    return total, worst


def _life_years(rate: float) -> float | None:
    """The life of a damage rate [1/s] in the output unit (years; None for no damage)."""
    return None if rate <= 0.0 else float(to_output(1.0 / rate, "fatigue_life"))


def _amplification(settings: VivSettings, response: VivResponse) -> np.ndarray:
    return drag_amplification(
        response.cross_flow_rms, settings.amplification_coefficient, settings.amplification_exponent
    )


def _method_summary(s: np.ndarray, response: VivResponse, verdict: MethodVerdict) -> dict:
    if response.skipped:
        return {"skipped": response.skipped}
    rate = verdict.damage_rate
    i = int(np.argmax(rate)) if np.any(rate > 0.0) else int(np.argmax(response.cross_flow_rms))
    in_line = response.in_line_rms
    return {
        "dominant_mode": response.dominant_mode,
        "excited_modes": list(response.excited_modes),
        "max_amplitude_ratio": float(np.max(response.cross_flow_rms)),
        "max_amplitude_ratio_peak": float(np.max(response.cross_flow_peak)),
        "max_in_line_amplitude_ratio": (
            None if np.all(np.isnan(in_line)) else float(np.nanmax(in_line))
        ),
        "max_stress_range_MPa": float(to_output(np.max(verdict.stress_range), "stress_range")),
        "min_fatigue_life_years": _life_years(float(rate[i])),
        "governing_arc_length_m": float(s[i]),
        "max_drag_amplification": float(np.max(verdict.drag_amplification)),
    }


def _governing_method(methods: dict) -> str | None:
    """The method of the shortest VIV life (None when no method finds damage)."""
    lives = {
        name: m["min_fatigue_life_years"]
        for name, m in methods.items()
        if m.get("min_fatigue_life_years") is not None
    }
    return min(lives, key=lambda name: lives[name]) if lives else None


def _sweep_summary(case: Case, result: VivResult) -> list[dict]:
    rows = []
    for point in result.sweep:
        entry: dict = {
            "surface_speed_m_s": float(point.surface_speed),
            "current_scale": float(point.scale),
        }
        for index, response in enumerate(point.responses):
            rate, _ = _damage_rate(case, result, response)
            values = {
                "dominant_mode": response.dominant_mode,
                "max_amplitude_ratio": float(np.max(response.cross_flow_rms)),
                "min_fatigue_life_years": _life_years(float(np.max(rate))),
            }
            if index == 0:
                entry.update(values)
            entry.setdefault("methods", {})[response.method] = values
        rows.append(entry)
    return rows


def assess(
    case: Case, settings: VivSettings, result: VivResult, progress: StepProgress | None
) -> VivAssessment:
    """Summary keys per method (the first at the top), the VIV fatigue for ``checks.fatigue``,
    the drag-amplification profile."""
    structure = result.structure
    s = structure.arc_length
    fatigue = fatigue_settings(case)
    verdicts = []
    methods: dict = {}
    for response in result.case_current.responses:
        rate, angle = _long_term_rate(case, result, response.method)
        verdict = MethodVerdict(
            method=response.method,
            damage_rate=rate,
            worst_angle=angle,
            drag_amplification=_amplification(settings, response),
            stress_range=response.stress_range * fatigue.scf,
        )
        verdicts.append(verdict)
        methods[response.method] = _method_summary(s, response, verdict)
    head = verdicts[0]
    summary: dict = {"method": head.method, **methods[head.method], "methods": methods}
    summary["governing_method"] = _governing_method(methods)
    summary["modes"] = structure.modes
    summary["elements"] = int(structure.line.mesh.n_elements)
    summary["surface_speed_m_s"] = float(result.case_current.surface_speed)
    if result.long_term:
        summary["current_distribution"] = len(result.long_term)
    if result.sweep:
        summary["sweep"] = _sweep_summary(case, result)
    profile: tuple[tuple[float, float], ...] = ()
    if settings.drag_amplification:
        profile = tuple(
            (float(a), float(f)) for a, f in zip(s, head.drag_amplification, strict=True)
        )
        summary["drag_amplification_applied_to"] = [
            n for n in case.analyses.names() if n in FED_ANALYSES
        ]
    design_years = fatigue.design_fatigue_factor * fatigue.design_life
    assessment = FatigueAssessment(
        analysis=NAME,
        arc_length=s.copy(),
        elevation=structure.elevation.copy(),
        methods=tuple(
            FatigueMethodResult(
                method=v.method,
                damage_rate=v.damage_rate,
                life=np.where(v.damage_rate > 0.0, 1.0 / np.maximum(v.damage_rate, 1e-300), np.inf),
                utilisation=v.damage_rate * SECONDS_PER_YEAR * design_years,
                worst_angle=v.worst_angle,
            )
            for v in verdicts
        ),
        headline=head.method,
        sea_states=(),
        design_fatigue_factor=float(fatigue.design_fatigue_factor),
        design_life_years=float(fatigue.design_life),
        notes=(
            "VIV damage in the case's current"
            + (" weighted by the current distribution" if result.long_term else " all the time"),
        ),
    )
    return VivAssessment(
        summary=summary,
        fatigue=(assessment,) if case.fatigue is not None else (),
        warnings=result.warnings,
        verdicts=tuple(verdicts),
        drag_profile=profile,
    )


# --- layout ---------------------------------------------------------------------------------


def present(
    case: Case, settings: VivSettings, result: VivResult, assessment: VivAssessment
) -> Presentation:
    """``viv_modes.csv``, ``viv.csv``, ``viv_sweep.csv``, the A/D, damage and sweep figures and
    the report section."""
    excited = _excited_table(result)
    tables = [_modes_table(result), _stations_table(result, assessment), excited]
    figures = [_amplitude_figure(result), _life_figure(result, assessment)]
    report: list[Block] = [Paragraph(_intro(case, result))]
    report.append(_method_table(assessment))
    governing = assessment.summary.get("governing_method")
    if governing is not None:
        head = assessment.summary["method"]
        report.append(
            Paragraph(
                (
                    "Governing method (shortest VIV fatigue life): ",
                    Strong(governing),
                    "." if governing == head else f"; the headline method is {head}.",
                )
            )
        )
    report.append(TableBlock(excited, max_rows=40))
    report.append(FigureRef(figures[0].name))
    report.append(FigureRef(figures[1].name))
    if result.sweep:
        tables.append(_sweep_table(result, assessment))
        figures.append(_sweep_figure(result, assessment, "dominant_mode"))
        figures.append(_sweep_figure(result, assessment, "max_amplitude_ratio"))
        report.append(
            Paragraph(
                (
                    "Current sweep: dominant mode and A/D against the surface speed (the "
                    "case's profile scaled), all in ",
                    Code("viv_sweep.csv"),
                    ".",
                )
            )
        )
        report.append(FigureRef(figures[-2].name))
        report.append(FigureRef(figures[-1].name))
    report.append(_notes(case, settings, result, assessment))
    return Presentation(tables=tuple(tables), figures=tuple(figures), report=tuple(report))


def _intro(case: Case, result: VivResult) -> tuple:
    st = result.settings
    names: list = []
    for index, r in enumerate(result.case_current.responses):
        if index:
            names.append(", ")
        names += [Code(r.method), f" ({METHOD_TITLES[r.method]})"]
    return (
        f"VIV of the riser in the case's current (surface speed "
        f"{result.case_current.surface_speed:.3g} m/s) on its {result.structure.modes} lowest "
        f"fe modes (highest {result.structure.frequencies[-1]:.4g} Hz), Strouhal number "
        f"{st.strouhal:g}, power-in half-width {st.bandwidth:g} of the mode frequency. Methods: ",
        *names,
        ". A/D is the root-mean-square cross-flow amplitude over the hydrodynamic diameter. "
        "Method details and assumptions: docs/viv.md.",
    )


def _fmt(value, digits: int = 3) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.{digits}g}"
    return str(value)


def _method_table(assessment: VivAssessment) -> TextTable:
    methods = assessment.summary["methods"]
    rows = []
    for name, m in methods.items():
        if "skipped" in m:
            rows.append(((Strong(name),), "skipped: " + m["skipped"], "", "", "", "", ""))
            continue
        rows.append(
            (
                (Strong(name),) if name == assessment.summary["method"] else name,
                _fmt(m["dominant_mode"]),
                _fmt(m["max_amplitude_ratio"]),
                _fmt(m["max_stress_range_MPa"]),
                _fmt(m["min_fatigue_life_years"]),
                _fmt(m["governing_arc_length_m"], 4),
                _fmt(m["max_drag_amplification"]),
            )
        )
    return TextTable(
        headers=(
            "Method",
            "Dominant mode",
            "Max A/D rms",
            "Max stress range [MPa]",
            "Min VIV life [years]",
            "At s [m]",
            "Max Cd/Cd0",
        ),
        rows=tuple(rows),
        title="VIV by method (the first, in bold, is the headline)",
    )


def _responses(result: VivResult) -> tuple[VivResponse, ...]:
    return tuple(r for r in result.case_current.responses if not r.skipped)


def _modes_table(result: VivResult) -> Table:
    cols: dict[str, list] = {
        k: []
        for k in (
            "method",
            "direction",
            "mode",
            "frequency",
            "excited",
            "start",
            "end",
            "vr_min",
            "vr_max",
            "share",
            "amplitude",
            "ratio",
            "stress",
            "at",
        )
    }
    for r in _responses(result):
        for row in r.modes:
            for key, value in zip(
                cols,
                (
                    r.method,
                    row.direction,
                    str(row.mode),
                    row.frequency,
                    int(row.excited),
                    row.zone_start,
                    row.zone_end,
                    row.reduced_velocity_min,
                    row.reduced_velocity_max,
                    row.time_share,
                    row.amplitude,
                    row.amplitude_ratio_rms,
                    row.stress_range,
                    row.stress_arc_length,
                ),
                strict=True,
            ):
                cols[key].append(value)

    def arr(key: str) -> np.ndarray:
        return np.asarray(cols[key], dtype=float)

    return Table(
        name="viv_modes",
        title="VIV by mode",
        description="One row per method, direction and mode: frequency, excited (1/0), the "
        "power-in zone (arc-length range), the reduced-velocity range over it, the time "
        "share, the modal amplitude at the antinode, the largest rms A/D and stress range "
        "(no SCF) of the mode and where it is.",
        columns=(
            Column("method", tuple(cols["method"])),
            Column("direction", tuple(cols["direction"])),
            Column("mode", tuple(cols["mode"])),
            Column("frequency", arr("frequency")),
            Column("excited", np.asarray(cols["excited"], dtype=int)),
            Column("power_in_start", arr("start")),
            Column("power_in_end", arr("end")),
            Column("reduced_velocity", arr("vr_min"), "min"),
            Column("reduced_velocity", arr("vr_max"), "max"),
            Column("time_share", arr("share")),
            Column("modal_amplitude", arr("amplitude")),
            Column("amplitude_ratio", arr("ratio"), "rms"),
            Column("stress_range", arr("stress"), "max"),
            Column("arc_length", arr("at"), "stress_range_max"),
        ),
    )


def _verdict(assessment: VivAssessment, method: str) -> MethodVerdict:
    return next(v for v in assessment.verdicts if v.method == method)


def _stations_table(result: VivResult, assessment: VivAssessment) -> Table:
    st = result.structure
    columns = [
        Column("arc_length", st.arc_length),
        Column("elevation", st.elevation),
        Column("current_speed", result.case_current.responses[0].speed),
    ]
    for r in _responses(result):
        v = _verdict(assessment, r.method)
        with np.errstate(divide="ignore"):
            life = np.where(v.damage_rate > 0.0, 1.0 / v.damage_rate, np.inf)  # [s]
        m = r.method
        columns += [
            Column("amplitude_ratio", r.cross_flow_rms, f"cross_flow_rms_{m}"),
            Column("amplitude_ratio", r.cross_flow_peak, f"cross_flow_peak_{m}"),
            Column("amplitude_ratio", r.in_line_rms, f"in_line_rms_{m}"),
            Column("drag_amplification", v.drag_amplification, m),
            Column("stress_range", v.stress_range, m),
            Column("fatigue_damage_rate", v.damage_rate, m),
            Column("fatigue_life", life, m),
        ]
    return Table(
        name="viv",
        title="VIV along the riser",
        description="One row per station: current speed, then per method the cross-flow A/D "
        "(rms and peak), the in-line A/D (rms; empty where the method has none), the drag "
        "amplification, the largest stress range (SCF included), the VIV damage per year "
        "(long-term when the case gives a current distribution) and the life.",
        columns=tuple(columns),
    )


def _amplitude_figure(result: VivResult) -> Figure:
    z = result.structure.elevation
    lines = []
    for r in _responses(result):
        lines.append((f"{r.method} cross-flow", r.cross_flow_rms, z))
        if not np.all(np.isnan(r.in_line_rms)):
            lines.append((f"{r.method} in-line", r.in_line_rms, z))
    return along_riser(
        "viv_amplitude",
        "VIV amplitude ratio A/D (rms) along the riser",
        "amplitude_ratio",
        lines,
        label="A/D rms",
    )


def _life_figure(result: VivResult, assessment: VivAssessment) -> Figure:
    z = result.structure.elevation
    lines = []
    for r in _responses(result):
        rate = _verdict(assessment, r.method).damage_rate
        lines.append((r.method, np.where(rate > 0.0, rate, np.nan), z))
    return along_riser(
        "viv_damage",
        "VIV fatigue damage per year along the riser",
        "fatigue_damage_rate",
        lines,
        label="VIV damage per year",
        log=True,
    )


def _excited_table(result: VivResult) -> Table:
    rows = [
        (r.method, row)
        for r in _responses(result)
        for row in r.modes
        if row.excited and row.direction == CROSS_FLOW
    ]
    return Table(
        name="viv_excited",
        title="Excited cross-flow modes",
        columns=(
            Column("method", tuple(m for m, _ in rows)),
            Column("mode", tuple(str(row.mode) for _, row in rows)),
            Column("frequency", np.array([row.frequency for _, row in rows])),
            Column("power_in_start", np.array([row.zone_start for _, row in rows])),
            Column("power_in_end", np.array([row.zone_end for _, row in rows])),
            Column("time_share", np.array([row.time_share for _, row in rows])),
            Column(
                "amplitude_ratio", np.array([row.amplitude_ratio_rms for _, row in rows]), "rms"
            ),
            Column("stress_range", np.array([row.stress_range for _, row in rows]), "max"),
        ),
    )


def _sweep_rows(assessment: VivAssessment) -> list[dict]:
    return list(assessment.summary.get("sweep", []))


def _sweep_table(result: VivResult, assessment: VivAssessment) -> Table:
    method, speed, scale, mode, ratio, life = ([] for _ in range(6))
    for row in _sweep_rows(assessment):
        for name, values in row["methods"].items():
            method.append(name)
            speed.append(row["surface_speed_m_s"])
            scale.append(row["current_scale"])
            mode.append("" if values["dominant_mode"] is None else str(values["dominant_mode"]))
            ratio.append(values["max_amplitude_ratio"])
            v = values["min_fatigue_life_years"]
            life.append(math.inf if v is None else v * unit_of("fatigue_life").si_per_unit)
    return Table(
        name="viv_sweep",
        title="VIV against current speed",
        description="One row per method and sweep speed: the dominant cross-flow mode, the "
        "largest rms A/D and the shortest VIV fatigue life if that current blew all the time.",
        columns=(
            Column("method", tuple(method)),
            Column("surface_speed", np.asarray(speed, dtype=float)),
            Column("current_scale", np.asarray(scale, dtype=float)),
            Column("mode", tuple(mode), "dominant"),
            Column("amplitude_ratio", np.asarray(ratio, dtype=float), "rms_max"),
            Column("fatigue_life", np.asarray(life, dtype=float), "min"),
        ),
    )


#: Sweep figures by summary key: file stem, title, quantity, axis label.
SWEEP_FIGURES = {
    "dominant_mode": ("viv_sweep_mode", "Dominant cross-flow mode", "mode", "Dominant mode"),
    "max_amplitude_ratio": (
        "viv_sweep_amplitude",
        "Largest A/D (rms)",
        "amplitude_ratio",
        "A/D rms",
    ),
}


def _sweep_figure(result: VivResult, assessment: VivAssessment, key: str) -> Figure:
    rows = _sweep_rows(assessment)
    speeds = np.array([row["surface_speed_m_s"] for row in rows])
    methods = list(rows[0]["methods"]) if rows else []
    series = []
    for index, name in enumerate(methods):
        values = np.array(
            [
                np.nan if row["methods"][name][key] is None else row["methods"][name][key]
                for row in rows
            ],
            dtype=float,
        )
        series.append(Series(name, speeds, values, STYLES[index % len(STYLES)] + "o"))
    name, title, quantity, label = SWEEP_FIGURES[key]
    return Figure(
        name=name,
        title=f"{title} against surface current speed",
        x_quantity="surface_speed",
        y_quantity=quantity,
        x_label="Surface current speed",
        y_label=label,
        series=tuple(series),
    )


def _notes(
    case: Case, settings: VivSettings, result: VivResult, assessment: VivAssessment
) -> Notes:
    fatigue = fatigue_settings(case)
    items: list = [
        f"Fatigue: S-N curve {fatigue.sn_curve} ({fatigue.environment}), SCF {fatigue.scf:g}, "
        f"DFF {fatigue.design_fatigue_factor:g}"
        + (
            ""
            if case.fatigue is not None
            else " (defaults: the case has no fatigue: block, so "
            "the VIV damage does not enter checks.fatigue)"
        ),
        "Stress range = 2 E (D_strength / 2) |curvature| A per mode (the mode shapes of the fe "
        "natural-frequency model); cross-flow and in-line bending act about the two axes of the "
        "section and their damage adds at each point around the wall.",
    ]
    if result.long_term:
        items.append(
            f"Long-term VIV damage: {len(result.long_term)} currents of the distribution, "
            f"probabilities summing to {sum(c.probability for c in result.long_term):.3g}."
        )
    if assessment.drag_profile:
        fed = assessment.summary.get("drag_amplification_applied_to", [])
        items.append(
            "Drag amplification of the headline method (Cd/Cd0 up to "
            f"{max(f for _, f in assessment.drag_profile):.3g}) is applied to: "
            + (", ".join(fed) if fed else "no other analysis of this case")
            + " (one iteration)."
        )
    for r in result.case_current.responses:
        items += [f"{r.method}: {note}" for note in r.notes]
    if result.sweep and "wake_oscillator" in settings.methods:
        items.append("The sweep runs the frequency-domain methods only (not wake_oscillator).")
    return Notes(tuple(items))


ANALYSIS = Analysis(
    name=NAME,
    title=TITLE,
    settings=VivSettings,
    solve=solve,
    assess=assess,
    present=present,
)
