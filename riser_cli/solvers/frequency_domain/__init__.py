"""Frequency-domain dynamic analysis: response to waves and top motion, drag linearised.

:func:`solve_frequency_domain` runs every method the settings list (``fe``: finite elements,
:mod:`.fe`; ``kirk``: Kirk, Etok & Cooper 1979 normal modes, :mod:`.kirk`) on one shared
:class:`~.problem.DynamicProblem`, iterates each method's drag linearisation
(:mod:`.linearisation`) and combines the dynamic response with the mean state
(:mod:`.response`). The mean state (:mod:`.mean_state`) is the static analysis's ``fe``
answer on the same mesh unless a ``mean_state`` is passed.

Against the time-domain solver: ``tests/consistency/test_time_domain_vs_frequency_domain.py``
(harmonic motion with and without drag, random seas) and
``tests/consistency/test_frequency_domain.py::test_fe_matches_time_domain_steady_state``
(the bundled regular case: maximum bending stress amplitude within 10 %, measured 2.3 %).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from riser_cli.model.analyses import FrequencyDomainSettings
from riser_cli.model.case import Case
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.physics.sea_state import interleaved_directions, partition_rows
from riser_cli.solvers.frequency_domain.fe import FeSolver
from riser_cli.solvers.frequency_domain.kirk import KirkSolver, applicability_problem
from riser_cli.solvers.frequency_domain.linearisation import iterate
from riser_cli.solvers.frequency_domain.mean_state import MeanState, static_mean_state
from riser_cli.solvers.frequency_domain.problem import (
    DynamicProblem,
    FrequencyDomainError,
    build_problem,
    dynamic_tension,
)
from riser_cli.solvers.frequency_domain.response import (
    Envelope,
    envelope,
    fold_directions,
    joint_angles,
    response_spectra,
)

__all__ = [
    "DynamicProblem",
    "FrequencyDomainError",
    "FrequencyDomainResult",
    "MeanState",
    "MethodResult",
    "solve_frequency_domain",
]


@dataclass(frozen=True)
class MethodResult:
    """One method's answer.

    Attributes
    ----------
    method : str
    displacement, slope, moment, shear : ndarray, complex, shape (n, k, 2)
        Complex amplitudes per node and component, x and y [m], [rad], [N*m], [N].
    tension : ndarray, complex, shape (n, k)
        Dynamic effective tension [N].
    envelope : Envelope
        Statistics and totals along the riser.
    iterations : int
        Drag-linearisation iterations.
    residual : float
        Final relative change of the linearised drag [-].
    tensor : ndarray, shape (n, 2, 2)
        Converged drag linearisation G [m/s].
    damping_ratios, natural_periods : ndarray or None
        ``kirk``: equivalent linear damping ratio of each sine mode (eq 45) [-] and its
        uncoupled natural period (eq 8) [s].
    spectra : dict
        Random seas: ``{"stations": arc lengths (j,), "displacement": (j, k) [m^2 s/rad],
        "bending_stress": (j, k) [Pa^2 s/rad]}`` per wave component, and per distinct
        frequency (:func:`.response.fold_directions`: a spread sea's directions added)
        ``"angular_frequency"`` (u,) [rad/s], ``"wave_by_frequency"`` (u,) [m^2 s/rad],
        ``"displacement_by_frequency"``, ``"bending_stress_by_frequency"`` (j, u); empty for a
        regular wave.
    joint_angles : dict
        Mean and largest angle across the top and bottom connections [rad]
        (:func:`.response.joint_angles`: the top's relative to the vessel).
    """

    method: str
    displacement: np.ndarray
    slope: np.ndarray
    moment: np.ndarray
    shear: np.ndarray
    tension: np.ndarray
    envelope: Envelope
    iterations: int
    residual: float
    tensor: np.ndarray
    damping_ratios: np.ndarray | None = None
    natural_periods: np.ndarray | None = None
    spectra: dict | None = None
    joint_angles: dict | None = None


@dataclass(frozen=True)
class FrequencyDomainResult:
    """Answer of the frequency-domain analysis.

    Attributes
    ----------
    problem : DynamicProblem
        Mesh, frequencies, excitation.
    mean_state : MeanState
        The mean state of the totals (given, or the static analysis's).
    methods : tuple of MethodResult
        In the order of ``settings.methods``.
    stress_factor : ndarray, shape (n,)
        ``D_o / (2 I)`` at the nodes [1/m^3].
    tension_model : str
        How the dynamic effective tension was obtained.
    warnings : tuple of Diagnostic
    skipped : dict of str to str
        Methods of the settings that gave no answer because the riser is outside their
        assumptions, with the reason (``kirk`` with a fixed or free end); not in ``methods``.
    """

    problem: DynamicProblem
    mean_state: MeanState
    methods: tuple[MethodResult, ...]
    stress_factor: np.ndarray
    tension_model: str
    warnings: tuple[Diagnostic, ...] = ()
    skipped: dict[str, str] = field(default_factory=dict)

    def method(self, name: str) -> MethodResult:
        """The result of method ``name``."""
        for m in self.methods:
            if m.method == name:
                return m
        raise KeyError(name)


def _stress_factor(problem: DynamicProblem) -> np.ndarray:
    line = problem.line
    if line.end_outer_diameter is None:
        f = line.outer_diameter / (2.0 * line.second_moment)
        return np.maximum(np.concatenate(([f[0]], f)), np.concatenate((f, [f[-1]])))
    # a taper: the local tubes at the node on both sides
    n_nodes, n_el = line.mesh.nodes.size, line.mesh.n_elements
    sides = []
    for element in (
        np.minimum(np.arange(n_nodes), n_el - 1),
        np.maximum(np.arange(n_nodes) - 1, 0),
    ):
        d_o, _, _, inertia = line.node_tube(element)
        sides.append(d_o / (2.0 * inertia))
    return np.maximum(*sides)


def _spectrum_stations(problem: DynamicProblem, settings, sigma_stress: np.ndarray) -> np.ndarray:
    nodes = problem.nodes
    if settings.spectrum_stations:
        wanted = np.clip(np.asarray(settings.spectrum_stations, dtype=float), 0.0, nodes[-1])
        return np.unique(np.array([int(np.argmin(np.abs(nodes - s))) for s in wanted]))
    return np.array([int(np.argmax(sigma_stress))])


def solve_frequency_domain(
    case: Case, settings: FrequencyDomainSettings, mean_state: MeanState | None = None
) -> FrequencyDomainResult:
    """Run the frequency-domain methods of ``settings`` on ``case``.

    Parameters
    ----------
    case : Case
    settings : FrequencyDomainSettings
    mean_state : MeanState, optional
        The static state to combine with (and whose tension the beam matrices use); default
        :func:`.mean_state.static_mean_state`.

    A method outside its assumptions (``kirk`` with a fixed or free end) gives no answer: it
    is left out of ``methods``, listed in ``skipped`` with the reason and warned about
    (``method-outside-assumptions``); the other methods run.

    Raises
    ------
    FrequencyDomainError
        When the case cannot be analysed in the frequency domain or the drag linearisation
        does not converge (with a hint).
    """
    tension = None
    if mean_state is not None:
        # the mean state may come on another mesh: its tension is interpolated to ours
        probe, _ = build_problem(case, settings)
        tension = mean_state.at(probe.nodes).effective_tension
    problem, warnings = build_problem(case, settings, node_tension=tension)
    mean = (mean_state or static_mean_state(case, problem.system)).at(problem.nodes)
    stress_factor = _stress_factor(problem)
    tension_dynamic, tension_model = dynamic_tension(case, problem)
    results = []
    skipped: dict[str, str] = {}
    for name in settings.methods:
        solver: FeSolver | KirkSolver
        if name == "fe":
            solver = FeSolver(problem)
            drag_method = "equivalent"
        elif name == "kirk":
            reason = applicability_problem(case.riser.top.connection, case.riser.bottom.connection)
            if not reason and case.riser.supports:
                reason = (
                    "method kirk has no lateral supports (its sine modes carry no point "
                    "spring); method fe includes riser.supports"
                )
            if reason:
                skipped[name] = reason
                others = [m for m in settings.methods if m != name]
                warnings.append(
                    Diagnostic(
                        "method-outside-assumptions",
                        f"{name} gives no frequency-domain answer: {reason}",
                        "This warning appears because the method cannot represent this riser "
                        "and would answer wrongly; "
                        + (
                            f"the {', '.join(others)} answer holds for it."
                            if others
                            else "list methods: [fe] for this riser."
                        ),
                        source="frequency_domain",
                    )
                )
                continue
            solver = KirkSolver(problem, settings.modes)
            drag_method = settings.kirk_drag
        else:
            raise FrequencyDomainError(f"unknown method {name!r}", "use fe or kirk")
        lin = iterate(
            problem,
            solver,
            drag_method,
            settings.max_iterations,
            settings.tolerance,
            settings.relaxation,
        )
        nodal = solver.nodal(lin.solution)
        env = envelope(
            nodal["displacement"],
            nodal["slope"],
            nodal["moment"],
            nodal["shear"],
            tension_dynamic,
            stress_factor,
            mean,
            problem.omega,
            problem.regular,
            settings.storm_duration,
        )
        spectra = {}
        if not problem.regular and problem.components is not None:  # (random: components)
            stations = _spectrum_stations(problem, settings, env.dynamic["bending_stress"])
            bins = problem.components.bin_width
            spectra = {
                "stations": problem.nodes[stations],
                "displacement": np.array(
                    [response_spectra(nodal["displacement"][i], bins) for i in stations]
                ),
                "bending_stress": np.array(
                    [response_spectra(nodal["moment"][i], bins, stress_factor[i]) for i in stations]
                ),
            }
            # per frequency (a spread sea's directions at one frequency add their densities)
            comps = problem.components
            groups = partition_rows(case.environment.waves)
            turns = interleaved_directions(case.environment.waves)
            spectra["angular_frequency"], spectra["wave_by_frequency"] = fold_directions(
                comps.omega, 0.5 * comps.amplitude**2 / bins, groups, bins, turns
            )
            for key in ("displacement", "bending_stress"):
                spectra[f"{key}_by_frequency"] = fold_directions(
                    comps.omega, spectra[key], groups, bins, turns
                )[1]
        angles = joint_angles(
            nodal["slope"],
            problem.top.slope,
            mean,
            problem.omega,
            problem.regular,
            settings.storm_duration,
        )
        ratios = periods = None
        if isinstance(solver, KirkSolver):
            ratios = solver.damping_ratios(lin.tensor)
            periods = 2.0 * np.pi / solver.natural_frequencies
        results.append(
            MethodResult(
                method=name,
                displacement=nodal["displacement"],
                slope=nodal["slope"],
                moment=nodal["moment"],
                shear=nodal["shear"],
                tension=tension_dynamic,
                envelope=env,
                iterations=lin.iterations,
                residual=lin.residual,
                tensor=lin.tensor,
                damping_ratios=ratios,
                natural_periods=periods,
                spectra=spectra,
                joint_angles=angles,
            )
        )
    return FrequencyDomainResult(
        problem=problem,
        mean_state=mean,
        methods=tuple(results),
        stress_factor=stress_factor,
        tension_model=tension_model,
        warnings=tuple(warnings),
        skipped=skipped,
    )
