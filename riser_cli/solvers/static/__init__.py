"""Static analysis: the riser under the vessel's mean offset and the steady current.

Public API (pure functions, typed model in, typed result out):

- :func:`solve_static` ``(case, settings=None, method=None) -> StaticResult``: the static state
  on the analysis mesh. Other solvers call it (or :func:`solve_static_on` with their own
  discretised riser) for the mean state they add their dynamic answer to: the result holds the
  nodal x/y displacements and slopes (also as the beam-model DOF vector ``dofs``), the
  inclination, bending moments, shear forces, effective and wall tension and the stresses.
- :func:`solve_static_on` ``(case, line, settings=None, method="fe") -> StaticResult``: the
  same on a given :class:`~riser_cli.physics.properties.DiscreteRiser`.
- :func:`run_static` ``(case, settings) -> StaticAnalysis``: every method of the settings,
  the mesh-convergence check and, when ``kirk`` runs, the comparison of the series (N terms,
  with and without the E(m, n) terms) with the converged ``fe`` answer.

Methods: ``fe`` (:mod:`.fe`, Hermite beam-column finite elements, any end connection, the
nonlinear flex joint, a free bottom) and ``kirk`` (:mod:`.kirk`, Kirk, Etok & Cooper 1979
eqs 38-43, pinned ends; for other ends it gives no numbers and a warning, like the
natural-frequency methods outside their assumptions). Small-angle beam theory: the stations stay on the vertical, the
effective tension is that of the vertical riser, the whole horizontal current acts normal to
the riser; angles above about 10 deg raise a warning that points to the lumped-mass analysis.
The vessel and the wellhead are taken vertical (a fixed end has zero slope, a flex-joint angle
is the riser's inclination there).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from riser_cli.model.analyses import MeshSettings, StaticSettings
from riser_cli.model.case import Case
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.physics.mesh import build_mesh
from riser_cli.physics.mesh_rules import (
    auto_mesh_settings,
    halved_mesh_settings,
    is_automatic,
    mesh_warnings,
)
from riser_cli.physics.properties import DiscreteRiser, discretise
from riser_cli.solvers.static.fe import MomentAngleLaw, solve_fe
from riser_cli.solvers.static.kirk import applicability_problem, galerkin_system, solve_kirk
from riser_cli.solvers.static.result import (
    SMALL_ANGLE_LIMIT,
    StaticResult,
    geometry_warnings,
    station_result,
)

__all__ = [
    "DEFAULT_ELEMENTS",
    "MESH_TOLERANCE",
    "MethodComparison",
    "MomentAngleLaw",
    "SMALL_ANGLE_LIMIT",
    "StaticAnalysis",
    "StaticResult",
    "applicability_problem",
    "default_mesh_settings",
    "geometry_warnings",
    "galerkin_system",
    "method_problem",
    "run_static",
    "solve_static",
    "solve_static_on",
    "station_result",
]

#: Fewest elements of the default mesh.
DEFAULT_ELEMENTS = 200
#: Longest default element as a fraction of the shortest bending length sqrt(EI / T).
BENDING_LENGTH_FRACTION = 0.5
#: Largest change of the maximum bending stress when the elements double [-] (else a warning).
MESH_TOLERANCE = 0.005
#: Series lengths of the kirk comparison (with the configured one).
COMPARISON_TERMS = (4, 20, 40)


def default_mesh_settings(case: Case) -> MeshSettings:
    """Default mesh: at least 200 elements, none longer than half the bending length, graded
    finer at stiff ends and stiffness changes.

    The bending length ``sqrt(EI / T)`` is the length over which the moment of a tensioned
    beam changes near a constrained end or a change of section; at the top tension (where it
    is shortest) half of it keeps the maximum bending stress within 0.5 % of its value on a
    mesh twice as fine (tested on the bundled cases). That uniform count is the base of
    :func:`riser_cli.physics.mesh_rules.auto_mesh_settings`, which refines to a quarter of the
    local bending length at fixed ends, stiff flex joints and changes of bending stiffness.
    """
    riser = case.riser
    coarse = discretise(
        riser, case.environment, build_mesh(riser, MeshSettings(elements=DEFAULT_ELEMENTS))
    )
    tension = np.maximum(coarse.effective_tension[:-1], coarse.effective_tension[1:])
    positive = tension > 0.0
    count = DEFAULT_ELEMENTS
    if positive.any():
        shortest = float(np.min(np.sqrt(coarse.bending_stiffness[positive] / tension[positive])))
        count = max(count, math.ceil(riser.length / (BENDING_LENGTH_FRACTION * shortest)))
    return auto_mesh_settings(case, count, waves=False, dynamics=False)


def _mesh_settings(case: Case, settings: StaticSettings) -> MeshSettings:
    mesh = settings.mesh
    if is_automatic(mesh):
        return default_mesh_settings(case)
    return mesh


def discretised(case: Case, settings: StaticSettings) -> DiscreteRiser:
    """The riser on the static analysis mesh."""
    mesh = build_mesh(case.riser, _mesh_settings(case, settings))
    return discretise(case.riser, case.environment, mesh)


def solve_static_on(
    case: Case,
    line: DiscreteRiser,
    settings: StaticSettings | None = None,
    method: str = "fe",
    system=None,
) -> StaticResult:
    """Static state of ``case`` on the stations of ``line`` by ``method`` (``fe`` or ``kirk``).

    Parameters
    ----------
    case : Case
    line : DiscreteRiser
        The discretised riser (any mesh; other solvers pass their own).
    settings : StaticSettings, optional
        Series length and flex-joint iteration; default :class:`StaticSettings`.
    method : str
        ``fe`` or ``kirk``.
    system : BeamSystem, optional
        ``fe``: the beam system of ``line`` when the caller has built it (saves the assembly).
    """
    settings = settings or StaticSettings()
    if method == "fe":
        result = solve_fe(case, line, settings, system=system)
    elif method == "kirk":
        result = solve_kirk(case, line, settings.kirk_terms, settings.kirk_e_terms)
    else:
        raise ValueError(f"unknown static method {method!r}")
    extra = geometry_warnings(case)
    return replace(result, warnings=result.warnings + extra) if extra else result


def solve_static(
    case: Case, settings: StaticSettings | None = None, method: str | None = None
) -> StaticResult:
    """Static state of ``case`` on the static mesh (default: the first method of ``settings``).

    This is the function other analyses call for their mean state; see the module docstring
    for what the :class:`StaticResult` holds.
    """
    settings = settings or StaticSettings()
    method = method or settings.methods[0]
    return solve_static_on(case, discretised(case, settings), settings, method)


@dataclass(frozen=True)
class MethodComparison:
    """One row of the method comparison: a method, its settings and its key answers.

    Attributes
    ----------
    label : str
        Method and settings.
    max_bending_stress : float
        [Pa].
    max_bending_stress_arc_length : float
        [m].
    top_angle, bottom_angle : float
        [rad].
    max_displacement : float
        [m].
    """

    label: str
    max_bending_stress: float
    max_bending_stress_arc_length: float
    top_angle: float
    bottom_angle: float
    max_displacement: float

    @classmethod
    def of(cls, result: StaticResult, label: str | None = None) -> MethodComparison:
        """Row of a :class:`StaticResult`."""
        return cls(
            label=label or result.label,
            max_bending_stress=result.max_bending_stress,
            max_bending_stress_arc_length=result.max_bending_stress_arc_length,
            top_angle=result.top_angle,
            bottom_angle=result.bottom_angle,
            max_displacement=float(result.displacement_magnitude.max()),
        )


@dataclass(frozen=True)
class StaticAnalysis:
    """Every method's static state, the mesh check and the method comparison.

    Attributes
    ----------
    results : dict of str to StaticResult
        Per method, in the order of ``settings.methods``.
    mesh_check : tuple of MethodComparison
        ``fe`` on the analysis mesh and on a mesh with twice the elements.
    mesh_change : float
        Relative change of the maximum bending stress between the two meshes [-].
    comparison : tuple of MethodComparison
        When ``kirk`` runs: the series with N = the setting, 4, 20, 40 terms, with and without
        the E(m, n) terms, then ``fe`` on the two meshes; empty otherwise.
    warnings : tuple of Diagnostic
        Of every method and the mesh check.
    skipped : dict of str to str
        Methods of the settings that gave no answer because the riser is outside their
        assumptions, with the reason (``kirk`` with ends that are not pinned).
    """

    results: dict[str, StaticResult]
    mesh_check: tuple[MethodComparison, ...]
    mesh_change: float
    comparison: tuple[MethodComparison, ...] = ()
    warnings: tuple[Diagnostic, ...] = ()
    skipped: dict[str, str] = field(default_factory=dict)

    @property
    def first(self) -> StaticResult | None:
        """The first method's result that has numbers (the one the summary keys hold)."""
        return next(iter(self.results.values()), None)


def method_problem(case: Case, method: str) -> str | None:
    """Why ``method`` cannot represent this riser (None when it can)."""
    if method == "kirk":
        return applicability_problem(case)
    return None


def run_static(case: Case, settings: StaticSettings) -> StaticAnalysis:
    """Run every method of ``settings``, the mesh check and the kirk/fe comparison.

    A method whose assumptions the riser breaks (``kirk`` without pinned ends) gives no
    numbers: it is listed in :attr:`StaticAnalysis.skipped` with the reason and a
    ``method-outside-assumptions`` warning, and the other methods run (the behaviour of the
    natural-frequency analysis).
    """
    line = discretised(case, settings)
    skipped = {m: p for m in settings.methods if (p := method_problem(case, m))}
    results = {
        m: solve_static_on(case, line, settings, m) for m in settings.methods if m not in skipped
    }
    fe = results["fe"] if "fe" in results else solve_fe(case, line, settings)
    mesh = _mesh_settings(case, settings)
    fine_mesh = (
        halved_mesh_settings(mesh, DEFAULT_ELEMENTS)
        if mesh.refinements
        else MeshSettings(elements=2 * line.mesh.n_elements)
    )
    fine_line = discretise(case.riser, case.environment, build_mesh(case.riser, fine_mesh))
    fine = solve_fe(case, fine_line, settings)
    mesh_check = (MethodComparison.of(fe), MethodComparison.of(fine))
    reference = fine.max_bending_stress
    change = abs(fe.max_bending_stress - reference) / reference if reference > 0 else 0.0
    warnings: list[Diagnostic] = [w for r in results.values() for w in r.warnings]
    warnings += mesh_warnings(case, line.mesh, "static", waves=False)
    for method, reason in skipped.items():
        others = [m for m in results]
        warnings.append(
            Diagnostic(
                "method-outside-assumptions",
                f"{method} gives no static answer: {reason}",
                "This warning appears because the method cannot represent this riser and would "
                "answer wrongly; "
                + (
                    f"the {', '.join(others)} answer holds for it."
                    if others
                    else "list methods: [fe] for this riser."
                ),
                source="static",
            )
        )
    if change > MESH_TOLERANCE:
        warnings.append(
            Diagnostic(
                "static-mesh-not-converged",
                f"doubling the elements ({line.mesh.n_elements} to {fine_line.mesh.n_elements}) "
                f"changes the maximum bending stress by {100 * change:.2f} %",
                f"This warning appears because the change exceeds {100 * MESH_TOLERANCE:.1f} %; "
                "use more elements (analyses.static.elements or element_length).",
                source="static",
            )
        )
    comparison: tuple[MethodComparison, ...] = ()
    if "kirk" in results:
        rows = []
        variants = dict.fromkeys(
            [(settings.kirk_terms, settings.kirk_e_terms)]
            + [(n, e) for n in COMPARISON_TERMS for e in (False, True)]
        )
        for terms, e_terms in variants:
            rows.append(MethodComparison.of(solve_kirk(case, line, terms, e_terms)))
        comparison = tuple(rows) + mesh_check
    return StaticAnalysis(
        results=results,
        mesh_check=mesh_check,
        mesh_change=change,
        comparison=comparison,
        warnings=tuple(warnings),
        skipped=skipped,
    )
