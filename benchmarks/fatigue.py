"""Speed of the fatigue kernels: rainflow of long histories, damage at stations x points,
spectral damage of the frequency domain and the drill ship's fatigue over its scatter diagram.

Run: ``python benchmarks/fatigue.py``. Prints wall times (best of 3) on this machine. The drill
ship is the bundled case (``riser.load_case``); its fatigue over the scatter diagram is the
assessment step of the frequency-domain analysis (``run_analysis`` without the layout).
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

import riser_cli as riser
from riser_cli.checks.fatigue import (
    SeaStateSpectra,
    circumferential_stress,
    spectral_damage_rates,
    station_damage,
)
from riser_cli.checks.sn_curves import sn_curve
from riser_cli.numerics.rainflow import rainflow, rainflow_astm_reference
from riser_cli.pipeline.run import run_analysis
from riser_cli.solvers.frequency_domain import solve_frequency_domain

ROOT = Path(__file__).resolve().parents[1]


def best_of(function, repeat: int = 3) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def narrow_band(n: int, seed: int = 0) -> np.ndarray:
    """Gaussian process with a wave-like spectrum around 0.1 Hz, dt = 0.5 s."""
    f = np.fft.rfftfreq(n, 0.5)
    spectrum = np.exp(-0.5 * ((f - 0.1) / 0.02) ** 2)
    phase = np.random.default_rng(seed).uniform(0, 2 * np.pi, f.size)
    return np.fft.irfft(np.sqrt(spectrum) * np.exp(1j * phase), n)


def main() -> None:
    rng = np.random.default_rng(1)
    for label, history in (
        ("white noise", rng.standard_normal(1_000_000)),
        ("narrow band", narrow_band(1_000_000)),
    ):
        fast = best_of(lambda h=history: rainflow(h))
        slow = best_of(lambda h=history: rainflow_astm_reference(h), repeat=1)
        cycles = rainflow(history)[2].sum()
        print(
            f"rainflow, 10^6 points, {label}: {fast:.3f} s vectorised, {slow:.3f} s "
            f"point-by-point ASTM loop ({cycles:.0f} cycles)"
        )
    # a time-domain run: 100 stations x 8 points x 36 000 steps (1 h at 0.1 s)
    n_t, n_s = 36_000, 100
    moment = narrow_band(n_t)[:, None] * np.linspace(1.0, 2.0, n_s)[None, :] * 1e5
    tension = np.full((n_t, n_s), 2e6)
    stress = circumferential_stress(tension, 0.3 * moment, moment, 0.035, 1.17e-3, 0.5334, 8)
    curve = sn_curve("F1", "seawater_cp")
    elapsed = best_of(lambda: station_damage(stress, 3600.0, curve, scf=1.2, thickness=0.022))
    print(f"station damage, {n_s} stations x 8 points x {n_t} steps: {elapsed:.3f} s")
    spectral()


def spectral() -> None:
    """Spectral damage per station and point, and the drill ship's fatigue end to end."""
    n_s, k = 1000, 200
    rng = np.random.default_rng(2)
    state = SeaStateSpectra(
        4.0,
        10.0,
        1.0,
        np.linspace(0.05, 0.5, k),
        rng.standard_normal((n_s, k)) * 1e3 + 0j,
        (rng.standard_normal((n_s, k, 2)) + 1j * rng.standard_normal((n_s, k, 2))) * 1e4,
    )
    curve = sn_curve("E", "seawater_cp")
    a = np.full(n_s, 0.0357)
    inertia = np.full(n_s, 1.17e-3)
    d = np.full(n_s, 0.5334)
    elapsed = best_of(lambda: spectral_damage_rates(state, curve, a, inertia, d, 0.022, 1.2, 8))
    print(
        f"spectral damage (narrow band and Dirlik), {n_s} stations x 8 points x {k} "
        f"components: {elapsed:.3f} s"
    )
    case = riser.load_case(ROOT / "cases" / "drillship-1500m.yaml").case
    settings = case.analyses.get("frequency_domain")
    one = best_of(lambda: solve_frequency_domain(case, settings))
    # solve + assess: the fatigue sea states run in the assessment; no tables or figures
    full = best_of(lambda: run_analysis(case, "frequency_domain", settings, present=False))
    cells = len(case.fatigue.scatter_diagram)
    print(
        f"drill ship frequency domain: {one:.3f} s one sea state; with fatigue over {cells} sea "
        f"states {full:.3f} s ({(full - one) / cells:.3f} s per sea state, "
        f"{settings.mesh.element_length:g} m elements)"
    )


if __name__ == "__main__":
    main()
