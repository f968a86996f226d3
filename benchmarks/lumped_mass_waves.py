"""Speed of the lumped-mass analysis with waves, vessel RAOs and wave records.

The API 2J riser (100 segments, 600 s at 0.1 s, generalized-alpha) under:

1. the case's harmonic surge alone (no waves: the baseline cost of a step);
2. the case as bundled: harmonic surge and the regular 20 ft, 9 s wave;
3. the RAO example (docs/examples/rao-example.yaml): JONSWAP, 100 components, RAO vessel;
4. the same with 400 components;
5. the wave-record example (docs/examples/wave-record-example.yaml): a 300 s record at
   0.25 s, 600 Fourier components.

For each: the wall time of the run, per time step, and the part spent evaluating the fluid
kinematics (current plus waves at the nodes above the cut-off depth, once per step), and the
frequency-domain analysis (fe, 200 elements) of the same case where it applies. Last, the cost
of :class:`riser_cli.numerics.waves.AiryField` per node and component. Run:

    python benchmarks/lumped_mass_waves.py
"""

from __future__ import annotations

import copy
import time
from pathlib import Path

import numpy as np

import riser_cli as riser
from riser_cli.numerics.waves import AiryField, wave_number
from riser_cli.physics.lumped_line import (
    build_lumped_line,
    sea_components,
    smooth_ramp,
    wave_kinematics,
)
from riser_cli.solvers.frequency_domain import FrequencyDomainError, solve_frequency_domain
from riser_cli.solvers.lumped_mass import solve_lumped_mass

ROOT = Path(__file__).resolve().parents[1]
#: ``analyses.lumped_mass`` of every run (the defaults otherwise, whatever the case says)
LUMPED_MASS = {"segments": 100, "duration": 600.0, "time_step": 0.1, "ramp_duration": 20.0}
#: ``analyses.frequency_domain`` of the comparison
FREQUENCY_DOMAIN = {"methods": ["fe"], "elements": 200}


class Timed:
    """Wraps the solver's fluid kinematics and adds up the time spent in them."""

    def __init__(self, inner):
        self.inner = inner
        self.seconds = 0.0
        self.calls = 0

    def evaluate(self, x, t):
        start = time.perf_counter()
        out = self.inner.evaluate(x, t)
        self.seconds += time.perf_counter() - start
        self.calls += 1
        return out

    def __call__(self, x, t):
        u, a, _ = self.evaluate(x, t)
        return u, a


def _cases():
    api2j = riser.load_case(ROOT / "cases" / "api2j-500-20-1.yaml")
    # no waves: the key removed from the case as written, loaded (and validated) again
    doc = copy.deepcopy(api2j.raw)
    del doc["environment"]["waves"]
    doc["analyses"] = {}
    surge = riser.load_case(doc, name=api2j.source)
    rao = riser.load_case(ROOT / "docs" / "examples" / "rao-example.yaml")
    rao400 = riser.vary(rao, {"environment.waves.components": 400})
    record = riser.load_case(ROOT / "docs" / "examples" / "wave-record-example.yaml")
    return [
        ("API 2J, harmonic surge, no waves", surge),
        ("API 2J as bundled (surge + regular wave)", api2j),
        ("RAO example, JONSWAP 100 components", rao),
        ("RAO example, JONSWAP 400 components", rao400),
        ("wave-record example (600 components)", record),
    ]


def _run(loaded):
    case = riser.vary(loaded, {"analyses.lumped_mass": LUMPED_MASS}).case
    settings = case.analyses.get("lumped_mass")
    line = build_lumped_line(case, settings.mesh)
    kin = Timed(wave_kinematics(case, line, settings, settings.ramp_duration, sea_components(case)))
    start = time.perf_counter()
    result = solve_lumped_mass(case, settings, kinematics=kin)
    wall = time.perf_counter() - start
    n_comp = 0 if kin.inner.field is None else kin.inner.field.n_components
    above = int(np.sum(result.static.position[:, 2] > kin.inner.cutoff))
    return wall, result.dynamic.steps, kin.seconds, n_comp, above


def _frequency_domain(loaded):
    case = riser.vary(loaded, {"analyses.frequency_domain": FREQUENCY_DOMAIN}).case
    settings = case.analyses.get("frequency_domain")
    start = time.perf_counter()
    try:
        solve_frequency_domain(case, settings)
    except FrequencyDomainError:
        return None
    return time.perf_counter() - start


def main() -> None:
    print(
        f"lumped mass: {LUMPED_MASS['segments']} segments, {LUMPED_MASS['duration']:g} s at "
        f"{LUMPED_MASS['time_step']:g} s"
    )
    print(
        f"{'case':44s} {'comps':>5s} {'nodes':>5s} {'wall s':>7s} {'ms/step':>8s} "
        f"{'kin ms/step':>11s} {'kin %':>6s} {'FD s':>6s}"
    )
    for label, case in _cases():
        wall, steps, kin, n_comp, above = _run(case)
        fd = _frequency_domain(case)
        fd_text = "-" if fd is None else f"{fd:.2f}"
        print(
            f"{label:44s} {n_comp:5d} {above:5d} {wall:7.2f} {1e3 * wall / steps:8.3f} "
            f"{1e3 * kin / steps:11.3f} {100 * kin / wall:6.1f} {fd_text:>6s}"
        )
    print()
    print("AiryField.evaluate (Wheeler stretching, 158 m depth), per node and component:")
    rng = np.random.default_rng(1)
    for m, n in ((1, 100), (100, 100), (400, 100), (2000, 60)):
        w = np.linspace(0.3, 2.5, m)
        field = AiryField(
            np.full(m, 0.02), w, wave_number(w, 158.5), rng.uniform(0, 6.3, m), 0.0, 158.5
        )
        x = np.column_stack([np.full(n, 4.0), np.zeros(n), np.linspace(-158.5, 0.0, n)])
        field.evaluate(x, 0.0)
        reps = 200 if m * n < 50_000 else 20
        start = time.perf_counter()
        for i in range(reps):
            field.evaluate(x, 0.1 * i)
        each = (time.perf_counter() - start) / reps
        print(
            f"  {m:5d} components x {n:3d} nodes: {1e3 * each:7.3f} ms, "
            f"{1e9 * each / (m * n):6.1f} ns per pair"
        )
    r, _, _ = smooth_ramp(0.0, 1.0)
    assert r == 0.0


if __name__ == "__main__":
    main()
