"""Design-code failure limits of summary keys, for Monte Carlo responses with ``limit: criteria``.

API RP 2RD as Wang, Zhou & Hu (2025, sec. 3.4, Table 9) use it: each load alone at the
allowable stress ``sigma_allow = C_f C_a sigma_y`` (:func:`riser_cli.checks.api_rp_2rd.allowable_stress`):

- effective tension keys (``*effective_tension_kN``): ``T_lim = A sigma_allow``
  (:func:`~riser_cli.checks.api_rp_2rd.tension_limit`);
- bending moment keys (``*bending_moment_kNm``): ``M_lim = Z sigma_allow``,
  ``Z = pi (D^4 - d^4) / (32 D)`` (:func:`~riser_cli.checks.api_rp_2rd.moment_limit`);
- von Mises stress keys (``*von_mises_stress_MPa``): ``sigma_allow``.

For the mining riser of the paper (244 x 204 mm P110, sigma_y 758 MPa, C_f 1.0) this gives
Table 9's 7112 kN, 368 kN m and 505 MPa. A riser of several sections takes the smallest limit
of the sections that have a yield strength (the summary values are maxima over the riser).
:mod:`riser_cli.batch.limits` registers :func:`api_rp_2rd_limit` in its ``LIMIT_PROVIDERS``.
"""

from __future__ import annotations

import math

from riser_cli.checks.api_rp_2rd import allowable_stress, moment_limit, tension_limit
from riser_cli.model.quantities import to_output
from riser_cli.physics.properties import section_at

#: Summary-key endings and the limit each takes: (ending, quantity of the key's unit).
_KINDS = (
    ("effective_tension_kN", "effective_tension"),
    ("bending_moment_kNm", "bending_moment"),
    ("von_mises_stress_MPa", "von_mises_stress"),
)


def api_rp_2rd_limit(loaded, key: str) -> float | None:
    """API RP 2RD limit of summary ``key`` for the case ``loaded`` (in the key's unit).

    None when the case has no ``criteria: api_rp_2rd``, no section has a yield strength, or the
    key is not a tension, bending moment or von Mises stress.
    """
    case = getattr(loaded, "case", loaded)
    criteria = case.criteria.api_rp_2rd
    if criteria is None:
        return None
    name = key.rsplit(".", 1)[-1]
    kind = next((quantity for ending, quantity in _KINDS if name.endswith(ending)), None)
    if kind is None:
        return None
    limits = []
    for section in case.riser.sections:
        sigma_y = section.yield_strength
        if sigma_y is None or not math.isfinite(sigma_y):
            continue
        s_allow = float(allowable_stress(sigma_y, criteria.cf, criteria.allowable_factor))
        # a taper: both of its ends (the tube limits are monotone along it)
        tapered = section.taper is not None
        for tube in (section_at(section, 0.0), section_at(section, section.length))[
            : 2 if tapered else 1
        ]:
            if kind == "effective_tension":
                value = tension_limit(tube.outer_diameter, tube.inner_diameter, s_allow)
            elif kind == "bending_moment":
                value = moment_limit(tube.outer_diameter, tube.inner_diameter, s_allow)
            else:
                value = s_allow
            limits.append(float(to_output(float(value), kind)))
    return min(limits) if limits else None
