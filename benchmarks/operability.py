"""Operability envelope of the drill-ship riser: in-process grid against the batch engine.

The envelope needs, at every offset x current point, the static state plus the frequency-domain
dynamics. ``analyses.operability`` solves it in one process with one frequency-domain solve per
current speed and superposed static states (riser_cli/solvers/operability.py). The alternative
is the batch engine: a load-case matrix over the vessel offset, its direction and the surface
current, each variant a full case run with ``static`` and ``frequency_domain`` on a process
pool. This script times both on the bundled drill-ship case (the grid of its ``operability``
block) and prints the per-point cost of each.

Run: ``python benchmarks/operability.py [--workers 2] [--offsets N]`` (``--offsets`` thins the
batch matrix; its per-variant cost is what matters).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from riser_cli.batch import RunOptions, run_batch  # noqa: E402
from riser_cli.case import load_case  # noqa: E402
from riser_cli.pipeline.run import run_analysis  # noqa: E402

CASE = ROOT / "cases" / "drillship-1500m.yaml"


def in_process(repeats: int = 3) -> tuple[float, int, dict]:
    """Fastest wall time of the operability analysis [s], the grid points and its summary."""
    case = load_case(CASE).case
    best = np.inf
    summary = {}
    for _ in range(repeats):
        t0 = time.perf_counter()
        output = run_analysis(case, "operability")
        best = min(best, time.perf_counter() - t0)
        summary = output.summary
    points = summary["offset_points"] * len(summary["current_speeds_m_s"])
    return best, points, summary


def batch_case(directory: Path, offsets: int) -> tuple[Path, int]:
    """The same grid as a batch matrix (offset magnitude x direction x surface current)."""
    case = yaml.safe_load(CASE.read_text())
    block = case["analyses"]["operability"]
    depth = case["environment"]["water_depth"]
    half = (block["offset_points"] - 1) // 2
    magnitudes = np.linspace(0.0, block["max_offset"] / 100.0 * depth, half + 1)
    if offsets < magnitudes.size:
        magnitudes = magnitudes[:: max(1, magnitudes.size // offsets)][:offsets]
    case["analyses"] = {
        "static": {"element_length": 5.0},
        "frequency_domain": case["analyses"]["frequency_domain"],
    }
    case["batch"] = {
        "analyses": ["static", "frequency_domain"],
        "matrix": {
            "vessel.offset": [float(m) for m in magnitudes],
            "vessel.offset_heading": [0.0, 180.0],
            "environment.current.profile.surface_speed": block["current_speeds"],
        },
        "outputs": ["analyses.frequency_domain.max_*"],
    }
    path = directory / "drillship-matrix.yaml"
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    return path, magnitudes.size * 2 * len(block["current_speeds"])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--offsets", type=int, default=13, help="offset magnitudes in the matrix")
    args = parser.parse_args()
    wall, points, summary = in_process()
    print(f"drill-ship riser operability envelope, {os.cpu_count()} cores")
    print(
        f"  in-process (analyses.operability): {points} grid points "
        f"({summary['offset_points']} offsets x {len(summary['current_speeds_m_s'])} currents, "
        f"{summary['elements']} elements, {summary['wave_components']} wave components): "
        f"{wall:.2f} s = {wall / points * 1e3:.1f} ms per point"
    )
    with tempfile.TemporaryDirectory() as tmp:
        path, variants = batch_case(Path(tmp), args.offsets)
        t0 = time.perf_counter()
        report = run_batch(
            path, RunOptions(out=Path(tmp) / "out", workers=args.workers, plots=False)
        )
        total = time.perf_counter() - t0
    print(
        f"  batch engine (static + frequency_domain per variant, {report.executor} "
        f"x{report.workers}): {variants} variants in {total:.2f} s = "
        f"{total / variants * 1e3:.0f} ms per point (wall), "
        f"{report.wall_time_s * report.workers / variants * 1e3:.0f} ms of core time per point"
    )
    print(
        f"  in-process is {total / variants / (wall / points):.0f} x faster per grid point; the "
        f"batch engine would take {total / variants * points:.0f} s for the {points} points"
    )
    print(f"  load average: {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
