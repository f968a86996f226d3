"""Several seeds of the time domain: serial and parallel wall time, and the statistics (issue 18).

The bundled mining riser (``cases/mining-riser-5000m.yaml``, JONSWAP Hs 6 m, Tp 10 s) with a
coarser mesh (10 m elements, 500 in all) and short records (``--duration``, default 600 s) is run with
``seeds`` (default 4) on one worker and on ``--workers`` (default: every core); the script
prints the wall time of each, checks that the extreme statistics are identical, and prints the
Gumbel and Weibull storm values of the maximum bending stress and top tension.

The first seed is the analysis' own run, in the main process; the pool runs the others, so the
wall time is about one seed plus ceil((n - 1) / workers) seeds plus the start of the spawned
interpreters (about 2 s each, importing numpy and scipy). Measured on a shared 2-core machine
(six other sessions running): 5 seeds of 300 s, 12.3 s on one worker and 19.2 s on two (the
pool's start and the shared cores outweigh 3 s seeds), the statistics identical; the pool pays
off for records of minutes (a 3-hour storm per seed).

Run: ``python benchmarks/time_domain_seeds.py [--seeds 4] [--duration 600] [--workers 2]``.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import riser_cli as riser

CASE = Path(__file__).resolve().parents[1] / "cases" / "mining-riser-5000m.yaml"


def _run(base, seeds: int, duration: float, workers: int) -> tuple[float, dict]:
    case = riser.vary(
        base,
        {
            "analyses.time_domain.element_length": 10.0,
            "analyses.time_domain.duration": duration,
            "analyses.time_domain.seeds": seeds,
            "analyses.time_domain.workers": workers,
        },
    )
    start = time.perf_counter()
    result = riser.run(case, only=["time_domain"])
    return time.perf_counter() - start, result.summary["analyses"]["time_domain"]["extremes"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seeds", type=int, default=4)
    parser.add_argument("--duration", type=float, default=600.0)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()
    base = riser.load_case(CASE)
    serial, one = _run(base, args.seeds, args.duration, 1)
    parallel, many = _run(base, args.seeds, args.duration, args.workers)
    print(f"{args.seeds} seeds of {args.duration:g} s, 10 m elements")
    print(f"  1 worker:   {serial:7.1f} s wall")
    print(f"  {args.workers} workers: {parallel:7.1f} s wall (spawned interpreters included)")
    print(f"  identical statistics: {one == many}")
    for name, unit in (("max_bending_stress", "MPa"), ("max_effective_tension", "kN")):
        r = one[name]
        print(
            f"  {name} at s = {r['arc_length_m']:.0f} m: seeds mean {r[f'mean_{unit}']:.4g}, "
            f"std {r[f'std_{unit}']:.3g}, storm MPM {r[f'mpm_{unit}']:.4g}, P90 "
            f"{r[f'p90_{unit}']:.4g}, Weibull MPM {r[f'weibull_mpm_{unit}']} {unit}"
        )


if __name__ == "__main__":
    main()
