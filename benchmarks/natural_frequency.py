"""Speed of the natural-frequency analysis: a 5000 m riser, 2000 elements, 20 modes (fe).

Run ``python benchmarks/natural_frequency.py``; prints the wall time of the fe solve (mesh,
properties, assembly, shift-invert Lanczos, mode shapes) and of the whole analysis adapter,
best and median of several repeats. Target (issue 3): under 1 s.

The riser is the bundled 5000 m mining riser (cases/mining-riser-5000m.yaml: free bottom with a
20 t buffer) and, for a pinned-pinned comparison, the same pipe pinned where its free end
hangs, with 1.5 times the top tension (``riser.vary``); the settings are the case's
``analyses.natural_frequency`` block, varied. A second block times the power series on a
uniform 3000 m pinned riser (deep water, where a single series would lose every digit).
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import riser_cli as riser
from riser_cli.numerics.power_series import pinned_frequencies
from riser_cli.pipeline.run import run_analysis
from riser_cli.solvers.natural_frequency import solve_natural_frequency

ROOT = Path(__file__).resolve().parents[1]
REPEATS = 7


def timed(func, repeats=REPEATS):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        value = func()
        times.append(time.perf_counter() - start)
    return min(times), statistics.median(times), value


def main() -> None:
    loaded = riser.load_case(ROOT / "cases" / "mining-riser-5000m.yaml")
    case = loaded.case
    settings = riser.vary(
        loaded, {"analyses.natural_frequency": {"methods": ["fe"], "modes": 20, "elements": 2000}}
    ).case.analyses.get("natural_frequency")
    # the free end hangs at top - length; a pinned bottom would default to the sea bed
    pinned = riser.vary(
        loaded,
        {
            "riser.bottom": {"connection": "pinned", "elevation": case.riser.bottom.elevation},
            "riser.top_tension": 1.5 * case.riser.top_tension,
        },
    ).case
    print("natural_frequency fe, 5000 m riser, 2000 elements, 20 modes")
    for label, c in (("free bottom + buffer", case), ("pinned bottom, T_r 1.5", pinned)):
        best, median, result = timed(lambda c=c: solve_natural_frequency(c, settings))
        fe = result.result("fe")
        print(
            f"  {label:24s} solve best {best:.3f} s, median {median:.3f} s "
            f"(T1 = {fe.periods[0]:.2f} s, T20 = {fe.periods[-1]:.3f} s, "
            f"{result.line.mesh.n_elements} elements)"
        )
    best, median, _ = timed(lambda: run_analysis(case, "natural_frequency", settings))
    print(f"  {'whole analysis (tables)':24s} best {best:.3f} s, median {median:.3f} s")

    best, median, omega = timed(
        lambda: pinned_frequencies(10, 5.0e8, 800.0, 1.2e7, 3000.0, 3000.0), repeats=3
    )
    print(
        "power_series, uniform 3000 m pinned riser, 10 modes: "
        f"best {best:.3f} s, median {median:.3f} s (T1 = {6.283185307179586 / omega[0]:.2f} s)"
    )


if __name__ == "__main__":
    main()
