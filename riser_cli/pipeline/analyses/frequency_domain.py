"""The ``frequency_domain`` analysis: solve, assess (summary, envelope, spectral fatigue) and
present (tables, plots, report) the solver's answer."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np

from riser_cli.case.errors import CaseError, Problem
from riser_cli.checks.envelope import response_envelope, von_mises_from_extremes
from riser_cli.model.analyses import FrequencyDomainSettings
from riser_cli.model.case import Case
from riser_cli.model.checks import FatigueAssessment
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.quantities import to_output
from riser_cli.model.results import (
    Assessment,
    Block,
    Column,
    Figure,
    FigureRef,
    KeyFigures,
    Paragraph,
    Presentation,
    Series,
    Strong,
    Table,
    TableBlock,
)
from riser_cli.model.vessel import RAO_DOFS, HarmonicMotion, RaoMotion
from riser_cli.physics.vessel_motion import interpolate_raos
from riser_cli.pipeline.assess_fatigue import frequency_domain_fatigue
from riser_cli.pipeline.case_data import spreading_text, wave_text
from riser_cli.pipeline.layout import STYLES, along_riser, with_unit
from riser_cli.pipeline.registry import Analysis, StepProgress
from riser_cli.solvers.frequency_domain import (
    FrequencyDomainError,
    FrequencyDomainResult,
    MethodResult,
    solve_frequency_domain,
)

NAME = "frequency_domain"
TITLE = "Frequency-domain dynamics"

_ROTATIONS = ("roll", "pitch", "yaw")
#: Line styles of the methods (and of the spectra's stations) in turn.


def solve(
    case: Case, settings: FrequencyDomainSettings, progress: StepProgress | None = None
) -> FrequencyDomainResult:
    """Solve the case in the frequency domain; a case the solver cannot handle is reported as
    an input problem (:class:`~riser_cli.case.errors.CaseError` at ``analyses.frequency_domain``).
    """
    try:
        return solve_frequency_domain(case, settings)
    except FrequencyDomainError as exc:
        raise CaseError([Problem(str(exc), path=("analyses", NAME), hint=exc.hint)]) from None


def assess(
    case: Case,
    settings: FrequencyDomainSettings,
    result: FrequencyDomainResult,
    progress: StepProgress | None = None,
) -> Assessment:
    """Summary, the first method's design-check envelope, the solver's warnings and, with
    ``fatigue:``, the spectral fatigue over the sea states
    (:func:`riser_cli.pipeline.assess_fatigue.frequency_domain_fatigue`).

    What a batch keeps of each variant: the envelope and the fatigue go with the summary, so
    that the design-check verdicts are there without the layout.
    """
    envelopes = (envelope_of(case, settings, result, result.methods[0]),) if result.methods else ()
    fatigue: FatigueAssessment | None = None
    fatigue_warnings: tuple[Diagnostic, ...] = ()
    if case.fatigue is not None:
        fatigue, fatigue_warnings = frequency_domain_fatigue(case, settings, result)
    return Assessment(
        summary=summary_of(case, settings, result),
        envelopes=envelopes,
        fatigue=() if fatigue is None else (fatigue,),
        warnings=tuple(result.warnings) + tuple(fatigue_warnings),
    )


def summary_of(
    case: Case, settings: FrequencyDomainSettings, result: FrequencyDomainResult
) -> dict:
    """``summary.json`` keys of the analysis: the first method's, and each method's (a method
    that gives no numbers for this riser: ``{"skipped": reason}``)."""
    p = result.problem
    if not result.methods:
        name, reason = next(iter(result.skipped.items()))
        summary = {"method": name, "skipped": reason, "wave_components": int(p.omega.size)}
        summary.update({k: {"skipped": r} for k, r in result.skipped.items()})
        return summary
    first = result.methods[0]
    summary = {"method": first.method, "wave_components": int(p.omega.size)}
    summary.update(method_summary(case, settings, result, first))
    if len(settings.methods) > 1:
        for name in settings.methods:
            if name in result.skipped:
                summary[name] = {"skipped": result.skipped[name]}
            else:
                summary[name] = method_summary(case, settings, result, result.method(name))
    return summary


def envelope_of(case: Case, settings, result: FrequencyDomainResult, m: MethodResult):
    """The design-check envelope of one method (see docs/checks.md).

    Effective tension mean -/+ the dynamic extreme (amplitude, or most probable maximum in a
    random sea); bending stress and moment the total of the mean and the dynamic extreme; von
    Mises from those extremes (:func:`riser_cli.checks.envelope.von_mises_from_extremes`);
    flex-joint angles across the joints (the solver's
    :func:`~riser_cli.solvers.frequency_domain.response.joint_angles`: the top's relative to the
    vessel's vertical, which turns with pitch and roll), mean = the static angle, maximum =
    static + dynamic extreme.
    """
    p = result.problem
    tot = m.envelope.total
    angles = m.joint_angles or {}
    return response_envelope(
        NAME,
        p.line,
        case.riser,
        effective_tension_min=tot["effective_tension_min"],
        effective_tension_max=tot["effective_tension_max"],
        bending_moment_max=tot["bending_moment_max"],
        von_mises_max=von_mises_from_extremes(
            p.line,
            tot["effective_tension_min"],
            tot["effective_tension_max"],
            tot["bending_moment_max"],
        ),
        bending_stress_max=tot["bending_stress_max"],
        top_angle_mean=angles.get("top_mean"),
        top_angle_max=angles.get("top_max"),
        bottom_angle_mean=angles.get("bottom_mean"),
        bottom_angle_max=angles.get("bottom_max"),
    )


def _out(value: float, quantity: str) -> float:
    return float(to_output(value, quantity))


def method_summary(
    case: Case, settings: FrequencyDomainSettings, result: FrequencyDomainResult, m: MethodResult
) -> dict:
    """Summary keys of one method (output units)."""
    env = m.envelope
    nodes = result.problem.nodes
    dyn, ext, tot = env.dynamic, env.extreme, env.total
    i_stress = int(np.argmax(ext["bending_stress"]))
    i_total = int(np.argmax(tot["bending_stress_max"]))
    von_mises = envelope_of(case, settings, result, m).von_mises_max
    out: dict[str, Any] = {
        "max_bending_stress_amplitude_MPa": _out(ext["bending_stress"][i_stress], "bending_stress"),
        "max_bending_stress_amplitude_arc_length_m": float(nodes[i_stress]),
        "max_displacement_amplitude_m": _out(ext["displacement"].max(), "displacement"),
        "bottom_angle_amplitude_deg": _out(ext["angle"][-1], "angle"),
        "top_angle_amplitude_deg": _out(ext["angle"][0], "angle"),
        "max_bending_moment_amplitude_kNm": _out(ext["bending_moment"].max(), "bending_moment"),
        "max_effective_tension_amplitude_kN": _out(
            ext["effective_tension"].max(), "effective_tension"
        ),
        "max_bending_stress_MPa": _out(tot["bending_stress_max"][i_total], "bending_stress"),
        "max_bending_stress_arc_length_m": float(nodes[i_total]),
        "max_displacement_m": _out(tot["displacement_max"].max(), "displacement"),
        "max_top_angle_deg": _out(tot["angle_max"][0], "angle"),
        "max_bottom_angle_deg": _out(tot["angle_max"][-1], "angle"),
        "max_effective_tension_kN": _out(tot["effective_tension_max"].max(), "effective_tension"),
        "min_effective_tension_kN": _out(tot["effective_tension_min"].min(), "effective_tension"),
        "max_bending_moment_kNm": _out(tot["bending_moment_max"].max(), "bending_moment"),
        "linearisation_iterations": int(m.iterations),
        "linearisation_residual": float(m.residual),
    }
    if von_mises is not None and von_mises.size:
        out["max_von_mises_stress_MPa"] = _out(float(np.max(von_mises)), "von_mises_stress")
        out["max_von_mises_stress_arc_length_m"] = float(nodes[int(np.argmax(von_mises))])
    if not env.regular:
        i_std = int(np.argmax(dyn["bending_stress"]))
        out.update(
            {
                "max_bending_stress_std_MPa": _out(dyn["bending_stress"][i_std], "bending_stress"),
                "max_bending_stress_std_arc_length_m": float(nodes[i_std]),
                "max_displacement_std_m": _out(dyn["displacement"].max(), "displacement"),
                "top_angle_std_deg": _out(dyn["angle"][0], "angle"),
                "bottom_angle_std_deg": _out(dyn["angle"][-1], "angle"),
                "bending_stress_zero_crossing_period_s": float(
                    env.zero_crossing_period["bending_stress"][i_std]
                ),
                "storm_duration_s": float(settings.storm_duration),
            }
        )
    if m.damping_ratios is not None and m.natural_periods is not None:  # kirk: both
        out["modes"] = int(m.damping_ratios.size)
        out["damping_ratios_pct"] = [_out(z, "damping_ratio") for z in m.damping_ratios]
        out["natural_periods_s"] = [float(t) for t in m.natural_periods]
    return out


def _station_table(case: Case, result: FrequencyDomainResult, m: MethodResult, name: str) -> Table:
    p = result.problem
    env = m.envelope
    mean = result.mean_state
    nodes = p.nodes
    stat = "amplitude" if env.regular else "std"
    dyn, ext, tot = env.dynamic, env.extreme, env.total

    def norm(v):
        return np.hypot(v[:, 0], v[:, 1])

    columns = [
        Column("station", tuple(str(i) for i in range(nodes.size))),
        Column("arc_length", nodes),
        Column("elevation", p.line.elevation),
        Column("displacement_x", dyn["displacement_x"], stat),
        Column("displacement_y", dyn["displacement_y"], stat),
        Column("displacement", dyn["displacement"], stat),
        Column("angle", dyn["angle"], stat),
        Column("bending_moment", dyn["bending_moment"], stat),
        Column("bending_stress", dyn["bending_stress"], stat),
        Column("shear_force", dyn["shear_force"], stat),
        Column("effective_tension", dyn["effective_tension"], stat),
    ]
    if not env.regular:
        columns += [
            Column("displacement", ext["displacement"], "most_probable_max"),
            Column("angle", ext["angle"], "most_probable_max"),
            Column("bending_moment", ext["bending_moment"], "most_probable_max"),
            Column("bending_stress", ext["bending_stress"], "most_probable_max"),
            Column("effective_tension", ext["effective_tension"], "most_probable_max"),
            Column("zero_crossing_period", env.zero_crossing_period["bending_stress"]),
        ]
    columns += [
        Column("displacement", norm(mean.displacement), "mean"),
        Column("angle", norm(mean.slope), "mean"),
        Column("bending_stress", norm(mean.bending_moment) * result.stress_factor, "mean"),
        Column("effective_tension", mean.effective_tension, "mean"),
        Column("displacement", tot["displacement_max"], "max"),
        Column("angle", tot["angle_max"], "max"),
        Column("bending_stress", tot["bending_stress_max"], "max"),
        Column("effective_tension", tot["effective_tension_max"], "max"),
        Column("effective_tension", tot["effective_tension_min"], "min"),
    ]
    what = "amplitudes" if env.regular else "standard deviations and most probable maxima"
    return Table(
        name=name,
        title=f"Dynamic response along the riser ({m.method})",
        description=f"One row per station: dynamic {what}, the mean state (_mean) and the "
        "totals mean +/- dynamic (_max, _min).",
        columns=tuple(columns),
    )


def _rao_table(case: Case, heading: float) -> tuple[Table, tuple[Figure, ...]] | None:
    motion = case.vessel.motion
    if not isinstance(motion, RaoMotion):
        return None
    table = motion.raos
    periods = table.periods
    amplitude, phase = interpolate_raos(table, periods, heading)
    columns = [Column("period", periods)]
    for j, dof in enumerate(RAO_DOFS):
        columns.append(Column(f"{dof}_rao", amplitude[:, j]))
        columns.append(Column(f"{dof}_phase", phase[:, j]))
    at = with_unit(heading, "heading")
    out = Table(
        name="frequency_domain_raos",
        title=f"Vessel RAOs at the wave heading {at}",
        description=f"Interpolated from the RAO table ({table.source}) at the wave heading; "
        "amplitude per unit wave amplitude, phase lag relative to the wave elevation at the "
        "RAO origin.",
        columns=tuple(columns),
    )
    marks: tuple[tuple[float, str], ...] = ()
    waves = case.environment.waves
    if waves is not None:
        marks = ((waves.period, "wave period" if waves.is_regular else "peak period"),)
    styles = {"surge": "-", "sway": "--", "heave": "-.", "roll": "-", "pitch": "--", "yaw": "-."}
    figures = (
        Figure(
            name="frequency_domain_rao_translations",
            title=f"Translation RAOs at heading {at}",
            x_quantity="period",
            y_quantity="rao_translation",
            x_label="Wave period",
            y_label="Translation RAO",
            series=tuple(
                Series(dof, periods, amplitude[:, j], styles[dof] + "o")
                for j, dof in enumerate(RAO_DOFS)
                if dof not in _ROTATIONS
            ),
            vertical_lines=marks,
        ),
        Figure(
            name="frequency_domain_rao_rotations",
            title=f"Rotation RAOs at heading {at}",
            x_quantity="period",
            y_quantity="rao_rotation",
            x_label="Wave period",
            y_label="Rotation RAO",
            series=tuple(
                Series(dof, periods, amplitude[:, j], styles[dof] + "o")
                for j, dof in enumerate(RAO_DOFS)
                if dof in _ROTATIONS
            ),
            vertical_lines=marks,
        ),
        Figure(
            name="frequency_domain_rao_phases",
            title=f"RAO phase lags at heading {at}",
            x_quantity="period",
            y_quantity="phase",
            x_label="Wave period",
            y_label="Phase lag",
            series=tuple(
                Series(dof, periods, phase[:, j], styles[dof] + ("x" if dof in _ROTATIONS else "o"))
                for j, dof in enumerate(RAO_DOFS)
            ),
            vertical_lines=marks,
        ),
    )
    return out, figures


def _sea_text(case: Case, result: FrequencyDomainResult) -> str:
    waves = case.environment.waves
    p = result.problem
    if waves is None:
        motion = case.vessel.motion
        period = motion.period if isinstance(motion, HarmonicMotion) else float("nan")
        return f"Still water; the top connection moves harmonically with period {period:.4g} s."
    heading = with_unit(waves.heading, "heading")
    comps = p.components
    if comps is None:
        raise ValueError("a frequency-domain problem with waves has wave components")
    if waves.is_regular:
        return (
            f"Regular Airy wave H = {waves.height:.4g} m, T = {waves.period:.4g} s, heading "
            f"{heading} (wave number {comps.k[0]:.4g} rad/m)."
        )
    if waves.type == "combined":
        parts = "; ".join(wave_text(part) for part in waves.partitions)
        return (
            f"Multi-directional sea of {len(waves.partitions)} independent partitions (their "
            f"variances add), Hs = {waves.height:.4g} m in all: {parts}. {comps.omega.size} "
            f"components, variance {comps.variance:.4g} m^2."
        )
    if waves.type == "record":
        # the solver analysed the record's Welch spectrum (physics/sea_state.record_spectrum)
        return (
            f"Wave elevation record ({waves.record_source or 'inline'}, "
            f"{len(waves.record_time)} samples), analysed through its Welch spectrum estimate "
            f"(Hs = 4 sqrt(m0) = {4 * math.sqrt(comps.variance):.4g} m, heading {heading}): "
            f"{comps.omega.size} components of a random sea with the record's spectrum, not "
            "the record itself."
        )
    kind = {
        "jonswap": "JONSWAP",
        "pierson_moskowitz": "Pierson-Moskowitz",
        "spectrum_table": "tabulated",
    }[waves.type]
    gamma = ""
    if waves.type == "jonswap":
        from riser_cli.numerics.spectra import dnv_gamma

        g = waves.gamma if waves.gamma is not None else dnv_gamma(waves.height, waves.period)
        gamma = f", gamma = {g:.3g}" + ("" if waves.gamma is not None else " (DNV-RP-C205 3.5.5.5)")
    return (
        f"{kind} sea Hs = {waves.height:.4g} m, Tp = {waves.period:.4g} s{gamma}, heading "
        f"{heading}{spreading_text(waves.spreading)}: {comps.omega.size} components ({waves.discretisation.replace('_', ' ')}, "
        f"{2 * math.pi / comps.omega.max():.3g} s to {2 * math.pi / comps.omega.min():.3g} s, seed "
        f"{waves.seed}), variance {comps.variance:.4g} m^2 (4 sqrt(m0) = {4 * math.sqrt(comps.variance):.4g} m)."
    )


def _drag_text(
    settings: FrequencyDomainSettings, result: FrequencyDomainResult, regular: bool
) -> str:
    if not result.problem.has_drag:
        return "No drag (drag off, or no wetted drag area)."
    equivalent = (
        "Lorentz's energy-equivalent linearisation (8/(3 pi) of the relative-velocity amplitude)"
        if regular
        else "stochastic linearisation (Borgman: sqrt(8/pi) sigma without current; statistical "
        "linearisation with the current as the mean velocity)"
    )
    text = f"Drag: Morison on the relative velocity; fe uses {equivalent}"
    if "kirk" in settings.methods:
        text += (
            "; kirk uses the same"
            if settings.kirk_drag == "equivalent"
            else "; kirk uses the paper's secant form (|cos w t| -> 2/pi, the mean relative speed)"
        )
    return (
        text
        + f"; iterated until the linearised drag changes by less than {settings.tolerance:.3g}."
    )


def _motion_text(case: Case) -> str:
    motion = case.vessel.motion
    if motion is None:
        return "The top connection does not move (no vessel motion)."
    if isinstance(motion, HarmonicMotion):
        parts = [
            f"{name} {c.amplitude:.4g} m lagging {with_unit(c.phase, 'phase')}"
            for name, c in (("surge", motion.surge), ("sway", motion.sway), ("heave", motion.heave))
            if c.amplitude > 0
        ]
        return "Prescribed harmonic top motion: " + (", ".join(parts) or "none") + "."
    x, y, z = motion.hang_off
    return (
        f"Top motion from the vessel RAOs ({motion.raos.source}, {motion.raos.headings.size} "
        f"headings, periods {motion.raos.periods[0]:.4g} s to {motion.raos.periods[-1]:.4g} s) "
        f"at the hang-off point ({x:.4g}, {y:.4g}, {z:.4g}) m, small-angle rigid-body kinematics."
    )


def present(
    case: Case,
    settings: FrequencyDomainSettings,
    result: FrequencyDomainResult,
    assessment: Assessment,
) -> Presentation:
    """Tables, figures and report blocks of a :class:`FrequencyDomainResult` (layout only)."""
    p = result.problem
    skipped_blocks = [
        Paragraph((Strong(name), f" gives no numbers for this riser: {reason}."))
        for name, reason in result.skipped.items()
    ]
    if not result.methods:
        return Presentation(report=tuple(skipped_blocks))
    first = result.methods[0]
    tables = [_station_table(case, result, first, NAME)]
    for m in result.methods[1:]:
        tables.append(_station_table(case, result, m, f"{NAME}_{m.method}"))
    figures: list[Figure] = []
    blocks: list[Block] = []
    regular = first.envelope.regular
    stat = "amplitude" if regular else "standard deviation"
    extreme = "amplitude" if regular else "most probable maximum"
    z = p.line.elevation
    figures.append(
        along_riser(
            f"{NAME}_bending_stress",
            f"Bending stress {extreme} and total along the riser",
            "bending_stress",
            [
                (
                    f"{m.method} dynamic {extreme}",
                    m.envelope.extreme["bending_stress"],
                    z,
                    STYLES[i % len(STYLES)],
                )
                for i, m in enumerate(result.methods)
            ]
            + [
                (
                    f"{first.method} total (mean + dynamic)",
                    first.envelope.total["bending_stress_max"],
                    z,
                    ":",
                )
            ],
            label="Bending stress",
        )
    )
    for quantity, key, what, label in (
        ("displacement", "displacement", "Displacement", "Horizontal displacement"),
        ("angle", "angle", "Inclination", "Inclination"),
    ):
        shown = along_riser(
            f"{NAME}_{key}",
            f"{what} {extreme} along the riser",
            quantity,
            [
                (m.method, m.envelope.extreme[key], z, STYLES[i % len(STYLES)])
                for i, m in enumerate(result.methods)
            ],
            label=label,
        )
        # the short axis name these two figures have always had
        figures.append(replace(shown, y_label="Elevation"))
    lines = [
        _sea_text(case, result),
        _motion_text(case),
        f"Mesh: {p.line.mesh.n_elements} elements. " + _drag_text(settings, result, regular),
        "Methods: "
        + "; ".join(
            f"{m.method}: {m.iterations} iterations, final residual {m.residual:.2g}"
            for m in result.methods
        )
        + ".",
        f"Mean state: {result.mean_state.source}.",
        f"Dynamic effective tension: {result.tension_model}. The beam-column model has no axial "
        "dynamics (axial inertia and elasticity are not in the lateral solve).",
    ]
    if not regular:
        lines.append(
            f"Most probable maxima over {settings.storm_duration:.4g} s from the Rayleigh "
            "distribution, sigma sqrt(2 ln N) with N the storm duration over the response's own "
            "zero-up-crossing period."
        )
    blocks.append(Paragraph(" ".join(lines)))
    blocks += skipped_blocks
    for m in result.methods:
        env = m.envelope
        i = int(np.argmax(env.extreme["bending_stress"]))
        rows = [
            (f"Max bending stress {extreme}", env.extreme["bending_stress"][i], "bending_stress"),
            ("at arc length", p.nodes[i], "arc_length"),
            (f"Max displacement {extreme}", env.extreme["displacement"].max(), "displacement"),
            (f"Top angle {extreme}", env.extreme["angle"][0], "angle"),
            (f"Bottom angle {extreme}", env.extreme["angle"][-1], "angle"),
            (
                f"Max effective tension {extreme}",
                env.extreme["effective_tension"].max(),
                "effective_tension",
            ),
            ("Max total bending stress", env.total["bending_stress_max"].max(), "bending_stress"),
            ("Max total top angle", env.total["angle_max"][0], "angle"),
            ("Max total bottom angle", env.total["angle_max"][-1], "angle"),
        ]
        if not regular:
            rows.insert(
                0,
                (
                    f"Max bending stress {stat}",
                    env.dynamic["bending_stress"].max(),
                    "bending_stress",
                ),
            )
        blocks.append(KeyFigures(rows=tuple(rows), title=f"Key figures ({m.method})"))
    blocks += [FigureRef(f.name) for f in figures]
    for m in result.methods:
        if m.damping_ratios is None or m.natural_periods is None:  # kirk has both
            continue
        modes = Table(
            name=f"{NAME}_modes",
            title="Kirk et al. (1979) sine modes: natural periods and equivalent drag damping",
            description="One row per sine mode: uncoupled natural period (eq 8) and equivalent linear "
            "damping ratio of the iterated drag (eq 45), in-line direction.",
            columns=(
                Column("mode", tuple(str(i + 1) for i in range(m.damping_ratios.size))),
                Column("period", m.natural_periods),
                Column("damping_ratio", m.damping_ratios),
            ),
        )
        tables.append(modes)
        blocks.append(TableBlock(modes))
        fig = Figure(
            name=f"{NAME}_damping_ratios",
            title="Equivalent linear drag damping per mode (Kirk et al. 1979 eq 45)",
            x_quantity="mode",
            y_quantity="damping_ratio",
            x_label="Sine mode",
            y_label="Damping ratio",
            series=(
                Series(
                    "kirk",
                    np.arange(1, m.damping_ratios.size + 1, dtype=float),
                    m.damping_ratios,
                    "o-",
                ),
            ),
        )
        figures.append(fig)
        blocks.append(FigureRef(fig.name))
    if first.spectra:
        sp = first.spectra
        comps = p.components
        if comps is None:
            raise ValueError("response spectra come from a random sea's wave components")
        rows_station, rows_w, rows_wave, rows_d, rows_s = [], [], [], [], []
        # per frequency of the spread sea (solvers/frequency_domain/response.fold_directions)
        frequency = sp["angular_frequency"]
        wave_density = sp["wave_by_frequency"]
        for j, s in enumerate(sp["stations"]):
            rows_station += [s] * frequency.size
            rows_w.append(frequency)
            rows_wave.append(wave_density)
            rows_d.append(sp["displacement_by_frequency"][j])
            rows_s.append(sp["bending_stress_by_frequency"][j])
        spectra = Table(
            name=f"{NAME}_spectra",
            title="Response spectra at chosen stations",
            description="One row per station and component frequency: wave spectrum and response "
            "spectra (major axis) at the component frequencies, S = |X|^2 / (2 dw); a spread "
            "sea's directions summed where they share a frequency, averaged over each group of "
            "M neighbouring bins (weighted by width) where they take turns over distinct ones.",
            columns=(
                Column("arc_length", np.array(rows_station)),
                Column("angular_frequency", np.concatenate(rows_w)),
                Column("period", 2 * math.pi / np.concatenate(rows_w)),
                Column("wave_spectral_density", np.concatenate(rows_wave)),
                Column("displacement_spectral_density", np.concatenate(rows_d)),
                Column("bending_stress_spectral_density", np.concatenate(rows_s)),
            ),
        )
        tables.append(spectra)
        fig = Figure(
            name=f"{NAME}_stress_spectra",
            title=f"Bending stress spectra ({first.method})",
            x_quantity="angular_frequency",
            y_quantity="bending_stress_spectral_density",
            x_label="Angular frequency",
            y_label="Bending stress spectrum",
            series=tuple(
                Series(
                    f"s = {s:.1f} m",
                    frequency,
                    sp["bending_stress_by_frequency"][j],
                    STYLES[j % len(STYLES)],
                )
                for j, s in enumerate(sp["stations"])
            ),
        )
        wave_fig = Figure(
            name=f"{NAME}_wave_spectrum",
            title="Wave spectrum of the components",
            x_quantity="angular_frequency",
            y_quantity="wave_spectral_density",
            x_label="Angular frequency",
            y_label="Wave spectrum S(w)",
            series=(Series("S(w)", frequency, wave_density, "-"),),
        )
        figures += [fig, wave_fig]
        blocks += [FigureRef(fig.name), FigureRef(wave_fig.name)]
    heading = case.environment.waves.heading if case.environment.waves is not None else 0.0
    rao = _rao_table(case, heading)
    if rao is not None:
        table, rao_figures = rao
        tables.append(table)
        figures += list(rao_figures)
        blocks.append(
            Paragraph(
                "Vessel RAOs at the wave heading, as used for the top motion (check them: "
                "translation amplitudes in m/m, rotations in deg/m, phase lags in deg)."
            )
        )
        blocks += [FigureRef(f.name) for f in rao_figures]
    blocks.append(TableBlock(tables[0], max_rows=12))
    return Presentation(tables=tuple(tables), figures=tuple(figures), report=tuple(blocks))


ANALYSIS = Analysis(
    name=NAME,
    title=TITLE,
    settings=FrequencyDomainSettings,
    solve=solve,
    assess=assess,
    present=present,
)
