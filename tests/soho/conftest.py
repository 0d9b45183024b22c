"""Fixtures for the knowledge-base tests: small real ontologies, reasoned once per session."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

import soho

DATA = Path(__file__).resolve().parents[1] / "data" / "soho"
MINI = "https://example.org/mini#"


@pytest.fixture(scope="session")
def cache_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Return a reasoning cache private to this test session."""
    return tmp_path_factory.mktemp("reasoning-cache")


@pytest.fixture(scope="session")
def mini_kb(cache_dir: Path) -> Iterator[soho.KnowledgeBase]:
    """Return the tiny cell of tests/data/soho/mini_cell.ttl, reasoned with HermiT."""
    kb = soho.load(DATA / "mini_cell.ttl", cache_dir=cache_dir)
    kb.reason()
    yield kb
    kb.close()
