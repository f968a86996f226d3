"""Speed of the static analysis: a 5000 m riser with 2000 elements must solve in under 0.5 s.

Run ``python benchmarks/static.py``. The riser is the bundled 5000 m mining riser (Wang, Zhou &
Hu 2025: free bottom with a 20 t buffer, 1/7 power-law current) with a 30 m offset
(``riser.vary``); the meshes are set through the case's ``analyses.static`` block. The time
covers the whole ``solve_static`` call (mesh, properties, assembly of K and of the current
load, one sparse LU factorisation for both planes, element end forces, stresses). Figures are
the median and the best of repeated runs after one warm-up run.
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import riser_cli as riser
from riser_cli.solvers.static import run_static, solve_static

CASE = Path(__file__).resolve().parents[1] / "cases" / "mining-riser-5000m.yaml"
TARGET_S = 0.5


def timed(function, repeats: int = 20) -> tuple[float, float]:
    """Median and minimum wall time of ``function()`` over ``repeats`` runs [s]."""
    function()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times), min(times)


def main() -> None:
    offset = riser.vary(riser.load_case(CASE), {"vessel.offset": 30.0})
    case = offset.case
    print(f"static benchmark: {case.name}, length {case.riser.length:.0f} m")
    rows = []
    for elements in (2000, 5000, 20000):
        settings = riser.vary(offset, {"analyses.static.elements": elements}).case.analyses.get(
            "static"
        )
        median, best = timed(lambda s=settings: solve_static(case, s))
        result = solve_static(case, settings)
        rows.append((f"fe, {elements} elements", median, best, result.max_bending_stress))
    settings = case.analyses.get("static")  # the case's ``static: {}``: the default mesh
    default = solve_static(case, settings)
    median, best = timed(lambda: solve_static(case, settings))
    rows.append(
        (
            f"fe, default mesh ({default.line.mesh.n_elements} elements)",
            median,
            best,
            default.max_bending_stress,
        )
    )
    median, best = timed(lambda: run_static(case, settings), repeats=5)
    rows.append(
        ("run_static (default mesh + doubled-mesh check)", median, best, default.max_bending_stress)
    )
    print(f"{'run':<52} {'median [s]':>11} {'best [s]':>9} {'max bending [MPa]':>18}")
    for label, median, best, stress in rows:
        print(f"{label:<52} {median:>11.4f} {best:>9.4f} {stress / 1e6:>18.4f}")
    verdict = "PASS" if rows[0][1] < TARGET_S else "FAIL"
    print(f"target: 2000 elements in under {TARGET_S} s: {verdict} ({rows[0][1]:.4f} s median)")


if __name__ == "__main__":
    main()
