"""riser's lumped-mass solver against MoorDyn (an independent lumped-mass code with its own
linear wave kinematics) on the bundled catenary mooring line in a regular wave.

The line of cases/catenary-mooring.yaml with its fairlead fixed, in a regular wave of 8 m and
10 s travelling from the anchor toward the fairlead (benchmarks/lumped_mass_waves_vs_moordyn.py,
which these tests drive, gives the conversions). MoorDyn computes the wave kinematics itself
(``WaveKin 7``, written in the phase convention ``eta = A sin(w t - k x + phase)``), so that a
sign error of the vertical kinematics in either code shows. Skipped without the ``moordyn``
package (``pip install -e .[benchmarks]``).
"""

from __future__ import annotations

import importlib.util

import pytest

from tests.conftest import ROOT

pytest.importorskip("moordyn")


def _benchmark():
    path = ROOT / "benchmarks" / "lumped_mass_waves_vs_moordyn.py"
    spec = importlib.util.spec_from_file_location("lumped_mass_waves_vs_moordyn", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.slow
def test_wave_kinematics_are_moordyns():
    """Velocity, acceleration and elevation of the wave at 9 points around the line's upper
    part (down to 80 m below MWL) and 9 times over a period, riser's AiryField (Wheeler
    stretching) against MoorDyn's own (``moordyn.GetWavesKin``, Wheeler too): within 1e-8 of
    the largest value (measured 5e-13; MoorDyn's dispersion solver is the limit). With the
    vertical components of the opposite sign the difference is of order one. Slow: MoorDyn's
    initialisation (about 3 s of CPU)."""
    bench = _benchmark()
    case, settings = bench.load(height=8.0, period=10.0)
    assert bench.compare_kinematics(case, settings, report=lambda *_: None) < 1e-8


@pytest.mark.slow
def test_top_tension_and_curvature_in_a_regular_wave_match_moordyn():
    """The dynamic top tension over the last four periods of 120 s: first-harmonic amplitude
    within 8 % of MoorDyn's (measured +3.5 %; the wave-driven amplitude is small, 0.8 kN on a
    mean of 657 kN, and carries the difference of nodal against segment-averaged drag and of
    the two integrators), range (max - min) within 3 % (measured +0.7 %), mean within 0.1 %;
    the largest curvature range along the line within 8 % (measured +2.2 %). The earlier sign
    error of the vertical kinematics (emulated by negating them) gives an amplitude 58 % and a
    range 32 % below MoorDyn's, far outside these tolerances. Slow: about 20 s of CPU."""
    bench = _benchmark()
    case, settings = bench.load(height=8.0, period=10.0, duration=120.0)
    ours = bench.figures(bench.run_riser(case, settings), case, settings)
    theirs = bench.figures(bench.run_moordyn(case, settings), case, settings)
    old = bench.figures(bench.run_riser(case, settings, old_sign=True), case, settings)
    assert ours["mean"] == pytest.approx(theirs["mean"], rel=1e-3)
    assert ours["amplitude"] == pytest.approx(theirs["amplitude"], rel=0.08)
    assert ours["range"] == pytest.approx(theirs["range"], rel=0.03)
    assert ours["curvature_range_max"] == pytest.approx(theirs["curvature_range_max"], rel=0.08)
    assert abs(old["amplitude"] / theirs["amplitude"] - 1.0) > 0.3
    assert abs(old["range"] / theirs["range"] - 1.0) > 0.2
