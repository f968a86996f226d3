"""Case keys of the lumped-mass analysis: attachments, settings, checks, outputs.

The static checks of clumps, buoys and tethers are hand calculations: vertical and horizontal
force balance of the whole line (exact up to the solver tolerance, asserted to 1e-6).
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from riser_cli.case import resolve
from riser_cli.case.errors import CaseError
from riser_cli.model.analyses import LumpedMassSettings, MeshSettings
from riser_cli.pipeline import run_case
from riser_cli.pipeline.analyses.lumped_mass import assess
from riser_cli.pipeline.run import run_analysis
from riser_cli.solvers.lumped_mass import solve_lumped_mass
from tests.conftest import CASES, HANGING

G, RHO = 9.80665, 1025.0


def _doc(**riser):
    doc = copy.deepcopy(HANGING)
    doc["riser"].update(riser)
    return doc


def test_attachments_reach_the_model():
    doc = _doc(
        attachments=[
            {"type": "clump", "arc_length": 50, "mass": 2000, "volume": 0.1},
            {"type": "buoy", "from": 60, "to": 80, "volume": 1.5, "drag_area": 2.0},
            {
                "type": "tether",
                "arc_length": 30,
                "anchor": [20, 0, -40],
                "stiffness": 1e5,
                "length": 15,
            },
        ]
    )
    riser = resolve(doc).case.riser
    clump, buoy, tether = riser.attachments
    assert (clump.type, clump.arc_length, clump.mass, clump.distributed) == (
        "clump",
        50,
        2000,
        False,
    )
    assert (buoy.start, buoy.end, buoy.distributed, buoy.added_mass_coefficient) == (
        60,
        80,
        True,
        1.0,
    )
    assert tether.anchor == (20, 0, -40) and tether.stiffness == 1e5


@pytest.mark.parametrize(
    "attachment, words",
    [
        ({"type": "clump", "mass": 10}, "either arc_length"),
        ({"type": "clump", "arc_length": 10, "from": 5, "to": 20, "mass": 1}, "either arc_length"),
        ({"type": "buoy", "from": 50, "to": 40, "volume": 1}, "must be below"),
        ({"type": "clump", "arc_length": 150, "mass": 1}, "beyond the end"),
        ({"type": "tether", "arc_length": 10, "stiffness": 1e3, "length": 5}, "anchor"),
        ({"type": "buoy", "from": 50, "volume": 1}, "to"),
    ],
)
def test_bad_attachments_are_case_errors(attachment, words):
    with pytest.raises(CaseError) as info:
        resolve(_doc(attachments=[attachment]))
    assert words in str(info.value)


def test_segments_and_elements_conflict():
    doc = _doc()
    doc["analyses"]["lumped_mass"] = {"segments": 20, "elements": 30}
    with pytest.raises(CaseError, match="one of segments"):
        resolve(doc)


def test_settings_from_the_case():
    doc = _doc()
    doc["analyses"]["lumped_mass"] = {
        "segments": 40,
        "duration": "2 min",
        "time_step": 0.05,
        "scheme": "houbolt",
        "history_arc_lengths": [0, 50],
    }
    settings = resolve(doc).case.analyses.get("lumped_mass")
    assert settings == LumpedMassSettings(
        mesh=MeshSettings(elements=40),
        duration=120.0,
        time_step=0.05,
        scheme="houbolt",
        history_arc_lengths=(0.0, 50.0),
    )


def test_line_between_positions_needs_no_top_tension():
    """Without top_tension a line between two positions gets a catenary estimate (no error)
    and the vertical-riser compression check does not apply."""
    doc = {
        "name": "chain",
        "environment": {"water_depth": 300.0},
        "riser": {
            "top": {"position": [0, 0, -20]},
            "bottom": {"position": [-1000, 0, -300]},
            "sections": [
                {
                    "length": 1100,
                    "outer_diameter": 0.137,
                    "inner_diameter": 0.0,
                    "mass_per_length": 115.0,
                    "axial_stiffness": 4.6e8,
                    "bending_stiffness": 0.0,
                }
            ],
        },
    }
    loaded = resolve(doc)
    assert loaded.case.riser.top_tension == pytest.approx(661e3, rel=2e-2)
    assert loaded.case.riser.top.elevation == -20.0


def test_clump_weight_hangs_on_the_top():
    """Free-hanging line with a clump: the top carries the line's and the clump's effective
    weight (vertical balance, 1e-6)."""
    doc = _doc(attachments=[{"type": "clump", "arc_length": 60, "mass": 2000, "volume": 0.25}])
    case = resolve(doc).case
    result = solve_lumped_mass(case, case.analyses.get("lumped_mass"))
    area = math.pi / 4 * 0.1**2
    weight = G * ((50.0 - RHO * area) * 100.0 + 2000.0 - RHO * 0.25)
    assert result.static.top_force[2] == pytest.approx(-weight, rel=1e-6)
    # across the clump's node the segment tension (at the segment mid-points, 5 m apart) drops
    # by the clump's weight and one segment's weight
    node = int(np.argmin(np.abs(result.line.arc_length - 60.0)))
    jump = result.static.segment_tension[node - 1] - result.static.segment_tension[node]
    segment = G * (50.0 - RHO * area) * 5.0
    assert jump == pytest.approx(G * (2000.0 - RHO * 0.25) + segment, rel=1e-6)


def test_distributed_buoyancy_lifts_the_line():
    """Buoyancy modules over 20 m: the top carries the weight less their net lift."""
    doc = _doc(attachments=[{"type": "buoy", "from": 70, "to": 90, "mass": 100, "volume": 0.5}])
    case = resolve(doc).case
    result = solve_lumped_mass(case, case.analyses.get("lumped_mass"))
    area = math.pi / 4 * 0.1**2
    weight = G * ((50.0 - RHO * area) * 100.0 + 100.0 - RHO * 0.5)
    assert -result.static.top_force[2] == pytest.approx(weight, rel=1e-6)


def test_tether_pulls_the_line_aside():
    """A tether at mid-length: its pull on the line is carried by the two line ends (horizontal
    balance of the whole line: the ends' forces on their supports add up to the tether's pull,
    1e-6 of the tension), with the tether force from its stiffness and stretch."""
    doc = _doc(
        bottom={"connection": "pinned", "elevation": -110.0},
        top_tension=50e3,
        attachments=[
            {
                "type": "tether",
                "arc_length": 50,
                "anchor": [30, 0, -60],
                "stiffness": 2e4,
                "length": 25,
            }
        ],
    )
    doc["environment"]["water_depth"] = 110.0
    case = resolve(doc).case
    result = solve_lumped_mass(case, case.analyses.get("lumped_mass"))
    st = result.static
    node = int(np.argmin(np.abs(result.line.arc_length - 50.0)))
    pull = np.array([30.0, 0.0, -60.0]) - st.position[node]
    stretch = np.linalg.norm(pull) - 25.0
    assert stretch > 0.0
    tether = 2e4 * stretch * pull / np.linalg.norm(pull)
    assert st.top_force[0] + st.bottom_force[0] == pytest.approx(tether[0], abs=1e-6 * 50e3)


def test_outputs_of_a_static_run():
    case = resolve(_doc()).case
    output = run_analysis(case, "lumped_mass")
    assert [t.name for t in output.tables] == ["lumped_mass"]
    summary = output.summary
    assert summary["static_top_tension_kN"] > 0.0
    # statics alone: the extremes are the static values
    assert summary["top_tension_max_kN"] == summary["static_top_tension_kN"]
    assert summary["top_tension_min_kN"] == summary["static_top_tension_kN"]
    assert summary["max_bending_moment_kNm"] == summary["static_max_bending_moment_kNm"]
    assert "dynamic_tension_amplification" not in summary
    assert {f.name for f in output.figures} == {"lumped_mass_shape", "lumped_mass_tension"}


def test_bundled_catenary_run_writes_its_files(tmp_path):
    from riser_cli.pipeline import write_results

    results = run_case(CASES / "catenary-mooring.yaml")
    written = {p.name for p in write_results(results, tmp_path, plots=False)}
    assert {"lumped_mass.csv", "lumped_mass_history.csv"} <= written
    header = (tmp_path / "lumped_mass_history.csv").read_text().splitlines()[1].split(",")
    assert {"time_s", "top_tension_kN", "touchdown_arc_length_m"} <= set(header)
    assert "effective_tension_at_0m_kN" in header
    summary = results.output("lumped_mass").summary
    for key in (
        "static_top_tension_kN",
        "top_tension_max_kN",
        "top_tension_min_kN",
        "max_effective_tension_kN",
        "min_effective_tension_kN",
        "max_bending_moment_kNm",
        "max_bending_stress_MPa",
        "max_top_angle_deg",
        "max_bottom_angle_deg",
        "touchdown_arc_length_m",
        "dynamic_tension_amplification",
        "wall_time_s",
    ):
        assert key in summary
    assert summary["dynamic_tension_amplification"] > 1.0


def test_elevation_must_agree_with_position():
    doc = _doc(top={"elevation": -5.0, "position": [0.0, 0.0, -10.0]})
    with pytest.raises(CaseError, match="differs from the z"):
        resolve(doc)


def test_a_ramp_longer_than_the_run_leaves_the_last_step_in_the_statistics():
    """ramp_duration >= duration: a warning, and the statistics hold the last step (finite
    envelopes for the design checks instead of the empty window's +/- infinity)."""
    doc = _doc()
    doc["analyses"]["lumped_mass"].update(duration=1.0, time_step=0.1, ramp_duration=5.0)
    case = resolve(doc).case
    result = solve_lumped_mass(case, case.analyses.get("lumped_mass"))
    assert "ramp-outlasts-run" in [w.code for w in result.warnings]
    assert np.all(np.isfinite(result.envelope.tension_max))
    assert np.all(np.isfinite(result.envelope.tension_min))
    assert result.dynamic.top_tension_max == pytest.approx(result.history.top_tension[-1])


def test_design_check_envelope_of_the_catenary_line():
    """The envelope the design checks get: the solver's per-node extremes, and pressures from
    the solved elevations (the anchor of the 1100 m chain in 300 m of water sees rho g 300 m,
    not the vertical-riser value at s = 1100 m); API RP 2RD then checks it (von Mises over
    C_f 2/3 yield, by hand)."""
    from dataclasses import replace as dc_replace

    from riser_cli.case import load_case
    from riser_cli.checks import api_rp_2rd
    from riser_cli.model.criteria import ApiRp2rdCriteria

    case = load_case(CASES / "catenary-mooring.yaml").case
    settings = case.analyses.get("lumped_mass")
    result = solve_lumped_mass(case, settings)
    (env,) = assess(case, settings, result).envelopes
    assert env.analysis == "lumped_mass"
    assert np.array_equal(env.effective_tension_max, result.envelope.tension_max)
    assert np.array_equal(env.effective_tension_min, result.envelope.tension_min)
    assert np.array_equal(env.bending_moment_max, result.envelope.moment_max)
    rho_g = case.environment.water_density * case.environment.gravity
    assert env.external_pressure[-1] == pytest.approx(rho_g * 300.0, rel=1e-3)
    assert env.bottom_angle_max == pytest.approx(result.dynamic.max_bottom_angle)
    assert env.top_angle_mean == pytest.approx(result.static.angle[0])
    steel = dc_replace(env, yield_strength=np.full(env.n_stations, 355e6))
    check = api_rp_2rd.check(steel, ApiRp2rdCriteria())
    expected = np.max(result.envelope.von_mises_max) / (2.0 / 3.0 * 355e6)
    assert check.criteria[0].max_utilisation == pytest.approx(expected, rel=1e-12)
