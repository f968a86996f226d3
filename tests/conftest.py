"""Shared fixtures: paths of the bundled cases and a small valid case to mutate."""

from __future__ import annotations

import copy
import os
from pathlib import Path

import pytest
import yaml
from threadpoolctl import threadpool_limits

if os.environ.get("PYTEST_XDIST_WORKER"):
    # pytest-xdist runs one worker per core: one BLAS thread each, or the workers' threads
    # compete for the same cores and the run gets slower, not faster.
    _BLAS_LIMIT = threadpool_limits(limits=1)

ROOT = Path(__file__).resolve().parents[1]
CASES = ROOT / "cases"
BUNDLED = sorted(CASES.glob("*.yaml"))
#: Bundled cases whose run (a minute or more: the SCR's lumped-mass dynamics and touch-down
#: fatigue) is compared with its baseline in the slow run only, to keep the default run short;
#: their hand calculations, which read the baseline, stay in the default run.
SLOW_BUNDLED = {"scr-semi-1500m", "scr-semi-1500m-offsets"}
#: :data:`BUNDLED` as pytest parameters, the slow ones marked ``slow``.
BUNDLED_RUNS = [
    pytest.param(p, marks=pytest.mark.slow) if p.stem in SLOW_BUNDLED else p for p in BUNDLED
]

#: A 100 m line of 50 kg/m, 0.1 m diameter, hanging free from a pin 10 m below MWL in 200 m of
#: water (1025 kg/m^3, g = 9.80665 m/s^2): the lumped-mass tests' line (copy it before changing).
HANGING = {
    "name": "hanging",
    "environment": {"water_depth": 200.0, "water_density": 1025.0, "gravity": 9.80665},
    "riser": {
        "top": {"elevation": -10.0, "connection": "pinned"},
        "bottom": {"connection": "free"},
        "sections": [
            {
                "length": 100.0,
                "outer_diameter": 0.1,
                "inner_diameter": 0.0,
                "mass_per_length": 50.0,
                "axial_stiffness": 1.0e8,
                "bending_stiffness": 0.0,
            }
        ],
    },
    "analyses": {"lumped_mass": {"segments": 20, "duration": 0}},
}

#: A minimal valid case (SI numbers) that tests mutate.
MINIMAL = {
    "name": "minimal",
    "environment": {"water_depth": 100.0},
    "riser": {
        "top_tension": 500.0e3,
        "sections": [
            {"name": "pipe", "length": 100.0, "outer_diameter": 0.5, "inner_diameter": 0.45}
        ],
    },
}


@pytest.fixture
def minimal() -> dict:
    """A fresh copy of :data:`MINIMAL`."""
    return copy.deepcopy(MINIMAL)


@pytest.fixture
def write_case(tmp_path):
    """Write a case dict (or raw text) to a file and return its path."""

    def _write(data, name: str = "case.yaml") -> Path:
        path = tmp_path / name
        text = data if isinstance(data, str) else yaml.safe_dump(data, sort_keys=False)
        path.write_text(text, encoding="utf-8")
        return path

    return _write


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config, items):
    """Keep each test module on one pytest-xdist worker (``--dist loadgroup``).

    Module fixtures then run once per module, as in a serial run; modules that share an
    expensive fixture (the bundled-case runs) name one ``xdist_group`` and share a worker.
    Runs before pytest-xdist reads the groups (``tryfirst``).
    """
    for item in items:
        if item.get_closest_marker("xdist_group") is None:
            item.add_marker(pytest.mark.xdist_group(item.module.__name__))
