"""The public numerical kernels of ``riser_cli.numerics``: names, docstrings, doctests, imports.

The docstring examples check values that do not come from the code (the ASTM E1049 worked
example, ``w^2 = g k`` in deep water, ``m0 = Hs^2 / 16``, ``N = a S^-m`` and a Miner sum by
hand); running them here keeps them true.
"""

from __future__ import annotations

import doctest
import importlib
import json
import os
import re
import subprocess
import sys

import pytest

import riser_cli.numerics as numerics
from tests.conftest import ROOT

#: The public kernels (changing this list changes the documented API: docs/numerics.md too).
PUBLIC = [
    # rainflow, ASTM E1049-85
    "rainflow_cycles",
    "turning_points",
    "cycle_histogram",
    # wave spectra
    "jonswap",
    "pierson_moskowitz",
    "dnv_gamma",
    "spectral_moment",
    "discretise",
    "random_phases",
    # Airy waves
    "wave_number",
    "deep_water_wave_number",
    "airy_kinematics",
    "harmonic_sum",
    "AiryField",
    # S-N curves and Miner, DNV-RP-C203
    "SNCurve",
    "sn_curve",
    "miner_damage",
    "thickness_factor",
    # spectral fatigue
    "spectral_moments",
    "narrow_band_damage",
    "narrow_band_damage_two_slope",
    "rayleigh_damage",
    "dirlik_damage",
    "dirlik_range_pdf",
]

#: Modules whose docstring examples run as doctests.
DOCTEST_MODULES = [
    "riser_cli.numerics",
    "riser_cli.numerics.rainflow",
    "riser_cli.numerics.spectra",
    "riser_cli.numerics.waves",
    "riser_cli.numerics.sn_damage",
    "riser_cli.numerics.spectral_fatigue",
]

#: Public kernels that need scipy (only these may import it).
NEEDS_SCIPY = {
    "spectral_moments",
    "narrow_band_damage",
    "narrow_band_damage_two_slope",
    "rayleigh_damage",
    "dirlik_damage",
    "dirlik_range_pdf",
}


@pytest.mark.parametrize("name", DOCTEST_MODULES)
def test_docstring_examples_pass(name, capsys):
    """Every example of the module runs and gives the documented output (at least one)."""
    module = importlib.import_module(name)
    result = doctest.testmod(
        module, optionflags=doctest.NORMALIZE_WHITESPACE | doctest.ELLIPSIS, verbose=False
    )
    report = capsys.readouterr().out
    assert result.failed == 0, report
    assert result.attempted > 0, f"{name} has no docstring example"


def test_public_names_are_pinned():
    assert numerics.__all__ == PUBLIC


@pytest.mark.parametrize("name", PUBLIC)
def test_public_kernel_is_importable_and_documented(name):
    """Importable from the package, with a numpydoc docstring and a runnable example."""
    exec(f"from riser_cli.numerics import {name}", {})
    obj = getattr(numerics, name)
    doc = obj.__doc__ or ""
    assert "Examples\n" in doc and ">>> " in doc, f"{name}: no Examples section"
    assert "Parameters\n" in doc or "Attributes\n" in doc, f"{name}: no Parameters"
    assert "[" in doc, f"{name}: no unit in brackets"
    if not isinstance(obj, type):
        assert "Returns\n" in doc, f"{name}: no Returns"


def test_no_public_name_is_a_submodule():
    """A package attribute named like a submodule is replaced by the submodule once anything
    imports it: ``numerics.rainflow`` would stop being a function in a long session."""
    submodules = {p.stem for p in (ROOT / "riser_cli" / "numerics").glob("*.py")}
    assert not set(PUBLIC) & submodules


def test_unknown_name_raises_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        numerics.nope  # noqa: B018


def test_checks_use_the_same_sn_curves():
    """``checks.sn_curves`` re-exports the kernel's objects, so the checks and scripts agree."""
    from riser_cli.checks import sn_curves

    assert sn_curves.sn_curve is numerics.sn_curve
    assert sn_curves.SNCurve is numerics.SNCurve


def test_import_is_light():
    """``import riser_cli.numerics`` imports no scipy; neither do the kernels that do not need
    it; the spectral fatigue ones do (which shows the check sees scipy at all)."""
    light = [n for n in PUBLIC if n not in NEEDS_SCIPY]
    script = f"""
import json, sys
import riser_cli.numerics as numerics
after_package = "scipy" in sys.modules
for name in {light!r}:
    getattr(numerics, name)
after_light = "scipy" in sys.modules
numerics.dirlik_damage
print(json.dumps([after_package, after_light, "scipy" in sys.modules]))
"""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    out = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, env=env, check=True
    )
    assert json.loads(out.stdout) == [False, False, True]


DOCS = ROOT / "docs" / "numerics.md"
_FENCED_PYTHON = re.compile(r"^```python\n(.*?)^```", re.MULTILINE | re.DOTALL)


def _doc_examples() -> str:
    """The fenced Python blocks of docs/numerics.md, one after the other."""
    return "\n".join(_FENCED_PYTHON.findall(DOCS.read_text(encoding="utf-8")))


def test_docs_examples_pass():
    """The examples of docs/numerics.md run (in order, as one session) as documented."""
    text = _doc_examples()
    test = doctest.DocTestParser().get_doctest(text, {}, "docs/numerics.md", str(DOCS), 0)
    out: list[str] = []
    runner = doctest.DocTestRunner(
        optionflags=doctest.NORMALIZE_WHITESPACE | doctest.ELLIPSIS, verbose=False
    )
    result = runner.run(test, out=out.append)
    assert result.failed == 0, "".join(out)
    assert result.attempted > 0


@pytest.mark.parametrize("name", PUBLIC)
def test_docs_show_every_public_kernel(name):
    """docs/numerics.md describes each public kernel and uses it in an example."""
    text = DOCS.read_text(encoding="utf-8")
    assert f"`{name}" in text
    examples = [
        line for line in _doc_examples().splitlines() if line.lstrip()[:4] in (">>> ", "... ")
    ]
    assert any(re.search(rf"\bnumerics\.{name}\b", line) for line in examples), name
