"""Beam elements against finite differences on closed forms (the figures of docs/time_domain.md).

Two closed forms of standards.md section 5, on the same meshes:

- 5.1 natural frequencies of a uniform pinned-pinned beam under constant tension;
- 5.4 static uniform load on the same beam: mid-span deflection, mid-span moment, end slope;

and the cost per implicit step of each on the 5000 m mining riser (2.5 m elements).
Run: ``python benchmarks/time_domain_spatial.py``.
"""

from __future__ import annotations

import importlib.util
import math
import time
from pathlib import Path

import numpy as np
import scipy.linalg as sl

import riser_cli as riser
from riser_cli.model.analyses import MeshSettings
from riser_cli.physics.dynamic_model import build_spatial_model
from riser_cli.physics.mesh import build_mesh
from riser_cli.physics.properties import discretise

EI, T, Q, L = 3.0e8, 1.5e6, 800.0, 400.0
OD = 0.5
MASS = 1025.0 * math.pi / 4 * OD**2


def beam_case():
    doc = {
        "name": "closed form",
        "environment": {"water_depth": L},
        "riser": {
            "top_tension": T,
            "sections": [
                {
                    "length": L,
                    "outer_diameter": OD,
                    "inner_diameter": 0.0,
                    "bending_stiffness": EI,
                    "mass_per_length": MASS,
                    "added_mass_coefficient": 0.0,
                }
            ],
        },
    }
    return riser.load_case(doc, name="closed form").case


def _time_domain_benchmark():
    """benchmarks/time_domain.py, loaded from its file: this script runs as
    ``python benchmarks/time_domain_spatial.py`` as well as ``python -m benchmarks.<name>``."""
    path = Path(__file__).resolve().with_name("time_domain.py")
    spec = importlib.util.spec_from_file_location("time_domain_benchmark", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def model_for(case, elements: int, method: str):
    line = discretise(
        case.riser, case.environment, build_mesh(case.riser, MeshSettings(elements=elements))
    )
    return build_spatial_model(case.riser, case.environment, line, method)


def frequencies(model, modes: int = 5) -> np.ndarray:
    f = model.free
    k = model.stiffness.toarray()[np.ix_(f, f)]
    m = model.mass.toarray()[np.ix_(f, f)]
    return np.sqrt(sl.eigh(k, m, eigvals_only=True, subset_by_index=[0, modes - 1]))


def static(model):
    f = model.free
    load = model.load_map @ np.full(model.load_map.shape[1], Q)
    u = np.zeros(model.n_dofs)
    u[f] = np.linalg.solve(model.stiffness.toarray()[np.ix_(f, f)], load[f])
    nodes = model.line.mesh.nodes
    mid = int(np.argmin(np.abs(nodes - L / 2)))
    disp = u[model.translation_dofs]
    slope = model.slope_map @ u
    moment = model.moment_map @ u
    return disp[mid], -moment[mid], slope[0]


def main() -> None:
    case = beam_case()
    n = np.arange(1, 6)
    exact_w = np.sqrt((n * math.pi / L) ** 4 * EI / MASS + (n * math.pi / L) ** 2 * T / MASS)
    k = math.sqrt(T / EI)
    exact_y = Q * L**2 / (8 * T) - (Q / (T * k**2)) * (1 - 1 / math.cosh(k * L / 2))
    exact_m = (Q / k**2) * (1 - 1 / math.cosh(k * L / 2))
    exact_t = Q * L / (2 * T) - (Q / (T * k)) * math.tanh(k * L / 2)
    print("standards.md 5.1: relative error of the natural frequencies, modes 1..5")
    for elements in (10, 20, 40, 80):
        row = []
        for method in ("finite_element", "finite_difference"):
            err = frequencies(model_for(case, elements, method)) / exact_w - 1
            row.append(" ".join(f"{e:+.1e}" for e in err))
        print(f"  {elements:3d} elements  FE {row[0]}   FD {row[1]}")
    print("standards.md 5.4: relative error of mid-span deflection, mid-span moment, end slope")
    for elements in (10, 20, 40, 80):
        row = []
        for method in ("finite_element", "finite_difference"):
            y, m, t = static(model_for(case, elements, method))
            row.append(f"{y / exact_y - 1:+.1e} {m / exact_m - 1:+.1e} {t / exact_t - 1:+.1e}")
        print(f"  {elements:3d} elements  FE {row[0]}   FD {row[1]}")
    # cost per step on the benchmark riser
    bench = _time_domain_benchmark()
    run = bench.run
    mining = bench.mining_case()
    print("mining riser, 2.5 m elements, 300 s implicit at dt = 0.1 s:")
    for method in ("finite_element", "finite_difference"):
        wall, cpu, result = run(mining, 300.0, 2.5, method)
        k_max = result.key_maxima()
        print(
            f"  {method:<18} {1e6 * cpu / result.integration.steps:6.0f} us/step (CPU)  "
            f"max bending {k_max['max_bending_stress'] / 1e6:.4f} MPa  max top angle "
            f"{math.degrees(k_max['max_top_angle']):.4f} deg"
        )
    start = time.perf_counter()
    fine = run(mining, 300.0, 1.25, "finite_element")[2].key_maxima()
    print(
        f"  finite_element 1.25 m (reference): max bending {fine['max_bending_stress'] / 1e6:.4f} MPa "
        f"({time.perf_counter() - start:.0f} s)"
    )


if __name__ == "__main__":
    main()
