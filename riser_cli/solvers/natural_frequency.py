"""Natural periods and mode shapes of lateral vibration: finite elements and the papers' methods.

All methods solve the free vibration of the variable-tension beam-column (Kirk, Etok & Cooper
1979 eq 1; Moghiseh et al. eqs 1-2 without load)::

    (EI v'')'' - (T(s) v')' + m v_tt = 0

with m the mass per length for dynamics (structure, contents, added mass) and T the static
effective tension.

- ``fe`` (the reference): cubic Hermite beam elements with consistent mass and geometric
  stiffness from T(s) (:mod:`riser_cli.physics.beam_model`), any sections, pinned / fixed /
  flex-joint ends, a free bottom end with a lumped mass; lowest modes by sparse shift-invert
  Lanczos (:mod:`riser_cli.numerics.modal`).
- ``kirk``: each sine mode alone, Kirk et al. eq 8 (tension at mid-length).
- ``galerkin``: N coupled sine modes, Kirk et al. eqs 7 and 11-13.
- ``rayleigh_ritz``: two-term pairs (r, r + 1), Kirk et al. Appendix B eqs B1-B10.
- ``power_series``: the exact Frobenius solution for a uniform riser with linear tension and
  pinned ends (Moghiseh et al. eq 3; Kirk et al. ref 7).

The sine-series methods assume the pinned-pinned sine modes: they refuse fixed ends and a free
bottom (the sines cannot represent them) and warn when the riser is not uniform or has flex
joints. The power series refuses everything but a uniform, pinned-pinned riser in tension.
A method that refuses gives no numbers and says why.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import scipy.linalg as sla

from riser_cli.model.analyses import NaturalFrequencySettings, PeriodReference, TensionSweep
from riser_cli.model.case import Case
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.environment import Environment
from riser_cli.model.riser import EndConnection, Riser
from riser_cli.numerics import beam, modal, power_series, sine_series
from riser_cli.physics.beam_model import (
    BeamSystem,
    build_beam_system,
    stress_resultants,
    support_warnings,
)
from riser_cli.physics.mesh import build_mesh
from riser_cli.physics.mesh_rules import mesh_warnings, resolve_mesh_settings
from riser_cli.physics.properties import DiscreteRiser, discretise, total_effective_weight

SOURCE = "natural_frequency"
#: Relative spread below which a property counts as constant along the riser.
UNIFORM_RTOL = 1e-9


def default_elements(modes: int) -> int:
    """Default FE element count: 200, or 10 per mode for many modes.

    With this mesh the periods of the requested modes change by less than 1e-5 when the
    element count doubles on the bundled cases (tests/verification/test_natural_frequency.py).
    """
    return max(200, 10 * modes)


@dataclass(frozen=True)
class MethodResult:
    """Natural frequencies of one method at one top tension.

    Attributes
    ----------
    method : str
        Method key.
    omega : ndarray
        Angular frequencies, mode 1 first [rad/s]; NaN where there is no mode (buckled).
    skipped : str
        Why the method gives no numbers ("" when it does).
    label : str
        Method details for the report (terms, coupling).
    """

    method: str
    omega: np.ndarray
    skipped: str = ""
    label: str = ""

    @property
    def periods(self) -> np.ndarray:
        """Natural periods [s]."""
        return 2.0 * math.pi / self.omega

    @property
    def frequencies(self) -> np.ndarray:
        """Natural frequencies [Hz]."""
        return self.omega / (2.0 * math.pi)


@dataclass(frozen=True)
class ModeShapes:
    """FE mode shapes at the mesh nodes, each scaled so that max |v| = 1 (positive there).

    Attributes
    ----------
    arc_length, elevation : ndarray, shape (n_nodes,)
        [m].
    omega : ndarray, shape (n_modes,)
        [rad/s].
    displacement, slope, curvature : ndarray, shape (n_modes, n_nodes)
        v [m for a 1 m peak], dv/ds [-], d2v/ds2 [1/m].
    """

    arc_length: np.ndarray
    elevation: np.ndarray
    omega: np.ndarray
    displacement: np.ndarray
    slope: np.ndarray
    curvature: np.ndarray


@dataclass(frozen=True)
class UniformModeShapes:
    """FE mode shapes at equally spaced points, for VIV programs (SHEAR7 ``.mds``).

    Attributes
    ----------
    position : ndarray, shape (n_points,)
        x/L from the chosen origin [-], 0 to 1.
    origin : str
        ``bottom`` or ``top``: the end at x/L = 0.
    omega : ndarray, shape (n_modes,)
        [rad/s].
    displacement, slope, curvature : ndarray, shape (n_modes, n_points)
        Normalised so that max |v| = 1 over the points; slope dv/dx [1/m] and curvature
        d2v/dx2 [1/m^2] with x along the riser from the origin.
    """

    position: np.ndarray
    origin: str
    omega: np.ndarray
    displacement: np.ndarray
    slope: np.ndarray
    curvature: np.ndarray


@dataclass(frozen=True)
class SweepResult:
    """Natural frequencies against top tension.

    Attributes
    ----------
    top_tensions, tension_ratios : ndarray, shape (n_points,)
        [N] and [-].
    results : tuple of tuple of MethodResult
        Per point, per method (the case's order).
    """

    top_tensions: np.ndarray
    tension_ratios: np.ndarray
    results: tuple[tuple[MethodResult, ...], ...]


@dataclass(frozen=True)
class ReferenceResult:
    """Computed periods at the tension of a published reference.

    Attributes
    ----------
    reference : PeriodReference
    top_tension, tension_ratio : float
        [N], [-].
    results : tuple of MethodResult
        The reference's methods, in its order.
    """

    reference: PeriodReference
    top_tension: float
    tension_ratio: float
    results: tuple[MethodResult, ...]


@dataclass(frozen=True)
class NaturalFrequencyResult:
    """Everything the natural-frequency analysis found.

    Attributes
    ----------
    settings : NaturalFrequencySettings
    line : DiscreteRiser
        Mesh and properties used.
    top_tension, riser_weight, tension_ratio : float
        [N], [N], [-] of the case.
    results : tuple of MethodResult
        The case's methods at its own top tension, in the order asked.
    shapes : ModeShapes or None
        FE mode shapes (when ``fe`` is among the methods).
    uniform_shapes : UniformModeShapes or None
        The same on equal segments (when ``mds`` is asked).
    sweep : SweepResult or None
    references : tuple of ReferenceResult
    warnings : tuple of Diagnostic
    """

    settings: NaturalFrequencySettings
    line: DiscreteRiser
    top_tension: float
    riser_weight: float
    tension_ratio: float
    results: tuple[MethodResult, ...]
    shapes: ModeShapes | None
    uniform_shapes: UniformModeShapes | None
    sweep: SweepResult | None
    references: tuple[ReferenceResult, ...]
    warnings: tuple[Diagnostic, ...]

    def result(self, method: str) -> MethodResult:
        """The case-tension result of ``method``."""
        for r in self.results:
            if r.method == method:
                return r
        raise KeyError(method)


# --------------------------------------------------------------------------------------------
# the riser as the methods see it


def _linear_end(end: EndConnection) -> tuple[EndConnection, str]:
    """End with a linear flex-joint stiffness (moment-angle laws are linearised at zero)."""
    if end.connection == "flex_joint" and end.rotational_stiffness == 0.0 and end.moment_angle:
        angle, moment = next(((a, m) for a, m in end.moment_angle if a > 0.0), (0.0, 0.0))
        stiffness = moment / angle if angle > 0.0 else 0.0
        return replace(end, rotational_stiffness=stiffness), (
            f"the flex joint's moment-angle law is linearised to its first segment, "
            f"{stiffness / 1e3 * math.pi / 180:.4g} kN*m/deg"
        )
    return end, ""


def _kind(end: EndConnection) -> str:
    """pinned, fixed, spring or free (a flex joint of zero stiffness is pinned)."""
    if end.connection == "flex_joint":
        return "spring" if end.rotational_stiffness > 0.0 else "pinned"
    return end.connection


def _spread(values: np.ndarray) -> float:
    scale = np.max(np.abs(values))
    return float((values.max() - values.min()) / scale) if scale > 0 else 0.0


@dataclass(frozen=True)
class _Context:
    """The riser as every method sees it: linearised ends, mesh, uniformity, end kinds."""

    riser: Riser
    environment: Environment
    line: DiscreteRiser
    settings: NaturalFrequencySettings
    riser_weight: float
    uniform: bool
    uniform_reason: str
    top: str
    bottom: str


def _context(case: Case, settings: NaturalFrequencySettings) -> tuple[_Context, list[Diagnostic]]:
    """Mesh and properties, whether the riser is uniform (and why not), the end kinds."""
    warnings: list[Diagnostic] = []
    riser = case.riser
    warnings += support_warnings(riser, SOURCE)
    top, note_top = _linear_end(riser.top)
    bottom, note_bottom = _linear_end(riser.bottom)
    for note in (note_top, note_bottom):
        if note:
            warnings.append(
                Diagnostic(
                    "flex-joint-linearised",
                    note,
                    "This warning appears because natural frequencies are a linear analysis: "
                    "the tangent stiffness at zero rotation is used; give rotational_stiffness "
                    "to choose another.",
                    SOURCE,
                )
            )
    # the automatic mesh: uniform at the default count, graded at stiff ends and stiffness
    # changes (the mode shapes' moments there); no wave zone, the modes are free vibrations
    mesh_settings = resolve_mesh_settings(
        case, settings.mesh, default_elements(settings.modes), waves=False, dynamics=False
    )
    mesh = build_mesh(riser, mesh_settings)
    warnings += mesh_warnings(case, mesh, SOURCE, waves=False)
    riser = replace(riser, top=top, bottom=bottom)
    line = discretise(riser, case.environment, mesh)
    uniform = not (
        _spread(line.bending_stiffness) > UNIFORM_RTOL
        or _spread(line.dynamic_mass) > UNIFORM_RTOL
        or _spread(line.effective_weight) > UNIFORM_RTOL
    )
    reasons = []
    if not uniform:
        kinds = {(s.outer_diameter, s.inner_diameter, s.mass_per_length) for s in riser.sections}
        if len(kinds) > 1:
            reasons.append(f"{len(riser.sections)} sections with different properties")
        dry = float(np.sum(mesh.element_lengths[~line.submerged]))
        if any(x.taper is not None for x in riser.sections):
            reasons.append("a tapered section")
        if dry > 0.0:
            reasons.append(f"its top {dry:.4g} m are above MWL, with no buoyancy or added mass")
        if not reasons:
            reasons.append("properties that vary along it")
    ctx = _Context(
        riser=riser,
        environment=case.environment,
        line=line,
        settings=settings,
        riser_weight=total_effective_weight(riser, case.environment),
        uniform=uniform,
        uniform_reason=", ".join(reasons),
        top=_kind(riser.top),
        bottom=_kind(riser.bottom),
    )
    return ctx, warnings


def _node_tension(ctx: _Context, top_tension: float) -> np.ndarray:
    return ctx.line.effective_tension + (top_tension - ctx.line.top_tension)


# --------------------------------------------------------------------------------------------
# methods


def _nan(count: int) -> np.ndarray:
    return np.full(count, np.nan)


def _omega_from_lambda(values: np.ndarray) -> np.ndarray:
    values = np.asarray(values, dtype=float)
    out = np.full(values.shape, np.nan)
    ok = values > 0.0
    out[ok] = np.sqrt(values[ok])
    return out


def _shift(system: BeamSystem, tension: np.ndarray) -> float:
    """A shift a little below the lowest eigenvalue: -1 % of a string / beam estimate."""
    line = system.line
    h = line.mesh.element_lengths
    t_mid = 0.5 * (tension[:-1] + tension[1:])
    t_pos = np.maximum(t_mid, 1e-3 * max(float(np.max(np.abs(tension))), 1.0))
    tau = float(np.sum(h * np.sqrt(line.dynamic_mass / t_pos)))
    length = float(h.sum())
    beam_est = (math.pi / length) ** 4 * float(
        np.min(line.bending_stiffness) / np.max(line.dynamic_mass)
    )
    return -0.01 * max((math.pi / tau) ** 2, beam_est)


def _is_positive_definite(k_ff) -> bool:
    try:
        sla.cholesky_banded(beam.to_banded_lower(k_ff), lower=True)
    except np.linalg.LinAlgError:
        return False
    return True


@dataclass(frozen=True)
class _FeModes:
    """Mode shapes of an fe solve and what is needed to sample them elsewhere."""

    shapes: ModeShapes
    system: BeamSystem
    dofs: np.ndarray  # (n_dofs, n_modes) eigenvectors with the constrained DOFs


def _fe(ctx: _Context, top_tension: float, count: int, want_shapes: bool):
    """fe frequencies at ``top_tension`` and, when asked, the normalised mode shapes."""
    tension = _node_tension(ctx, top_tension)
    system = build_beam_system(ctx.riser, ctx.environment, ctx.line, tension)
    free = system.free
    k_ff = system.stiffness[free][:, free].tocsc()
    m_ff = system.mass[free][:, free].tocsc()
    count = min(count, free.size - 2)
    if np.min(tension) < 0.0 and not _is_positive_definite(k_ff):
        reason = (
            f"the riser buckles at a top tension of {top_tension / 1e3:.6g} kN (the stiffness "
            "with the geometric term is not positive definite)"
        )
        return MethodResult("fe", _nan(count), skipped=reason), None
    values, vectors = modal.lowest_eigenpairs(k_ff, m_ff, count, _shift(system, tension))
    omega = _omega_from_lambda(values)
    if not want_shapes:
        return MethodResult("fe", omega), None
    u = np.zeros((system.n_dofs, count))
    u[free] = vectors
    return MethodResult("fe", omega), _FeModes(_normalised_shapes(system, u, omega), system, u)


def _normalised_shapes(system: BeamSystem, u: np.ndarray, omega: np.ndarray) -> ModeShapes:
    fields = stress_resultants(system, u)
    v = fields["displacement"]  # (n_nodes, k)
    peak = v[np.argmax(np.abs(v), axis=0), np.arange(v.shape[1])]
    scale = 1.0 / peak
    line = system.line
    return ModeShapes(
        arc_length=line.mesh.nodes,
        elevation=line.elevation,
        omega=omega,
        displacement=(v * scale).T,
        slope=(fields["slope"] * scale).T,
        curvature=(fields["curvature"] * scale).T,
    )


def sample_modes(nodes: np.ndarray, u: np.ndarray, s: np.ndarray):
    """v, dv/ds, d2v/ds2 of the Hermite interpolant of DOF vectors ``u`` (n_dofs, k) at ``s``.

    Each point takes the element it lies in (the one below at a node; the last element at the
    bottom end), so the curvature is that element's where EI jumps.
    """
    elem = np.clip(np.searchsorted(nodes, s, side="right") - 1, 0, nodes.size - 2)
    k = u.shape[1]
    v, dv, ddv = (np.zeros((s.size, k)) for _ in range(3))
    for e in np.unique(elem):
        sel = elem == e
        h = nodes[e + 1] - nodes[e]
        n, dn, ddn = beam.shape_functions((s[sel] - nodes[e]) / h, h)
        q = u[2 * e : 2 * e + 4]
        v[sel], dv[sel], ddv[sel] = n @ q, dn @ q, ddn @ q
    return v, dv, ddv


def _uniform_shapes(ctx: _Context, system: BeamSystem, u: np.ndarray, omega) -> UniformModeShapes:
    settings = ctx.settings
    length = ctx.riser.length
    x = np.linspace(0.0, 1.0, settings.mds_segments + 1)
    from_bottom = settings.mds_origin == "bottom"
    s = length * (1.0 - x) if from_bottom else length * x
    v, dv, ddv = sample_modes(ctx.line.mesh.nodes, u, s)
    if from_bottom:
        dv = -dv  # d/dx = -d/ds when x runs up from the bottom
    peak = v[np.argmax(np.abs(v), axis=0), np.arange(v.shape[1])]
    scale = 1.0 / peak
    return UniformModeShapes(
        position=x,
        origin=settings.mds_origin,
        omega=omega,
        displacement=(v * scale).T,
        slope=(dv * scale).T,
        curvature=(ddv * scale).T,
    )


def _sine_reason(ctx: _Context) -> str:
    """Why the sine-series methods cannot be used ("" when they can)."""
    if ctx.top == "fixed" or ctx.bottom == "fixed":
        return "a fixed end: the sine modes have a free end rotation and cannot hold it at zero"
    if ctx.bottom == "free":
        return "a free bottom end: the sine modes pin both ends"
    if ctx.riser.supports:
        return (
            "lateral supports (riser.supports): the sine series here has no point springs, "
            "only the fe method includes them"
        )
    return ""


def _ritz(ctx: _Context, tension: np.ndarray, terms: int, coupling: str = "full"):
    line = ctx.line
    return sine_series.ritz_matrices(
        terms,
        line.mesh.nodes,
        line.bending_stiffness,
        line.dynamic_mass,
        tension,
        top_spring=ctx.riser.top.rotational_stiffness if ctx.top == "spring" else 0.0,
        bottom_spring=ctx.riser.bottom.rotational_stiffness if ctx.bottom == "spring" else 0.0,
        coupling=coupling,
    )


def _kirk(ctx: _Context, top_tension: float, count: int) -> MethodResult:
    reason = _sine_reason(ctx)
    if reason:
        return MethodResult("kirk", _nan(0), skipped=reason)
    k_mat, m_mat = _ritz(ctx, _node_tension(ctx, top_tension), count)
    return MethodResult("kirk", _omega_from_lambda(sine_series.uncoupled(k_mat, m_mat)))


def _galerkin(ctx: _Context, top_tension: float, count: int) -> MethodResult:
    settings = ctx.settings
    terms, coupling = settings.galerkin_terms, settings.galerkin_coupling
    label = f"{terms} terms" + (", E(m, n) left out as Kirk et al." if coupling == "kirk" else "")
    reason = _sine_reason(ctx)
    if reason:
        return MethodResult("galerkin", _nan(0), skipped=reason, label=label)
    k_mat, m_mat = _ritz(ctx, _node_tension(ctx, top_tension), terms, coupling)
    values = sine_series.coupled(k_mat, m_mat)[: min(count, terms)]
    if coupling == "kirk" and sine_series.largest_imaginary_part(k_mat, m_mat) > 1e-9:
        label += "; complex eigenvalues (real parts shown)"
    return MethodResult("galerkin", _omega_from_lambda(values), label=label)


def _rayleigh_ritz(ctx: _Context, top_tension: float, count: int) -> MethodResult:
    reason = _sine_reason(ctx)
    label = "pairs (r, r + 1)"
    if reason:
        return MethodResult("rayleigh_ritz", _nan(0), skipped=reason, label=label)
    k_mat, m_mat = _ritz(ctx, _node_tension(ctx, top_tension), count + 1)
    values = sine_series.two_term_pairs(k_mat, m_mat, count)
    return MethodResult("rayleigh_ritz", _omega_from_lambda(values), label=label)


def _power_series_reason(ctx: _Context, top_tension: float) -> str:
    reasons = []
    if not ctx.uniform:
        reasons.append(f"the riser is not uniform ({ctx.uniform_reason})")
    for name, kind in (("top", ctx.top), ("bottom", ctx.bottom)):
        if kind != "pinned":
            what = {"spring": "a flex joint (rotational spring)"}.get(kind, f"a {kind} end")
            reasons.append(f"the {name} has {what}")
    if ctx.riser.supports:
        reasons.append("it has lateral supports (riser.supports)")
    tension = _node_tension(ctx, top_tension)
    if np.min(tension) < -1e-9 * np.max(np.abs(tension)):  # round-off at T_r = 1 is no compression
        reasons.append("the effective tension is negative (compression) near the bottom")
    return "; ".join(reasons)


def _power_series(ctx: _Context, top_tension: float, count: int) -> MethodResult:
    reason = _power_series_reason(ctx, top_tension)
    if reason:
        return MethodResult("power_series", _nan(0), skipped=reason)
    line = ctx.line
    try:
        omega = power_series.pinned_frequencies(
            count,
            float(line.bending_stiffness[0]),
            float(line.dynamic_mass[0]),
            top_tension,
            float(line.effective_weight[0]),
            ctx.riser.length,
        )
    except ValueError as exc:
        return MethodResult("power_series", _nan(0), skipped=str(exc))
    return MethodResult("power_series", omega)


_METHODS = {
    "kirk": _kirk,
    "galerkin": _galerkin,
    "rayleigh_ritz": _rayleigh_ritz,
    "power_series": _power_series,
}


def _run(ctx: _Context, methods, top_tension: float, count: int, want_shapes: bool = False):
    results, fe_modes = [], None
    for method in methods:
        if method == "fe":
            result, fe_modes = _fe(ctx, top_tension, count, want_shapes)
            results.append(result)
        else:
            results.append(_METHODS[method](ctx, top_tension, count))
    return tuple(results), fe_modes


# --------------------------------------------------------------------------------------------
# the analysis


def solve_natural_frequency(
    case: Case, settings: NaturalFrequencySettings
) -> NaturalFrequencyResult:
    """Natural periods by every method asked, FE mode shapes, the tension sweep, the references.

    Parameters
    ----------
    case : Case
        The riser, its ends and the environment.
    settings : NaturalFrequencySettings
        Methods, number of modes, mesh, sweep and references.
    """
    ctx, warnings = _context(case, settings)
    # the operating top tension: a restrained riser's thermal change is in the line's tension
    top_tension = ctx.line.top_tension
    weight = ctx.riser_weight
    ratio = top_tension / weight if weight > 0 else math.inf
    results, fe_modes = _run(ctx, settings.methods, top_tension, settings.modes, True)
    shapes = uniform = None
    if fe_modes is not None:
        shapes = fe_modes.shapes
        if settings.mds:
            uniform = _uniform_shapes(ctx, fe_modes.system, fe_modes.dofs, shapes.omega)
    fe = next((r for r in results if r.method == "fe"), None)
    if fe is not None and not fe.skipped and fe.omega.size < settings.modes:
        warnings.append(
            Diagnostic(
                "modes-reduced",
                f"the mesh has room for {fe.omega.size} modes only, not {settings.modes}",
                "This warning appears because a mesh gives at most its number of DOFs less "
                "two modes; use more elements.",
                SOURCE,
            )
        )
    warnings += _method_warnings(ctx, results)
    sweep = None
    if settings.sweep is not None:
        sweep, sweep_warnings = _sweep(ctx, settings, settings.sweep)
        warnings += sweep_warnings
    references = []
    for ref in settings.references:
        done, ref_warnings = _reference(ctx, ref, results, top_tension)
        warnings += ref_warnings
        if done is not None:
            references.append(done)
    return NaturalFrequencyResult(
        settings=settings,
        line=ctx.line,
        top_tension=top_tension,
        riser_weight=weight,
        tension_ratio=ratio,
        results=results,
        shapes=shapes,
        uniform_shapes=uniform,
        sweep=sweep,
        references=tuple(references),
        warnings=tuple(warnings),
    )


def _method_warnings(ctx: _Context, results) -> list[Diagnostic]:
    out = []
    for r in results:
        if r.skipped:
            code = "buckled" if "buckles" in r.skipped else "method-outside-assumptions"
            out.append(
                Diagnostic(
                    code,
                    f"{r.method} gives no natural frequencies: {r.skipped}",
                    "This warning appears because the method cannot represent this riser "
                    "and would answer wrongly; the fe periods hold for it."
                    if code != "buckled"
                    else "This warning appears because a riser in compression buckles; raise "
                    "the top tension.",
                    SOURCE,
                )
            )
        elif r.method in ("kirk", "galerkin", "rayleigh_ritz"):
            deviations = []
            if not ctx.uniform:
                deviations.append(f"the riser is not uniform ({ctx.uniform_reason})")
            if "spring" in (ctx.top, ctx.bottom):
                deviations.append("it has flex joints")
            if deviations:
                out.append(
                    Diagnostic(
                        "sine-modes-approximate",
                        f"{r.method}: " + " and ".join(deviations) + "; the sine modes of a "
                        "uniform pinned riser are assumed, so its periods are approximate",
                        "This warning appears because Kirk et al. (1979) derive these methods "
                        "for a uniform riser on ball joints; compare them with fe (the report's "
                        "relative differences).",
                        SOURCE,
                    )
                )
    return out


def _sweep(ctx: _Context, settings: NaturalFrequencySettings, sweep: TensionSweep):
    warnings = []
    weight = ctx.riser_weight
    if ctx.bottom == "free":
        warnings.append(
            Diagnostic(
                "sweep-not-possible",
                "the tension sweep is skipped: with a free bottom end the top tension is the "
                "weight hanging below and cannot be chosen",
                "This warning appears because a hanging riser has one static tension; sweep "
                "the bottom mass instead (another case).",
                SOURCE,
            )
        )
        return None, warnings
    if sweep.tension_ratios:
        ratios = np.asarray(sweep.tension_ratios, dtype=float)
        tensions = ratios * weight
    else:
        tensions = np.asarray(sweep.top_tensions, dtype=float)
        ratios = tensions / weight if weight > 0 else np.full(tensions.shape, np.inf)
    rows = []
    for t_top in tensions:
        results, _ = _run(ctx, settings.methods, float(t_top), settings.modes)
        rows.append(results)
    low = tensions < weight * (1.0 - 1e-12)
    if low.any():
        warnings.append(
            Diagnostic(
                "sweep-compression",
                f"{int(low.sum())} sweep point(s) have a top tension below the riser weight "
                f"(tension ratio down to {ratios.min():.3g}): the bottom is in compression there",
                "This warning appears because a riser in effective compression can buckle; "
                "periods are given while the stiffness stays positive definite.",
                SOURCE,
            )
        )
    buckled = sorted({r.method for row in rows for r in row if "buckles" in r.skipped})
    if buckled:
        warnings.append(
            Diagnostic(
                "buckled",
                "at some sweep points the riser buckles (" + ", ".join(buckled) + " give no "
                "periods there)",
                "This warning appears because a non-positive eigenvalue means lateral "
                "buckling, not a slow mode.",
                SOURCE,
            )
        )
    return SweepResult(tensions, ratios, tuple(rows)), warnings


def _reference(ctx: _Context, ref: PeriodReference, own: tuple[MethodResult, ...], own_top: float):
    weight = ctx.riser_weight
    if ref.top_tension is not None:
        top = ref.top_tension
    elif ref.tension_ratio is not None:
        if ctx.bottom == "free":
            return None, [
                Diagnostic(
                    "reference-skipped",
                    f"reference {ref.name!r} is skipped: a tension ratio cannot be set for a "
                    "riser with a free bottom end",
                    "This warning appears because a hanging riser has one static tension; "
                    "leave tension_ratio out to compare at the case's own tension.",
                    SOURCE,
                )
            ]
        top = ref.tension_ratio * weight
    else:
        top = own_top
    count = len(ref.periods)
    if math.isclose(top, own_top, rel_tol=1e-12):
        have = {r.method: r for r in own if r.omega.size >= count or r.skipped}
    else:
        have = {}
    missing = [m for m in ref.methods if m not in have]
    computed, _ = _run(ctx, missing, top, count)
    have.update({r.method: r for r in computed})
    results = tuple(_truncate(have[m], count) for m in ref.methods)
    ratio = top / weight if weight > 0 else math.inf
    return ReferenceResult(ref, top, ratio, results), []


def _truncate(result: MethodResult, count: int) -> MethodResult:
    return replace(result, omega=result.omega[:count])
