"""Spread seas in the time domain and the lumped-mass analysis against the frequency domain.

All three take the same wave components (frequency x direction, each with its own heading,
RAOs interpolated at each component's heading, independent phases), so the time histories
are sums of the same harmonics: their standard deviations over a long record must match the
frequency domain's variances, which add over the components. The tolerances are those of the
long-crested comparisons (tests/consistency/test_time_domain_vs_frequency_domain.py and
test_lumped_mass_vs_frequency_domain.py): the drag linearisation and the sampling of a finite
record (cross terms of components dw apart average to about 1 / (dw T)).

The directions take distinct frequencies (``frequencies: distinct``, the default): with shared
frequencies the M directions at one frequency add coherently in a time history, whose variance
then depends on their phases however long the record (measured here: the y displacement 14 %
below the frequency domain's with 5 shared directions), while the frequency domain gives the
ensemble variance.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from riser_cli.model.analyses import (
    FrequencyDomainSettings,
    LumpedMassSettings,
    MeshSettings,
    TimeDomainSettings,
)
from riser_cli.numerics.waves import harmonic_sum
from riser_cli.physics.lumped_line import build_lumped_line
from riser_cli.solvers.frequency_domain import solve_frequency_domain
from riser_cli.solvers.lumped_mass import solve_lumped_mass
from riser_cli.solvers.time_domain import solve_time_domain
from tests.verification.test_frequency_domain_spreading import rao_case

ELEMENTS = 40
SEA = {
    "type": "jonswap",
    "height": 6.0,
    "period": 11.0,
    "components": 40,
    "seed": 4,
    "heading": 45,
    "spreading": {"type": "cos2s", "s": 2, "directions": 5},
}


@pytest.mark.slow
def test_time_domain_standard_deviations_under_a_spread_sea():
    """Spread JONSWAP (40 x 5 components at distinct frequencies, directions about 45 deg),
    surge RAO |cos heading|, drag on, no current: the time domain's standard deviations of the
    x and y displacement along the riser over 30 minutes agree with fe's within 10 % of their
    maxima (the tolerance of the long-crested comparison, module docstring), those of the two
    bending moments within 15 % (without a current the drag is further from its Gaussian
    linearisation than in the long-crested comparison, which has one). Measured: see the
    printed errors (x 5.6 %, y 7.2 %, moments 4.8 % and 11.4 %)."""
    case = rao_case(SEA, drag=True)
    mesh = MeshSettings(elements=ELEMENTS)
    fd = solve_frequency_domain(case, FrequencyDomainSettings(mesh=mesh, methods=("fe",)))
    nodes = fd.problem.nodes
    td = solve_time_domain(
        case,
        TimeDomainSettings(
            mesh=mesh, time_step=0.1, duration=1800.0, history_stations=tuple(nodes[1:-1])
        ),
    )
    window = td.history_times >= td.statistics_start
    m = fd.methods[0]
    errors = {}
    for td_name, z in (
        ("displacement_x", m.displacement[..., 0]),
        ("displacement_y", m.displacement[..., 1]),
        ("bending_moment_x", m.moment[..., 0]),
        ("bending_moment_y", m.moment[..., 1]),
    ):
        fd_sd = np.sqrt(0.5 * np.sum(np.abs(z) ** 2, axis=1))
        sd = td.histories[td_name][window].std(axis=0)
        errors[td_name] = float(np.max(np.abs(sd - fd_sd)) / fd_sd.max())

    assert errors["displacement_x"] <= 0.10 and errors["displacement_y"] <= 0.10, errors
    assert errors["bending_moment_x"] <= 0.15 and errors["bending_moment_y"] <= 0.15, errors


@pytest.mark.slow
def test_lumped_mass_top_follows_the_spread_sea_rao_motion():
    """The lumped-mass hang-off point under the spread sea moves as the frequency domain's top
    motion summed in time (1e-9 m horizontally: the same components, headings, RAOs and
    phases), and the in-line motion 10 segments down has the frequency domain's standard
    deviation within 10 % over 100-400 s."""
    case = rao_case(dict(SEA, components=20), drag=True)
    segments = 40
    fd = solve_frequency_domain(
        case, FrequencyDomainSettings(methods=("fe",), mesh=MeshSettings(elements=segments))
    )
    line = build_lumped_line(case, MeshSettings(elements=segments))
    lm = solve_lumped_mass(
        case,
        LumpedMassSettings(
            mesh=MeshSettings(elements=segments),
            duration=400.0,
            time_step=0.05,
            ramp_duration=30.0,
            stretching="none",
            history_arc_lengths=tuple(line.arc_length[[0, 10]]),
        ),
    )
    h = lm.history
    window = h.time >= 100.0
    t = h.time[window]
    omega = fd.problem.omega
    top = harmonic_sum(fd.problem.top.translation.T, omega, t).T + lm.line.top_position
    assert np.max(np.abs(h.top_position[window][:, :2] - top[:, :2])) < 1e-9
    i = int(np.argmin(np.abs(fd.problem.nodes - lm.line.arc_length[h.nodes[1]])))
    x_fd = harmonic_sum(fd.methods[0].displacement[i, :, 0], omega, t)
    assert h.position[window][:, 1, 0].std() == pytest.approx(x_fd.std(), rel=0.10)
    assert math.isfinite(float(np.max(np.abs(h.position))))
