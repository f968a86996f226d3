"""riser's lumped-mass solver and MoorDyn on the bundled catenary mooring line in a regular wave.

The line of cases/catenary-mooring.yaml (76 mm studless chain, 1100 m in 300 m of water,
fairlead 20 m below MWL, 110 segments), its fairlead held fixed (no vessel motion, so that the
response is the waves' alone), in a regular Airy wave travelling from the anchor toward the
fairlead (+x). Each code computes its own wave kinematics:

- riser: :class:`riser_cli.numerics.waves.AiryField` with Wheeler stretching (the default);
- MoorDyn: ``WaveKin 7`` (the wave components of a ``wave_frequencies.txt`` summed at the nodes
  on every outer step, with Wheeler stretching), a different implementation written in another
  phase convention, ``eta = sum |A| sin(w t - k x + arg A)``; the case's
  ``eta = a cos(w t + eps - k x)`` is the component ``A = a exp(i (eps + pi / 2))``.

The other conversions are those of benchmarks/lumped_mass_vs_moordyn.py. Both start the wave
at once at t = 0 (riser: ``ramp_duration: 0``) from the static equilibrium in still water, so
that no ramp shape has to be matched between the codes; the first periods are a transient
that the drag damps out, and the compared window is the last four periods.

First the kinematics themselves: MoorDyn's (``moordyn.GetWavesKin``) against riser's at
points along the line's upper part and at several times. Then the dynamics, compared over the
window: the top segment tension (mean, first-harmonic amplitude, range = max - min) and the
curvature at the nodes, ``angle between the adjacent segments / l0`` from each code's node
positions (the chain has no bending stiffness: this is the line's geometry), its range at every
node, the largest range along the line, the range at the static touch-down node (the first
node from the top pressed into the sea bed) and at the inner node next to the fairlead.

``--old-sign`` also runs riser with the vertical wave velocity and acceleration negated (the
sign error of earlier versions, by a wrapper of its kinematics), to show what the comparison
detects. Run:

    python benchmarks/lumped_mass_waves_vs_moordyn.py [--height 8] [--period 10] [--old-sign]
"""

from __future__ import annotations

import argparse
import contextlib
import copy
import importlib.util
import math
import os
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

import riser_cli as riser
from riser_cli.physics.lumped_line import build_lumped_line, sea_components, wave_kinematics
from riser_cli.solvers.lumped_mass import solve_lumped_mass

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "cases" / "catenary-mooring.yaml"
SAMPLE = 0.1  # riser's output interval [s]
OUTER = 0.02  # MoorDyn's outer step: its wave kinematics are summed at the nodes once per step
PERIODS = 4  # periods of the compared window


def _base():
    """benchmarks/lumped_mass_vs_moordyn.py, loaded from its file (this script runs as
    ``python benchmarks/<name>.py``, and the tests load it from its file too)."""
    spec = importlib.util.spec_from_file_location(
        "lumped_mass_vs_moordyn", ROOT / "benchmarks" / "lumped_mass_vs_moordyn.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


BASE = _base()


def load(height: float = 8.0, period: float = 10.0, duration: float = 120.0):
    """The catenary case with a fixed fairlead, in a regular wave (no ramp); its settings."""
    bundled = riser.load_case(CASE)
    # fairlead held fixed: the vessel block removed from the case as written, loaded again
    doc = copy.deepcopy(bundled.raw)
    doc.pop("vessel", None)
    fixed = riser.load_case(doc, name=bundled.source)
    waves = {"type": "regular", "height": height, "period": period, "heading": 0.0}
    lumped_mass = {"segments": 110, "duration": duration, "time_step": 0.1, "ramp_duration": 0.0}
    case = riser.vary(
        fixed, {"environment.waves": waves, "analyses": {"lumped_mass": lumped_mass}}
    ).case
    return case, case.analyses.get("lumped_mass")


class OldSign:
    """riser's fluid kinematics with the vertical components negated (the earlier sign error)."""

    def __init__(self, inner):
        self.inner = inner
        self.field = inner.field
        self.cutoff = inner.cutoff

    def evaluate(self, x, t):
        u, a, eta = self.inner.evaluate(x, t)
        u, a = u.copy(), a.copy()
        u[:, 2] *= -1.0  # no current here: the vertical velocity is the waves' alone
        a[:, 2] *= -1.0
        return u, a, eta

    def __call__(self, x, t):
        u, a, _ = self.evaluate(x, t)
        return u, a


def curvature(position: np.ndarray, l0: float) -> np.ndarray:
    """Discrete curvature at the inner nodes [1/m]: the angle between the adjacent segments
    over the unstretched segment length; ``position`` (..., n_nodes, 3)."""
    d = np.diff(position, axis=-2)
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    c = np.clip(np.sum(d[..., 1:, :] * d[..., :-1, :], axis=-1), -1.0, 1.0)
    return np.arccos(c) / l0


def run_riser(case, settings, old_sign: bool = False) -> dict:
    """riser's run: top segment tension and the node positions (top first), every SAMPLE."""
    line = build_lumped_line(case, settings.mesh)
    s = replace(settings, output_interval=SAMPLE, history_arc_lengths=tuple(line.arc_length))
    kin = wave_kinematics(case, line, s, 0.0, sea_components(case))
    cpu = time.process_time()
    result = solve_lumped_mass(case, s, kinematics=OldSign(kin) if old_sign else None)
    cpu = time.process_time() - cpu
    hist = result.history
    order = np.argsort(line.arc_length[hist.nodes])
    return {
        "time": hist.time,
        "tension": hist.effective_tension[:, 0],
        "position": hist.position[:, order, :],
        "static_position": result.static.position,
        "cpu": cpu,
    }


@contextlib.contextmanager
def _cwd(path):
    old = os.getcwd()
    os.chdir(path)
    try:
        yield
    finally:
        os.chdir(old)


def _frequencies_file(case) -> str:
    """MoorDyn's wave_frequencies.txt: omega [rad/s], Re A, Im A [m], direction [rad].

    MoorDyn asks for at least two components; two of zero amplitude at 0 and w/2 make an
    evenly spaced set (0, w/2, w) that no interpolation of its can alter."""
    comps = sea_components(case)  # the same component riser uses (a regular wave: one)
    (w,), (a,), (eps,), (beta,) = comps.omega, comps.amplitude, comps.phase, comps.heading
    arg = eps + 0.5 * math.pi  # cos(theta) = sin(theta + pi / 2)
    rows = [(0.0, 0.0, 0.0), (0.5 * w, 0.0, 0.0), (w, a * math.cos(arg), a * math.sin(arg))]
    return "".join(f"{om:.15g} {re:.15g} {im:.15g} {beta:.15g}\n" for om, re, im in rows)


def _moordyn_text(case, settings, dt_m: float) -> str:
    text = BASE.moordyn_input(case, settings, dt_m)
    return text.replace("0       writeLog", "7       WaveKin\n0       writeLog")


def moordyn_kinematics(case, settings, points: np.ndarray, times) -> tuple[np.ndarray, ...]:
    """MoorDyn's own wave velocity, acceleration and elevation at points and times."""
    import moordyn

    top = list(case.riser.top.position)
    with tempfile.TemporaryDirectory() as tmp, _cwd(tmp):
        Path("lines.txt").write_text(
            _moordyn_text(case, settings, 2e-3).replace("300     TmaxIC", "1     TmaxIC")
        )
        Path("wave_frequencies.txt").write_text(_frequencies_file(case))
        system = moordyn.Create("lines.txt")
        moordyn.SetVerbosity(system, moordyn.LEVEL_ERR)
        moordyn.Init(system, top, [0.0, 0.0, 0.0])
        waves = moordyn.GetWaves(system)
        vel, acc, eta = [], [], []
        t = 0.0
        for t_next in times:
            if t_next > t:
                moordyn.Step(system, top, [0.0, 0.0, 0.0], t, t_next - t)
                t = t_next
            out = [moordyn.GetWavesKin(waves, *p) for p in points]
            vel.append([o[0] for o in out])
            acc.append([o[1] for o in out])
            eta.append([o[2] for o in out])
        moordyn.Close(system)
    return np.array(vel), np.array(acc), np.array(eta)


def run_moordyn(case, settings, dt_m: float = 2e-3) -> dict:
    """MoorDyn's run in the same wave (its own kinematics), fairlead fixed."""
    import moordyn

    sec = case.riser.sections[0]
    ea, ba = sec.axial_stiffness, sec.axial_damping
    segments = settings.mesh.elements
    l0 = sec.length / segments
    top = list(case.riser.top.position)
    every = int(round(SAMPLE / OUTER))
    with tempfile.TemporaryDirectory() as tmp, _cwd(tmp):
        Path("lines.txt").write_text(_moordyn_text(case, settings, dt_m))
        Path("wave_frequencies.txt").write_text(_frequencies_file(case))
        cpu = time.process_time()
        system = moordyn.Create("lines.txt")
        moordyn.SetVerbosity(system, moordyn.LEVEL_ERR)
        moordyn.Init(system, top, [0.0, 0.0, 0.0])
        line = moordyn.GetLine(system, 1)

        def sample():
            r = np.array([moordyn.GetLineNodePos(line, i) for i in range(segments + 1)])
            v1 = np.array(moordyn.GetLineNodeVel(line, segments))
            v0 = np.array(moordyn.GetLineNodeVel(line, segments - 1))
            d = r[-1] - r[-2]
            length = float(np.linalg.norm(d))
            rate = float(np.dot(d / length, v1 - v0)) / l0
            strain = length / l0 - 1.0
            return (ea * strain + ba * rate if strain > 0 else 0.0), r[::-1]  # top first

        tension, position = [], []
        t0, r0 = sample()
        tension.append(t0)
        position.append(r0)
        n = int(round(settings.duration / OUTER))
        t = 0.0
        for k in range(1, n + 1):
            t_next = k * OUTER
            moordyn.Step(system, top, [0.0, 0.0, 0.0], t, t_next - t)
            t = t_next
            if k % every == 0:
                tk, rk = sample()
                tension.append(tk)
                position.append(rk)
        cpu = time.process_time() - cpu
        moordyn.Close(system)
    return {
        "time": np.arange(len(tension)) * SAMPLE,
        "tension": np.array(tension),
        "position": np.array(position),
        "static_position": position[0],
        "cpu": cpu,
    }


def figures(out: dict, case, settings) -> dict:
    """Tension and curvature figures over the last PERIODS periods."""
    omega = 2.0 * math.pi / case.environment.waves.period
    start = settings.duration - PERIODS * 2.0 * math.pi / omega
    keep = (out["time"] >= start - 1e-9) & (out["time"] < settings.duration - 1e-9)
    mean, amp = BASE.harmonic(out["time"], out["tension"], omega, start)
    tension = out["tension"][keep]
    l0 = case.riser.sections[0].length / settings.mesh.elements
    kappa = curvature(out["position"][keep], l0)  # (k, n - 2), inner nodes, top first
    k_range = kappa.max(axis=0) - kappa.min(axis=0)
    # static touch-down: the first node (from the top) pressed into the sea bed
    z_static = np.asarray(out["static_position"])[:, 2]
    touchdown = int(np.nonzero(z_static < -case.environment.water_depth)[0][0])
    i_max = int(np.argmax(k_range))
    return {
        "mean": mean,
        "amplitude": amp,
        "range": float(tension.max() - tension.min()),
        "curvature_range_max": float(k_range[i_max]),
        "curvature_range_max_node": i_max + 1,
        "curvature_range_touchdown": float(k_range[touchdown - 1]),
        "curvature_range_fairlead": float(k_range[0]),
        "touchdown_node": touchdown,
        "curvature_range": k_range,
        "cpu": out["cpu"],
    }


def compare_kinematics(case, settings, report=print) -> float:
    """Largest difference of riser's and MoorDyn's wave kinematics, relative to their size."""
    line = build_lumped_line(case, settings.mesh)
    kin = wave_kinematics(case, line, settings, 0.0, sea_components(case))
    x_top = np.asarray(case.riser.top.position, dtype=float)
    points = np.array(
        [x_top + [dx, 0.0, dz] for dx in (-300.0, -120.0, 0.0) for dz in (-60.0, -10.0, 0.0)]
    )
    points[:, 2] = np.minimum(points[:, 2], -1.0)
    times = np.linspace(0.0, case.environment.waves.period, 9)
    vel, acc, eta = moordyn_kinematics(case, settings, points, times)
    worst = 0.0
    for i, t in enumerate(times):
        u, a, e = kin.field.evaluate(points, float(t))
        worst = max(
            worst,
            np.abs(u - vel[i]).max() / np.abs(vel).max(),
            np.abs(a - acc[i]).max() / np.abs(acc).max(),
            np.abs(e - eta[i]).max() / np.abs(eta).max(),
        )
    report(
        f"wave kinematics at {len(points)} points x {len(times)} times: largest difference "
        f"riser - MoorDyn {worst:.2e} of the largest value"
    )
    return worst


def compare(height=8.0, period=10.0, duration=120.0, old_sign=False, report=print) -> dict:
    """Both codes in the same regular wave; prints a table and returns the figures."""
    case, settings = load(height, period, duration)
    report(
        f"regular wave H {height:g} m, T {period:g} s, heading 0 (anchor toward fairlead), "
        f"{settings.mesh.elements} segments, riser dt {settings.time_step:g} s, MoorDyn dtM "
        f"2e-3 s (outer step {OUTER:g} s), window the last {PERIODS} periods of {duration:g} s"
    )
    compare_kinematics(case, settings, report)
    runs = {"riser": figures(run_riser(case, settings), case, settings)}
    if old_sign:
        runs["riser, old sign"] = figures(run_riser(case, settings, True), case, settings)
    runs["MoorDyn"] = figures(run_moordyn(case, settings), case, settings)
    ref = runs["MoorDyn"]
    rows = [
        ("top tension mean [kN]", "mean", 1e-3),
        ("top tension 1st-harmonic amplitude [kN]", "amplitude", 1e-3),
        ("top tension range max - min [kN]", "range", 1e-3),
        ("largest curvature range along the line [1/km]", "curvature_range_max", 1e3),
        ("curvature range at static touch-down [1/km]", "curvature_range_touchdown", 1e3),
        ("curvature range next to the fairlead [1/km]", "curvature_range_fairlead", 1e3),
    ]
    names = list(runs)
    report(f"{'quantity':48s}" + "".join(f"{n:>18s}" for n in names) + "   difference(s)")
    for label, key, scale in rows:
        values = [runs[n][key] * scale for n in names]
        diffs = "  ".join(
            f"{100 * (runs[n][key] / ref[key] - 1):+.2f} %" for n in names if n != "MoorDyn"
        )
        report(f"{label:48s}" + "".join(f"{v:18.4f}" for v in values) + f"   {diffs}")
    for n in names:
        r = runs[n]
        report(
            f"{n}: largest curvature range at inner node {r['curvature_range_max_node']} "
            f"(from the top), static touch-down node {r['touchdown_node']}, CPU {r['cpu']:.1f} s"
        )
    return runs


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--height", type=float, default=8.0, help="wave height [m]")
    parser.add_argument("--period", type=float, default=10.0, help="wave period [s]")
    parser.add_argument("--duration", type=float, default=120.0, help="simulated time [s]")
    parser.add_argument("--old-sign", action="store_true", help="also the earlier sign error")
    args = parser.parse_args()
    compare(args.height, args.period, args.duration, args.old_sign)
