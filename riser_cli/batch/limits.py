"""Failure limits from the case's design-code criteria: the hook of ``limit: criteria``.

A Monte Carlo response with ``limit: criteria`` takes its limit from the providers listed in
:data:`LIMIT_PROVIDERS`, asked in order with the base case and the response's summary key; the
first that knows the key answers. Registered: the API RP 2RD provider
(:func:`riser_cli.pipeline.limits.api_rp_2rd_limit`) giving, as Wang, Zhou & Hu (2025, Table 9)
do, T = A C_f (2/3) sigma_y for tension keys (``max_effective_tension_kN``), M = Z C_f (2/3)
sigma_y for bending-moment keys (``max_bending_moment_kNm``) and C_f (2/3) sigma_y for von
Mises keys (``max_von_mises_stress_MPa``). Another code registers with one line::

    LIMIT_PROVIDERS.append(my_limit)   # (loaded_case, summary_key) -> float | None

The limit is that of the base case: the samples vary the sea and the current, not the pipe (a
batch that varied the pipe would need per-sample limits; the provider is asked once).
"""

from __future__ import annotations

from collections.abc import Callable

from riser_cli.case import CaseError, Problem
from riser_cli.pipeline.limits import api_rp_2rd_limit

#: (base LoadedCase, full summary key) -> limit in the key's output unit, or None.
LimitProvider = Callable[[object, str], "float | None"]

#: Providers of failure limits, asked in order: API RP 2RD (Wang et al. 2025, Table 9).
LIMIT_PROVIDERS: list[LimitProvider] = [api_rp_2rd_limit]


def criteria_limit(loaded, key: str, filename: str = "") -> float:
    """The design-code limit of summary ``key`` for the base case ``loaded``.

    Raises
    ------
    CaseError
        No provider knows ``key``.
    """
    for provider in LIMIT_PROVIDERS:
        value = provider(loaded, key)
        if value is not None:
            return float(value)
    case = getattr(loaded, "case", None)
    if (
        case is not None
        and case.criteria.codes()
        and not any(s.yield_strength is not None for s in case.riser.sections)
    ):
        # the limit exists in principle but cannot be computed: never a sample that passes
        raise CaseError(
            [
                Problem(
                    f"the design-code limit of {key} (limit: criteria) needs a yield_strength, "
                    "and no section has one",
                    path=("analyses", "monte_carlo", "responses"),
                    file=filename,
                    hint="give riser.sections[].yield_strength, or the limit as a number",
                )
            ]
        )
    raise CaseError(
        [
            Problem(
                f"no design-code limit is known for {key} (limit: criteria)",
                path=("analyses", "monte_carlo", "responses"),
                file=filename,
                hint="give the limit as a number in the unit of the key; design-code criteria "
                "limits come with the criteria block",
            )
        ]
    )
