"""Apply the criteria of a case to the station envelopes of its analyses.

``run_checks(case, envelopes)`` checks every code the case's ``criteria:`` asks for against
every envelope and returns one :class:`~riser_cli.model.checks.CodeCheck` per code; the
governing analysis is the one with the largest utilisation.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from riser_cli.checks import api_rp_2rd, api_rp_16q, dnv_st_f201, euler_buckling
from riser_cli.model.case import Case
from riser_cli.model.checks import CheckResult, CodeCheck, StationEnvelope
from riser_cli.model.criteria import EulerBucklingCriteria
from riser_cli.physics.properties import compression_point

TITLES = {
    api_rp_2rd.CODE: api_rp_2rd.TITLE,
    api_rp_16q.CODE: api_rp_16q.TITLE,
    dnv_st_f201.CODE: dnv_st_f201.TITLE,
    euler_buckling.CODE: euler_buckling.TITLE,
    # not a code of `criteria:`: the pipeline checks vessel.tensioner.stroke_limit
    "tensioner_stroke": "Tensioner stroke",
}


def in_static_compression(case: Case) -> bool:
    """True when the static effective tension of a vertical riser is negative somewhere
    (thermal load included); a line laid out between two points is left to its analyses."""
    riser = case.riser
    if riser.top.position is not None and riser.bottom.position is not None:
        return False
    return compression_point(riser, case.environment) is not None


def checked_codes(case: Case) -> tuple[str, ...]:
    """The codes of ``criteria:``, and the Euler buckling check whenever the static effective
    tension is negative somewhere (effective compression is checked even unasked)."""
    codes = case.criteria.codes()
    if euler_buckling.CODE not in codes and in_static_compression(case):
        codes += (euler_buckling.CODE,)
    return codes


def check_envelope(case: Case, code: str, envelope: StationEnvelope) -> CheckResult:
    """One code against one envelope; an envelope of a chosen extreme statistic
    (``criteria.extreme``) says so in the result's notes."""
    result = _check_envelope(case, code, envelope)
    if envelope.statistic:
        note = f"{envelope.analysis}: the dynamic extremes checked are {envelope.statistic}"
        result = replace(
            result,
            notes=(*result.notes, note),
            figures={**result.figures, "extreme_statistic": envelope.statistic},
        )
    return result


def _check_envelope(case: Case, code: str, envelope: StationEnvelope) -> CheckResult:
    criteria = getattr(case.criteria, code)
    if code == api_rp_2rd.CODE:
        return api_rp_2rd.check(envelope, criteria)
    if code == api_rp_16q.CODE:
        return api_rp_16q.check(envelope, criteria, case.riser, case.environment)
    if code == dnv_st_f201.CODE:
        return dnv_st_f201.check(envelope, criteria)
    if code == euler_buckling.CODE:
        return euler_buckling.check(
            envelope, criteria or EulerBucklingCriteria(), case.riser, case.environment
        )
    raise KeyError(f"unknown design code {code!r}")


def run_checks(case: Case, envelopes: Sequence[StationEnvelope]) -> tuple[CodeCheck, ...]:
    """Every code of :func:`checked_codes` against every envelope, in code order."""
    out = []
    for code in checked_codes(case):
        results = tuple(check_envelope(case, code, env) for env in envelopes)
        out.append(CodeCheck(code=code, title=TITLES[code], results=results))
    return tuple(out)
