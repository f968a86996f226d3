"""Frequency domain without drag against modal superposition of the natural-frequency modes.

Issue 5 asks that, with the drag off, ``fe`` equals an independent modal-superposition answer
built from the natural-frequency analysis's modes. Here the riser's response to a harmonic top
surge Z e^{iwt} is rebuilt from the ``natural_frequency`` analysis (its eigen-solver, its mode
shapes at the nodes: displacement and slope, i.e. every beam DOF) by the mode-acceleration
method: the quasi-static shape of a unit top displacement, phi_s = -K_ff^-1 K_fp, plus the
dynamic part sum_n psi_n psi_n^T F / (w_n^2 - w^2) with F = w^2 (M_ff phi_s + M_fp) and psi_n
mass-normalised. The frequency domain instead solves (K - w^2 M) u = load directly. Both use
the shared beam model's K and M, so what is compared is the two solution paths: the
eigen-solution and its shapes against the direct complex solve with the prescribed top.

Risers whose tension varies along them: the API 2J riser (uniform pipe, tension falling by half
to the bottom, pinned ends) and the drill ship (8 sections, buoyancy, flex joints with
rotational springs). Tolerance 1 % of the largest amplitude (the issue's); with 40 modes the
truncation error of the mode-acceleration sum is smaller (measured below).
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
import scipy.sparse.linalg as spla
import yaml

from riser_cli.case import resolve
from riser_cli.model.analyses import (
    FrequencyDomainSettings,
    MeshSettings,
    NaturalFrequencySettings,
)
from riser_cli.physics.beam_model import build_beam_system
from riser_cli.solvers.frequency_domain import solve_frequency_domain
from riser_cli.solvers.natural_frequency import solve_natural_frequency
from tests.conftest import CASES

MODES = 40


def _still_water_surge(stem: str, period: float, elements: int):
    doc = copy.deepcopy(yaml.safe_load((CASES / f"{stem}.yaml").read_text()))
    env = doc["environment"]
    env.pop("waves", None)
    env.pop("current", None)
    for section in doc["riser"]["sections"]:
        section["drag_coefficient"] = 0.0
    doc["vessel"] = {
        "offset": 0.0,
        "motion": {"type": "harmonic", "period": period, "surge": {"amplitude": 1.0}},
    }
    doc["analyses"] = {"frequency_domain": {"elements": elements}}
    return resolve(doc).case


def _modal_response(case, mesh, omega):
    nf = solve_natural_frequency(case, NaturalFrequencySettings(mesh=mesh, modes=MODES))
    shapes = nf.shapes
    system = build_beam_system(case.riser, case.environment, nf.line)
    k, m = system.stiffness.tocsc(), system.mass.tocsc()
    n_dofs = k.shape[0]
    top = system.top_displacement_dof
    free = np.setdiff1d(system.free, [top])
    kff, kfp = k[free][:, free], k[free][:, [top]].toarray()[:, 0]
    mff, mfp = m[free][:, free], m[free][:, [top]].toarray()[:, 0]
    phi_s = -spla.spsolve(kff, kfp)
    force = omega**2 * (mff @ phi_s + mfp)
    u = phi_s.copy()
    for n in range(MODES):
        full = np.zeros(n_dofs)
        full[0::2], full[1::2] = shapes.displacement[n], shapes.slope[n]
        psi = full[free]
        psi = psi / math.sqrt(psi @ (mff @ psi))
        u += psi * (psi @ force) / (shapes.omega[n] ** 2 - omega**2)
    out = np.zeros(n_dofs)
    out[free] = u
    out[top] = 1.0
    return nf, out[0::2]


@pytest.mark.parametrize(
    "stem, period, elements",
    [("api2j-500-20-1", 6.0, 100), ("drillship-1500m", 12.0, 150)],
)
def test_fe_equals_modal_superposition_of_the_natural_modes(stem, period, elements):
    """Harmonic surge of 1 m, drag off, still water: the displacement amplitude along the riser
    from ``fe`` equals the mode-acceleration sum of the 40 natural modes within 1 % of its
    maximum (module docstring). Measured: API 2J 2.7e-6, drill ship 1.3e-3 of the maximum
    (the truncation of the sum: 1.6e-2 with 20 modes, 1.5e-4 with 80). The forcing periods sit
    between natural periods (API 2J: 6 s between 9.20 and 4.29 s; the drill ship: 12 s between
    13.85 and 11.45 s)."""
    case = _still_water_surge(stem, period, elements)
    mesh = MeshSettings(elements=elements)
    omega = 2 * math.pi / period
    fd = solve_frequency_domain(case, FrequencyDomainSettings(mesh=mesh, drag=False))
    direct = fd.methods[0].displacement[:, 0, 0]  # in-line, the one component
    nf, modal = _modal_response(case, mesh, omega)
    assert np.max(np.abs(direct.imag)) < 1e-9 * np.max(np.abs(direct))  # undamped: in phase
    np.testing.assert_allclose(nf.line.mesh.nodes, fd.problem.nodes, rtol=0, atol=1e-9)
    scale = np.max(np.abs(modal))
    assert np.max(np.abs(direct.real - modal)) <= 0.01 * scale
    # not a trivial rigid-body answer: the riser bends between the ends
    assert np.ptp(modal[1:-1] - np.linspace(1.0, 0.0, modal.size)[1:-1]) > 0.05
