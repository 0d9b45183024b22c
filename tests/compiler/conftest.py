"""Fixtures of the compiler tests: the case study and cembre, loaded and reasoned once."""

from __future__ import annotations

from pathlib import Path

import pytest

import soho
from tests.conftest import ONTOLOGIES, reference_file


@pytest.fixture(scope="session")
def compiler_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Return a reasoning cache shared by the compiler tests of this session."""
    return tmp_path_factory.mktemp("compiler-reasoning-cache")


@pytest.fixture(scope="session")
def lus(compiler_cache: Path) -> soho.CellKnowledge:
    """Return the reasoned knowledge of ontologies/lus_cell.owl."""
    kb = soho.load(ONTOLOGIES / "lus_cell.owl", cache_dir=compiler_cache)
    kb.reason()
    knowledge = kb.knowledge()
    kb.close()
    return knowledge


@pytest.fixture(scope="session")
def cembre(compiler_cache: Path) -> soho.CellKnowledge:
    """Return the reasoned knowledge of the SHAREWORK soho_cembre_v0.6.owl (its own TBox)."""
    kb = soho.load(reference_file("soho/soho_cembre_v0.6.owl"), cache_dir=compiler_cache)
    kb.reason()
    knowledge = kb.knowledge()
    kb.close()
    return knowledge
