"""Apply the criteria of a case to the station envelopes of its analyses.

``run_checks(case, envelopes)`` checks every code the case's ``criteria:`` asks for against
every envelope and returns one :class:`~riser_cli.model.checks.CodeCheck` per code; the
governing analysis is the one with the largest utilisation.
"""

from __future__ import annotations

from collections.abc import Sequence

from riser_cli.checks import api_rp_2rd, api_rp_16q, dnv_st_f201
from riser_cli.model.case import Case
from riser_cli.model.checks import CheckResult, CodeCheck, StationEnvelope

TITLES = {
    api_rp_2rd.CODE: api_rp_2rd.TITLE,
    api_rp_16q.CODE: api_rp_16q.TITLE,
    dnv_st_f201.CODE: dnv_st_f201.TITLE,
    # not a code of `criteria:`: the pipeline checks vessel.tensioner.stroke_limit
    "tensioner_stroke": "Tensioner stroke",
}


def check_envelope(case: Case, code: str, envelope: StationEnvelope) -> CheckResult:
    """One code against one envelope."""
    criteria = getattr(case.criteria, code)
    if code == api_rp_2rd.CODE:
        return api_rp_2rd.check(envelope, criteria)
    if code == api_rp_16q.CODE:
        return api_rp_16q.check(envelope, criteria, case.riser, case.environment)
    if code == dnv_st_f201.CODE:
        return dnv_st_f201.check(envelope, criteria)
    raise KeyError(f"unknown design code {code!r}")


def run_checks(case: Case, envelopes: Sequence[StationEnvelope]) -> tuple[CodeCheck, ...]:
    """Every code of ``case.criteria`` against every envelope, in code order."""
    out = []
    for code in case.criteria.codes():
        results = tuple(check_envelope(case, code, env) for env in envelopes)
        out.append(CodeCheck(code=code, title=TITLES[code], results=results))
    return tuple(out)
