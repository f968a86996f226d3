"""Speed of analyses.frequency_domain: 200 elements x 200 wave components (target < 0.2 s).

Run: ``python benchmarks/frequency_domain.py [repeats]``. Each variant is solved ``repeats``
times (default 7) and the fastest wall time and its CPU time are printed (the minimum is the
figure least disturbed by other processes on the machine), with the drag-linearisation
iterations and the time per iteration.

Variants (the bundled drill-ship riser, 1500 m, JONSWAP Hs 4 m Tp 10 s, meshed in 200
elements):

- ``in-line``: waves and current in one plane (the usual case; the planes are solved apart);
- ``no current``: drag from the waves alone (more linearisation iterations);
- ``crossing current``: current at 45 deg to the waves (the coupled two-plane solve);
- ``api2j regular``: the Kirk et al. (1979) riser in its regular wave with surge (fe and kirk).
"""

from __future__ import annotations

import copy
import math
import sys
import time
from pathlib import Path

import riser_cli as riser
from riser_cli.solvers.frequency_domain import solve_frequency_domain

ROOT = Path(__file__).resolve().parents[1]


def _with_settings(loaded, methods: list[str]):
    """The typed case and its frequency-domain settings: ``methods`` on 200 elements, the
    defaults otherwise (the case's own ``analyses.frequency_domain`` block replaced)."""
    varied = riser.vary(
        loaded, {"analyses.frequency_domain": {"methods": methods, "elements": 200}}
    )
    return varied.case, varied.case.analyses.get("frequency_domain")


def _variants():
    drill = riser.vary(
        riser.load_case(ROOT / "cases" / "drillship-1500m.yaml"),
        {"environment.waves.components": 200},
    )
    # no current: the key removed from the case as written, loaded (and validated) again
    doc = copy.deepcopy(drill.raw)
    del doc["environment"]["current"]
    still = riser.load_case(doc, name=drill.source)
    crossing = riser.vary(drill, {"environment.current.heading": 45.0})
    api = riser.load_case(ROOT / "cases" / "api2j-500-20-1.yaml")
    return [
        ("in-line (drill ship)", *_with_settings(drill, ["fe"])),
        ("no current", *_with_settings(still, ["fe"])),
        ("crossing current 45 deg", *_with_settings(crossing, ["fe"])),
        ("api2j regular, fe + kirk", *_with_settings(api, ["fe", "kirk"])),
    ]


def main(repeats: int = 7) -> None:
    print("analyses.frequency_domain, 200 elements")
    print(
        f"{'variant':28s} {'components':>10s} {'wall [s]':>9s} {'cpu [s]':>8s} {'iterations':>10s} {'per iteration [ms]':>19s}"
    )
    for label, case, settings in _variants():
        best = (math.inf, math.inf)
        result = None
        for _ in range(repeats):
            wall, cpu = time.perf_counter(), time.process_time()
            result = solve_frequency_domain(case, settings)
            best = min(best, (time.perf_counter() - wall, time.process_time() - cpu))
        iterations = sum(m.iterations for m in result.methods)
        per = 1e3 * best[0] / max(iterations, 1)
        print(
            f"{label:28s} {result.problem.omega.size:10d} {best[0]:9.3f} {best[1]:8.3f} "
            f"{iterations:10d} {per:19.1f}"
        )


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 7)
