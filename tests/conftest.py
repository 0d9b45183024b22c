"""Shared test fixtures: where the repository and the SHAREWORK reference files are."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
ONTOLOGIES = REPO / "ontologies"
#: The reference inputs sit beside the repository (../shared/reference); SOHO_REFERENCE overrides.
REFERENCE = Path(os.environ.get("SOHO_REFERENCE", REPO.parent / "shared" / "reference"))


def reference_file(relative: str) -> Path:
    """Return a reference file's path, skipping the test with a reason when it is absent."""
    path = REFERENCE / relative
    if not path.is_file():
        pytest.skip(f"reference file {relative} not found under {REFERENCE} (set SOHO_REFERENCE)")
    return path


@pytest.fixture
def repo() -> Path:
    """Return the repository root."""
    return REPO
