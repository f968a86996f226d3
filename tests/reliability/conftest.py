"""Fixtures of the hostile-input and fault tests (issue 14)."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.reliability.helpers import BATCH, REPRO


@pytest.fixture
def repro(tmp_path) -> Path:
    """The issue's base case as ``repro.yaml`` in a fresh directory."""
    path = tmp_path / "repro.yaml"
    path.write_text(REPRO, encoding="utf-8")
    return path


@pytest.fixture
def batch_case(tmp_path) -> Path:
    path = tmp_path / "three.yaml"
    path.write_text(BATCH, encoding="utf-8")
    return path
