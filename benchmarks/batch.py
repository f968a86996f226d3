"""Batch-engine overhead per variant, and what the 10,000-sample budget leaves per analysis.

The issue's target: Wang, Zhou & Hu's (2025) mining riser, 10,000 Latin-hypercube samples of
their Table 7 variables, done in under 2 minutes on this 2-core machine. That is
2 cores x 120 s / 10,000 = 24 ms of CPU per sample for *everything*: building and validating
the variant case, the analysis, the store, the statistics. This script runs the real engine on
the bundled mining case with the cheap ``properties`` analysis, measures each part, and prints
what is left of the 24 ms for the analysis each sample runs (the frequency-domain analysis,
once it exists).

Table 7 variables used: Hs ~ Weibull(3.5, 2) on [0.5, 15] m; Tp = 1.1 Hs + N(0, 1) clipped to
[4, 18] s; wave direction uniform on [0, 360) deg (cos/sin in the correlations); surface
current triangular on [0.1, 2] m/s with mode 0.5 m/s (the paper lost the mode: assumed here).
Wind is not a case key and is left out, as in their Table 11.

Run: ``python benchmarks/batch.py [--samples 10000] [--workers 2]``.
"""

from __future__ import annotations

import argparse
import os
import resource
import tempfile
import time
from pathlib import Path

import yaml

import riser_cli as riser
from riser_cli.batch.spec import plan_batch
from riser_cli.case.batch import load_batch_case, resolve_variant

ROOT = Path(__file__).resolve().parents[1]
BUDGET_S = 120.0
TARGET_SAMPLES = 10_000

TABLE7 = {
    "environment.waves.height": {
        "distribution": "weibull",
        "scale": 3.5,
        "shape": 2.0,
        "bounds": [0.5, 15],
        "label": "Hs",
    },
    "environment.waves.period": {
        "expression": "1.1 * Hs + normal(0, 1)",
        "bounds": [4, 18],
        "label": "Tp",
    },
    "environment.waves.heading": {
        "distribution": "uniform",
        "low": 0,
        "high": 360,
        "direction": True,
        "label": "direction",
    },
    "environment.current.profile.surface_speed": {
        "distribution": "triangular",
        "low": 0.1,
        "mode": 0.5,
        "high": 2.0,
        "label": "Vc",
    },
}


def case_file(directory: Path, samples: int, workers: int) -> Path:
    """The bundled mining case with the Monte Carlo block, validated, written as a case file."""
    monte_carlo = {
        "samples": samples,
        "seed": 1,
        "sampler": "lhs",
        "analysis": "properties",
        "workers": workers,
        "variables": TABLE7,
        "responses": [
            {"key": "top_effective_tension_kN", "limit": 7112, "name": "T_top"},
            {"key": "min_effective_tension_kN", "lower_limit": 0, "name": "T_min"},
        ],
    }
    case = riser.vary(
        riser.load_case(ROOT / "cases" / "mining-riser-5000m.yaml"),
        {"analyses.monte_carlo": monte_carlo},
    )
    path = directory / "mining-mc.yaml"
    path.write_text(yaml.safe_dump(case.raw, sort_keys=False))
    return path


def per_variant_parts(path: Path, n: int = 300) -> dict[str, float]:
    """Resolve and properties-analysis CPU times per variant, in this process [ms].

    The variants are built as the engine builds them (``resolve_variant``: the schema check of
    the template is reused), which is the cost this benchmark dissects."""
    source = load_batch_case(path)
    plan = plan_batch(source)
    template = source.template
    variants = plan.variants[:n]
    resolve_variant(template, variants[0].overrides(), 0, source.marks, source.filename)
    t0 = time.process_time()
    loaded = [
        resolve_variant(template, v.overrides(), v.index, source.marks, source.filename)
        for v in variants
    ]
    t1 = time.process_time()
    for item in loaded:
        riser.run(item, only=["properties"])
    t2 = time.process_time()
    return {"resolve_ms": (t1 - t0) / n * 1e3, "properties_ms": (t2 - t1) / n * 1e3}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--samples", type=int, default=TARGET_SAMPLES)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        directory = Path(tmp)
        path = case_file(directory, args.samples, args.workers)
        t0 = time.perf_counter()
        plan_batch(load_batch_case(path))
        plan_s = time.perf_counter() - t0
        parts = per_variant_parts(path)
        out = directory / "out"
        t0 = time.perf_counter()
        self0 = resource.getrusage(resource.RUSAGE_SELF)
        kids0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        table = riser.run_batch(path, workers=args.workers, out=out)
        total_s = time.perf_counter() - t0
        self1 = resource.getrusage(resource.RUSAGE_SELF)
        kids1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        main_cpu = (self1.ru_utime + self1.ru_stime) - (self0.ru_utime + self0.ru_stime)
        kids_cpu = (kids1.ru_utime + kids1.ru_stime) - (kids0.ru_utime + kids0.ru_stime)
        summary = table.attrs["summary"]
        batch = summary["analyses"]["batch"]
        cpu_in_workers = float(table["cpu_time_s"].fillna(0.0).sum())
        run_s = summary["wall_time_s"]["batch"]  # the batch loop (run + store)
        post_s = total_s - run_s
        n = batch["variants"]
        cores = min(args.workers, os.cpu_count() or 1)
        engine_ms = run_s * cores / n * 1e3  # core-time per sample spent in the batch loop
        variant_ms = cpu_in_workers / n * 1e3  # CPU per sample inside run_variant
        print(
            f"mining riser, {n} LHS samples (Wang et al. 2025 Table 7), properties analysis, "
            f"{batch['executor']} x{batch['workers']}, {os.cpu_count()} cores"
        )
        print(f"  plan (sample design + variants + hash): {plan_s:8.2f} s")
        print(
            f"  batch loop (run + store):              {run_s:8.2f} s  = {n / run_s:7.0f} samples/s"
        )
        print(f"  statistics + tables + summary (no plots): {post_s:5.2f} s (incl. plan again)")
        print(f"  total:                                 {total_s:8.2f} s")
        print("per sample:")
        print(f"  resolve (validate + build the variant case): {parts['resolve_ms']:6.2f} ms")
        print(f"  properties analysis:                         {parts['properties_ms']:6.2f} ms")
        print(f"  CPU inside run_variant (measured in workers): {variant_ms:6.2f} ms")
        print(f"  core-time per sample in the batch loop:      {engine_ms:6.2f} ms")
        per_sample_budget = BUDGET_S * cores / TARGET_SAMPLES * 1e3
        fixed_s = post_s * TARGET_SAMPLES / n + plan_s * TARGET_SAMPLES / n
        overhead_ms = engine_ms - parts["properties_ms"]
        left_ms = per_sample_budget - overhead_ms - fixed_s * cores / TARGET_SAMPLES * 1e3
        print(
            f"CPU time (load-independent): main process {main_cpu:.1f} s, worker processes "
            f"{kids_cpu:.1f} s (start-up included) = {(main_cpu + kids_cpu) / n * 1e3:.2f} ms "
            "per sample, post-processing included"
        )
        print(
            f"  load average during the run: {os.getloadavg()[0]:.1f} (other jobs slow the "
            "wall-clock figures)"
        )
        cpu_overhead_ms = (main_cpu + kids_cpu) / n * 1e3 - parts["properties_ms"]
        cpu_left_ms = per_sample_budget - cpu_overhead_ms
        print(
            f"budget: {TARGET_SAMPLES} samples in {BUDGET_S:.0f} s on {cores} cores = "
            f"{per_sample_budget:.1f} ms of core-time per sample"
        )
        print(
            f"  engine overhead per sample, CPU (all processes, less the analysis): "
            f"{cpu_overhead_ms:.2f} ms -> left for each analysis call: {cpu_left_ms:.1f} ms"
        )
        print(
            f"  engine overhead per sample, wall x cores (this run's load):      "
            f"{overhead_ms:.2f} ms -> left for each analysis call: {left_ms:.1f} ms"
        )


if __name__ == "__main__":
    main()
