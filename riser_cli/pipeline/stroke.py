"""The tensioner stroke of every dynamic analysis and its check, ``checks.tensioner_stroke``.

Runs when the case gives ``vessel.tensioner.stroke_limit`` or is a TLP (``vessel.tlp``): from
each dynamic analysis that applies, the stroke envelope (physics/stroke.py: mean from the
projection shortening and the set-down, extremes from the vessel's heave at the hang-off point
and, on a TLP, its dynamic set-down; the riser's stretch under a linear tensioner gives back
``f k C / (1 + f k C)`` of it) is checked against the limit each way.

- ``time_domain``: the extremes of the vessel's vertical motion over the statistics window
  (``TimeDomainResult.vessel_vertical``), the projection from the mean slope at every node;
- ``frequency_domain``: the vessel's vertical motion in the wave components (heave minus the
  linearised set-down ``x / sqrt(l^2 - x^2)`` times the surge along the offset): its amplitude
  in a regular sea, the Rayleigh most probable maximum in ``storm_duration`` in an irregular
  one; the projection from the mean state's slope;
- ``lumped_mass`` is not evaluated: its result keeps the riser top's motion but not the
  vessel's, so the stroke between them is not known.

A case with neither key gets nothing from here (no summary key changes).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from riser_cli.model.case import Case
from riser_cli.model.checks import CheckResult, CodeCheck, CriterionResult, DesignChecks
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.quantities import to_output
from riser_cli.physics.properties import free_growth
from riser_cli.physics.stroke import (
    StrokeEnvelope,
    axial_compliance,
    projection_shortening,
    stroke_envelope,
    stroke_gain,
    tlp_set_down_rate,
    vessel_set_down,
)
from riser_cli.solvers.frequency_domain.response import most_probable_maximum

CODE = "tensioner_stroke"
TITLE = "Tensioner stroke"
#: The dynamic analyses that give a stroke, and the one that cannot.
STROKE_ANALYSES = ("time_domain", "frequency_domain")
NO_STROKE = {
    "lumped_mass": "the lumped-mass result keeps the riser top's motion but not the vessel's, "
    "so the stroke between them is not known",
}


def wanted(case: Case) -> bool:
    """True when the case asks for the stroke (a stroke limit, or a TLP)."""
    return case.vessel.tensioner.has_stroke_limit or case.vessel.tlp is not None


def not_applicable(case: Case) -> str:
    """Why the stroke does not apply to the case's riser ("" when it does)."""
    riser = case.riser
    if riser.bottom.connection == "free":
        return "a riser with a free bottom end hangs from the vessel: it has no tensioner stroke"
    if riser.top.position is not None and riser.bottom.position is not None:
        return "a line given by end positions (a catenary) hangs off the vessel without a tensioner"
    return ""


def _gain(case: Case, line: Any) -> float:
    lengths = line.mesh.element_lengths
    return stroke_gain(case.vessel.tensioner, axial_compliance(lengths, line.axial_stiffness))


def time_domain_stroke(case: Case, result: Any) -> StrokeEnvelope | None:
    """The stroke of a time-domain run (None when it has no statistics window)."""
    if result.vessel_vertical is None:
        return None
    low, high, mean = result.vessel_vertical
    slope = result.envelopes["angle"].mean
    projection = projection_shortening(result.line.mesh.nodes, slope)
    envelope = stroke_envelope(
        "time_domain",
        projection,
        low,
        high,
        mean,
        _gain(case, result.line),
        f"extremes over {result.statistics_start:g} to {result.statistics_end:g} s",
        free_growth(case.riser, case.environment),
    )
    return replace(envelope, set_down=vessel_set_down(case.vessel))


def frequency_domain_stroke(case: Case, result: Any, storm_duration: float) -> StrokeEnvelope:
    """The stroke of a frequency-domain run: amplitude (regular) or most probable maximum."""
    problem, mean_state = result.problem, result.mean_state
    vessel = case.vessel
    translation = np.asarray(problem.top.translation, dtype=complex)  # (k, 3)
    vertical = translation[:, 2].copy()
    set_down = vessel_set_down(vessel)
    if vessel.tlp is not None and vessel.offset != 0.0:
        # the set-down of a surge along the offset, linearised about the mean offset
        rate = tlp_set_down_rate(vessel.tlp.tendon_length, vessel.offset)
        direction = math.copysign(1.0, vessel.offset) * np.array(
            [math.cos(vessel.offset_heading), math.sin(vessel.offset_heading)]
        )
        vertical -= rate * (translation[:, :2] @ direction)
    if problem.regular:
        extreme = float(np.abs(vertical).max()) if vertical.size else 0.0
        statistic = "amplitude of the regular response"
    else:
        omega = np.asarray(problem.omega, dtype=float)
        power = 0.5 * np.abs(vertical) ** 2
        m0 = np.array([power.sum()])
        m2 = np.array([(power * omega**2).sum()])
        mpm, _ = most_probable_maximum(np.sqrt(m0), m0, m2, storm_duration)
        extreme = float(mpm[0])
        statistic = f"most probable maximum in {storm_duration:g} s (Rayleigh)"
    projection = projection_shortening(mean_state.arc_length, mean_state.slope)
    envelope = stroke_envelope(
        "frequency_domain",
        projection,
        -set_down - extreme,
        -set_down + extreme,
        -set_down,
        _gain(case, problem.line),
        statistic,
        free_growth(case.riser, case.environment),
    )
    return replace(envelope, set_down=set_down)


def stroke_of(case: Case, name: str, settings: Any, result: Any) -> StrokeEnvelope | None:
    """The stroke envelope of one analysis run, None for an analysis without one."""
    if name == "time_domain":
        return time_domain_stroke(case, result)
    if name == "frequency_domain":
        return frequency_domain_stroke(case, result, settings.storm_duration)
    return None


def stroke_summary(envelope: StrokeEnvelope) -> dict[str, Any]:
    """Summary keys of an analysis' stroke (``analyses.<name>.max_stroke_up_m``...)."""
    out: dict[str, Any] = {
        "mean_stroke_m": float(to_output(envelope.mean, "tensioner_stroke")),
        "max_stroke_up_m": float(to_output(envelope.up, "tensioner_stroke")),
        "max_stroke_down_m": float(to_output(envelope.down, "tensioner_stroke")),
        "stroke_statistic": envelope.statistic,
    }
    if envelope.set_down:
        out["set_down_m"] = float(to_output(envelope.set_down, "set_down"))
    return out


def _criterion(way: str, value: float, limit: float | None, note: str = "") -> CriterionResult:
    description = f"largest stroke {way} / vessel.tensioner.stroke_limit ({way})"
    if limit is None:
        return CriterionResult(
            name=f"stroke_{way}",
            description=description,
            utilisation=None,
            passed=None,
            value=value,
            quantity="tensioner_stroke",
            arc_length=0.0,
            note=note or f"no stroke_limit {way} is given",
        )
    return CriterionResult(
        name=f"stroke_{way}",
        description=description,
        utilisation=value / limit,
        passed=bool(value <= limit),
        value=value,
        limit=limit,
        quantity="tensioner_stroke",
        arc_length=0.0,
    )


def _not_evaluated(analysis: str, reason: str) -> CheckResult:
    criteria = tuple(
        CriterionResult(
            name=f"stroke_{way}",
            description=f"largest stroke {way} / vessel.tensioner.stroke_limit ({way})",
            utilisation=None,
            passed=None,
            quantity="tensioner_stroke",
            arc_length=0.0,
            note=reason,
        )
        for way in ("up", "down")
    )
    return CheckResult(CODE, TITLE, analysis, np.zeros(0), criteria)


def stroke_check(
    case: Case, strokes: Sequence[StrokeEnvelope], skipped: dict[str, str]
) -> CodeCheck:
    """``checks.tensioner_stroke``: every analysis' stroke up and down against the limit.

    ``skipped`` maps the dynamic analyses of the run that give no stroke to the reason; with
    no stroke at all the check is not evaluated (never a pass).
    """
    tensioner = case.vessel.tensioner
    results = [
        CheckResult(
            CODE,
            TITLE,
            s.analysis,
            np.zeros(0),
            (
                _criterion("up", s.up, tensioner.stroke_limit_up),
                _criterion("down", s.down, tensioner.stroke_limit_down),
            ),
            notes=(
                f"{s.analysis}: stroke {s.statistic}; mean {s.mean:.3g} m (projection "
                f"shortening {s.projection:.3g} m, set-down {s.set_down:.3g} m, "
                f"thermal and pressure growth {s.growth:.3g} m), "
                f"stretch factor 1 / (1 + f k C) = {s.gain:.4g}",
            ),
        )
        for s in strokes
    ]
    results += [_not_evaluated(name, why) for name, why in skipped.items()]
    if not results:
        results.append(
            _not_evaluated(
                "none",
                "no dynamic analysis (time_domain, frequency_domain) ran: the stroke needs the "
                "vessel's heave",
            )
        )
    return CodeCheck(code=CODE, title=TITLE, results=tuple(results))


def assess_strokes(
    case: Case, runs: Sequence[tuple[str, Any, Any]]
) -> tuple[dict[str, StrokeEnvelope], CodeCheck | None]:
    """The stroke of each ``(name, settings, result)`` run and the check (None when the case
    has no stroke limit); nothing when the case does not ask for the stroke."""
    if not wanted(case):
        return {}, None
    reason = not_applicable(case)
    strokes: dict[str, StrokeEnvelope] = {}
    skipped: dict[str, str] = {}
    for name, settings, result in runs:
        if reason:
            if name in STROKE_ANALYSES or name in NO_STROKE:
                skipped[name] = reason
            continue
        if name in NO_STROKE:
            skipped[name] = NO_STROKE[name]
            continue
        stroke = stroke_of(case, name, settings, result)
        if stroke is not None:
            strokes[name] = stroke
        elif name in STROKE_ANALYSES:
            skipped[name] = "the run has no statistics window"
    if not case.vessel.tensioner.has_stroke_limit:
        return strokes, None
    if reason and not skipped:
        skipped["none"] = reason
    return strokes, stroke_check(case, list(strokes.values()), skipped)


def with_stroke_check(checks: DesignChecks, stroke: CodeCheck) -> DesignChecks:
    """The design checks with the stroke check added (its summary entry, a warning on a
    failure)."""
    warnings = checks.warnings
    if stroke.passed is False:
        failed = sorted({c.name for r in stroke.results for c in r.criteria if c.passed is False})
        warnings += (
            Diagnostic(
                "design-check-failed",
                f"{TITLE} fails ({', '.join(failed)})",
                "This warning appears because the stroke exceeds vessel.tensioner.stroke_limit; "
                "see the check table in report.md.",
                source="checks",
            ),
        )
    return replace(
        checks,
        codes=checks.codes + (stroke,),
        summary={**checks.summary, CODE: stroke.summary()},
        warnings=warnings,
    )
