"""Speed of the time-domain analysis on the 5000 m mining riser in a 3-hour JONSWAP sea (issue 6).

The case is ``cases/mining-riser-5000m.yaml`` as bundled (Wang, Zhou & Hu 2025: 244 x 20 mm
pipe hanging from the vessel with a 20 t buffer at the free bottom; JONSWAP Hs 6 m, Tp 10 s,
200 components, seed 1; power-law current 1 m/s at the surface) meshed with 2.5 m elements
(2000 elements, 4001 free DOFs per direction with beam elements). The target: 3 hours of that
sea with the implicit scheme at dt = 0.1 s (108 200 steps with the ramp) in under 60 s on one
core, with the default settings otherwise.

Also measured: the same sea with the vessel moving by RAOs (its heave makes the tension of the
hanging string vary, so the effective matrix is refactorised every step), the drag iterated to
``iteration_tolerance`` (``max_iterations: 10``) instead of the default predictor, the paper's
finite differences, and how the cost grows with the element count and the duration.

Run: ``python benchmarks/time_domain.py`` (``--quick``: 10 minutes of simulation only). Prints
wall and CPU times (the machine may be shared: the CPU time of the process is the steadier
figure), the real-time factor and the cost per step. BLAS threads are limited to one.
"""

from __future__ import annotations

import os

# one core: a threaded BLAS would otherwise wake its threads for long vectors
for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import argparse  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import riser_cli as riser  # noqa: E402
from riser_cli.solvers.time_domain import solve_time_domain  # noqa: E402

CASE = Path(__file__).resolve().parents[1] / "cases" / "mining-riser-5000m.yaml"
#: A generic mining-vessel RAO table (head seas), for the run with vessel motion.
RAOS = {
    "headings": [
        {
            "heading": 0,
            "periods": [4, 8, 12, 16, 20],
            "surge": {"amplitude": [0.05, 0.3, 0.7, 0.9, 1.0], "phase": [90, 90, 90, 90, 90]},
            "heave": {"amplitude": [0.02, 0.2, 0.6, 0.9, 1.0], "phase": [0, 0, 0, 0, 0]},
        }
    ]
}


def mining_case(vessel_motion: bool = False) -> riser.LoadedCase:
    """The bundled mining riser in its sea (optionally with the vessel's RAO motion)."""
    loaded = riser.load_case(CASE)
    if vessel_motion:
        motion = {"type": "rao", "hang_off": [0.0, 0.0, 5.0], "raos": RAOS}
        loaded = riser.vary(loaded, {"vessel": {"motion": motion}})
    return loaded


def run(
    loaded: riser.LoadedCase,
    duration: float | None,
    element_length: float = 2.5,
    spatial: str = "finite_element",
    **options,
):
    """One run with the default settings but for the mesh, dt = 0.1 s and ``options`` (case
    keys of ``analyses.time_domain``; ``duration`` None: the default, 3 hours in a random sea):
    (wall s, CPU s, result)."""
    block = {"element_length": element_length, "time_step": 0.1, "spatial": spatial, **options}
    if duration is not None:
        block["duration"] = duration
    # the case's own time_domain block replaced: the defaults but for these keys
    case = riser.vary(loaded, {"analyses.time_domain": block}).case
    settings = case.analyses.get("time_domain")
    wall, cpu = time.perf_counter(), time.process_time()
    result = solve_time_domain(case, settings)
    return time.perf_counter() - wall, time.process_time() - cpu, result


def line(label: str, wall: float, cpu: float, result) -> str:
    steps = result.integration.steps
    k = result.key_maxima()
    return (
        f"{label:<44} {result.line.mesh.n_elements:>5} el {result.duration:>7.0f} s  "
        f"wall {wall:7.2f} s  cpu {cpu:7.2f} s  real-time x{result.duration / wall:5.0f}  "
        f"{1e6 * cpu / steps:5.0f} us/step (cpu)  solves/step {result.integration.solves / steps:.2f}  "
        f"max bending {k['max_bending_stress'] / 1e6:.4f} MPa"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="600 s simulations only")
    args = parser.parse_args()
    case = mining_case()
    print(
        f"time-domain benchmark: mining riser, JONSWAP Hs 6 m Tp 10 s (200 components), implicit, "
        f"dt = 0.1 s, {os.cpu_count()} CPUs visible (numpy on one core)"
    )
    if args.quick:
        wall, cpu, result = run(case, 600.0)
        print(line("10 min, 2.5 m elements, defaults", wall, cpu, result))
        print(
            f"extrapolated to 3 h: {wall * 10820 / 600:.1f} s wall, {cpu * 10820 / 600:.1f} s CPU"
        )
        return
    wall, cpu, result = run(case, None)
    print(line("3 h (default duration), defaults: THE TARGET", wall, cpu, result))
    print(
        f"  -> {'UNDER' if wall < 60 else 'OVER'} the 60 s target (wall), "
        f"{'UNDER' if cpu < 60 else 'OVER'} (CPU)"
    )
    base = result.key_maxima()
    wall, cpu, result = run(mining_case(vessel_motion=True), None)
    print(line("3 h, vessel RAO motion (refactorising)", wall, cpu, result))
    wall, cpu, result = run(case, None, max_iterations=10)
    print(line("3 h, drag iterated (max_iterations 10)", wall, cpu, result))
    iterated = result.key_maxima()
    worst = max(abs(base[k] / iterated[k] - 1) for k in base if "arc" not in k and iterated[k])
    print(
        f"  default predictor against the iterated drag: largest change of a key maximum {worst:.1e}"
    )
    wall, cpu, result = run(case, None, spatial="finite_difference")
    print(line("3 h, finite differences", wall, cpu, result))
    print("cost against the element count (600 s):")
    for length in (10.0, 5.0, 2.5, 1.25):
        wall, cpu, result = run(case, 600.0, length)
        print(line(f"  element length {length} m", wall, cpu, result))
    print("cost against the duration (2.5 m elements):")
    for duration in (300.0, 1200.0, 3600.0):
        wall, cpu, result = run(case, duration)
        print(line(f"  duration {duration:.0f} s", wall, cpu, result))


if __name__ == "__main__":
    main()
