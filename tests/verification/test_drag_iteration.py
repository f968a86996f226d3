"""The drag-linearisation iteration on strongly current-dominated random seas (issue 13).

Two samples of the mining riser's Monte Carlo design (cases/mining-riser-5000m-risk.yaml with
3000 Latin-hypercube samples, seed 5) failed with "the drag linearisation did not converge in
100 iterations (residual 0.000518, tolerance 0.0001)" under the default frequency-domain
settings (25 m elements, tolerance 1e-4): sample 1835 (Hs 2.0 m, Tp 4.0 s, current 1.41 m/s)
and sample 2931 (Hs 3.35 m, Tp 5.14 s, current 1.83 m/s). Below 300 m the waves barely move
the riser, the relative velocity is the current plus a motion of 1e-10 m/s, and the Gaussian
quadrature of the linearisation put its panel split at the 8-sigma truncation: G was 1.3e-3
too small there and jumped by 6.6e-4 whenever the rule of the minor axis switched, so the
residual could not fall below about 1e-4 (riser_cli/numerics/drag_linearisation.py).

The tests rebuild those two samples from the design's values (the overrides the batch makes,
wave seed included), check that they converge, and check the converged drag tensors against
the statistical linearisation of the converged response computed independently by adaptive
quadrature (scipy.integrate.quad) of ``E[|u| I + u u^T/|u|]`` over the Gaussian relative
velocity.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from riser_cli.case import load_case
from riser_cli.solvers.frequency_domain import solve_frequency_domain
from riser_cli.solvers.frequency_domain.linearisation import relative_velocity
from tests.conftest import CASES

RISK = CASES / "mining-riser-5000m-risk.yaml"

#: The design's values of the two samples (3000 LHS samples, seed 5; the batch's overrides).
SAMPLES = {
    1835: {
        "height": 2.007500524471606,
        "period": 4.0,
        "heading": 332.92790778535664,
        "current": 1.4108846799506245,
        "seed": 1100040464,
    },
    2931: {
        "height": 3.3517388711813996,
        "period": 5.144814797482979,
        "heading": 136.68497304546432,
        "current": 1.8340182644307106,
        "seed": 1370888176,
    },
}


def _sample_case(tmp_path, sample: int, frequency_domain: dict):
    values = SAMPLES[sample]
    case = yaml.safe_load(RISK.read_text())
    del case["analyses"]["monte_carlo"]
    case["analyses"]["frequency_domain"] = frequency_domain
    waves = case["environment"]["waves"]
    waves.update(
        height=values["height"],
        period=values["period"],
        heading=values["heading"],
        seed=values["seed"],
    )
    current = case["environment"]["current"]
    current["heading"] = values["heading"]
    current["profile"]["surface_speed"] = values["current"]
    case["vessel"]["motion"]["raos"]["file"] = str(CASES / "mining-riser-5000m-raos.csv")
    path = tmp_path / f"sample{sample}.yaml"
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    loaded = load_case(path)
    return loaded.case, loaded.case.analyses.get("frequency_domain")


def _panels(kink: float, points: int):
    """Gauss-Legendre nodes and standard-normal weights on [-10, 10] sd, split at ``kink``."""
    x, w = np.polynomial.legendre.leggauss(points)
    ends = sorted({-10.0, float(np.clip(kink, -10.0, 10.0)), 10.0})
    pairs = list(zip(ends[:-1], ends[1:], strict=True))
    nodes = np.concatenate([0.5 * (a + b) + 0.5 * (b - a) * x for a, b in pairs])
    weights = np.concatenate([0.5 * (b - a) * w for a, b in pairs])
    return nodes, weights * np.exp(-0.5 * nodes**2) / math.sqrt(2.0 * math.pi)


def _expected_tensor(mean: np.ndarray, cov: np.ndarray, points: int = 200) -> np.ndarray:
    """``E[|u| I + u u^T / |u|]`` for u ~ N(mean, cov): a product Gauss-Legendre rule of
    ``points`` per panel in the principal axes of cov, truncated at 10 sd (not normalised) and
    split exactly where each coordinate of u vanishes; the tests check it has converged."""
    lam, vec = np.linalg.eigh(cov)
    s = np.sqrt(np.maximum(lam, 0.0))
    mu = vec.T @ mean
    x0, w0 = _panels(-mu[0] / s[0], points) if s[0] > 0.0 else (np.zeros(1), np.ones(1))
    x1, w1 = _panels(-mu[1] / s[1], points)
    u0 = (mu[0] + s[0] * x0)[:, None]
    u1 = (mu[1] + s[1] * x1)[None, :]
    weight = w0[:, None] * w1[None, :]
    speed = np.sqrt(u0 * u0 + u1 * u1)
    g = np.array(
        [
            [np.sum(weight * (speed + u0 * u0 / speed)), np.sum(weight * u0 * u1 / speed)],
            [np.sum(weight * u0 * u1 / speed), np.sum(weight * (speed + u1 * u1 / speed))],
        ]
    )
    return vec @ g @ vec.T


@pytest.mark.parametrize("sample", sorted(SAMPLES))
def test_current_dominated_samples_converge_under_the_default_settings(tmp_path, sample):
    """The default frequency-domain settings (25 m elements, tolerance 1e-4), under which both
    samples failed after 100 iterations: they converge in a handful (3 and 4 now; 10 allowed)."""
    case, settings = _sample_case(tmp_path, sample, {"methods": ["fe"]})
    assert settings.tolerance == 1e-4
    result = solve_frequency_domain(case, settings).methods[0]
    assert result.iterations <= 10
    assert result.residual <= settings.tolerance


@pytest.mark.parametrize("sample", sorted(SAMPLES))
def test_converged_tensors_are_the_statistical_linearisation_of_the_response(tmp_path, sample):
    """Converged to a tolerance of 1e-8 (only a smooth linearisation lets the fixed point get
    there), the drag tensors G the solution was computed with equal ``E[|u| I + u u^T/|u|]``
    (Atalik & Utku 1976) of the Gaussian relative velocity of that same solution, integrated
    independently: at the node of the largest motion (wave zone, kink inside the Gaussian),
    at a node where motion and current are comparable, and at deep nodes where the current
    dominates (the tangent of |u| u at the current). The reference has converged (200 and 100
    points per panel agree to 1e-7 of |G|). Tolerance 2e-5 of the largest |G|: the code's
    16-point product rule resolves the point kink of |u| of a two-dimensional motion to about
    5e-6 (the wave-zone node); before the fix the current-dominated nodes were 1.3e-3 off."""
    case, settings = _sample_case(
        tmp_path, sample, {"methods": ["fe"], "tolerance": 1e-8, "max_iterations": 30}
    )
    solved = solve_frequency_domain(case, settings)
    result = solved.methods[0]
    problem = solved.problem
    assert result.residual <= 1e-8
    velocity = relative_velocity(problem, result.displacement)
    cov = 0.5 * np.real(np.einsum("nka,nkb->nab", velocity, velocity.conj()))
    sigma = np.sqrt(np.trace(cov, axis1=1, axis2=2))
    speed = np.linalg.norm(problem.current, axis=1)
    ratio = speed / np.maximum(sigma, 1e-300)
    nodes = {
        int(np.argmax(sigma)),
        int(np.argmin(np.abs(ratio - 3.0))),
        int(np.argmin(np.abs(ratio - 20.0))),
        int(np.argmax(ratio)),
    }
    scale = float(np.max(np.abs(result.tensor)))
    for n in sorted(nodes):
        expected = _expected_tensor(problem.current[n], cov[n])
        coarse = _expected_tensor(problem.current[n], cov[n], points=100)
        assert float(np.max(np.abs(expected - coarse))) <= 1e-7 * scale
        error = float(np.max(np.abs(result.tensor[n] - expected)))
        assert error <= 2e-5 * scale, (n, ratio[n], result.tensor[n], expected)


def test_results_of_a_sample_that_converged_before_are_unchanged(tmp_path):
    """Regression: sample 1835 under the risk case's own per-sample settings (graded mesh,
    tolerance 1e-3) converged before the quadrature was corrected; its maxima are those of
    that earlier code (values recorded from it) within 1e-5. The correction moves G by up to
    1.3e-3 only where the current dominates and the dynamic drag barely acts, so the responses
    moved by less than 1e-6 (150 samples of the design: at most 2.5e-5)."""
    case = yaml.safe_load(RISK.read_text())
    settings = case["analyses"]["frequency_domain"]
    case, settings = _sample_case(tmp_path, 1835, settings)
    from riser_cli.pipeline.run import run_analysis

    summary = run_analysis(case, "frequency_domain", settings, present=False).summary
    before = {
        "max_effective_tension_kN": 5690.764017614144,
        "max_bending_moment_kNm": 5.536288745914694,
        "max_von_mises_stress_MPa": 406.89016300952966,
        "max_top_angle_deg": 11.810978232963746,
    }
    for key, value in before.items():
        assert summary[key] == pytest.approx(value, rel=1e-5), key
