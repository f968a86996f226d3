"""Speed of the SCR's touch-down zone fatigue from the lumped-mass analysis.

Run ``python benchmarks/touchdown_fatigue.py [--cells 4] [--duration 600]``. The riser is the
bundled steel catenary riser (cases/scr-semi-1500m.yaml: 2150 m, a graded line of about 200
segments, 2.5 m around touch-down), its scatter diagram cut or repeated to ``--cells`` sea
states and each simulation ``--duration`` s long (``riser.vary``). It prints:

- the hang-off set-up (the case layer's elastic catenary for the 12 deg angle) and the
  lumped-mass statics;
- one dynamic simulation of the case's duration with the stress histories kept at every node;
- the whole lumped-mass analysis with its fatigue (one simulation per cell), and the cost per
  simulated second.

A design assessment (3-hour records in 20-50 cells) costs the per-second figure times the
simulated time; the cells are independent, so a batch (``riser batch``) spreads them over
workers.
"""

from __future__ import annotations

import argparse
import time
from dataclasses import replace
from pathlib import Path

import yaml

import riser_cli as riser
from riser_cli.model.analyses import LumpedMassSettings
from riser_cli.pipeline.run import run_analysis
from riser_cli.solvers.lumped_mass import solve_lumped_mass

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "cases" / "scr-semi-1500m.yaml"


def _timed(function):
    start = time.perf_counter()
    value = function()
    return value, time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cells", type=int, default=4, help="sea states of the scatter diagram")
    parser.add_argument("--duration", type=float, default=600.0, help="simulated time per cell [s]")
    args = parser.parse_args()

    loaded, t_load = _timed(lambda: riser.load_case(CASE))
    rows = yaml.safe_load(CASE.read_text())["fatigue"]["scatter_diagram"]
    rows = [rows[i % len(rows)] for i in range(args.cells)]
    total = sum(row[2] for row in rows)
    changes = {
        "analyses.lumped_mass.duration": args.duration,
        "fatigue.scatter_diagram": [[r[0], r[1], r[2] / total, *r[3:]] for r in rows],
    }
    case = riser.vary(loaded, changes).case
    settings = case.analyses.get("lumped_mass")
    assert isinstance(settings, LumpedMassSettings)
    print(f"case load and hang-off set-up (elastic catenary): {t_load:.2f} s")

    statics, t_static = _timed(lambda: solve_lumped_mass(case, replace(settings, duration=0.0)))
    print(
        f"lumped-mass statics: {t_static:.2f} s, {statics.line.arc_length.size - 1} segments, "
        f"{statics.static_iterations} Newton iterations"
    )
    one, t_one = _timed(lambda: solve_lumped_mass(case, settings, stress_histories=True))
    steps = round(settings.duration / settings.time_step)
    print(
        f"one simulation of {settings.duration:g} s (dt {settings.time_step:g} s, {steps} steps) "
        f"with stress histories at every node: {t_one:.2f} s, "
        f"{1e3 * t_one / settings.duration:.1f} ms per simulated second"
    )
    output, t_all = _timed(lambda: run_analysis(case, "lumped_mass", present=False))
    life = output.summary.get("min_fatigue_life_years")
    print(
        f"lumped-mass analysis with touch-down fatigue over {args.cells} cells: {t_all:.1f} s "
        f"(shortest life {life:.4g} years)"
    )


if __name__ == "__main__":
    main()
