"""Convergence of a spread sea's frequency-domain response with the number of directions M.

Run: ``python benchmarks/spreading_directions.py``. Prints a Markdown table (the one in
docs/waves-and-vessel-motion.md, "Convergence with the number of directions"): for M = 1, 3,
5, 9, 15, 31 equal-energy and random directions, the standard deviation of the in-line (x)
and cross (y) displacement at mid-depth and the largest bending-stress standard deviation,
with the solve time.

The case: the bundled API 2J 500 ft riser (drag on, no current) under a JONSWAP sea Hs 6 m,
Tp 11 s, 100 frequency components, heading 45 deg, cos-2s spreading s = 2 (a broad wind sea),
from a vessel that only surges, with a surge RAO proportional to |cos(heading)| (the
heading-dependent motion of tests/verification/test_frequency_domain_spreading.py).
"""

from __future__ import annotations

import copy
import math
import time
from pathlib import Path

import yaml

import riser_cli as riser

ROOT = Path(__file__).resolve().parents[1]
COUNTS = (1, 3, 5, 9, 15, 31)


def base_case() -> riser.LoadedCase:
    """The API 2J riser with the spread sea and the surging vessel (module docstring)."""
    doc = yaml.safe_load((ROOT / "cases" / "api2j-500-20-1.yaml").read_text())
    doc = copy.deepcopy(doc)
    doc["environment"].pop("current")
    doc["environment"]["waves"] = {
        "type": "jonswap",
        "height": 6.0,
        "period": 11.0,
        "heading": 45,
        "components": 100,
        "seed": 3,
        "spreading": {"type": "cos2s", "s": 2},
    }
    headings = []
    for h in (0, 90, 180, 270):
        c = math.cos(math.radians(h))
        headings.append(
            {
                "heading": h,
                "periods": [3, 8, 12, 20, 30],
                "surge": {
                    "amplitude": [abs(c) * v for v in (0.05, 0.3, 0.6, 0.9, 1.0)],
                    "phase": [90 if c >= 0 else -90] * 5,
                },
            }
        )
    doc["vessel"]["motion"] = {"type": "rao", "raos": {"headings": headings}}
    doc["analyses"] = {"frequency_domain": {"methods": ["fe"], "elements": 60}}
    doc.pop("criteria", None)
    doc.pop("fatigue", None)
    return riser.load_case(doc, name="api2j-spread")


def statistics(loaded) -> tuple[float, float, float, float]:
    """(x std at mid-depth [m], y std there [m], largest bending-stress std [MPa], time [s])."""
    start = time.perf_counter()
    result = riser.run(loaded, only=["frequency_domain"]).results["frequency_domain"]
    elapsed = time.perf_counter() - start
    env = result.methods[0].envelope
    mid = result.problem.nodes.size // 2
    return (
        float(env.dynamic["displacement_x"][mid]),
        float(env.dynamic["displacement_y"][mid]),
        float(env.dynamic["bending_stress"].max()) / 1e6,
        elapsed,
    )


def main() -> None:
    base = base_case()
    long_crested = riser.vary(base, {"environment.waves.spreading.directions": 1})
    x0, y0, s0, _ = statistics(long_crested)
    print(f"long-crested at 45 deg: x {x0:.4f} m, y {y0:.4f} m, stress {s0:.3f} MPa")
    print()
    print("| M | method | x std [m] | y std [m] | stress std max [MPa] | components | time [s] |")
    print("|---|---|---|---|---|---|---|")
    for method in ("equal_energy", "random"):
        for m in COUNTS:
            varied = riser.vary(
                base,
                {
                    "environment.waves.spreading.directions": m,
                    "environment.waves.spreading.discretisation": method,
                },
            )
            x, y, s, elapsed = statistics(varied)
            print(
                f"| {m} | {method.replace('_', '-')} | {x:.4f} | {y:.4f} | {s:.3f} | "
                f"{100 * m} | {elapsed:.2f} |"
            )


if __name__ == "__main__":
    main()
