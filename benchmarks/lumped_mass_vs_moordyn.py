"""riser's lumped-mass solver side by side with MoorDyn on the same catenary mooring line.

The line is cases/catenary-mooring.yaml (76 mm studless chain, 1100 m in 300 m of water) under
its harmonic fairlead motion (4 m surge and 2 m heave at 12 s, built up by the same quintic ramp
in both codes). MoorDyn (the ``moordyn`` package, MoorDyn-C v2; ``pip install -e .[benchmarks]``)
gets the same line data, converted to its conventions:

- one diameter for buoyancy, added mass and drag: the volume-equivalent 1.8 d; its normal drag
  coefficient is riser's Cd D_drag / Diam, its axial one (on pi Diam) Cdt D_drag / (pi Diam);
- sea-bed stiffness and damping per unit area (kBot, cBot): riser's per metre of line divided by
  Diam;
- axial damping BA in N*s, the same in both.

The compared quantity is the tension of the top segment, EA (l / L0 - 1) + BA dl/dt / L0, from
each code's node positions and velocities, sampled every 0.1 s: its mean and its first-harmonic
amplitude at the motion frequency over the last four periods of 120 s. MoorDyn's own FairTen
(the net force on the end node) is printed too.

Speed: each code runs at several steps; "converged" means within 0.5 % of the same code's finest
run (an explicit step beyond MoorDyn's stability limit gives finite but wrong tensions, hence
the check), and the last lines give the wall and CPU times of the coarsest converged run of
each (riser's time includes its statics and the quasi-static solves of the DTA, MoorDyn's its
initial-condition dynamic relaxation), and the CPU time of the time stepping alone (less
riser's statics-only run, less MoorDyn's Create and Init). "init CPU" in the table is that
initial part. With ``--repeat N`` each run is repeated N times and the fastest kept (a shared
machine's noise only adds time). The issue asks for a top tension amplitude within 5 % of
MoorDyn and riser faster at the same accuracy. Run:

    python benchmarks/lumped_mass_vs_moordyn.py [--repeat 3] [--thresh-ic 1e-3]
"""

from __future__ import annotations

import argparse
import math
import os
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

import riser_cli as riser
from riser_cli.physics.lumped_line import HarmonicTop, RampedTop
from riser_cli.physics.properties import section_properties
from riser_cli.solvers.lumped_mass import solve_lumped_mass

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "cases" / "catenary-mooring.yaml"
SAMPLE = 0.1  # output interval [s]
PERIODS = 4  # periods of the amplitude window


def load():
    """The bundled case (typed) and its lumped-mass settings."""
    loaded = riser.load_case(CASE)
    return loaded.case, loaded.case.analyses.get("lumped_mass")


def motion(case, ramp: float) -> RampedTop:
    """The fairlead motion both codes follow (riser's own ramped harmonic motion)."""
    m = case.vessel.motion
    comps = (m.surge, m.sway, m.heave)
    mean = np.array(case.riser.top.position, dtype=float)
    base = HarmonicTop(
        mean,
        np.array([c.amplitude for c in comps]),
        np.array([c.phase for c in comps]),
        2 * math.pi / m.period,
    )
    return RampedTop(base, mean, ramp)


def harmonic(t: np.ndarray, y: np.ndarray, omega: float, start: float) -> tuple[float, float]:
    """Mean and first-harmonic amplitude of y(t) over whole periods from ``start``."""
    period = 2 * math.pi / omega
    end = start + PERIODS * period
    keep = (t >= start - 1e-9) & (t < end - 1e-9)
    tt, yy = t[keep], y[keep]
    c = 2.0 * np.mean(yy * np.exp(-1j * omega * tt))
    return float(np.mean(yy)), float(abs(c))


def run_riser(case, settings, time_step: float) -> dict:
    """riser's lumped-mass run; the top segment tension history."""
    s = replace(
        settings,
        time_step=time_step,
        output_interval=SAMPLE,
        history_arc_lengths=(0.0,),
    )
    cpu0 = time.process_time()
    solve_lumped_mass(case, replace(s, duration=0.0))
    init_cpu = time.process_time() - cpu0
    start, cpu = time.perf_counter(), time.process_time()
    result = solve_lumped_mass(case, s)
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    hist = result.history
    return {
        "time": hist.time,
        "tension": hist.effective_tension[:, 0],
        "fairten": hist.top_tension,
        "wall": wall,
        "cpu": cpu,
        "init_cpu": init_cpu,
        "static": result.static.segment_tension[0],
        "iterations": result.dynamic.newton_iterations / result.dynamic.steps,
    }


def moordyn_input(case, settings, dt_m: float, thresh_ic: float = 1e-5) -> str:
    """MoorDyn v2 input text for the case's line (conventions in the module docstring).

    ``thresh_ic`` is MoorDyn's convergence threshold of its initial-condition dynamic
    relaxation (1e-5: statics within 0.005 % of riser's; looser is faster and less exact).
    """
    riser, env = case.riser, case.environment
    sec = riser.sections[0]
    props = section_properties(sec, riser.contents_density, env)
    diam = sec.buoyancy_diameter
    cd = sec.drag_coefficient * sec.drag_diameter / diam
    cdax = sec.tangential_drag_coefficient * sec.drag_diameter / (math.pi * diam)
    segments = settings.mesh.elements
    top, bottom = riser.top.position, riser.bottom.position
    kbot = env.seabed.stiffness / diam
    cbot = env.seabed.damping / diam
    return f"""--------------------- MoorDyn Input File ------------------------------------
riser benchmark: {case.name}
---------------------- LINE TYPES -----------------------------------------------------
TypeName   Diam    Mass/m     EA     BA/-zeta    EI     Cd     Ca     CdAx    CaAx
(name)     (m)     (kg/m)     (N)    (N-s/-)     (N-m^2) (-)   (-)    (-)     (-)
chain  {diam:.6g}  {props.structural_mass:.8g}  {props.axial_stiffness:.8g}  {sec.axial_damping:.6g}  0.0  {cd:.8g}  {sec.added_mass_coefficient:.6g}  {cdax:.8g}  {sec.tangential_added_mass_coefficient:.6g}
---------------------- POINTS ---------------------------------------------------------
ID   Attachment  X       Y     Z      Mass   Volume  CdA    Ca
(#)  (word/ID)   (m)     (m)   (m)    (kg)   (m^3)   (m^2)  (-)
1    Fixed   {bottom[0]:.6g}  {bottom[1]:.6g}  {bottom[2]:.6g}  0  0  0  0
2    Coupled {top[0]:.6g}  {top[1]:.6g}  {top[2]:.6g}  0  0  0  0
---------------------- LINES ----------------------------------------------------------
ID   LineType   AttachA  AttachB  UnstrLen  NumSegs  LineOutputs
(#)  (name)     (ID)     (ID)     (m)       (-)      (-)
1    chain      1        2        {sec.length:.8g}  {segments}  -
---------------------- OPTIONS --------------------------------------------------------
{dt_m:g}        dtM
{env.gravity:.8g}   g
{env.water_density:.8g}  rho
{env.water_depth:.8g}  WtrDpth
{kbot:.8g}  kBot
{cbot:.8g}  cBot
{thresh_ic:g}  threshIC
300     TmaxIC
0       writeLog
1       disableOutput
1       disableOutTime
------------------------- need this line ----------------------------------------------
"""


def run_moordyn(case, settings, dt_m: float, ramp: float, thresh_ic: float = 1e-5) -> dict:
    """MoorDyn run driven by the same fairlead motion; top segment tension history."""
    import moordyn

    sec = case.riser.sections[0]
    ea, ba = sec.axial_stiffness, sec.axial_damping
    segments = settings.mesh.elements
    l0 = sec.length / segments
    move = motion(case, ramp)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "lines.txt"
        path.write_text(moordyn_input(case, settings, dt_m, thresh_ic))
        start, cpu = time.perf_counter(), time.process_time()
        system = moordyn.Create(str(path))
        moordyn.SetVerbosity(system, moordyn.LEVEL_ERR)
        x0 = list(move.position(0.0))
        moordyn.Init(system, x0, [0.0, 0.0, 0.0])
        init_cpu = time.process_time() - cpu
        line = moordyn.GetLine(system, 1)

        def top_tension():
            r1 = np.array(moordyn.GetLineNodePos(line, segments))
            r0 = np.array(moordyn.GetLineNodePos(line, segments - 1))
            v1 = np.array(moordyn.GetLineNodeVel(line, segments))
            v0 = np.array(moordyn.GetLineNodeVel(line, segments - 1))
            d = r1 - r0
            length = float(np.linalg.norm(d))
            rate = float(np.dot(d / length, v1 - v0)) / l0
            strain = length / l0 - 1.0
            return ea * strain + ba * rate if strain > 0 else 0.0

        times, tension, fairten = [0.0], [top_tension()], [moordyn.GetLineFairTen(line)]
        n = int(round(settings.duration / SAMPLE))
        t = 0.0
        for k in range(1, n + 1):
            t_next = k * SAMPLE
            moordyn.Step(
                system, list(move.position(t_next)), list(move.velocity(t_next)), t, SAMPLE
            )
            t = t_next
            times.append(t)
            tension.append(top_tension())
            fairten.append(moordyn.GetLineFairTen(line))
        wall, cpu = time.perf_counter() - start, time.process_time() - cpu
        moordyn.Close(system)
    return {
        "time": np.array(times),
        "tension": np.array(tension),
        "fairten": np.array(fairten),
        "wall": wall,
        "cpu": cpu,
        "init_cpu": init_cpu,
        "static": tension[0],
    }


def compare(
    riser_steps=(0.3, 0.2, 0.1, 0.05),
    moordyn_steps=(6e-3, 5e-3, 4e-3, 2e-3, 1e-3, 5e-4),
    report=print,
    repeat: int = 1,
    thresh_ic: float = 1e-5,
) -> dict:
    """Run both codes at several steps; return the figures (and print a table).

    Each run is made ``repeat`` times and the one of least CPU time kept.
    """
    case, settings = load()
    ramp = settings.ramp_duration
    omega = 2 * math.pi / case.vessel.motion.period
    start = settings.duration - PERIODS * 2 * math.pi / omega
    rows = []
    for name, steps, runner in (
        ("riser", riser_steps, lambda dt: run_riser(case, settings, dt)),
        ("MoorDyn", moordyn_steps, lambda dt: run_moordyn(case, settings, dt, ramp, thresh_ic)),
    ):
        for dt in steps:
            try:
                out = min((runner(dt) for _ in range(max(1, repeat))), key=lambda o: o["cpu"])
            except Exception as exc:  # an unstable explicit step
                report(f"{name:8s} dt {dt:<8g} failed: {exc}")
                continue
            if not np.all(np.isfinite(out["tension"])):
                report(f"{name:8s} dt {dt:<8g} unstable (non-finite tension)")
                continue
            mean, amp = harmonic(out["time"], out["tension"], omega, start)
            _, amp_f = harmonic(out["time"], out["fairten"], omega, start)
            rows.append(
                {
                    "code": name,
                    "dt": dt,
                    "mean": mean,
                    "amplitude": amp,
                    "fairten_amplitude": amp_f,
                    "max": float(out["tension"][out["time"] >= ramp].max()),
                    "min": float(out["tension"][out["time"] >= ramp].min()),
                    "static": float(out["static"]),
                    "wall": out["wall"],
                    "cpu": out["cpu"],
                    "init_cpu": out["init_cpu"],
                }
            )
    report(
        f"{'code':8s} {'dt [s]':>8s} {'static kN':>10s} {'mean kN':>9s} {'ampl kN':>9s} "
        f"{'max kN':>9s} {'min kN':>9s} {'FairTen ampl':>12s} {'wall s':>8s} {'CPU s':>7s} "
        f"{'init CPU':>8s}"
    )
    for r in rows:
        report(
            f"{r['code']:8s} {r['dt']:8g} {r['static'] / 1e3:10.2f} {r['mean'] / 1e3:9.2f} "
            f"{r['amplitude'] / 1e3:9.3f} {r['max'] / 1e3:9.2f} {r['min'] / 1e3:9.2f} "
            f"{r['fairten_amplitude'] / 1e3:12.3f} {r['wall']:8.2f} {r['cpu']:7.2f} "
            f"{r['init_cpu']:8.2f}"
        )
    best = {}
    for code in ("riser", "MoorDyn"):
        mine = [r for r in rows if r["code"] == code]
        if not mine:
            continue
        finest = min(mine, key=lambda r: r["dt"])
        ok = [r for r in mine if abs(r["amplitude"] / finest["amplitude"] - 1.0) < 5e-3]
        best[code] = {"finest": finest, "coarsest_converged": max(ok, key=lambda r: r["dt"])}
    if len(best) == 2:
        a = best["riser"]["finest"]["amplitude"]
        b = best["MoorDyn"]["finest"]["amplitude"]
        tr = best["riser"]["coarsest_converged"]
        tm = best["MoorDyn"]["coarsest_converged"]
        report("")
        report(
            f"top tension amplitude: riser {a / 1e3:.3f} kN, MoorDyn {b / 1e3:.3f} kN, "
            f"difference {100 * (a / b - 1):+.2f} % (criterion 5 %)"
        )
        report(
            f"mean tension: riser {best['riser']['finest']['mean'] / 1e3:.2f} kN, MoorDyn "
            f"{best['MoorDyn']['finest']['mean'] / 1e3:.2f} kN"
        )
        report(
            f"time at 0.5 % step convergence: riser {tr['wall']:.2f} s wall / {tr['cpu']:.2f} s "
            f"CPU (dt {tr['dt']:g} s), MoorDyn {tm['wall']:.2f} s / {tm['cpu']:.2f} s "
            f"(dtM {tm['dt']:g} s), CPU ratio {tm['cpu'] / tr['cpu']:.1f}"
        )
        dr, dm = tr["cpu"] - tr["init_cpu"], tm["cpu"] - tm["init_cpu"]
        report(
            f"time stepping alone (CPU): riser {dr:.2f} s, MoorDyn {dm:.2f} s, ratio {dm / dr:.1f}; "
            f"their amplitudes off their finest runs by "
            f"{100 * (tr['amplitude'] / best['riser']['finest']['amplitude'] - 1):+.2f} % and "
            f"{100 * (tm['amplitude'] / best['MoorDyn']['finest']['amplitude'] - 1):+.2f} %"
        )
        best["amplitude_difference"] = a / b - 1.0
    return best


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1, help="runs per step, fastest kept")
    parser.add_argument(
        "--thresh-ic", type=float, default=1e-5, help="MoorDyn's threshIC (initial conditions)"
    )
    args = parser.parse_args()
    print(f"load average at start: {os.getloadavg()[0]:.2f} (1 min), {os.cpu_count()} cores")
    compare(repeat=args.repeat, thresh_ic=args.thresh_ic)
    print(f"load average at end: {os.getloadavg()[0]:.2f} (1 min)")
