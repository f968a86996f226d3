"""Monte Carlo risk analysis of the 5000 m mining riser: wall time, per-sample cost, statistics.

The issue's target: Wang, Zhou & Hu's (2025) mining riser with their Table 7 distributions and
10,000 Latin-hypercube samples of the frequency-domain analysis in under 2 minutes on this
2-core machine, and the Spearman ranking of Hs and Tp above current and direction of their
Table 11. This script runs the bundled ``cases/mining-riser-5000m-risk.yaml`` with the sample
count asked for (``riser.vary``) through the real engine (``riser.run_batch``: process pool,
SQLite store, statistics, tables; plots optional) and prints:

- the wall time of each part (sample design, batch loop, statistics and files) and in total;
- the CPU time per sample, all processes together (load-independent), and that of one
  frequency-domain call measured in this process (resolve the variant case + run it);
- the failure probabilities and reliability indices, and the Spearman rank correlations next
  to Wang et al.'s Table 11.

``--convergence`` instead compares the case's per-sample frequency-domain settings with finer
ones over samples of the design (the check that justifies them, docs/monte-carlo.md).

Run: ``python benchmarks/monte_carlo_mining.py [--samples 10000] [--workers 2] [--plots]``
or ``python benchmarks/monte_carlo_mining.py --convergence [--points 24]``.
The machine may be shared: the load average is printed with the figures.
"""

from __future__ import annotations

import argparse
import os
import resource
import time
from pathlib import Path

import numpy as np

import riser_cli as riser
from riser_cli.batch.spec import plan_batch
from riser_cli.case import LoadedCase
from riser_cli.case.batch import BatchSource, resolve_variant
from riser_cli.pipeline import run_loaded
from riser_cli.pipeline.run import run_analysis

CASE = Path(__file__).resolve().parents[1] / "cases" / "mining-riser-5000m-risk.yaml"
BUDGET_S = 120.0
#: Wang, Zhou & Hu (2025) Table 11 (|Spearman rho|) and Table 10 (Pf, beta).
TABLE11 = {
    "effective_tension": {"Hs": 0.785, "Tp": 0.770, "cos(X)": 0.074, "sin(X)": 0.008, "Vc": 0.013},
    "bending_moment": {"Hs": 0.772, "Tp": 0.759, "cos(X)": 0.202, "sin(X)": 0.005, "Vc": 0.111},
    "von_mises_stress": {"Hs": 0.785, "Tp": 0.770, "cos(X)": 0.073, "sin(X)": 0.008, "Vc": 0.010},
}
TABLE10 = {"effective_tension": 0.0215, "bending_moment": 0.0001, "von_mises_stress": 0.0219}
RESPONSE_KEYS = (
    "max_effective_tension_kN",
    "max_bending_moment_kNm",
    "max_von_mises_stress_MPa",
    "max_top_angle_deg",
)


def risk_case(samples: int, workers: int) -> LoadedCase:
    """The bundled risk case with another sample count (its RAO file is found next to it)."""
    return riser.vary(
        riser.load_case(CASE),
        {"analyses.monte_carlo.samples": samples, "analyses.monte_carlo.workers": workers},
    )


def batch_source(loaded: LoadedCase) -> BatchSource:
    """The case as the batch engine plans it (what ``riser.run_batch`` hands the engine)."""
    assert loaded.marks is not None  # loaded from a file
    return BatchSource(loaded=loaded, raw=loaded.raw, marks=loaded.marks, filename=loaded.source)


def per_sample_cost(loaded: LoadedCase, n: int = 200) -> dict[str, float]:
    """CPU per sample in this process [ms]: resolving the variant case, running the analysis
    as a batch worker does (assessed, the summary laid out, no tables or figures)."""
    source = batch_source(loaded)
    plan = plan_batch(source)
    variants = plan.variants[:n]

    def resolve(v):
        return resolve_variant(
            source.template, v.overrides(), v.index, source.marks, source.filename
        )

    for v in variants[:5]:  # warm the caches (mesh, beam matrices, RAO file)
        run_loaded(resolve(v), ["frequency_domain"], summary_only=True)
    resolve_s = run_s = 0.0
    for v in variants:
        t0 = time.process_time()
        variant = resolve(v)
        t1 = time.process_time()
        run_loaded(variant, ["frequency_domain"], summary_only=True)
        t2 = time.process_time()
        resolve_s += t1 - t0
        run_s += t2 - t1
    return {"resolve_ms": resolve_s / len(variants) * 1e3, "run_ms": run_s / len(variants) * 1e3}


def statistics_report(mc: dict) -> None:
    """Pf, beta and Spearman rho of the batch (``analyses.monte_carlo`` of its summary) next
    to Wang et al.'s Tables 10 and 11."""
    print(f"{mc['completed']} of {mc['samples']} samples completed, {mc['failed']} failed")
    print("failure probabilities (API RP 2RD limits, Wang et al. Table 9):")
    for name, r in mc["responses"].items():
        if r["limit"] is None:
            continue
        lo, hi = r["failure_probability_ci"]
        beta = r["reliability_index"]
        paper = TABLE10.get(name)
        print(
            f"  {name:18s} limit {r['limit']:9.2f}: Pf {r['failure_probability']:.4%} "
            f"[{lo:.4%}, {hi:.4%}] ({r['failures']} samples), beta "
            f"{'inf' if beta is None else f'{beta:.3f}'}"
            + (f"   Wang et al.: {paper:.2%}" if paper is not None else "")
        )
    print("Spearman rank correlations (riser | Wang et al. Table 11, |rho|):")
    for name, r in mc["responses"].items():
        rho = r["spearman"]
        order = sorted(rho, key=lambda k: -abs(rho[k]))
        text = "  ".join(f"{k} {rho[k]:+.3f}" for k in order)
        print(f"  {name:18s} {text}")
        print(f"  {'':18s} ranking: {' > '.join(order)}")
        if name in TABLE11:
            paper = TABLE11[name]
            ranked = sorted(paper, key=lambda k: -paper[k])
            print(f"  {'':18s} Wang et al.: {' > '.join(f'{k} {paper[k]:.3f}' for k in ranked)}")
        p = r["spearman_p_value"]
        print(f"  {'':18s} p-values: " + "  ".join(f"{k} {p[k]:.2g}" for k in order))


def run(args) -> None:
    loaded = risk_case(args.samples, args.workers)
    parts = per_sample_cost(loaded)
    load0 = os.getloadavg()[0]
    self0 = resource.getrusage(resource.RUSAGE_SELF)
    kids0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    plan_batch(batch_source(loaded))
    plan_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    table = riser.run_batch(loaded, workers=args.workers, plots=args.plots)
    total_s = time.perf_counter() - t0 + plan_s
    self1 = resource.getrusage(resource.RUSAGE_SELF)
    kids1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    main_cpu = (self1.ru_utime + self1.ru_stime) - (self0.ru_utime + self0.ru_stime)
    kids_cpu = (kids1.ru_utime + kids1.ru_stime) - (kids0.ru_utime + kids0.ru_stime)
    summary = table.attrs["summary"]
    batch = summary["analyses"]["batch"]
    loop_s = summary["wall_time_s"]["batch"]  # the batch loop (run + store)
    n = batch["variants"]
    print(
        f"mining riser, {n} LHS samples (Wang et al. 2025 Table 7) of the frequency-domain "
        f"analysis, {batch['executor']} x{batch['workers']}, {os.cpu_count()} cores, plots "
        f"{'on' if args.plots else 'off'}"
    )
    print(f"  sample design + variants + hash:  {plan_s:7.2f} s")
    print(f"  batch loop (run + store):         {loop_s:7.2f} s = {n / loop_s:6.0f} samples/s")
    print(f"  statistics, tables, summary:      {total_s - plan_s - loop_s:7.2f} s")
    print(
        f"  total wall time:                  {total_s:7.2f} s "
        f"({'within' if total_s < BUDGET_S else 'OVER'} the {BUDGET_S:.0f} s budget)"
    )
    print(
        f"  CPU, all processes: {main_cpu + kids_cpu:.1f} s = "
        f"{(main_cpu + kids_cpu) / n * 1e3:.2f} ms per sample (main {main_cpu:.1f} s, "
        f"workers {kids_cpu:.1f} s)"
    )
    print(
        f"  per sample in one process: resolve {parts['resolve_ms']:.2f} ms + frequency-"
        f"domain analysis {parts['run_ms']:.2f} ms"
    )
    print(
        f"  load average before / after: {load0:.1f} / {os.getloadavg()[0]:.1f} "
        "(other jobs on the machine slow the wall-clock figures)"
    )
    statistics_report(table.attrs["monte_carlo"])


def convergence(args) -> None:
    """The case's per-sample settings against finer meshes and more components."""
    source = batch_source(riser.load_case(CASE))
    plan = plan_batch(source)
    index = np.linspace(0, len(plan.variants) - 1, args.points).astype(int)
    samples = [
        resolve_variant(
            source.template, plan.variants[i].overrides(), int(i), source.marks, source.filename
        )
        for i in index
    ]

    def graded(top: float, bottom: float) -> dict:
        """An ``analyses.frequency_domain`` block: 200 m elements graded to ``top`` [m] at the
        top 10 m and to ``bottom`` [m] above the buffer."""
        return {
            "methods": ["fe"],
            "element_length": 200.0,
            "refine": [
                {"from": 0.0, "to": 10.0, "element_length": top},
                {"from": 4990.0, "to": 5000.0, "element_length": bottom},
            ],
            "growth": 1.5,
            "tolerance": 1e-3,
        }

    # changes of the case's ``analyses.frequency_domain`` block, and the wave components
    uniform = {"methods": ["fe"], "element_length": 2.5, "tolerance": 1e-3}
    variants = {
        "case settings": ({}, None),
        "case mesh, 200 components": ({}, 200),
        "case settings, tolerance 1e-5": ({"analyses.frequency_domain.tolerance": 1e-5}, None),
        "uniform 2.5 m, 200 components": ({"analyses.frequency_domain": uniform}, 200),
        "graded 0.3125 m, 200 components": (
            {"analyses.frequency_domain": graded(0.3125, 0.625)},
            200,
        ),
        "graded 0.156 m, 200 components (reference)": (
            {"analyses.frequency_domain": graded(0.15625, 0.3125)},
            200,
        ),
    }
    # the cases with 200 wave components, built before the clock runs
    cases = {None: [s.case for s in samples]}
    cases[200] = [riser.vary(s, {"environment.waves.components": 200}).case for s in samples]
    results = {}
    for label, (block, components) in variants.items():
        settings = riser.vary(samples[0], block).case.analyses.get("frequency_domain")
        rows = []
        t0 = time.process_time()
        for case in cases[components]:
            summary = run_analysis(case, "frequency_domain", settings, present=False).summary
            rows.append([summary[k] for k in RESPONSE_KEYS])
        results[label] = (np.array(rows), (time.process_time() - t0) / len(samples))
    ref = results["graded 0.156 m, 200 components (reference)"][0]
    print(f"{args.points} samples of the design; relative differences from the reference")
    print(f"{'settings':44s} {'CPU/sample':>10s}  " + "  ".join(f"{k:>26s}" for k in RESPONSE_KEYS))
    for label, (values, cpu) in results.items():
        d = (values - ref) / np.abs(ref)
        cells = "  ".join(
            f"max {np.max(np.abs(d[:, j])):7.3%} mean {np.mean(d[:, j]):+7.3%}"
            for j in range(len(RESPONSE_KEYS))
        )
        print(f"{label:44s} {cpu * 1e3:8.1f} ms  {cells}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--samples", type=int, default=10_000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--plots", action="store_true", help="also render the PNG figures")
    parser.add_argument("--convergence", action="store_true")
    parser.add_argument("--points", type=int, default=24, help="--convergence: samples")
    args = parser.parse_args()
    if args.convergence:
        convergence(args)
    else:
        run(args)


if __name__ == "__main__":
    main()
