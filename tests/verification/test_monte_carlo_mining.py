"""The Monte Carlo risk case of the mining riser (Wang, Zhou & Hu 2025): limits, RAOs, statistics.

cases/mining-riser-5000m-risk.yaml samples Wang et al.'s Table 7 variables through the
frequency-domain analysis of the 5000 m riser hung from a box-shaped vessel with Capytaine RAOs
(cases/capytaine_mining_raos.py; the earlier ILLUSTRATIVE RAOs of cases/illustrative_raos.py
remain for the drag-iteration test). The default run samples 300 of the 10,000 points; the full
10,000-sample run is the slow test at the end (and benchmarks/monte_carlo_mining.py).
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import yaml

from riser_cli.batch import RunOptions, run_batch
from riser_cli.batch.limits import criteria_limit
from riser_cli.case import load_case
from tests.conftest import CASES

RISK = CASES / "mining-riser-5000m-risk.yaml"
RESPONSES = ("effective_tension", "bending_moment", "von_mises_stress")


def _copy(tmp_path, samples: int):
    case = yaml.safe_load(RISK.read_text())
    case["analyses"]["monte_carlo"]["samples"] = samples
    case["vessel"]["motion"]["raos"]["file"] = str(CASES / "mining-riser-5000m-raos.nc")
    path = tmp_path / "risk.yaml"
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    return path


def _run(tmp_path, samples: int, workers: int):
    out = tmp_path / "out"
    report = run_batch(_copy(tmp_path, samples), RunOptions(out=out, workers=workers, plots=False))
    summary = json.loads((out / "summary.json").read_text())["analyses"]["monte_carlo"]
    return report, summary


def test_table9_limits_come_from_the_criteria_block():
    """``limit: criteria`` with API RP 2RD operating (C_f 1.0, C_a 2/3, sigma_y 758 MPa) on the
    244 x 204 mm pipe: T = A sigma_allow = 7112.2 kN, M = Z sigma_allow = 368.55 kN m and
    sigma_allow = 505.33 MPa (Wang et al. 2025 Table 9: 7112 kN, 368 kN m, 505 MPa; the paper
    rounds, hence 0.2 %)."""
    loaded = load_case(RISK)
    pairs = {
        "analyses.frequency_domain.max_effective_tension_kN": 7112.0,
        "analyses.frequency_domain.max_bending_moment_kNm": 368.0,
        "analyses.frequency_domain.max_von_mises_stress_MPa": 505.0,
    }
    for key, paper in pairs.items():
        assert math.isclose(criteria_limit(loaded, key), paper, rel_tol=2e-3), key
    # by hand: A = pi/4 (0.244^2 - 0.204^2), Z = pi (D^4 - d^4) / (32 D), 2/3 x 758 MPa
    s = 2.0 / 3.0 * 758e6
    area = math.pi / 4 * (0.244**2 - 0.204**2)
    modulus = math.pi * (0.244**4 - 0.204**4) / (32 * 0.244)
    assert math.isclose(
        criteria_limit(loaded, "analyses.frequency_domain.max_effective_tension_kN"),
        area * s / 1e3,
        rel_tol=1e-12,
    )
    assert math.isclose(
        criteria_limit(loaded, "analyses.frequency_domain.max_bending_moment_kNm"),
        modulus * s / 1e3,
        rel_tol=1e-12,
    )


def test_illustrative_raos_are_the_scripts_output():
    """The CSV is what cases/illustrative_raos.py writes, and in long waves (200 s) the box
    follows the sea: heave 1 m/m and pitch the wave slope k = w^2/g (0.5 %: the draught factor
    exp(-kT) and the resonance terms of a 200 s wave)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("raos", CASES / "illustrative_raos.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert (CASES / "mining-riser-5000m-raos.csv").read_text() == module.table_text()
    r = module.raos(180.0, np.array([200.0]))[0]
    k = (2 * math.pi / 200.0) ** 2 / module.GRAVITY
    assert math.isclose(abs(r[2]), 1.0, rel_tol=5e-3)
    assert math.isclose(abs(r[4]), k, rel_tol=5e-3)
    assert abs(r[3]) < 1e-12  # no roll in head seas


# 300 frequency-domain samples (11 s): in the slow run, with the long Monte Carlo runs
@pytest.mark.slow
def test_three_hundred_samples(tmp_path):
    """300 Latin-hypercube samples through the real engine (process pool): every sample runs;
    the failure limits are Table 9's; tension and von Mises stress rank Hs and Tp first
    (|rho| > 0.6) with the wave direction (cos and sin) and the current far behind for the
    tension (|rho| < 0.2: an input the response does not depend on has |rho| ~ N(0, 1/299),
    0.2 is 3.5 standard deviations); the top angle follows the current (rho > 0.95, the static
    inclination of the hanging riser); the copied current heading is not an input."""
    report, mc = _run(tmp_path, 300, workers=2)
    assert report.failed == 0 and mc["completed"] == 300
    assert mc["inputs"] == ["Hs", "Tp", "cos(X)", "sin(X)", "Vc"]
    r = mc["responses"]
    assert math.isclose(r["effective_tension"]["limit"], 7112.23, rel_tol=1e-5)
    assert math.isclose(r["von_mises_stress"]["limit"], 505.333, rel_tol=1e-5)
    tension = r["effective_tension"]["spearman"]
    assert tension["Hs"] > 0.6 and tension["Tp"] > 0.6
    assert max(abs(tension[k]) for k in ("cos(X)", "sin(X)", "Vc")) < 0.2
    vm = r["von_mises_stress"]["spearman"]
    assert vm["Hs"] > vm["Tp"] > 0.6 > vm["Vc"]
    assert r["top_angle"]["spearman"]["Vc"] > 0.95
    for name in RESPONSES:
        assert r[name]["samples"] == 300 and r[name]["failure_probability"] is not None


@pytest.mark.slow
def test_ten_thousand_samples_rank_like_table_11(tmp_path):
    """The issue's run: 10,000 LHS samples. Wang et al.'s Table 11 ranks Hs > Tp > X_cos > Vc >
    X_sin for the tension (0.785, 0.770, 0.074, 0.013, 0.008). Here Hs and Tp come first
    (|rho| > 0.75) and direction and current carry no information on the tension (|rho| <
    0.03, p > 0.05: the box vessel is fore-aft and port-starboard symmetric, so the motions do
    not change with the sign of cos X or sin X, and the quasi-static axial model makes the
    tension independent of the current); for the von Mises stress Hs > Tp > Vc > direction.
    Measured with the Capytaine RAOs (benchmarks/monte_carlo_mining.py): tension Hs 0.803, Tp
    0.765; von Mises Hs 0.942, Tp 0.730, Vc 0.235."""
    report, mc = _run(tmp_path, 10_000, workers=2)
    assert report.failed == 0
    r = mc["responses"]
    tension = r["effective_tension"]["spearman"]
    assert tension["Hs"] > 0.75 and tension["Tp"] > 0.75
    assert max(abs(tension[k]) for k in ("cos(X)", "sin(X)", "Vc")) < 0.03
    vm = r["von_mises_stress"]["spearman"]
    assert vm["Hs"] > vm["Tp"] > vm["Vc"] > max(abs(vm["cos(X)"]), abs(vm["sin(X)"]))
