"""Profiles, preferences and performance over HTTP: who may read what, audited."""

from __future__ import annotations

import soho
from kbservice.cell.catalog import Catalog
from tests.kbservice.api.test_auth_api import _error
from tests.kbservice.support import Cell

LUS = "https://soho-cell.org/ontologies/lus_cell#"


def test_a_worker_reads_their_own_profile(shared_cell: Cell, catalog: Catalog) -> None:
    headers = shared_cell.login("anna")
    profile = shared_cell.client.get("/api/workers/worker_anna", headers=headers).json()
    expected = catalog.worker("worker_anna")
    assert profile["iri"] == expected.iri and profile["name"] == "Anna"
    assert profile["expertise"] == "novice" and profile["uncertainty_index"] == 0.8
    assert profile["records"] == len(expected.performance)
    assert profile["preferences"]["instruction_detail"] == expected.preferences.instruction_detail
    # Any of IRI, name or label names the same worker.
    by_name = shared_cell.client.get("/api/workers/Anna", headers=headers).json()
    assert by_name["iri"] == expected.iri


def test_a_worker_cannot_read_another_workers_profile_or_performance(
    shared_cell: Cell,
) -> None:
    headers = shared_cell.login("anna")
    _error(shared_cell.client.get("/api/workers/worker_bruno", headers=headers), 403, "forbidden")
    response = shared_cell.client.get("/api/workers/worker_bruno/performance", headers=headers)
    _error(response, 403)
    _error(shared_cell.client.get("/api/workers", headers=headers), 403)
    _error(shared_cell.client.get("/api/performance", headers=headers), 403)


def test_supervisors_read_everyone_integrators_nobody(shared_cell: Cell) -> None:
    supervisor = shared_cell.login("supervisor")
    workers = shared_cell.client.get("/api/workers", headers=supervisor).json()
    assert [w["name"] for w in workers] == ["Anna", "Bruno", "Carla"]
    for worker in workers:
        assert shared_cell.client.get(f"/api/workers/{worker['id']}", headers=supervisor).is_success
    integrator = shared_cell.login("integrator")
    _error(shared_cell.client.get("/api/workers/worker_carla", headers=integrator), 403)


def test_performance_has_every_function_the_worker_can_do(
    shared_cell: Cell, catalog: Catalog
) -> None:
    headers = shared_cell.login("carla")
    body = shared_cell.client.get(
        "/api/workers/worker_carla/performance?limit=5", headers=headers
    ).json()
    carla = catalog.worker("worker_carla")
    functions = {f["function"]["iri"]: f for f in body["functions"]}
    assert set(functions) >= {f.iri for f in catalog.human_functions(carla.iri)}
    for stats in carla.statistics:
        row = functions[stats.function]
        assert row["count"] == stats.count and abs(row["mean_s"] - stats.mean) < 1e-9
    assert any(f["mean_s"] is None and f["count"] == 0 for f in functions.values()) or all(
        f["count"] > 0 for f in functions.values()
    )
    assert len(body["records"]) == 5 and body["record_count"] == len(carla.performance)
    stamps = [r["timestamp"] for r in body["records"]]
    assert stamps == sorted(stamps, reverse=True)


def test_the_supervisors_matrix_has_a_row_per_worker(shared_cell: Cell, catalog: Catalog) -> None:
    matrix = shared_cell.client.get(
        "/api/performance", headers=shared_cell.login("supervisor")
    ).json()
    assert [w["name"] for w in matrix["workers"]] == ["Anna", "Bruno", "Carla"]
    columns = [f["iri"] for f in matrix["functions"]]
    anna = catalog.worker("worker_anna")
    row = matrix["mean_s"][0]
    for stats in anna.statistics:
        assert abs(row[columns.index(stats.function)] - stats.mean) < 1e-9


def test_only_the_worker_changes_their_preferences_and_the_change_sticks(
    shared_cell: Cell,
) -> None:
    bruno = shared_cell.login("bruno")
    before = shared_cell.client.get("/api/workers/worker_bruno", headers=bruno).json()
    changed = shared_cell.client.patch(
        "/api/workers/worker_bruno/preferences",
        headers=bruno,
        json={"handedness": "left", "text_size": "large", "audio": False},
    )
    assert changed.status_code == 200, changed.text
    assert changed.json()["handedness"] == "left" and changed.json()["audio"] is False
    after = shared_cell.client.get("/api/workers/worker_bruno", headers=bruno).json()
    assert after["preferences"]["text_size"] == "large"
    assert after["preferences"]["language"] == before["preferences"]["language"]  # untouched
    stored = shared_cell.service.knowledge.knowledge().worker(f"{LUS}worker_bruno")
    assert stored.preferences.handedness is soho.Handedness.LEFT
    supervisor = shared_cell.login("supervisor")
    response = shared_cell.client.patch(
        "/api/workers/worker_bruno/preferences", headers=supervisor, json={"audio": True}
    )
    _error(response, 403)
    invalid = shared_cell.client.patch(
        "/api/workers/worker_bruno/preferences", headers=bruno, json={"handedness": "both"}
    )
    assert _error(invalid, 422, "invalid-request")["fields"][0]["field"] == "body.handedness"
    unknown = shared_cell.client.patch(
        "/api/workers/worker_bruno/preferences", headers=bruno, json={"colour": "red"}
    )
    _error(unknown, 422)


def test_unknown_workers_are_404_naming_the_known_ones(shared_cell: Cell) -> None:
    response = shared_cell.client.get(
        "/api/workers/worker_zed", headers=shared_cell.login("supervisor")
    )
    body = _error(response, 404, "unknown-worker")
    assert "worker_anna" in body["detail"]


def test_every_access_to_worker_data_is_audited(shared_cell: Cell) -> None:
    anna = shared_cell.login("anna")
    shared_cell.client.get("/api/workers/worker_anna", headers=anna)
    shared_cell.client.get("/api/workers/worker_carla/performance", headers=anna)
    supervisor = shared_cell.login("supervisor")
    entries = shared_cell.client.get(
        "/api/audit", headers=supervisor, params={"limit": 1000}
    ).json()
    mine = [(e["actor"], e["action"], e["subject"], e["outcome"]) for e in entries[-2:]]
    assert mine == [
        ("anna", "read-profile", f"{LUS}worker_anna", "allowed"),
        ("anna", "read-performance", f"{LUS}worker_carla", "denied"),
    ]
    _error(shared_cell.client.get("/api/audit", headers=anna), 403)
