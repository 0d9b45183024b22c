"""Fixtures for the cell service: the case study reasoned once per test session, shared cells.

Reasoning results are cached in one folder for the whole session (SOHO_CACHE_DIR when set, so
repeated runs skip Java too); each served cell then loads from the cache in about a second.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest

import soho
from kbservice.cell.catalog import Catalog
from kbservice.settings import BUNDLED_CASE_STUDY, Settings
from tests.kbservice.support import Cell, start_cell


@pytest.fixture(scope="session")
def service_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Return the reasoning cache shared by every cell of this test session."""
    explicit = os.environ.get("SOHO_CACHE_DIR")
    return Path(explicit) if explicit else tmp_path_factory.mktemp("service-reasoning-cache")


@pytest.fixture(scope="session")
def case_study(service_cache: Path) -> Iterator[soho.KnowledgeBase]:
    """Return the bundled case study, reasoned (this fills the shared cache)."""
    kb = soho.load(BUNDLED_CASE_STUDY, cache_dir=service_cache)
    kb.reason()
    yield kb
    kb.close()


@pytest.fixture(scope="session")
def catalog(case_study: soho.KnowledgeBase) -> Catalog:
    """Return the lookups over the case study's knowledge."""
    return Catalog(case_study.knowledge())


def cell_settings(data_dir: Path, cache: Path, **overrides: object) -> Settings:
    """Return settings for a test cell (loopback, the shared cache, TestClient's host name)."""
    values: dict[str, object] = {
        "data_dir": data_dir,
        "cache_dir": cache,
        "trusted_hosts": ("127.0.0.1", "localhost", "testserver"),
        "synchronous": "normal",
        "robot": "standin",  # the PyBullet robot has its own end-to-end test
    }
    values.update(overrides)
    return Settings(**values)  # type: ignore[arg-type]


@pytest.fixture(scope="session")
def shared_cell(
    tmp_path_factory: pytest.TempPathFactory, case_study: soho.KnowledgeBase, service_cache: Path
) -> Iterator[Cell]:
    """Return a cell served by uvicorn on loopback, shared by the read-mostly API tests."""
    settings = cell_settings(
        tmp_path_factory.mktemp("shared-cell"), service_cache, login_attempts_per_minute=10_000
    )
    with start_cell(settings) as cell:
        yield cell


_NEEDS_REASONER = {"case_study", "catalog", "shared_cell", "service_cache"}


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Mark every test that serves a cell `needs_java` (the cell reasons with HermiT)."""
    for item in items:
        if _NEEDS_REASONER & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.needs_java)
