"""Euler buckling of the stretches of a riser in effective compression.

A stretch where the effective tension is negative is a column under the compression
``P = |min T_eff|`` over its length ``L_c`` (from one zero crossing of the tension, or an end
of the riser, to the next); it buckles at the Euler load (Euler 1744; Timoshenko & Gere 1961
ch. 2, with the effective length)::

    P_cr = pi^2 EI / (K L_c)^2,        utilisation = |min T_eff| / P_cr

with EI the smallest of the stretch and K the effective length factor of
:class:`~riser_cli.model.criteria.EulerBucklingCriteria` (1, pinned-pinned: the riser's end and
the point of zero tension hold the pipe laterally but not in rotation). The effective tension,
not the wall tension, is what buckles a pipe with pressure in it (Sparks 1984). Taking the
largest compression over the whole stretch is conservative: a compression growing from zero at
one end, as under the riser's own weight, buckles only at a larger peak. A riser that is never
in compression has nothing to buckle: the criterion is reported as not evaluated, with that
reason, never as a pass.
"""

from __future__ import annotations

import math

import numpy as np

from riser_cli.model.checks import CheckResult, CriterionResult, StationEnvelope
from riser_cli.model.criteria import EulerBucklingCriteria
from riser_cli.model.environment import Environment
from riser_cli.model.quantities import to_output
from riser_cli.model.riser import Riser
from riser_cli.physics.properties import section_properties

CODE = "euler_buckling"
TITLE = "Euler buckling of the compressed length"
CRITERION = "euler_buckling"
DESCRIPTION = "|min T_eff| <= pi^2 EI / (K L_c)^2 over each compressed length L_c"
#: A compression smaller than this fraction of the largest tension is round-off (the free end
#: of a hanging riser).
MARGIN = 1.0e-9


def compressed_stretches(
    arc_length: np.ndarray, tension: np.ndarray
) -> list[tuple[float, float, int]]:
    """The stretches where ``tension < 0``: (start [m], end [m], station of the largest
    compression), each end at the zero crossing (linear between stations) or a riser end.

    Parameters
    ----------
    arc_length : ndarray
        Stations s [m], increasing.
    tension : ndarray
        Effective tension at the stations [N].
    """
    s = np.asarray(arc_length, dtype=float)
    t = np.asarray(tension, dtype=float)
    margin = MARGIN * float(np.max(np.abs(t))) if t.size else 0.0
    low = t < -margin
    out: list[tuple[float, float, int]] = []
    i = 0
    n = t.size
    while i < n:
        if not low[i]:
            i += 1
            continue
        j = i
        while j + 1 < n and low[j + 1]:
            j += 1
        start = s[i] if i == 0 else s[i - 1] + (s[i] - s[i - 1]) * t[i - 1] / (t[i - 1] - t[i])
        end = s[j] if j == n - 1 else s[j] + (s[j + 1] - s[j]) * t[j] / (t[j] - t[j + 1])
        worst = i + int(np.argmin(t[i : j + 1]))
        out.append((float(start), float(end), worst))
        i = j + 1
    return out


def euler_load(bending_stiffness: float, length: float, effective_length_factor: float) -> float:
    """Euler critical load ``pi^2 EI / (K L)^2`` [N] of a column of EI [N*m^2] and length L [m]."""
    return math.pi**2 * bending_stiffness / (effective_length_factor * length) ** 2


def _bending_stiffness(riser: Riser, environment: Environment, s: np.ndarray) -> np.ndarray:
    ends = np.asarray(riser.section_ends)
    index = np.clip(np.searchsorted(ends, s, side="right") - 1, 0, len(riser.sections) - 1)
    ei = np.array(
        [
            section_properties(sec, riser.contents_density, environment).bending_stiffness
            for sec in riser.sections
        ]
    )
    return ei[index]


def check(
    envelope: StationEnvelope,
    criteria: EulerBucklingCriteria,
    riser: Riser,
    environment: Environment,
) -> CheckResult:
    """Euler buckling of every compressed stretch of the envelope's smallest effective tension.

    Parameters
    ----------
    envelope : StationEnvelope
        The analysis' stations and minimum effective tension [N].
    criteria : EulerBucklingCriteria
        The effective length factor K [-].
    riser : Riser
        Sections (EI along the riser).
    environment : Environment
        For the section properties.

    Returns
    -------
    CheckResult
        One single-valued criterion, ``euler_buckling``: the largest utilisation over the
        stretches; not evaluated when nothing is in compression.
    """
    s = np.asarray(envelope.arc_length, dtype=float)
    tension = np.asarray(envelope.effective_tension_min, dtype=float)
    k = criteria.effective_length_factor
    stretches = compressed_stretches(s, tension)
    if not stretches:
        criterion = CriterionResult(
            name=CRITERION,
            description=DESCRIPTION,
            utilisation=None,
            passed=None,
            quantity="effective_tension",
            note="not applicable: the effective tension is positive everywhere, no length is "
            "in compression",
        )
        return CheckResult(CODE, TITLE, envelope.analysis, s, (criterion,))
    ei = _bending_stiffness(riser, environment, s)
    rated = []
    for start, end, worst in stretches:
        inside = (s >= start) & (s <= end)
        stiffness = float(np.min(ei[inside])) if inside.any() else float(ei[worst])
        length = max(end - start, 1e-12)
        p_cr = euler_load(stiffness, length, k)
        compression = -float(tension[worst])
        rated.append((compression / p_cr, compression, p_cr, start, end, worst))
    u, compression, p_cr, start, end, worst = max(rated, key=lambda item: item[0])
    criterion = CriterionResult(
        name=CRITERION,
        description=DESCRIPTION,
        utilisation=u,
        passed=bool(u <= 1.0),
        value=compression,
        limit=p_cr,
        quantity="effective_tension",
        arc_length=float(s[worst]),
        note=f"compressed length L_c = {end - start:.4g} m (s = {start:.4g} to {end:.4g} m), "
        f"K = {k:g}",
    )

    def kn(value: float) -> float:
        return float(to_output(value, "effective_tension"))

    figures = {
        "compressed_length_m": end - start,
        "max_compression_kN": kn(compression),
        "critical_load_kN": kn(p_cr),
        "effective_length_factor": k,
    }
    return CheckResult(CODE, TITLE, envelope.analysis, s, (criterion,), figures=figures)
