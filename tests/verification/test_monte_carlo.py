"""The Monte Carlo statistics reproduce known answers, run through the real batch engine.

Every sample is a full case run by the ``properties`` analysis, whose responses are known by
hand (tests/batch_cases.py): the top effective tension is the top tension, and the bottom
effective tension is linear in the top tension and the two section masses. So:

- a lognormal top tension gives a lognormal response with a known exceedance probability;
- the bottom tension is a linear function of independent uniform inputs, whose Sobol' indices
  are S_i = S_Ti = a_i^2 Var(X_i) / sum_j a_j^2 Var(X_j) (Saltelli et al. 2008, section 1.2.5);
- the top tension is a strictly increasing function of the top tension (Spearman rho = 1).
"""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest
import yaml
from scipy import stats

from riser_cli.batch import RunOptions, run_batch
from tests.batch_cases import G, bottom_tension_kN, monte_carlo_case

MU, SIGMA = math.log(500e3), 0.1  # ln T ~ N(MU, SIGMA^2), T in N
P_EXCEED = 0.05
LIMIT_KN = math.exp(MU + SIGMA * stats.norm.ppf(1 - P_EXCEED)) / 1000.0  # 591.9 kN


def _run(tmp_path, case, name="case", **options):
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    out = tmp_path / f"{name}_out"
    report = run_batch(path, RunOptions(out=out, plots=False, **options))
    summary = json.loads((out / "summary.json").read_text())
    return report, summary["analyses"]["monte_carlo"], out


@pytest.fixture(scope="module")
def random_run(tmp_path_factory):
    """1000 pseudo-random samples: lognormal top tension, uniform masses, a uniform heading."""
    case = monte_carlo_case(
        samples=1000,
        seed=2024,
        sampler="random",
        variables={
            "riser.top_tension": {
                "distribution": "lognormal",
                "mu": MU,
                "sigma": SIGMA,
                "label": "T",
            },
            "riser.sections[0].mass_per_length": {
                "distribution": "uniform",
                "low": 200,
                "high": 300,
                "label": "m1",
            },
            "riser.sections[1].mass_per_length": {
                "distribution": "uniform",
                "low": 200,
                "high": 300,
                "label": "m2",
            },
            "vessel.offset_heading": {
                "distribution": "uniform",
                "low": 0,
                "high": 360,
                "direction": True,
                "label": "heading",
            },
        },
        responses=[
            {"key": "top_effective_tension_kN", "limit": LIMIT_KN, "name": "top"},
            {"key": "bottom_effective_tension_kN", "name": "bottom"},
        ],
    )
    return _run(tmp_path_factory.mktemp("mc"), case, workers=1)


def test_lognormal_exceedance_probability(random_run):
    """P(T > limit) = 5 % exactly by construction. With n = 1000 independent samples the count
    estimate has standard error sqrt(p (1 - p) / n) = 0.0069: it must lie within 3 standard
    errors, and the 95 % Clopper-Pearson interval must contain 5 %. The lognormal fit (location
    0) recovers mu - ln 1000 and sigma within 3 standard errors of the MLE (sigma/sqrt(n) and
    sigma/sqrt(2n)), and its fitted tail gives 5 % within 1 percentage point."""
    report, mc, _ = random_run
    assert report.ok == 1000 and report.failed == 0
    top = mc["responses"]["top"]
    se = math.sqrt(P_EXCEED * (1 - P_EXCEED) / 1000)
    assert abs(top["failure_probability"] - P_EXCEED) < 3 * se
    low, high = top["failure_probability_ci"]
    assert low < P_EXCEED < high
    assert top["reliability_index"] == pytest.approx(
        -stats.norm.ppf(top["failure_probability"]), rel=1e-12
    )
    fit = top["fits"]["lognormal"]
    assert abs(fit["mu"] - (MU - math.log(1000))) < 3 * SIGMA / math.sqrt(1000)
    assert abs(fit["sigma"] - SIGMA) < 3 * SIGMA / math.sqrt(2000)
    assert fit["failure_probability"] == pytest.approx(P_EXCEED, abs=0.01)
    assert top["best_fit"] == "lognormal"
    assert top["fits"]["lognormal"]["ks_p_value"] > 0.01


def test_every_sample_matches_the_hand_calculation(random_run, tmp_path):
    """monte_carlo_samples.csv: each row's responses equal the closed form of its inputs to
    1e-9 relative (CSV keeps 10 significant digits)."""
    _, _, out = random_run
    df = pd.read_csv(out / "monte_carlo_samples.csv", comment="#")
    assert len(df) == 1000 and (df["status"] == "ok").all()
    np.testing.assert_allclose(df["top"], df["T"] / 1000, rtol=1e-9)
    expected = [
        bottom_tension_kN(t, a, b) for t, a, b in zip(df["T"], df["m1"], df["m2"], strict=True)
    ]
    np.testing.assert_allclose(df["bottom"], expected, rtol=1e-9)


def test_spearman_of_monotonic_and_unrelated_inputs(random_run):
    """top = T / 1000: rho = 1 exactly, p ~ 0. The heading does not enter the properties
    analysis: |rho| of its cos and sin within 4 / sqrt(n) (standard error 1/sqrt(n - 1)).
    The bottom tension falls with each mass: rho < 0 with p < 1e-6."""
    _, mc, _ = random_run
    top = mc["responses"]["top"]
    assert top["spearman"]["T"] == pytest.approx(1.0, abs=1e-12)
    assert top["spearman_p_value"]["T"] < 1e-100
    for name in ("cos(heading)", "sin(heading)", "m1", "m2"):
        assert abs(top["spearman"][name]) < 4 / math.sqrt(1000)
    bottom = mc["responses"]["bottom"]
    assert bottom["spearman"]["m1"] < 0 and bottom["spearman_p_value"]["m1"] < 1e-6
    assert set(mc["inputs"]) == {"T", "m1", "m2", "cos(heading)", "sin(heading)"}


def test_sobol_indices_of_a_linear_response(tmp_path):
    """bottom = T/1000 - (g L/1000)(m1 + m2) + c with T ~ U(400, 600) kN, m1 ~ U(100, 300),
    m2 ~ U(100, 200) kg/m, L = 50 m: variances 200^2/12, (0.4903 * 200)^2/12 and
    (0.4903 * 100)^2/12 kN^2, so S = ST = (0.7690, 0.1849, 0.0462) and the top tension's S = 1
    for the top response. With N = 256 base points (1280 runs) the estimators are within their
    bootstrap 95 % half-widths plus 0.02 (measured half-widths 0.01-0.07)."""
    case = monte_carlo_case(
        samples=256,
        seed=5,
        sampler="saltelli",
        variables={
            "riser.top_tension": {
                "distribution": "uniform",
                "low": 400e3,
                "high": 600e3,
                "label": "T",
            },
            "riser.sections[0].mass_per_length": {
                "distribution": "uniform",
                "low": 100,
                "high": 300,
                "label": "m1",
            },
            "riser.sections[1].mass_per_length": {
                "distribution": "uniform",
                "low": 100,
                "high": 200,
                "label": "m2",
            },
        },
        responses=["bottom_effective_tension_kN", "top_effective_tension_kN"],
    )
    pytest.importorskip("SALib")
    report, mc, _ = _run(tmp_path, case, workers=1)
    assert report.total == 256 * 5
    a = G * 50 / 1000
    var = np.array([200**2 / 12, (a * 200) ** 2 / 12, (a * 100) ** 2 / 12])
    exact = var / var.sum()
    bottom = mc["responses"]["bottom_effective_tension_kN"]
    for name, s in zip(("T", "m1", "m2"), exact, strict=True):
        assert abs(bottom["sobol_first"][name] - s) < bottom["sobol_first_conf"][name] + 0.02
        assert abs(bottom["sobol_total"][name] - s) < bottom["sobol_total_conf"][name] + 0.02
    top = mc["responses"]["top_effective_tension_kN"]
    assert top["sobol_first"]["T"] == pytest.approx(1.0, abs=0.02)
    assert top["sobol_total"]["m1"] == pytest.approx(0.0, abs=1e-9)
    # ordinary statistics use the 2N independent rows of A and B only
    assert bottom["samples"] == 512


def test_time_domain_per_sample(tmp_path):
    """`analysis: time_domain`: each sample is a full time-domain run. The base riser (drag
    off, no current, no waves) under a harmonic surge of sampled amplitude is linear, so every
    sample's maximum bending stress over the amplitude is the same (1e-6: the ramp and the
    statistics window scale with the motion, nothing else changes) and the rank correlation
    with the amplitude is exactly 1."""
    case = monte_carlo_case(
        analysis="time_domain",
        samples=4,
        seed=3,
        sampler="lhs",
        variables={
            "vessel.motion.surge.amplitude": {
                "distribution": "uniform",
                "low": 0.5,
                "high": 2.0,
                "label": "A",
            }
        },
        responses=[{"key": "max_bending_stress_MPa", "name": "bending_stress"}],
    )
    for section in case["riser"]["sections"]:
        section["drag_coefficient"] = 0.0
    case["vessel"] = {"motion": {"type": "harmonic", "period": 8.0, "surge": {"amplitude": 1.0}}}
    case["analyses"]["time_domain"] = {"elements": 20, "duration": 56.0, "time_step": 0.08}
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    report = run_batch(path, RunOptions(out=tmp_path / "out", plots=False, workers=1))
    assert report.ok == 4 and report.failed == 0
    samples = pd.read_csv(tmp_path / "out" / "monte_carlo_samples.csv", comment="#")
    amplitude = samples["A"].to_numpy()
    stress = samples["bending_stress"].to_numpy()
    assert np.ptp(amplitude) > 0.5 and stress.min() > 0.1  # [MPa]: the surge bends the riser
    np.testing.assert_allclose(stress / amplitude, stress[0] / amplitude[0], rtol=1e-6)
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    rho = summary["analyses"]["monte_carlo"]["responses"]["bending_stress"]["spearman"]["A"]
    assert rho == pytest.approx(1.0, abs=1e-12)


def _failing_batch(tmp_path, monkeypatch, name, fails):
    """The lognormal top-tension batch (40 LHS samples) with the runs of the samples whose top
    tension [N] satisfies ``fails`` made to raise (a solver that gives no answer); in process
    (workers 1), so the patched pipeline is the one that runs."""
    from riser_cli.batch import executors

    case = monte_carlo_case(
        samples=40,
        seed=17,
        sampler="lhs",
        variables={
            "riser.top_tension": {
                "distribution": "lognormal",
                "mu": MU,
                "sigma": SIGMA,
                "label": "T",
            }
        },
        responses=[{"key": "top_effective_tension_kN", "limit": LIMIT_KN, "name": "top"}],
    )
    if fails is not None:
        real = executors.run_loaded

        def run_loaded(loaded, *args, **kwargs):
            if fails(loaded.case.riser.top_tension):
                raise RuntimeError("deliberate failure of this sample")
            return real(loaded, *args, **kwargs)

        monkeypatch.setattr(executors, "run_loaded", run_loaded)
    report, mc, out = _run(tmp_path, case, name=name, workers=1)
    monkeypatch.undo()
    return report, mc, out


def test_failed_samples_are_counted_and_bound_the_failure_probability(tmp_path, monkeypatch):
    """Samples whose run fails are reported (count, warning, CSV and report columns) and bound
    each Pf: with them counted as all safe and as all failing, the Pf of the complete sample
    (the same batch with no failure) lies between the two bounds, and each bound is reached
    when the failed samples are exactly the failing ones (upper bound = complete Pf, lower
    bound 0) or exactly safe ones (lower bound = complete Pf). Counts are exact (40 samples)."""
    limit_n = LIMIT_KN * 1e3
    _, full, _ = _failing_batch(tmp_path, monkeypatch, "full", None)
    top = full["responses"]["top"]
    k, n = top["failures"], top["samples"]
    assert n == 40 and k > 0 and top["failed_samples"] == 0
    assert top["failure_probability_bounds"] == [k / n, k / n]
    # the failing samples fail to run: nothing answered fails, every unanswered one would have
    report, mc, out = _failing_batch(tmp_path, monkeypatch, "fail", lambda t: t > limit_n)
    assert report.failed == k and mc["failed"] == k
    r = mc["responses"]["top"]
    assert r["failed_samples"] == k and r["samples"] == n - k and r["failures"] == 0
    low, high = r["failure_probability_bounds"]
    assert low == 0.0 and high == pytest.approx(k / n, rel=1e-12)
    ci_low, ci_high = r["failure_probability_bounds_ci"]
    assert ci_low == 0.0 and high < ci_high < 1.0
    table = pd.read_csv(out / "monte_carlo.csv", comment="#")
    assert table["failed_samples"].iloc[0] == k
    assert table["failure_probability_failed_failing"].iloc[0] == pytest.approx(k / n)
    summary = json.loads((out / "summary.json").read_text())
    codes = [w["code"] for w in summary["warnings"]]
    assert "monte-carlo-failed-samples" in codes
    text = (out / "report.md").read_text()
    assert "failure_probability_failed_failing" in text and "monte-carlo-failed-samples" in text
    # the lowest quarter of the tensions fail instead (all safe): the lower bound is the Pf
    # (the design does not depend on the failures; T [N] as in the case file)
    quarter = sorted(pd.read_csv(out / "monte_carlo_samples.csv", comment="#")["T"])
    _, mc, _ = _failing_batch(
        tmp_path, monkeypatch, "safe", lambda t: t < 0.5 * (quarter[9] + quarter[10])
    )
    r = mc["responses"]["top"]
    assert r["failed_samples"] == 10 and r["failures"] == k
    low, high = r["failure_probability_bounds"]
    assert low == pytest.approx(k / n, rel=1e-12) and high == pytest.approx((k + 10) / n)
    assert low <= r["failure_probability"] <= high
