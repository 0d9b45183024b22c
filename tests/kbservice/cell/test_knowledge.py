"""The served knowledge base: durable run-time writes, restarts that neither lose records nor
grow the store, snapshots that readers get without waiting."""

from __future__ import annotations

import sqlite3
from pathlib import Path

import pytest

import soho
from kbservice.cell import CellKnowledgeBase, LoadState
from kbservice.errors import NotReadyError
from tests.kbservice.conftest import cell_settings

DATA = Path(__file__).resolve().parents[2] / "data" / "soho"
LUS = "https://soho-cell.org/ontologies/lus_cell#"


def _quads(store: Path) -> int:
    with sqlite3.connect(store) as connection:
        return int(connection.execute("SELECT COUNT(*) FROM quads").fetchone()[0])


def test_records_survive_restarts_and_the_store_does_not_grow(
    tmp_path: Path, service_cache: Path, case_study: soho.KnowledgeBase
) -> None:
    settings = cell_settings(tmp_path, service_cache)
    cell = CellKnowledgeBase(settings)
    with pytest.raises(NotReadyError):
        cell.knowledge()
    cell.load()
    assert cell.state is LoadState.READY
    anna = cell.knowledge().worker(f"{LUS}worker_anna")
    function = next(iter(anna.statistics)).function
    before = len(anna.performance)
    cell.add_performance_record(worker=anna.iri, function=function, duration_s=12.5)
    cell.update_preferences(
        anna.iri, lambda p: soho.Preferences(**{**_fields(p), "text_size": "x-large"})
    )
    assert len(cell.knowledge().worker(anna.iri).performance) == before + 1
    cell.close()
    size = _quads(settings.knowledge_store)
    for _ in range(2):
        again = CellKnowledgeBase(settings)
        again.load()
        worker = again.knowledge().worker(anna.iri)
        assert len(worker.performance) == before + 1
        assert worker.preferences.text_size == "x-large"
        again.close()
        assert _quads(settings.knowledge_store) == size


def test_serving_other_files_leaves_nothing_of_the_old_ones(
    tmp_path: Path, service_cache: Path, case_study: soho.KnowledgeBase
) -> None:
    first = CellKnowledgeBase(cell_settings(tmp_path, service_cache))
    first.load()
    assert len(first.knowledge().goals) == 3
    first.close()
    other = CellKnowledgeBase(
        cell_settings(tmp_path, service_cache, ontologies=(DATA / "mini_cell.ttl",))
    )
    other.load()
    assert [g.iri for g in other.knowledge().goals] == ["https://example.org/mini#goal"]
    other.close()


def test_a_failed_load_is_reported_not_raised(tmp_path: Path, service_cache: Path) -> None:
    broken = tmp_path / "broken.ttl"
    broken.write_text("not an ontology <<<", encoding="utf-8")
    cell = CellKnowledgeBase(cell_settings(tmp_path, service_cache, ontologies=(broken,)))
    cell.load()
    assert cell.state is LoadState.FAILED and "broken.ttl" in cell.failure
    with pytest.raises(NotReadyError, match="failed to load"):
        cell.knowledge()


def _fields(preferences: soho.Preferences) -> dict[str, object]:
    return {name: getattr(preferences, name) for name in preferences.__dataclass_fields__}
