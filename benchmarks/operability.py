"""Operability envelope of the drill-ship riser: in-process grid against the batch engine.

The envelope needs, at every offset x current point, the static state plus the frequency-domain
dynamics. ``analyses.operability`` solves it in one process with one frequency-domain solve per
current speed and superposed static states (riser_cli/solvers/operability.py); timed here as a
run of the case, ``riser.run(case, only=["operability"])``. The alternative is the batch
engine: a load-case matrix over the vessel offset, its direction and the surface current
(``riser.vary`` adds the ``batch`` block), each variant a full case run with ``static`` and
``frequency_domain`` on a process pool (``riser.run_batch``). This script times both on the
bundled drill-ship case (the grid of its ``operability`` block) and prints the per-point cost
of each.

Run: ``python benchmarks/operability.py [--workers 2] [--offsets N]`` (``--offsets`` thins the
batch matrix; its per-variant cost is what matters).
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import numpy as np

import riser_cli as riser
from riser_cli.case import LoadedCase

CASE = Path(__file__).resolve().parents[1] / "cases" / "drillship-1500m.yaml"


def in_process(loaded: LoadedCase, repeats: int = 3) -> tuple[float, int, dict]:
    """Fastest wall time of a run of the operability analysis [s], the grid points and its
    summary (``analyses.operability`` of summary.json)."""
    best = np.inf
    summary = {}
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = riser.run(loaded, only=["operability"])
        best = min(best, time.perf_counter() - t0)
        summary = result.summary["analyses"]["operability"]
    points = summary["offset_points"] * len(summary["current_speeds_m_s"])
    return best, points, summary


def batch_case(loaded: LoadedCase, offsets: int) -> tuple[LoadedCase, int]:
    """The same grid as a batch matrix (offset magnitude x direction x surface current)."""
    block = loaded.case.analyses.get("operability")
    depth = loaded.case.environment.water_depth
    half = (block.offset_points - 1) // 2
    magnitudes = np.linspace(0.0, block.max_offset * depth, half + 1)
    if offsets < magnitudes.size:
        magnitudes = magnitudes[:: max(1, magnitudes.size // offsets)][:offsets]
    speeds = list(block.current_speeds)
    case = riser.vary(
        loaded,
        {
            "analyses": {
                "static": {"element_length": 5.0},
                "frequency_domain": loaded.raw["analyses"]["frequency_domain"],
            },
            "batch": {
                "analyses": ["static", "frequency_domain"],
                "matrix": {
                    "vessel.offset": [float(m) for m in magnitudes],
                    "vessel.offset_heading": [0.0, 180.0],
                    "environment.current.profile.surface_speed": speeds,
                },
                "outputs": ["analyses.frequency_domain.max_*"],
            },
        },
    )
    return case, magnitudes.size * 2 * len(speeds)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--offsets", type=int, default=13, help="offset magnitudes in the matrix")
    args = parser.parse_args()
    loaded = riser.load_case(CASE)
    wall, points, summary = in_process(loaded)
    print(f"drill-ship riser operability envelope, {os.cpu_count()} cores")
    print(
        f"  in-process (analyses.operability): {points} grid points "
        f"({summary['offset_points']} offsets x {len(summary['current_speeds_m_s'])} currents, "
        f"{summary['elements']} elements, {summary['wave_components']} wave components): "
        f"{wall:.2f} s = {wall / points * 1e3:.1f} ms per point"
    )
    matrix, variants = batch_case(loaded, args.offsets)
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        table = riser.run_batch(matrix, workers=args.workers, out=Path(tmp) / "out")
        total = time.perf_counter() - t0
    batch = table.attrs["summary"]["analyses"]["batch"]
    loop_s = table.attrs["summary"]["wall_time_s"]["batch"]  # the batch loop (run + store)
    print(
        f"  batch engine (static + frequency_domain per variant, {batch['executor']} "
        f"x{batch['workers']}): {variants} variants in {total:.2f} s = "
        f"{total / variants * 1e3:.0f} ms per point (wall), "
        f"{loop_s * batch['workers'] / variants * 1e3:.0f} ms of core time per point"
    )
    print(
        f"  in-process is {total / variants / (wall / points):.0f} x faster per grid point; the "
        f"batch engine would take {total / variants * points:.0f} s for the {points} points"
    )
    print(f"  load average: {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
